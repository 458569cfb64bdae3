//! `material { [MATERIAL_IDENT] texture { } interior_texture { } interior { } transforms }`:
//! a bundle of an object's surface and interior, declared once and
//! applied with one statement.

use super::{PResult, Parser};
use crate::keywords::Keyword;
use crate::lexer::{Punct, TokenKind};
use crate::value::{Material, Value};
use std::sync::Arc;

impl Parser {
    /// A material block after its `{`, applied over `base` (an object's
    /// current texture and interior, or nothing in a `#declare`).
    pub(super) fn parse_material_body(&mut self, base: Material) -> PResult<Material> {
        let mut m = base;
        let t = self.next()?;
        match t.kind {
            TokenKind::Ident(sym) => match self.scopes.lookup(sym) {
                Some(Value::Material(x)) => m = (**x).clone(),
                _ => return self.no_matching("material", t),
            },
            _ => self.unget(t),
        }
        loop {
            let t = self.next()?;
            match t.keyword() {
                Some(Keyword::Texture) => {
                    // Like an object's texture statement: layered on top.
                    let old = m.texture.take();
                    m.texture = Some(self.layer_texture(t, old)?);
                }
                Some(Keyword::InteriorTexture) => {
                    self.expect_open("interior_texture")?;
                    m.interior_texture = Some(Arc::new(self.parse_texture_body()?));
                }
                Some(Keyword::Interior) => {
                    self.expect_open("interior")?;
                    let base = m.interior.as_deref().cloned().unwrap_or_default();
                    m.interior = Some(Arc::new(self.parse_interior_body(base)?));
                }
                Some(k) if super::transform::is_transform_keyword(k) => {
                    let (_, tr) = self.parse_transform_statement(t)?;
                    for tex in [&mut m.texture, &mut m.interior_texture].into_iter().flatten() {
                        Arc::make_mut(tex).transform(&tr);
                    }
                }
                _ if t.is(Punct::RBrace) => return Ok(m),
                _ => return self.no_matching("material", t),
            }
        }
    }
}
