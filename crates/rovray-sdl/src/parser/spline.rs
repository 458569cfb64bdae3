//! `spline { … }` declarations and spline calls `S(t [, type])`.

use super::{PResult, Parser};
use crate::keywords::Keyword;
use crate::lexer::{Punct, TokenKind};
use crate::value::Value;
use rovray_scene::{Spline, SplineInterpolation};

/// The interpolation a spline type keyword names.
fn interpolation(k: Option<Keyword>) -> Option<SplineInterpolation> {
    Some(match k? {
        Keyword::LinearSpline => SplineInterpolation::Linear,
        Keyword::QuadraticSpline => SplineInterpolation::Quadratic,
        Keyword::CubicSpline => SplineInterpolation::CatmullRom,
        Keyword::NaturalSpline => SplineInterpolation::Natural,
        _ => return None,
    })
}

impl Parser {
    /// The body of `spline { [SPLINE_ID] [type…] key, value … }` after the
    /// keyword: an identifier copies a spline to extend, the last type
    /// keyword wins, entries are kept sorted by key.
    pub(super) fn parse_spline(&mut self) -> PResult<Spline> {
        let open = self.expect_open("spline")?;
        self.uses_splines = true;
        let t = self.next()?;
        let mut spline = match t.kind {
            TokenKind::Ident(sym) => match self.scopes.lookup(sym) {
                Some(Value::Spline(s)) => (**s).clone(),
                _ => {
                    self.unget(t);
                    Spline::new(SplineInterpolation::Linear, 2)
                }
            },
            _ => {
                self.unget(t);
                Spline::new(SplineInterpolation::Linear, 2)
            }
        };
        loop {
            let t = self.next()?;
            match interpolation(t.keyword()) {
                Some(kind) => spline.kind = kind,
                None => {
                    self.unget(t);
                    break;
                }
            }
        }
        // POV-Ray reads every value into one buffer, so components an entry
        // does not give keep the previous entry's values.
        let mut value = [0.0; 5];
        loop {
            let t = self.peek()?;
            if !self.starts_expression(t) {
                break;
            }
            let key = self.parse_float()?;
            self.opt_comma()?;
            let v = self.parse_additive()?;
            let terms = match v.n {
                1 => {
                    value[0] = v.v[0];
                    value[1] = v.v[0];
                    2
                }
                n => {
                    value[..n as usize].copy_from_slice(&v.v[..n as usize]);
                    n
                }
            };
            spline.terms = spline.terms.max(terms);
            self.opt_comma()?;
            spline.insert(key, value);
        }
        let close = self.next()?;
        if !close.is(Punct::RBrace) {
            return self.no_matching("spline", close);
        }
        if spline.entries().is_empty() {
            return self.err(open.span.to(close.span), "Spline must have at least one entry.");
        }
        spline.prepare();
        Ok(spline)
    }

    /// `S(t [, type])` after a spline identifier: the spline's value at `t`
    /// with its own interpolation or the one named. A spline function
    /// (`typed` false) takes only `t`.
    pub(super) fn spline_call(&mut self, spline: &Spline, typed: bool) -> PResult<crate::value::Num> {
        self.expect(Punct::LParen)?;
        let t = self.parse_float()?;
        let value = if typed && self.accept(Punct::Comma)? {
            let k = self.next()?;
            let Some(kind) = interpolation(k.keyword()) else {
                return self.err(
                    k.span,
                    "linear_spline, quadratic_spline, natural_spline, or cubic_spline expected.",
                );
            };
            spline.with_kind(kind).eval(t)
        } else {
            spline.eval(t)
        };
        self.expect(Punct::RParen)?;
        Ok(crate::value::Num::vector(&value[..spline.terms as usize]))
    }
}
