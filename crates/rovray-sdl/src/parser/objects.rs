//! Objects: shapes, CSG, `object { }` instances and the object modifiers.

use super::stream::Tok;
use super::transform::is_transform_keyword;
use super::{PResult, Parser};
use crate::diagnostic::Diagnostic;
use crate::keywords::Keyword;
use crate::lexer::{Punct, TokenKind};
use crate::value::Value;
use rovray_scene::{Csg, CsgOp, Object, Shape, Span, Texture};
use std::sync::Arc;

/// Keywords that start an object statement.
pub(super) fn is_object_keyword(k: Keyword) -> bool {
    use Keyword::*;
    matches!(
        k,
        Sphere
            | Box
            | Plane
            | Union
            | Merge
            | Intersection
            | Difference
            | Object
            | LightSource
            | LightGroup
            | Cylinder
            | Cone
            | Torus
            | Disc
            | Blob
            | HeightField
            | Lathe
            | Prism
            | Sor
            | Superellipsoid
            | Text
            | Triangle
            | SmoothTriangle
            | Mesh
            | Mesh2
            | Polygon
            | BicubicPatch
            | Quadric
            | Quartic
            | Cubic
            | Poly
            | Polynomial
            | Isosurface
            | Parametric
            | JuliaFractal
            | SphereSweep
            | Ovus
            | Composite
    )
}

impl Parser {
    /// An object statement (its keyword is the next token).
    pub(super) fn parse_object(&mut self) -> PResult<Object> {
        let t = self.next()?;
        use Keyword::*;
        let Some(k) = t.keyword() else {
            return self.expected("'object'", t);
        };
        match k {
            Sphere => self.parse_sphere(t),
            Box => self.parse_box(t),
            Plane => self.parse_plane(t),
            Union | Composite => self.parse_csg(t, CsgOp::Union, false),
            Merge => self.parse_csg(t, CsgOp::Merge, false),
            Intersection => self.parse_csg(t, CsgOp::Intersection, false),
            Difference => self.parse_csg(t, CsgOp::Intersection, true),
            Object => self.parse_object_instance(t),
            LightSource => self.parse_light_source(t),
            _ if is_object_keyword(k) => self.unsupported_value(t, k.as_str()),
            _ => self.expected("'object'", t),
        }
    }

    /// An object identifier right after a block's `{`, copied.
    fn object_ident_start(&mut self) -> PResult<Option<Object>> {
        let t = self.next()?;
        if let TokenKind::Ident(sym) = t.kind {
            if let Some(Value::Object(o)) = self.scopes.lookup(sym) {
                return Ok(Some((**o).clone()));
            }
        }
        self.unget(t);
        Ok(None)
    }

    fn parse_sphere(&mut self, kw: Tok) -> PResult<Object> {
        self.expect_open("sphere")?;
        if let Some(o) = self.object_ident_start()? {
            return self.finish_object(o, kw, "sphere");
        }
        let centre = self.parse_vector()?;
        self.opt_comma()?;
        let radius = self.parse_float()?;
        self.finish_object(Object::new(Shape::Sphere { centre, radius }, kw.span), kw, "sphere")
    }

    fn parse_box(&mut self, kw: Tok) -> PResult<Object> {
        self.expect_open("box")?;
        if let Some(o) = self.object_ident_start()? {
            return self.finish_object(o, kw, "box");
        }
        let a = self.parse_vector()?;
        self.opt_comma()?;
        let b = self.parse_vector()?;
        let shape = Shape::Box {
            min: a.min(b),
            max: a.max(b),
        };
        self.finish_object(Object::new(shape, kw.span), kw, "box")
    }

    fn parse_plane(&mut self, kw: Tok) -> PResult<Object> {
        self.expect_open("plane")?;
        if let Some(o) = self.object_ident_start()? {
            return self.finish_object(o, kw, "plane");
        }
        let n = self.parse_vector()?;
        self.opt_comma()?;
        let d = self.parse_float()?;
        let len = n.length();
        if len < 1e-10 {
            return self.err(kw.span, "Degenerate plane normal.");
        }
        let shape = Shape::Plane {
            normal: n / len,
            distance: d,
        };
        self.finish_object(Object::new(shape, kw.span), kw, "plane")
    }

    fn parse_object_instance(&mut self, kw: Tok) -> PResult<Object> {
        self.expect_open("object")?;
        let o = match self.object_ident_start()? {
            Some(o) => o,
            None => {
                let t = self.peek()?;
                match t.keyword() {
                    Some(k) if is_object_keyword(k) => self.parse_object()?,
                    _ => return self.expected("'object identifier'", t),
                }
            }
        };
        self.finish_object(o, kw, "object")
    }

    fn parse_csg(&mut self, kw: Tok, op: CsgOp, difference: bool) -> PResult<Object> {
        let name = kw.keyword().map_or("union", |k| k.as_str());
        self.expect_open(name)?;
        if let Some(o) = self.object_ident_start()? {
            return self.finish_object(o, kw, name);
        }
        let mut children: Vec<Object> = Vec::new();
        loop {
            let t = self.peek()?;
            match t.keyword() {
                Some(k) if is_object_keyword(k) => {
                    let mut child = self.parse_object()?;
                    if difference && !children.is_empty() {
                        child.invert();
                    }
                    children.push(child);
                }
                _ => break,
            }
        }
        if children.len() < 2 {
            self.warn(kw.span, "Should have at least 2 objects in csg.");
        }
        let obj = Object::new(Shape::Csg(Csg { op, children }), kw.span);
        self.finish_object(obj, kw, name)
    }

    /// Reads the object modifiers up to the closing `}` and sets the span.
    pub(super) fn finish_object(&mut self, mut obj: Object, kw: Tok, block: &str) -> PResult<Object> {
        let close = self.object_mods(&mut obj, block)?;
        obj.span = Span {
            end: close.span.end,
            ..kw.span
        };
        Ok(obj)
    }

    /// The object's outermost texture, created from the defaults if absent.
    fn texture_of(&self, obj: &mut Object) -> Texture {
        match obj.texture.take() {
            Some(t) => Arc::try_unwrap(t).unwrap_or_else(|t| (*t).clone()),
            None => self.defaults.texture(),
        }
    }

    /// Object modifiers in any order, up to and including `}`.
    fn object_mods(&mut self, obj: &mut Object, block: &str) -> PResult<Tok> {
        use Keyword::*;
        loop {
            let t = self.next()?;
            let Some(k) = t.keyword() else {
                if t.is(Punct::RBrace) {
                    return Ok(t);
                }
                if self.starts_colour(t) {
                    self.parse_colour()?;
                    self.warn(t.span, "Quick color belongs in texture. Color ignored.");
                    continue;
                }
                return self.no_matching(block, t);
            };
            match k {
                _ if is_transform_keyword(k) => {
                    let (op, tr) = self.parse_transform_statement(t)?;
                    obj.apply(op, &tr);
                }
                Texture => {
                    // A new texture is layered over the ones already attached.
                    self.expect_open("texture")?;
                    let new = self.parse_texture_body()?;
                    let tex = match obj.texture.take() {
                        Some(old) => {
                            let mut t = Arc::try_unwrap(old).unwrap_or_else(|t| (*t).clone());
                            t.layers.extend(new.layers);
                            t
                        }
                        None => new,
                    };
                    obj.texture = Some(Arc::new(tex));
                }
                Pigment => {
                    self.expect_open("pigment")?;
                    let mut tex = self.texture_of(obj);
                    let top = tex.layers.last_mut().expect("layer");
                    top.pigment = self.parse_pigment_body(std::mem::take(&mut top.pigment))?;
                    obj.texture = Some(Arc::new(tex));
                }
                Finish => {
                    self.expect_open("finish")?;
                    let mut tex = self.texture_of(obj);
                    let top = tex.layers.last_mut().expect("layer");
                    top.finish = self.parse_finish_body(top.finish.clone())?;
                    obj.texture = Some(Arc::new(tex));
                }
                Normal => {
                    self.expect_open("normal")?;
                    let mut tex = self.texture_of(obj);
                    let top = tex.layers.last_mut().expect("layer");
                    top.normal = Some(self.parse_normal_body(top.normal.take())?);
                    obj.texture = Some(Arc::new(tex));
                }
                Interior => {
                    self.expect_open("interior")?;
                    let base = obj.interior.as_deref().cloned().unwrap_or_default();
                    obj.interior = Some(Arc::new(self.parse_interior_body(base)?));
                }
                InteriorTexture => {
                    self.expect_open("interior_texture")?;
                    obj.interior_texture = Some(Arc::new(self.parse_texture_body()?));
                }
                Material => return self.unsupported_value(t, "material"),
                NoShadow => obj.flags.no_shadow = true,
                NoImage => obj.flags.no_image = self.optional_bool()?,
                NoReflection => obj.flags.no_reflection = self.optional_bool()?,
                DoubleIlluminate => obj.flags.double_illuminate = self.optional_bool()?,
                Hollow => obj.flags.hollow = Some(self.optional_bool()?),
                NoRadiosity | Hierarchy => {
                    self.optional_bool()?;
                }
                SplitUnion => {
                    self.parse_float()?;
                }
                Inverse => obj.invert(),
                Dtag => {
                    self.parse_string()?;
                }
                Photons | Radiosity => {
                    // Without global photons or radiosity these have no effect.
                    self.expect_open(k.as_str())?;
                    self.skip_balanced()?;
                }
                BoundedBy | ClippedBy => return self.unsupported_value(t, k.as_str()),
                UvMapping | CutawayTextures | Sturm | Open => {
                    return Err(self.diag(Diagnostic::unsupported(t.span, k.as_str())));
                }
                _ => return self.no_matching(block, t),
            }
        }
    }

    /// Skips tokens up to the `}` closing a block whose `{` was read.
    pub(super) fn skip_balanced(&mut self) -> PResult<()> {
        self.while_skipping(|p| {
            let mut depth = 1;
            while depth > 0 {
                let t = p.next()?;
                match t.kind {
                    TokenKind::Punct(Punct::LBrace) => depth += 1,
                    TokenKind::Punct(Punct::RBrace) => depth -= 1,
                    TokenKind::Eof => return p.no_matching("block", t),
                    _ => {}
                }
            }
            Ok(())
        })
    }
}
