//! Rays and what kind of ray they are (which decides the visibility flags).

use glam::DVec3;

/// A ray with a unit direction.
#[derive(Clone, Copy, Debug)]
pub struct Ray {
    /// Start point.
    pub origin: DVec3,
    /// Unit direction.
    pub direction: DVec3,
}

impl Ray {
    /// A ray from `origin` along `direction` (assumed unit length).
    pub fn new(origin: DVec3, direction: DVec3) -> Self {
        Ray { origin, direction }
    }

    /// The point at distance `t`.
    pub fn at(&self, t: f64) -> DVec3 {
        self.origin + self.direction * t
    }
}

/// The purpose of a ray, as POV-Ray's visibility flags see it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RayKind {
    /// A camera ray, or one transmitted from it: `no_image` objects are skipped.
    Image,
    /// A reflected ray (or one transmitted from it): `no_reflection` objects are skipped.
    Reflection,
    /// A shadow ray: `no_shadow` objects are skipped.
    Shadow,
    /// A geometric probe (`projected_through`): nothing is skipped.
    Probe,
}
