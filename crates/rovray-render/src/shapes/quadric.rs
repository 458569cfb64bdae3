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
