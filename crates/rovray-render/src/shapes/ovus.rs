//! The ovus: a bottom sphere at the origin, a top sphere centred on its
//! zenith, joined by the part of a spindle torus ("lemon") tangent to both.
//! The torus's tube radius is twice the larger sphere's; its tube circle is
//! centred at horizontal distance −`horizontal` and height `vertical`, and
//! only its part between `bottom_vertical` and `top_vertical` belongs to the
//! ovus. Hits are found as POV-Ray finds them: both spheres, then the torus
//! quartic with the same tolerances.

use super::{local_unit_ray, world_normal, PrimHit, EPSILON, MAX_DISTANCE};
use crate::polysolv::solve_polynomial;
use crate::ray::Ray;
use glam::DVec3;
use rovray_scene::Transform;

const ROOT_TOLERANCE: f64 = 1e-4;

/// Hit kinds, for the normal.
const BOTTOM: u32 = 0;
const TOP: u32 = 1;
const CONNECTION: u32 = 2;

/// An ovus with its derived connection.
#[derive(Clone, Debug)]
pub struct Ovus {
    bottom: f64,
    top: f64,
    connecting: f64,
    horizontal: f64,
    vertical: f64,
    bottom_vertical: f64,
    top_vertical: f64,
    sturm: bool,
}

impl Ovus {
    /// The ovus of these radii (`top < 2 · bottom`; larger tops are spheres,
    /// which the parser substitutes).
    pub fn new(bottom: f64, top: f64, sturm: bool) -> Self {
        let (b, t) = (bottom, top);
        // Tangency of the tube circle to both spheres' circles fixes its centre.
        let (connecting, vertical, horizontal, bottom_vertical, top_vertical) = if b > t {
            let c = 2.0 * b;
            let v = 2.0 * t - b - t * t / (2.0 * b);
            let h = (b * b - v * v).sqrt();
            (c, v, h, -v, (b - v) * t / (c - t) + b)
        } else {
            let c = 2.0 * t;
            let v = -2.0 * t + b + 1.5 * t * t / b;
            let h = (t * t - (v - b) * (v - b)).sqrt();
            (c, v, h, -v * b / (c - b), 2.0 * b - v)
        };
        Ovus {
            bottom,
            top,
            connecting,
            horizontal,
            vertical,
            bottom_vertical,
            top_vertical,
            sturm,
        }
    }

    /// The two crossings of a sphere of squared radius `r2` centred at `c`
    /// (POV-Ray's sphere test: the origin inside, or the centre ahead).
    fn sphere(p: DVec3, d: DVec3, c: DVec3, r2: f64) -> Option<(f64, f64)> {
        let oc = c - p;
        let oc2 = oc.dot(oc);
        let closest = oc.dot(d);
        if oc2 >= r2 && closest <= EPSILON {
            return None;
        }
        let half2 = r2 - oc2 + closest * closest;
        (half2 > EPSILON).then(|| {
            let half = half2.sqrt();
            (closest - half, closest + half)
        })
    }

    /// Pushes the hits of a world ray.
    pub fn intersect(&self, ray: &Ray, transform: Option<&Transform>, out: &mut Vec<PrimHit>) {
        let (p, d, len) = local_unit_ray(ray, transform);
        let at = |t: f64| p + d * t;
        let mut push = |t: f64, kind: u32| {
            if t > EPSILON && t / len < MAX_DISTANCE {
                out.push(PrimHit {
                    t: t / len,
                    kind,
                    param: 0.0,
                });
            }
        };
        // Sphere crossings below (above) the connection belong to the ovus;
        // two of them on one sphere leave nothing for the rest.
        let mut outside_parts = 0;
        if let Some((t1, t2)) = Self::sphere(p, d, DVec3::ZERO, self.bottom * self.bottom) {
            for t in [t1, t2] {
                if at(t).y < self.bottom_vertical {
                    outside_parts += 1;
                    push(t, BOTTOM);
                }
            }
        }
        if outside_parts > 1 {
            return;
        }
        let top_centre = DVec3::new(0.0, self.bottom, 0.0);
        if let Some((t3, t4)) = Self::sphere(p, d, top_centre, self.top * self.top) {
            for t in [t3, t4] {
                if at(t).y > self.top_vertical {
                    outside_parts += 1;
                    push(t, TOP);
                }
            }
        }
        if outside_parts > 1 {
            return;
        }
        // The connection: the spindle torus's quartic, keeping the lemon.
        let q = p - DVec3::new(0.0, self.vertical, 0.0);
        let s2 = self.connecting * self.connecting;
        let c = super::torus::quartic(q, d, self.horizontal * self.horizontal, s2);
        let roots = solve_polynomial(4, &c, self.sturm, ROOT_TOLERANCE);
        let mut kept = 0;
        for &root in roots.iter().rev() {
            let h = at(root);
            if h.y > self.bottom_vertical && h.y < self.top_vertical {
                let rho = (h.x * h.x + h.z * h.z).sqrt();
                let oc2 = (rho + self.horizontal).powi(2) + (h.y - self.vertical).powi(2);
                if (oc2 - s2).abs() < ROOT_TOLERANCE && kept < 2 {
                    kept += 1;
                    push(root, CONNECTION);
                }
            }
        }
    }

    /// Outward normal at world point `p` of a hit of `kind`.
    pub fn normal(&self, p: DVec3, kind: u32, transform: Option<&Transform>) -> DVec3 {
        let q = transform.map_or(p, |t| t.inverse_point(p));
        let n = match kind {
            BOTTOM => q / self.bottom,
            TOP => (q - DVec3::new(0.0, self.bottom, 0.0)) / self.top,
            _ => {
                let mut n = q - DVec3::new(0.0, self.vertical, 0.0);
                let rho = (n.x * n.x + n.z * n.z).sqrt();
                n.x += n.x * self.horizontal / rho;
                n.z += n.z * self.horizontal / rho;
                n.normalize()
            }
        };
        world_normal(n, transform)
    }

    /// uv coordinates at world hit `p` (POV-Ray's): those of a sphere
    /// centred half the top radius above the origin.
    pub fn uv(&self, p: DVec3, transform: Option<&Transform>) -> [f64; 2] {
        let q = transform.map_or(p, |t| t.inverse_point(p));
        let c = DVec3::new(q.x, q.y - self.top / 2.0, q.z);
        let len = c.length();
        if len == 0.0 {
            return [0.0, 0.0];
        }
        let c = c / len;
        [
            super::basic::longitude(c.x, c.z),
            0.5 + c.y.asin() / std::f64::consts::PI,
        ]
    }

    /// Inside test in local space.
    pub fn inside_local(&self, q: DVec3) -> bool {
        if q.length_squared() < self.bottom * self.bottom {
            return true;
        }
        if (q - DVec3::new(0.0, self.bottom, 0.0)).length_squared() < self.top * self.top {
            return true;
        }
        if q.y > self.bottom_vertical && q.y < self.top_vertical {
            let rho = (q.x * q.x + q.z * q.z).sqrt();
            let oc2 = (rho + self.horizontal).powi(2) + (q.y - self.vertical).powi(2);
            return oc2 < self.connecting * self.connecting;
        }
        false
    }

    /// Local bounding box (POV-Ray's: the widest of the spheres and the
    /// connection, from the bottom sphere's foot to the top sphere's crown).
    pub fn local_bounds(&self) -> (DVec3, DVec3) {
        let widest = (self.connecting - self.horizontal).max(self.bottom).max(self.top);
        (
            DVec3::new(-widest, -self.bottom, -widest),
            DVec3::new(widest, self.bottom + self.top, widest),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_connection_is_tangent_to_both_spheres() {
        for (b, t) in [(1.0, 0.5), (1.0, 1.0), (1.0, 1.6), (2.0, 0.3)] {
            let o = Ovus::new(b, t, false);
            // Tube circle centre to each sphere centre: difference of radii.
            let centre = glam::DVec2::new(-o.horizontal, o.vertical);
            assert!((centre.length() - (o.connecting - b)).abs() < 1e-12);
            let top = glam::DVec2::new(0.0, b);
            assert!(((centre - top).length() - (o.connecting - t)).abs() < 1e-12);
            assert!(o.bottom_vertical < o.top_vertical);
        }
    }

    #[test]
    fn a_ray_up_the_axis_meets_the_bottom_and_the_top_of_the_egg() {
        let o = Ovus::new(1.0, 0.6, false);
        let mut hits = Vec::new();
        o.intersect(&Ray::new(DVec3::new(0.0, -5.0, 0.0), DVec3::Y), None, &mut hits);
        let ts: Vec<f64> = hits.iter().map(|h| h.t).collect();
        assert_eq!(ts.len(), 2, "{ts:?}");
        assert!((ts[0] - 4.0).abs() < 1e-9 && (ts[1] - 6.6).abs() < 1e-9, "{ts:?}");
    }

    #[test]
    fn a_horizontal_ray_through_the_waist_meets_the_connection() {
        let o = Ovus::new(1.0, 0.6, false);
        let y = 0.5 * (o.bottom_vertical + o.top_vertical);
        let mut hits = Vec::new();
        o.intersect(&Ray::new(DVec3::new(-5.0, y, 0.0), DVec3::X), None, &mut hits);
        assert_eq!(hits.len(), 2);
        assert!(hits.iter().all(|h| h.kind == CONNECTION));
        let p = DVec3::new(-5.0 + hits[0].t, y, 0.0);
        assert!(!o.inside_local(p - DVec3::X * 1e-6) && o.inside_local(p + DVec3::X * 1e-6));
    }
}
