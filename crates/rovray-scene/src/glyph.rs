//! One glyph of a `text` object as the renderer needs it: the outline edges
//! POV-Ray derives from a TrueType glyph (straight lines and quadratic
//! Béziers in em units, in the order POV-Ray walks them), the extrusion
//! depth and the glyph's local bounding box. Plain data; the font reading
//! lives in the SDL front end and the intersection code in the renderer.

use glam::{DVec2, DVec3};

/// One edge of a glyph outline in em units (x right, y up, baseline y = 0).
///
/// The edges are what POV-Ray's contour walk produces; the renderer tests
/// rays against them one by one in this order, which decides which of two
/// hits at exactly the same distance is kept.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum GlyphSegment {
    /// A straight edge: between two consecutive on-curve points.
    Line {
        /// Where the edge starts.
        start: DVec2,
        /// Where the edge ends.
        end: DVec2,
    },
    /// A quadratic Bézier `B(s) = A s² + B1 s + start` for s in [0, 1], with
    /// `A = start − 2 control + end` and `B1 = 2 (control − start)`: an
    /// off-curve point between its two (possibly implied) on-curve ends.
    Quad {
        /// Where the curve starts (s = 0).
        start: DVec2,
        /// The off-curve control point.
        control: DVec2,
        /// Where the curve ends (s = 1).
        end: DVec2,
    },
}

/// One extruded glyph: the outline swept from z = 0 to z = `thickness` in
/// the glyph's own space (1 unit = 1 em). Placement along the string is
/// the object's transformation, not part of this data.
#[derive(Clone, Debug, PartialEq)]
pub struct Glyph {
    /// The outline's edges, contour after contour. Inside and outside follow
    /// the even-odd rule over all of them, so contour direction and grouping
    /// do not matter; zero-length lines of the walk are left out (they can
    /// never be hit nor crossed).
    pub segments: Vec<GlyphSegment>,
    /// Extrusion depth along +z (the `text` object's thickness).
    pub thickness: f64,
    /// Smallest corner of the local bounding box: the (widened) header box
    /// of the glyph scaled to ems, and z slightly below the front cap.
    pub min: DVec3,
    /// Largest corner of the local bounding box.
    pub max: DVec3,
}
