//! Extruded TrueType glyphs (`text` objects) as POV-Ray 3.7.0 intersects
//! them: the two caps at z = 0 and z = thickness with an even-odd 2-D inside
//! test, and the walls, one straight or quadratic edge at a time. The local
//! ray direction is not normalised, so local distances are world distances.

use super::{world_normal, PrimHit, EPSILON};
use crate::ray::Ray;
use glam::{DVec2, DVec3};
use rovray_scene::{Glyph, GlyphSegment, Transform};

/// Hits closer than this are dropped (POV-Ray's `TTF_Tolerance`).
const TTF_TOLERANCE: f64 = 1e-6;
/// The quadratic solver's "leading coefficient is zero" limit.
const COEFF_LIMIT: f64 = 1e-20;
/// Hit on the front cap, z = 0.
const FRONT: u32 = 0;
/// Hit on the back cap, z = thickness.
const BACK: u32 = 1;
/// Wall hits are `WALL + edge index`; a curve's hit keeps its parameter
/// in `PrimHit::param`, so the normal is POV-Ray's exactly.
const WALL: u32 = 2;

/// One outline edge with the coefficients the tests use.
#[derive(Clone, Debug)]
enum Edge {
    /// From `s` to `e`; `d = e − s`.
    Line { s: DVec2, e: DVec2, d: DVec2 },
    /// `B(u) = a u² + b u + s`, control point `c`, end `e`.
    Quad {
        s: DVec2,
        c: DVec2,
        e: DVec2,
        a: DVec2,
        b: DVec2,
    },
}

/// A glyph ready for intersection.
#[derive(Clone, Debug)]
pub struct GlyphShape {
    edges: Vec<Edge>,
    thickness: f64,
    min: DVec3,
    max: DVec3,
}

/// Roots of `q2 s² + q1 s + q0` in [0, 1], POV-Ray's way: a discriminant
/// below 1e-10 gives none, and the "+" root comes first.
fn solve_unit(q2: f64, q1: f64, q0: f64) -> ([f64; 2], usize) {
    let ok = |s: f64| (0.0..=1.0).contains(&s);
    let mut roots = [0.0; 2];
    if q2.abs() < COEFF_LIMIT {
        if q1.abs() < COEFF_LIMIT {
            return (roots, 0);
        }
        let s = -q0 / q1;
        if ok(s) {
            roots[0] = s;
            return (roots, 1);
        }
        return (roots, 0);
    }
    let disc = q1 * q1 - 4.0 * q2 * q0;
    if disc < EPSILON {
        return (roots, 0);
    }
    let root = disc.sqrt();
    let r1 = (-q1 + root) / (2.0 * q2);
    let r2 = (-q1 - root) / (2.0 * q2);
    let mut n = 0;
    for r in [r1, r2] {
        if ok(r) {
            roots[n] = r;
            n += 1;
        }
    }
    // r2 alone when r1 is out of range, both otherwise.
    (roots, n)
}

impl GlyphShape {
    /// The shape of an IR glyph.
    pub fn new(glyph: &Glyph) -> Self {
        let edges = glyph
            .segments
            .iter()
            .map(|seg| match *seg {
                GlyphSegment::Line { start, end } => Edge::Line {
                    s: start,
                    e: end,
                    d: end - start,
                },
                GlyphSegment::Quad { start, control, end } => Edge::Quad {
                    s: start,
                    c: control,
                    e: end,
                    a: start - 2.0 * control + end,
                    b: 2.0 * (control - start),
                },
            })
            .collect();
        GlyphShape {
            edges,
            thickness: glyph.thickness,
            min: glyph.min,
            max: glyph.max,
        }
    }

    /// Pushes the hits of a world ray. POV-Ray keeps the hit it found last
    /// among equally distant ones; the hits are appended in reverse so the
    /// first-of-equals rule of the tracer picks that one.
    pub fn intersect(&self, ray: &Ray, transform: Option<&Transform>, out: &mut Vec<PrimHit>) {
        let (p, d) = match transform {
            Some(t) => (t.inverse_point(ray.origin), t.inverse_direction(ray.direction)),
            None => (ray.origin, ray.direction),
        };
        let first = out.len();
        let h = self.thickness;
        if d.z.abs() >= EPSILON {
            let t0 = -p.z / d.z;
            if t0 > TTF_TOLERANCE && self.inside_2d(p.x + t0 * d.x, p.y + t0 * d.y) {
                out.push(PrimHit {
                    t: t0,
                    kind: FRONT,
                    param: 0.0,
                });
            }
            let t1 = t0 + h / d.z;
            if t1 > TTF_TOLERANCE && self.inside_2d(p.x + t1 * d.x, p.y + t1 * d.y) {
                out.push(PrimHit {
                    t: t1,
                    kind: BACK,
                    param: 0.0,
                });
            }
        }
        if d.x.abs() >= EPSILON || d.y.abs() >= EPSILON {
            let use_x = d.x.abs() >= EPSILON;
            let (la, lb, lc) = (d.y, -d.x, p.y * d.x - p.x * d.y);
            let mut accept = |t: f64, i: usize, param: f64| {
                let z = p.z + t * d.z;
                if (0.0..=h).contains(&z) && t > TTF_TOLERANCE {
                    out.push(PrimHit {
                        t,
                        kind: WALL + i as u32,
                        param,
                    });
                }
            };
            for (i, edge) in self.edges.iter().enumerate() {
                match edge {
                    Edge::Line { s, d: dl, .. } => {
                        let den = dl.y * d.x - dl.x * d.y;
                        if den.abs() < EPSILON {
                            continue;
                        }
                        let u = (d.x * (p.y - s.y) - d.y * (p.x - s.x)) / den;
                        if !(0.0..=1.0).contains(&u) {
                            continue;
                        }
                        let t = if use_x {
                            (s.x + u * dl.x - p.x) / d.x
                        } else {
                            (s.y + u * dl.y - p.y) / d.y
                        };
                        accept(t, i, 0.0);
                    }
                    Edge::Quad { s, a, b, .. } => {
                        let q2 = la * a.x + lb * a.y;
                        let q1 = la * b.x + lb * b.y;
                        let q0 = la * s.x + lb * s.y + lc;
                        let (roots, n) = solve_unit(q2, q1, q0);
                        for &u in &roots[..n] {
                            let t = if use_x {
                                (a.x * (u * u) + b.x * u + s.x - p.x) / d.x
                            } else {
                                (a.y * (u * u) + b.y * u + s.y - p.y) / d.y
                            };
                            accept(t, i, u);
                        }
                    }
                }
            }
        }
        out[first..].reverse();
    }

    /// The unit normal of a hit of `kind` with curve parameter `param` (not
    /// oriented: the tracer turns it toward the viewer): `(0, 0, ∓1)` on the
    /// caps, `(δy, −δx, 0)` on a straight wall, the curve's derivative turned
    /// by −90° on a curved one.
    pub fn normal(&self, kind: u32, param: f64, transform: Option<&Transform>) -> DVec3 {
        let n = match kind {
            FRONT => DVec3::new(0.0, 0.0, -1.0),
            BACK => DVec3::new(0.0, 0.0, 1.0),
            k => match &self.edges[(k - WALL) as usize] {
                Edge::Line { d, .. } => DVec3::new(d.y, -d.x, 0.0),
                Edge::Quad { a, b, .. } => DVec3::new(2.0 * a.y * param + b.y, -2.0 * a.x * param - b.x, 0.0),
            },
        };
        match transform {
            Some(_) => world_normal(n, transform),
            None => super::normalize(n),
        }
    }

    /// Inside test in local space: between the caps and inside the outline.
    pub fn inside_local(&self, p: DVec3) -> bool {
        p.z >= 0.0 && p.z <= self.thickness && self.inside_2d(p.x, p.y)
    }

    /// POV-Ray's 2-D even-odd test: crossings of the outline by the ray
    /// from (x, y) toward +x, with its half-open rules at vertices.
    fn inside_2d(&self, x: f64, y: f64) -> bool {
        let mut crossings = 0u32;
        for edge in &self.edges {
            match edge {
                Edge::Line { s, e, .. } => {
                    if s.y == e.y || (s.y < y) == (e.y < y) {
                        continue;
                    }
                    let (sr, er) = (s.x > x, e.x > x);
                    if sr && er {
                        crossings += 1;
                    } else if sr || er {
                        let m = (e.y - s.y) / (e.x - s.x);
                        let b = (e.y - y) - m * (e.x - x);
                        if b / m < EPSILON {
                            crossings += 1;
                        }
                    }
                }
                Edge::Quad { s, c, e, a, b } => {
                    if (s.y < y && c.y < y && e.y < y) || (s.y > y && c.y > y && e.y > y) {
                        continue;
                    }
                    let (roots, n) = solve_unit(a.y, b.y, s.y - y);
                    for &u in &roots[..n] {
                        if u <= EPSILON && ((y <= s.y && y < c.y) || (y >= s.y && y > c.y)) {
                            continue;
                        }
                        if u >= 1.0 - EPSILON && ((y < e.y && y < c.y) || (y > e.y && y > c.y)) {
                            continue;
                        }
                        // Horner's form here, unlike the wall test.
                        if (a.x * u + b.x) * u + s.x > x {
                            crossings += 1;
                        }
                    }
                }
            }
        }
        crossings % 2 == 1
    }

    /// Local bounding box.
    pub fn local_bounds(&self) -> (DVec3, DVec3) {
        (self.min, self.max)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(thickness: f64) -> GlyphShape {
        let p = |x: f64, y: f64| DVec2::new(x, y);
        let corners = [p(0.0, 0.0), p(1.0, 0.0), p(1.0, 1.0), p(0.0, 1.0)];
        let segments = (0..4)
            .map(|i| GlyphSegment::Line {
                start: corners[i],
                end: corners[(i + 1) % 4],
            })
            .collect();
        GlyphShape::new(&Glyph {
            segments,
            thickness,
            min: DVec3::new(0.0, 0.0, -1e-6),
            max: DVec3::new(1.0, 1.0, thickness + 1e-6),
        })
    }

    /// A rounded shape: the circle-like contour of four quadratics through
    /// (±1, 0) and (0, ±1) with controls at the corners (±1, ±1).
    fn round() -> GlyphShape {
        let p = |x: f64, y: f64| DVec2::new(x, y);
        let on = [p(1.0, 0.0), p(0.0, 1.0), p(-1.0, 0.0), p(0.0, -1.0)];
        let ctl = [p(1.0, 1.0), p(-1.0, 1.0), p(-1.0, -1.0), p(1.0, -1.0)];
        let segments = (0..4)
            .map(|i| GlyphSegment::Quad {
                start: on[i],
                control: ctl[i],
                end: on[(i + 1) % 4],
            })
            .collect();
        GlyphShape::new(&Glyph {
            segments,
            thickness: 0.5,
            min: DVec3::new(-1.0, -1.0, -1e-6),
            max: DVec3::new(1.0, 1.0, 0.5 + 1e-6),
        })
    }

    fn hits(g: &GlyphShape, o: DVec3, d: DVec3, tr: Option<&Transform>) -> Vec<PrimHit> {
        let mut out = Vec::new();
        g.intersect(&Ray::new(o, d), tr, &mut out);
        out
    }

    #[test]
    fn head_on_hits_both_caps() {
        let g = square(1.0);
        let h = hits(&g, DVec3::new(0.5, 0.5, -5.0), DVec3::Z, None);
        let mut ts: Vec<(f64, u32)> = h.iter().map(|h| (h.t, h.kind)).collect();
        ts.sort_by(|a, b| a.0.total_cmp(&b.0));
        assert_eq!(ts, vec![(5.0, FRONT), (6.0, BACK)]);
        let n = g.normal(FRONT, 0.0, None);
        assert_eq!(n, DVec3::new(0.0, 0.0, -1.0));
        // Outside the outline: nothing.
        assert!(hits(&g, DVec3::new(1.5, 0.5, -5.0), DVec3::Z, None).is_empty());
    }

    #[test]
    fn side_hits_the_walls() {
        let g = square(1.0);
        let h = hits(&g, DVec3::new(-5.0, 0.5, 0.5), DVec3::X, None);
        let mut ts: Vec<f64> = h.iter().map(|h| h.t).collect();
        ts.sort_by(f64::total_cmp);
        assert_eq!(ts, vec![5.0, 6.0]);
        for hit in &h {
            let n = g.normal(hit.kind, hit.param, None);
            assert!((n.x.abs() - 1.0).abs() < 1e-12 && n.y == 0.0 && n.z == 0.0);
        }
        // Above the thickness: the walls are missed.
        assert!(hits(&g, DVec3::new(-5.0, 0.5, 1.5), DVec3::X, None).is_empty());
    }

    #[test]
    fn a_shared_vertex_counts_for_both_edges() {
        let g = square(1.0);
        let d = DVec3::new(1.0, 1.0, 0.0).normalize();
        let h = hits(&g, DVec3::new(-1.0, -1.0, 0.5), d, None);
        // Corners (0,0) and (1,1), each on two edges.
        assert_eq!(h.len(), 4);
    }

    #[test]
    fn hits_go_through_the_transformation() {
        let g = square(1.0);
        let tr = Transform::translation(DVec3::new(10.0, 0.0, 0.0));
        let h = hits(&g, DVec3::new(10.5, 0.5, -5.0), DVec3::Z, Some(&tr));
        assert_eq!(h.len(), 2);
        let n = g.normal(h[0].kind, h[0].param, Some(&tr));
        assert!((n.z.abs() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn inside_square() {
        let g = square(1.0);
        assert!(g.inside_local(DVec3::new(0.5, 0.5, 0.5)));
        assert!(!g.inside_local(DVec3::new(0.5, 0.5, 1.5)));
        assert!(!g.inside_local(DVec3::new(0.5, 0.5, -0.1)));
        assert!(!g.inside_local(DVec3::new(1.5, 0.5, 0.5)));
        assert!(!g.inside_local(DVec3::new(-0.5, 0.5, 0.5)));
        // Half-open in y: the bottom edge is outside, the top edge inside.
        assert!(!g.inside_local(DVec3::new(0.5, 0.0, 0.5)));
        assert!(g.inside_local(DVec3::new(0.5, 1.0, 0.5)));
    }

    #[test]
    fn round_outline() {
        let g = round();
        assert!(g.inside_local(DVec3::new(0.0, 0.0, 0.25)));
        assert!(g.inside_local(DVec3::new(0.7, 0.0, 0.25)));
        assert!(!g.inside_local(DVec3::new(0.95, 0.95, 0.25)));
        // The curve from (1,0) via (1,1) to (0,1) passes (0.75, 0.75).
        assert!(g.inside_local(DVec3::new(0.74, 0.74, 0.25)));
        assert!(!g.inside_local(DVec3::new(0.76, 0.76, 0.25)));
        // Along the diagonal the wall is met at (0.75, 0.75).
        let d = DVec3::new(1.0, 1.0, 0.0).normalize();
        let h = hits(&g, DVec3::new(0.0, 0.0, 0.25), d, None);
        assert_eq!(h.len(), 1);
        assert!((h[0].t - 0.75 * 2f64.sqrt()).abs() < 1e-12);
        assert!((h[0].param - 0.5).abs() < 1e-12);
        let n = g.normal(h[0].kind, h[0].param, None);
        assert!((n - DVec3::new(1.0, 1.0, 0.0).normalize()).length() < 1e-9);
    }

    #[test]
    fn tangent_roots_are_lost() {
        assert_eq!(solve_unit(1.0, -1.0, 0.25).1, 0);
        assert_eq!(solve_unit(1.0, -1.0, 0.0).1, 2);
        assert_eq!(solve_unit(0.0, 2.0, -1.0), ([0.5, 0.0], 1));
    }
}
