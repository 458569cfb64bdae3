//! What the language asks the renderer while a scene is being parsed:
//! `trace()`, `inside()`, `min_extent()`/`max_extent()` need built
//! geometry, and `vturbulence()` needs POV-Ray's noise. The front end sees
//! only this trait; the renderer implements it and the caller (CLI, tests)
//! hands it to the parser.

use crate::Object;
use glam::DVec3;
use std::rc::Rc;

/// Parse-time geometry and noise queries.
pub trait RenderServices {
    /// Corners of the object's bounding box (±1e10 where unbounded).
    fn extent(&self, object: &Rc<Object>) -> (DVec3, DVec3);
    /// The first intersection of the ray `origin + t·direction` (direction
    /// normalised by the caller) with the object: point and surface normal.
    fn trace(&self, object: &Rc<Object>, origin: DVec3, direction: DVec3) -> Option<(DVec3, DVec3)>;
    /// Whether the point is inside the object.
    fn inside(&self, object: &Rc<Object>, point: DVec3) -> bool;
    /// Number of parameters of POV-Ray's internal function `number`, if it exists.
    fn internal_arity(&self, number: u32) -> Option<usize>;
    /// Calls a function (float functions return their value in slot 0),
    /// with the scene's global settings so far (its noise generator).
    fn call_function(&self, function: &crate::Function, args: &[f64], settings: &crate::GlobalSettings) -> [f64; 5];
    /// POV-Ray's vector turbulence at `point`.
    fn vturbulence(&self, lambda: f64, omega: f64, octaves: u32, point: DVec3) -> DVec3;
}
