//! `sky_sphere`, `fog` and `rainbow`.

use super::stream::Tok;
use super::transform::is_transform_keyword;
use super::{PResult, Parser};
use crate::keywords::Keyword;
use crate::lexer::{Punct, TokenKind};
use crate::value::Value;
use rovray_scene::Turbulence as Turb;
use rovray_scene::{BlendMap, Fog, FogKind, Rainbow, SkySphere, Transform};

impl Parser {
    /// `sky_sphere { [identifier] pigment {…}… [emission C] transforms }`
    /// (keyword read).
    pub(super) fn parse_sky_sphere(&mut self) -> PResult<SkySphere> {
        use Keyword::*;
        self.expect_open("sky_sphere")?;
        let mut sky = rovray_scene::SkySphere::default();
        let t = self.next()?;
        match t.kind {
            TokenKind::Ident(sym) => match self.scopes.lookup(sym) {
                Some(Value::SkySphere(s)) => sky = (**s).clone(),
                _ => self.unget(t),
            },
            _ => self.unget(t),
        }
        loop {
            let t = self.next()?;
            match t.kind {
                TokenKind::Punct(Punct::RBrace) => return Ok(sky),
                TokenKind::Keyword(Pigment) => {
                    self.expect_open("pigment")?;
                    let base = self.defaults.pigment.clone();
                    let p = self.parse_pigment_body(base)?;
                    sky.pigments.push(p);
                }
                TokenKind::Keyword(Emission) => sky.emission = self.parse_rgb()?,
                TokenKind::Keyword(k) if is_transform_keyword(k) => {
                    let (_, tr) = self.parse_transform_statement(t)?;
                    sky.transform = Some(compose(sky.transform, &tr));
                }
                _ => return self.no_matching("sky_sphere", t),
            }
        }
    }

    /// A top-level `sky_sphere` (keyword `t` read): the last one wins.
    pub(super) fn sky_sphere_statement(&mut self, t: Tok) -> PResult<()> {
        let sky = self.parse_sky_sphere()?;
        if self.scene.sky_sphere.is_some() {
            self.warn(t.span, "Only one sky-sphere allowed (last one will be used).");
        }
        self.scene.sky_sphere = Some(sky);
        Ok(())
    }
}

impl Parser {
    /// Whether `t` starts a colour in a fog (a colour keyword or colour
    /// identifier; a bare float is the distance).
    fn starts_fog_colour(&self, t: Tok) -> bool {
        match t.kind {
            TokenKind::Keyword(k) => super::expr::is_colour_keyword(k),
            TokenKind::Ident(sym) => matches!(self.scopes.lookup(sym), Some(Value::Num(n)) if n.n == 5),
            _ => false,
        }
    }

    /// `fog { … }` (keyword read).
    pub(super) fn parse_fog(&mut self) -> PResult<Fog> {
        use Keyword::*;
        self.expect_open("fog")?;
        let mut fog = rovray_scene::Fog::default();
        let mut kind = 1i64;
        let (mut offset, mut alt) = (0.0, 0.0);
        let t = self.next()?;
        match t.kind {
            TokenKind::Ident(sym) => match self.scopes.lookup(sym) {
                Some(Value::Fog(f)) => {
                    fog = (**f).clone();
                    if let FogKind::Ground { offset: o, alt: a } = fog.kind {
                        (kind, offset, alt) = (2, o, a);
                    }
                }
                _ => self.unget(t),
            },
            _ => self.unget(t),
        }
        loop {
            let t = self.next()?;
            match t.kind {
                TokenKind::Punct(Punct::RBrace) => break,
                _ if self.starts_fog_colour(t) => {
                    self.unget(t);
                    fog.colour = self.parse_colour()?;
                }
                TokenKind::Keyword(Distance) => fog.distance = self.parse_float()?,
                TokenKind::Keyword(FogType) => {
                    kind = self.parse_float()? as i64;
                    if !(1..=2).contains(&kind) {
                        self.warn(t.span, "Unknown fog type.");
                    }
                }
                TokenKind::Keyword(FogAlt) => alt = self.parse_float()?,
                TokenKind::Keyword(FogOffset) => offset = self.parse_float()?,
                TokenKind::Keyword(TurbDepth) => fog.turb_depth = self.parse_float()? as f32,
                TokenKind::Keyword(Up) => fog.up = self.parse_vector()?,
                TokenKind::Keyword(Turbulence) => {
                    let v = self.parse_vector()?;
                    fog.turbulence.get_or_insert_with(Turb::default).amount = v;
                }
                TokenKind::Keyword(Octaves) => {
                    let v = self.parse_float()? as i64;
                    fog.turbulence.get_or_insert_with(Turb::default).octaves = v.clamp(1, 10) as u32;
                }
                TokenKind::Keyword(Omega) => {
                    let v = self.parse_float()?;
                    fog.turbulence.get_or_insert_with(Turb::default).omega = v;
                }
                TokenKind::Keyword(Lambda) => {
                    let v = self.parse_float()?;
                    fog.turbulence.get_or_insert_with(Turb::default).lambda = v;
                }
                TokenKind::Keyword(Translate) => {
                    self.parse_vector()?;
                    self.warn(t.span, "A fog's up vector can't be translated.");
                }
                TokenKind::Keyword(k) if is_transform_keyword(k) => {
                    let (_, tr) = self.parse_transform_statement(t)?;
                    fog.up = tr.direction(fog.up);
                }
                _ if self.starts_expression(t) => {
                    self.unget(t);
                    self.warn(t.span, "Should use distance keyword.");
                    fog.distance = self.parse_float()?;
                }
                _ => return self.no_matching("fog", t),
            }
        }
        fog.up = fog.up.normalize();
        fog.kind = if kind == 2 {
            FogKind::Ground { offset, alt }
        } else {
            FogKind::Constant
        };
        Ok(fog)
    }

    /// `rainbow { … }` (keyword read).
    pub(super) fn parse_rainbow(&mut self, kw: Tok) -> PResult<Rainbow> {
        use Keyword::*;
        self.expect_open("rainbow")?;
        // Raw values as written; resolved at the end as POV-Ray does.
        let mut r = RawRainbow::default();
        let t = self.next()?;
        match t.kind {
            TokenKind::Ident(sym) => match self.scopes.lookup(sym) {
                Some(Value::Rainbow(x)) => r = RawRainbow::from_resolved(x),
                _ => self.unget(t),
            },
            _ => self.unget(t),
        }
        loop {
            let t = self.next()?;
            match t.kind {
                TokenKind::Punct(Punct::RBrace) => break,
                TokenKind::Keyword(Angle) => r.angle = self.parse_float()?,
                TokenKind::Keyword(Width) => r.width = self.parse_float()?,
                TokenKind::Keyword(Distance) => r.distance = self.parse_float()?,
                TokenKind::Keyword(Jitter) => r.jitter = self.parse_float()?,
                TokenKind::Keyword(Direction) => r.direction = self.parse_vector()?,
                TokenKind::Keyword(Up) => r.up = self.parse_vector()?,
                TokenKind::Keyword(ColorMap) => r.colours = Some(self.parse_colour_map()?),
                TokenKind::Keyword(k @ (ArcAngle | FalloffAngle)) => {
                    let v = self.parse_float()?;
                    if !(0.0..=360.0).contains(&v) {
                        return self.err(t.span, format!("Illegal {} value in rainbow.", k.as_str()));
                    }
                    let half = v * std::f64::consts::PI / 360.0;
                    if k == ArcAngle {
                        r.arc = Some(half);
                    } else {
                        r.falloff = Some(half);
                    }
                }
                _ => return self.no_matching("rainbow", t),
            }
        }
        r.resolve(self, kw)
    }
}

/// A rainbow as written, before POV-Ray's end-of-block processing.
struct RawRainbow {
    angle: f64,
    width: f64,
    distance: f64,
    jitter: f64,
    direction: rovray_scene::glam::DVec3,
    up: rovray_scene::glam::DVec3,
    arc: Option<f64>,
    falloff: Option<f64>,
    colours: Option<BlendMap<rovray_scene::Rgbft>>,
}

impl Default for RawRainbow {
    fn default() -> Self {
        RawRainbow {
            angle: 0.0,
            width: 0.0,
            distance: 1e7,
            jitter: 0.0,
            direction: rovray_scene::glam::DVec3::ZERO,
            up: rovray_scene::glam::DVec3::Y,
            arc: None,
            falloff: None,
            colours: None,
        }
    }
}

impl RawRainbow {
    /// Starts from a declared rainbow.
    fn from_resolved(r: &Rainbow) -> Self {
        RawRainbow {
            angle: (r.angle + 0.5 * r.width).to_degrees(),
            width: r.width.to_degrees(),
            distance: r.distance,
            jitter: r.jitter,
            direction: r.antisolar,
            up: r.up,
            arc: Some(r.arc_angle),
            falloff: Some(r.falloff_angle),
            colours: Some(r.colours.clone()),
        }
    }

    /// POV-Ray's checks and derived vectors at the end of the block.
    fn resolve(self, p: &mut Parser, kw: Tok) -> PResult<Rainbow> {
        // Defaults are a raw 180, never converted to radians.
        let arc = self.arc.unwrap_or(180.0);
        let falloff = self.falloff.or(self.arc).unwrap_or(180.0);
        if arc < falloff {
            return p.err(
                kw.span,
                "Rainbow arc angle must be greater than or equal to falloff angle.",
            );
        }
        if self.direction.length_squared() < 1e-10 || self.up.length_squared() < 1e-10 {
            return p.err(kw.span, "Rainbow's direction and up vector must not be zero.");
        }
        let dir = self.direction.normalize();
        let up = self.up.normalize();
        if (1.0 - up.dot(dir).abs()).abs() < 1e-10 {
            return p.err(kw.span, "Rainbow's up and direction vector are co-linear.");
        }
        let right = up.cross(dir).normalize();
        let up = dir.cross(right).normalize();
        Ok(Rainbow {
            angle: (self.angle - 0.5 * self.width).to_radians(),
            width: self.width.to_radians(),
            distance: self.distance,
            jitter: self.jitter,
            antisolar: dir,
            up,
            right,
            arc_angle: arc,
            falloff_angle: falloff,
            falloff_width: arc - falloff,
            colours: self.colours.unwrap_or(BlendMap { entries: Vec::new() }),
        })
    }
}

/// `then` applied after `base`, if any.
fn compose(base: Option<Transform>, then: &Transform) -> Transform {
    match base {
        Some(b) => b.then(then),
        None => *then,
    }
}
