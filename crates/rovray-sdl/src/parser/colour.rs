//! Colour expressions: `rgb…`/`srgb…` heads, component keywords, and the
//! expression form with POV-Ray's promotion rules (`color 0.5` sets all five
//! channels).

use super::image::srgb_decode;
use super::{PResult, Parser};
use crate::keywords::Keyword;
use crate::lexer::TokenKind;
use crate::value::Num;
use rovray_scene::{Rgb, Rgbft};

impl Parser {
    /// A colour as a 5-component number.
    pub(super) fn parse_colour_num(&mut self) -> PResult<Num> {
        use Keyword::*;
        let mut t = self.next()?;
        if t.is_kw(Color) {
            t = self.next()?;
        }
        let head = |p: &mut Self, terms: u8| -> PResult<Num> {
            let n = p.parse_full()?;
            if n.n > terms && n.n != 1 {
                p.warn(
                    t.span,
                    format!(
                        "Suspicious expression after {}.",
                        t.keyword().map_or("", |k| k.as_str())
                    ),
                );
            }
            Ok(n.promote(terms))
        };
        let mut c = match t.kind {
            TokenKind::Keyword(k @ (Rgb | Srgb)) => {
                let n = head(self, 3)?;
                let mut c = Num::vector(&[n.v[0], n.v[1], n.v[2], 0.0, 0.0]);
                if k == Srgb {
                    self.decode_srgb(&mut c, t.span)?;
                }
                c
            }
            TokenKind::Keyword(k @ (Rgbf | Rgbt | Srgbf | Srgbt)) => {
                let n = head(self, 4)?;
                let mut c = Num::vector(&[n.v[0], n.v[1], n.v[2], 0.0, 0.0]);
                if matches!(k, Rgbf | Srgbf) {
                    c.v[3] = n.v[3];
                } else {
                    c.v[4] = n.v[3];
                }
                if matches!(k, Srgbf | Srgbt) {
                    self.decode_srgb(&mut c, t.span)?;
                }
                c
            }
            TokenKind::Keyword(k @ (Rgbft | Srgbft)) => {
                let mut c = head(self, 5)?;
                c.n = 5;
                if k == Srgbft {
                    self.decode_srgb(&mut c, t.span)?;
                }
                c
            }
            TokenKind::Keyword(Red | Green | Blue | Filter | Transmit | Alpha) => {
                self.unget(t);
                Num::vector(&[0.0; 5])
            }
            _ => {
                self.unget(t);
                let start = t.span;
                let n = self.parse_full()?;
                if n.n > 5 {
                    return self.err(start, "Expected 'color'");
                }
                n.promote(5)
            }
        };
        c.n = 5;
        loop {
            let m = self.next()?;
            let i = match m.kind {
                TokenKind::Keyword(Red) => 0,
                TokenKind::Keyword(Green) => 1,
                TokenKind::Keyword(Blue) => 2,
                TokenKind::Keyword(Filter) => 3,
                TokenKind::Keyword(Alpha) => {
                    self.warn(m.span, "Keyword ALPHA discontinued. Use FILTER instead.");
                    3
                }
                TokenKind::Keyword(Transmit) => 4,
                _ => {
                    self.unget(m);
                    return Ok(c);
                }
            };
            c.v[i] = self.parse_float()?;
        }
    }

    fn decode_srgb(&mut self, c: &mut Num, at: rovray_scene::Span) -> PResult<()> {
        if !self.assumed_gamma_seen {
            return self.err(at, "Cannot parse sRGB colors before assumed_gamma has been set.");
        }
        let g = self.scene.settings.assumed_gamma.unwrap_or(1.0) as f64;
        for v in &mut c.v[..3] {
            let lin = srgb_decode(*v);
            *v = if (g - 1.0).abs() < 0.01 {
                lin
            } else {
                lin.max(0.0).powf(1.0 / g)
            };
        }
        Ok(())
    }

    /// A full colour (all five channels).
    pub(super) fn parse_colour(&mut self) -> PResult<Rgbft> {
        Ok(self.parse_colour_num()?.to_rgbft())
    }

    /// A pure RGB colour (light colours, finish terms): a float promotes to
    /// three channels; filter and transmit are dropped with a warning.
    pub(super) fn parse_rgb(&mut self) -> PResult<Rgb> {
        let t = self.peek()?;
        let is_colour = matches!(t.kind, TokenKind::Keyword(k) if super::expr::is_colour_keyword(k));
        let n = if is_colour {
            self.parse_colour_num()?
        } else {
            let n = self.parse_full()?;
            if n.n == 1 {
                n.promote(3)
            } else {
                n
            }
        };
        if n.n > 3 && (n.v[3] != 0.0 || n.v[4] != 0.0) {
            self.warn(
                t.span,
                "Expected pure RGB color expression, unexpected filter and transmit components will have no effect.",
            );
        }
        Ok(Rgb::new(n.v[0] as f32, n.v[1] as f32, n.v[2] as f32))
    }
}
