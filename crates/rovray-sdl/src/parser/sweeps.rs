//! `superellipsoid`, `lathe`, `sor` and `prism`, with POV-Ray's checks
//! (point counts, closure of prism loops).

use super::stream::Tok;
use super::{PResult, Parser};
use crate::keywords::Keyword;
use rovray_scene::{Object, Shape, SplineKind};

/// Whether two 2-D points agree within POV-Ray's 1e-10.
fn same(a: [f64; 2], b: [f64; 2]) -> bool {
    (a[0] - b[0]).abs() < 1e-10 && (a[1] - b[1]).abs() < 1e-10
}

impl Parser {
    /// `superellipsoid { <e, n> }` (keyword read).
    pub(super) fn parse_superellipsoid(&mut self, kw: Tok) -> PResult<Object> {
        self.expect_open("superellipsoid")?;
        if let Some(o) = self.object_ident_start()? {
            return self.finish_object(o, kw, "superellipsoid");
        }
        let v = self.parse_vector2()?;
        let obj = Object::new(Shape::Superellipsoid { e: v[0], n: v[1] }, kw.span);
        self.finish_object(obj, kw, "superellipsoid")
    }

    /// A 2-D vector (a float is promoted to both components).
    fn parse_vector2(&mut self) -> PResult<[f64; 2]> {
        let n = self.parse_additive()?;
        Ok(if n.n == 1 { [n.v[0], n.v[0]] } else { [n.v[0], n.v[1]] })
    }

    /// Spline and sweep keywords before the numbers of a lathe or prism.
    fn spline_keywords(&mut self, spline: &mut SplineKind, conic: &mut bool) -> PResult<()> {
        use Keyword::*;
        loop {
            let t = self.next()?;
            match t.keyword() {
                Some(LinearSpline) => *spline = SplineKind::Linear,
                Some(QuadraticSpline) => *spline = SplineKind::Quadratic,
                Some(CubicSpline) => *spline = SplineKind::Cubic,
                Some(BezierSpline) => *spline = SplineKind::Bezier,
                Some(LinearSweep) => *conic = false,
                Some(ConicSweep) => *conic = true,
                _ => {
                    self.unget(t);
                    return Ok(());
                }
            }
        }
    }

    /// `n, <a,b>, …`.
    fn point_list(&mut self) -> PResult<Vec<[f64; 2]>> {
        let n = self.parse_float()? as i64;
        let mut pts = Vec::with_capacity(n.clamp(0, 1 << 16) as usize);
        for _ in 0..n.max(0) {
            self.opt_comma()?;
            pts.push(self.parse_vector2()?);
        }
        Ok(pts)
    }

    /// `lathe { [spline] n, <r, h>… }` (keyword read).
    pub(super) fn parse_lathe(&mut self, kw: Tok) -> PResult<Object> {
        self.expect_open("lathe")?;
        if let Some(o) = self.object_ident_start()? {
            return self.finish_object(o, kw, "lathe");
        }
        let mut spline = SplineKind::Linear;
        let mut conic = false;
        self.spline_keywords(&mut spline, &mut conic)?;
        let points = self.point_list()?;
        let n = points.len();
        let problem = match spline {
            SplineKind::Linear if n < 2 => Some("Lathe with linear splines must have at least two points."),
            SplineKind::Quadratic if n < 3 => Some("Lathe with quadratic splines must have at least three points."),
            SplineKind::Cubic if n < 4 => Some("Prism with cubic splines must have at least four points."),
            SplineKind::Bezier if n % 4 != 0 || n == 0 => {
                Some("Lathe with Bezier splines must have four points per segment.")
            }
            _ => None,
        };
        if let Some(m) = problem {
            return self.err(kw.span, m);
        }
        if points.iter().enumerate().any(|(i, p)| i > 0 && i < n - 1 && p[0] < 0.0) {
            return self.err(kw.span, "Incorrect point in lathe.");
        }
        let obj = Object::new(
            Shape::Lathe {
                spline,
                points,
                sturm: false,
            },
            kw.span,
        );
        self.finish_object(obj, kw, "lathe")
    }

    /// `sor { n, <r, h>… }` (keyword read).
    pub(super) fn parse_sor(&mut self, kw: Tok) -> PResult<Object> {
        self.expect_open("sor")?;
        if let Some(o) = self.object_ident_start()? {
            return self.finish_object(o, kw, "sor");
        }
        let points = self.point_list()?;
        let n = points.len();
        if n < 4 {
            return self.err(kw.span, "Surface of revolution must have at least four points.");
        }
        let bad_radius = points.iter().any(|p| p[0] < 0.0);
        let bad_height = (2..n - 1).any(|i| points[i][1] <= points[i - 1][1]);
        let bad_span = (0..n - 3).any(|i| {
            (points[i + 2][1] - points[i][1]).abs() < 1e-10 || (points[i + 3][1] - points[i + 1][1]).abs() < 1e-10
        });
        if bad_radius || bad_height || bad_span {
            return self.err(kw.span, "Incorrect point in surface of revolution.");
        }
        let obj = Object::new(
            Shape::Sor {
                points,
                open: false,
                sturm: false,
            },
            kw.span,
        );
        self.finish_object(obj, kw, "sor")
    }

    /// `prism { [spline] [sweep] h1, h2, n, <x, z>… }` (keyword read).
    pub(super) fn parse_prism(&mut self, kw: Tok) -> PResult<Object> {
        self.expect_open("prism")?;
        if let Some(o) = self.object_ident_start()? {
            return self.finish_object(o, kw, "prism");
        }
        let mut spline = SplineKind::Linear;
        let mut conic = false;
        self.spline_keywords(&mut spline, &mut conic)?;
        let mut h1 = self.parse_float()?;
        self.opt_comma()?;
        let mut h2 = self.parse_float()?;
        self.opt_comma()?;
        if h1 > h2 {
            std::mem::swap(&mut h1, &mut h2);
        }
        let mut points = self.point_list()?;
        let n = points.len();
        let problem = match spline {
            SplineKind::Linear if n < 3 => Some("Prism with linear splines must have at least three points."),
            SplineKind::Quadratic if n < 5 => Some("Prism with quadratic splines must have at least five points."),
            SplineKind::Cubic if n < 6 => Some("Prism with cubic splines must have at least six points."),
            SplineKind::Bezier if n % 4 != 0 || n == 0 => {
                Some("Prism with Bezier splines must have four points per segment.")
            }
            _ => None,
        };
        if let Some(m) = problem {
            return self.err(kw.span, m);
        }
        let closed = match spline {
            SplineKind::Bezier => {
                let mut loop_start = 0;
                let mut ok = true;
                let mut i = 4;
                while i < n {
                    if !same(points[i], points[i - 1]) {
                        if !same(points[i - 1], points[loop_start]) {
                            ok = false;
                        }
                        loop_start = i;
                    }
                    i += 4;
                }
                ok && same(points[n - 1], points[loop_start])
            }
            _ => {
                let (mut start, mut i, step) = match spline {
                    SplineKind::Linear => (points[0], 1, 1),
                    SplineKind::Quadratic => (points[1], 2, 2),
                    _ => (points[1], 2, 3),
                };
                let mut closed = false;
                while i < n {
                    closed = false;
                    if same(points[i], start) {
                        i += step;
                        if i < n {
                            start = points[i];
                        }
                        closed = true;
                    }
                    i += 1;
                }
                if !closed && spline == SplineKind::Linear {
                    self.warn(kw.span, "Linear prism not closed. Closing it.");
                    points.push(start);
                    true
                } else {
                    closed
                }
            }
        };
        if !closed {
            self.warn(kw.span, "Prism not closed. Ignoring it.");
            points.clear();
        }
        let obj = Object::new(
            Shape::Prism {
                spline,
                conic,
                h1,
                h2,
                points,
                open: false,
                sturm: false,
            },
            kw.span,
        );
        self.finish_object(obj, kw, "prism")
    }
}

impl Parser {
    /// `blob { threshold t sphere { c, r, [strength] s } cylinder { … } component s, r, c … }`.
    pub(super) fn parse_blob(&mut self, kw: Tok) -> PResult<Object> {
        use rovray_scene::{BlobComponent, BlobKind, Transform, TransformOp};
        self.expect_open("blob")?;
        if let Some(o) = self.object_ident_start()? {
            return self.finish_object(o, kw, "blob");
        }
        let mut threshold = 1.0;
        let mut components: Vec<BlobComponent> = Vec::new();
        loop {
            let t = self.next()?;
            match t.keyword() {
                Some(Keyword::Threshold) => threshold = self.parse_float()?,
                Some(Keyword::Component) => {
                    let strength = self.parse_float()?;
                    self.opt_comma()?;
                    let radius = self.parse_float()?;
                    self.opt_comma()?;
                    let centre = self.parse_vector()?;
                    components.push(BlobComponent {
                        kind: BlobKind::Sphere { centre },
                        radius,
                        strength,
                        transform: None,
                        texture: None,
                    });
                }
                Some(k @ (Keyword::Sphere | Keyword::Cylinder)) => {
                    self.expect_open(k.as_str())?;
                    let mut c = if k == Keyword::Sphere {
                        let centre = self.parse_vector()?;
                        self.opt_comma()?;
                        let radius = self.parse_float()?;
                        BlobComponent {
                            kind: BlobKind::Sphere { centre },
                            radius,
                            strength: 0.0,
                            transform: None,
                            texture: None,
                        }
                    } else {
                        let base = self.parse_vector()?;
                        self.opt_comma()?;
                        let apex = self.parse_vector()?;
                        self.opt_comma()?;
                        let radius = self.parse_float()?;
                        let axis = apex - base;
                        let length = axis.length();
                        if length < 1e-10 {
                            return self.err(t.span, "Degenerate cylindrical component in blob.");
                        }
                        let axis = axis * (1.0 / length);
                        BlobComponent {
                            kind: BlobKind::Cylinder { length },
                            radius,
                            strength: 0.0,
                            transform: Some(Transform::coordinate_frame(base, axis, 1.0, 1.0)),
                            texture: None,
                        }
                    };
                    self.opt_comma()?;
                    self.accept_kw(Keyword::Strength)?;
                    c.strength = self.parse_float()?;
                    // Element modifiers.
                    loop {
                        let m = self.next()?;
                        match m.keyword() {
                            _ if m.is(crate::lexer::Punct::RBrace) => break,
                            Some(mk) if super::transform::is_transform_keyword(mk) => {
                                let (op, tr) = self.parse_transform_statement(m)?;
                                if let Some(tex) = &mut c.texture {
                                    std::sync::Arc::make_mut(tex).transform(&tr);
                                }
                                match (&mut c.kind, &mut c.transform) {
                                    (BlobKind::Sphere { centre }, None) => match op {
                                        TransformOp::Translate(v) => *centre += v,
                                        TransformOp::Rotate(_) => *centre = tr.point(*centre),
                                        TransformOp::Scale(v) if v.x == v.y && v.x == v.z => {
                                            *centre *= v.x;
                                            c.radius *= v.x.abs();
                                        }
                                        _ => c.transform = Some(tr),
                                    },
                                    (_, Some(old)) => *old = old.then(&tr),
                                    (_, None) => c.transform = Some(tr),
                                }
                            }
                            Some(Keyword::Texture) => {
                                let old = c.texture.take();
                                c.texture = Some(self.layer_texture(m, old)?);
                            }
                            Some(mk @ (Keyword::Pigment | Keyword::Normal | Keyword::Finish)) => {
                                let old = c.texture.take();
                                c.texture = Some(self.texture_part(mk, old)?);
                            }
                            _ => return self.no_matching(k.as_str(), m),
                        }
                    }
                    components.push(c);
                }
                _ => {
                    self.unget(t);
                    break;
                }
            }
        }
        components.reverse();
        let obj = Object::new(
            Shape::Blob {
                threshold,
                components,
                sturm: false,
            },
            kw.span,
        );
        self.finish_object(obj, kw, "blob")
    }
}
