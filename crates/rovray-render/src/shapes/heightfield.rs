//! Height fields as POV-Ray 3.7 traces them: a grid of 16-bit heights in
//! a local space of cells × height units, two triangles per cell, found by
//! walking blocks of cells and then the cells of a block with a Bresenham
//! style walk, with POV-Ray's tolerances; smooth normals from per-vertex
//! normals quantised to 16 bits.

use super::basic::box_slabs;
use super::{normalize, ClipTest, PrimHit};
use crate::ray::Ray;
use glam::DVec3;
use rovray_scene::{HeightField, Transform};
use std::sync::Arc;

/// The local height of the top of the field's space.
const FULL_HEIGHT: f64 = 65536.0;
/// Directions below this are taken as zero.
const EPS: f64 = 1e-10;
/// Slack of the barycentric tests.
const TRI_SLACK: f64 = 1e-4;
/// The bounding boxes reach this far beyond the heights.
const PAD: f64 = 0.001;
/// The box entry distance never starts closer than this.
const MIN_ENTRY: f64 = 1e-6;

/// A block of cells with its height range.
#[derive(Clone, Copy, Debug)]
struct Block {
    xmin: i64,
    xmax: i64,
    zmin: i64,
    zmax: i64,
    ymin: f64,
    ymax: f64,
}

/// A prepared height field.
#[derive(Clone, Debug)]
pub struct HeightFieldShape {
    columns: usize,
    heights: Arc<Vec<u16>>,
    corner1: DVec3,
    corner2: DVec3,
    /// The last cell index in x and z.
    max_x: i64,
    max_z: i64,
    /// The raw map's lowest and highest height.
    min_y: f64,
    max_y: f64,
    blocks: Vec<Block>,
    blocks_x: i64,
    blocks_z: i64,
    block_width_x: f64,
    block_width_z: f64,
    single_block: bool,
    /// Per-vertex normals of a smooth field, in POV-Ray's 16-bit form.
    normals: Option<Vec<[i16; 3]>>,
    /// In CSG every hit is reported, not only the first cell's.
    pub in_csg: bool,
    clips: Vec<ClipTest>,
}

/// Where the hits of one ray go, and what the walk needs to know.
struct Walk<'a> {
    p: DVec3,
    d: DVec3,
    ray: &'a Ray,
    min_dist: f64,
    max_dist: f64,
    out: &'a mut Vec<PrimHit>,
}

impl HeightFieldShape {
    /// Prepares the grid: bounds, blocks and (for `smooth`) normals.
    pub fn new(hf: &HeightField) -> Self {
        let (w, h) = (hf.columns as i64, hf.rows as i64);
        let (min_y, max_y) = hf.heights.iter().fold((f64::MAX, f64::MIN), |(lo, hi), &v| {
            (lo.min(v as f64), hi.max(v as f64))
        });
        let corner1 = DVec3::new(0.0, min_y.max(FULL_HEIGHT * hf.water_level) - PAD, 0.0);
        let corner2 = DVec3::new((w - 1) as f64, max_y + PAD, (h - 1) as f64);
        let mut s = HeightFieldShape {
            columns: hf.columns,
            heights: hf.heights.clone(),
            corner1,
            corner2,
            max_x: w - 2,
            max_z: h - 2,
            min_y,
            max_y,
            blocks: Vec::new(),
            blocks_x: 1,
            blocks_z: 1,
            block_width_x: 1.0,
            block_width_z: 1.0,
            single_block: true,
            normals: None,
            in_csg: false,
            clips: Vec::new(),
        };
        s.build_blocks(hf.hierarchy);
        if hf.smooth {
            s.normals = Some(s.vertex_normals(hf.rows));
        }
        s
    }

    fn height(&self, x: i64, z: i64) -> f64 {
        self.heights[z as usize * self.columns + x as usize] as f64
    }

    /// The blocks POV-Ray divides the grid into: about √n cells a side.
    fn build_blocks(&mut self, hierarchy: bool) {
        let count = |max: i64| -> (i64, i64) {
            let mut n = ((max as f64).sqrt() as i64).max(1);
            let width = ((max + 2) as f64 / n as f64).ceil() as i64;
            if n * width < max + 2 {
                n += 1;
            }
            (n, width)
        };
        let (nx, wx) = count(self.max_x);
        let (nz, wz) = count(self.max_z);
        if !hierarchy || (nx == 1 && nz == 1) {
            self.blocks = vec![Block {
                xmin: 0,
                xmax: self.max_x,
                zmin: 0,
                zmax: self.max_z,
                ymin: self.corner1.y,
                ymax: self.corner2.y,
            }];
            return;
        }
        self.single_block = false;
        self.blocks_x = nx;
        self.blocks_z = nz;
        self.block_width_x = wx as f64;
        self.block_width_z = wz as f64;
        for bz in 0..nz {
            for bx in 0..nx {
                let xmin = bx * wx;
                let xmax = ((bx + 1) * wx - 1).min(self.max_x);
                let zmin = bz * wz;
                let zmax = ((bz + 1) * wz - 1).min(self.max_z);
                let (mut ymin, mut ymax) = (f64::MAX, f64::MIN);
                for z in zmin..=(zmax + 1).min(self.max_z + 1) {
                    for x in xmin..=(xmax + 1).min(self.max_x + 1) {
                        let v = self.height(x, z);
                        ymin = ymin.min(v);
                        ymax = ymax.max(v);
                    }
                }
                self.blocks.push(Block {
                    xmin,
                    xmax,
                    zmin,
                    zmax,
                    ymin: ymin.max(self.corner1.y) - PAD,
                    ymax: ymax + PAD,
                });
            }
        }
    }

    /// Sums of the unit normals of the triangles around each vertex.
    fn vertex_normals(&self, rows: usize) -> Vec<[i16; 3]> {
        let (w, h) = (self.columns as i64, rows as i64);
        let vertex = |x: i64, z: i64| DVec3::new(x as f64, self.height(x, z), z as f64);
        let mut out = Vec::with_capacity((w * h) as usize);
        for i in 0..h {
            for j in 0..w {
                let around = [
                    [(j, i), (j + 1, i), (j, i + 1)],
                    [(j, i), (j, i + 1), (j - 1, i)],
                    [(j, i), (j - 1, i), (j, i - 1)],
                    [(j, i), (j, i - 1), (j + 1, i)],
                ];
                let mut sum = DVec3::ZERO;
                for tri in around {
                    if tri.iter().any(|&(x, z)| x < 0 || z < 0 || x >= w || z >= h) {
                        continue;
                    }
                    let [v0, v1, v2] = tri.map(|(x, z)| vertex(x, z));
                    let c = (v2 - v0).cross(v1 - v0);
                    let len = c.length();
                    let mut n = if len <= EPS { DVec3::Y } else { c / len };
                    if n.y < 0.0 {
                        n = -n;
                    }
                    sum += n;
                }
                let len = sum.length();
                let n = if len == 0.0 { DVec3::Y } else { sum / len };
                out.push([(32767.0 * n.x) as i16, (32767.0 * n.y) as i16, (32767.0 * n.z) as i16]);
            }
        }
        out
    }

    /// Hands the field its `clipped_by` shapes: clipped hits do not end
    /// the walk.
    pub fn set_clips(&mut self, clips: Vec<ClipTest>) {
        self.clips = clips;
    }

    /// Pushes the hits of `ray` (world space; local distances equal world
    /// ones because the local direction is not normalised).
    pub fn intersect(&self, ray: &Ray, transform: Option<&Transform>, out: &mut Vec<PrimHit>) {
        let (p, d) = match transform {
            Some(t) => (t.inverse_point(ray.origin), t.inverse_direction(ray.direction)),
            None => (ray.origin, ray.direction),
        };
        let Some((t1, _, t2, _)) = box_slabs(p, d, self.corner1, self.corner2) else {
            return;
        };
        let mut entry = t1;
        if entry < MIN_ENTRY {
            entry = MIN_ENTRY;
            if entry > t2 {
                return;
            }
        }
        let start = p + d * entry;
        let mut walk = Walk {
            p,
            d,
            ray,
            min_dist: entry,
            max_dist: t2,
            out,
        };
        self.block_walk(&mut walk, start);
    }

    fn block_walk(&self, w: &mut Walk, start: DVec3) -> bool {
        let (p, d) = (w.p, w.d);
        let dx_zero = d.x.abs() < EPS;
        let dz_zero = d.z.abs() < EPS;
        if dx_zero && dz_zero {
            let far = if d.y >= 0.0 { FULL_HEIGHT } else { 0.0 };
            let (y1, y2) = (start.y.min(far), start.y.max(far));
            return self.cell(w, start.x as i64, start.z as i64, y1, y2);
        }
        if self.single_block {
            return self.cell_walk(w, start, &self.blocks[0]);
        }
        // POV-Ray compares with the signed larger of the two components.
        let maxdv = if d.x > d.z { d.x } else { d.z };
        let (ymin, ymax) = (self.min_y - EPS, self.max_y + EPS);
        let mut x = (start.x / self.block_width_x) as i64;
        let mut z = (start.z / self.block_width_z) as i64;
        let sign_x = if d.x >= 0.0 { 1 } else { -1 };
        let sign_z = if d.z >= 0.0 { 1 } else { -1 };
        let mut near = start;
        let mut found = false;
        loop {
            let b = self.blocks[(z * self.blocks_x + x) as usize];
            let k1 = if dx_zero {
                2e10
            } else if sign_x > 0 {
                ((b.xmax + 1) as f64 - p.x) / d.x
            } else {
                (b.xmin as f64 - p.x) / d.x
            };
            let k2 = if dz_zero {
                2e10
            } else if sign_z > 0 {
                ((b.zmax + 1) as f64 - p.z) / d.z
            } else {
                (b.zmin as f64 - p.z) / d.z
            };
            let dist;
            if dz_zero || (!dx_zero && k1 < k2 - EPS / maxdv && k1 > 0.0) {
                x += sign_x;
                dist = k1;
            } else if !dx_zero && k1 < k2 + EPS / maxdv && k1 > 0.0 {
                x += sign_x;
                z += sign_z;
                dist = k1;
            } else {
                z += sign_z;
                dist = k2;
            }
            let far = p + d * dist;
            if near.y.min(far.y) <= b.ymax + EPS && near.y.max(far.y) >= b.ymin - EPS && self.cell_walk(w, near, &b) {
                if !self.in_csg {
                    return true;
                }
                found = true;
            }
            near = far;
            if !(0..self.blocks_x).contains(&x) || !(0..self.blocks_z).contains(&z) || !(ymin..=ymax).contains(&near.y)
            {
                return found;
            }
        }
    }

    /// Walks the cells of block `b` the ray crosses, from `start`.
    fn cell_walk(&self, w: &mut Walk, start: DVec3, b: &Block) -> bool {
        let d = w.d;
        let (mut px, mut pz) = (start.x, start.z);
        let (xmin, xmax) = (b.xmin, (b.xmax + 1).min(self.max_x));
        let (zmin, zmax) = (b.zmin, (b.zmax + 1).min(self.max_z));
        let ylo = start.y.min(b.ymin) - EPS;
        let yhi = start.y.max(b.ymax) + EPS;
        let snap = |v: &mut f64, lo: i64, hi: i64| -> bool {
            if *v < lo as f64 {
                if *v < lo as f64 - PAD {
                    return false;
                }
                *v = lo as f64;
            } else if *v > (hi + 1) as f64 - EPS {
                if *v > (hi + 1) as f64 + EPS {
                    return false;
                }
                *v = (hi + 1) as f64 - EPS;
            }
            true
        };
        if !snap(&mut px, xmin, xmax) || !snap(&mut pz, zmin, zmax) {
            return false;
        }
        let sign_x = if d.x >= 0.0 { 1 } else { -1 };
        let sign_z = if d.z >= 0.0 { 1 } else { -1 };
        let mut found = false;
        // The walk runs along the dominant axis `a` and steps the other, `b`.
        let x_drives = d.x.abs() >= d.z.abs();
        let (pa, pb, da, db) = if x_drives {
            (px, pz, d.x, d.z)
        } else {
            (pz, px, d.z, d.x)
        };
        let (sign_a, sign_b) = if x_drives { (sign_x, sign_z) } else { (sign_z, sign_x) };
        let (amin, amax, bmin, bmax) = if x_drives {
            (xmin, xmax, zmin, zmax)
        } else {
            (zmin, zmax, xmin, xmax)
        };
        let delta = (db / da).abs();
        let (mut a, mut bb) = (pa as i64, pb as i64);
        let a0 = pa - pa.floor();
        let b0 = pb - pb.floor();
        let mut e = match (da >= 0.0, db >= 0.0) {
            (true, true) => b0 + delta * (1.0 - a0) - 1.0,
            (true, false) => -(b0 - delta * (1.0 - a0)),
            (false, true) => b0 + delta * a0 - 1.0,
            (false, false) => -(b0 - delta * a0),
        };
        let dy = d.y / da.abs();
        let mut near_y = if da >= 0.0 {
            start.y - a0 * dy
        } else {
            start.y - (1.0 - a0) * dy
        };
        let mut far_y = near_y + dy;
        // The z-driven walk allows one more epsilon on the height range.
        let slack = if x_drives { 0.0 } else { EPS };
        let cell_at = |a: i64, b: i64| if x_drives { (a, b) } else { (b, a) };
        loop {
            let (y1, y2) = (near_y.min(far_y), near_y.max(far_y));
            let (cx, cz) = cell_at(a, bb);
            if self.cell(w, cx, cz, y1, y2) {
                if !self.in_csg {
                    return true;
                }
                found = true;
            }
            if e > EPS {
                bb += sign_b;
                if bb < bmin || bb > bmax {
                    break;
                }
                let (cx, cz) = cell_at(a, bb);
                if self.cell(w, cx, cz, y1, y2) {
                    if !self.in_csg {
                        return true;
                    }
                    found = true;
                }
                e -= 1.0;
            } else if e > -EPS {
                bb += sign_b;
                e -= 1.0;
            }
            a += sign_a;
            e += delta;
            near_y = far_y;
            far_y += dy;
            let in_height = ylo - slack <= near_y && near_y <= yhi + slack;
            if !(in_height && (amin..=amax).contains(&a) && (bmin..=bmax).contains(&bb)) {
                break;
            }
        }
        found
    }

    /// Tests the two triangles of cell (x, z) over heights [y1, y2].
    fn cell(&self, w: &mut Walk, x: i64, z: i64, y1: f64, y2: f64) -> bool {
        let (x, z) = (x.clamp(0, self.max_x), z.clamp(0, self.max_z));
        let h1 = self.height(x, z);
        let h2 = self.height(x + 1, z);
        let h3 = self.height(x, z + 1);
        let h4 = self.height(x + 1, z + 1);
        if h1.max(h2).max(h3).max(h4) < y1 || h1.min(h2).min(h3).min(h4) > y2 {
            return false;
        }
        let (fx, fz) = (x as f64, z as f64);
        let base = ((z as u32) * self.columns as u32 + x as u32) * 2;
        let mut found = false;
        if h1.max(h2).max(h3) >= y1 && h1.min(h2).min(h3) <= y2 {
            let n = DVec3::new(h1 - h2, 1.0, h1 - h3);
            if let Some((t, s, r)) = self.plane_hit(w, n, DVec3::new(fx, h1, fz), fx, fz) {
                if s >= -TRI_SLACK && r >= -TRI_SLACK && s + r <= 1.0 + TRI_SLACK {
                    found |= self.push(w, t, base);
                }
            }
        }
        if h2.max(h3).max(h4) >= y1 && h2.min(h3).min(h4) <= y2 {
            let n = DVec3::new(h3 - h4, 1.0, h2 - h4);
            if let Some((t, s, r)) = self.plane_hit(w, n, DVec3::new(fx + 1.0, h4, fz + 1.0), fx, fz) {
                if s <= 1.0 + TRI_SLACK && r <= 1.0 + TRI_SLACK && s + r >= 1.0 - TRI_SLACK {
                    found |= self.push(w, t, base + 1);
                }
            }
        }
        found
    }

    /// The ray's distance to a triangle's plane and the hit's position in
    /// the cell.
    fn plane_hit(&self, w: &Walk, n: DVec3, anchor: DVec3, x: f64, z: f64) -> Option<(f64, f64, f64)> {
        let dot = n.dot(w.d);
        if dot.abs() <= EPS {
            return None;
        }
        let t = n.dot(anchor - w.p) / dot;
        if t < w.min_dist || t > w.max_dist {
            return None;
        }
        Some((t, w.p.x + t * w.d.x - x, w.p.z + t * w.d.z - z))
    }

    fn push(&self, w: &mut Walk, t: f64, kind: u32) -> bool {
        if !self.clips.is_empty() && !super::isosurface::unclipped(&self.clips, w.ray.at(t)) {
            return false;
        }
        w.out.push(PrimHit { t, kind, param: 0.0 });
        true
    }

    /// The unit normal at world point `p` of a hit on triangle `kind`.
    pub fn normal(&self, p: DVec3, kind: u32, transform: Option<&Transform>) -> DVec3 {
        let to_world = |n: DVec3| match transform {
            Some(t) => normalize(t.normal(n)),
            None => normalize(n),
        };
        let Some(normals) = &self.normals else {
            let cell = (kind / 2) as usize;
            let (x, z) = ((cell % self.columns) as i64, (cell / self.columns) as i64);
            let n = if kind.is_multiple_of(2) {
                let h1 = self.height(x, z);
                DVec3::new(h1 - self.height(x + 1, z), 1.0, h1 - self.height(x, z + 1))
            } else {
                let h4 = self.height(x + 1, z + 1);
                DVec3::new(self.height(x, z + 1) - h4, 1.0, self.height(x + 1, z) - h4)
            };
            return to_world(n);
        };
        let local = match transform {
            Some(t) => t.inverse_point(p),
            None => p,
        };
        let px = (local.x as i64).clamp(0, self.max_x);
        let pz = (local.z as i64).clamp(0, self.max_z);
        let (fx, fz) = (local.x - px as f64, local.z - pz as f64);
        let at = |x: i64, z: i64| {
            let n = normals[z as usize * self.columns + x as usize];
            to_world(DVec3::new(n[0] as f64, n[1] as f64, n[2] as f64))
        };
        let (n0, n1, n2, n3) = (at(px, pz), at(px + 1, pz), at(px, pz + 1), at(px + 1, pz + 1));
        let (u, v) = (1.0 - fx, 1.0 - fz);
        normalize(v * (u * n0 + fx * n1) + fz * (u * n2 + fx * n3))
    }

    /// Whether a local point is below the surface (or the water level).
    pub fn inside_local(&self, t: DVec3) -> bool {
        let water = self.corner1.y;
        if t.x < 0.0 || t.x >= self.corner2.x || t.z < 0.0 || t.z >= self.corner2.z || t.y >= self.corner2.y {
            return false;
        }
        if t.y < water {
            return true;
        }
        let hw = |x: i64, z: i64| self.height(x, z).max(water);
        let (px, pz) = (t.x as i64, t.z as i64);
        let (o, n) = if (t.x - px as f64) + (t.z - pz as f64) < 1.0 {
            let (y1, y2, y3) = (hw(px, pz), hw(px + 1, pz), hw(px, pz + 1));
            (DVec3::new(px as f64, y1, pz as f64), DVec3::new(y1 - y2, 1.0, y1 - y3))
        } else {
            let (px, pz) = (t.x.ceil() as i64, t.z.ceil() as i64);
            let (y1, y2, y3) = (hw(px, pz), hw(px - 1, pz), hw(px, pz - 1));
            (DVec3::new(px as f64, y1, pz as f64), DVec3::new(y2 - y1, 1.0, y3 - y1))
        };
        t.dot(n) < o.dot(n)
    }

    /// The local bounding box.
    pub fn local_bounds(&self) -> (DVec3, DVec3) {
        (self.corner1, self.corner2)
    }

    /// The scaling from grid units to the unit cube.
    pub fn canonical(hf: &HeightField) -> Transform {
        Transform::scaling(DVec3::new(
            1.0 / (hf.columns - 1) as f64,
            1.0 / FULL_HEIGHT,
            1.0 / (hf.rows - 1) as f64,
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn field(heights: Vec<u16>, columns: usize, rows: usize, smooth: bool) -> HeightFieldShape {
        HeightFieldShape::new(&HeightField {
            columns,
            rows,
            heights: Arc::new(heights),
            water_level: 0.0,
            smooth,
            hierarchy: true,
        })
    }

    fn first_hit(s: &HeightFieldShape, origin: DVec3, dir: DVec3) -> Option<f64> {
        let mut out = Vec::new();
        s.intersect(&Ray::new(origin, dir), None, &mut out);
        out.iter().map(|h| h.t).reduce(f64::min)
    }

    #[test]
    fn a_flat_field_is_hit_at_its_height() {
        let s = field(vec![1000; 9], 3, 3, false);
        let t = first_hit(&s, DVec3::new(0.7, 5000.0, 1.2), -DVec3::Y).expect("hit");
        assert!((t - 4000.0).abs() < 1e-9);
        let n = s.normal(DVec3::new(0.7, 1000.0, 1.2), 0, None);
        assert!((n - DVec3::Y).length() < 1e-12);
        assert!(s.inside_local(DVec3::new(1.0, 500.0, 1.0)));
        assert!(!s.inside_local(DVec3::new(1.0, 1500.0, 1.0)));
    }

    #[test]
    fn slanted_rays_find_the_nearest_cell_of_a_large_grid() {
        // 20×20 grid (several blocks) with one raised vertex.
        let mut h = vec![0u16; 400];
        h[10 * 20 + 10] = 40000;
        let s = field(h, 20, 20, false);
        let origin = DVec3::new(10.0 - 30000.0 / 50000.0, 50000.0, 10.0);
        let dir = DVec3::new(1.0, -50000.0, 0.0).normalize();
        let t = first_hit(&s, origin, dir).expect("hit");
        let p = origin + dir * t;
        assert!(
            p.y > 100.0,
            "the ray meets the raised vertex's slopes, not the floor: {p}"
        );
        assert!(first_hit(&s, DVec3::new(-5.0, 100.0, 3.0), DVec3::new(1.0, 0.0, 0.0)).is_none());
    }

    #[test]
    fn smooth_normals_lean_away_from_a_peak() {
        let mut h = vec![0u16; 9];
        h[4] = 2;
        let s = field(h, 3, 3, true);
        let n = s.normal(DVec3::new(0.5, 0.5, 1.0), 0, None);
        assert!(n.x < 0.0 && n.y > 0.0, "{n}");
    }
}
