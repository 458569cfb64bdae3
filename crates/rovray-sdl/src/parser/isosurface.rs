//! `isosurface { function { … } contained_by { … } … }`, with POV-Ray's
//! defaults and its corrections of out-of-range settings.

use super::stream::Tok;
use super::{PResult, Parser};
use crate::keywords::Keyword;
use crate::lexer::Punct;
use rovray_scene::{IsoContainer, Isosurface, Object, Shape};
use std::sync::Arc;

/// POV-Ray's limit of `max_trace` (and what `all_intersections` means).
const MAX_TRACE_LIMIT: f64 = 10.0;

impl Parser {
    /// `isosurface { … }` (keyword read).
    pub(super) fn parse_isosurface(&mut self, kw: Tok) -> PResult<Object> {
        self.expect_open("isosurface")?;
        let mut obj = match self.object_ident_start()? {
            Some(o) if matches!(o.shape, Shape::Isosurface(_)) => o,
            Some(_) => {
                let t = self.next()?;
                return self.expected("'isosurface identifier'", t);
            }
            None => {
                let t = self.next()?;
                if t.keyword() != Some(Keyword::Function) {
                    return self.expected("'function'", t);
                }
                let function = Arc::new(self.parse_function(t, false)?);
                let iso = Isosurface {
                    function,
                    container: IsoContainer::Box {
                        min: rovray_scene::glam::DVec3::splat(-1.0),
                        max: rovray_scene::glam::DVec3::splat(1.0),
                    },
                    threshold: 0.0,
                    accuracy: 0.001,
                    max_gradient: 1.1,
                    max_trace: 1,
                    closed: true,
                    evaluate: None,
                };
                Object::new(Shape::Isosurface(Box::new(iso)), kw.span)
            }
        };
        let Shape::Isosurface(iso) = &mut obj.shape else {
            unreachable!("checked above")
        };
        let mut max_trace = iso.max_trace as f64;
        loop {
            let t = self.next()?;
            match t.keyword() {
                Some(Keyword::ContainedBy) => {
                    if let Some(c) = self.parse_contained_by()? {
                        iso.container = c;
                    }
                }
                Some(Keyword::Threshold) => iso.threshold = self.parse_float()?,
                Some(Keyword::Accuracy) => iso.accuracy = self.parse_float()?,
                Some(Keyword::MaxGradient) => iso.max_gradient = self.parse_float()?,
                // POV-Ray stores max_trace in a short.
                Some(Keyword::MaxTrace) => max_trace = (self.parse_float()? as i16) as f64,
                Some(Keyword::AllIntersections) => max_trace = MAX_TRACE_LIMIT,
                Some(Keyword::Evaluate) => {
                    let p0 = self.parse_float()?;
                    self.opt_comma()?;
                    let p1 = self.parse_float()?;
                    self.opt_comma()?;
                    let p2 = self.parse_float()?;
                    iso.evaluate = Some([p0, p1, p2]);
                }
                Some(Keyword::Open) => iso.closed = false,
                _ => {
                    self.unget(t);
                    break;
                }
            }
        }
        if iso.accuracy <= 0.0 {
            self.warn(kw.span, "Isosurface 'accuracy' is not positive. Using 0.001 (default).");
            iso.accuracy = 0.001;
        }
        if iso.max_gradient <= 0.0 {
            self.warn(
                kw.span,
                "Isosurface 'max_gradient' is not positive. Using 1.1 (default).",
            );
            iso.max_gradient = 1.1;
        }
        if max_trace > MAX_TRACE_LIMIT {
            self.warn(kw.span, "Isosurface 'max_trace' exceeds maximum of 10. Using maximum.");
            max_trace = MAX_TRACE_LIMIT;
        }
        if max_trace < 1.0 {
            self.warn(kw.span, "Isosurface 'max_trace' is not positive. Using 1 (default).");
            max_trace = 1.0;
        }
        iso.max_trace = max_trace as u32;
        self.finish_object(obj, kw, "isosurface")
    }

    /// The body of `contained_by { box { … } | sphere { … } }` (keyword
    /// read); None for an empty block, which keeps the default.
    pub(super) fn parse_contained_by(&mut self) -> PResult<Option<IsoContainer>> {
        self.expect_open("contained_by")?;
        let s = self.next()?;
        let container = match s.keyword() {
            Some(Keyword::Box) => {
                self.expect_open("box")?;
                let a = self.parse_vector()?;
                self.opt_comma()?;
                let b = self.parse_vector()?;
                self.expect_close("box")?;
                IsoContainer::Box {
                    min: a.min(b),
                    max: a.max(b),
                }
            }
            Some(Keyword::Sphere) => {
                self.expect_open("sphere")?;
                let centre = self.parse_vector()?;
                self.opt_comma()?;
                let radius = self.parse_float()?;
                self.expect_close("sphere")?;
                IsoContainer::Sphere { centre, radius }
            }
            _ if s.is(Punct::RBrace) => return Ok(None),
            _ => return self.no_matching("contained_by", s),
        };
        self.expect_close("contained_by")?;
        Ok(Some(container))
    }

    /// Requires the `}` that ends `block`.
    pub(super) fn expect_close(&mut self, block: &str) -> PResult<()> {
        let t = self.next()?;
        if t.is(Punct::RBrace) {
            Ok(())
        } else {
            self.no_matching(block, t)
        }
    }
}
