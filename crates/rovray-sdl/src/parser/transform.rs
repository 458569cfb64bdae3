//! Transformation statements: `translate`, `rotate`, `scale`, `matrix` and
//! `transform` (identifier or block, with `inverse`).

use super::stream::Tok;
use super::{PResult, Parser};
use crate::keywords::Keyword;
use crate::lexer::{Punct, TokenKind};
use crate::value::Value;
use rovray_scene::{Transform, TransformOp};

/// Whether a keyword starts a transformation statement.
pub(super) fn is_transform_keyword(k: Keyword) -> bool {
    matches!(
        k,
        Keyword::Translate | Keyword::Rotate | Keyword::Scale | Keyword::Matrix | Keyword::Transform
    )
}

impl Parser {
    /// The transformation statement whose keyword `t` was just read.
    pub(super) fn parse_transform_statement(&mut self, t: Tok) -> PResult<(TransformOp, Transform)> {
        Ok(match t.keyword() {
            Some(Keyword::Translate) => {
                let v = self.parse_vector()?;
                (TransformOp::Translate(v), Transform::translation(v))
            }
            Some(Keyword::Rotate) => {
                let v = self.parse_vector()?;
                (TransformOp::Rotate(v), Transform::rotation(v))
            }
            Some(Keyword::Scale) => {
                let mut v = self.parse_vector()?;
                for (c, axis) in [(&mut v.x, "X"), (&mut v.y, "Y"), (&mut v.z, "Z")] {
                    if *c == 0.0 {
                        *c = 1.0;
                        self.warn(t.span, format!("Illegal Value: Scale {axis} by 0.0. Changed to 1.0."));
                    }
                }
                (TransformOp::Scale(v), Transform::scaling(v))
            }
            Some(Keyword::Matrix) => (TransformOp::General, self.parse_matrix(t)?),
            Some(Keyword::Transform) => (TransformOp::General, self.parse_transform_value()?),
            _ => return self.expected("'transformation'", t),
        })
    }

    /// `<m00, m01, …, m32>`: twelve floats.
    fn parse_matrix(&mut self, t: Tok) -> PResult<Transform> {
        self.expect(Punct::Lt)?;
        let mut m = [0.0; 12];
        self.with_directives_enabled(|p| {
            for (i, slot) in m.iter_mut().enumerate() {
                if i > 0 {
                    p.expect(Punct::Comma)?;
                }
                *slot = p.parse_float()?;
            }
            Ok(())
        })?;
        self.expect(Punct::Gt)?;
        for j in 0..3 {
            if (0..3).all(|i| m[i * 3 + j].abs() < 1e-10) {
                m[j * 3 + j] = 1.0;
                self.warn(t.span, "Singular matrix column set to 1.");
            }
        }
        match Transform::from_pov_matrix(m) {
            Some(tr) => Ok(tr),
            None => self.err(t.span, "Singular matrix in matrix transformation."),
        }
    }

    /// After `transform`: an identifier or a `{ … }` block.
    pub(super) fn parse_transform_value(&mut self) -> PResult<Transform> {
        let t = self.next()?;
        if let TokenKind::Ident(sym) = t.kind {
            return match self.scopes.lookup(sym) {
                Some(Value::Transform(tr)) => Ok(**tr),
                _ => self.expected("'transform identifier'", t),
            };
        }
        if !t.is(Punct::LBrace) {
            return self.expected("'{' or a transform identifier", t);
        }
        self.parse_transform_block()
    }

    /// The contents of `transform { … }` after the `{`.
    pub(super) fn parse_transform_block(&mut self) -> PResult<Transform> {
        let mut acc = Transform::IDENTITY;
        let mut inverse = false;
        loop {
            let t = self.next()?;
            match t.kind {
                TokenKind::Punct(Punct::RBrace) => break,
                TokenKind::Keyword(Keyword::Inverse) => inverse = true,
                TokenKind::Keyword(k) if is_transform_keyword(k) => {
                    let (_, tr) = self.parse_transform_statement(t)?;
                    acc = acc.then(&tr);
                }
                TokenKind::Ident(sym) => match self.scopes.lookup(sym) {
                    Some(Value::Transform(tr)) => acc = acc.then(tr),
                    _ => return self.no_matching("transform", t),
                },
                _ => return self.no_matching("transform", t),
            }
        }
        Ok(if inverse { acc.inverted() } else { acc })
    }
}
