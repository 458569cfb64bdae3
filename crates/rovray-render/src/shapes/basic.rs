//! Sphere (and ellipsoid), box and plane.

use super::{local_unit_ray, world_normal, PrimHit, DEPTH_TOLERANCE, EPSILON, MAX_DISTANCE};
use crate::ray::Ray;
use glam::DVec3;
use rovray_scene::Transform;

/// "Infinite" slab extent of the box test.
const BOUND_HUGE: f64 = 2e10;

/// Side indices of the box test (the hit kind).
#[derive(Clone, Copy)]
enum Side {
    MinX,
    MaxX,
    MinY,
    MaxY,
    MinZ,
    MaxZ,
}

/// The world box around a transformed local box.
pub fn transform_box(lo: DVec3, hi: DVec3, t: &Transform) -> (DVec3, DVec3) {
    let mut a = DVec3::splat(f64::INFINITY);
    let mut b = DVec3::splat(f64::NEG_INFINITY);
    for i in 0..8 {
        let c = DVec3::new(
            if i & 1 == 0 { lo.x } else { hi.x },
            if i & 2 == 0 { lo.y } else { hi.y },
            if i & 4 == 0 { lo.z } else { hi.z },
        );
        let w = t.point(c);
        a = a.min(w);
        b = b.max(w);
    }
    (a, b)
}

fn local_ray(ray: &Ray, transform: Option<&Transform>) -> (DVec3, DVec3) {
    match transform {
        Some(t) => (t.inverse_point(ray.origin), t.inverse_direction(ray.direction)),
        None => (ray.origin, ray.direction),
    }
}

/// All hits of a sphere; transformed spheres (ellipsoids) are intersected
/// with a unit-length local ray and local distances divided by its length.
pub fn sphere_hits(ray: &Ray, transform: Option<&Transform>, centre: DVec3, radius: f64, out: &mut Vec<PrimHit>) {
    let (o, d, len) = local_unit_ray(ray, transform);
    let oc = centre - o;
    let l2 = oc.length_squared();
    let tca = oc.dot(d);
    let r2 = radius * radius;
    if l2 >= r2 && tca < EPSILON {
        return;
    }
    let t2hc = r2 - l2 + tca * tca;
    if t2hc <= EPSILON {
        return;
    }
    let h = t2hc.sqrt();
    for local_t in [tca - h, tca + h] {
        let t = local_t / len;
        if t > DEPTH_TOLERANCE && t < MAX_DISTANCE {
            out.push(PrimHit { t, kind: 0, param: 0.0 });
        }
    }
}

/// The sphere's outward normal at world point `p`.
pub fn sphere_normal(p: DVec3, centre: DVec3, radius: f64, transform: Option<&Transform>) -> DVec3 {
    match transform {
        None => (p - centre) / radius,
        Some(t) => world_normal((t.inverse_point(p) - centre) / radius, Some(t)),
    }
}

/// A box side's local normal from its hit kind.
pub fn box_side_normal(kind: u32) -> DVec3 {
    match kind {
        0 => -DVec3::X,
        1 => DVec3::X,
        2 => -DVec3::Y,
        3 => DVec3::Y,
        4 => -DVec3::Z,
        _ => DVec3::Z,
    }
}

/// All hits of a plane.
pub fn plane_hits(ray: &Ray, transform: Option<&Transform>, normal: DVec3, distance: f64, out: &mut Vec<PrimHit>) {
    let (o, d) = local_ray(ray, transform);
    let nd = normal.dot(d);
    if nd.abs() < EPSILON {
        return;
    }
    let t = -(normal.dot(o) - distance) / nd;
    if (DEPTH_TOLERANCE..=MAX_DISTANCE).contains(&t) {
        out.push(PrimHit { t, kind: 0, param: 0.0 });
    }
}

/// All hits of a box: the slab method with POV-Ray's side tie-breaking.
pub fn box_hits(ray: &Ray, transform: Option<&Transform>, c1: DVec3, c2: DVec3, out: &mut Vec<PrimHit>) {
    let (p, d) = local_ray(ray, transform);
    let Some((tmin, smin, tmax, smax)) = box_slabs(p, d, c1, c2) else {
        return;
    };
    if tmin > DEPTH_TOLERANCE {
        out.push(PrimHit {
            t: tmin,
            kind: smin,
            param: 0.0,
        });
    }
    out.push(PrimHit {
        t: tmax,
        kind: smax,
        param: 0.0,
    });
}

/// POV-Ray's box test of the ray `p + t·d` (t ≥ 0): the entry and exit
/// distances and the sides (box hit kinds) there; the entry is 0 when
/// `p` is inside. None when the ray misses or the box lies behind it.
pub fn box_slabs(p: DVec3, d: DVec3, c1: DVec3, c2: DVec3) -> Option<(f64, u32, f64, u32)> {
    let mut tmin = 0.0f64;
    let mut tmax = BOUND_HUGE;
    let mut smin = Side::MinX;
    let mut smax = Side::MinX;
    let tol = DEPTH_TOLERANCE;
    // X slab.
    if !(-EPSILON..=EPSILON).contains(&d.x) {
        let (near, far, snear, sfar) = if d.x < 0.0 {
            (c2.x, c1.x, Side::MaxX, Side::MinX)
        } else {
            (c1.x, c2.x, Side::MinX, Side::MaxX)
        };
        let t = (far - p.x) / d.x;
        if t < tmin {
            return None;
        }
        if t <= tmax {
            smax = sfar;
            tmax = t;
        }
        let t = (near - p.x) / d.x;
        if t >= tmin {
            if t > tmax {
                return None;
            }
            smin = snear;
            tmin = t;
        }
    } else if p.x < c1.x || p.x > c2.x {
        return None;
    }
    // Y and Z slabs: nearly equal distances keep the side the ray meets more head-on.
    for axis in 1..3 {
        let (dp, pp, lo, hi) = (d[axis], p[axis], c1[axis], c2[axis]);
        let dominant = if axis == 1 { d.x.abs() } else { d.x.abs().max(d.y.abs()) };
        let (s_lo, s_hi) = if axis == 1 {
            (Side::MinY, Side::MaxY)
        } else {
            (Side::MinZ, Side::MaxZ)
        };
        if !(-EPSILON..=EPSILON).contains(&dp) {
            let (near, far, snear, sfar) = if dp < 0.0 {
                (hi, lo, s_hi, s_lo)
            } else {
                (lo, hi, s_lo, s_hi)
            };
            let t = (far - pp) / dp;
            if t < tmin {
                return None;
            }
            if t <= tmax - tol {
                smax = sfar;
                tmax = t;
            } else if t <= tmax + tol && dp.abs() > dominant {
                smax = sfar;
            }
            let t = (near - pp) / dp;
            if t >= tmin + tol {
                if t > tmax {
                    return None;
                }
                smin = snear;
                tmin = t;
            } else if t >= tmin - tol && dp.abs() > dominant {
                smin = snear;
            }
        } else if pp < lo || pp > hi {
            return None;
        }
    }
    if tmax < tol {
        return None;
    }
    Some((tmin, smin as u32, tmax, smax as u32))
}

/// A sphere's uv coordinates at world hit `p`, as POV-Ray computes them for
/// `uv_mapping`: longitude around y from +x (u) and latitude (v), both 0 to
/// 1, of the direction from the centre, taken in the space before the
/// object's transformations (`uv_transform`).
pub fn sphere_uv(p: DVec3, centre: DVec3, transform: Option<&Transform>, uv_transform: Option<&Transform>) -> [f64; 2] {
    let (q, c) = match uv_transform {
        Some(u) => (
            u.inverse_point(p),
            u.inverse_point(transform.map_or(centre, |t| t.point(centre))),
        ),
        None => (p, centre),
    };
    let v = q - c;
    let len = v.length();
    if len == 0.0 {
        return [0.0, 0.0];
    }
    let (x, y, z) = (v.x / len, v.y / len, v.z / len);
    let phi = 0.5 + y.asin() / std::f64::consts::PI;
    [longitude(x, z), phi]
}

/// The angle around y from +x towards +z of the point (x, z), as a
/// fraction of a turn (0 to 1), the way POV-Ray's sphere, lathe, sor and
/// ovus uv coordinates take it (0 near the axis).
pub fn longitude(x: f64, z: f64) -> f64 {
    let r2 = x * x + z * z;
    if r2 <= 1e-10 {
        return 0.0;
    }
    let t = if z == 0.0 {
        if x > 0.0 {
            0.0
        } else {
            std::f64::consts::PI
        }
    } else {
        let a = (x / r2.sqrt()).acos();
        if z < 0.0 {
            std::f64::consts::TAU - a
        } else {
            a
        }
    };
    t / std::f64::consts::TAU
}

/// A box's uv coordinates at world hit `p` on side `kind`: POV-Ray's cube
/// unfolding, u in quarters (-x, +z, +x, -z faces around), v in thirds
/// (-y face below, +y face above), so no face appears mirrored from
/// outside.
pub fn box_uv(p: DVec3, min: DVec3, max: DVec3, kind: u32, transform: Option<&Transform>) -> [f64; 2] {
    let q = transform.map_or(p, |t| t.inverse_point(p));
    let f = (q - min) / (max - min);
    let third = 1.0 / 3.0;
    match kind {
        0 => [f.z / 4.0, third + f.y / 3.0],
        1 => [0.75 - f.z / 4.0, third + f.y / 3.0],
        2 => [0.25 + f.x / 4.0, f.z / 3.0],
        3 => [0.25 + f.x / 4.0, 1.0 - f.z / 3.0],
        4 => [1.0 - f.x / 4.0, third + f.y / 3.0],
        _ => [0.25 + f.x / 4.0, third + f.y / 3.0],
    }
}

#[cfg(test)]
mod tests {
    use super::super::Primitive;
    use super::*;

    fn hits(p: &Primitive, ray: Ray, t: Option<&Transform>) -> Vec<f64> {
        let mut out = Vec::new();
        p.intersect(&ray, t, &mut out);
        out.iter().map(|h| h.t).collect()
    }

    #[test]
    fn sphere_roots_and_inside() {
        let s = Primitive::Sphere {
            centre: DVec3::ZERO,
            radius: 1.0,
        };
        let r = Ray::new(DVec3::new(0.0, 0.0, -5.0), DVec3::Z);
        assert_eq!(hits(&s, r, None), vec![4.0, 6.0]);
        let inside = Ray::new(DVec3::ZERO, DVec3::Z);
        assert_eq!(hits(&s, inside, None), vec![1.0]);
        assert!(s.inside(DVec3::ZERO, None));
        assert!(!s.inside(DVec3::X, None), "the surface is not inside");
    }

    #[test]
    fn transformed_sphere_distances_are_world_distances() {
        let s = Primitive::Sphere {
            centre: DVec3::ZERO,
            radius: 1.0,
        };
        let t = Transform::scaling(DVec3::new(2.0, 1.0, 1.0));
        let r = Ray::new(DVec3::new(-5.0, 0.0, 0.0), DVec3::X);
        let h = hits(&s, r, Some(&t));
        assert!((h[0] - 3.0).abs() < 1e-12 && (h[1] - 7.0).abs() < 1e-12, "{h:?}");
    }

    #[test]
    fn box_entry_and_exit() {
        let b = Primitive::Box {
            min: DVec3::splat(-1.0),
            max: DVec3::splat(1.0),
        };
        let r = Ray::new(DVec3::new(0.0, 0.0, -5.0), DVec3::Z);
        assert_eq!(hits(&b, r, None), vec![4.0, 6.0]);
        let mut out = Vec::new();
        b.intersect(&r, None, &mut out);
        assert_eq!(b.normal(r.at(4.0), out[0].kind, 0.0, None), -DVec3::Z);
        assert_eq!(b.normal(r.at(6.0), out[1].kind, 0.0, None), DVec3::Z);
        assert!(b.inside(DVec3::new(1.0, 0.0, 0.0), None), "box boundary is inside");
    }

    #[test]
    fn plane_distance_is_not_divided_by_normal_length() {
        let n = DVec3::new(0.0, 2.0, -2.0).normalize();
        let p = Primitive::Plane {
            normal: n,
            distance: 1.0,
        };
        let r = Ray::new(DVec3::ZERO, -DVec3::Z);
        let h = hits(&p, r, None);
        assert!((h[0] - 2f64.sqrt()).abs() < 1e-12);
        assert!(p.inside(DVec3::ZERO, None));
    }
}
