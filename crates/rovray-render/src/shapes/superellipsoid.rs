//! Superellipsoids: the unit shape `|x|^(2/e) … ` sampled along the ray
//! between the planes of symmetry and refined by POV-Ray's secant and
//! Newton-like searches.

use super::{local_unit_ray, normalize, PrimHit, MAX_DISTANCE};
use crate::ray::Ray;
use glam::DVec3;
use rovray_scene::Transform;

/// A superellipsoid with exponents `(2/e, e/n, 2/n)`.
#[derive(Clone, Debug)]
pub struct Superellipsoid {
    power: [f64; 3],
    /// Inside CSG every hit is needed; alone the first one ends the scan.
    pub in_csg: bool,
}

/// Hits closer than this do not count (world units).
const MIN_DEPTH: f64 = 1e-4;
/// Half-size of the clipping box around the unit shape.
const CLIP: f64 = 1.01;

/// `x^p` with POV-Ray's shortcuts for small integer powers.
fn pw(x: f64, p: f64) -> f64 {
    if p == (p as i64) as f64 {
        match p as i64 {
            0 => 1.0,
            1 => x,
            2 => x * x,
            3 => x * x * x,
            4 => {
                let b = x * x;
                b * b
            }
            5 => {
                let b = x * x;
                b * b * x
            }
            6 => {
                let b = x * x;
                b * b * b
            }
            _ => x.powf(p),
        }
    } else {
        x.powf(p)
    }
}

/// POV-Ray's stable form of `(x^p + y^p)^(1/p)`.
fn g(x: f64, y: f64, p: f64) -> f64 {
    if x > y {
        let mut r = 1.0 + pw(y / x, p);
        if r != 1.0 {
            r = pw(r, 1.0 / p);
        }
        r * x
    } else if y != 0.0 {
        let mut r = 1.0 + pw(x / y, p);
        if r != 1.0 {
            r = pw(r, 1.0 / p);
        }
        r * y
    } else {
        0.0
    }
}

/// The 9 planes of symmetry between which the field is sampled.
const PLANES: [DVec3; 9] = [
    DVec3::new(1.0, 1.0, 0.0),
    DVec3::new(1.0, -1.0, 0.0),
    DVec3::new(1.0, 0.0, 1.0),
    DVec3::new(1.0, 0.0, -1.0),
    DVec3::new(0.0, 1.0, 1.0),
    DVec3::new(0.0, 1.0, -1.0),
    DVec3::new(1.0, 0.0, 0.0),
    DVec3::new(0.0, 1.0, 0.0),
    DVec3::new(0.0, 0.0, 1.0),
];

impl Superellipsoid {
    /// From the written exponents.
    pub fn new(e: f64, n: f64) -> Self {
        Superellipsoid {
            power: [2.0 / e, e / n, 2.0 / n],
            in_csg: false,
        }
    }

    /// The field: negative inside, 0 on the surface.
    fn field(&self, p: DVec3) -> f64 {
        g(g(p.x.abs(), p.y.abs(), self.power[0]), p.z.abs(), self.power[2]) - 1.0
    }

    /// Entry and exit of the local ray through the clipping box.
    fn clip(p: DVec3, d: DVec3) -> Option<(f64, f64)> {
        let (mut t1, mut t2);
        if d.x.abs() > 1e-10 {
            if d.x > 1e-10 {
                t1 = (-CLIP - p.x) / d.x;
                t2 = (CLIP - p.x) / d.x;
                if t2 < 1e-10 {
                    return None;
                }
            } else {
                t2 = (-CLIP - p.x) / d.x;
                if t2 < 1e-10 {
                    return None;
                }
                t1 = (CLIP - p.x) / d.x;
            }
            if t1 > t2 {
                return None;
            }
        } else {
            if p.x < -CLIP || p.x > CLIP {
                return None;
            }
            t1 = -2e10;
            t2 = 2e10;
        }
        for k in [1, 2] {
            if d[k].abs() > 1e-10 {
                let (tmin, tmax) = if d[k] > 1e-10 {
                    ((-CLIP - p[k]) / d[k], (CLIP - p[k]) / d[k])
                } else {
                    ((CLIP - p[k]) / d[k], (-CLIP - p[k]) / d[k])
                };
                if tmax < t2 {
                    if tmax < 1e-10 {
                        return None;
                    }
                    if tmin > t1 {
                        if tmin > tmax {
                            return None;
                        }
                        t1 = tmin;
                    } else if t1 > tmax {
                        return None;
                    }
                    t2 = tmax;
                } else if tmin > t1 {
                    if tmin > t2 {
                        return None;
                    }
                    t1 = tmin;
                }
            } else if p[k] < -CLIP || p[k] > CLIP {
                return None;
            }
        }
        Some((t1, t2))
    }

    /// Secant and bisection between a sign change.
    fn solve_hit1(&self, mut v0: f64, mut p0: DVec3, mut v1: f64, mut p1: DVec3) -> DVec3 {
        for _ in 0..20 {
            if v0.abs() < 1e-10 {
                return p0;
            }
            if v1.abs() < 1e-10 {
                return p1;
            }
            let x = v0.abs() / (v1 - v0).abs();
            let p2 = p0 + (p1 - p0) * x;
            let v2 = self.field(p2);
            let p3 = p0 + (p1 - p0) * 0.5;
            let v3 = self.field(p3);
            if v2 * v3 < 0.0 {
                (p0, v0, p1, v1) = (p2, v2, p3, v3);
            } else if v2.abs() < v3.abs() {
                if v0 * v2 < 0.0 {
                    (p1, v1) = (p2, v2);
                } else {
                    (p0, v0) = (p2, v2);
                }
            } else if v0 * v3 < 0.0 {
                (p1, v1) = (p3, v3);
            } else {
                (p0, v0) = (p3, v3);
            }
        }
        if v0.abs() < v1.abs() {
            p0
        } else {
            p1
        }
    }

    /// Newton-like march between samples of equal sign.
    fn check_hit2(&self, p: DVec3, d: DVec3, t0: f64, p0: DVec3, v0: f64, t1: f64) -> Option<f64> {
        let mut v0 = v0;
        let mut dt0 = t0;
        let mut dt1 = t0 + 1e-4 * (t1 - t0);
        let maxdelta = t1 - t0;
        let mut i = 0;
        while dt0 < t1 && i < 20 {
            i += 1;
            let p1 = p + d * dt1;
            let v1 = self.field(p1);
            if v0 * v1 < 0.0 {
                let q = self.solve_hit1(v0, p0, v1, p1);
                return Some((q - p).length());
            } else if v1.abs() < 1e-10 {
                return Some(dt1);
            } else if (v0 > 0.0 && v1 > v0) || (v0 < 0.0 && v1 < v0) || v1 == v0 {
                return None;
            }
            let delta = v1 * (dt1 - dt0) / (v1 - v0);
            if delta.abs() > maxdelta {
                return None;
            }
            v0 = v1;
            dt0 = dt1;
            dt1 -= delta;
        }
        None
    }

    /// Pushes the hits of a world ray; `all` keeps scanning after the
    /// first hit (inside CSG).
    pub fn intersect(&self, ray: &Ray, transform: Option<&Transform>, all: bool, out: &mut Vec<PrimHit>) {
        let (p, d, len) = local_unit_ray(ray, transform);
        let Some((mut t1, t2)) = Self::clip(p, d) else {
            return;
        };
        if t2 < 1e-4 {
            return;
        }
        if t1 < 1e-4 {
            t1 = 1e-4;
        }
        // The two clip distances and at most one per plane.
        let mut buf = [0.0f64; 2 + PLANES.len()];
        buf[0] = t1;
        buf[1] = t2;
        let mut count = 2;
        let w = 1e-10 * (t2 - t1);
        let (lo, hi) = (t1 - w, t2 + w);
        for n in PLANES {
            let dn = d.dot(n);
            if dn.abs() < 1e-10 {
                continue;
            }
            let t = (0.0 - (p.x * n.x + p.y * n.y + p.z * n.z)) / dn;
            if t >= lo && t <= hi {
                buf[count] = t;
                count += 1;
            }
        }
        let dists = &mut buf[..count];
        dists.sort_by(f64::total_cmp);
        if dists.len() <= 1 {
            return;
        }
        let insert = |depth: f64, out: &mut Vec<PrimHit>| -> bool {
            if depth > MIN_DEPTH && depth < MAX_DISTANCE {
                out.push(PrimHit {
                    t: depth,
                    kind: 0,
                    param: 0.0,
                });
                true
            } else {
                false
            }
        };
        let mut p0 = p + d * dists[0];
        let mut v0 = self.field(p0);
        if v0.abs() < 1e-10 && insert(dists[0] / len, out) && !all {
            return;
        }
        for i in 1..dists.len() {
            let p1 = p + d * dists[i];
            let v1 = self.field(p1);
            if v1.abs() < 1e-10 {
                if insert(dists[i] / len, out) && !all {
                    return;
                }
            } else if v0 * v1 < 0.0 {
                let q = self.solve_hit1(v0, p0, v1, p1);
                let t = (q - p).length();
                if insert(t / len, out) && !all {
                    return;
                }
            } else if let Some(t) = self.check_hit2(p, d, dists[i - 1], p0, v0, dists[i]) {
                if !insert(t / len, out) {
                    break;
                }
                if !all {
                    return;
                }
            }
            v0 = v1;
            p0 = p1;
        }
    }

    /// Outward normal at world point `p`.
    pub fn normal(&self, p: DVec3, transform: Option<&Transform>) -> DVec3 {
        let mut q = transform.map_or(p, |t| t.inverse_point(p));
        let e = self.power;
        let mut z2n = 0.0;
        if q.z != 0.0 {
            z2n = pw(q.z.abs(), e[2]);
            q.z = z2n / q.z;
        }
        let mut r = 0.0;
        if q.x.abs() > q.y.abs() {
            r = pw((q.y / q.x).abs(), e[0]);
            let qx = q.x;
            q.x = (1.0 - z2n) / qx;
            q.y = if q.y != 0.0 { (1.0 - z2n) * r / q.y } else { 0.0 };
        } else if q.y != 0.0 {
            r = pw((q.x / q.y).abs(), e[0]);
            q.x = if q.x != 0.0 { (1.0 - z2n) * r / q.x } else { 0.0 };
            q.y = (1.0 - z2n) / q.y;
        }
        if q.z != 0.0 {
            q.z *= 1.0 + r;
        }
        match transform {
            Some(t) => normalize(t.normal(q)),
            None => normalize(q),
        }
    }

    /// Inside test at a local point.
    pub fn inside_local(&self, p: DVec3) -> bool {
        self.field(p) < 1e-10
    }

    /// Local bounds.
    pub fn local_bounds(&self) -> (DVec3, DVec3) {
        (DVec3::splat(-1.0001), DVec3::splat(1.0001))
    }
}
