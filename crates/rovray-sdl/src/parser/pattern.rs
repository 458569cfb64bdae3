//! Pattern heads (`bozo`, `gradient <v>`, `crackle` …) and the pattern
//! modifiers shared by pigments and normals (turbulence, warps, frequency,
//! waves, pattern-specific settings).

use super::stream::Tok;
use super::{PResult, Parser};
use crate::diagnostic::Diagnostic;
use crate::keywords::Keyword;
use crate::lexer::{Punct, TokenKind};
use rovray_scene::glam::DVec3;
use rovray_scene::{Crackle, Pattern, PatternKind, Turbulence as Turb, Wave};

/// Keywords that name a pattern.
pub(super) fn is_pattern_keyword(k: Keyword) -> bool {
    use Keyword::*;
    matches!(
        k,
        Agate
            | Aoi
            | Average
            | Boxed
            | Bozo
            | Brick
            | Bumps
            | Cells
            | Checker
            | Crackle
            | Cubic
            | Cylindrical
            | DensityFile
            | Dents
            | Facets
            | Function
            | Gradient
            | Granite
            | Hexagon
            | ImageMap
            | ImagePattern
            | Julia
            | Leopard
            | Magnet
            | Mandel
            | Marble
            | Object
            | Onion
            | Pavement
            | PigmentPattern
            | Planar
            | Quilted
            | Radial
            | Ripples
            | Slope
            | Spherical
            | Spiral1
            | Spiral2
            | Spotted
            | Square
            | Tiling
            | Triangular
            | Waves
            | Wood
            | Wrinkles
            | UvMapping
            | BumpMap
            | Tiles
            | MaterialMap
    )
}

/// Keywords that modify a pattern.
pub(super) fn is_pattern_modifier(k: Keyword) -> bool {
    use Keyword::*;
    matches!(
        k,
        Frequency
            | Phase
            | RampWave
            | TriangleWave
            | SineWave
            | ScallopWave
            | CubicWave
            | PolyWave
            | Turbulence
            | Octaves
            | Omega
            | Lambda
            | Warp
            | NoiseGenerator
            | AgateTurb
            | BrickSize
            | Mortar
            | Form
            | Metric
            | Offset
            | Solid
            | Control0
            | Control1
            | Exponent
            | Interior
            | Exterior
    )
}

impl Parser {
    /// The pattern named by keyword `t` with its arguments, or an
    /// unsupported-feature error for patterns rovray does not evaluate yet.
    pub(super) fn pattern_head(&mut self, t: Tok) -> PResult<PatternKind> {
        use Keyword::*;
        let k = t.keyword().expect("pattern keyword");
        Ok(match k {
            Checker => PatternKind::Checker,
            Hexagon => PatternKind::Hexagon,
            Brick => PatternKind::Brick {
                size: DVec3::new(8.0, 3.0, 4.5),
                mortar: 0.5,
            },
            Gradient => PatternKind::Gradient(self.parse_vector()?.normalize_or_zero()),
            Radial => PatternKind::Radial,
            Onion => PatternKind::Onion,
            Leopard => PatternKind::Leopard,
            Spherical => PatternKind::Spherical,
            Boxed => PatternKind::Boxed,
            Cylindrical => PatternKind::Cylindrical,
            Planar => PatternKind::Planar,
            Bozo | Spotted => PatternKind::Bozo,
            Bumps => PatternKind::Bumps,
            Dents => PatternKind::Dents,
            Wrinkles => PatternKind::Wrinkles,
            Granite => PatternKind::Granite,
            Marble => PatternKind::Marble,
            Wood => PatternKind::Wood,
            Agate => PatternKind::Agate(1.0),
            Crackle => PatternKind::Crackle(rovray_scene::Crackle::default()),
            Cells => PatternKind::Cells,
            Ripples => PatternKind::Ripples,
            Waves => PatternKind::Waves,
            Quilted => PatternKind::Quilted(1.0, 1.0),
            Average => PatternKind::Average,
            Function => PatternKind::Function(std::sync::Arc::new(self.parse_function(t, false)?)),
            ImageMap => PatternKind::ImageMap(std::sync::Arc::new(
                self.parse_image_block(t, super::image::ImageUse::Colours)?.0,
            )),
            ImagePattern => PatternKind::ImagePattern(std::sync::Arc::new(
                self.parse_image_block(t, super::image::ImageUse::Values)?.0,
            )),
            BumpMap => PatternKind::BumpMap(std::sync::Arc::new(
                self.parse_image_block(t, super::image::ImageUse::Values)?.0,
            )),
            PigmentPattern => {
                self.expect_open("pigment_pattern")?;
                let base = self.defaults.pigment.clone();
                PatternKind::PigmentPattern(std::boxed::Box::new(self.parse_pigment_body(base)?))
            }
            _ => return Err(self.diag(Diagnostic::unsupported(t.span, &format!("the {} pattern", k.as_str())))),
        })
    }

    /// Applies the pattern modifier `k` (already read) to `p`.
    pub(super) fn pattern_modifier(&mut self, k: Keyword, t: Tok, p: &mut Pattern) -> PResult<()> {
        use Keyword::*;
        match k {
            Frequency => p.frequency = self.parse_float()? as f32,
            Phase => p.phase = self.parse_float()? as f32,
            RampWave => p.wave = Wave::Ramp,
            TriangleWave => p.wave = Wave::Triangle,
            SineWave => p.wave = Wave::Sine,
            ScallopWave => p.wave = Wave::Scallop,
            CubicWave => p.wave = Wave::Cubic,
            PolyWave => {
                let e = self.optional_amount()?;
                p.wave = Wave::Poly(e as f32);
            }
            NoiseGenerator => {
                let g = self.parse_float()? as i64;
                p.noise_generator = Some(g.clamp(1, 3) as u8);
            }
            Turbulence => {
                let v = self.parse_vector()?;
                p.turbulence.get_or_insert_with(Turb::default).amount = v;
            }
            Octaves => {
                let o = self.parse_float()? as i64;
                p.turbulence.get_or_insert_with(Turb::default).octaves = o.clamp(1, 10) as u32;
            }
            Omega => p.turbulence.get_or_insert_with(Turb::default).omega = self.parse_float()?,
            Lambda => p.turbulence.get_or_insert_with(Turb::default).lambda = self.parse_float()?,
            Warp => {
                let w = self.parse_warp(t)?;
                p.add_warp(w);
            }
            AgateTurb => {
                let v = self.parse_float()?;
                match &mut p.kind {
                    PatternKind::Agate(a) => *a = v,
                    _ => return self.err(t.span, "Keyword 'agate_turb' can only be used with agate."),
                }
            }
            BrickSize | Mortar => {
                let PatternKind::Brick { size, mortar } = &mut p.kind else {
                    return self.err(
                        t.span,
                        format!("Keyword '{}' cannot be used with non-brick.", k.as_str()),
                    );
                };
                if k == BrickSize {
                    *size = self.parse_vector()?;
                } else {
                    *mortar = self.parse_float()?;
                }
            }
            Form | Metric | Offset | Solid => {
                let PatternKind::Crackle(c) = &mut p.kind else {
                    return self.err(
                        t.span,
                        format!("Keyword '{}' can only be used in a crackle statement.", k.as_str()),
                    );
                };
                self.crackle_modifier(k, c)?;
            }
            Control0 | Control1 => {
                let v = self.parse_float()?;
                let PatternKind::Quilted(c0, c1) = &mut p.kind else {
                    return self.err(
                        t.span,
                        format!("Keyword '{}' can only be used with quilted.", k.as_str()),
                    );
                };
                if k == Control0 {
                    *c0 = v;
                } else {
                    *c1 = v;
                }
            }
            _ => return Err(self.diag(Diagnostic::unsupported(t.span, k.as_str()))),
        }
        Ok(())
    }

    fn crackle_modifier(&mut self, k: Keyword, c: &mut Crackle) -> PResult<()> {
        match k {
            Keyword::Form => c.form = self.parse_vector()?,
            Keyword::Metric => c.metric = self.parse_float()?,
            Keyword::Offset => c.offset = self.parse_float()?,
            _ => c.solid = true,
        }
        Ok(())
    }

    /// `warp { … }` (keyword read).
    fn parse_warp(&mut self, kw: Tok) -> PResult<rovray_scene::Warp> {
        use Keyword::*;
        self.expect_open("warp")?;
        let t = self.next()?;
        let warp = match t.keyword() {
            Some(Keyword::Turbulence) => {
                let mut turb = Turb {
                    amount: self.parse_vector()?,
                    ..Turb::default()
                };
                loop {
                    let m = self.next()?;
                    match m.kind {
                        TokenKind::Keyword(Octaves) => turb.octaves = (self.parse_float()? as i64).clamp(1, 10) as u32,
                        TokenKind::Keyword(Omega) => turb.omega = self.parse_float()?,
                        TokenKind::Keyword(Lambda) => turb.lambda = self.parse_float()?,
                        _ => {
                            self.unget(m);
                            break;
                        }
                    }
                }
                rovray_scene::Warp::Turbulence(turb)
            }
            Some(k @ (Repeat | BlackHole | Cylindrical | Spherical | Toroidal | Planar)) => {
                self.skip_balanced()?;
                return Err(self.diag(Diagnostic::unsupported(t.span, &format!("warp {{ {} }}", k.as_str()))));
            }
            _ if t.is(Punct::RBrace) => return self.err(kw.span, "Empty warp statement."),
            _ => return self.no_matching("warp", t),
        };
        let close = self.next()?;
        if !close.is(Punct::RBrace) {
            return self.no_matching("warp", close);
        }
        Ok(warp)
    }
}
