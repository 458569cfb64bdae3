//! `global_settings { }` and `background { }`.

use super::stream::Tok;
use super::{PResult, Parser};
use crate::keywords::Keyword;
use crate::lexer::{Punct, TokenKind};

impl Parser {
    /// `global_settings { … }` (keyword read).
    pub(super) fn parse_global_settings(&mut self, _kw: Tok) -> PResult<()> {
        use Keyword::*;
        self.expect_open("global_settings")?;
        loop {
            let t = self.next()?;
            let Some(k) = t.keyword() else {
                if t.is(Punct::RBrace) {
                    return Ok(());
                }
                return self.no_matching("global_settings", t);
            };
            match k {
                AssumedGamma => {
                    let g = if self.accept_kw(Srgb)?.is_some() {
                        2.2
                    } else {
                        self.parse_float()?
                    };
                    if self.assumed_gamma_seen {
                        self.warn(t.span, "assumed_gamma given more than once; only the first counts.");
                    } else {
                        self.assumed_gamma_seen = true;
                        self.scene.settings.assumed_gamma = Some(g as f32);
                    }
                }
                MaxTraceLevel => {
                    let v = self.parse_float()? as i64;
                    if v > 256 {
                        self.warn(t.span, "max_trace_level larger than 256; using 256.");
                    }
                    self.scene.settings.max_trace_level = v.clamp(1, 256) as u32;
                }
                AdcBailout => self.scene.settings.adc_bailout = self.parse_float()? as f32,
                AmbientLight => self.scene.settings.ambient_light = self.parse_rgb()?,
                IridWavelength => self.scene.settings.irid_wavelength = self.parse_rgb()?,
                Charset => {
                    self.next()?;
                }
                NoiseGenerator => {
                    let g = self.parse_float()? as i64;
                    self.noise_generator = Some(g.clamp(1, 3) as u8);
                }
                NumberOfWaves => {
                    let n = self.parse_float()? as i64;
                    self.scene.settings.number_of_waves = n.max(1) as u32;
                }
                MaxIntersections | MmPerUnit => {
                    self.parse_float()?;
                }
                HfGray16 => {
                    self.optional_bool()?;
                }
                Radiosity | Photons | Subsurface => self.skip_unsupported_block(t, k.as_str())?,
                _ => return self.no_matching("global_settings", t),
            }
        }
    }

    /// `background { colour }` (keyword read).
    pub(super) fn parse_background(&mut self, _kw: Tok) -> PResult<()> {
        self.expect_open("background")?;
        let c = self.parse_colour()?;
        self.scene.background = c;
        let t = self.next()?;
        if !t.is(Punct::RBrace) {
            return self.no_matching("background", t);
        }
        let _ = TokenKind::Eof;
        Ok(())
    }
}
