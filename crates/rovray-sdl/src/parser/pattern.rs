//! Pattern heads (`bozo`, `gradient <v>`, `crackle` …) and the pattern
//! modifiers shared by pigments and normals (turbulence, warps, frequency,
//! waves, pattern-specific settings).

use super::stream::Tok;
use super::{PResult, Parser};
use crate::diagnostic::Diagnostic;
use crate::keywords::Keyword;
use crate::lexer::{Punct, TokenKind};
use rovray_scene::glam::DVec3;
use rovray_scene::{
    BlackHole, Crackle, Fractal, FractalKind, MappingWarp, Pattern, PatternKind, Turbulence as Turb, Warp as W, Wave,
};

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
            | Size
            | Coords
            | Exponent
            | Interior
            | Exterior
            | Interpolate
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
            Square => PatternKind::Square,
            Triangular => PatternKind::Triangular,
            Cubic => PatternKind::Cubic,
            Tiling => PatternKind::Tiling(self.parse_float()? as i32),
            Aoi => PatternKind::Aoi,
            Facets => PatternKind::Facets(rovray_scene::Facets::default()),
            Object => {
                // `object { OBJECT items }`: the items and the closing brace
                // follow; `end_pattern_head` reads the brace.
                self.expect_open("object")?;
                let object = match self.object_ident_start()? {
                    Some(o) => o,
                    None => self.parse_object()?,
                };
                PatternKind::Object(std::sync::Arc::new(rovray_scene::ObjectPattern::new(object)))
            }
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
            Bozo => PatternKind::Bozo,
            Spotted => PatternKind::Spotted,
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
            DensityFile => PatternKind::DensityFile(std::sync::Arc::new(self.density_file()?)),
            Slope => PatternKind::Slope(std::boxed::Box::new(self.slope_pattern(t)?)),
            Spiral1 => PatternKind::Spiral1(self.parse_float()? as i16 as i32),
            Spiral2 => PatternKind::Spiral2(self.parse_float()? as i16 as i32),
            Mandel => PatternKind::Fractal(std::boxed::Box::new(self.fractal(FractalKind::Mandel)?)),
            Julia => {
                let c = self.parse_uv()?;
                self.opt_comma()?;
                PatternKind::Fractal(std::boxed::Box::new(self.fractal(FractalKind::Julia(c))?))
            }
            Magnet => {
                let n = self.parse_float()? as i64;
                if n != 1 && n != 2 {
                    return self.err(t.span, "Invalid magnet-mandel/julia pattern type found.");
                }
                let m = self.next()?;
                let julia = match m.keyword() {
                    Some(Mandel) => None,
                    Some(Julia) => {
                        let c = self.parse_uv()?;
                        self.opt_comma()?;
                        Some(c)
                    }
                    _ => return self.expected("'mandel' or 'julia'", m),
                };
                let kind = FractalKind::Magnet { second: n == 2, julia };
                PatternKind::Fractal(std::boxed::Box::new(self.fractal(kind)?))
            }
            PigmentPattern => {
                self.expect_open("pigment_pattern")?;
                let base = self.defaults.pigment.clone();
                PatternKind::PigmentPattern(std::boxed::Box::new(self.parse_pigment_body(base)?))
            }
            _ => return Err(self.diag(Diagnostic::unsupported(t.span, &format!("the {} pattern", k.as_str())))),
        })
    }

    /// The error POV-Ray gives for a normal-only pattern (`facets`) used
    /// in a pigment, texture or function.
    pub(super) fn only_in_normals(&mut self, kind: &PatternKind, t: Tok) -> PResult<()> {
        if matches!(kind, PatternKind::Facets(_)) {
            return self.err(t.span, "Keyword 'facets' can only be used in a normal statement.");
        }
        Ok(())
    }

    /// Reads what closes a pattern head after its list items: the `}` of
    /// `object { … }`; nothing for other patterns.
    pub(super) fn end_pattern_head(&mut self, kind: &PatternKind) -> PResult<()> {
        if matches!(kind, PatternKind::Object(_)) {
            self.expect(Punct::RBrace)?;
        }
        Ok(())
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
            Metric if matches!(p.kind, PatternKind::Facets(_)) => {
                // A vector, as for crackle; only its x is used.
                let metric = self.parse_vector()?.x;
                if let PatternKind::Facets(f) = &mut p.kind {
                    f.metric = metric;
                }
            }
            Size | Coords => {
                let v = self.parse_float()?;
                let PatternKind::Facets(f) = &mut p.kind else {
                    return self.err(
                        t.span,
                        format!("Keyword '{}' can only be used in a facets statement.", k.as_str()),
                    );
                };
                if k == Size {
                    f.size = v;
                } else {
                    f.coords = v;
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
            Interpolate => {
                let n = (self.parse_float()? as i64).rem_euclid(10) as u8;
                let PatternKind::DensityFile(g) = &mut p.kind else {
                    return self.no_matching("pattern", t);
                };
                if n >= 2 {
                    return Err(self.diag(Diagnostic::unsupported(t.span, "density_file tricubic interpolation")));
                }
                std::sync::Arc::make_mut(g).interpolate = n;
            }
            Exponent | Interior | Exterior => {
                let PatternKind::Fractal(f) = &mut p.kind else {
                    return Err(self.diag(Diagnostic::unsupported(t.span, k.as_str())));
                };
                self.fractal_modifier(k, t, f)?;
            }
            _ => return Err(self.diag(Diagnostic::unsupported(t.span, k.as_str()))),
        }
        Ok(())
    }

    /// `slope <v>` or `slope { [point_at] <v> [lo [, hi]] [altitude <a> [lo [, hi]]] }`.
    fn slope_pattern(&mut self, kw: Tok) -> PResult<rovray_scene::Slope> {
        if !self.accept(Punct::LBrace)? {
            let v = self.parse_vector()?;
            return self.finish_slope(kw, v, false, (0.0, 0.0), None);
        }
        let point_at = self.accept_kw(Keyword::PointAt)?.is_some();
        let v = self.parse_vector()?;
        let range = self.slope_range(kw, "Zero slope range, ignoring.")?;
        let mut altitude = None;
        while let Some(t) = self.accept_kw(Keyword::Altitude)? {
            if point_at {
                return self.err(t.span, "Keyword 'altitude' cannot be used with 'point_at'.");
            }
            let a = self.parse_vector()?;
            altitude = Some((a, self.slope_range(t, "Zero gradient range, ignoring.")?));
        }
        self.expect(Punct::RBrace)?;
        self.finish_slope(kw, v, point_at, range, altitude)
    }

    /// The optional `[,] lo [,] hi` of a slope or altitude, stored as
    /// (lo, hi − lo); equal non-zero ends are dropped with a warning.
    fn slope_range(&mut self, at: Tok, zero: &str) -> PResult<(f64, f64)> {
        let mut ends = [0.0; 2];
        for e in &mut ends {
            self.opt_comma()?;
            let next = self.peek()?;
            if self.starts_expression(next) && !next.is_kw(Keyword::Altitude) {
                *e = self.parse_float()?;
            }
        }
        let [lo, hi] = ends;
        if hi != 0.0 && hi == lo {
            self.warn(at.span, zero);
            return Ok((0.0, 0.0));
        }
        Ok((lo, hi - lo))
    }

    fn finish_slope(
        &mut self,
        kw: Tok,
        v: DVec3,
        point_at: bool,
        range: (f64, f64),
        altitude: Option<(DVec3, (f64, f64))>,
    ) -> PResult<rovray_scene::Slope> {
        let unit = |a: DVec3| if a.length() > 0.0 { a / a.length() } else { a };
        if point_at {
            return Ok(rovray_scene::Slope {
                direction: v,
                point_at,
                range,
                altitude: None,
                weights: (1.0, 0.0),
            });
        }
        let slope_len = v.length();
        let alt_len = altitude.map_or(0.0, |(a, _)| a.length());
        let total = (slope_len + alt_len) as f32 as f64;
        if total == 0.0 {
            return self.err(kw.span, "Zero length for both slope and gradient.");
        }
        let w = slope_len / total;
        Ok(rovray_scene::Slope {
            direction: unit(v),
            point_at,
            range,
            altitude: altitude.filter(|_| alt_len > 0.0).map(|(a, r)| (unit(a), r)),
            weights: (w, 1.0 - w),
        })
    }

    /// `density_file df3 "file"` (keyword read; `interpolate` is a modifier).
    fn density_file(&mut self) -> PResult<rovray_scene::DensityGrid> {
        let t = self.next()?;
        if !t.is_kw(Keyword::Df3) {
            return self.expected("'df3'", t);
        }
        let span = self.peek()?.span;
        let name = self.parse_string()?;
        let path = self.locate_data_file(&name);
        self.access
            .check_read(&path)
            .map_err(|m| self.diag(Diagnostic::error(span, m)))?;
        let bytes = std::fs::read(&path)
            .map_err(|e| self.diag(Diagnostic::error(span, format!("Cannot open density file {name}: {e}"))))?;
        read_df3(&bytes).ok_or_else(|| self.diag(Diagnostic::error(span, "Cannot read density file.")))
    }

    /// A `<u, v>` pair (a vector's first two components).
    fn parse_uv(&mut self) -> PResult<[f64; 2]> {
        let v = self.parse_vector()?;
        Ok([v.x, v.y])
    }

    /// The iteration count of a fractal pattern, with the defaults.
    fn fractal(&mut self, kind: FractalKind) -> PResult<Fractal> {
        let iterations = self.parse_float()? as i64;
        Ok(Fractal {
            kind,
            iterations: iterations.max(0) as u32,
            exponent: 2,
            exterior: (1, 1.0),
            interior: (0, 1.0),
        })
    }

    /// `exponent`, `exterior T, F` and `interior T, F` of a fractal.
    fn fractal_modifier(&mut self, k: Keyword, t: Tok, f: &mut Fractal) -> PResult<()> {
        match k {
            Keyword::Exponent => {
                if matches!(f.kind, FractalKind::Magnet { .. }) {
                    return self.err(t.span, "exponent only in mandel or julia");
                }
                let e = self.parse_float()? as i64;
                f.exponent = if (2..=33).contains(&e) {
                    e as u32
                } else {
                    self.warn(t.span, "Invalid exponent. Using default exponent 2.");
                    2
                };
            }
            _ => {
                let ty = self.parse_float()? as i64;
                let max = if k == Keyword::Exterior { 8 } else { 6 };
                if !(0..=max).contains(&ty) {
                    return self.err(
                        t.span,
                        format!("Invalid fractal {} type. Valid types are 0 to {max}.", k.as_str()),
                    );
                }
                self.opt_comma()?;
                let factor = self.parse_float()?;
                if k == Keyword::Exterior {
                    if (ty == 7 && factor < 1.0) || (ty == 8 && factor < 0.0) {
                        return self.err(t.span, "An exterior factor below 1 divides by zero here.");
                    }
                    f.exterior = (ty as u8, factor);
                } else {
                    f.interior = (ty as u8, factor);
                }
            }
        }
        Ok(())
    }

    fn crackle_modifier(&mut self, k: Keyword, c: &mut Crackle) -> PResult<()> {
        match k {
            Keyword::Form => c.form = self.parse_vector()?,
            // A vector for backward compatibility; only its x is used.
            Keyword::Metric => c.metric = self.parse_vector()?.x,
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
                W::Turbulence(turb)
            }
            Some(Repeat) => self.repeat_warp(t)?,
            Some(BlackHole) => self.black_hole_warp(t)?,
            Some(k @ (Cylindrical | Spherical | Toroidal)) => {
                let mut kind = match k {
                    Cylindrical => MappingWarp::Cylindrical,
                    Spherical => MappingWarp::Spherical,
                    _ => MappingWarp::Toroidal(1.0),
                };
                let (mut orientation, mut dist_exp) = (DVec3::Z, 0.0);
                loop {
                    let m = self.next()?;
                    match m.keyword() {
                        Some(Orientation) => orientation = self.parse_vector()?.normalize_or_zero(),
                        Some(DistExp) => dist_exp = self.parse_float()?,
                        Some(MajorRadius) if matches!(kind, MappingWarp::Toroidal(_)) => {
                            kind = MappingWarp::Toroidal(self.parse_float()?)
                        }
                        _ => {
                            self.unget(m);
                            break;
                        }
                    }
                }
                W::Mapping {
                    kind,
                    orientation,
                    dist_exp,
                }
            }
            Some(Planar) => {
                let next = self.peek()?;
                let mut orientation = DVec3::Z;
                if !next.is(Punct::RBrace) {
                    orientation = self.parse_vector()?.normalize_or_zero();
                    self.opt_comma()?;
                }
                let offset = if self.peek()?.is(Punct::RBrace) {
                    0.0
                } else {
                    self.parse_float()?
                };
                W::Mapping {
                    kind: MappingWarp::Planar(offset),
                    orientation,
                    dist_exp: 0.0,
                }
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

    /// `repeat V [offset O] [flip F]` (keyword read).
    fn repeat_warp(&mut self, kw: Tok) -> PResult<W> {
        let v = self.parse_vector()?;
        let axes: Vec<usize> = (0..3).filter(|&i| v[i] != 0.0).collect();
        let axis = match axes.as_slice() {
            [a] => *a,
            [] => return self.err(kw.span, "No axis specified in repeat."),
            _ => return self.err(kw.span, "Can only repeat along 1 axis."),
        };
        let (mut offset, mut flip) = (DVec3::ZERO, DVec3::ONE);
        loop {
            let m = self.next()?;
            match m.keyword() {
                Some(Keyword::Offset) => offset = self.parse_vector()?,
                Some(Keyword::Flip) => {
                    let f = self.parse_vector()?;
                    flip = DVec3::from_array(f.to_array().map(|c| if c != 0.0 { -1.0 } else { 1.0 }));
                }
                _ => {
                    self.unget(m);
                    break;
                }
            }
        }
        Ok(W::Repeat {
            axis,
            width: v[axis] as f32,
            offset,
            flip,
        })
    }

    /// `black_hole <centre>, radius` and its settings (keyword read).
    fn black_hole_warp(&mut self, _kw: Tok) -> PResult<W> {
        let centre = self.parse_vector()?;
        self.opt_comma()?;
        let radius = self.parse_float()?;
        let mut b = BlackHole {
            centre,
            radius,
            strength: 1.0,
            falloff: 2.0,
            inverse: false,
            kind: 0,
            repeat: None,
            uncertainty: None,
        };
        loop {
            let m = self.next()?;
            match m.keyword() {
                Some(Keyword::Strength) => b.strength = self.parse_float()?,
                Some(Keyword::Falloff) => b.falloff = self.parse_float()?,
                Some(Keyword::Inverse) => b.inverse = true,
                Some(Keyword::Type) => b.kind = self.parse_float()? as i32,
                Some(Keyword::Repeat) => {
                    b.repeat = Some(self.parse_vector()?);
                    self.check_black_hole(m, &mut b);
                }
                Some(Keyword::Turbulence) => {
                    b.uncertainty = Some(self.parse_vector()?);
                    self.check_black_hole(m, &mut b);
                }
                _ => {
                    self.unget(m);
                    break;
                }
            }
        }
        Ok(W::BlackHole(std::boxed::Box::new(b)))
    }

    /// POV-Ray's repeat sanity check of a black hole, run after each
    /// `repeat` and `turbulence`: the tiles must hold the hole.
    fn check_black_hole(&mut self, at: Tok, b: &mut BlackHole) {
        let Some(mut r) = b.repeat else { return };
        let u = b.uncertainty.unwrap_or(DVec3::ZERO);
        for i in 0..3 {
            if r[i] > 0.0 {
                if b.centre[i] < b.radius {
                    b.centre[i] = b.radius;
                }
                if r[i] < b.centre[i] + b.radius + u[i] {
                    r[i] = b.centre[i] + b.radius + u[i];
                    self.warn(at.span, "Black Hole repeat vector too small; increasing it.");
                }
                if r[i] < 1e-10 {
                    r[i] = 0.0;
                }
            }
        }
        b.repeat = Some(r);
    }
}

/// A df3 file: three big-endian sizes, then 8-, 16- or 32-bit big-endian
/// voxels (the width follows from the file size).
fn read_df3(bytes: &[u8]) -> Option<rovray_scene::DensityGrid> {
    let be16 = |i: usize| Some(u16::from_be_bytes([*bytes.get(i)?, *bytes.get(i + 1)?]) as usize);
    let size = [be16(0)?, be16(2)?, be16(4)?];
    let n = size[0] * size[1] * size[2];
    if n == 0 {
        return None;
    }
    let data = &bytes[6..];
    let width = data.len() / n;
    let values = match width {
        1 => data[..n].iter().map(|&v| v as f64 / 255.0).collect(),
        2 => data[..2 * n]
            .chunks_exact(2)
            .map(|c| u16::from_be_bytes([c[0], c[1]]) as f64 / 65535.0)
            .collect(),
        w if w >= 4 => data[..4 * n]
            .chunks_exact(4)
            .map(|c| u32::from_be_bytes([c[0], c[1], c[2], c[3]]) as f64 / 4294967295.0)
            .collect(),
        _ => return None,
    };
    Some(rovray_scene::DensityGrid {
        size,
        values,
        interpolate: 0,
    })
}
