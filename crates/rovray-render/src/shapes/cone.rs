//! Cylinders and cones in POV-Ray's canonical space: a unit cylinder (or the
//! double cone x² + y² = z²) along local z between `dist` and 1.

use super::{local_unit_ray, world_normal, PrimHit, EPSILON, MAX_DISTANCE};
use crate::ray::Ray;
use glam::DVec3;
use rovray_scene::Transform;

const CONE_TOLERANCE: f64 = 1e-9;
const SIDE: u32 = 3;
const CAP: u32 = 2;
const BASE: u32 = 1;

/// A cylinder or cone.
#[derive(Clone, Debug)]
pub struct Cone {
    /// Local z of the small end (0 for cylinders).
    dist: f64,
    /// A cylinder (else a cone).
    cylinder: bool,
    /// Capped ends.
    closed: bool,
}

impl Cone {
    /// POV-Ray's `Compute_Cylinder_Data`: local z = 0 at `base`, 1 at `apex`.
    pub fn cylinder(apex: DVec3, base: DVec3, radius: f64, closed: bool) -> (Cone, Transform) {
        let axis = apex - base;
        let len = axis.length();
        let axis = axis * (1.0 / len);
        (
            Cone {
                dist: 0.0,
                cylinder: true,
                closed,
            },
            Transform::coordinate_frame(base, axis, radius, len),
        )
    }

    /// POV-Ray's `Compute_Cone_Data` (the big end becomes local z = 1).
    pub fn tapered(apex: DVec3, apex_radius: f64, base: DVec3, base_radius: f64, closed: bool) -> (Cone, Transform) {
        let (mut apex, mut base, mut ra, mut rb) = (apex, base, apex_radius, base_radius);
        let axis = apex - base;
        let len = axis.length();
        let mut axis = axis * (1.0 / len);
        if (ra - rb).abs() < EPSILON {
            return Cone::cylinder(apex, base, ra, closed);
        }
        if ra < rb {
            std::mem::swap(&mut apex, &mut base);
            std::mem::swap(&mut ra, &mut rb);
            axis = -axis;
        }
        let tmpf = rb * len / (ra - rb);
        let origin = base - axis * tmpf;
        let tlen = tmpf + len;
        if ((ra - rb) * len) / tlen < EPSILON {
            return Cone::cylinder(apex, base, ra, closed);
        }
        let dist = tmpf / tlen;
        (
            Cone {
                dist,
                cylinder: false,
                closed,
            },
            Transform::coordinate_frame(origin, axis, ra, tlen),
        )
    }

    /// Pushes the hits of a world ray.
    pub fn intersect(&self, ray: &Ray, transform: Option<&Transform>, out: &mut Vec<PrimHit>) {
        let (p, d, len) = local_unit_ray(ray, transform);
        let mut push = |t: f64, kind: u32| {
            out.push(PrimHit {
                t: t / len,
                kind,
                param: 0.0,
            })
        };
        if self.cylinder {
            let a = d.x * d.x + d.y * d.y;
            if a > EPSILON {
                let b = p.x * d.x + p.y * d.y;
                let c = p.x * p.x + p.y * p.y - 1.0;
                let disc = b * b - a * c;
                if disc >= 0.0 {
                    let s = disc.sqrt();
                    for t in [(-b + s) / a, (-b - s) / a] {
                        let z = p.z + t * d.z;
                        if t > CONE_TOLERANCE && t < MAX_DISTANCE && (0.0..=1.0).contains(&z) {
                            push(t, SIDE);
                        }
                    }
                }
            }
        } else {
            let a = d.x * d.x + d.y * d.y - d.z * d.z;
            let b = d.x * p.x + d.y * p.y - d.z * p.z;
            let c = p.x * p.x + p.y * p.y - p.z * p.z;
            let ok = |t: f64| {
                let z = p.z + t * d.z;
                t > CONE_TOLERANCE && t < MAX_DISTANCE && z >= self.dist && z <= 1.0
            };
            if a.abs() < EPSILON {
                if b.abs() > EPSILON {
                    let t = (-0.5 * c) / b;
                    if ok(t) {
                        push(t, SIDE);
                    }
                }
            } else {
                let disc = b * b - a * c;
                if disc >= 0.0 {
                    let s = disc.sqrt();
                    for t in [(-b - s) / a, (-b + s) / a] {
                        if ok(t) {
                            push(t, SIDE);
                        }
                    }
                }
            }
        }
        if self.closed && d.z.abs() > EPSILON {
            let t = (1.0 - p.z) / d.z;
            let (a, b) = (p.x + t * d.x, p.y + t * d.y);
            if a * a + b * b <= 1.0 && t > CONE_TOLERANCE && t < MAX_DISTANCE {
                push(t, CAP);
            }
            let t = (self.dist - p.z) / d.z;
            let (a, b) = (p.x + t * d.x, p.y + t * d.y);
            let limit = if self.cylinder { 1.0 } else { self.dist * self.dist };
            if a * a + b * b <= limit && t > CONE_TOLERANCE && t < MAX_DISTANCE {
                push(t, BASE);
            }
        }
    }

    /// Outward normal at world point `p`.
    pub fn normal(&self, p: DVec3, kind: u32, transform: Option<&Transform>) -> DVec3 {
        let q = transform.map_or(p, |t| t.inverse_point(p));
        let n = match kind {
            SIDE if self.cylinder => DVec3::new(q.x, q.y, 0.0),
            SIDE => DVec3::new(q.x, q.y, -q.z),
            BASE => DVec3::new(0.0, 0.0, -1.0),
            _ => DVec3::new(0.0, 0.0, 1.0),
        };
        match transform {
            Some(_) => world_normal(n, transform),
            None => super::normalize(n),
        }
    }

    /// Inside test in local space.
    pub fn inside_local(&self, q: DVec3) -> bool {
        let offset = if self.closed { -EPSILON } else { EPSILON };
        let w2 = q.x * q.x + q.y * q.y;
        let outside = if self.cylinder {
            w2 > 1.0 + offset || q.z < 0.0 - offset || q.z > 1.0 + offset
        } else {
            w2 > q.z * q.z + offset || q.z < self.dist - offset || q.z > 1.0 + offset
        };
        !outside
    }

    /// Local bounding box.
    pub fn local_bounds(&self) -> (DVec3, DVec3) {
        (DVec3::new(-1.0, -1.0, self.dist), DVec3::new(1.0, 1.0, 1.0))
    }
}
