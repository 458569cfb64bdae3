//! `bicubic_patch`: a Bézier patch of 16 control points, drawn as flat
//! triangles of an adaptive subdivision with smooth normals.

use glam::{DVec2, DVec3};

/// A bicubic Bézier patch in world space (transformations move the points).
#[derive(Clone, Debug, PartialEq)]
pub struct BicubicPatch {
    /// Control points: `points[i][j]`, i along u, j along v.
    pub points: [[DVec3; 4]; 4],
    /// `flatness`: sub-patches flatter than this are not split further.
    pub flatness: f64,
    /// `u_steps`: the maximum subdivision depth along u.
    pub u_steps: i64,
    /// `v_steps`: the maximum subdivision depth along v.
    pub v_steps: i64,
    /// `uv_vectors`: texture coordinates of the corners.
    pub uv: [DVec2; 4],
}
