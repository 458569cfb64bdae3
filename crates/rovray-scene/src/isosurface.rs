//! The `isosurface` shape: the surface where a user function equals a
//! threshold, inside a container box or sphere, found by POV-Ray's
//! Lipschitz-bounded subdivision.

use crate::Function;
use glam::DVec3;
use std::sync::Arc;

/// What bounds an isosurface (`contained_by`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum IsoContainer {
    /// A box; corners ordered per axis.
    Box {
        /// Smallest corner.
        min: DVec3,
        /// Largest corner.
        max: DVec3,
    },
    /// A sphere.
    Sphere {
        /// Centre.
        centre: DVec3,
        /// Radius.
        radius: f64,
    },
}

/// An `isosurface { }`.
#[derive(Clone, Debug, PartialEq)]
pub struct Isosurface {
    /// f(x, y, z) in object space.
    pub function: Arc<Function>,
    /// The container.
    pub container: IsoContainer,
    /// The surface is where f equals this; f below it is inside.
    pub threshold: f64,
    /// Subdivision stops at intervals shorter than this.
    pub accuracy: f64,
    /// Assumed bound of |∇f|.
    pub max_gradient: f64,
    /// Roots (and container hits) reported per ray, 1 to 10.
    pub max_trace: u32,
    /// Where the function is negative on the container, the container's
    /// surface is part of the shape (not `open`).
    pub closed: bool,
    /// `evaluate P0, P1, P2`: adapt max_gradient while rendering.
    pub evaluate: Option<[f64; 3]>,
}

/// `parametric { function { x(u,v) } function { y(u,v) } function { z(u,v) }
/// <u1, v1>, <u2, v2> … }`: a surface given by three functions of u and v.
#[derive(Clone, Debug, PartialEq)]
pub struct Parametric {
    /// x, y and z as functions of (u, v) (u and v are the first two
    /// arguments).
    pub functions: [Arc<Function>; 3],
    /// Smallest u and v.
    pub uv_min: [f64; 2],
    /// Largest u and v.
    pub uv_max: [f64; 2],
    /// The region searched for the surface.
    pub container: IsoContainer,
    /// Subdivision stops at (u, v) patches whose ray interval is shorter.
    pub accuracy: f64,
    /// Assumed bound of the functions' partial derivatives.
    pub max_gradient: f64,
    /// `precompute depth, x, y, z`: interval bounds computed once, to this
    /// depth, for the functions flagged.
    pub precompute: Option<(u32, [bool; 3])>,
}
