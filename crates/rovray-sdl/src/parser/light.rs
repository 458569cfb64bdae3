//! `light_source { }`.

use super::stream::Tok;
use super::transform::is_transform_keyword;
use super::{PResult, Parser};
use crate::diagnostic::Diagnostic;
use crate::keywords::Keyword;
use crate::lexer::{Punct, TokenKind};
use crate::value::Value;
use rovray_scene::{Object, Shape};

impl Parser {
    /// `light_source { position, colour modifiers }` (keyword read), as an
    /// object so it can stand inside CSG.
    pub(super) fn parse_light_source(&mut self, kw: Tok) -> PResult<Object> {
        use Keyword::*;
        self.expect_open("light_source")?;
        let t = self.next()?;
        let light_ident = match t.kind {
            TokenKind::Ident(sym) => match self.scopes.lookup(sym) {
                Some(Value::Object(o)) if matches!(o.shape, Shape::Light(_)) => Some((**o).clone()),
                Some(Value::Object(_)) => return self.expected("'light source identifier or position'", t),
                _ => None,
            },
            _ => None,
        };
        let mut obj = match light_ident {
            Some(o) => o,
            None => {
                self.unget(t);
                let position = self.parse_vector()?;
                self.opt_comma()?;
                let colour = self.parse_rgb()?;
                rovray_scene::Object::new(
                    Shape::Light(std::boxed::Box::new(rovray_scene::LightSource::point(
                        position, colour, kw.span,
                    ))),
                    kw.span,
                )
            }
        };
        loop {
            let t = self.next()?;
            let Some(k) = t.keyword() else {
                if t.is(Punct::RBrace) {
                    break;
                }
                return self.no_matching("light_source", t);
            };
            match k {
                _ if is_transform_keyword(k) => {
                    let (op, tr) = self.parse_transform_statement(t)?;
                    obj.apply(op, &tr);
                }
                Shadowless => {
                    if let Shape::Light(l) = &mut obj.shape {
                        l.shadowless = true;
                    }
                }
                MediaInteraction | MediaAttenuation => {
                    self.optional_bool()?;
                }
                Photons => {
                    self.expect_open("photons")?;
                    self.skip_balanced()?;
                }
                _ => return Err(self.diag(Diagnostic::unsupported(t.span, &format!("light_source {}", k.as_str())))),
            }
        }
        Ok(obj)
    }
}
