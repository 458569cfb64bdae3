//! `parametric { function { x(u,v) } function { y(u,v) } function { z(u,v) }
//! <u1, v1>, <u2, v2> … }` with POV-Ray's defaults.

use super::stream::Tok;
use super::{PResult, Parser};
use crate::keywords::Keyword;
use rovray_scene::glam::DVec3;
use rovray_scene::{IsoContainer, Object, Parametric, Shape};
use std::sync::Arc;

impl Parser {
    /// `parametric { … }` (keyword read).
    pub(super) fn parse_parametric(&mut self, kw: Tok) -> PResult<Object> {
        self.expect_open("parametric")?;
        if let Some(o) = self.object_ident_start()? {
            return self.finish_object(o, kw, "parametric");
        }
        let mut functions = Vec::with_capacity(3);
        for _ in 0..3 {
            let t = self.next()?;
            if t.keyword() != Some(Keyword::Function) {
                return self.expected("'function'", t);
            }
            functions.push(Arc::new(self.parse_function(t, false)?));
            self.opt_comma()?;
        }
        let low = self.parse_vector()?;
        self.opt_comma()?;
        let high = self.parse_vector()?;
        let mut par = Parametric {
            functions: [functions[0].clone(), functions[1].clone(), functions[2].clone()],
            uv_min: [low.x, low.y],
            uv_max: [high.x, high.y],
            container: IsoContainer::Box {
                min: DVec3::splat(-1.0),
                max: DVec3::splat(1.0),
            },
            accuracy: 0.001,
            max_gradient: 1.0,
            precompute: None,
        };
        loop {
            let t = self.next()?;
            match t.keyword() {
                Some(Keyword::ContainedBy) => {
                    if let Some(c) = self.parse_contained_by()? {
                        par.container = c;
                    }
                }
                Some(Keyword::MaxGradient) => par.max_gradient = self.parse_float()?,
                Some(Keyword::Accuracy) => par.accuracy = self.parse_float()?,
                Some(Keyword::Precompute) => {
                    let depth = self.parse_float()?;
                    if !(1.0..=20.0).contains(&depth) {
                        return self.err(t.span, "Precompute: invalid depth");
                    }
                    let mut flags = [false; 3];
                    loop {
                        self.opt_comma()?;
                        let v = self.next()?;
                        match v.keyword() {
                            Some(Keyword::X) => flags[0] = true,
                            Some(Keyword::Y) => flags[1] = true,
                            Some(Keyword::Z) => flags[2] = true,
                            _ => {
                                self.unget(v);
                                break;
                            }
                        }
                    }
                    par.precompute = Some((depth as u32, flags));
                }
                _ => {
                    self.unget(t);
                    break;
                }
            }
        }
        self.finish_object(Object::new(Shape::Parametric(Box::new(par)), kw.span), kw, "parametric")
    }
}
