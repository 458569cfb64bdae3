//! Flat and smooth triangles, triangle meshes (with their own bounding
//! tree) and polygons, with POV-Ray's plane-and-edge tests: the hit point
//! is projected along the normal's dominant axis and tested against each
//! edge. Mesh data is single precision, as POV-Ray stores it.

use super::{local_unit_ray, normalize, PrimHit, MAX_DISTANCE};
use crate::bvh::{Aabb, BoxRay, Bvh};
use crate::ray::Ray;
use glam::DVec3;
use rovray_scene::{dominant_axis, projection_axes, smooth_frame, MeshData, Transform};
use std::sync::Arc;

/// Nearest triangle hit that counts.
const TRIANGLE_DEPTH_TOLERANCE: f64 = 1e-6;
/// Nearest polygon hit that counts (local units).
const POLYGON_DEPTH_TOLERANCE: f64 = 1e-8;

/// Smooth-normal data of a triangle.
#[derive(Clone, Debug)]
struct Smooth {
    normals: [DVec3; 3],
    perp: DVec3,
    v_axis: u8,
}

/// A standalone triangle in world space.
#[derive(Clone, Debug)]
pub struct Triangle {
    p: [DVec3; 3],
    normal: DVec3,
    distance: f64,
    axis: u8,
    smooth: Option<Smooth>,
    degenerate: bool,
}

/// The three edge tests in the plane of `(u, v)` (a point on an edge is inside).
#[inline]
fn inside_edges(p: [[f64; 2]; 3], s: f64, r: f64) -> bool {
    let [p1, p2, p3] = p;
    !((p2[0] - s) * (p2[1] - p1[1]) < (p2[1] - r) * (p2[0] - p1[0])
        || (p3[0] - s) * (p3[1] - p2[1]) < (p3[1] - r) * (p3[0] - p2[0])
        || (p1[0] - s) * (p1[1] - p3[1]) < (p1[1] - r) * (p1[0] - p3[0]))
}

/// Phong interpolation of vertex normals at `i` (POV-Ray's scheme: the
/// parameter from vertex 1 to the opposite edge, then along that edge).
fn interpolate(i: DVec3, p: [DVec3; 3], n: [DVec3; 3], perp: DVec3, v_axis: u8) -> DVec3 {
    let w = i - p[0];
    let u = w.dot(perp);
    if u < 1e-10 {
        return n[0];
    }
    let k = v_axis as usize;
    let v = (w[k] / u + p[0][k] - p[1][k]) / (p[2][k] - p[1][k]);
    DVec3::new(
        n[0].x + u * (n[1].x - n[0].x + v * (n[2].x - n[1].x)),
        n[0].y + u * (n[1].y - n[0].y + v * (n[2].y - n[1].y)),
        n[0].z + u * (n[1].z - n[0].z + v * (n[2].z - n[1].z)),
    )
}

impl Triangle {
    /// POV-Ray's `Compute_Triangle` for a flat (normals None) or smooth triangle.
    pub fn new(points: [DVec3; 3], normals: Option<[DVec3; 3]>) -> Triangle {
        let [mut p1, mut p2, p3] = points;
        let mut t = Triangle {
            p: points,
            normal: DVec3::Y,
            distance: 0.0,
            axis: 1,
            smooth: None,
            degenerate: true,
        };
        if let Some(n) = normals {
            if n.iter().any(|v| v.length() == 0.0) {
                return t;
            }
        }
        let n = (p1 - p2).cross(p3 - p2);
        let len = n.length();
        if len == 0.0 {
            return t;
        }
        let normal = n * (1.0 / len);
        t.normal = normal;
        t.distance = -normal.dot(p1);
        t.axis = dominant_axis(normal);
        let (u, v) = projection_axes(t.axis);
        let swap = (p2[u] - p3[u]) * (p2[v] - p1[v]) < (p2[v] - p3[v]) * (p2[u] - p1[u]);
        let mut normals = normals;
        if swap {
            std::mem::swap(&mut p1, &mut p2);
            if let Some(n) = &mut normals {
                n.swap(0, 1);
            }
        }
        t.p = [p1, p2, p3];
        if let Some(n) = normals {
            let (v_axis, perp) = smooth_frame(p1, p2, p3);
            let (x, y, z) = (normal.dot(n[0]), normal.dot(n[1]), normal.dot(n[2]));
            let same_side = (x < 0.0 && y < 0.0 && z < 0.0) || (x > 0.0 && y > 0.0 && z > 0.0);
            if !same_side {
                return t;
            }
            t.smooth = Some(Smooth {
                normals: n,
                perp,
                v_axis,
            });
        }
        t.degenerate = false;
        t
    }

    /// Pushes the hit of a world ray.
    pub fn intersect(&self, ray: &Ray, out: &mut Vec<PrimHit>) {
        if self.degenerate {
            return;
        }
        let (o, d) = (ray.origin, ray.direction);
        let nd = self.normal.dot(d);
        if nd.abs() < 1e-10 {
            return;
        }
        let t = -(self.distance + self.normal.dot(o)) / nd;
        if !(TRIANGLE_DEPTH_TOLERANCE..=MAX_DISTANCE).contains(&t) {
            return;
        }
        let (u, v) = projection_axes(self.axis);
        let s = o[u] + t * d[u];
        let r = o[v] + t * d[v];
        let p = self.p.map(|q| [q[u], q[v]]);
        if inside_edges(p, s, r) {
            out.push(PrimHit { t, kind: 0, param: 0.0 });
        }
    }

    /// The (interpolated) normal at world point `i`.
    pub fn normal(&self, i: DVec3) -> DVec3 {
        match &self.smooth {
            None => self.normal,
            Some(s) => normalize(interpolate(i, self.p, s.normals, s.perp, s.v_axis)),
        }
    }

    /// World bounds.
    pub fn bounds(&self) -> (DVec3, DVec3) {
        let lo = self.p[0].min(self.p[1]).min(self.p[2]);
        let hi = self.p[0].max(self.p[1]).max(self.p[2]);
        (lo - 1e-10, hi + 1e-10)
    }
}

/// What the ray test of one mesh triangle reads, copied out of the mesh's
/// shared lists and kept in tree order, so that the triangles of a leaf
/// lie side by side in memory. The values are the mesh's single-precision
/// ones, so the test's arithmetic is unchanged.
#[derive(Clone, Copy, Debug)]
struct HitTriangle {
    normal: glam::Vec3,
    distance: f32,
    /// The corners on the two axes the inside test keeps.
    corners: [[f32; 2]; 3],
    /// The triangle's index in the mesh (its hits' `kind`).
    index: u32,
    dominant_axis: u8,
}

impl HitTriangle {
    fn new(data: &MeshData, index: u32) -> HitTriangle {
        let tri = &data.triangles[index as usize];
        let (u, v) = projection_axes(tri.dominant_axis);
        HitTriangle {
            normal: data.normals[tri.normal as usize],
            distance: tri.distance,
            corners: tri.p.map(|k| {
                let x = data.vertices[k as usize];
                [x[u], x[v]]
            }),
            index,
            dominant_axis: tri.dominant_axis,
        }
    }

    /// Local hit distance along the local unit ray, if any.
    #[inline]
    fn hit(&self, p: DVec3, d: DVec3) -> Option<f64> {
        let s = self.normal.as_dvec3();
        let nd = s.dot(d);
        if nd.abs() < 1e-10 {
            return None;
        }
        let t = -(self.distance as f64 + s.dot(p)) / nd;
        if !(TRIANGLE_DEPTH_TOLERANCE..=MAX_DISTANCE).contains(&t) {
            return None;
        }
        let (u, v) = projection_axes(self.dominant_axis);
        let sx = p[u] + t * d[u];
        let r = p[v] + t * d[v];
        let q = self.corners.map(|c| [c[0] as f64, c[1] as f64]);
        inside_edges(q, sx, r).then_some(t)
    }
}

thread_local! {
    /// The node stack of mesh tree walks, kept between rays.
    static TRAVERSAL_STACK: std::cell::RefCell<crate::bvh::TraversalStack> = const { std::cell::RefCell::new(Vec::new()) };
}

/// A triangle mesh with its bounding tree (in mesh space).
#[derive(Clone, Debug)]
pub struct Mesh {
    data: Arc<MeshData>,
    bvh: Arc<Bvh>,
    /// The triangles' test data, in the tree's order.
    hits: Arc<Vec<HitTriangle>>,
    bounds: Aabb,
    /// Inside CSG or clipped every hit is needed; alone only the nearest
    /// (and those as near), so the tree walk stops short of farther ones.
    pub all_hits: bool,
}

impl Mesh {
    /// Builds the bounding tree over the triangles.
    pub fn new(data: Arc<MeshData>) -> Mesh {
        use rayon::prelude::*;
        let v = |i: u32| data.vertices[i as usize].as_dvec3();
        let boxes: Vec<Aabb> = data
            .triangles
            .par_iter()
            .map(|t| {
                let (a, b, c) = (v(t.p[0]), v(t.p[1]), v(t.p[2]));
                (a.min(b).min(c), a.max(b).max(c))
            })
            .collect();
        let bounds = boxes.iter().fold(
            (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
            |acc, b| (acc.0.min(b.0), acc.1.max(b.1)),
        );
        let bvh = Bvh::build(&boxes);
        drop(boxes);
        let hits = Arc::new(bvh.order().par_iter().map(|&i| HitTriangle::new(&data, i)).collect());
        Mesh {
            bvh: Arc::new(bvh),
            hits,
            data,
            bounds,
            all_hits: false,
        }
    }

    /// The shared data (textures of single triangles).
    pub fn data(&self) -> &MeshData {
        &self.data
    }

    /// Weights of a `texture_list` triangle's three textures at world
    /// point `i` (1 at a vertex, 0 on the opposite edge).
    pub fn texture_weights(&self, kind: u32, i: DVec3, transform: Option<&Transform>) -> [f32; 3] {
        let tri = &self.data.triangles[kind as usize];
        let m = transform.map_or(i, |t| t.inverse_point(i));
        let p = tri.p.map(|k| self.data.vertices[k as usize].as_dvec3());
        let w1 = 1.0 - smooth_t(m, p[0], p[1], p[2]) as f32;
        let w2 = 1.0 - smooth_t(m, p[1], p[2], p[0]) as f32;
        let w3 = 1.0 - smooth_t(m, p[2], p[0], p[1]) as f32;
        let k = 1.0 / (w1 + w2 + w3);
        [w1 * k, w2 * k, w3 * k]
    }

    /// The uv coordinates at world hit `i` on triangle `kind`: the vertex uvs
    /// weighted by barycentric coordinates (each 1 at its vertex and 0 on
    /// the opposite edge), as POV-Ray computes them for `uv_mapping`.
    pub fn uv(&self, kind: u32, i: DVec3, transform: Option<&Transform>) -> [f64; 2] {
        let tri = &self.data.triangles[kind as usize];
        let p = transform.map_or(i, |t| t.inverse_point(i));
        let [v1, v2, v3] = tri.p.map(|k| self.data.vertices[k as usize].as_dvec3());
        let weight = |vertex: DVec3, side1: DVec3, side2: DVec3| {
            let a = p - vertex;
            let b = side1 * (side2.dot(side1) / side1.dot(side1)) - side2;
            1.0 + a.dot(b) / b.dot(b)
        };
        let w = [
            weight(v1, v3 - v2, v3 - v1),
            weight(v2, v3 - v1, v3 - v2),
            weight(v3, v2 - v1, v2 - v3),
        ];
        let uv = self
            .data
            .uv_indices(kind as usize)
            .map(|k| self.data.uvs.get(k as usize).copied().unwrap_or([0.0, 0.0]));
        [
            w[0] * uv[0][0] + w[1] * uv[1][0] + w[2] * uv[2][0],
            w[0] * uv[0][1] + w[1] * uv[1][1] + w[2] * uv[2][1],
        ]
    }

    /// Pushes the hits of a world ray (kind = triangle index): every hit
    /// with `all_hits`, else at least every hit as near as the nearest.
    pub fn intersect(&self, ray: &Ray, transform: Option<&Transform>, out: &mut Vec<PrimHit>) {
        let (p, d, len) = local_unit_ray(ray, transform);
        let box_ray = BoxRay::new(p, d);
        TRAVERSAL_STACK.with_borrow_mut(|stack| {
            self.bvh.traverse_slots(&box_ray, f64::INFINITY, stack, |slot, limit| {
                let tri = &self.hits[slot];
                let Some(t) = tri.hit(p, d) else {
                    return limit;
                };
                out.push(PrimHit {
                    t: t / len,
                    kind: tri.index,
                    param: 0.0,
                });
                if self.all_hits {
                    limit
                } else {
                    limit.min(t)
                }
            })
        });
    }

    /// The normal of triangle `kind` at world point `i`.
    pub fn normal(&self, i: DVec3, kind: u32, transform: Option<&Transform>) -> DVec3 {
        let tri = &self.data.triangles[kind as usize];
        let f = |v: glam::Vec3| v.as_dvec3();
        let n = if tri.smooth {
            let local = transform.map_or(i, |t| t.inverse_point(i));
            let p = tri.p.map(|k| f(self.data.vertices[k as usize]));
            let (corners, perp) = self.data.smooth_corners(kind as usize);
            let n = corners.map(|k| f(self.data.normals[k as usize]));
            interpolate(local, p, n, f(perp), tri.v_axis)
        } else {
            let n = f(self.data.normals[tri.normal as usize]);
            if transform.is_none() {
                return n;
            }
            n
        };
        match transform {
            Some(t) => normalize(t.normal(n)),
            None => normalize(n),
        }
    }

    /// Inside test along the inside vector (meshes without one are never solid).
    pub fn inside(&self, p: DVec3, transform: Option<&Transform>) -> bool {
        let Some(dir) = self.data.inside_vector else {
            return false;
        };
        let ray = Ray::new(p, dir);
        let (o, d, _) = local_unit_ray(&ray, transform);
        let box_ray = BoxRay::new(o, d);
        let mut count = 0usize;
        let mut stack = Vec::new();
        self.bvh
            .traverse_slots(&box_ray, f64::INFINITY, &mut stack, |slot, limit| {
                if self.hits[slot].hit(o, d).is_some() {
                    count += 1;
                }
                limit
            });
        count % 2 == 1
    }

    /// Bounds in mesh space.
    pub fn local_bounds(&self) -> (DVec3, DVec3) {
        self.bounds
    }
}

/// POV-Ray's `Calculate_Smooth_T`: where the line from `a` through `m`
/// meets line `bc`, as a fraction of the way from `a`.
fn smooth_t(m: DVec3, a: DVec3, b: DVec3, c: DVec3) -> f64 {
    let (ma, bc, ba) = (m - a, b - c, b - a);
    let (pa, pb, pc) = (ma.x, bc.x, ba.x);
    let (pd, pe, pf) = (ma.y, bc.y, ba.y);
    let (pg, ph, pi) = (ma.z, bc.z, ba.z);
    let dm1 = pa * pe - pd * pb;
    let dm2 = pa * ph - pg * pb;
    let dm3 = pd * ph - pg * pe;
    let s = if dm1 * dm1 >= 1e-10 {
        (pa * pf - pd * pc) / dm1
    } else if dm2 * dm2 >= 1e-10 {
        (pa * pi - pg * pc) / dm2
    } else if dm3 * dm3 >= 1e-10 {
        (pd * pi - pg * pf) / dm3
    } else {
        return 0.0;
    };
    let q = b + (c - b) * s;
    for k in 0..3 {
        let d = q[k] - a[k];
        if d * d >= 1e-10 {
            return (m[k] - a[k]) / d;
        }
    }
    0.0
}

/// A polygon in the plane z = 0 of its own space.
#[derive(Clone, Debug)]
pub struct Polygon {
    points: Vec<[f64; 2]>,
}

impl Polygon {
    /// A polygon of these (closed) loops; an empty list never hits.
    pub fn new(points: Vec<[f64; 2]>) -> Polygon {
        Polygon { points }
    }

    /// Crossing test with loops (a loop ends where its first point repeats).
    fn contains(&self, tx: f64, ty: f64) -> bool {
        let q = &self.points;
        let n = q.len();
        if n < 3 {
            return false;
        }
        let (mut a, mut b) = (q[0], q[1]);
        let mut first = q[0];
        let mut flag0 = a[1] >= ty;
        let mut inside = false;
        let mut i = 1;
        while i < n {
            let flag1 = b[1] >= ty;
            if flag0 != flag1 {
                let c = (b[1] - ty) * (a[0] - b[0]) >= (b[0] - tx) * (a[1] - b[1]);
                if c == flag1 {
                    inside = !inside;
                }
            }
            if i < n.saturating_sub(2) && b == first {
                a = q[i + 1];
                b = q[i + 2];
                i += 2;
                flag0 = a[1] >= ty;
                first = a;
            } else {
                a = b;
                i += 1;
                if i < n {
                    b = q[i];
                }
                flag0 = flag1;
            }
        }
        inside
    }

    /// Pushes the hit of a world ray.
    pub fn intersect(&self, ray: &Ray, transform: Option<&Transform>, out: &mut Vec<PrimHit>) {
        if self.points.is_empty() {
            return;
        }
        let (p, d, len) = local_unit_ray(ray, transform);
        if d.z.abs() < 1e-10 {
            return;
        }
        let t = -p.z / d.z;
        if !(POLYGON_DEPTH_TOLERANCE..=MAX_DISTANCE).contains(&t) {
            return;
        }
        let x = p.x + t * d.x;
        let y = p.y + t * d.y;
        if self.contains(x, y) {
            out.push(PrimHit {
                t: t / len,
                kind: 0,
                param: 0.0,
            });
        }
    }

    /// Bounds in polygon space (padded where flat, as POV-Ray pads them).
    pub fn local_bounds(&self) -> (DVec3, DVec3) {
        let mut lo = DVec3::splat(f64::INFINITY);
        let mut hi = DVec3::splat(f64::NEG_INFINITY);
        for p in &self.points {
            let v = DVec3::new(p[0], p[1], 0.0);
            lo = lo.min(v);
            hi = hi.max(v);
        }
        (lo - 1e-3, hi + 1e-3)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn triangle_hit_inside_and_miss_outside() {
        let t = Triangle::new([DVec3::ZERO, DVec3::X, DVec3::Y], None);
        let mut out = Vec::new();
        t.intersect(&Ray::new(DVec3::new(0.2, 0.2, -1.0), DVec3::Z), &mut out);
        assert_eq!(out.len(), 1);
        assert!((out[0].t - 1.0).abs() < 1e-12);
        out.clear();
        t.intersect(&Ray::new(DVec3::new(0.8, 0.8, -1.0), DVec3::Z), &mut out);
        assert!(out.is_empty());
    }

    #[test]
    fn smooth_triangle_interpolates_normals() {
        let n = DVec3::new(0.0, 0.0, -1.0);
        let tilted = DVec3::new(1.0, 0.0, -1.0).normalize();
        let t = Triangle::new([DVec3::ZERO, DVec3::X, DVec3::Y], Some([n, tilted, n]));
        assert!(!t.degenerate);
        let at_vertex = t.normal(DVec3::new(1.0, 0.0, 0.0));
        assert!((at_vertex - tilted).length() < 1e-9, "{at_vertex}");
    }

    #[test]
    fn polygon_with_a_hole() {
        // Outer square 0..4, inner square 1..3 (a hole).
        let pts = vec![
            [0.0, 0.0],
            [4.0, 0.0],
            [4.0, 4.0],
            [0.0, 4.0],
            [0.0, 0.0],
            [1.0, 1.0],
            [3.0, 1.0],
            [3.0, 3.0],
            [1.0, 3.0],
            [1.0, 1.0],
        ];
        let p = Polygon::new(pts);
        assert!(p.contains(0.5, 0.5));
        assert!(!p.contains(2.0, 2.0));
        assert!(!p.contains(5.0, 2.0));
    }
}
