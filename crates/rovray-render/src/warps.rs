//! The warps that move pattern points beyond transformations and
//! turbulence: `repeat` (with offset and flip), `black_hole`, and the
//! mapping warps (cylindrical, spherical, toroidal, planar) with their
//! orientation and `dist_exp`, computed as POV-Ray 3.7 computes them.

use crate::noise::{hash3d, random_table};
use glam::DVec3;
use rovray_scene::{BlackHole, MappingWarp};
use std::f64::consts::{PI, TAU};

/// Below this a repeat size does not tile.
const EPSILON: f64 = 1e-10;

/// `repeat`: the point folded into the first tile along `axis`.
pub fn repeat(p: DVec3, axis: usize, width: f32, offset: DVec3, flip: DVec3) -> DVec3 {
    // The tile number and the product are single precision in POV-Ray.
    let block = (p[axis] / width as f64).floor() as f32;
    let mut r = p;
    r[axis] = p[axis] - (block * width) as f64;
    if (block as i32) & 1 != 0 {
        r *= flip;
        if flip[axis] < 0.0 {
            r[axis] += width as f64;
        }
    }
    r + offset * block as f64
}

/// `black_hole`: points within the radius pushed away from (or, with
/// `inverse`, pulled towards) the centre of their tile.
pub fn black_hole(p: DVec3, b: &BlackHole) -> DVec3 {
    let mut c = b.centre;
    if let Some(r) = b.repeat {
        let block = DVec3::from_array([0, 1, 2].map(|i| if r[i] >= EPSILON { (p[i] / r[i]).floor() } else { 0.0 }));
        if let Some(u) = b.uncertainty {
            let seed = hash3d(block.x as i64, block.y as i64, block.z as i64);
            let rands = random_table();
            let at = |k: usize| rands[(seed + k) % rands.len()];
            c += DVec3::new(at(0) * u.x, at(1) * u.y, at(2) * u.z);
        }
        c += r * block;
    }
    let d = p - c;
    let len = d.length();
    if len >= b.radius || b.kind != 0 {
        return p;
    }
    let l = (b.radius - len) / b.radius;
    let s = (l.powf(b.falloff) * b.strength).min(1.0);
    p + d * if b.inverse { -s } else { s }
}

/// The angle of (x, z) around the y axis in [0, 2π), 0 along +x.
fn theta(x: f64, z: f64, len: f64) -> f64 {
    if z == 0.0 {
        if x > 0.0 {
            0.0
        } else {
            PI
        }
    } else {
        let t = (x / len).clamp(-1.0, 1.0).acos();
        if z < 0.0 {
            TAU - t
        } else {
            t
        }
    }
}

/// `dist` raised to `dist_exp` (0: no scaling).
fn dist_scale(dist: f64, dist_exp: f64) -> f64 {
    if dist_exp == 0.0 {
        1.0
    } else if dist_exp == 1.0 {
        dist
    } else {
        dist.powf(dist_exp)
    }
}

/// A mapping warp: the point in the surface's coordinates, then turned by
/// `orientation` with POV-Ray's component mix.
pub fn mapping(p: DVec3, kind: MappingWarp, orientation: DVec3, dist_exp: f64) -> DVec3 {
    let r = match kind {
        MappingWarp::Cylindrical => {
            let len = (p.x * p.x + p.z * p.z).sqrt();
            if len == 0.0 {
                return p;
            }
            let u = theta(p.x, p.z, len) / TAU * dist_scale(len, dist_exp);
            DVec3::new(u, p.y, len)
        }
        MappingWarp::Spherical => {
            let dist = p.length();
            if dist == 0.0 {
                return p;
            }
            let q = p / dist;
            let mut v = 0.5 + q.y.clamp(-1.0, 1.0).asin() / PI;
            let len = (q.x * q.x + q.z * q.z).sqrt();
            let mut u = if len == 0.0 { 0.0 } else { theta(q.x, q.z, len) / TAU };
            let k = dist_scale(dist, dist_exp);
            u *= k;
            v *= k;
            DVec3::new(u, v, dist)
        }
        MappingWarp::Toroidal(major) => {
            let len = (p.x * p.x + p.z * p.z).sqrt();
            if len == 0.0 {
                return p;
            }
            let th = theta(p.x, p.z, len);
            let x = len - major;
            let len2 = (x * x + p.y * p.y).sqrt();
            let mut phi = (-x / len2).clamp(-1.0, 1.0).acos();
            if p.y > 0.0 {
                phi = TAU - phi;
            }
            let k = dist_scale(len2, dist_exp);
            DVec3::new(th / TAU * k, phi / TAU * k, len2)
        }
        MappingWarp::Planar(offset) => DVec3::new(p.x, p.y, offset),
    };
    if orientation == DVec3::Z {
        return r;
    }
    let o = orientation;
    DVec3::new(
        o.x * r.z + o.y * r.x + o.z * r.x,
        o.x * r.y - o.y * r.z + o.z * r.y,
        -o.x * r.x + o.y * r.y + o.z * r.z,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn repeat_folds_and_flips_tiles() {
        let x = |p: DVec3| (p.x * 1e6).round() / 1e6;
        assert_eq!(
            x(repeat(DVec3::new(0.6, 0.0, 0.0), 0, 0.5, DVec3::ZERO, DVec3::ONE)),
            0.1
        );
        let flipped = repeat(
            DVec3::new(0.6, 0.0, 0.0),
            0,
            0.5,
            DVec3::ZERO,
            DVec3::new(-1.0, 1.0, 1.0),
        );
        assert_eq!(x(flipped), 0.4);
        let shifted = repeat(DVec3::new(0.6, 0.0, 0.0), 0, 0.5, DVec3::Y, DVec3::ONE);
        assert!((shifted.y - 1.0).abs() < 1e-12);
    }

    #[test]
    fn black_holes_push_points_out() {
        let mut b = BlackHole {
            centre: DVec3::ZERO,
            radius: 1.0,
            strength: 1.0,
            falloff: 2.0,
            inverse: false,
            kind: 0,
            repeat: None,
            uncertainty: None,
        };
        assert!((black_hole(DVec3::new(0.5, 0.0, 0.0), &b).x - 0.625).abs() < 1e-12);
        b.inverse = true;
        assert!((black_hole(DVec3::new(0.5, 0.0, 0.0), &b).x - 0.375).abs() < 1e-12);
    }

    #[test]
    fn planar_and_cylindrical_mappings() {
        let p = mapping(DVec3::new(0.3, 0.4, 0.7), MappingWarp::Planar(0.25), DVec3::X, 0.0);
        assert!((p.x - 0.25).abs() < 1e-12, "{p}");
        let c = mapping(DVec3::new(0.5, 0.1, 0.2), MappingWarp::Cylindrical, DVec3::Z, 0.0);
        assert!((c.z - 0.5385165).abs() < 1e-6 && (c.x - 0.0605595).abs() < 1e-6, "{c}");
    }
}
