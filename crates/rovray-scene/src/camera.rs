//! The camera, with its vectors already resolved (look_at, angle and the
//! camera transformation applied) the way POV-Ray resolves them while parsing.

use glam::DVec3;

/// Camera projection types.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Projection {
    /// `perspective` (the default).
    Perspective,
    /// `orthographic`.
    Orthographic,
}

/// The final camera.
#[derive(Clone, Debug, PartialEq)]
pub struct Camera {
    /// Projection type.
    pub projection: Projection,
    /// Eye point.
    pub location: DVec3,
    /// Viewing direction; its length sets the field of view.
    pub direction: DVec3,
    /// Vertical extent of the image plane.
    pub up: DVec3,
    /// Horizontal extent of the image plane.
    pub right: DVec3,
}

impl Default for Camera {
    /// POV-Ray's default camera.
    fn default() -> Self {
        Camera {
            projection: Projection::Perspective,
            location: DVec3::ZERO,
            direction: DVec3::Z,
            up: DVec3::Y,
            right: DVec3::new(1.33, 0.0, 0.0),
        }
    }
}
