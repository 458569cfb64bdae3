//! Quadrics, intersected in world space with their (transformed) coefficients.

use super::{PrimHit, DEPTH_TOLERANCE, MAX_DISTANCE};
use crate::ray::Ray;
use glam::DVec3;

/// `a x² + b y² + c z² + d xy + e xz + f yz + g x + h y + i z + j`.
#[derive(Clone, Debug)]
pub struct Quadric {
    /// Coefficients in that order.
    pub c: [f64; 10],
}

impl Quadric {
    /// Pushes the hits of a world ray.
    pub fn intersect(&self, ray: &Ray, out: &mut Vec<PrimHit>) {
        let [a2x, a2y, a2z, axy, axz, ayz, ax, ay, az, a0] = self.c;
        let (o, d) = (ray.origin, ray.direction);
        let a = d.x * (a2x * d.x + axy * d.y + axz * d.z) + d.y * (a2y * d.y + ayz * d.z) + d.z * a2z * d.z;
        let b = d.x * (a2x * o.x + 0.5 * (axy * o.y + axz * o.z + ax))
            + d.y * (a2y * o.y + 0.5 * (axy * o.x + ayz * o.z + ay))
            + d.z * (a2z * o.z + 0.5 * (axz * o.x + ayz * o.y + az));
        let c = o.x * (a2x * o.x + axy * o.y + axz * o.z + ax)
            + o.y * (a2y * o.y + ayz * o.z + ay)
            + o.z * (a2z * o.z + az)
            + a0;
        let mut keep = |t: f64| {
            if t > DEPTH_TOLERANCE && t < MAX_DISTANCE {
                out.push(PrimHit { t, kind: 0, param: 0.0 });
            }
        };
        if a != 0.0 {
            let disc = b * b - a * c;
            if disc <= 0.0 {
                return;
            }
            let s = disc.sqrt();
            keep((-b + s) / a);
            keep((-b - s) / a);
        } else if b != 0.0 {
            keep((-0.5 * c) / b);
        }
    }

    /// Gradient normal at world point `p`.
    pub fn normal(&self, p: DVec3) -> DVec3 {
        let [a2x, a2y, a2z, axy, axz, ayz, ax, ay, az, _] = self.c;
        let n = DVec3::new(
            2.0 * a2x * p.x + axy * p.y + axz * p.z + ax,
            axy * p.x + 2.0 * a2y * p.y + ayz * p.z + ay,
            axz * p.x + ayz * p.y + 2.0 * a2z * p.z + az,
        );
        let len = n.length();
        if len == 0.0 {
            DVec3::X
        } else {
            n * (1.0 / len)
        }
    }

    /// Inside test (world space; `inverse` negates the coefficients).
    pub fn inside(&self, p: DVec3) -> bool {
        let [a2x, a2y, a2z, axy, axz, ayz, ax, ay, az, a0] = self.c;
        p.x * (a2x * p.x + axy * p.y + ax)
            + p.y * (a2y * p.y + ayz * p.z + ay)
            + p.z * (a2z * p.z + axz * p.x + az)
            + a0
            <= 0.0
    }
}

/// Boxes larger than this along any axis count as unbounded (POV-Ray's
/// `CRITICAL_LENGTH`).
pub const CRITICAL_LENGTH: f64 = 1e6;

impl Quadric {
    /// The box POV-Ray gives a clipped quadric: the clip box `(lo, hi)`,
    /// narrowed by the quadric's own extent where its coefficients are in
    /// a normal form (ellipsoid, cylinders, cones, hyperboloids and
    /// paraboloids along an axis). None when the result is too large to
    /// be useful.
    pub fn clip_bounds(&self, lo: DVec3, hi: DVec3) -> Option<(DVec3, DVec3)> {
        let zero = |v: f64| if v.abs() < super::EPSILON { 0.0 } else { v };
        let [a, e, h, bxy, cxz, fyz, dx, gy, iz, j] = self.c.map(zero);
        let (b, c, f) = (bxy / 2.0, cxz / 2.0, fyz / 2.0);
        let (mut d, mut g, mut i, mut j) = (dx / 2.0, gy / 2.0, iz / 2.0, j);
        let limit = |lo: DVec3, hi: DVec3| {
            let size = hi - lo;
            (size.max_element() <= CRITICAL_LENGTH).then_some((lo, hi))
        };
        if b != 0.0 || c != 0.0 || f != 0.0 {
            return limit(lo, hi);
        }
        // Move a linear term's centre to the origin.
        let centre = |sq: f64, lin: f64| {
            if sq != 0.0 {
                -lin / sq
            } else if lin != 0.0 {
                -j / (2.0 * lin)
            } else {
                0.0
            }
        };
        let t1 = if d != 0.0 || g != 0.0 || i != 0.0 {
            let t = DVec3::new(centre(a, d), centre(e, g), centre(h, i));
            d += a * t.x;
            g += e * t.y;
            i += h * t.z;
            j -= t.x * (a * t.x - 2.0 * d) + t.y * (e * t.y - 2.0 * g) + t.z * (h * t.z - 2.0 * i);
            t
        } else {
            DVec3::ZERO
        };
        let (clo, chi) = (lo - t1, hi - t1);
        let (mut a, mut e, mut h) = (a, e, h);
        if a < 0.0 {
            a = -a;
            d = -d;
            e = -e;
            g = -g;
            h = -h;
            i = -i;
            j = -j;
        }
        let huge = 1e10;
        let mut nlo = DVec3::splat(-huge);
        let mut nhi = DVec3::splat(huge);
        fn set(lo: &mut DVec3, hi: &mut DVec3, axis: usize, r: f64) {
            lo[axis] = -r;
            hi[axis] = r;
        }
        // Radii across a cone or hyperboloid at the clip box's two ends.
        let across = |v0: f64, v1: f64, r: &dyn Fn(f64) -> f64| r(v0).max(r(v1));
        if a > 0.0 && e > 0.0 && h > 0.0 && j < 0.0 {
            set(&mut nlo, &mut nhi, 0, (-j / a).sqrt());
            set(&mut nlo, &mut nhi, 1, (-j / e).sqrt());
            set(&mut nlo, &mut nhi, 2, (-j / h).sqrt());
        }
        if a == 0.0 && e > 0.0 && h > 0.0 && j < 0.0 {
            set(&mut nlo, &mut nhi, 1, (-j / e).sqrt());
            set(&mut nlo, &mut nhi, 2, (-j / h).sqrt());
        }
        if a > 0.0 && e == 0.0 && h > 0.0 && j < 0.0 {
            set(&mut nlo, &mut nhi, 0, (-j / a).sqrt());
            set(&mut nlo, &mut nhi, 2, (-j / h).sqrt());
        }
        if a > 0.0 && e > 0.0 && h == 0.0 && j < 0.0 {
            set(&mut nlo, &mut nhi, 0, (-j / a).sqrt());
            set(&mut nlo, &mut nhi, 1, (-j / e).sqrt());
        }
        if a > 0.0 && e < 0.0 && h < 0.0 && j == 0.0 {
            let (ra, rb, rc) = ((1.0 / a).sqrt(), (-1.0 / e).sqrt(), (-1.0 / h).sqrt());
            set(&mut nlo, &mut nhi, 1, across(clo.x, chi.x, &|x| (x * rb / ra).abs()));
            set(&mut nlo, &mut nhi, 2, across(clo.x, chi.x, &|x| (x * rc / ra).abs()));
        }
        if a > 0.0 && e < 0.0 && h > 0.0 && j == 0.0 {
            let (ra, rb, rc) = ((1.0 / a).sqrt(), (-1.0 / e).sqrt(), (1.0 / h).sqrt());
            set(&mut nlo, &mut nhi, 0, across(clo.y, chi.y, &|y| (y * ra / rb).abs()));
            set(&mut nlo, &mut nhi, 2, across(clo.y, chi.y, &|y| (y * rc / rb).abs()));
        }
        if a > 0.0 && e > 0.0 && h < 0.0 && j == 0.0 {
            let (ra, rb, rc) = ((1.0 / a).sqrt(), (1.0 / e).sqrt(), (-1.0 / h).sqrt());
            set(&mut nlo, &mut nhi, 0, across(clo.z, chi.z, &|z| (z * ra / rc).abs()));
            set(&mut nlo, &mut nhi, 1, across(clo.z, chi.z, &|z| (z * rb / rc).abs()));
        }
        if a > 0.0 && e < 0.0 && h < 0.0 && j > 0.0 {
            set(
                &mut nlo,
                &mut nhi,
                1,
                across(clo.x, chi.x, &|x| (-(1.0 + a * x * x) / e).sqrt()),
            );
            set(
                &mut nlo,
                &mut nhi,
                2,
                across(clo.x, chi.x, &|x| (-(1.0 + a * x * x) / h).sqrt()),
            );
        }
        if a > 0.0 && e < 0.0 && h > 0.0 && j < 0.0 {
            set(
                &mut nlo,
                &mut nhi,
                0,
                across(clo.y, chi.y, &|y| ((1.0 - e * y * y) / a).sqrt()),
            );
            set(
                &mut nlo,
                &mut nhi,
                2,
                across(clo.y, chi.y, &|y| ((1.0 - e * y * y) / h).sqrt()),
            );
        }
        if a > 0.0 && e > 0.0 && h < 0.0 && j < 0.0 {
            set(
                &mut nlo,
                &mut nhi,
                0,
                across(clo.z, chi.z, &|z| ((1.0 - h * z * z) / a).sqrt()),
            );
            set(
                &mut nlo,
                &mut nhi,
                1,
                across(clo.z, chi.z, &|z| ((1.0 - h * z * z) / e).sqrt()),
            );
        }
        if a == 0.0 && d != 0.0 && e * h > 0.0 && j == 0.0 {
            let x0 = if d * e < 0.0 { clo.x.max(0.0) } else { clo.x };
            let x1 = if d * e > 0.0 { chi.x.min(0.0) } else { chi.x };
            let r = |s: f64, x: f64| (2.0 * d * x / s).abs().sqrt();
            set(&mut nlo, &mut nhi, 1, r(e, x0).max(r(e, x1)));
            set(&mut nlo, &mut nhi, 2, r(h, x0).max(r(h, x1)));
            if d * e < 0.0 {
                nlo.x = clo.x.max(0.0);
            }
            if d * e > 0.0 {
                nhi.x = chi.x.min(0.0);
            }
        }
        if e == 0.0 && g != 0.0 && a * h > 0.0 && j == 0.0 {
            let y0 = if g > 0.0 { clo.y } else { clo.y.max(0.0) };
            let y1 = if g < 0.0 { chi.y } else { chi.y.min(0.0) };
            let r = |s: f64, y: f64| (2.0 * g * y / s).abs().sqrt();
            set(&mut nlo, &mut nhi, 0, r(a, y0).max(r(a, y1)));
            set(&mut nlo, &mut nhi, 2, r(h, y0).max(r(h, y1)));
            if g < 0.0 {
                nlo.y = clo.y.max(0.0);
            }
            if g > 0.0 {
                nhi.y = chi.y.min(0.0);
            }
        }
        if h == 0.0 && i != 0.0 && a * e > 0.0 && j == 0.0 {
            let z0 = if i < 0.0 { clo.z.max(0.0) } else { clo.z };
            let z1 = if i > 0.0 { chi.z.min(0.0) } else { chi.z };
            let r = |s: f64, z: f64| (2.0 * i * z / s).abs().sqrt();
            set(&mut nlo, &mut nhi, 0, r(a, z0).max(r(a, z1)));
            set(&mut nlo, &mut nhi, 1, r(e, z0).max(r(e, z1)));
            if i < 0.0 {
                nlo.z = clo.z.max(0.0);
            }
            if i > 0.0 {
                nhi.z = chi.z.min(0.0);
            }
        }
        let (nlo, nhi) = (nlo.max(clo) + t1, nhi.min(chi) + t1);
        limit(nlo, nhi)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clipped_cylinders_are_bounded_by_radius_and_clip() {
        // x² + z² − 1 (shapes.inc's Cylinder_Y) clipped to y ∈ [0, 2].
        let q = Quadric {
            c: [1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.0],
        };
        let (lo, hi) = q
            .clip_bounds(DVec3::new(-3.0, 0.0, -3.0), DVec3::new(3.0, 2.0, 3.0))
            .expect("bounded");
        assert_eq!((lo, hi), (DVec3::new(-1.0, 0.0, -1.0), DVec3::new(1.0, 2.0, 1.0)));
        // Without a limit along y the box is too large to use.
        assert!(q.clip_bounds(DVec3::splat(-1e10), DVec3::splat(1e10)).is_none());
    }
}
