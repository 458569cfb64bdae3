//! `sky_sphere`, `fog` and `rainbow`.

use super::stream::Tok;
use super::transform::is_transform_keyword;
use super::{PResult, Parser};
use crate::keywords::Keyword;
use crate::lexer::{Punct, TokenKind};
use crate::value::Value;
use rovray_scene::{SkySphere, Transform};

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

/// `then` applied after `base`, if any.
fn compose(base: Option<Transform>, then: &Transform) -> Transform {
    match base {
        Some(b) => b.then(then),
        None => *then,
    }
}
