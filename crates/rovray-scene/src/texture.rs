//! Textures: pigment, normal and finish layers, and the object interior.

use crate::{BlendMap, Pattern, Rgb, Rgbft, Transform};

/// The colour of a surface point.
#[derive(Clone, Debug, PartialEq)]
pub enum Pigment {
    /// One colour everywhere.
    Solid(Rgbft),
    /// A pattern looked up in a colour map.
    Colours {
        /// The pattern.
        pattern: Box<Pattern>,
        /// Its colour map.
        map: BlendMap<Rgbft>,
    },
    /// A pattern selecting between whole pigments (`checker` lists, `pigment_map`).
    Pigments {
        /// The pattern.
        pattern: Box<Pattern>,
        /// Its pigment map.
        map: BlendMap<Pigment>,
    },
    /// `image_map`: colours read from an image; the pattern holds the
    /// transformations and warps, its kind the image.
    Image(Box<Pattern>),
}

impl Default for Pigment {
    fn default() -> Self {
        Pigment::Solid(Rgbft::default())
    }
}

impl Pigment {
    /// Applies an object or texture transformation to the pigment's space.
    /// Entries of a pigment map are not transformed: they are evaluated at
    /// the point the outer pattern's warps produced, as in POV-Ray.
    pub fn transform(&mut self, t: &Transform) {
        match self {
            Pigment::Solid(_) => {}
            Pigment::Colours { pattern, .. } | Pigment::Pigments { pattern, .. } | Pigment::Image(pattern) => {
                pattern.transform(t)
            }
        }
    }

    /// Whether the pigment, or one in its map, is mapped by uv coordinates.
    pub fn uses_uv_mapping(&self) -> bool {
        match self {
            Pigment::Pigments { pattern, map } => {
                pattern.kind == crate::PatternKind::UvMapping || map.entries.iter().any(|(_, p)| p.uses_uv_mapping())
            }
            _ => false,
        }
    }

    /// Whether any colour the pigment can produce has filter or transmit.
    pub fn may_be_transparent(&self) -> bool {
        match self {
            Pigment::Solid(c) => !c.is_opaque(),
            Pigment::Colours { map, .. } => map.entries.iter().any(|(_, c)| !c.is_opaque()),
            Pigment::Pigments { map, .. } => map.entries.iter().any(|(_, p)| p.may_be_transparent()),
            Pigment::Image(pattern) => match &pattern.kind {
                crate::PatternKind::ImageMap(m) => m.image.may_be_transparent() || m.once,
                _ => false,
            },
        }
    }
}

/// A normal pattern: perturbs the surface normal.
#[derive(Clone, Debug, PartialEq)]
pub struct Normal {
    /// The pattern.
    pub pattern: Pattern,
    /// Bump amount (`bump_size`, or the number after the pattern).
    pub amount: f32,
    /// Sample spacing for patterns without their own normal function.
    pub accuracy: f32,
    /// `no_bump_scale`.
    pub no_bump_scale: bool,
    /// `normal_map` (or a normal list) or `slope_map`.
    pub map: Option<NormalMap>,
}

/// The map of a normal pattern.
#[derive(Clone, Debug, PartialEq)]
pub enum NormalMap {
    /// `normal_map` or `checker normal {…}, normal {…}`: whole normals
    /// blended by the pattern value.
    Normals(BlendMap<Normal>),
    /// `slope_map`: the pattern value reshaped by heights and slopes
    /// (`<height, slope>` per entry).
    Slopes(BlendMap<[f64; 2]>),
}

impl Normal {
    /// Whether the normal, or one in its map, is mapped by uv coordinates.
    pub fn uses_uv_mapping(&self) -> bool {
        self.pattern.kind == crate::PatternKind::UvMapping
            || matches!(&self.map, Some(NormalMap::Normals(m)) if m.entries.iter().any(|(_, n)| n.uses_uv_mapping()))
    }

    /// Applies an object or texture transformation to the normal's space.
    pub fn transform(&mut self, t: &Transform) {
        self.pattern.transform(t);
    }
}

/// How a surface reacts to light. Values are `f32` as POV-Ray stores them.
#[derive(Clone, Debug, PartialEq)]
pub struct Finish {
    /// Ambient colour.
    pub ambient: Rgb,
    /// Emitted colour.
    pub emission: Rgb,
    /// Diffuse amount on the lit side.
    pub diffuse: f32,
    /// Diffuse amount on the back side.
    pub diffuse_back: f32,
    /// Exponent of the diffuse cosine.
    pub brilliance: f32,
    /// Random darkening amount.
    pub crand: f32,
    /// Phong highlight amount.
    pub phong: f32,
    /// Phong exponent.
    pub phong_size: f32,
    /// Specular highlight amount.
    pub specular: f32,
    /// Specular exponent, `1 / roughness`.
    pub roughness_exponent: f32,
    /// Metallic tint of highlights.
    pub metallic: f32,
    /// Reflection at normal incidence (or minimum).
    pub reflection_min: Rgb,
    /// Reflection at grazing incidence (or maximum).
    pub reflection_max: Rgb,
    /// Falloff exponent of variable reflection.
    pub reflection_falloff: f32,
    /// Exponent applied to reflected colours.
    pub reflection_exponent: f32,
    /// Whether reflection follows the Fresnel equations.
    pub fresnel: bool,
    /// Metallic tint of reflections.
    pub reflection_metallic: f32,
    /// Whether reflected energy is taken from transmission.
    pub conserve_energy: bool,
    /// `irid { amount thickness t turbulence u }`: thin-film interference.
    pub irid: Irid,
}

/// Iridescence of a finish.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Irid {
    /// Strength (0: off).
    pub amount: f32,
    /// Film thickness.
    pub thickness: f32,
    /// Random variation of the thickness.
    pub turbulence: f32,
}

impl Default for Finish {
    fn default() -> Self {
        Finish {
            ambient: Rgb::splat(0.1),
            emission: Rgb::BLACK,
            diffuse: 0.6,
            diffuse_back: 0.0,
            brilliance: 1.0,
            crand: 0.0,
            phong: 0.0,
            phong_size: 40.0,
            specular: 0.0,
            roughness_exponent: 1.0 / 0.05,
            metallic: 0.0,
            reflection_min: Rgb::BLACK,
            reflection_max: Rgb::BLACK,
            reflection_falloff: 1.0,
            reflection_exponent: 1.0,
            fresnel: false,
            reflection_metallic: 0.0,
            conserve_energy: false,
            irid: Irid::default(),
        }
    }
}

impl Finish {
    /// Whether the finish reflects anything.
    pub fn reflects(&self) -> bool {
        !self.reflection_max.is_near_zero(1e-30) || !self.reflection_min.is_near_zero(1e-30)
    }
}

/// One layer of a texture.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Layer {
    /// The layer's colour.
    pub pigment: Pigment,
    /// The layer's normal perturbation, if any.
    pub normal: Option<Normal>,
    /// The layer's finish.
    pub finish: Finish,
}

impl Layer {
    /// Applies a transformation to the layer's patterns.
    pub fn transform(&mut self, t: &Transform) {
        self.pigment.transform(t);
        if let Some(n) = &mut self.normal {
            n.transform(t);
        }
    }
}

/// A texture: one or more layers, bottom layer first (as written), or a
/// patterned texture (`texture_map`, `checker texture{…} texture{…}`,
/// `average`) whose entries are whole textures.
#[derive(Clone, Debug, PartialEq)]
pub struct Texture {
    /// The layers (unused when `map` is set).
    pub layers: Vec<Layer>,
    /// A patterned texture.
    pub map: Option<Box<TextureMap>>,
}

/// A pattern choosing between (or averaging) whole textures.
#[derive(Clone, Debug, PartialEq)]
pub struct TextureMap {
    /// The pattern (for `average`, only its warps are used).
    pub pattern: Pattern,
    /// `average`: the entries are mixed by weight instead of by pattern.
    pub average: bool,
    /// The entries.
    pub entries: BlendMap<Texture>,
}

impl Default for Texture {
    fn default() -> Self {
        Texture {
            layers: vec![Layer::default()],
            map: None,
        }
    }
}

impl Texture {
    /// A plain texture of these layers.
    pub fn layered(layers: Vec<Layer>) -> Self {
        Texture { layers, map: None }
    }

    /// Applies a transformation to every layer, or to the pattern of a
    /// patterned texture (its entries are evaluated at the pattern's point,
    /// so they are not transformed themselves, as in POV-Ray).
    pub fn transform(&mut self, t: &Transform) {
        if let Some(m) = &mut self.map {
            m.pattern.transform(t);
            return;
        }
        for l in &mut self.layers {
            l.transform(t);
        }
    }

    /// Whether the texture, or a pigment in it, is mapped by uv coordinates.
    pub fn uses_uv_mapping(&self) -> bool {
        match &self.map {
            Some(m) => {
                m.pattern.kind == crate::PatternKind::UvMapping
                    || m.entries.entries.iter().any(|(_, t)| t.uses_uv_mapping())
            }
            None => self
                .layers
                .iter()
                .any(|l| l.pigment.uses_uv_mapping() || l.normal.as_ref().is_some_and(Normal::uses_uv_mapping)),
        }
    }

    /// Whether some layer may let light through (decides shadow tests).
    pub fn may_be_transparent(&self) -> bool {
        match &self.map {
            Some(m) => m.entries.entries.iter().any(|(_, t)| t.may_be_transparent()),
            None => self.layers.iter().any(|l| l.pigment.may_be_transparent()),
        }
    }
}

/// What is inside an object: index of refraction and attenuation.
#[derive(Clone, Debug, PartialEq)]
pub struct Interior {
    /// Index of refraction.
    pub ior: f32,
    /// Faked caustics amount.
    pub caustics: f32,
    /// Distance at which light is attenuated to half (0: off).
    pub fade_distance: f32,
    /// Exponent of the attenuation.
    pub fade_power: f32,
    /// Colour light fades to.
    pub fade_colour: Rgb,
    /// Dispersion factor (1: none).
    pub dispersion: f32,
    /// Number of dispersion samples.
    pub dispersion_samples: u32,
    /// Obsolete `refraction` multiplier.
    pub old_refraction: f32,
    /// `media { }` blocks, in written order.
    pub media: Vec<crate::Media>,
}

impl Default for Interior {
    fn default() -> Self {
        Interior {
            ior: 1.0,
            caustics: 0.0,
            fade_distance: 0.0,
            fade_power: 0.0,
            fade_colour: Rgb::BLACK,
            dispersion: 1.0,
            dispersion_samples: 7,
            old_refraction: 1.0,
            media: Vec::new(),
        }
    }
}
