//! `media { … }`: sampling settings, absorption, emission, scattering and
//! densities, with POV-Ray's version-dependent defaults.

use super::transform::is_transform_keyword;
use super::{PResult, Parser};
use crate::keywords::Keyword;
use crate::lexer::{Punct, TokenKind};
use crate::value::Value;
use rovray_scene::{Media, Pigment, Rgbft};

impl Parser {
    /// A `media { … }` block (keyword read).
    pub(super) fn parse_media(&mut self) -> PResult<Media> {
        use Keyword::*;
        self.expect_open("media")?;
        let t = self.next()?;
        let mut m = match t.kind {
            TokenKind::Ident(sym) => match self.scopes.lookup(sym) {
                Some(Value::Media(x)) => (**x).clone(),
                _ => {
                    self.unget(t);
                    self.media_defaults()
                }
            },
            _ => {
                self.unget(t);
                self.media_defaults()
            }
        };
        loop {
            let t = self.next()?;
            match t.kind {
                TokenKind::Punct(Punct::RBrace) => return Ok(m),
                TokenKind::Keyword(Method) => {
                    let v = self.parse_float()? as i64;
                    if !(1..=3).contains(&v) {
                        return self.err(t.span, "Sample method choices are 1, 2, or 3.");
                    }
                    m.method = v as u8;
                }
                TokenKind::Keyword(Intervals) => {
                    let v = self.parse_float()? as i64;
                    if v < 1 {
                        return self.err(t.span, "At least one interval is needed in media.");
                    }
                    m.intervals = v as usize;
                }
                TokenKind::Keyword(Samples) => {
                    let min = self.parse_float()? as i64;
                    let max = if self.accept(Punct::Comma)? {
                        self.parse_float()? as i64
                    } else {
                        min
                    };
                    if min < 1 {
                        return self.err(t.span, "At least one sample per interval is needed in media.");
                    }
                    if max < min {
                        return self.err(
                            t.span,
                            "Maximum number of samples per interval smaller than minimum number.",
                        );
                    }
                    m.samples = (min as usize, max as usize);
                }
                TokenKind::Keyword(Jitter) => m.jitter = self.parse_float()?,
                TokenKind::Keyword(AaThreshold) => {
                    let v = self.parse_float()?;
                    if v <= 0.0 {
                        return self.err(t.span, "aa_threshold in media must be greater than zero.");
                    }
                    m.aa_threshold = v;
                }
                TokenKind::Keyword(AaLevel) => {
                    let v = self.parse_float()? as i64;
                    if v < 1 {
                        return self.err(t.span, "aa_level in media must be at least one.");
                    }
                    m.aa_level = v as i32;
                }
                TokenKind::Keyword(Collect) => {
                    self.optional_bool()?;
                }
                TokenKind::Keyword(Absorption) => m.absorption = self.parse_colour()?.rgb(),
                TokenKind::Keyword(Emission) => m.emission = self.parse_colour()?.rgb(),
                TokenKind::Keyword(Scattering) => self.parse_scattering(&mut m)?,
                TokenKind::Keyword(Confidence) => {
                    let v = self.parse_float()?;
                    if !(0.0..1.0).contains(&v) {
                        return self.err(t.span, "Illegal confidence value in media.");
                    }
                    m.confidence = v;
                }
                TokenKind::Keyword(Variance) => m.variance = self.parse_float()?,
                TokenKind::Keyword(Ratio) => m.ratio = self.parse_float()?,
                TokenKind::Keyword(Density) => {
                    let d = self.parse_density()?;
                    m.densities.insert(0, d);
                }
                TokenKind::Keyword(k) if is_transform_keyword(k) => {
                    let (_, tr) = self.parse_transform_statement(t)?;
                    m.transform(&tr);
                }
                _ => return self.no_matching("media", t),
            }
        }
    }

    /// The defaults of a new media: POV-Ray 3.5 and later sample adaptively.
    fn media_defaults(&self) -> Media {
        let mut m = Media::legacy();
        if self.version.number >= 350 {
            m.intervals = 1;
            m.samples = (10, 10);
            m.method = 3;
        }
        m
    }

    /// `scattering { TYPE [,] COLOUR [eccentricity e] [extinction x] }` (keyword read).
    fn parse_scattering(&mut self, m: &mut Media) -> PResult<()> {
        let open = self.expect_open("scattering")?;
        let ty = self.parse_float()? as i64;
        if !(1..=5).contains(&ty) {
            self.warn(open.span, "Unknown atmospheric scattering type.");
        }
        m.scattering_type = ty as i32;
        self.opt_comma()?;
        m.scattering = self.parse_colour()?.rgb();
        loop {
            let t = self.next()?;
            match t.keyword() {
                Some(Keyword::Eccentricity) => {
                    if ty != 5 {
                        return self.err(t.span, "Eccentricity cannot be used with this scattering type.");
                    }
                    m.eccentricity = self.parse_float()?;
                }
                Some(Keyword::Extinction) => m.extinction = self.parse_float()?,
                _ if t.is(Punct::RBrace) => return Ok(()),
                _ => return self.no_matching("scattering", t),
            }
        }
    }

    /// `density { … }` (keyword read): a pigment body (with `density_map`
    /// for `pigment_map`); an empty density is zero.
    pub(super) fn parse_density(&mut self) -> PResult<Pigment> {
        self.expect_open("density")?;
        let t = self.next()?;
        let base = match t.kind {
            TokenKind::Ident(sym) => match self.scopes.lookup(sym) {
                Some(Value::Pigment(p)) => {
                    let p = (**p).clone();
                    self.unget(t);
                    p
                }
                _ => {
                    self.unget(t);
                    Pigment::Solid(Rgbft::default())
                }
            },
            _ => {
                self.unget(t);
                Pigment::Solid(Rgbft::default())
            }
        };
        let was = std::mem::replace(&mut self.in_density, true);
        let d = self.parse_pigment_body(base);
        self.in_density = was;
        d
    }
}
