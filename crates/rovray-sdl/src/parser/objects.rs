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
        self.nested(t.span, |p| p.parse_object_from(t))
    }

    /// An object statement whose keyword `t` has been read.
    fn parse_object_from(&mut self, t: Tok) -> PResult<Object> {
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
            LightGroup => self.parse_csg(t, CsgOp::Union, false),
            Intersection => self.parse_csg(t, CsgOp::Intersection, false),
            Difference => self.parse_csg(t, CsgOp::Intersection, true),
            Object => self.parse_object_instance(t),
            Cylinder => self.parse_cylinder(t),
            Cone => self.parse_cone(t),
            Disc => self.parse_disc(t),
            Torus => self.parse_torus(t),
            Ovus => self.parse_ovus(t),
            SphereSweep => self.parse_sphere_sweep(t),
            Parametric => self.parse_parametric(t),
            Quadric => self.parse_quadric(t),
            Poly => {
                self.expect_open("poly")?;
                if let Some(o) = self.object_ident_start()? {
                    return self.finish_object(o, t, "poly");
                }
                let order = self.parse_float()? as i64;
                self.opt_comma()?;
                self.parse_poly_coeffs(t, order, "poly")
            }
            Cubic => {
                self.expect_open("cubic")?;
                if let Some(o) = self.object_ident_start()? {
                    return self.finish_object(o, t, "cubic");
                }
                self.parse_poly_coeffs(t, 3, "cubic")
            }
            Quartic => {
                self.expect_open("quartic")?;
                if let Some(o) = self.object_ident_start()? {
                    return self.finish_object(o, t, "quartic");
                }
                self.parse_poly_coeffs(t, 4, "quartic")
            }
            Polynomial => self.parse_polynomial(t),
            LightSource => self.parse_light_source(t),
            Text => self.parse_text_object(t),
            Triangle => self.parse_triangle(t),
            SmoothTriangle => self.parse_smooth_triangle(t),
            Mesh => self.parse_mesh(t),
            Mesh2 => self.parse_mesh2(t),
            Polygon => self.parse_polygon(t),
            Superellipsoid => self.parse_superellipsoid(t),
            Lathe => self.parse_lathe(t),
            Sor => self.parse_sor(t),
            Prism => self.parse_prism(t),
            Blob => self.parse_blob(t),
            Isosurface => self.parse_isosurface(t),
            HeightField => self.parse_height_field(t),
            BicubicPatch => self.parse_bicubic_patch(t),
            JuliaFractal => self.parse_julia_fractal(t),
            _ if is_object_keyword(k) => self.unsupported_value(t, k.as_str()),
            _ => self.expected("'object'", t),
        }
    }

    /// An object identifier right after a block's `{`, copied.
    pub(super) fn object_ident_start(&mut self) -> PResult<Option<Object>> {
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

    fn parse_cylinder(&mut self, kw: Tok) -> PResult<Object> {
        self.expect_open("cylinder")?;
        if let Some(o) = self.object_ident_start()? {
            return self.finish_object(o, kw, "cylinder");
        }
        let apex = self.parse_vector()?;
        self.opt_comma()?;
        let base = self.parse_vector()?;
        self.opt_comma()?;
        let radius = self.parse_float()?;
        if (apex - base).length() < 1e-10 {
            return self.err(kw.span, "Degenerate cylinder, base point = apex point.");
        }
        let open = self.accept_kw(Keyword::Open)?.is_some();
        let shape = Shape::Cylinder {
            apex,
            base,
            radius,
            open,
        };
        self.finish_object(Object::new(shape, kw.span), kw, "cylinder")
    }

    fn parse_cone(&mut self, kw: Tok) -> PResult<Object> {
        self.expect_open("cone")?;
        if let Some(o) = self.object_ident_start()? {
            return self.finish_object(o, kw, "cone");
        }
        let apex = self.parse_vector()?;
        self.opt_comma()?;
        let apex_radius = self.parse_float()?;
        self.opt_comma()?;
        let base = self.parse_vector()?;
        self.opt_comma()?;
        let base_radius = self.parse_float()?;
        if (apex - base).length() < 1e-10 {
            return self.err(kw.span, "Degenerate cone/cylinder.");
        }
        let open = self.accept_kw(Keyword::Open)?.is_some();
        let shape = Shape::Cone {
            apex,
            apex_radius,
            base,
            base_radius,
            open,
        };
        self.finish_object(Object::new(shape, kw.span), kw, "cone")
    }

    fn parse_disc(&mut self, kw: Tok) -> PResult<Object> {
        self.expect_open("disc")?;
        if let Some(o) = self.object_ident_start()? {
            return self.finish_object(o, kw, "disc");
        }
        let centre = self.parse_vector()?;
        self.opt_comma()?;
        let n = self.parse_vector()?;
        self.opt_comma()?;
        let radius = self.parse_float()?;
        let mut hole = 0.0;
        loop {
            self.opt_comma()?;
            let next = self.peek()?;
            if !self.starts_expression(next) {
                break;
            }
            hole = self.parse_float()?;
        }
        let normal = n * (1.0 / n.length());
        let shape = Shape::Disc {
            centre,
            normal,
            radius,
            hole,
        };
        self.finish_object(Object::new(shape, kw.span), kw, "disc")
    }

    fn parse_torus(&mut self, kw: Tok) -> PResult<Object> {
        self.expect_open("torus")?;
        if let Some(o) = self.object_ident_start()? {
            return self.finish_object(o, kw, "torus");
        }
        let major = self.parse_float()?;
        self.opt_comma()?;
        let minor = self.parse_float()?;
        let shape = Shape::Torus {
            major,
            minor,
            sturm: false,
        };
        self.finish_object(Object::new(shape, kw.span), kw, "torus")
    }

    /// `sphere_sweep { linear_spline | b_spline | cubic_spline N, centre,
    /// radius, … [tolerance T] }`.
    fn parse_sphere_sweep(&mut self, kw: Tok) -> PResult<Object> {
        use rovray_scene::SweepSpline;
        self.expect_open("sphere_sweep")?;
        if let Some(o) = self.object_ident_start()? {
            return self.finish_object(o, kw, "sphere_sweep");
        }
        let t = self.next()?;
        let (spline, least, name) = match t.keyword() {
            Some(Keyword::LinearSpline) => (SweepSpline::Linear, 2, "linear"),
            Some(Keyword::CubicSpline) => (SweepSpline::CatmullRom, 4, "cubic"),
            Some(Keyword::BSpline) => (SweepSpline::BSpline, 4, "b-spline"),
            _ => return self.expected("'linear_spline', 'b_spline' or 'cubic_spline'", t),
        };
        let count_at = self.peek()?.span;
        let count = self.parse_float()?;
        if count < least as f64 {
            let words = if least == 2 { "two" } else { "four" };
            return self.err(
                count_at,
                format!("Attempt to use less than {words} modeling spheres in {name} sphere sweep."),
            );
        }
        let mut spheres = Vec::with_capacity((count as usize).min(1024));
        for _ in 0..count as usize {
            self.opt_comma()?;
            let centre = self.parse_vector()?;
            self.opt_comma()?;
            let radius = self.parse_float()?;
            spheres.push((centre, radius));
        }
        let mut tolerance = 1e-6;
        let t = self.peek()?;
        if t.is_kw(Keyword::Tolerance) {
            self.next()?;
            tolerance = self.parse_float()?;
        }
        let shape = Shape::SphereSweep {
            spline,
            spheres,
            tolerance,
        };
        self.finish_object(Object::new(shape, kw.span), kw, "sphere_sweep")
    }

    /// `ovus { bottom, top }`. A top radius of twice the bottom one or more
    /// leaves only the top sphere, which POV-Ray substitutes with a warning.
    fn parse_ovus(&mut self, kw: Tok) -> PResult<Object> {
        self.expect_open("ovus")?;
        if let Some(o) = self.object_ident_start()? {
            return self.finish_object(o, kw, "ovus");
        }
        let bottom = self.parse_float()?;
        self.opt_comma()?;
        let top = self.parse_float()?;
        if bottom < 0.0 || top < 0.0 {
            return self.err(kw.span, "Both Ovus radii must be positive");
        }
        let shape = if top < 2.0 * bottom {
            Shape::Ovus {
                bottom,
                top,
                sturm: false,
            }
        } else {
            self.warn(
                kw.span,
                "Ovus second radius should be less than twice first radius\nSubstituing a sphere to ovus as it would be identical & simpler",
            );
            Shape::Sphere {
                centre: rovray_scene::glam::DVec3::new(0.0, bottom, 0.0),
                radius: top,
            }
        };
        self.finish_object(Object::new(shape, kw.span), kw, "ovus")
    }

    fn parse_quadric(&mut self, kw: Tok) -> PResult<Object> {
        self.expect_open("quadric")?;
        if let Some(o) = self.object_ident_start()? {
            return self.finish_object(o, kw, "quadric");
        }
        let sq = self.parse_vector()?;
        self.opt_comma()?;
        let mixed = self.parse_vector()?;
        self.opt_comma()?;
        let lin = self.parse_vector()?;
        self.opt_comma()?;
        let c = self.parse_float()?;
        let coeffs = [sq.x, sq.y, sq.z, mixed.x, mixed.y, mixed.z, lin.x, lin.y, lin.z, c];
        self.finish_object(Object::new(Shape::Quadric { coeffs }, kw.span), kw, "quadric")
    }

    /// The `< … >` coefficients of a polynomial of `order` (block opened).
    fn parse_poly_coeffs(&mut self, kw: Tok, order: i64, block: &str) -> PResult<Object> {
        if !(2..=35).contains(&order) {
            return self.err(kw.span, "Order of poly is out of range.");
        }
        let count = ((order + 1) * (order + 2) * (order + 3) / 6) as usize;
        self.expect(Punct::Lt)?;
        let mut coeffs = Vec::with_capacity(count);
        self.with_directives_enabled(|p| {
            for i in 0..count {
                if i > 0 {
                    p.opt_comma()?;
                }
                coeffs.push(p.parse_float()?);
            }
            Ok(())
        })?;
        let close = self.next()?;
        if !close.is(Punct::Gt) {
            return self.expected("'>'", close);
        }
        let shape = Shape::Poly {
            order: order as u32,
            coeffs,
            sturm: false,
        };
        self.finish_object(Object::new(shape, kw.span), kw, block)
    }

    /// `polynomial { order, xyz(i,j,k): value, … }`.
    fn parse_polynomial(&mut self, kw: Tok) -> PResult<Object> {
        self.expect_open("polynomial")?;
        if let Some(o) = self.object_ident_start()? {
            return self.finish_object(o, kw, "polynomial");
        }
        let order = self.parse_float()? as i64;
        if !(2..=35).contains(&order) {
            return self.err(kw.span, "Order of polynom is out of range.");
        }
        let n = order as usize;
        let mut coeffs = vec![0.0; (n + 1) * (n + 2) * (n + 3) / 6];
        loop {
            self.opt_comma()?;
            let Some(t) = self.accept_kw(Keyword::Xyz)? else { break };
            self.expect(Punct::LParen)?;
            let i = self.parse_float()? as i64;
            self.expect(Punct::Comma)?;
            let j = self.parse_float()? as i64;
            self.expect(Punct::Comma)?;
            let k = self.parse_float()? as i64;
            self.expect(Punct::RParen)?;
            self.expect(Punct::Colon)?;
            let v = self.parse_float()?;
            if i < 0 || j < 0 || k < 0 || i + j + k > order {
                return self.err(t.span, "Coefficient of polynom is out of range.");
            }
            let (a, b, c) = (n - i as usize, n - i as usize - j as usize, n - (i + j + k) as usize);
            let binom = |n: usize, k: usize| -> usize {
                if k > n {
                    return 0;
                }
                (0..k).fold(1, |acc, x| acc * (n - x) / (x + 1))
            };
            coeffs[binom(a + 2, 3) + binom(b + 1, 2) + c] = v;
        }
        let shape = Shape::Poly {
            order: order as u32,
            coeffs,
            sturm: false,
        };
        self.finish_object(Object::new(shape, kw.span), kw, "polynomial")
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
        let light_group = kw.is_kw(Keyword::LightGroup).then_some(false);
        if children.len() < 2 && light_group.is_none() {
            self.warn(kw.span, "Should have at least 2 objects in csg.");
        }
        let obj = Object::new(
            Shape::Csg(Csg {
                op,
                children,
                light_group,
                placement: None,
            }),
            kw.span,
        );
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
    /// A `pigment`, `finish` or `normal` block (keyword `k` read) applied to
    /// the top layer of `texture` (the default texture when there is none),
    /// as on an object or a blob component.
    pub(super) fn texture_part(&mut self, k: Keyword, texture: Option<Arc<Texture>>) -> PResult<Arc<Texture>> {
        self.expect_open(k.as_str())?;
        let mut tex = match texture {
            Some(t) => Arc::try_unwrap(t).unwrap_or_else(|t| (*t).clone()),
            None => self.defaults.texture(),
        };
        let top = tex.layers.last_mut().expect("layer");
        match k {
            Keyword::Pigment => top.pigment = self.parse_pigment_body(std::mem::take(&mut top.pigment))?,
            Keyword::Finish => top.finish = self.parse_finish_body(top.finish.clone())?,
            _ => top.normal = Some(self.parse_normal_body(top.normal.take())?),
        }
        Ok(Arc::new(tex))
    }

    /// A `texture { }` statement (keyword `at` read) layered over the
    /// texture already attached, if any.
    pub(super) fn layer_texture(&mut self, at: Tok, old: Option<Arc<Texture>>) -> PResult<Arc<Texture>> {
        self.expect_open("texture")?;
        let new = self.parse_texture_body()?;
        Ok(Arc::new(match old {
            Some(old) => {
                let old = Arc::try_unwrap(old).unwrap_or_else(|t| (*t).clone());
                self.stack_layers(at, vec![old, new])?
            }
            None => new,
        }))
    }

    /// Object modifiers in any order, up to and including `}`.
    fn object_mods(&mut self, obj: &mut Object, block: &str) -> PResult<Tok> {
        use Keyword::*;
        // `uv_mapping` maps the texture the statements after it build.
        let mut uv_mapping = false;
        loop {
            let t = self.next()?;
            let Some(k) = t.keyword() else {
                if t.is(Punct::RBrace) {
                    if uv_mapping {
                        if let Some(tex) = obj.texture.take() {
                            let tex = Arc::try_unwrap(tex).unwrap_or_else(|t| (*t).clone());
                            obj.texture = Some(Arc::new(super::texture::uv_mapped_texture(tex)));
                        }
                    }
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
                    // A uv-mapped texture does not move with the object.
                    let kept = if uv_mapping { obj.texture.take() } else { None };
                    obj.apply(op, &tr);
                    if kept.is_some() {
                        obj.texture = kept;
                    }
                }
                Texture => {
                    let old = obj.texture.take();
                    obj.texture = Some(self.layer_texture(t, old)?);
                }
                Pigment | Finish | Normal => {
                    let old = obj.texture.take();
                    obj.texture = Some(self.texture_part(k, old)?);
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
                Material => {
                    self.expect_open("material")?;
                    let base = crate::value::Material {
                        texture: obj.texture.take(),
                        interior_texture: obj.interior_texture.take(),
                        interior: obj.interior.take(),
                    };
                    let m = self.parse_material_body(base)?;
                    obj.texture = m.texture;
                    obj.interior_texture = m.interior_texture;
                    obj.interior = m.interior;
                }
                NoShadow => obj.flags.no_shadow = true,
                NoImage => obj.flags.no_image = self.optional_bool()?,
                NoReflection => obj.flags.no_reflection = self.optional_bool()?,
                DoubleIlluminate => obj.flags.double_illuminate = self.optional_bool()?,
                Hollow => obj.flags.hollow = Some(self.optional_bool()?),
                GlobalLights => match &mut obj.shape {
                    Shape::Csg(Csg {
                        light_group: Some(global),
                        ..
                    }) => *global = self.optional_bool()?,
                    _ => return self.no_matching(block, t),
                },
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
                BoundedBy | ClippedBy => self.bound_clip(k, t, obj)?,
                Sturm => {
                    let on = self.optional_bool()?;
                    match &mut obj.shape {
                        Shape::Torus { sturm, .. }
                        | Shape::Ovus { sturm, .. }
                        | Shape::Poly { sturm, .. }
                        | Shape::Lathe { sturm, .. }
                        | Shape::Sor { sturm, .. }
                        | Shape::Prism { sturm, .. }
                        | Shape::Blob { sturm, .. } => *sturm = on,
                        _ => return self.err(t.span, "Keyword 'sturm' cannot be used with this object."),
                    }
                }
                Open => match &mut obj.shape {
                    Shape::Cylinder { open, .. }
                    | Shape::Cone { open, .. }
                    | Shape::Sor { open, .. }
                    | Shape::Prism { open, .. } => *open = true,
                    _ => return self.no_matching(block, t),
                },
                UvMapping => {
                    if obj.texture.is_some() {
                        return self.err(t.span, "uv_mapping must be specified before texture.");
                    }
                    uv_mapping = true;
                }
                CutawayTextures => {
                    return Err(self.diag(Diagnostic::unsupported(t.span, k.as_str())));
                }
                _ => return self.no_matching(block, t),
            }
        }
    }

    /// `bounded_by { objects [transforms] }` or `clipped_by { … }` (keyword
    /// read), including the linked forms `bounded_by { clipped_by }` and
    /// `clipped_by { bounded_by }`. Each block adds to the object's list.
    fn bound_clip(&mut self, k: Keyword, t: Tok, obj: &mut Object) -> PResult<()> {
        let bounds = k == Keyword::BoundedBy;
        self.expect_open(k.as_str())?;
        let other = if bounds { Keyword::ClippedBy } else { Keyword::BoundedBy };
        if self.accept_kw(other)?.is_some() {
            let target = if bounds { &obj.bound } else { &obj.clip };
            if !target.is_empty() {
                let msg = if bounds {
                    "Cannot link clips with previous bounds."
                } else {
                    "Cannot link bounds with previous clips."
                };
                return self.err(t.span, msg);
            }
            if bounds {
                obj.bound = obj.clip.clone();
            } else {
                obj.clip = obj.bound.clone();
            }
            self.expect(Punct::RBrace)?;
            return Ok(());
        }
        let mut objects = Vec::new();
        loop {
            let p = self.peek()?;
            match p.keyword() {
                Some(kw) if is_object_keyword(kw) => {
                    let o = self.parse_object()?;
                    if o.texture.is_some() || matches!(o.shape, Shape::Light(_)) || has_texture(&o) {
                        return self.err(p.span, "Illegal texture or patch in clip, bound or object pattern.");
                    }
                    objects.push(o);
                }
                _ => break,
            }
        }
        if objects.is_empty() {
            let p = self.peek()?;
            return self.expected("'object'", p);
        }
        loop {
            let n = self.next()?;
            match n.keyword() {
                Some(kw) if is_transform_keyword(kw) => {
                    let (op, tr) = self.parse_transform_statement(n)?;
                    for o in &mut objects {
                        o.apply(op, &tr);
                    }
                }
                _ if n.is(Punct::RBrace) => break,
                _ => return self.no_matching(k.as_str(), n),
            }
        }
        if bounds {
            obj.bound.extend(objects);
        } else {
            obj.clip.extend(objects);
        }
        Ok(())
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

/// Whether an object or any part of it carries a texture (not allowed in
/// clip and bound objects).
fn has_texture(o: &Object) -> bool {
    o.texture.is_some()
        || match &o.shape {
            Shape::Csg(c) => c.children.iter().any(has_texture),
            _ => false,
        }
}
