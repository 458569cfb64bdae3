//! Camera rays for sample positions, as POV-Ray generates them.

use crate::ray::Ray;
use rovray_scene::{Camera, Projection};

/// Generates camera rays for an image of a given size.
pub struct CameraRays<'a> {
    camera: &'a Camera,
    width: f64,
    height: f64,
}

impl<'a> CameraRays<'a> {
    /// Rays of `camera` for a `width × height` image.
    pub fn new(camera: &'a Camera, width: u32, height: u32) -> Self {
        CameraRays {
            camera,
            width: width as f64,
            height: height as f64,
        }
    }

    /// Whether every ray starts at the same point (so the starting interior
    /// stack can be computed once).
    pub fn single_origin(&self) -> bool {
        self.camera.projection == Projection::Perspective
    }

    /// The ray through sample position `(x, y)` (pixel column and row; the
    /// pixel centre is at `+0.5`).
    pub fn ray(&self, x: f64, y: f64) -> Ray {
        let c = self.camera;
        let x0 = (x + 0.5) / self.width - 0.5;
        let y0 = ((self.height - 1.0) - (y - 0.5)) / self.height - 0.5;
        match c.projection {
            Projection::Perspective => {
                let d = c.direction + c.right * x0 + c.up * y0;
                Ray::new(c.location, d.normalize())
            }
            Projection::Orthographic => {
                let o = c.location + c.right * x0 + c.up * y0;
                Ray::new(o, c.direction.normalize())
            }
        }
    }
}
