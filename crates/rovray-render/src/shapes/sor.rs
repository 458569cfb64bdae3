//! Surfaces of revolution: per segment `r² = f(h)`, a cubic in the height
//! fitted through four points (POV-Ray's matrix inversion included), so a
//! ray meets each segment where a cubic in the ray parameter vanishes.

use super::bcyl::BCyl;
use super::{local_unit_ray, normalize, PrimHit, MAX_DISTANCE};
use crate::polysolv::solve_polynomial;
use crate::ray::Ray;
use glam::DVec3;
use rovray_scene::Transform;

/// Hits closer than this do not count (world units).
const MIN_DEPTH: f64 = 1e-4;
/// Hit kinds of the caps.
const BASE: u32 = 1;
const CAP: u32 = 2;
/// Segment indices start here in the kind of curve hits.
const SEGMENT_BASE: u32 = 3;

/// `r² = a h³ + b h² + c h + d` of one segment.
#[derive(Clone, Copy, Debug)]
struct Cubic {
    a: f64,
    b: f64,
    c: f64,
    d: f64,
}

impl Cubic {
    fn at(&self, h: f64) -> f64 {
        h * (h * (self.a * h + self.b) + self.c) + self.d
    }
}

/// A surface of revolution.
#[derive(Clone, Debug)]
pub struct Sor {
    segments: Vec<Cubic>,
    bcyl: BCyl,
    radius2: f64,
    height1: f64,
    height2: f64,
    base_r2: f64,
    cap_r2: f64,
    closed: bool,
    sturm: bool,
    /// Inside CSG every hit is needed.
    pub in_csg: bool,
}

/// POV-Ray's 4×4 inverse by cofactors (`MInvers`).
fn invert(m: [[f64; 4]; 4]) -> [[f64; 4]; 4] {
    let minor = |i: usize, j: usize| {
        let rows: Vec<usize> = (0..4).filter(|&r| r != i).collect();
        let cols: Vec<usize> = (0..4).filter(|&c| c != j).collect();
        let (a, b, c) = (rows[0], rows[1], rows[2]);
        let (p, q, r) = (cols[0], cols[1], cols[2]);
        m[a][p] * m[b][q] * m[c][r] + m[a][q] * m[b][r] * m[c][p] + m[a][r] * m[b][p] * m[c][q]
            - m[c][p] * m[b][q] * m[a][r]
            - m[c][q] * m[b][r] * m[a][p]
            - m[c][r] * m[b][p] * m[a][q]
    };
    let det = m[0][0] * minor(0, 0) - m[0][1] * minor(0, 1) + m[0][2] * minor(0, 2) - m[0][3] * minor(0, 3);
    let mut r = [[0.0; 4]; 4];
    for (i, row) in r.iter_mut().enumerate() {
        for (j, x) in row.iter_mut().enumerate() {
            let sign = if (i + j) % 2 == 0 { 1.0 } else { -1.0 };
            *x = sign * minor(j, i) / det;
        }
    }
    r
}

impl Sor {
    /// POV-Ray's `Compute_Sor` (points checked by the parser).
    pub fn new(points: &[[f64; 2]], open: bool, sturm: bool) -> Sor {
        let n = points.len();
        let mut segments = Vec::with_capacity(n - 3);
        let mut ranges = Vec::with_capacity(n - 3);
        for i in 0..n - 3 {
            let q = &points[i..i + 4];
            let (w1, w2) = (q[1][1], q[2][1]);
            let k = [
                q[1][0] * q[1][0],
                q[2][0] * q[2][0],
                (q[2][0] - q[0][0]) / (q[2][1] - q[0][1]) * 2.0 * q[1][0],
                (q[3][0] - q[1][0]) / (q[3][1] - q[1][1]) * 2.0 * q[2][0],
            ];
            let m = [
                [w1 * w1 * w1, w1 * w1, w1, 1.0],
                [w2 * w2 * w2, w2 * w2, w2, 1.0],
                [3.0 * w1 * w1, 2.0 * w1, 1.0, 0.0],
                [3.0 * w2 * w2, 2.0 * w2, 1.0, 0.0],
            ];
            let mi = invert(m);
            let coef = |r: usize| {
                let v = k[0] * mi[r][0] + k[1] * mi[r][1] + k[2] * mi[r][2] + k[3] * mi[r][3];
                if v.abs() < 1e-10 {
                    0.0
                } else {
                    v
                }
            };
            let c = Cubic {
                a: coef(0),
                b: coef(1),
                c: coef(2),
                d: coef(3),
            };
            let mut x = [q[1][0], q[2][0], q[1][0], q[2][0]];
            let roots = solve_polynomial(2, &[3.0 * c.a, 2.0 * c.b, c.c], false, 0.0);
            for (ix, &h) in roots.iter().enumerate().take(2) {
                if h >= w1 && h <= w2 {
                    x[ix] = c.at(h).sqrt();
                }
            }
            let mn = |a: f64, b: f64| if b < a { b } else { a };
            let mx = |a: f64, b: f64| if a < b { b } else { a };
            let r1 = mn(mn(x[0], x[1]), mn(x[2], x[3]));
            let r2 = mx(mx(x[0], x[1]), mx(x[2], x[3]));
            ranges.push((r1, r2, w1, w2));
            segments.push(c);
        }
        let radius2 = ranges.iter().map(|r| r.1).fold(f64::NEG_INFINITY, f64::max);
        let height1 = ranges.iter().map(|r| r.2).fold(f64::INFINITY, f64::min);
        let height2 = ranges.iter().map(|r| r.3).fold(f64::NEG_INFINITY, f64::max);
        let last = segments[segments.len() - 1];
        let first = segments[0];
        Sor {
            cap_r2: last.at(ranges[ranges.len() - 1].3).max(0.0),
            base_r2: first.at(ranges[0].2).max(0.0),
            bcyl: BCyl::new(&ranges),
            segments,
            radius2,
            height1,
            height2,
            closed: !open,
            sturm,
            in_csg: false,
        }
    }

    /// Pushes the hits of a world ray.
    pub fn intersect(&self, ray: &Ray, transform: Option<&Transform>, out: &mut Vec<PrimHit>) {
        let (p, d, len) = local_unit_ray(ray, transform);
        if (d.y >= 0.0 && p.y > self.height2)
            || (d.y <= 0.0 && p.y < self.height1)
            || (d.x >= 0.0 && p.x > self.radius2)
            || (d.x <= 0.0 && p.x < -self.radius2)
        {
            return;
        }
        let mut r0 = p.x * d.z - p.z * d.x;
        let a = d.x * d.x + d.z * d.z;
        if a > 0.0 {
            r0 /= a.sqrt();
        }
        if r0 > self.radius2 {
            return;
        }
        let mut best = 2e10;
        let push = |k: f64, kind: u32, best: &mut f64, out: &mut Vec<PrimHit>| {
            let depth = k / len;
            if depth > MIN_DEPTH && depth < MAX_DISTANCE {
                out.push(PrimHit {
                    t: depth,
                    kind,
                    param: 0.0,
                });
                *best = f64::min(*best, k);
            }
        };
        if self.closed && d.y.abs() > 1e-10 {
            for (h, r2, kind) in [(self.height1, self.base_r2, BASE), (self.height2, self.cap_r2, CAP)] {
                if r2 > 1e-4 {
                    let k = (h - p.y) / d.y;
                    let u = p.x + k * d.x;
                    let v = p.z + k * d.z;
                    if u * u + v * v <= r2 {
                        push(k, kind, &mut best, out);
                    }
                }
            }
        }
        self.bcyl.with_crossings(p, d, |intervals| {
            for &(entry, j) in intervals {
                if !self.in_csg && entry > best {
                    break;
                }
                let e = &self.segments[j];
                let x0 = e.a * d.y * d.y * d.y;
                let x1 = d.y * d.y * (3.0 * e.a * p.y + e.b) - a;
                let x2 = d.y * (p.y * (3.0 * e.a * p.y + 2.0 * e.b) + e.c) - 2.0 * (p.x * d.x + p.z * d.z);
                let x3 = p.y * (p.y * (e.a * p.y + e.b) + e.c) + e.d - p.x * p.x - p.z * p.z;
                let roots = solve_polynomial(3, &[x0, x1, x2, x3], self.sturm, 0.0);
                let (h1, h2) = self.bcyl.segment_heights(j);
                for &k in roots.iter().rev() {
                    let h = p.y + k * d.y;
                    if h >= self.bcyl.height(h1) && h <= self.bcyl.height(h2) {
                        push(k, SEGMENT_BASE + j as u32, &mut best, out);
                    }
                }
            }
        });
    }

    /// Outward normal at world point `p`.
    pub fn normal(&self, p: DVec3, kind: u32, transform: Option<&Transform>) -> DVec3 {
        let n = match kind {
            BASE => DVec3::new(0.0, -1.0, 0.0),
            CAP => DVec3::Y,
            _ => {
                let q = transform.map_or(p, |t| t.inverse_point(p));
                let e = &self.segments[(kind - SEGMENT_BASE) as usize];
                DVec3::new(q.x, -0.5 * (q.y * (3.0 * e.a * q.y + 2.0 * e.b) + e.c), q.z)
            }
        };
        match transform {
            Some(t) => normalize(t.normal(n)),
            None => normalize(n),
        }
    }

    /// uv coordinates at world hit `p` (POV-Ray's): u the turn around y;
    /// v the height within the hit segment, each segment taking an equal
    /// share of 0 to 1; on the base -1 to 0 and on the cap 1 to 2 from the
    /// rim inwards.
    pub fn uv(&self, p: DVec3, kind: u32, transform: Option<&Transform>) -> [f64; 2] {
        let q = transform.map_or(p, |t| t.inverse_point(p));
        let r = (q.x * q.x + q.z * q.z).sqrt();
        let v = match kind {
            BASE => r / self.base_r2.sqrt() - 1.0,
            CAP => 2.0 - r / self.cap_r2.sqrt(),
            _ => {
                let j = (kind - SEGMENT_BASE) as usize;
                let (h1, h2) = self.bcyl.segment_heights(j);
                let (lo, hi) = (self.bcyl.height(h1), self.bcyl.height(h2));
                let share = 1.0 / self.segments.len() as f64;
                (q.y - lo) / (hi - lo) * share + j as f64 * share
            }
        };
        [super::basic::longitude(q.x, q.z), v]
    }

    /// Inside test at a local point.
    pub fn inside_local(&self, q: DVec3) -> bool {
        let r2 = q.x * q.x + q.z * q.z;
        if q.y < self.height1 || q.y > self.height2 || r2 > self.radius2 * self.radius2 {
            return false;
        }
        for (j, e) in self.segments.iter().enumerate() {
            let (h1, h2) = self.bcyl.segment_heights(j);
            if q.y >= self.bcyl.height(h1) && q.y <= self.bcyl.height(h2) {
                return r2 <= e.at(q.y);
            }
        }
        false
    }

    /// Local bounds.
    pub fn local_bounds(&self) -> (DVec3, DVec3) {
        (
            DVec3::new(-self.radius2, self.height1, -self.radius2),
            DVec3::new(self.radius2, self.height2, self.radius2),
        )
    }
}
