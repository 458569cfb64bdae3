//! Shapes defined by a few numbers and drawn by subdivision or marching:
//! `bicubic_patch` (16 control points, drawn as the flat triangles of an
//! adaptive subdivision with smooth normals) and `julia_fractal`.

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

/// The algebra of a `julia_fractal`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JuliaAlgebra {
    /// `quaternion` (the default).
    Quaternion,
    /// `hypercomplex`.
    Hypercomplex,
}

/// The iterated function of a `julia_fractal`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JuliaFunction {
    /// `sqr`: z² + c (the default).
    Sqr,
    /// `cube`: z³ + c (hypercomplex: really z² + c, as in POV-Ray 3.7).
    Cube,
    /// `reciprocal`: 1/z + c (hypercomplex only).
    Reciprocal,
}

/// A 4-D Julia set sliced into 3-D.
#[derive(Clone, Debug, PartialEq)]
pub struct JuliaFractal {
    /// The Julia parameter.
    pub c: [f64; 4],
    /// The algebra.
    pub algebra: JuliaAlgebra,
    /// The function.
    pub function: JuliaFunction,
    /// `max_iteration`.
    pub iterations: usize,
    /// The minimum march step, 1 / `precision`.
    pub step: f64,
    /// `slice` normal (unit 4-vector) and distance.
    pub slice: ([f64; 4], f64),
}
