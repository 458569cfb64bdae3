//! Camera rays for sample positions, as POV-Ray generates them for each
//! projection (perspective, orthographic, fisheye, ultra_wide_angle,
//! omnimax, panoramic, cylinder 1–4, spherical, mesh).

use crate::pattern::PatternContext;
use crate::ray::Ray;
use glam::DVec3;
use rovray_scene::{Camera, Projection, Transform};
use std::f64::consts::PI;

/// Generates camera rays for an image of a given size.
pub struct CameraRays<'a> {
    camera: &'a Camera,
    /// Patterns for the camera's `normal`.
    patterns: &'a PatternContext,
    width: f64,
    height: f64,
    /// Unit direction, right and up (for the angle-based projections).
    unit: (DVec3, DVec3, DVec3),
    /// Lengths of right and up before normalising.
    lengths: (f64, f64),
}

/// Normalises by dividing by the length (as POV-Ray prepares the camera
/// vectors of the angle-based projections).
fn divide_normalise(v: DVec3) -> DVec3 {
    let l = v.length();
    if l == 0.0 {
        v
    } else {
        v / l
    }
}

/// Normalises by multiplying with the reciprocal length (ray directions).
fn normalise(v: DVec3) -> DVec3 {
    v * (1.0 / v.length())
}

impl<'a> CameraRays<'a> {
    /// Rays of `camera` for a `width × height` image.
    pub fn new(camera: &'a Camera, patterns: &'a PatternContext, width: u32, height: u32) -> Self {
        CameraRays {
            camera,
            patterns,
            width: width as f64,
            height: height as f64,
            unit: (
                divide_normalise(camera.direction),
                divide_normalise(camera.right),
                divide_normalise(camera.up),
            ),
            lengths: (camera.right.length(), camera.up.length()),
        }
    }

    /// Whether every ray starts at the same point (so the starting interior
    /// stack can be computed once).
    pub fn single_origin(&self) -> bool {
        !matches!(
            self.camera.projection,
            Projection::Orthographic | Projection::Cylinder(3) | Projection::Cylinder(4) | Projection::Mesh
        )
    }

    /// The ray through sample position `(x, y)` (pixel column and row; the
    /// pixel centre is at `+0.5`), or None where the projection sends no
    /// ray (outside a fisheye's disc).
    pub fn ray(&self, x: f64, y: f64) -> Option<Ray> {
        let (origin, dir, epoint) = self.project(x, y)?;
        Some(Ray::new(origin, self.finish_direction(normalise(dir), epoint)))
    }

    /// Ray `number` of a mesh camera's sample at `(x, y)`, or None where
    /// that ray has no face.
    pub fn mesh_ray(&self, mesh: &rovray_scene::MeshCamera, x: f64, y: f64, number: usize) -> Option<Ray> {
        let size = (self.width, self.height);
        let (origin, dir) = crate::mesh_camera::face_ray(mesh, self.camera, x, y, size, number)?;
        Some(Ray::new(origin, self.finish_direction(normalise(dir), (0.0, 0.0))))
    }

    /// Sample `number`'s ray through the lens of a focal-blurred camera.
    pub fn blurred_ray(&self, blur: &crate::focal_blur::Blur, x: f64, y: f64, number: usize) -> Option<Ray> {
        let (_, dir, epoint) = self.project(x, y)?;
        let (origin, dir) = blur.lens_ray(self.camera, dir, x + 0.5, y - 0.5, number);
        Some(Ray::new(origin, self.finish_direction(dir, epoint)))
    }

    /// The camera normal's perturbation of a unit direction.
    fn finish_direction(&self, dir: DVec3, (ea, eb): (f64, f64)) -> DVec3 {
        match &self.camera.normal {
            Some(n) => normalise(crate::normal::perturb(self.patterns, n, DVec3::new(ea, eb, 0.0), dir)),
            None => dir,
        }
    }

    /// The projection's origin, unnormalised direction and the point of
    /// the camera normal's pattern for sample position (x, y).
    fn project(&self, x: f64, y: f64) -> Option<(DVec3, DVec3, (f64, f64))> {
        let c = self.camera;
        let (w, h) = (self.width, self.height);
        let xs = x + 0.5;
        let ys = y - 0.5;
        let a = xs / w - 0.5;
        let b = ((h - 1.0) - ys) / h - 0.5;
        let big_a = 2.0 * xs / w - 1.0;
        let big_b = 2.0 * ((h - 1.0) - ys) / h - 1.0;
        let (ud, ur, uu) = self.unit;
        let (lr, lu) = self.lengths;
        let deg = PI / 180.0;
        // Each arm also gives the point of the camera normal's pattern: the
        // projection's last working coordinates.
        let (origin, dir, epoint) = match c.projection {
            Projection::Perspective => (c.location, c.direction + c.right * a + c.up * b, (a, b)),
            Projection::Orthographic => (c.location + c.right * a + c.up * b, c.direction, (a, b)),
            Projection::UltraWideAngle => {
                let k = lu / lr;
                let a1 = a * (c.angle * deg);
                let b1 = b * ((c.angle * k) * deg);
                (
                    c.location,
                    ur * a1.sin() + uu * b1.sin() + ud * (a1.cos() * b1.cos()),
                    (a1, b1),
                )
            }
            Projection::Cylinder(kind) => {
                let ang = c.angle * deg;
                match kind {
                    1 => {
                        let a1 = a * ang;
                        let b1 = b * lu;
                        (c.location, ur * a1.sin() + uu * b1 + ud * a1.cos(), (a1, b1))
                    }
                    2 => {
                        let b1 = b * ang;
                        let a1 = a * lr;
                        (c.location, ur * a1 + uu * b1.sin() + ud * b1.cos(), (a1, b1))
                    }
                    3 => {
                        let a1 = a * ang;
                        let b1 = b * lu;
                        (c.location + uu * b1, ur * a1.sin() + ud * a1.cos(), (a1, b1))
                    }
                    _ => {
                        let b1 = b * ang;
                        let a1 = a * lr;
                        (c.location + ur * a1, uu * b1.sin() + ud * b1.cos(), (a1, b1))
                    }
                }
            }
            Projection::Panoramic => {
                let p = (1.0 - xs / w) * PI;
                let q = (PI / 2.0) * big_b;
                let t = if (PI / 2.0 - q.abs()).abs() < 1e-10 {
                    if q > 0.0 {
                        2e10
                    } else {
                        -2e10
                    }
                } else {
                    q.tan()
                };
                (c.location, c.right * p.cos() + c.up * t + c.direction * p.sin(), (p, q))
            }
            Projection::Fisheye | Projection::Omnimax => {
                let (mut u, mut v) = if c.projection == Projection::Fisheye {
                    (big_a * lr, big_b * lu)
                } else {
                    (big_a, big_b)
                };
                if c.projection == Projection::Omnimax {
                    let k = lr / lu;
                    const OMNI: f64 = 1.283458;
                    if k > 1.0 {
                        if k > OMNI {
                            u *= k / OMNI;
                            v = (v - 1.0) / OMNI + 1.0;
                        } else {
                            v = (v - 1.0) / k + 1.0;
                        }
                    } else {
                        v /= k;
                    }
                }
                let rho = (u * u + v * v).sqrt();
                if rho > 1.0 {
                    return None;
                }
                let phi = if rho == 0.0 {
                    0.0
                } else if u < 0.0 {
                    PI - (v / rho).asin()
                } else {
                    (v / rho).asin()
                };
                let theta = if c.projection == Projection::Fisheye {
                    (rho * c.angle) * (PI / 360.0)
                } else {
                    1.411269 * rho - 0.09439 * rho * rho * rho + 0.25674 * rho * rho * rho * rho * rho
                };
                if c.projection == Projection::Omnimax && phi.sin() * theta.sin() < (135.0 * deg).tan() * theta.cos() {
                    return None;
                }
                let d = ur * (phi.cos() * theta.sin()) + uu * (phi.sin() * theta.sin()) + ud * theta.cos();
                (c.location, d, (phi, theta))
            }
            // Mesh cameras shoot several rays per sample (`mesh_ray`).
            Projection::Mesh => return None,
            Projection::Spherical => {
                let v1 = b * ((c.v_angle / 360.0) * (2.0 * PI));
                let h1 = a * ((c.angle / 360.0) * (2.0 * PI));
                let d = Transform::axis_rotation_radians(c.right, -v1).direction(c.direction);
                let d = Transform::axis_rotation_radians(c.up, h1).direction(d);
                (c.location, d, (h1, v1))
            }
        };
        Some((origin, dir, epoint))
    }
}
