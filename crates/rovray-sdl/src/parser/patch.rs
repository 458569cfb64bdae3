//! `bicubic_patch { … }`: the keyword header (or the old positional one),
//! `uv_vectors` and the 16 control points.

use super::stream::Tok;
use super::{PResult, Parser};
use crate::keywords::Keyword;
use crate::lexer::TokenKind;
use rovray_scene::glam::{DVec2, DVec3};
use rovray_scene::{BicubicPatch, Object, Shape};

impl Parser {
    /// `bicubic_patch { … }` (keyword read).
    pub(super) fn parse_bicubic_patch(&mut self, kw: Tok) -> PResult<Object> {
        self.expect_open("bicubic_patch")?;
        if let Some(o) = self.object_ident_start()? {
            return self.finish_object(o, kw, "bicubic_patch");
        }
        let mut patch = BicubicPatch {
            points: [[DVec3::ZERO; 4]; 4],
            flatness: 0.0,
            u_steps: 0,
            v_steps: 0,
            uv: [DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::Y],
        };
        let mut kind: Option<i64> = None;
        let first = self.peek()?;
        if matches!(first.kind, TokenKind::Number { .. }) {
            self.warn(first.span, "Should use keywords for bicubic parameters.");
            let k = self.parse_float()? as i64;
            if k == 2 || k == 3 {
                patch.flatness = self.parse_float()?;
            } else {
                patch.flatness = 0.1;
            }
            patch.u_steps = self.parse_float()? as i64;
            patch.v_steps = self.parse_float()? as i64;
            kind = Some(k);
        } else {
            loop {
                let t = self.next()?;
                match t.keyword() {
                    Some(Keyword::Type) => kind = Some(self.parse_float()? as i64),
                    Some(Keyword::Flatness) => patch.flatness = self.parse_float()?,
                    Some(Keyword::USteps) => patch.u_steps = self.parse_float()? as i64,
                    Some(Keyword::VSteps) => patch.v_steps = self.parse_float()? as i64,
                    Some(Keyword::Accuracy) => {
                        self.parse_float()?;
                    }
                    Some(Keyword::UvVectors) => {
                        for (i, uv) in patch.uv.iter_mut().enumerate() {
                            if i > 0 {
                                self.opt_comma()?;
                            }
                            let v = self.parse_vector()?;
                            *uv = DVec2::new(v.x, v.y);
                        }
                        break;
                    }
                    _ => {
                        self.unget(t);
                        break;
                    }
                }
            }
        }
        match kind {
            None => return self.err(kw.span, "Undefined bicubic patch type."),
            Some(k) if k < 0 => return self.err(kw.span, "Undefined bicubic patch type."),
            Some(k) if k > 1 => self.warn(kw.span, "Patch type no longer supported. Using type 1."),
            _ => {}
        }
        for i in 0..4 {
            for j in 0..4 {
                self.opt_comma()?;
                patch.points[i][j] = self.parse_vector()?;
            }
        }
        let obj = Object::new(Shape::BicubicPatch(Box::new(patch)), kw.span);
        self.finish_object(obj, kw, "bicubic_patch")
    }
}

impl Parser {
    /// `julia_fractal { c [algebra] [function] [max_iteration n] [precision p] [slice …] … }`.
    pub(super) fn parse_julia_fractal(&mut self, kw: Tok) -> PResult<Object> {
        use rovray_scene::{JuliaAlgebra, JuliaFractal, JuliaFunction};
        self.expect_open("julia_fractal")?;
        if let Some(o) = self.object_ident_start()? {
            return self.finish_object(o, kw, "julia_fractal");
        }
        let n = self.parse_full()?;
        let c = match n.n {
            1 => [n.v[0]; 4],
            _ => [n.v[0], n.v[1], n.v[2], n.v[3]],
        };
        let mut f = JuliaFractal {
            c,
            algebra: JuliaAlgebra::Quaternion,
            function: JuliaFunction::Sqr,
            iterations: 20,
            step: 1.0 / 20.0,
            slice: ([0.0, 0.0, 0.0, 1.0], 0.0),
        };
        loop {
            let t = self.next()?;
            match t.keyword() {
                Some(Keyword::Quaternion) => f.algebra = JuliaAlgebra::Quaternion,
                Some(Keyword::Hypercomplex) => f.algebra = JuliaAlgebra::Hypercomplex,
                Some(Keyword::Sqr) => f.function = JuliaFunction::Sqr,
                Some(Keyword::Cube) => f.function = JuliaFunction::Cube,
                Some(Keyword::Reciprocal) => f.function = JuliaFunction::Reciprocal,
                Some(
                    k @ (Keyword::Exp
                    | Keyword::Ln
                    | Keyword::Sin
                    | Keyword::Asin
                    | Keyword::Sinh
                    | Keyword::Asinh
                    | Keyword::Cos
                    | Keyword::Acos
                    | Keyword::Cosh
                    | Keyword::Acosh
                    | Keyword::Tan
                    | Keyword::Atan
                    | Keyword::Tanh
                    | Keyword::Atanh
                    | Keyword::Pwr),
                ) => {
                    return self.unsupported_value(t, &format!("julia_fractal {}", k.as_str()));
                }
                Some(Keyword::MaxIteration) => {
                    let n = self.parse_float()?.floor() as i64;
                    f.iterations = n.max(1) as usize;
                }
                Some(Keyword::Precision) => f.step = 1.0 / self.parse_float()?.max(1.0),
                Some(Keyword::Slice) => {
                    let s = self.parse_full()?;
                    let s = [s.v[0], s.v[1], s.v[2], s.v[3]];
                    self.opt_comma()?;
                    let d = self.parse_float()?;
                    let p: f64 = s.iter().map(|x| x * x).sum();
                    if p.abs() < 1e-10 {
                        return self.err(t.span, "Slice vector is zero.");
                    }
                    if s[3].abs() < 1e-10 {
                        return self.err(t.span, "Slice t component is zero.");
                    }
                    let k = 1.0 / p.sqrt();
                    f.slice = (s.map(|x| x * k), d);
                }
                _ => {
                    self.unget(t);
                    break;
                }
            }
        }
        if f.algebra == JuliaAlgebra::Quaternion && f.function == JuliaFunction::Reciprocal {
            return self.err(kw.span, "Illegal function: quaternion only supports sqr and cube");
        }
        let obj = Object::new(Shape::JuliaFractal(Box::new(f)), kw.span);
        self.finish_object(obj, kw, "julia_fractal")
    }
}
