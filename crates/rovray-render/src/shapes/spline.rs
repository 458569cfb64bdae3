//! 2-D spline segments of lathes and prisms: `f(t) = A t³ + B t² + C t + D`
//! per component on t ∈ [0, 1], with POV-Ray's coefficient formulas and
//! the segment extents it bounds them with.

use crate::polysolv::solve_polynomial;
use rovray_scene::SplineKind;

/// One segment: coefficients for the two components.
#[derive(Clone, Copy, Debug)]
pub struct Segment {
    /// t³ coefficients.
    pub a: [f64; 2],
    /// t² coefficients.
    pub b: [f64; 2],
    /// t coefficients.
    pub c: [f64; 2],
    /// Constant terms.
    pub d: [f64; 2],
    /// Smallest values of the two components over the segment.
    pub min: [f64; 2],
    /// Largest values.
    pub max: [f64; 2],
}

impl Segment {
    /// The value of component `k` at `t`.
    #[inline]
    pub fn at(&self, k: usize, t: f64) -> f64 {
        t * (t * (t * self.a[k] + self.b[k]) + self.c[k]) + self.d[k]
    }

    /// The derivative of component `k` at `t`.
    #[inline]
    pub fn slope(&self, k: usize, t: f64) -> f64 {
        t * (3.0 * self.a[k] * t + 2.0 * self.b[k]) + self.c[k]
    }
}

/// Which form of Bezier segment: lathes run from the first point, prisms
/// from the last.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum BezierForm {
    /// t = 0 at the first control point.
    Lathe,
    /// t = 0 at the last control point.
    Prism,
}

/// The segment of `kind` starting at point index `i`.
pub fn segment(kind: SplineKind, p: &[[f64; 2]], i: usize, form: BezierForm) -> Segment {
    let mut s = Segment {
        a: [0.0; 2],
        b: [0.0; 2],
        c: [0.0; 2],
        d: [0.0; 2],
        min: [0.0; 2],
        max: [0.0; 2],
    };
    let mut ends = [[0.0f64; 4]; 2];
    for k in 0..2 {
        match kind {
            SplineKind::Linear => {
                s.c[k] = p[i + 1][k] - p[i][k];
                s.d[k] = p[i][k];
                ends[k] = [p[i][k], p[i + 1][k], p[i][k], p[i + 1][k]];
            }
            SplineKind::Quadratic => {
                s.b[k] = 0.5 * p[i][k] - 1.0 * p[i + 1][k] + 0.5 * p[i + 2][k];
                s.c[k] = -0.5 * p[i][k] + 0.5 * p[i + 2][k];
                s.d[k] = p[i + 1][k];
                ends[k] = [p[i + 1][k], p[i + 2][k], p[i + 1][k], p[i + 2][k]];
            }
            SplineKind::Cubic => {
                let (p0, p1, p2, p3) = (p[i][k], p[i + 1][k], p[i + 2][k], p[i + 3][k]);
                s.a[k] = -0.5 * p0 + 1.5 * p1 - 1.5 * p2 + 0.5 * p3;
                s.b[k] = p0 - 2.5 * p1 + 2.0 * p2 - 0.5 * p3;
                s.c[k] = -0.5 * p0 + 0.5 * p2;
                s.d[k] = p1;
                ends[k] = [p1, p2, p1, p2];
            }
            SplineKind::Bezier => {
                let (p0, p1, p2, p3) = (p[i][k], p[i + 1][k], p[i + 2][k], p[i + 3][k]);
                if form == BezierForm::Lathe {
                    s.a[k] = p3 - 3.0 * p2 + 3.0 * p1 - p0;
                    s.b[k] = 3.0 * p2 - 6.0 * p1 + 3.0 * p0;
                    s.c[k] = 3.0 * p1 - 3.0 * p0;
                    s.d[k] = p0;
                } else {
                    s.a[k] = p0 - 3.0 * p1 + 3.0 * p2 - p3;
                    s.b[k] = 3.0 * p1 - 6.0 * p2 + 3.0 * p3;
                    s.c[k] = 3.0 * p2 - 3.0 * p3;
                    s.d[k] = p3;
                }
                ends[k] = [p0, p1, p2, p3];
            }
        }
        if matches!(kind, SplineKind::Quadratic | SplineKind::Cubic) {
            let roots = solve_polynomial(2, &[3.0 * s.a[k], 2.0 * s.b[k], s.c[k]], false, 0.0);
            for (n, &t) in roots.iter().enumerate().take(2) {
                if (0.0..=1.0).contains(&t) {
                    ends[k][n] = s.at(k, t);
                }
            }
        }
        let e = ends[k];
        s.min[k] = e[0].min(e[1]).min(e[2]).min(e[3]);
        s.max[k] = e[0].max(e[1]).max(e[2]).max(e[3]);
    }
    s
}
