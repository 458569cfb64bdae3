//! A whole parsed scene, ready to render.

use crate::{Camera, Fog, GlobalSettings, LanguageVersion, LightSource, Object, Rainbow, Rgbft, SkySphere};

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
    /// The sky sphere, if any.
    pub sky_sphere: Option<SkySphere>,
    /// Fogs, in the order written.
    pub fogs: Vec<Fog>,
    /// Rainbows, in the order written.
    pub rainbows: Vec<Rainbow>,
    /// Top-level `media { }`: the atmosphere, in written order.
    pub atmosphere: Vec<crate::Media>,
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
            sky_sphere: None,
            fogs: Vec::new(),
            rainbows: Vec::new(),
            atmosphere: Vec::new(),
            settings: GlobalSettings::default(),
            version: LanguageVersion::default(),
        }
    }
}
