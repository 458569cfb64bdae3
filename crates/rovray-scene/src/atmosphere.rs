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

/// Turbulence of a fog.
#[derive(Clone, Debug, PartialEq)]
pub struct FogTurbulence {
    /// Turbulence strength per axis.
    pub turbulence: DVec3,
    /// Octaves, omega and lambda.
    pub params: Turbulence,
    /// How strongly turbulence changes the density (default 0.5).
    pub depth: f64,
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
    /// Optional turbulence.
    pub turbulence: Option<FogTurbulence>,
    /// The fog's transformation (turbulence space and `up`).
    pub transform: Option<Transform>,
}

impl Default for Fog {
    fn default() -> Self {
        Fog {
            kind: FogKind::Constant,
            distance: 0.0,
            colour: Rgbft::default(),
            up: DVec3::Y,
            turbulence: None,
            transform: None,
        }
    }
}

/// `rainbow { … }`.
#[derive(Clone, Debug, PartialEq)]
pub struct Rainbow {
    /// Start angle of the bow (radians, `angle − width/2`).
    pub angle: f64,
    /// Angular width (radians).
    pub width: f64,
    /// Distance for the fading of the bow with depth.
    pub distance: f64,
    /// Jitter of the index.
    pub jitter: f64,
    /// Unit direction away from the light (antisolar point).
    pub antisolar: DVec3,
    /// Unit up vector, perpendicular to `antisolar`.
    pub up: DVec3,
    /// Unit right vector.
    pub right: DVec3,
    /// Arc angle (degrees).
    pub arc_angle: f64,
    /// Fall-off angle (degrees).
    pub falloff_angle: f64,
    /// Width of the fall-off region (the arc's end zone).
    pub falloff_width: f64,
    /// Colours across the bow.
    pub colours: BlendMap<Rgbft>,
}
