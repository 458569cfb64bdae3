//! Prisms: a closed 2-D spline `(x(w), z(w))` swept along y, linearly or
//! conically (the cross-section scaled by the height), with caps; each
//! segment's ray equation is a polynomial in w.

use super::spline::{segment, BezierForm, Segment};
use super::{local_unit_ray, normalize, PrimHit, MAX_DISTANCE};
use crate::polysolv::{solve_polynomial, Roots};
use crate::ray::Ray;
use glam::DVec3;
use rovray_scene::{SplineKind, Transform};

/// Hits closer than this do not count (world units).
const MIN_DEPTH: f64 = 1e-4;
/// Hit kinds of the caps; spline hits are `SEGMENT_BASE + segment`.
const BASE: u32 = 0;
const CAP: u32 = 1;
const SEGMENT_BASE: u32 = 2;

/// One segment with its (sweep-scaled) bounding rectangle.
#[derive(Clone, Debug)]
struct PrismSegment {
    s: Segment,
    rect: [f64; 4],
}

/// A prism.
#[derive(Clone, Debug)]
pub struct Prism {
    kind: SplineKind,
    conic: bool,
    h1: f64,
    h2: f64,
    segments: Vec<PrismSegment>,
    /// Overall rectangle x1, z1, x2, z2 (scaled for conic sweeps).
    rect: [f64; 4],
    /// Overall unscaled rectangle u1, v1, u2, v2.
    uv: [f64; 4],
    closed: bool,
    sturm: bool,
}

fn same(a: [f64; 2], b: [f64; 2]) -> bool {
    (a[0] - b[0]).abs() < 1e-10 && (a[1] - b[1]).abs() < 1e-10
}

/// Whether the ray misses a rectangle in the x/z plane (quick test).
fn misses(p: DVec3, d: DVec3, r: &[f64; 4]) -> bool {
    (d.x >= 0.0 && p.x > r[2]) || (d.x <= 0.0 && p.x < r[0]) || (d.z >= 0.0 && p.z > r[3]) || (d.z <= 0.0 && p.z < r[1])
}

/// POV-Ray's 2-D slab test of cubic segments.
fn test_rectangle(p: DVec3, d: DVec3, r: &[f64; 4]) -> bool {
    let (x1, z1, x2, z2) = (r[0], r[1], r[2], r[3]);
    let (dmin, dmax);
    if d.x.abs() > 1e-10 {
        if d.x > 0.0 {
            dmin = (x1 - p.x) / d.x;
            dmax = (x2 - p.x) / d.x;
            if dmax < 1e-10 {
                return false;
            }
        } else {
            dmax = (x1 - p.x) / d.x;
            if dmax < 1e-10 {
                return false;
            }
            dmin = (x2 - p.x) / d.x;
        }
        if dmin > dmax {
            return false;
        }
    } else {
        if p.x < x1 || p.x > x2 {
            return false;
        }
        dmin = -2e10;
        dmax = 2e10;
    }
    if d.z.abs() > 1e-10 {
        let (tmin, tmax) = if d.z > 0.0 {
            ((z1 - p.z) / d.z, (z2 - p.z) / d.z)
        } else {
            ((z2 - p.z) / d.z, (z1 - p.z) / d.z)
        };
        if tmax < dmax {
            if tmax < 1e-10 {
                return false;
            }
            if tmin > dmin {
                if tmin > tmax {
                    return false;
                }
            } else if dmin > tmax {
                return false;
            }
        } else if tmin > dmin && tmin > dmax {
            return false;
        }
    } else if p.z < z1 || p.z > z2 {
        return false;
    }
    true
}

impl Prism {
    /// POV-Ray's `Compute_Prism` (an empty point list never hits).
    pub fn new(kind: SplineKind, conic: bool, h1: f64, h2: f64, points: &[[f64; 2]], open: bool, sturm: bool) -> Prism {
        let n = points.len();
        let mut segments = Vec::new();
        if n > 0 {
            let mut first = if kind == SplineKind::Linear {
                points[0]
            } else {
                points[1]
            };
            let mut i = 0;
            while i + 1 < n {
                let needed = match kind {
                    SplineKind::Linear => 2,
                    SplineKind::Quadratic => 3,
                    _ => 4,
                };
                if i + needed > n {
                    break;
                }
                let s = segment(kind, points, i, BezierForm::Prism);
                let mut rect = [s.min[0], s.min[1], s.max[0], s.max[1]];
                if conic {
                    let xs = [rect[0] * h1, rect[0] * h2, rect[2] * h1, rect[2] * h2];
                    let zs = [rect[1] * h1, rect[1] * h2, rect[3] * h1, rect[3] * h2];
                    let mn = |v: [f64; 4]| v.iter().copied().fold(f64::INFINITY, f64::min);
                    let mx = |v: [f64; 4]| v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                    rect = [mn(xs), mn(zs), mx(xs), mx(zs)];
                }
                segments.push(PrismSegment { s, rect });
                match kind {
                    SplineKind::Linear => {
                        if same(points[i + 1], first) {
                            i += 1;
                            if i + 1 < n {
                                first = points[i + 1];
                            }
                        }
                    }
                    SplineKind::Quadratic => {
                        if i + 2 < n && same(points[i + 2], first) {
                            i += 2;
                            if i + 2 < n {
                                first = points[i + 2];
                            }
                        }
                    }
                    SplineKind::Cubic => {
                        if i + 2 < n && same(points[i + 2], first) {
                            i += 3;
                            if i + 2 < n {
                                first = points[i + 2];
                            }
                        }
                    }
                    SplineKind::Bezier => i += 3,
                }
                i += 1;
            }
        }
        let fold = |f: &dyn Fn(&PrismSegment) -> f64, min: bool| {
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
        let uv = [
            fold(&|s| s.s.min[0], true),
            fold(&|s| s.s.min[1], true),
            fold(&|s| s.s.max[0], false),
            fold(&|s| s.s.max[1], false),
        ];
        let rect = [
            fold(&|s| s.rect[0], true),
            fold(&|s| s.rect[1], true),
            fold(&|s| s.rect[2], false),
            fold(&|s| s.rect[3], false),
        ];
        Prism {
            kind,
            conic,
            h1,
            h2,
            segments,
            rect,
            uv,
            closed: !open,
            sturm,
        }
    }

    /// Whether `(u, v)` is inside the cross-section (crossings along +u).
    fn in_curve(&self, u: f64, v: f64) -> bool {
        let [u1, v1, u2, v2] = self.uv;
        if u < u1 || u > u2 || v < v1 || v > v2 {
            return false;
        }
        let mut count = 0;
        for seg in &self.segments {
            let s = &seg.s;
            if v < s.min[1] || v > s.max[1] || u > s.max[0] {
                continue;
            }
            for w in solve_polynomial(3, &[s.a[1], s.b[1], s.c[1], s.d[1] - v], self.sturm, 0.0) {
                if (0.0..=1.0).contains(&w) && s.at(0, w) - u >= 0.0 {
                    count += 1;
                }
            }
        }
        count % 2 == 1
    }

    /// Pushes the hits of a world ray.
    pub fn intersect(&self, ray: &Ray, transform: Option<&Transform>, out: &mut Vec<PrimHit>) {
        if self.segments.is_empty() {
            return;
        }
        let (p, d, len) = local_unit_ray(ray, transform);
        if misses(p, d, &self.rect) {
            return;
        }
        let push = |k: f64, kind: u32, w: f64, out: &mut Vec<PrimHit>| {
            let depth = k / len;
            if depth > MIN_DEPTH && depth < MAX_DISTANCE {
                out.push(PrimHit {
                    t: depth,
                    kind,
                    param: w,
                });
            }
        };
        if d.y.abs() < 1e-10 {
            if p.y < self.h1 || p.y > self.h2 {
                return;
            }
        } else if self.closed {
            for (h, kind) in [(self.h2, CAP), (self.h1, BASE)] {
                if self.conic && h.abs() <= 1e-10 {
                    continue;
                }
                let k = (h - p.y) / d.y;
                if k > 1e-4 && k < 1e7 {
                    let (mut u, mut v) = (p.x + k * d.x, p.z + k * d.z);
                    if self.conic {
                        u /= h;
                        v /= h;
                    }
                    if self.in_curve(u, v) {
                        push(k, kind, 0.0, out);
                    }
                }
            }
        }
        if d.x.abs() <= 1e-10 && d.z.abs() <= 1e-10 {
            return;
        }
        let (k1, k2, k3) = (p.z * d.y - p.y * d.z, p.y * d.x - p.x * d.y, p.x * d.z - p.z * d.x);
        for (j, seg) in self.segments.iter().enumerate() {
            if misses(p, d, &seg.rect) {
                continue;
            }
            let s = &seg.s;
            let roots = if !self.conic {
                let tail = d.z * (s.d[0] - p.x) - d.x * (s.d[1] - p.z);
                match self.kind {
                    SplineKind::Linear => {
                        let a = s.c[0] * d.z - s.c[1] * d.x;
                        if a.abs() > 1e-10 {
                            Roots::of(&[-tail / a])
                        } else {
                            Roots::new()
                        }
                    }
                    SplineKind::Quadratic => solve_polynomial(
                        2,
                        &[s.b[0] * d.z - s.b[1] * d.x, s.c[0] * d.z - s.c[1] * d.x, tail],
                        false,
                        0.0,
                    ),
                    _ => {
                        if !test_rectangle(p, d, &seg.rect) {
                            continue;
                        }
                        solve_polynomial(
                            3,
                            &[
                                s.a[0] * d.z - s.a[1] * d.x,
                                s.b[0] * d.z - s.b[1] * d.x,
                                s.c[0] * d.z - s.c[1] * d.x,
                                tail,
                            ],
                            self.sturm,
                            0.0,
                        )
                    }
                }
            } else {
                let tail = s.d[0] * k1 + s.d[1] * k2 + k3;
                match self.kind {
                    SplineKind::Linear => {
                        let a = s.c[0] * k1 + s.c[1] * k2;
                        if a.abs() > 1e-10 {
                            Roots::of(&[-tail / a])
                        } else {
                            Roots::new()
                        }
                    }
                    SplineKind::Quadratic => solve_polynomial(
                        2,
                        &[s.b[0] * k1 + s.b[1] * k2, s.c[0] * k1 + s.c[1] * k2, tail],
                        false,
                        0.0,
                    ),
                    _ => solve_polynomial(
                        3,
                        &[
                            s.a[0] * k1 + s.a[1] * k2,
                            s.b[0] * k1 + s.b[1] * k2,
                            s.c[0] * k1 + s.c[1] * k2,
                            tail,
                        ],
                        self.sturm,
                        0.0,
                    ),
                }
            };
            for &w in roots.iter().rev() {
                if !(0.0..=1.0).contains(&w) {
                    continue;
                }
                let k = if !self.conic {
                    if d.x.abs() > 1e-10 {
                        (s.at(0, w) - p.x) / d.x
                    } else {
                        (s.at(1, w) - p.z) / d.z
                    }
                } else {
                    let kx = s.at(0, w);
                    let hden = d.x - kx * d.y;
                    if hden.abs() > 1e-10 {
                        (kx * p.y - p.x) / hden
                    } else {
                        let ky = s.at(1, w);
                        let hden = d.z - ky * d.y;
                        if hden.abs() > 1e-10 {
                            (ky * p.y - p.z) / hden
                        } else {
                            continue;
                        }
                    }
                };
                let h = p.y + k * d.y;
                if h >= self.h1 && h <= self.h2 {
                    push(k, SEGMENT_BASE + j as u32, w, out);
                }
            }
        }
    }

    /// Outward normal at world point `p` (spline parameter `w`).
    pub fn normal(&self, p: DVec3, kind: u32, w: f64, transform: Option<&Transform>) -> DVec3 {
        let n = if kind < SEGMENT_BASE {
            DVec3::Y
        } else {
            let s = &self.segments[(kind - SEGMENT_BASE) as usize].s;
            let q = transform.map_or(p, |t| t.inverse_point(p));
            let (dx, dz) = (s.slope(0, w), s.slope(1, w));
            if !self.conic {
                DVec3::new(dz, 0.0, -dx)
            } else if q.y.abs() > 1e-10 {
                let (nx, nz) = (dz, -dx);
                DVec3::new(nx, -(q.x * nx + q.z * nz) / q.y, nz)
            } else {
                DVec3::Y
            }
        };
        match transform {
            Some(t) => normalize(t.normal(n)),
            None => normalize(n),
        }
    }

    /// Inside test at a local point.
    pub fn inside_local(&self, q: DVec3) -> bool {
        if self.segments.is_empty() || q.y < self.h1 || q.y > self.h2 {
            return false;
        }
        if self.conic {
            if q.y.abs() <= 1e-10 {
                return false;
            }
            return self.in_curve(q.x / q.y, q.z / q.y);
        }
        self.in_curve(q.x, q.z)
    }

    /// Local bounds.
    pub fn local_bounds(&self) -> (DVec3, DVec3) {
        (
            DVec3::new(self.rect[0], self.h1, self.rect[1]),
            DVec3::new(self.rect[2], self.h2, self.rect[3]),
        )
    }
}
