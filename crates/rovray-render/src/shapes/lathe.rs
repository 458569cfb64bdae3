//! Lathes: a 2-D spline `(r(w), h(w))` rotated about the y axis. Each
//! segment's ray equation is a polynomial in the spline parameter w
//! (degree 2, 4 or 6), solved with POV-Ray's solvers inside the segment's
//! bounding cylinder.

use super::bcyl::BCyl;
use super::spline::{segment, BezierForm, Segment};
use super::{local_unit_ray, normalize, PrimHit, MAX_DISTANCE};
use crate::polysolv::solve_polynomial;
use crate::ray::Ray;
use glam::DVec3;
use rovray_scene::{SplineKind, Transform};

/// Hits closer than this do not count (world units).
const MIN_DEPTH: f64 = 1e-4;

/// A lathe.
#[derive(Clone, Debug)]
pub struct Lathe {
    kind: SplineKind,
    segments: Vec<Segment>,
    bcyl: BCyl,
    radius1: f64,
    radius2: f64,
    height1: f64,
    height2: f64,
    sturm: bool,
    /// Inside CSG every hit is needed; alone the scan may stop early.
    pub in_csg: bool,
}

impl Lathe {
    /// POV-Ray's `Compute_Lathe`.
    pub fn new(kind: SplineKind, points: &[[f64; 2]], sturm: bool) -> Lathe {
        let n = points.len();
        let (count, step) = match kind {
            SplineKind::Linear => (n - 1, 1),
            SplineKind::Quadratic => (n - 2, 1),
            SplineKind::Cubic => (n - 3, 1),
            SplineKind::Bezier => (n / 4, 4),
        };
        let segments: Vec<Segment> = (0..count)
            .map(|j| segment(kind, points, j * step, BezierForm::Lathe))
            .collect();
        let ranges: Vec<(f64, f64, f64, f64)> = segments
            .iter()
            .map(|s| (s.min[0], s.max[0], s.min[1], s.max[1]))
            .collect();
        let fold = |f: fn(&Segment) -> f64, min: bool| {
            segments
                .iter()
                .map(f)
                .fold(if min { f64::INFINITY } else { f64::NEG_INFINITY }, |a, b| {
                    if min {
                        a.min(b)
                    } else {
                        a.max(b)
                    }
                })
        };
        Lathe {
            kind,
            radius1: fold(|s| s.min[0], true),
            radius2: fold(|s| s.max[0], false),
            height1: fold(|s| s.min[1], true),
            height2: fold(|s| s.max[1], false),
            bcyl: BCyl::new(&ranges),
            segments,
            sturm,
            in_csg: false,
        }
    }

    /// Pushes the hits of a world ray (kind = segment index; the curve
    /// parameter is recomputed for the normal).
    pub fn intersect(&self, ray: &Ray, transform: Option<&Transform>, out: &mut Vec<PrimHit>) {
        let (p, d, len) = local_unit_ray(ray, transform);
        let dylen = d.y * len;
        if (d.y >= 0.0 && p.y > self.height2)
            || (d.y <= 0.0 && p.y < self.height1)
            || (d.x >= 0.0 && p.x > self.radius2)
            || (d.x <= 0.0 && p.x < -self.radius2)
        {
            return;
        }
        let mut r0 = (p.x * d.z - p.z * d.x).abs();
        let rr = d.x * d.x + d.z * d.z;
        if rr > 0.0 {
            r0 /= rr.sqrt();
        }
        if r0 > self.radius2 {
            return;
        }
        self.bcyl.with_crossings(p, d, |intervals| {
            if intervals.is_empty() {
                return;
            }
            let m = d.x * p.x + d.z * p.z;
            let dy2 = d.y * d.y;
            let mut best = 2e10;
            for &(entry, j) in intervals {
                if !self.in_csg && entry > best {
                    break;
                }
                let e = &self.segments[j];
                let y0 = e.d[1] - p.y;
                let dxd = e.d[0];
                let tail = y0 * (y0 * rr + 2.0 * d.y * m) + dy2 * (p.x * p.x + p.z * p.z - dxd * dxd);
                let roots = match self.kind {
                    SplineKind::Linear => {
                        let c0 = e.c[1] * e.c[1] * rr - e.c[0] * e.c[0] * dy2;
                        let c1 = 2.0 * (e.c[1] * (y0 * rr + d.y * m) - e.c[0] * dxd * dy2);
                        solve_polynomial(2, &[c0, c1, tail], false, 0.0)
                    }
                    SplineKind::Quadratic => {
                        let c0 = e.b[1] * e.b[1] * rr - e.b[0] * e.b[0] * dy2;
                        let c1 = 2.0 * (e.b[1] * e.c[1] * rr - e.b[0] * e.c[0] * dy2);
                        let c2 = rr * (2.0 * e.b[1] * y0 + e.c[1] * e.c[1]) + 2.0 * e.b[1] * d.y * m
                            - (2.0 * e.b[0] * dxd + e.c[0] * e.c[0]) * dy2;
                        let c3 = 2.0 * (e.c[1] * (y0 * rr + d.y * m) - e.c[0] * dxd * dy2);
                        solve_polynomial(4, &[c0, c1, c2, c3, tail], self.sturm, 0.0)
                    }
                    SplineKind::Cubic | SplineKind::Bezier => {
                        let (ax, ay, bx, by, cx, cy) = (e.a[0], e.a[1], e.b[0], e.b[1], e.c[0], e.c[1]);
                        let dyd = e.d[1];
                        let c0 = ay * ay * rr - ax * ax * dy2;
                        let c1 = 2.0 * (ay * by * rr - ax * bx * dy2);
                        let c2 = (2.0 * ay * cy + by * by) * rr - (2.0 * ax * cx + bx * bx) * dy2;
                        let c3 =
                            2.0 * ((ay * dyd + by * cy - ay * p.y) * rr + ay * d.y * m - (ax * dxd + bx * cx) * dy2);
                        let c4 = (2.0 * by * y0 + cy * cy) * rr + 2.0 * by * d.y * m - (2.0 * bx * dxd + cx * cx) * dy2;
                        let c5 = 2.0 * (cy * (y0 * rr + d.y * m) - cx * dxd * dy2);
                        solve_polynomial(6, &[c0, c1, c2, c3, c4, c5, tail], self.sturm, 0.0)
                    }
                };
                for &w in roots.iter().rev() {
                    if !(0.0..=1.0).contains(&w) {
                        continue;
                    }
                    // A hit at world depth `depth`, `k` along the local ray.
                    let mut push = |depth: f64, k: f64, best: &mut f64| {
                        if depth > MIN_DEPTH && depth < MAX_DISTANCE {
                            out.push(PrimHit {
                                t: depth,
                                kind: j as u32,
                                param: w,
                            });
                            *best = f64::min(*best, k);
                        }
                    };
                    if d.y.abs() > 1e-10 {
                        let k = e.at(1, w) - p.y;
                        push(k / dylen, k / d.y, &mut best);
                    } else {
                        let r = e.at(0, w);
                        let ks = solve_polynomial(2, &[rr, 2.0 * m, p.x * p.x + p.z * p.z - r * r], false, 0.0);
                        for &k in ks.iter().rev() {
                            push(k / len, k, &mut best);
                        }
                    }
                }
            }
        });
    }

    /// Outward normal at world point `p` on segment `kind` at parameter `w`.
    pub fn normal(&self, p: DVec3, kind: u32, w: f64, transform: Option<&Transform>) -> DVec3 {
        let q = transform.map_or(p, |t| t.inverse_point(p));
        let j = kind as usize;
        let e = &self.segments[j];
        let r2 = q.x * q.x + q.z * q.z;
        let n = if r2 > 1e-10 {
            let r = r2.sqrt();
            let dx = e.slope(0, w);
            let dy = e.slope(1, w);
            DVec3::new(dy * q.x, -dx * r, dy * q.z)
        } else {
            DVec3::Y
        };
        match transform {
            Some(t) => normalize(t.normal(n)),
            None => normalize(n),
        }
    }

    /// uv coordinates at world hit `p` on segment `kind` at spline
    /// parameter `w` (POV-Ray's): u the turn around y, v the spline
    /// position, segment by segment from 0 to 1.
    pub fn uv(&self, p: DVec3, kind: u32, w: f64, transform: Option<&Transform>) -> [f64; 2] {
        let q = transform.map_or(p, |t| t.inverse_point(p));
        let v = (w + kind as f64) / self.segments.len() as f64;
        [super::basic::longitude(q.x, q.z), v.min(1.0)]
    }

    /// Inside test at a local point: crossings along the radius.
    pub fn inside_local(&self, q: DVec3) -> bool {
        let r = (q.x * q.x + q.z * q.z).sqrt();
        if q.y < self.height1 || q.y > self.height2 || r < self.radius1 || r > self.radius2 {
            return false;
        }
        let mut count = 0;
        for (j, e) in self.segments.iter().enumerate() {
            let (h1, h2) = self.bcyl.segment_heights(j);
            if q.y < self.bcyl.height(h1) - 1e-10 || q.y > self.bcyl.height(h2) + 1e-10 {
                continue;
            }
            for w in solve_polynomial(3, &[e.a[1], e.b[1], e.c[1], e.d[1] - q.y], self.sturm, 0.0) {
                if (0.0..=1.0).contains(&w) && e.at(0, w) - r >= 0.0 {
                    count += 1;
                }
            }
        }
        count % 2 == 1
    }

    /// Local bounds.
    pub fn local_bounds(&self) -> (DVec3, DVec3) {
        (
            DVec3::new(-self.radius2, self.height1, -self.radius2),
            DVec3::new(self.radius2, self.height2, self.radius2),
        )
    }
}
