//! Sphere sweeps as POV-Ray intersects them (after Van Wijk): every
//! segment's swept surface is the envelope of a sphere whose centre and
//! radius are polynomials in u ∈ [0, 1] (linear or cubic); a ray meets it
//! where a polynomial in u (degree 2 or 10) has roots, each root giving a
//! touching sphere to intersect. The spheres at the segment ends and the
//! planar caps where the envelope starts and stops are tested too, and of
//! all those hits, sorted, only the ones where the ray enters or leaves the
//! union of parts are kept.

use super::{local_unit_ray, world_normal, PrimHit, EPSILON, MAX_DISTANCE};
use crate::polysolv::{solve_polynomial, Roots};
use crate::ray::Ray;
use glam::DVec3;
use rovray_scene::{SweepSpline, Transform};

const ZERO_TOLERANCE: f64 = 1e-4;

/// Which part a hit is on, for the normal: `kind = part + 8 · index`.
const END_SPHERE: u32 = 0;
const CAP_START: u32 = 1;
const CAP_END: u32 = 2;
const SIDE: u32 = 3;
const TOUCHING_SPHERE: u32 = 4;

const CATMULL_ROM: [[f64; 4]; 4] = [
    [0.0, 1.0, 0.0, 0.0],
    [-0.5, 0.0, 0.5, 0.0],
    [1.0, -2.5, 2.0, -0.5],
    [-0.5, 1.5, -1.5, 0.5],
];

const B_SPLINE: [[f64; 4]; 4] = [
    [1.0 / 6.0, 4.0 / 6.0, 1.0 / 6.0, 0.0],
    [-0.5, 0.0, 0.5, 0.0],
    [0.5, -1.0, 0.5, 0.0],
    [-1.0 / 6.0, 0.5, -0.5, 1.0 / 6.0],
];

/// One segment: centre and radius as polynomials in u (coefficients of
/// u⁰, u¹, …), and the spheres and derivatives at both ends.
#[derive(Clone, Debug)]
struct Segment {
    centre: Vec<DVec3>,
    radius: Vec<f64>,
    end_centre: [DVec3; 2],
    end_radius: [f64; 2],
    centre_deriv: [DVec3; 2],
    radius_deriv: [f64; 2],
}

impl Segment {
    fn centre_at(&self, u: f64) -> DVec3 {
        self.centre.iter().rev().fold(DVec3::ZERO, |acc, c| acc * u + *c)
    }

    fn radius_at(&self, u: f64) -> f64 {
        self.radius.iter().rev().fold(0.0, |acc, c| acc * u + c)
    }
}

/// A hit in the sweep's own space, before the valid ones are chosen.
#[derive(Clone, Copy, Debug)]
struct LocalHit {
    t: f64,
    normal: DVec3,
    kind: u32,
    param: f64,
}

/// A sphere sweep, prepared.
#[derive(Clone, Debug)]
pub struct SphereSweep {
    cubic: bool,
    segments: Vec<Segment>,
    spheres: Vec<(DVec3, f64)>,
    tolerance: f64,
    bounds: (DVec3, DVec3),
}

/// The two crossings of a sphere with their normals (POV-Ray's test: the
/// origin inside, or the centre ahead).
fn sphere_hits(p: DVec3, d: DVec3, c: DVec3, r: f64) -> Option<[(f64, DVec3); 2]> {
    let oc = c - p;
    let oc2 = oc.length_squared();
    let closest = oc.dot(d);
    if oc2 >= r * r && closest < EPSILON {
        return None;
    }
    let half2 = r * r - oc2 + closest * closest;
    (half2 > EPSILON).then(|| {
        let half = half2.sqrt();
        let t = [closest - half, closest + half];
        t.map(|t| (t, (p + d * t - c) / r))
    })
}

/// POV-Ray's quick exclusion of roots in (0, 1) before the full solver: the
/// polynomial in Bernstein form with coefficients of one sign has none.
fn roots_01(coef: &[f64]) -> Roots {
    const LCM6: [f64; 7] = [60.0, 10.0, 4.0, 3.0, 4.0, 10.0, 60.0];
    const LCM10: [f64; 11] = [2520.0, 252.0, 56.0, 21.0, 12.0, 10.0, 12.0, 21.0, 56.0, 252.0, 2520.0];
    let degree = coef.len() - 1;
    let lcm: &[f64] = if degree == 6 { &LCM6 } else { &LCM10 };
    let mut d = [0.0; 11];
    for ((d, c), l) in d.iter_mut().zip(coef).zip(lcm) {
        *d = c * l;
    }
    let (mut non_negative, mut non_positive) = (true, true);
    for i in 0..=degree {
        non_negative = non_negative && d[degree - i] >= 0.0;
        non_positive = non_positive && d[degree - i] <= 0.0;
        if !(non_negative || non_positive) {
            return solve_polynomial(degree, coef, true, 1e-10);
        }
        for j in 0..degree - i {
            d[j] += d[j + 1];
        }
    }
    Roots::new()
}

impl SphereSweep {
    /// Segments, end spheres and bounds from the modelling spheres.
    pub fn new(spline: SweepSpline, modelling: &[(DVec3, f64)], tolerance: f64) -> Self {
        let cubic = spline != SweepSpline::Linear;
        let mut segments: Vec<Segment> = if cubic {
            let m = if spline == SweepSpline::CatmullRom {
                &CATMULL_ROM
            } else {
                &B_SPLINE
            };
            modelling
                .windows(4)
                .map(|w| {
                    let centre = (0..4)
                        .map(|k| (1..4).fold(w[0].0 * m[k][0], |acc, s| acc + w[s].0 * m[k][s]))
                        .collect();
                    let radius = (0..4)
                        .map(|k| (1..4).fold(w[0].1 * m[k][0], |acc, s| acc + m[k][s] * w[s].1))
                        .collect();
                    (centre, radius)
                })
                .map(|(centre, radius)| Segment::ends(centre, radius))
                .collect()
        } else {
            modelling
                .windows(2)
                .map(|w| Segment::ends(vec![w[0].0, w[1].0 - w[0].0], vec![w[0].1, w[1].1 - w[0].1]))
                .collect()
        };
        segments.shrink_to_fit();
        let mut spheres: Vec<(DVec3, f64)> = segments.iter().map(|s| (s.centre[0], s.radius[0])).collect();
        if let Some(last) = segments.last() {
            spheres.push((last.end_centre[1], last.end_radius[1]));
        }
        let grow = if spline == SweepSpline::CatmullRom { 2.0 } else { 1.0 };
        let bounds = modelling.iter().fold(
            (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
            |(lo, hi), (c, r)| (lo.min(*c - grow * r), hi.max(*c + grow * r)),
        );
        SphereSweep {
            cubic,
            segments,
            spheres,
            tolerance,
            bounds,
        }
    }

    /// Pushes the hits of a world ray.
    pub fn intersect(&self, ray: &Ray, transform: Option<&Transform>, out: &mut Vec<PrimHit>) {
        let (p, d, len) = local_unit_ray(ray, transform);
        let mut hits: Vec<LocalHit> = Vec::new();
        for (k, &(c, r)) in self.spheres.iter().enumerate() {
            if let Some(two) = sphere_hits(p, d, c, r) {
                for (t, normal) in two {
                    if t > -MAX_DISTANCE && t < MAX_DISTANCE {
                        hits.push(LocalHit {
                            t,
                            normal,
                            kind: END_SPHERE + 8 * k as u32,
                            param: 0.0,
                        });
                    }
                }
            }
        }
        for (k, seg) in self.segments.iter().enumerate() {
            self.segment_hits(seg, k as u32, p, d, &mut hits);
        }
        if hits.is_empty() {
            return;
        }
        hits.sort_by(|a, b| a.t.total_cmp(&b.t));
        // Keep the hits where the ray enters or leaves the union of parts.
        let mut inside = 1;
        let mut i = 1;
        while i + 1 < hits.len() {
            let keep = if hits[i].normal.dot(d) < 0.0 {
                inside += 1;
                inside == 1
            } else {
                inside -= 1;
                inside == 0
            };
            if keep {
                i += 1;
            } else {
                hits.remove(i);
            }
        }
        for h in hits {
            let t = h.t / len;
            if t > self.tolerance && t < MAX_DISTANCE {
                out.push(PrimHit {
                    t,
                    kind: h.kind,
                    param: h.param,
                });
            }
        }
    }

    /// The caps and the swept side of one segment.
    fn segment_hits(&self, seg: &Segment, index: u32, p: DVec3, d: DVec3, hits: &mut Vec<LocalHit>) {
        for end in 0..2 {
            let dot1 = d.dot(seg.centre_deriv[end]);
            if dot1.abs() > EPSILON {
                let dot2 = (p - seg.end_centre[end]).dot(seg.centre_deriv[end]);
                let t = -(dot2 + seg.end_radius[end] * seg.radius_deriv[end]) / dot1;
                if t > -MAX_DISTANCE && t < MAX_DISTANCE {
                    let q = p + d * t;
                    if (q - seg.end_centre[end]).length_squared() < seg.end_radius[end] * seg.end_radius[end] {
                        let n = seg.centre_deriv[end].normalize();
                        hits.push(LocalHit {
                            t,
                            normal: if end == 0 { -n } else { n },
                            kind: if end == 0 { CAP_START } else { CAP_END } + 8 * index,
                            param: 0.0,
                        });
                    }
                }
            }
        }
        let v = p - seg.centre[0];
        let (c, r) = (&seg.centre, &seg.radius);
        let touching = |u: f64, hits: &mut Vec<LocalHit>| {
            if let Some(two) = sphere_hits(p, d, seg.centre_at(u), seg.radius_at(u)) {
                for (t, normal) in two {
                    hits.push(LocalHit {
                        t,
                        normal,
                        kind: TOUCHING_SPHERE + 8 * index,
                        param: u,
                    });
                }
            }
        };
        if !self.cubic {
            let b = -2.0 * c[1].dot(d);
            let cc = 2.0 * v.dot(d);
            let dd = c[1].length_squared() - r[1] * r[1];
            let e = -2.0 * (v.dot(c[1]) + r[0] * r[1]);
            let f = v.length_squared() - r[0] * r[0];
            let coef = [
                4.0 * (dd * dd) - (b * b) * dd,
                4.0 * dd * e - 2.0 * b * cc * dd,
                (e * e) - b * cc * e + (b * b) * f,
            ];
            for u in solve_polynomial(2, &coef, true, 1e-10) {
                if !(0.0..=1.0).contains(&u) {
                    continue;
                }
                let fp0 = 2.0 * dd * u + e;
                let fp1 = b;
                if fp1.abs() > ZERO_TOLERANCE {
                    let t = -fp0 / fp1;
                    if t > -MAX_DISTANCE && t < MAX_DISTANCE {
                        let q = p + d * t;
                        hits.push(LocalHit {
                            t,
                            normal: (q - (c[0] + c[1] * u)).normalize(),
                            kind: SIDE + 8 * index,
                            param: u,
                        });
                    }
                } else {
                    touching(u, hits);
                }
            }
            return;
        }
        let b = -2.0 * c[3].dot(d);
        let cc = -2.0 * c[2].dot(d);
        let dd = -2.0 * c[1].dot(d);
        let e = 2.0 * v.dot(d);
        let f = c[3].length_squared() - r[3] * r[3];
        let g = 2.0 * (c[3].dot(c[2]) - r[3] * r[2]);
        let h = 2.0 * c[3].dot(c[1]) + c[2].length_squared() - 2.0 * r[3] * r[1] - r[2] * r[2];
        let i = -2.0 * (c[3].dot(v) - c[2].dot(c[1]) + r[3] * r[0] + r[2] * r[1]);
        let j = -2.0 * (c[2].dot(v) + r[2] * r[0]) + c[1].length_squared() - r[1] * r[1];
        let k = -2.0 * (c[1].dot(v) + r[1] * r[0]);
        let l = v.length_squared() - r[0] * r[0];
        // Grouped as POV-Ray writes them (Sqr(x) is x·x), for the same rounding.
        let sq = |x: f64| x * x;
        #[rustfmt::skip]
        let coef = [
            36.0 * sq(f) - 9.0 * f * sq(b),
            60.0 * f * g - 6.0 * g * sq(b) - 18.0 * b * cc * f,
            48.0 * f * h + 25.0 * sq(g) - 3.0 * h * sq(b) - 13.0 * b * cc * g - 8.0 * f * sq(cc) - 18.0 * b * dd * f,
            36.0 * f * i + 40.0 * g * h - 18.0 * b * f * e - 8.0 * b * cc * h - 6.0 * g * sq(cc) - 14.0 * b * dd * g
                - 14.0 * cc * dd * f,
            24.0 * f * j + 30.0 * g * i + 16.0 * sq(h) - 15.0 * b * g * e - 12.0 * cc * f * e + 3.0 * j * sq(b)
                - 3.0 * b * cc * i - 4.0 * h * sq(cc) - 10.0 * b * dd * h - 11.0 * cc * dd * g - 5.0 * f * sq(dd),
            12.0 * f * k + 20.0 * g * j + 24.0 * h * i - 12.0 * b * h * e - 10.0 * cc * g * e - 6.0 * dd * f * e
                + 6.0 * k * sq(b) + 2.0 * b * cc * j - 2.0 * i * sq(cc) - 6.0 * b * dd * i - 8.0 * cc * dd * h
                - 4.0 * g * sq(dd),
            10.0 * g * k + 16.0 * h * j + 9.0 * sq(i) - 9.0 * b * i * e - 8.0 * cc * h * e - 5.0 * dd * g * e
                + 9.0 * l * sq(b) + 7.0 * b * cc * k - 2.0 * b * dd * j - 5.0 * cc * dd * i - 3.0 * h * sq(dd),
            8.0 * h * k + 12.0 * i * j - 6.0 * b * j * e - 6.0 * cc * i * e - 4.0 * dd * h * e + 12.0 * b * cc * l
                + 2.0 * k * sq(cc) + 2.0 * b * dd * k - 2.0 * cc * dd * j - 2.0 * i * sq(dd),
            6.0 * i * k + 4.0 * sq(j) - 3.0 * b * k * e - 4.0 * cc * j * e - 3.0 * dd * i * e + 4.0 * l * sq(cc)
                + 6.0 * b * dd * l + cc * dd * k - j * sq(dd),
            4.0 * j * k - 2.0 * cc * k * e - 2.0 * dd * j * e + 4.0 * cc * dd * l,
            sq(k) - dd * k * e + l * sq(dd),
        ];
        for u in roots_01(&coef) {
            if (0.0..=1.0).contains(&u) {
                touching(u, hits);
            }
        }
    }

    /// Outward normal at world point `p` of a hit of `kind` at parameter `u`.
    pub fn normal(&self, p: DVec3, kind: u32, u: f64, transform: Option<&Transform>) -> DVec3 {
        let q = transform.map_or(p, |t| t.inverse_point(p));
        let index = (kind / 8) as usize;
        let n = match kind % 8 {
            END_SPHERE => {
                let (c, r) = self.spheres[index];
                (q - c) / r
            }
            CAP_START => -self.segments[index].centre_deriv[0].normalize(),
            CAP_END => self.segments[index].centre_deriv[1].normalize(),
            SIDE => {
                let s = &self.segments[index];
                (q - (s.centre[0] + s.centre[1] * u)).normalize()
            }
            _ => {
                let s = &self.segments[index];
                (q - s.centre_at(u)) / s.radius_at(u)
            }
        };
        match transform {
            Some(_) => world_normal(n, transform),
            None => n,
        }
    }

    /// Inside test in local space: some segment's sphere contains the point.
    pub fn inside_local(&self, q: DVec3) -> bool {
        self.segments.iter().any(|s| {
            let v = q - s.centre[0];
            let (c, r) = (&s.centre, &s.radius);
            if !self.cubic {
                let coef = [
                    c[1].length_squared() - r[1] * r[1],
                    -2.0 * (v.dot(c[1]) + r[0] * r[1]),
                    v.length_squared() - r[0] * r[0],
                ];
                return solve_polynomial(2, &coef, true, 1e-10)
                    .iter()
                    .any(|u| (0.0..=1.0).contains(u));
            }
            let coef = [
                c[3].length_squared() - r[3] * r[3],
                2.0 * (c[3].dot(c[2]) - r[3] * r[2]),
                2.0 * c[3].dot(c[1]) + c[2].length_squared() - 2.0 * r[3] * r[1] - r[2] * r[2],
                -2.0 * (c[3].dot(v) - c[2].dot(c[1]) + r[3] * r[0] + r[2] * r[1]),
                -2.0 * (c[2].dot(v) + r[2] * r[0]) + c[1].length_squared() - r[1] * r[1],
                -2.0 * (c[1].dot(v) + r[1] * r[0]),
                v.length_squared() - r[0] * r[0],
            ];
            roots_01(&coef).iter().any(|u| (0.0..=1.0).contains(u))
        })
    }

    /// Local bounding box: the modelling spheres (twice their radii for
    /// Catmull-Rom sweeps, which may bulge past them).
    pub fn local_bounds(&self) -> (DVec3, DVec3) {
        self.bounds
    }
}

impl Segment {
    /// A segment from its polynomials, with its end spheres and derivatives.
    fn ends(centre: Vec<DVec3>, radius: Vec<f64>) -> Self {
        let end_centre = [centre[0], centre.iter().sum()];
        let end_radius = [radius[0], radius.iter().sum()];
        let centre_deriv = [
            centre[1],
            centre.iter().enumerate().skip(1).map(|(k, c)| *c * k as f64).sum(),
        ];
        let radius_deriv = [
            radius[1],
            radius.iter().enumerate().skip(1).map(|(k, r)| r * k as f64).sum(),
        ];
        Segment {
            centre,
            radius,
            end_centre,
            end_radius,
            centre_deriv,
            radius_deriv,
        }
    }
}
