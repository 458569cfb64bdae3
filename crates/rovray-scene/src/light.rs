//! Light sources: point, spot, cylinder and fill (`shadowless`) lights,
//! parallel lights, fading, area lights, `looks_like` and
//! `projected_through`.

use crate::{Object, Rgb, Span, Transform, TransformOp};
use glam::DVec3;

/// The light's type. `shadowless` makes any light a fill light (the last of
/// `spotlight`, `cylinder` and `shadowless` wins, as in POV-Ray).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LightKind {
    /// Shines in every direction.
    Point,
    /// A cone of light around `point_at`.
    Spot,
    /// A cylinder of parallel light around the axis towards `point_at`.
    Cylinder,
    /// Casts no shadows and makes no highlights.
    Fill,
}

/// An `area_light`: a grid of samples that softens shadows.
#[derive(Clone, Debug, PartialEq)]
pub struct AreaLight {
    /// First axis (full extent).
    pub axis1: DVec3,
    /// Second axis (full extent).
    pub axis2: DVec3,
    /// Samples along the first axis (≥ 1).
    pub size1: u32,
    /// Samples along the second axis (≥ 1).
    pub size2: u32,
    /// Samples are moved randomly within their cell.
    pub jitter: bool,
    /// Subdivision depth below which corners are always refined.
    pub adaptive: u32,
    /// The grid is mapped onto a disc.
    pub circular: bool,
    /// The grid is turned to face each shaded point.
    pub orient: bool,
}

/// A light source.
#[derive(Clone, Debug, PartialEq)]
pub struct LightSource {
    /// Position.
    pub position: DVec3,
    /// Colour (pure RGB).
    pub colour: Rgb,
    /// Point, spot, cylinder or fill.
    pub kind: LightKind,
    /// Where a spot or cylinder light points.
    pub point_at: DVec3,
    /// Unit direction from the position to `point_at` (set by [`LightSource::finish`]).
    pub direction: DVec3,
    /// Spot: cosine of the full-intensity cone; cylinder: its radius.
    pub radius: f64,
    /// Spot: cosine of the outer cone; cylinder: the outer radius.
    pub falloff: f64,
    /// Exponent of the fall-off towards the edge.
    pub tightness: f64,
    /// Light arrives in parallel rays along `direction`.
    pub parallel: bool,
    /// Distance at which the light has its nominal intensity (0: no fading).
    pub fade_distance: f64,
    /// Exponent of the fading (0: no fading).
    pub fade_power: f64,
    /// Area light grid.
    pub area: Option<AreaLight>,
    /// Each area sample is shaded on its own (`area_illumination`).
    pub area_illumination: bool,
    /// Atmosphere (fog) dims the light on its way (`media_attenuation`).
    pub media_attenuation: bool,
    /// The light interacts with media (`media_interaction`, default on).
    pub media_interaction: bool,
    /// The visible object standing for the light (no_shadow).
    pub looks_like: Option<Box<Object>>,
    /// Light only reaches points through this object.
    pub projected_through: Option<Box<Object>>,
    /// Where the light was written.
    /// The light group the light belongs to (0: a global light).
    pub group: u32,
    pub span: Span,
}

impl LightSource {
    /// A point light at `position` with `colour`, POV-Ray's defaults otherwise.
    pub fn point(position: DVec3, colour: Rgb, span: Span) -> Self {
        LightSource {
            position,
            colour,
            kind: LightKind::Point,
            point_at: DVec3::Z,
            direction: DVec3::ZERO,
            radius: 0.0,
            falloff: 0.0,
            tightness: 0.0,
            parallel: false,
            fade_distance: 0.0,
            fade_power: 0.0,
            area: None,
            area_illumination: false,
            media_attenuation: false,
            media_interaction: true,
            looks_like: None,
            projected_through: None,
            group: 0,
            span,
        }
    }

    /// Whether the light can cast shadows.
    pub fn casts_shadows(&self) -> bool {
        self.kind != LightKind::Fill || self.projected_through.is_some()
    }

    /// Sets `direction` from the position and `point_at` (end of the block).
    pub fn finish(&mut self) {
        let d = self.point_at - self.position;
        let len = d.length();
        self.direction = if len > 1e-10 { d / len } else { d };
    }

    /// Moves the light, and whatever belongs to it, with a transformation.
    pub fn transform(&mut self, op: TransformOp, t: &Transform) {
        self.position = t.point(self.position);
        self.point_at = t.point(self.point_at);
        let d = t.direction(self.direction);
        let len = d.length();
        self.direction = if len > 1e-10 { d / len } else { d };
        if let Some(a) = &mut self.area {
            a.axis1 = t.direction(a.axis1);
            a.axis2 = t.direction(a.axis2);
        }
        for o in [&mut self.looks_like, &mut self.projected_through]
            .into_iter()
            .flatten()
        {
            o.apply(op, t);
        }
    }
}
