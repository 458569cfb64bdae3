//! Values of the scene language: numbers with 1–5 components, strings, and
//! the scene types (objects, textures, …). Large values are shared with
//! `Rc` and copied only when modified.

use crate::intern::Sym;
use rovray_scene::{BlendMap, Camera, FileId, Finish, Interior, Object, Pigment, Rgbft, Span, Texture, Transform};
use std::rc::Rc;

/// A number: a float (`n == 1`), or a vector of 2–5 components (5 is a colour).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Num {
    /// Number of components.
    pub n: u8,
    /// Components; unused ones are 0.
    pub v: [f64; 5],
}

impl Num {
    /// A float.
    pub fn float(x: f64) -> Self {
        Num {
            n: 1,
            v: [x, 0.0, 0.0, 0.0, 0.0],
        }
    }

    /// A vector from components.
    pub fn vector(c: &[f64]) -> Self {
        let mut v = [0.0; 5];
        v[..c.len()].copy_from_slice(c);
        Num { n: c.len() as u8, v }
    }

    /// A 3-vector.
    pub fn vec3(x: f64, y: f64, z: f64) -> Self {
        Num::vector(&[x, y, z])
    }

    /// Promotes to `n` components: a float is replicated, a shorter vector
    /// padded with zeros.
    pub fn promote(self, n: u8) -> Self {
        if self.n >= n {
            return self;
        }
        let mut v = self.v;
        if self.n == 1 {
            v[1..n as usize].fill(self.v[0]);
        }
        Num { n, v }
    }

    /// The colour this number stands for (channels rounded to `f32`).
    pub fn to_rgbft(self) -> Rgbft {
        let v = self.v;
        Rgbft::new(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32, v[4] as f32)
    }

    /// The number as POV-Ray stores it in a colour identifier: components
    /// rounded through `f32`.
    pub fn rounded_to_f32(mut self) -> Self {
        for c in &mut self.v {
            *c = *c as f32 as f64;
        }
        self
    }

    /// Name of the type, as POV-Ray's messages call it.
    pub fn type_name(self) -> &'static str {
        match self.n {
            1 => "float",
            2 => "uv vector",
            3 => "vector",
            4 => "4D vector",
            _ => "color",
        }
    }
}

/// A user macro.
#[derive(Debug, PartialEq)]
pub struct MacroDef {
    /// Its name.
    pub name: Sym,
    /// Parameter names.
    pub params: Vec<Sym>,
    /// File holding the body.
    pub file: FileId,
    /// Token index of the first body token.
    pub body_start: usize,
    /// Token index of the `#` of the closing `#end`.
    pub body_end: usize,
    /// Where it was defined.
    pub span: Span,
}

/// A `material`: what it sets of an object's texture and interior.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Material {
    /// The surface texture.
    pub texture: Option<std::sync::Arc<Texture>>,
    /// The texture seen from inside.
    pub interior_texture: Option<std::sync::Arc<Texture>>,
    /// The interior.
    pub interior: Option<std::sync::Arc<Interior>>,
}

/// An array value.
#[derive(Clone, Debug, PartialEq)]
pub struct Array {
    /// Size of each dimension.
    pub dims: Vec<usize>,
    /// Elements in row-major order; `None` until assigned.
    pub elems: Vec<Option<Value>>,
}

impl Array {
    /// Flat index of a subscript list, if in range.
    pub fn flat_index(&self, idx: &[usize]) -> Option<usize> {
        if idx.len() != self.dims.len() {
            return None;
        }
        let mut flat = 0;
        for (&i, &d) in idx.iter().zip(&self.dims) {
            if i >= d {
                return None;
            }
            flat = flat * d + i;
        }
        Some(flat)
    }

    /// The type name of the stored elements, if any is set.
    pub fn element_type(&self) -> Option<&'static str> {
        self.elems.iter().flatten().next().map(Value::type_name)
    }
}

/// Any value an identifier can hold.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// Float, vector or colour.
    Num(Num),
    /// A string.
    Str(Rc<str>),
    /// An object (or light source).
    Object(Rc<Object>),
    /// A texture (possibly layered).
    Texture(Rc<Texture>),
    /// A pigment.
    Pigment(Rc<Pigment>),
    /// A normal.
    Normal(Rc<rovray_scene::Normal>),
    /// A finish.
    Finish(Rc<Finish>),
    /// An interior.
    Interior(Rc<Interior>),
    /// A material.
    Material(Rc<Material>),
    /// A `media { }` block.
    Media(Rc<rovray_scene::Media>),
    /// A camera.
    Camera(Rc<Camera>),
    /// A transformation.
    Transform(Rc<Transform>),
    /// A colour map.
    ColourMap(Rc<BlendMap<Rgbft>>),
    /// A sky sphere.
    SkySphere(Rc<rovray_scene::SkySphere>),
    /// A function.
    Function(std::sync::Arc<rovray_scene::Function>),
    /// An open data file (`#fopen`).
    File(crate::parser::FileHandle),
    /// A fog.
    Fog(Rc<rovray_scene::Fog>),
    /// A rainbow.
    Rainbow(Rc<rovray_scene::Rainbow>),
    /// An array.
    Array(Rc<Array>),
    /// A spline (`spline { … }`), called as `S(t)`.
    Spline(Rc<rovray_scene::Spline>),
    /// A macro.
    Macro(Rc<MacroDef>),
    /// A value of a kind rovray does not evaluate yet (`normal`, `function`,
    /// …); the feature was reported when it was declared.
    Unsupported(Rc<crate::diagnostic::Diagnostic>),
}

impl Value {
    /// The value's type as POV-Ray's messages name it.
    pub fn type_name(&self) -> &'static str {
        match self {
            Value::Num(n) => n.type_name(),
            Value::Str(_) => "string",
            Value::Object(_) => "object",
            Value::Texture(_) => "texture",
            Value::Pigment(_) => "pigment",
            Value::Normal(_) => "normal",
            Value::Finish(_) => "finish",
            Value::Interior(_) => "interior",
            Value::Material(_) => "material",
            Value::Media(_) => "media",
            Value::Camera(_) => "camera",
            Value::Transform(_) => "transform",
            Value::ColourMap(_) => "color_map",
            Value::SkySphere(_) => "sky_sphere",
            Value::File(_) => "file identifier",
            Value::Function(_) => "function",
            Value::Fog(_) => "fog",
            Value::Rainbow(_) => "rainbow",
            Value::Array(_) => "array",
            Value::Macro(_) => "macro",
            Value::Spline(_) => "spline",
            Value::Unsupported(_) => "unsupported value",
        }
    }
}
