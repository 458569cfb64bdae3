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
    /// `fisheye`: a circular image covering `angle` degrees.
    Fisheye,
    /// `ultra_wide_angle`: angles proportional to image position.
    UltraWideAngle,
    /// `omnimax`: the fisheye of OMNIMAX theatres.
    Omnimax,
    /// `panoramic`: a cylindrical panorama of 180 degrees.
    Panoramic,
    /// `cylinder 1..4`: vertical or horizontal cylinder, from a point or
    /// from a line.
    Cylinder(u8),
    /// `spherical`: longitude and latitude over the image.
    Spherical,
    /// `mesh_camera`: rays start on the faces of meshes ([`Camera::mesh`]).
    Mesh,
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
    /// Field of view in degrees of the angle-based projections (default 90);
    /// for `spherical` the horizontal angle.
    pub angle: f64,
    /// `spherical`: the vertical angle in degrees.
    pub v_angle: f64,
    /// `normal { }`: perturbs every ray direction (pattern in image
    /// coordinates, not moved by the camera's transformations).
    pub normal: Option<crate::Normal>,
    /// Focal blur (`aperture` and `blur_samples`), if on.
    pub focal_blur: Option<FocalBlur>,
    /// The meshes of a `mesh_camera`.
    pub mesh: Option<std::sync::Arc<MeshCamera>>,
}

/// `mesh_camera { rays distribution mesh … }`: each pixel's rays start at
/// mesh faces and leave along the face normals.
#[derive(Clone, Debug, PartialEq)]
pub struct MeshCamera {
    /// Rays traced (and averaged) per pixel sample.
    pub rays_per_pixel: usize,
    /// How pixels map to faces: 0 one mesh per ray, 1 faces of all meshes
    /// in sequence, 2 meshes side by side, 3 by the faces' uv coordinates.
    pub distribution: u8,
    /// The meshes with their transformations.
    pub meshes: Vec<(std::sync::Arc<crate::MeshData>, Option<crate::Transform>)>,
}

/// Focal blur settings.
#[derive(Clone, Debug, PartialEq)]
pub struct FocalBlur {
    /// Lens diameter.
    pub aperture: f64,
    /// Rays always traced per sample before the variance test may stop.
    pub min_samples: usize,
    /// Rays traced at most per sample.
    pub max_samples: usize,
    /// `confidence`.
    pub confidence: f64,
    /// `variance`.
    pub variance: f64,
    /// Distance to the sharp plane (before the camera's transformations).
    pub focal_distance: f64,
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
            angle: 90.0,
            v_angle: 180.0,
            normal: None,
            focal_blur: None,
            mesh: None,
        }
    }
}
