//! Textures, pigments, finishes, interiors, colour maps and `#default`.

use super::pattern::{is_pattern_keyword, is_pattern_modifier};
use super::stream::Tok;
use super::transform::is_transform_keyword;
use super::{PResult, Parser};
use crate::diagnostic::Diagnostic;
use crate::keywords::Keyword;
use crate::lexer::{Punct, TokenKind};
use crate::value::Value;
use rovray_scene::{BlendMap, Finish, Interior, Normal, NormalMap, Pattern, PatternKind, Pigment, Rgbft, Texture};

/// A pigment while its modifiers are being read.
struct PigmentBuilder {
    solid: Rgbft,
    pattern: Option<Pattern>,
    colour_map: Option<BlendMap<Rgbft>>,
    pigment_map: Option<BlendMap<Pigment>>,
}

impl PigmentBuilder {
    fn from(p: Pigment) -> Self {
        let mut b = PigmentBuilder {
            solid: Rgbft::default(),
            pattern: None,
            colour_map: None,
            pigment_map: None,
        };
        match p {
            Pigment::Solid(c) => b.solid = c,
            Pigment::Colours { pattern, map } => {
                b.pattern = Some(*pattern);
                b.colour_map = Some(map);
            }
            Pigment::Pigments { pattern, map } => {
                b.pattern = Some(*pattern);
                b.pigment_map = Some(map);
            }
            Pigment::Image(pattern) => b.pattern = Some(*pattern),
        }
        b
    }

    /// The pigment (patterns without a map get their default one).
    fn build(self) -> Pigment {
        let Some(pattern) = self.pattern else {
            return Pigment::Solid(self.solid);
        };
        if matches!(pattern.kind, PatternKind::ImageMap(_)) {
            return Pigment::Image(Box::new(pattern));
        }
        if let Some(map) = self.pigment_map {
            return Pigment::Pigments {
                pattern: Box::new(pattern),
                map,
            };
        }
        let map = self.colour_map.unwrap_or_else(|| default_colour_map(&pattern.kind));
        Pigment::Colours {
            pattern: Box::new(pattern),
            map,
        }
    }
}

/// The colour map a pattern uses when none is given.
fn default_colour_map(kind: &PatternKind) -> BlendMap<Rgbft> {
    let c = |r, g, b| Rgbft::new(r, g, b, 0.0, 0.0);
    let entries = match kind {
        PatternKind::Checker | PatternKind::Object(_) => vec![(0.0, c(0.0, 0.0, 1.0)), (1.0, c(0.0, 1.0, 0.0))],
        PatternKind::Hexagon => vec![
            (0.0, c(0.0, 0.0, 1.0)),
            (1.0, c(0.0, 1.0, 0.0)),
            (2.0, c(1.0, 0.0, 0.0)),
        ],
        // POV-Ray gives all three the cubic pattern's six colours.
        PatternKind::Square | PatternKind::Triangular | PatternKind::Cubic => vec![
            (0.0, c(1.0, 0.0, 0.0)),
            (1.0, c(0.0, 1.0, 0.0)),
            (2.0, c(0.0, 0.0, 1.0)),
            (3.0, c(1.0, 1.0, 0.0)),
            (4.0, c(0.0, 1.0, 1.0)),
            (5.0, c(1.0, 0.0, 1.0)),
        ],
        PatternKind::Brick { .. } => vec![(0.0, c(0.5, 0.5, 0.5)), (1.0, c(0.6, 0.15, 0.15))],
        PatternKind::Bozo => vec![
            (0.4, c(1.0, 1.0, 1.0)),
            (0.4, c(0.0, 1.0, 0.0)),
            (0.6, c(0.0, 1.0, 0.0)),
            (0.6, c(0.0, 0.0, 1.0)),
            (0.8, c(0.0, 0.0, 1.0)),
            (0.8, c(1.0, 0.0, 0.0)),
        ],
        PatternKind::Wood => vec![(0.6, c(0.666, 0.312, 0.2)), (0.6, c(0.4, 0.1333, 0.066))],
        PatternKind::Marble => vec![
            (0.0, c(0.9, 0.8, 0.8)),
            (0.9, c(0.9, 0.08, 0.08)),
            (0.9, c(0.0, 0.0, 0.0)),
        ],
        PatternKind::Agate(_) => vec![
            (0.0, c(1.0, 1.0, 1.0)),
            (0.5, c(0.95, 0.75, 0.5)),
            (0.5, c(0.9, 0.7, 0.5)),
            (0.6, c(0.9, 0.7, 0.4)),
            (0.6, c(1.0, 0.7, 0.4)),
            (1.0, c(0.6, 0.3, 0.0)),
        ],
        PatternKind::Radial => vec![
            (0.0, c(0.0, 1.0, 1.0)),
            (0.333, c(1.0, 1.0, 0.0)),
            (0.666, c(1.0, 0.0, 1.0)),
            (1.0, c(0.0, 1.0, 1.0)),
        ],
        PatternKind::Fractal(f) if f.kind == rovray_scene::FractalKind::Mandel && f.exponent == 2 => vec![
            (0.001, c(0.0, 0.0, 0.0)),
            (0.001, c(0.0, 1.0, 1.0)),
            (0.012, c(1.0, 1.0, 0.0)),
            (0.015, c(1.0, 0.0, 1.0)),
            (0.1, c(0.0, 1.0, 1.0)),
        ],
        _ => vec![(0.0, c(0.0, 0.0, 0.0)), (1.0, c(1.0, 1.0, 1.0))],
    };
    BlendMap { entries }
}

/// A normal without a pattern: perturbs nothing until a pattern is given.
fn plain_normal() -> Normal {
    Normal {
        pattern: Pattern::new(PatternKind::Plain),
        amount: 0.5,
        accuracy: 0.02,
        no_bump_scale: false,
        map: None,
    }
}

/// How many list items a list pattern takes (`checker a, b`).
fn list_size(kind: &PatternKind) -> usize {
    match kind {
        PatternKind::Checker | PatternKind::Brick { .. } | PatternKind::Object(_) => 2,
        PatternKind::Hexagon => 3,
        PatternKind::Square => 4,
        PatternKind::Triangular | PatternKind::Cubic => 6,
        _ => 0,
    }
}

impl Parser {
    /// Reads `{ … }` after a block keyword and records that the feature is
    /// not supported; directives inside still run.
    pub(super) fn skip_unsupported_block(&mut self, kw: Tok, feature: &str) -> PResult<()> {
        self.expect_open(feature)?;
        self.skip_balanced()?;
        self.unsupported_feature(kw.span, feature);
        Ok(())
    }

    /// Records a valid feature rovray cannot render yet.
    pub(super) fn unsupported_feature(&mut self, span: rovray_scene::Span, feature: &str) {
        let d = self.diag(Diagnostic::unsupported(span, feature));
        self.unsupported.push(*d);
    }

    /// `pigment { … }` after the `{`, starting from `base`.
    pub(super) fn parse_pigment_body(&mut self, base: Pigment) -> PResult<Pigment> {
        let at = self.peek()?.span;
        self.nested(at, |p| p.parse_pigment_body_nested(base))
    }

    /// The body itself, one nesting level deeper.
    fn parse_pigment_body_nested(&mut self, base: Pigment) -> PResult<Pigment> {
        self.pigment_until(base, Punct::RBrace)
    }

    /// A pigment body up to `end` (`}`, or `]` in a pigment_map entry).
    fn pigment_until(&mut self, base: Pigment, end: Punct) -> PResult<Pigment> {
        let mut b = PigmentBuilder::from(base);
        let mut t = self.next()?;
        if let TokenKind::Ident(sym) = t.kind {
            if let Some(Value::Pigment(p)) = self.scopes.lookup(sym) {
                b = PigmentBuilder::from((**p).clone());
                t = self.next()?;
            }
        }
        match t.kind {
            // The rest of the block is the pigment mapped by uv.
            TokenKind::Keyword(Keyword::UvMapping) => {
                let sub = self.pigment_until(self.defaults.pigment.clone(), end)?;
                return Ok(Pigment::Pigments {
                    pattern: Box::new(Pattern::new(PatternKind::UvMapping)),
                    map: BlendMap {
                        entries: vec![(0.0, sub)],
                    },
                });
            }
            TokenKind::Keyword(k) if is_pattern_keyword(k) => {
                let kind = self.pattern_head(t)?;
                self.only_in_normals(&kind, t)?;
                let n = list_size(&kind);
                b = PigmentBuilder::from(Pigment::Solid(Rgbft::default()));
                b.pattern = Some(Pattern::new(kind));
                if n > 0 {
                    let items = self.pattern_list(n)?;
                    if !items.is_empty() {
                        let entries = items.into_iter().enumerate().map(|(i, p)| (i as f32, p)).collect();
                        b.pigment_map = Some(BlendMap { entries });
                    }
                }
                if let Some(p) = &b.pattern {
                    self.end_pattern_head(&p.kind)?;
                }
            }
            _ if self.starts_colour(t) => {
                self.unget(t);
                b = PigmentBuilder::from(Pigment::Solid(self.parse_colour()?));
            }
            _ => self.unget(t),
        }
        loop {
            let t = self.next()?;
            match t.kind {
                TokenKind::Punct(p) if p == end => return Ok(b.build()),
                TokenKind::Keyword(k) if is_transform_keyword(k) => {
                    let (_, tr) = self.parse_transform_statement(t)?;
                    if let Some(p) = &mut b.pattern {
                        p.transform(&tr);
                    }
                }
                TokenKind::Keyword(Keyword::ColorMap) => {
                    let map = self.parse_colour_map()?;
                    match &b.pattern {
                        Some(p) if list_size(&p.kind) == 0 => b.colour_map = Some(map),
                        _ => return self.err(t.span, "Cannot use color_map with this pattern type."),
                    }
                }
                TokenKind::Keyword(k @ (Keyword::PigmentMap | Keyword::DensityMap))
                    if k == Keyword::PigmentMap || self.in_density =>
                {
                    let map = self.parse_pigment_map()?;
                    match &b.pattern {
                        Some(p) if list_size(&p.kind) == 0 => b.pigment_map = Some(map),
                        _ => return self.err(t.span, "Cannot use pigment_map with this pattern type."),
                    }
                }
                TokenKind::Keyword(Keyword::QuickColor) => {
                    self.parse_colour()?;
                }
                TokenKind::Keyword(k) if is_pattern_modifier(k) => {
                    let Some(p) = b.pattern.as_mut() else {
                        return self.no_matching("pigment", t);
                    };
                    self.pattern_modifier(k, t, p)?;
                }
                _ => {
                    if b.pattern.is_none() && matches!(t.kind, TokenKind::Keyword(k) if is_pattern_keyword(k)) {
                        self.warn(t.span, "Pigment type unspecified or not 1st item.");
                    }
                    return self.no_matching("pigment", t);
                }
            }
        }
    }

    /// The value of a pigment or texture map entry; `average` maps may
    /// leave it out (weight 1).
    fn map_entry_value(&mut self) -> PResult<f32> {
        let t = self.peek()?;
        let numeric = match t.kind {
            TokenKind::Number { .. } | TokenKind::Punct(Punct::LParen | Punct::Minus | Punct::Plus) => true,
            TokenKind::Ident(sym) => matches!(self.scopes.lookup(sym), Some(Value::Num(n)) if n.n == 1),
            TokenKind::Keyword(k) => super::functions::is_numeric_keyword(k) && !super::expr::is_colour_keyword(k),
            _ => false,
        };
        if !numeric {
            return Ok(1.0);
        }
        let v = self.parse_float()? as f32;
        self.opt_comma()?;
        Ok(v)
    }

    /// `pigment_map { [v PIGMENT] … }` (keyword read).
    fn parse_pigment_map(&mut self) -> PResult<BlendMap<Pigment>> {
        self.expect_open("pigment_map")?;
        let mut entries = Vec::new();
        loop {
            let t = self.next()?;
            match t.kind {
                TokenKind::Punct(Punct::RBrace) => break,
                TokenKind::Punct(Punct::LBracket) => {
                    let v = self.map_entry_value()?;
                    let base = self.defaults.pigment.clone();
                    entries.push((v, self.pigment_until(base, Punct::RBracket)?));
                }
                _ => return self.no_matching("pigment_map", t),
            }
        }
        if entries.is_empty() {
            let at = self.peek()?.span;
            return self.err(at, "Must have at least one entry in pigment_map.");
        }
        Ok(BlendMap { entries })
    }

    /// `normal { … }` after the `{`, starting from `base`.
    pub(super) fn parse_normal_body(&mut self, base: Option<Normal>) -> PResult<Normal> {
        let at = self.peek()?.span;
        self.nested(at, |p| p.parse_normal_body_nested(base))
    }

    /// The body itself, one nesting level deeper.
    fn parse_normal_body_nested(&mut self, base: Option<Normal>) -> PResult<Normal> {
        self.normal_until(base, Punct::RBrace)
    }

    /// A normal body up to `end` (`}`, or `]` in a normal_map entry).
    fn normal_until(&mut self, base: Option<Normal>, end: Punct) -> PResult<Normal> {
        let mut n = base;
        let mut t = self.next()?;
        if let TokenKind::Ident(sym) = t.kind {
            if let Some(Value::Normal(x)) = self.scopes.lookup(sym) {
                n = Some((**x).clone());
                t = self.next()?;
            }
        }
        if let TokenKind::Keyword(k) = t.kind {
            if k == Keyword::UvMapping {
                // The rest of the block is the normal perturbed at the
                // surface's uv coordinates.
                let sub = self.normal_until(Some(self.default_normal()), end)?;
                let mut normal = plain_normal();
                normal.pattern = Pattern::new(PatternKind::UvMapping);
                normal.map = Some(NormalMap::Normals(BlendMap {
                    entries: vec![(0.0, sub)],
                }));
                return Ok(normal);
            }
            if k == Keyword::BumpMap {
                // The amount is the map's own bump_size (0.5 by default)
                // unless a trailing amount or bump_size follows.
                let (map, size) = self.parse_image_block(t, super::image::ImageUse::Values)?;
                let mut normal = n.take().unwrap_or_else(plain_normal);
                normal.pattern = Pattern::new(PatternKind::BumpMap(std::sync::Arc::new(map)));
                normal.amount = size.unwrap_or(0.5) as f32;
                self.opt_comma()?;
                let next = self.peek()?;
                if self.starts_expression(next) {
                    normal.amount = self.parse_float()? as f32;
                }
                n = Some(normal);
                t = self.next()?;
            } else if is_pattern_keyword(k) {
                let kind = self.pattern_head(t)?;
                let size = list_size(&kind);
                // A new pattern keeps the amount of the normal it starts from.
                let mut normal = n.take().unwrap_or_else(plain_normal);
                normal.pattern = Pattern::new(kind);
                normal.map = None;
                if size > 0 && self.starts_normal_list()? {
                    let mut entries = Vec::new();
                    while entries.len() < size && self.accept_kw(Keyword::Normal)?.is_some() {
                        self.expect_open("normal")?;
                        let child = self.parse_normal_body(Some(self.default_normal()))?;
                        entries.push((entries.len() as f32, child));
                        self.opt_comma()?;
                    }
                    normal.map = Some(NormalMap::Normals(BlendMap { entries }));
                }
                self.end_pattern_head(&normal.pattern.kind)?;
                self.opt_comma()?;
                let next = self.peek()?;
                if self.starts_expression(next) {
                    normal.amount = self.parse_float()? as f32;
                }
                n = Some(normal);
                t = self.next()?;
            }
        }
        self.unget(t);
        let mut n = n.unwrap_or_else(plain_normal);
        loop {
            let t = self.next()?;
            match t.kind {
                TokenKind::Punct(p) if p == end => return Ok(n),
                TokenKind::Keyword(k) if is_transform_keyword(k) => {
                    let (_, tr) = self.parse_transform_statement(t)?;
                    n.transform(&tr);
                }
                TokenKind::Keyword(Keyword::BumpSize) => n.amount = self.parse_float()? as f32,
                TokenKind::Keyword(Keyword::Accuracy) => n.accuracy = self.parse_float()? as f32,
                TokenKind::Keyword(Keyword::NoBumpScale) => n.no_bump_scale = true,
                TokenKind::Keyword(Keyword::NormalMap) => {
                    n.map = Some(NormalMap::Normals(self.parse_normal_map()?));
                }
                TokenKind::Keyword(Keyword::SlopeMap) => {
                    n.map = Some(NormalMap::Slopes(self.parse_slope_map()?));
                }
                TokenKind::Keyword(k) if is_pattern_modifier(k) => self.pattern_modifier(k, t, &mut n.pattern)?,
                _ => return self.no_matching("normal", t),
            }
        }
    }

    /// The normal a map entry starts from: the default texture's.
    fn default_normal(&self) -> Normal {
        self.defaults.normal.clone().unwrap_or_else(plain_normal)
    }

    /// `normal_map { [v NORMAL_BODY] … }` (keyword read).
    fn parse_normal_map(&mut self) -> PResult<BlendMap<Normal>> {
        self.expect_open("normal_map")?;
        let mut entries = Vec::new();
        loop {
            let t = self.next()?;
            match t.kind {
                TokenKind::Punct(Punct::RBrace) => break,
                TokenKind::Punct(Punct::LBracket) => {
                    let v = self.map_entry_value()?;
                    let base = Some(self.default_normal());
                    entries.push((v, self.normal_until(base, Punct::RBracket)?));
                }
                _ => return self.no_matching("normal_map", t),
            }
        }
        if entries.is_empty() {
            let at = self.peek()?.span;
            return self.err(at, "Must have at least one entry in normal_map.");
        }
        Ok(BlendMap { entries })
    }

    /// `slope_map { [v <height, slope>] … }` (keyword read).
    fn parse_slope_map(&mut self) -> PResult<BlendMap<[f64; 2]>> {
        self.expect_open("slope_map")?;
        let mut entries = Vec::new();
        loop {
            let t = self.next()?;
            match t.kind {
                TokenKind::Punct(Punct::RBrace) => break,
                TokenKind::Punct(Punct::LBracket) => {
                    let v = self.parse_float()? as f32;
                    self.opt_comma()?;
                    let hs = self.parse_vector()?;
                    self.expect(Punct::RBracket)?;
                    entries.push((v, [hs.x, hs.y]));
                }
                _ => return self.no_matching("slope_map", t),
            }
        }
        if entries.is_empty() {
            let at = self.peek()?.span;
            return self.err(at, "Must have at least one entry in slope_map.");
        }
        Ok(BlendMap { entries })
    }

    fn starts_normal_list(&mut self) -> PResult<bool> {
        Ok(self.peek()?.is_kw(Keyword::Normal))
    }

    /// Up to `max` list items of `checker`, `hexagon`, `brick` (colours or pigments).
    fn pattern_list(&mut self, max: usize) -> PResult<Vec<Pigment>> {
        let mut items = Vec::new();
        while items.len() < max {
            if !items.is_empty() {
                self.opt_comma()?;
            }
            let t = self.next()?;
            if t.is_kw(Keyword::Pigment) {
                self.expect_open("pigment")?;
                let base = self.defaults.pigment.clone();
                items.push(self.parse_pigment_body(base)?);
            } else if self.starts_colour(t) {
                self.unget(t);
                items.push(Pigment::Solid(self.parse_colour()?));
            } else {
                self.unget(t);
                break;
            }
        }
        Ok(items)
    }

    /// Whether `t` can start a colour.
    pub(super) fn starts_colour(&self, t: Tok) -> bool {
        match t.kind {
            TokenKind::Keyword(k) if super::expr::is_colour_keyword(k) => true,
            _ => self.starts_expression(t),
        }
    }

    /// `color_map { … }` (the keyword read).
    pub(super) fn parse_colour_map(&mut self) -> PResult<BlendMap<Rgbft>> {
        self.expect_open("color_map")?;
        let t = self.next()?;
        if let TokenKind::Ident(sym) = t.kind {
            return match self.scopes.lookup(sym).cloned() {
                Some(Value::ColourMap(m)) => {
                    self.expect(Punct::RBrace)?;
                    Ok((*m).clone())
                }
                _ => self.no_matching("color_map", t),
            };
        }
        self.unget(t);
        let mut entries: Vec<(f32, Rgbft)> = Vec::new();
        loop {
            let t = self.next()?;
            match t.kind {
                TokenKind::Punct(Punct::RBrace) => break,
                TokenKind::Punct(Punct::LBracket) => {
                    let v = self.parse_float()? as f32;
                    self.opt_comma()?;
                    let next = self.peek()?;
                    if self.starts_expression(next) && !matches!(next.kind, TokenKind::Ident(_)) {
                        // Old form: [v1, v2 color c1 color c2].
                        let v2 = self.parse_float()? as f32;
                        let c1 = self.parse_colour()?;
                        let c2 = self.parse_colour()?;
                        entries.push((v, c1));
                        entries.push((v2, c2));
                    } else {
                        entries.push((v, self.parse_colour()?));
                    }
                    self.expect(Punct::RBracket)?;
                }
                _ => return self.no_matching("color_map", t),
            }
        }
        let at = self.peek()?.span;
        if entries.is_empty() {
            return self.err(at, "Must have at least one color in color map.");
        }
        entries.dedup();
        if entries.len() > 256 {
            return self.err(at, "Blend_Map too long.");
        }
        Ok(BlendMap { entries })
    }

    /// `finish { … }` after the `{`, starting from `base`.
    pub(super) fn parse_finish_body(&mut self, base: Finish) -> PResult<Finish> {
        use Keyword::*;
        let mut f = base;
        let t = self.next()?;
        match t.kind {
            TokenKind::Ident(sym) => match self.scopes.lookup(sym) {
                Some(Value::Finish(x)) => f = (**x).clone(),
                _ => return self.no_matching("finish", t),
            },
            _ => self.unget(t),
        }
        let mut diffuse_albedo = false;
        let mut phong_albedo = false;
        let mut specular_albedo = false;
        loop {
            let t = self.next()?;
            let Some(k) = t.keyword() else {
                if t.is(Punct::RBrace) {
                    break;
                }
                return self.no_matching("finish", t);
            };
            match k {
                Ambient => f.ambient = self.parse_rgb()?,
                Emission => f.emission = self.parse_rgb()?,
                Diffuse => {
                    diffuse_albedo = self.accept_kw(Albedo)?.is_some();
                    f.diffuse = self.parse_float()? as f32;
                    if self.accept(Punct::Comma)? {
                        f.diffuse_back = self.parse_float()? as f32;
                    }
                }
                Brilliance => f.brilliance = self.parse_float()? as f32,
                Crand => f.crand = self.parse_float()? as f32,
                Phong => {
                    phong_albedo = self.accept_kw(Albedo)?.is_some();
                    f.phong = self.parse_float()? as f32;
                }
                PhongSize => f.phong_size = self.parse_float()? as f32,
                Specular => {
                    specular_albedo = self.accept_kw(Albedo)?.is_some();
                    f.specular = self.parse_float()? as f32;
                }
                Roughness => {
                    let r = self.parse_float()?;
                    if r == 0.0 {
                        self.warn(t.span, "Zero roughness used.");
                        f.roughness_exponent = 0.0;
                    } else {
                        f.roughness_exponent = (1.0 / r) as f32;
                    }
                }
                Metallic => f.metallic = self.optional_amount()? as f32,
                ConserveEnergy => f.conserve_energy = true,
                Reflection => self.parse_reflection(&mut f)?,
                ReflectionExponent => f.reflection_exponent = self.parse_float()? as f32,
                Irid => {
                    self.expect_open("irid")?;
                    f.irid.amount = self.parse_float()? as f32;
                    loop {
                        let m = self.next()?;
                        match m.keyword() {
                            Some(Thickness) => f.irid.thickness = self.parse_float()? as f32,
                            Some(Turbulence) => f.irid.turbulence = self.parse_float()? as f32,
                            _ if m.is(Punct::RBrace) => break,
                            _ => return self.no_matching("irid", m),
                        }
                    }
                }
                Subsurface => {
                    return self.unsupported_value(t, k.as_str());
                }
                Ior | Caustics | Refraction => {
                    self.parse_float()?;
                    self.warn(
                        t.span,
                        format!("'{}' belongs in interior{{}}; ignored in finish", k.as_str()),
                    );
                }
                _ => return self.no_matching("finish", t),
            }
        }
        if diffuse_albedo {
            f.diffuse *= (f.brilliance + 1.0) / 2.0;
        }
        if phong_albedo {
            f.phong *= (f.phong_size + 1.0) / 2.0;
        }
        if specular_albedo && f.roughness_exponent > 0.0 {
            let r = 1.0 / f.roughness_exponent;
            f.specular *= (1.0 / r + 2.0) / (4.0 * (2.0 - 2f32.powf(-1.0 / (2.0 * r))));
        }
        Ok(f)
    }

    /// An optional amount after a flag keyword (`metallic [F]`): 1 when absent.
    pub(super) fn optional_amount(&mut self) -> PResult<f64> {
        let next = self.peek()?;
        if self.starts_expression(next) {
            self.parse_float()
        } else {
            Ok(1.0)
        }
    }

    /// An optional boolean after a flag keyword: on when absent, else `> 0`.
    pub(super) fn optional_bool(&mut self) -> PResult<bool> {
        let next = self.peek()?;
        if self.starts_expression(next) {
            Ok(self.parse_float()? > 0.0)
        } else {
            Ok(true)
        }
    }

    fn parse_reflection(&mut self, f: &mut Finish) -> PResult<()> {
        use Keyword::*;
        let t = self.next()?;
        if !t.is(Punct::LBrace) {
            self.unget(t);
            let c = self.parse_rgb()?;
            f.reflection_min = c;
            f.reflection_max = c;
            f.reflection_falloff = 1.0;
            f.fresnel = false;
            return Ok(());
        }
        let first = self.parse_rgb()?;
        let mut second = None;
        self.opt_comma()?;
        let next = self.peek()?;
        if self.starts_colour(next) {
            second = Some(self.parse_rgb()?);
        }
        let mut fresnel = false;
        loop {
            let t = self.next()?;
            match t.kind {
                TokenKind::Punct(Punct::RBrace) => break,
                TokenKind::Keyword(Fresnel) => fresnel = self.optional_bool()?,
                TokenKind::Keyword(Falloff) => f.reflection_falloff = self.parse_float()? as f32,
                TokenKind::Keyword(Exponent) => f.reflection_exponent = self.parse_float()? as f32,
                TokenKind::Keyword(Metallic) => f.reflection_metallic = self.optional_amount()? as f32,
                _ => return self.no_matching("reflection", t),
            }
        }
        match second {
            Some(max) => {
                f.reflection_min = first;
                f.reflection_max = max;
            }
            None => {
                f.reflection_max = first;
                f.reflection_min = if fresnel { rovray_scene::Rgb::BLACK } else { first };
            }
        }
        f.fresnel = fresnel;
        Ok(())
    }

    /// `texture { … }` after the `{`.
    pub(super) fn parse_texture_body(&mut self) -> PResult<Texture> {
        let at = self.peek()?.span;
        self.nested(at, |p| p.parse_texture_body_nested())
    }

    /// The body itself, one nesting level deeper.
    fn parse_texture_body_nested(&mut self) -> PResult<Texture> {
        self.texture_body_until(Punct::RBrace)
    }

    /// A texture body up to `end` (`}`, or `]` in a texture_map entry).
    fn texture_body_until(&mut self, end: Punct) -> PResult<Texture> {
        use Keyword::*;
        let mut tex = self.defaults.texture();
        let t = self.next()?;
        match t.kind {
            TokenKind::Ident(sym) => match self.scopes.lookup(sym).cloned() {
                Some(Value::Texture(x)) => tex = (*x).clone(),
                _ => self.unget(t),
            },
            // The rest of the block is the texture mapped by uv.
            TokenKind::Keyword(UvMapping) => {
                let sub = self.texture_body_until(end)?;
                return Ok(uv_mapped_texture(sub));
            }
            TokenKind::Keyword(MaterialMap) => {
                let (image, textures) = self.parse_material_map(t)?;
                tex = material_map_texture(image, textures);
            }
            TokenKind::Keyword(k) if is_pattern_keyword(k) => return self.patterned_texture(t),
            _ => self.unget(t),
        }
        loop {
            let t = self.next()?;
            let top = tex.layers.last_mut().expect("a texture has a layer");
            match t.kind {
                TokenKind::Punct(p) if p == end => return Ok(tex),
                TokenKind::Keyword(Pigment) => {
                    self.expect_open("pigment")?;
                    let base = std::mem::take(&mut top.pigment);
                    let p = self.parse_pigment_body(base)?;
                    tex.layers.last_mut().expect("layer").pigment = p;
                }
                TokenKind::Keyword(Finish) => {
                    self.expect_open("finish")?;
                    let base = top.finish.clone();
                    let f = self.parse_finish_body(base)?;
                    tex.layers.last_mut().expect("layer").finish = f;
                }
                TokenKind::Keyword(Normal) => {
                    self.expect_open("normal")?;
                    let base = top.normal.take();
                    let n = self.parse_normal_body(base)?;
                    tex.layers.last_mut().expect("layer").normal = Some(n);
                }
                TokenKind::Keyword(NoBumpScale) => {}
                TokenKind::Keyword(k) if is_transform_keyword(k) => {
                    let (_, tr) = self.parse_transform_statement(t)?;
                    tex.transform(&tr);
                }
                TokenKind::Ident(sym) => match self.scopes.lookup(sym).cloned() {
                    Some(Value::Pigment(p)) => top.pigment = (*p).clone(),
                    Some(Value::Finish(f)) => top.finish = (*f).clone(),
                    _ => return self.no_matching("texture", t),
                },
                _ => return self.no_matching("texture", t),
            }
        }
    }

    /// A patterned texture after its pattern keyword `t`: list items
    /// (`checker texture {…} texture {…}`) or a `texture_map`, pattern
    /// modifiers and transformations, up to the closing `}`.
    fn patterned_texture(&mut self, t: Tok) -> PResult<Texture> {
        if t.is_kw(Keyword::Tiles) {
            return self.tiles_texture(t);
        }
        let kind = self.pattern_head(t)?;
        self.only_in_normals(&kind, t)?;
        let average = kind == PatternKind::Average;
        let n = list_size(&kind);
        let mut pattern = Pattern::new(kind);
        let mut entries: Option<BlendMap<Texture>> = None;
        if n > 0 {
            let mut items = Vec::new();
            while items.len() < n {
                if !items.is_empty() {
                    self.opt_comma()?;
                }
                if self.accept_kw(Keyword::Texture)?.is_none() {
                    break;
                }
                self.expect_open("texture")?;
                items.push((items.len() as f32, self.parse_texture_body()?));
            }
            if !items.is_empty() {
                entries = Some(BlendMap { entries: items });
            }
        }
        self.end_pattern_head(&pattern.kind)?;
        loop {
            let t = self.next()?;
            match t.kind {
                TokenKind::Punct(Punct::RBrace) => break,
                TokenKind::Keyword(k) if is_transform_keyword(k) => {
                    let (_, tr) = self.parse_transform_statement(t)?;
                    pattern.transform(&tr);
                }
                TokenKind::Keyword(Keyword::TextureMap) => {
                    if n > 0 {
                        return self.err(t.span, "Cannot use texture_map with this pattern type.");
                    }
                    entries = Some(self.parse_texture_map()?);
                }
                TokenKind::Keyword(k) if is_pattern_modifier(k) => self.pattern_modifier(k, t, &mut pattern)?,
                _ => return self.no_matching("texture", t),
            }
        }
        let Some(entries) = entries else {
            return self.err(t.span, "Patterned texture must have texture_map.");
        };
        Ok(patterned(pattern, average, entries))
    }

    /// `tiles { TEXTURES tile2 TEXTURES }` (keyword read): a checker of two
    /// (layered) textures, the first on checker's second squares, then the
    /// texture's transformations.
    fn tiles_texture(&mut self, t: Tok) -> PResult<Texture> {
        self.expect_open("tiles")?;
        let mut tiles = Vec::new();
        for second in [false, true] {
            if second {
                let k = self.next()?;
                if !k.is_kw(Keyword::Tile2) {
                    return self.expected("'tile2'", k);
                }
            }
            let mut layers = Vec::new();
            while self.accept_kw(Keyword::Texture)?.is_some() {
                self.expect_open("texture")?;
                layers.push(self.parse_texture_body()?);
            }
            // The first tile is where checker is 1, the second where it is 0.
            tiles.push((if second { 0.0 } else { 1.0 }, self.stack_layers(t, layers)?));
        }
        tiles.reverse();
        self.expect(Punct::RBrace)?;
        let mut pattern = Pattern::new(PatternKind::Checker);
        loop {
            let m = self.next()?;
            match m.kind {
                TokenKind::Punct(Punct::RBrace) => break,
                TokenKind::Keyword(k) if is_transform_keyword(k) => {
                    let (_, tr) = self.parse_transform_statement(m)?;
                    pattern.transform(&tr);
                }
                _ => return self.no_matching("texture", m),
            }
        }
        Ok(patterned(pattern, false, BlendMap { entries: tiles }))
    }
}

/// A texture chosen per point by a pattern.
fn patterned(pattern: Pattern, average: bool, entries: BlendMap<Texture>) -> Texture {
    Texture {
        layers: vec![rovray_scene::Layer::default()],
        map: Some(Box::new(rovray_scene::TextureMap {
            pattern,
            average,
            entries,
        })),
    }
}

impl Parser {
    /// `texture_map { [v TEXTURE] … }` (keyword read): each entry is a
    /// texture body, or a texture identifier.
    fn parse_texture_map(&mut self) -> PResult<BlendMap<Texture>> {
        self.expect_open("texture_map")?;
        let mut entries = Vec::new();
        loop {
            let t = self.next()?;
            match t.kind {
                TokenKind::Punct(Punct::RBrace) => break,
                TokenKind::Punct(Punct::LBracket) => {
                    let v = self.map_entry_value()?;
                    let tex = self.texture_until_bracket()?;
                    entries.push((v, tex));
                }
                _ => return self.no_matching("texture_map", t),
            }
        }
        if entries.is_empty() {
            let at = self.peek()?.span;
            return self.err(at, "Must have at least one entry in texture_map.");
        }
        Ok(BlendMap { entries })
    }

    /// The texture of a map entry, up to its `]`: a texture identifier,
    /// one or more `texture { }` blocks, or a bare texture body.
    fn texture_until_bracket(&mut self) -> PResult<Texture> {
        let t = self.next()?;
        let tex = match t.kind {
            TokenKind::Keyword(Keyword::Texture) => {
                self.unget(t);
                let mut layers: Vec<Texture> = Vec::new();
                while self.accept_kw(Keyword::Texture)?.is_some() {
                    self.expect_open("texture")?;
                    layers.push(self.parse_texture_body()?);
                }
                self.stack_layers(t, layers)?
            }
            TokenKind::Ident(sym) if matches!(self.scopes.lookup(sym), Some(Value::Texture(_))) => {
                let Some(Value::Texture(x)) = self.scopes.lookup(sym).cloned() else {
                    unreachable!("checked above")
                };
                (*x).clone()
            }
            // A bare texture body: `[0.2 pigment { … } finish { … }]`.
            _ => {
                self.unget(t);
                return self.texture_body_until(Punct::RBracket);
            }
        };
        self.expect(Punct::RBracket)?;
        Ok(tex)
    }

    /// Textures written one after another, layered bottom first.
    pub(super) fn stack_layers(&mut self, at: Tok, textures: Vec<Texture>) -> PResult<Texture> {
        let mut it = textures.into_iter();
        let mut tex = it.next().unwrap_or_default();
        for t in it {
            if tex.map.is_some() || t.map.is_some() {
                return Err(self.diag(Diagnostic::unsupported(at.span, "layers over a patterned texture")));
            }
            tex.layers.extend(t.layers);
        }
        Ok(tex)
    }

    /// One or more `texture { }` blocks (the first keyword read): a layered texture.
    pub(super) fn parse_layered_textures(&mut self) -> PResult<Texture> {
        let at = self.peek()?;
        self.expect_open("texture")?;
        let mut textures = vec![self.parse_texture_body()?];
        // Peeking must not run a following directive before this value is bound.
        while self
            .with_directives_blocked(|p| p.accept_kw(Keyword::Texture))?
            .is_some()
        {
            self.expect_open("texture")?;
            textures.push(self.parse_texture_body()?);
        }
        self.stack_layers(at, textures)
    }

    /// `interior { … }` after the `{`.
    pub(super) fn parse_interior_body(&mut self, base: Interior) -> PResult<Interior> {
        use Keyword::*;
        let mut i = base;
        let t = self.next()?;
        match t.kind {
            TokenKind::Ident(sym) => match self.scopes.lookup(sym) {
                Some(Value::Interior(x)) => i = (**x).clone(),
                _ => return self.no_matching("interior", t),
            },
            _ => self.unget(t),
        }
        loop {
            let t = self.next()?;
            match t.kind {
                TokenKind::Punct(Punct::RBrace) => return Ok(i),
                TokenKind::Keyword(Ior) => i.ior = self.parse_float()? as f32,
                TokenKind::Keyword(Caustics) => i.caustics = self.parse_float()? as f32,
                TokenKind::Keyword(FadeDistance) => i.fade_distance = self.parse_float()? as f32,
                TokenKind::Keyword(FadePower) => i.fade_power = self.parse_float()? as f32,
                TokenKind::Keyword(FadeColor) => i.fade_colour = self.parse_rgb()?,
                TokenKind::Keyword(Dispersion) => i.dispersion = self.parse_float()? as f32,
                TokenKind::Keyword(DispersionSamples) => {
                    let n = self.parse_float()? as i64;
                    if n < 2 {
                        return self.err(t.span, "Dispersion samples minimum is 2.");
                    }
                    i.dispersion_samples = n.min(u32::MAX as i64) as u32;
                }
                TokenKind::Keyword(Refraction) => i.old_refraction = self.parse_float()? as f32,
                TokenKind::Keyword(Media) => {
                    let m = self.parse_media()?;
                    i.media.push(m);
                }
                _ => return self.no_matching("interior", t),
            }
        }
    }

    /// `#default { … }`.
    pub(super) fn default_directive(&mut self) -> PResult<()> {
        use Keyword::*;
        self.expect_open("default")?;
        loop {
            let t = self.next()?;
            match t.kind {
                TokenKind::Punct(Punct::RBrace) => return Ok(()),
                TokenKind::Keyword(Texture) => {
                    self.expect_open("texture")?;
                    let tex = self.parse_texture_body()?;
                    if tex.layers.len() != 1 {
                        return self.err(t.span, "Default texture must be a plain, single-layer texture.");
                    }
                    let layer = tex.layers.into_iter().next().expect("one layer");
                    self.defaults.pigment = layer.pigment;
                    self.defaults.normal = layer.normal;
                    self.defaults.finish = layer.finish;
                }
                TokenKind::Keyword(Pigment) => {
                    self.expect_open("pigment")?;
                    let base = self.defaults.pigment.clone();
                    self.defaults.pigment = self.parse_pigment_body(base)?;
                }
                TokenKind::Keyword(Finish) => {
                    self.expect_open("finish")?;
                    let base = self.defaults.finish.clone();
                    self.defaults.finish = self.parse_finish_body(base)?;
                }
                TokenKind::Keyword(Normal) => {
                    self.expect_open("normal")?;
                    let base = self.defaults.normal.take();
                    self.defaults.normal = Some(self.parse_normal_body(base)?);
                }
                TokenKind::Keyword(Radiosity) => {
                    // Radiosity importance only matters with radiosity, reported where it is enabled.
                    self.expect_open("radiosity")?;
                    self.skip_balanced()?;
                }
                TokenKind::Keyword(Camera) => return self.unsupported_value(t, "#default camera"),
                _ => return self.no_matching("default", t),
            }
        }
    }
}

/// `texture { uv_mapping … }`: the texture `sub` evaluated at the surface's
/// uv coordinates.
pub(super) fn uv_mapped_texture(sub: Texture) -> Texture {
    texture_selected_by(PatternKind::UvMapping, vec![sub])
}

/// `texture { material_map { … } }`: the textures numbered by the image's
/// palette indices.
fn material_map_texture(image: rovray_scene::ImageMap, textures: Vec<Texture>) -> Texture {
    texture_selected_by(PatternKind::MaterialMap(std::sync::Arc::new(image)), textures)
}

/// A texture whose `kind` picks one of `textures` (numbered from 0) at each
/// point, rather than blending them by a pattern value.
fn texture_selected_by(kind: PatternKind, textures: Vec<Texture>) -> Texture {
    let entries = textures.into_iter().enumerate().map(|(i, t)| (i as f32, t)).collect();
    Texture {
        map: Some(Box::new(rovray_scene::TextureMap {
            pattern: Pattern::new(kind),
            average: false,
            entries: BlendMap { entries },
        })),
        ..Texture::default()
    }
}
