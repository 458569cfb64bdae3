//! Light sources.

use crate::{Rgb, Span, Transform};
use glam::DVec3;

/// A light source.
#[derive(Clone, Debug, PartialEq)]
pub struct LightSource {
    /// Position.
    pub position: DVec3,
    /// Colour (pure RGB).
    pub colour: Rgb,
    /// `shadowless`: no shadow test and no highlights.
    pub shadowless: bool,
    /// Where the light was written.
    pub span: Span,
}

impl LightSource {
    /// A white-free point light at `position` with `colour`.
    pub fn point(position: DVec3, colour: Rgb, span: Span) -> Self {
        LightSource {
            position,
            colour,
            shadowless: false,
            span,
        }
    }

    /// Moves the light with a transformation.
    pub fn transform(&mut self, t: &Transform) {
        self.position = t.point(self.position);
    }
}
