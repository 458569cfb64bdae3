//! What rays meet on their way and beyond the objects: the sky sphere,
//! fog and rainbows.

use crate::{BlendMap, Pigment, Rgb, Rgbft, Transform, Turbulence};
use glam::DVec3;

/// `sky_sphere { pigment … emission … }`: pigments painted on an infinite
/// sphere, looked up by ray direction.
#[derive(Clone, Debug, PartialEq)]
pub struct SkySphere {
    /// Layers, in the order written (the last one is on top).
    pub pigments: Vec<Pigment>,
    /// Brightness multiplier (default 1).
    pub emission: Rgb,
    /// The sphere's transformation (ray directions are carried back by it).
    pub transform: Option<Transform>,
}

impl Default for SkySphere {
    fn default() -> Self {
        SkySphere {
            pigments: Vec::new(),
            emission: Rgb::WHITE,
            transform: None,
        }
    }
}

/// The two kinds of fog.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FogKind {
    /// Constant density everywhere.
    Constant,
    /// Density falling off with height above `offset`.
    Ground {
        /// Height below which the fog is at full density.
        offset: f64,
        /// Height scale of the fall-off.
        alt: f64,
    },
}

/// `fog { … }`.
#[derive(Clone, Debug, PartialEq)]
pub struct Fog {
    /// Constant or ground fog.
    pub kind: FogKind,
    /// Distance at which the fog reaches 1/e (0 disables the fog).
    pub distance: f64,
    /// Colour; filter tints, transmit is a minimum transparency.
    pub colour: Rgbft,
    /// Ground fog "up" (unit).
    pub up: DVec3,
    /// Optional turbulence (its amount is the per-axis turbulence vector).
    pub turbulence: Option<Turbulence>,
    /// How strongly turbulence changes the density (default 0.5).
    pub turb_depth: f32,
}

impl Default for Fog {
    fn default() -> Self {
        Fog {
            kind: FogKind::Constant,
            distance: 0.0,
            colour: Rgbft::default(),
            up: DVec3::Y,
            turbulence: None,
            turb_depth: 0.5,
        }
    }
}

/// `rainbow { … }`, resolved as POV-Ray stores it after parsing.
#[derive(Clone, Debug, PartialEq)]
pub struct Rainbow {
    /// Inner edge of the bow: `angle − width/2` (radians).
    pub angle: f64,
    /// Angular width (radians).
    pub width: f64,
    /// Depth scale of the bow's fading with distance.
    pub distance: f64,
    /// Random variation of the colour index.
    pub jitter: f64,
    /// Unit antisolar direction (the bow's centre).
    pub antisolar: DVec3,
    /// Unit up vector (perpendicular to `antisolar`).
    pub up: DVec3,
    /// Unit right vector.
    pub right: DVec3,
    /// Half the arc angle (radians; the raw 180 when not given).
    pub arc_angle: f64,
    /// Half the fall-off angle (radians; the raw 180 when not given).
    pub falloff_angle: f64,
    /// `arc_angle − falloff_angle`.
    pub falloff_width: f64,
    /// Colours across the bow, by index 0..1.
    pub colours: BlendMap<Rgbft>,
}
