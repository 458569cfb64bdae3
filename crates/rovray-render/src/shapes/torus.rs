//! Tori in the xz plane: a quartic solved with POV-Ray's solvers after its
//! thick-cylinder pre-test and moving the ray origin close to the torus.

use super::{local_unit_ray, world_normal, PrimHit, EPSILON, MAX_DISTANCE};
use crate::polysolv::solve_polynomial;
use crate::ray::Ray;
use glam::DVec3;
use rovray_scene::Transform;

const DEPTH_TOLERANCE: f64 = 1e-4;
const ROOT_TOLERANCE: f64 = 1e-4;

/// A torus.
#[derive(Clone, Debug)]
pub struct Torus {
    /// Major radius.
    pub major: f64,
    /// Minor radius.
    pub minor: f64,
    /// Force Sturm sequences.
    pub sturm: bool,
}

/// The quartic in the distance along the unit ray `(p, d)` whose roots are
/// its hits with the torus of squared radii `r2` (major) and `s2` (minor)
/// about y (POV-Ray's coefficients; the ovus's connection uses them too).
pub fn quartic(p: DVec3, d: DVec3, r2: f64, s2: f64) -> [f64; 5] {
    let py2 = p.y * p.y;
    let dy2 = d.y * d.y;
    let pdy2 = p.y * d.y;
    let k1 = p.x * p.x + p.z * p.z + py2 - r2 - s2;
    let k2 = p.x * d.x + p.z * d.z + pdy2;
    [
        1.0,
        4.0 * k2,
        2.0 * (k1 + 2.0 * (k2 * k2 + r2 * dy2)),
        4.0 * (k2 * k1 + (2.0 * r2) * pdy2),
        k1 * k1 + (4.0 * r2) * (py2 - s2),
    ]
}

impl Torus {
    /// Whether the ray meets the thick cylinder around the torus.
    fn thick_cylinder(&self, p: DVec3, d: DVec3) -> bool {
        let (h1, h2) = (-self.minor, self.minor);
        let r1 = if self.major < self.minor {
            0.0
        } else {
            (self.major - self.minor).powi(2)
        };
        let r2 = (self.major + self.minor).powi(2);
        if d.y.abs() < EPSILON {
            if p.y < h1 || p.y > h2 {
                return false;
            }
        } else {
            for h in [h2, h1] {
                let k = (h - p.y) / d.y;
                let u = p.x + k * d.x;
                let w = p.z + k * d.z;
                let l = u * u + w * w;
                if k > EPSILON && k < MAX_DISTANCE && l >= r1 && l <= r2 {
                    return true;
                }
            }
        }
        let a = d.x * d.x + d.z * d.z;
        if a > EPSILON {
            let b = p.x * d.x + p.z * d.z;
            for r in [r2, r1] {
                let c = p.x * p.x + p.z * p.z - r;
                let disc = b * b - a * c;
                if disc >= 0.0 {
                    let s = disc.sqrt();
                    for k in [(-b + s) / a, (-b - s) / a] {
                        let y = p.y + k * d.y;
                        if k > EPSILON && k < MAX_DISTANCE && y >= h1 && y <= h2 {
                            return true;
                        }
                    }
                }
            }
        }
        false
    }

    /// Pushes the hits of a world ray.
    pub fn intersect(&self, ray: &Ray, transform: Option<&Transform>, out: &mut Vec<PrimHit>) {
        let (mut p, d, len) = local_unit_ray(ray, transform);
        if !self.thick_cylinder(p, d) {
            return;
        }
        let (big, small) = (self.major, self.minor);
        let rb = big + small + small;
        let dist2 = p.x * p.x + p.y * p.y + p.z * p.z;
        let closer = if dist2 > rb * rb {
            let c = dist2.sqrt() - rb;
            p += d * c;
            c
        } else {
            0.0
        };
        let c = quartic(p, d, big * big, small * small);
        let roots = solve_polynomial(4, &c, self.sturm, ROOT_TOLERANCE);
        for &root in roots.iter().rev() {
            let depth = (root + closer) / len;
            if depth > DEPTH_TOLERANCE && depth < MAX_DISTANCE {
                out.push(PrimHit {
                    t: depth,
                    kind: 0,
                    param: 0.0,
                });
            }
        }
    }

    /// Outward normal at world point `p`.
    pub fn normal(&self, p: DVec3, transform: Option<&Transform>) -> DVec3 {
        let q = transform.map_or(p, |t| t.inverse_point(p));
        let rho = (q.x * q.x + q.z * q.z).sqrt();
        let m = if rho > EPSILON {
            DVec3::new((self.major * q.x) / rho, 0.0, (self.major * q.z) / rho)
        } else {
            DVec3::ZERO
        };
        let n = q - m;
        match transform {
            Some(_) => world_normal(n, transform),
            None => super::normalize(n),
        }
    }

    /// uv coordinates at world hit `p` (POV-Ray's): u the turn around y
    /// (from -x, decreasing towards +z), v the turn around the tube,
    /// starting on its inner side.
    pub fn uv(&self, p: DVec3, transform: Option<&Transform>) -> [f64; 2] {
        use std::f64::consts::{PI, TAU};
        let q = transform.map_or(p, |t| t.inverse_point(p));
        let u = 1.0 - (q.z.atan2(q.x) + PI) / TAU;
        let x = (q.x * q.x + q.z * q.z).sqrt() - self.major;
        let v = (q.y.atan2(x) + PI) / TAU;
        [u, v]
    }

    /// Inside test in local space.
    pub fn inside_local(&self, q: DVec3) -> bool {
        let rho = (q.x * q.x + q.z * q.z).sqrt();
        q.y * q.y + (rho - self.major).powi(2) <= self.minor * self.minor
    }

    /// Local bounding box.
    pub fn local_bounds(&self) -> (DVec3, DVec3) {
        let r = self.major + self.minor;
        (DVec3::new(-r, -self.minor, -r), DVec3::new(r, self.minor, r))
    }
}
