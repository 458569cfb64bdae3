//! A whole parsed scene, ready to render.

use crate::{Camera, GlobalSettings, LanguageVersion, LightSource, Object, Rgbft};

/// Everything the renderer needs.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// The camera.
    pub camera: Camera,
    /// Light sources, with CSG transformations already applied.
    pub lights: Vec<LightSource>,
    /// Top-level objects; every leaf has a texture and an interior.
    pub objects: Vec<Object>,
    /// Colour of rays that hit nothing (as written; f and t kept).
    pub background: Rgbft,
    /// `global_settings`.
    pub settings: GlobalSettings,
    /// The language version state at the end of parsing.
    pub version: LanguageVersion,
}

impl Default for Scene {
    fn default() -> Self {
        Scene {
            camera: Camera::default(),
            lights: Vec::new(),
            objects: Vec::new(),
            background: Rgbft::new(0.0, 0.0, 0.0, 0.0, 1.0),
            settings: GlobalSettings::default(),
            version: LanguageVersion::default(),
        }
    }
}
