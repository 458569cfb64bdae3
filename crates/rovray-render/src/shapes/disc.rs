//! Discs: local plane z = 0 with inner and outer radius.

use super::{local_unit_ray, PrimHit, DEPTH_TOLERANCE, EPSILON, MAX_DISTANCE};
use crate::ray::Ray;
use glam::DVec3;
use rovray_scene::Transform;

/// A disc in its canonical space.
#[derive(Clone, Debug)]
pub struct Disc {
    inner2: f64,
    outer2: f64,
    /// World-space unit normal, used for every hit.
    pub normal: DVec3,
}

impl Disc {
    /// The disc and its canonical transformation; `user` is the object's
    /// transformation, which also turns the stored normal.
    pub fn new(centre: DVec3, normal: DVec3, radius: f64, hole: f64, user: Option<&Transform>) -> (Disc, Transform) {
        let canonical = Transform::coordinate_frame(centre, normal, 1.0, 1.0);
        let mut n = normal;
        if n.z.abs() > 1.0 - 1e-10 {
            n.z = if n.z > 0.0 { 1.0 } else { -1.0 };
        }
        if let Some(u) = user {
            n = super::normalize(u.normal(n));
        }
        (
            Disc {
                inner2: hole * hole,
                outer2: radius * radius,
                normal: n,
            },
            canonical,
        )
    }

    /// Pushes the hit of a world ray.
    pub fn intersect(&self, ray: &Ray, transform: Option<&Transform>, out: &mut Vec<PrimHit>) {
        let (p, d, len) = local_unit_ray(ray, transform);
        if d.z.abs() <= EPSILON {
            return;
        }
        let t = -p.z / d.z;
        if t < 0.0 {
            return;
        }
        let u = p.x + t * d.x;
        let v = p.y + t * d.y;
        let r2 = u * u + v * v;
        if r2 < self.inner2 || r2 > self.outer2 {
            return;
        }
        let depth = t / len;
        if depth > DEPTH_TOLERANCE && depth < MAX_DISTANCE {
            out.push(PrimHit {
                t: depth,
                kind: 0,
                param: 0.0,
            });
        }
    }

    /// Local bounding box.
    pub fn local_bounds(&self) -> (DVec3, DVec3) {
        let r = self.outer2.sqrt();
        (DVec3::new(-r, -r, -1e-3), DVec3::new(r, r, 1e-3))
    }
}
