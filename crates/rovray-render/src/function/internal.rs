//! POV-Ray's 79 internal functions (`function { internal(N) }`), the implementations behind
//! `f_sphere`, `f_torus`, `f_rounded_box`, `f_ridged_mf` … of `functions.inc`.
//!
//! Each formula keeps POV-Ray 3.7.0.10's exact floating-point operation order (left-associative
//! products as written, `a·a` rather than `powi`, libm `pow` only where POV-Ray uses it) and its
//! quirks: the C integer divisions of `f_enneper`, the typos of `f_kampyle_of_eudoxus_2d` and
//! `f_piriform`, `f_odd` being `f_cushion`, and the once-per-function-object exponent table of
//! `f_ridged_mf`. `min`/`max` return their first argument when the comparison is unordered
//! (NaN), like C++ `std::min`/`std::max`, so NaN inputs give POV-Ray's values too.
//! The specification is `notes/functions.md` §3.

use glam::DVec3;
use std::f64::consts::{PI, TAU};
use std::sync::OnceLock;

/// Number of extra parameters (after x, y, z) of each internal function.
const EXTRA_PARAMS: [usize; 79] = [
    5, 5, 5, 5, 2, 2, 5, 4, 2, 1, // 0-9
    4, 1, 1, 1, 1, 6, 6, 3, 1, 4, // 10-19
    3, 6, 1, 1, 10, 7, 7, 1, 1, 6, // 20-29
    1, 3, 4, 3, 6, 1, 1, 4, 1, 6, // 30-39
    5, 1, 1, 1, 4, 1, 3, 0, 1, 1, // 40-49
    7, 5, 6, 1, 1, 1, 3, 0, 6, 6, // 50-59
    4, 1, 5, 4, 6, 1, 4, 7, 2, 0, // 60-69
    2, 3, 1, 1, 2, 6, 0, 0, 1, // 70-78
];

/// Largest exponent table kept by [`RidgedCache`]; later entries are computed on the fly.
const RIDGED_TABLE_MAX: u32 = 1 << 16;

/// Number of parameters (3 coordinates + extras) of internal function `n`, None if it does not exist.
pub fn arity(n: u32) -> Option<usize> {
    EXTRA_PARAMS.get(usize::try_from(n).ok()?).map(|e| e + 3)
}

/// f_ridged_mf's exponent table, computed at the first evaluation of a function object and then
/// reused, even when later calls pass other parameters (POV-Ray quirk, note §3.1). The function
/// object owns it, so copies of the function share it.
pub type RidgedCache = OnceLock<Vec<f64>>;

/// Evaluates internal function `n` with `args` = [x, y, z, P0, P1, …] (args.len() == arity(n)).
/// `noise(p, generator)` is POV-Ray's Noise(p) for generator 1, 2 or 3 (the caller supplies it);
/// `scene_generator` is the scene's global noise_generator (used by f_noise3d).
/// Internal 77 (the pattern trampoline) returns 0 here; the caller handles pattern functions.
pub fn call(n: u32, args: &[f64], noise: &dyn Fn(DVec3, u8) -> f64, scene_generator: u8, cache: &RidgedCache) -> f64 {
    debug_assert_eq!(Some(args.len()), arity(n), "internal({n}) argument count");
    let (x, y, z) = (args[0], args[1], args[2]);
    let p = &args[3..];
    let (x2, y2, z2) = (x * x, y * y, z * z);
    match n {
        0 => {
            let (x, y) = sor(x, y, z, p[2], p[3], p[4]);
            let (x2, y2) = (x * x, y * y);
            let x = x.abs();
            let r = -(x2 * x - x2 + y2);
            -min(p[1], max(p[0] * r, -p[1]))
        }
        1 => {
            let (x, y) = sor(x, y, z, p[2], p[3], p[4]);
            let (x2, y2) = (x * x, y * y);
            let r = -(2.0 * x2 * x2 - 3.0 * x2 * y + y2 - 2.0 * y2 * y + y2 * y2);
            min(p[1], max(p[0] * r, -p[1]))
        }
        2 => {
            let (x, y) = sor(x, y, z, p[2], p[3], p[4]);
            let (x2, y2) = (x * x, y * y);
            let r = -(x2 * x2 + x2 * y2 - 2.0 * x2 * y - x * y2 + y2);
            min(p[1], max(p[0] * r, -p[1]))
        }
        3 => {
            let (x, y) = sor(x, y, z, p[2], p[3], p[4]);
            let (x2, y2) = (x * x, y * y);
            let r = -(x2 * x2 + y2 * y2 + 2.0 * x2 * y2 + 3.0 * x2 * y - y2 * y);
            min(p[1], max(p[0] * r, -p[1]))
        }
        4 => {
            let q = p[1] * p[1];
            let s = x2 + z2 + 2.0 * p[1] * y - q;
            field(p[0], y2 * (q - (x2 + z2)) - s * s)
        }
        5 => {
            let s = x2 + y * y + z2;
            field(p[0], -(s * s - p[1] * (x2 + z2) * y))
        }
        6 => {
            let h = p[0] * 0.5;
            let mut r = ((x + h) * (x + h) + y2 + z2) * p[2] * p[2];
            if r > 1.0 {
                r = 1.0;
            }
            let mut t = ((x - h) * (x - h) + y2 + z2) * p[4] * p[4];
            if t > 1.0 {
                t = 1.0;
            }
            -(p[1] * (1.0 - r) * (1.0 - r) + p[3] * (1.0 - t) * (1.0 - t))
        }
        7 => {
            let r = (-(x2 + y2 + z2) * p[1]).exp() + (-((x - p[0]) * (x - p[0]) + y2 + z2) * p[1]).exp();
            p[3] - r * p[2]
        }
        8 => boy_surface(x, y, z, p),
        9 => comma(x, y, z, p[0]),
        10 => {
            let (e1, e2, e3) = ellipsoids(x2, y2, z2, p[0], p[1]);
            p[3] - max(max(e1, e2), e3) * p[2]
        }
        11 => field(p[0], x * x * z * z - y),
        12 => field(p[0], -(x * x * x - y * y * y - z)),
        // f_odd (43) is the same polynomial (its `2·y2·x2` gives the same bits).
        13 | 43 => field(
            p[0],
            z2 * x2 - z2 * z2 - 2.0 * z * x2 + 2.0 * z2 * z + x2
                - z2
                - (x2 - z) * (x2 - z)
                - y2 * y2
                - 2.0 * x2 * y2
                - y2 * z2
                + 2.0 * y2 * z
                + y2,
        ),
        14 => field(
            p[0],
            -(x2 * x2 + 2.0 * x2 * z2 - 0.36 * x2 - y2 * y2 + 0.25 * y2 + z2 * z2),
        ),
        15 => {
            let (x, y) = sor(x, y, z, p[3], p[4], p[5]);
            let (x2, y2) = (x * x, y * y);
            field(p[0], -(x2 * (x2 - p[1] * p[1]) - y2 * (y2 - p[2] * p[2])))
        }
        16 => dupin_cyclid(x, y, x2, y2, z2, p),
        17 => (x * x * p[0] * p[0] + y * y * p[1] * p[1] + z * z * p[2] * p[2]).sqrt(),
        18 => {
            let z = if z.abs() < 0.2 { 0.2 } else { z };
            // C integer division: 2/3, 1/4, 8/9 and 2/9 are 0 in POV-Ray's formula.
            let r = (y2 - x2) / (2.0 * z) + 2.0 * z2 / 9.0 + 0.0;
            let s = (y2 - x2) / (4.0 * z) - 0.0 * (x2 + y2 + 0.0 * z2) + 0.0;
            field(p[0], -(r * r * r - 6.0 * s * s))
        }
        19 => {
            let (e1, e2, e3) = ellipsoids(x2, y2, z2, p[0], p[1]);
            p[3] - (e1 + e2 + e3) * p[2]
        }
        20 => field(p[0], (y2 + z2) * (1.0 + (p[2] - 4.0 * p[1]) * x) + x2 * (1.0 + p[2])),
        21 => {
            let (x, y) = sor(x, y, z, p[3], p[4], p[5]);
            let (x2, y2) = (x * x, y * y);
            field(p[0], -(y2 * (1.0 + (p[2] - 4.0 * p[1]) * x) + x2 * (1.0 + p[2])))
        }
        22 => field(p[0], 0.5 * x2 * x2 * x + 0.5 * x2 * x2 - (y * y + z * z)),
        23 => {
            let a = 2.0 * x2 + y2 + z2 - 1.0;
            field(p[0], -(a * a * a - 0.1 * x2 * z2 * z - y2 * z2 * z))
        }
        24 => helical_torus(x, y, z, p),
        25 => helix1(x, y, z, p),
        26 => helix2(x, y, z, p),
        27 | 28 => hex(x, y, n == 28),
        29 => hetero_mf(DVec3::new(x, y, z), p, noise),
        30 => {
            let a = x2 + y2 + z2 - 13.0;
            let b = 3.0 * x2 + y2 - 4.0 * z2 - 12.0;
            field(p[0], -(4.0 * a * a * a + 27.0 * b * b))
        }
        31 => {
            let (ph, th) = (p[1] * p[1], p[2] * p[2]);
            field(
                p[0],
                -(x2 * x2 + 2.0 * x2 * y2 - 2.0 * x2 * z2 - 2.0 * (ph + th) * x2 + y2 * y2 - 2.0 * y2 * z2
                    + 2.0 * (ph - th) * y2
                    + z2 * z2
                    + 2.0 * (ph + th) * z2
                    + (ph - th) * (ph - th)),
            )
        }
        32 => {
            let (e1, e2, e3) = ellipsoids(x2, y2, z2, p[0], p[1]);
            p[3] - min(min(e1, e2), e3) * p[2]
        }
        33 => field(
            p[0],
            -((y * y + z * z) - p[2] * p[2] * x2 * x2 + p[2] * p[2] * p[1] * p[1] * x2),
        ),
        34 => {
            let (x, y) = sor(x, y, z, p[3], p[4], p[5]);
            let (x2, y2) = (x * x, y * y);
            // POV-Ray's typo: `P1·P2` where the 3D version has `P1·P1`.
            field(p[0], -(y2 - p[2] * p[2] * x2 * x2 + p[2] * p[2] * p[1] * p[2] * x2))
        }
        35 => {
            let a = x2 + y2 + z2 - 2.0 * y - 1.0;
            field(
                p[0],
                -((x2 + y2 + z2 + 2.0 * y - 1.0) * (a * a - 8.0 * z2) + 16.0 * x * z * a),
            )
        }
        36 => field(
            p[0],
            -(x2 * x2 + y2 * y2 + z2 * z2 - x2 - y2 - z2 - x2 * y2 - x2 * z2 - y2 * z2 + 1.0),
        ),
        37 => field(
            p[0],
            -(x2 * x2
                + y2 * y2
                + z2 * z2
                + p[1] * (x2 + y2 + z2)
                + p[2] * (x2 * y2 + x2 * z2 + y2 * z2)
                + p[3] * x * y * z
                - 1.0),
        ),
        38 => field(p[0], -(x2 * x2 - x2 + y2 + z2)),
        39 => {
            let (x, y) = sor(x, y, z, p[3], p[4], p[5]);
            let (x2, y2) = (x * x, y * y);
            field(p[0], -(y2 - p[2] * p[2] * p[1] * p[1] * x2 + p[2] * p[2] * x2 * x2))
        }
        40 => mesh1(x, y, z, p),
        41 => field(p[0], -(4.0 * x2 * (x2 + y2 + z2) - y2 * (1.0 - y2 - z2))),
        42 => field(p[0], -(y * y * y + z * z * z - 6.0 * y * z)),
        44 => {
            let s = x2 + y2 + z2 + p[1] * p[1];
            field(p[0], -(s * s - p[3] * p[1] * p[1] * (x2 + z2) - p[2] * p[2]))
        }
        45 => field(p[0], -(x * x - y + z * z)),
        46 => {
            let (ph, th) = (p[1] * p[1], p[2] * p[2]);
            field(
                p[0],
                -(x2 * x2 + 2.0 * x2 * y2 - 2.0 * x2 * z - (ph + th) * x2 + y2 * y2 - 2.0 * y2 * z
                    + (ph - th) * y2
                    + z2
                    + (ph + th) * z
                    + (ph - th) * (ph - th)),
            )
        }
        47 => (x * x + z * z).sqrt().atan2(y),
        48 => field(p[0], x2 * x2 + y2 * y2 + z2 * z2 - (x2 + y2 + z2)),
        // POV-Ray negates the clamped value.
        49 => -field(p[0], -((x2 * x2 - x2 * x) + y * y + z * z)),
        50 => {
            let (x, y) = sor(x, y, z, p[4], p[5], p[6]);
            let x2 = x * x;
            field(
                p[0],
                -(y * y - p[1] * p[3] * p[3] * x2 * x - p[2] * p[3] * p[3] * x2 * x2),
            )
        }
        51 => {
            let mut t = p[0] + p[1] * y + p[2] * y2 + p[3] * y2 * y + p[4] * y2 * y2;
            if t < -5.0 {
                t = -5.0;
            }
            -t + (x * x + z * z).sqrt()
        }
        52 => {
            let q = p[1] + p[2] * y + p[3] * y2 + p[4] * y2 * y + p[5] * y2 * y2;
            let mut r = -10000.0;
            for i in 0..c_int(p[0]) {
                let a = TAU / p[0] * f64::from(i);
                let u = x - q * a.sin();
                let w = z - q * a.cos();
                r = max(r, -(u * u + w * w).sqrt());
            }
            -r
        }
        53 => {
            let x = nudge(x, z, 1e-6);
            let r = (x * x + z * z).sqrt();
            let c = r.atan2(y).cos();
            let r = (r * r + y * y).sqrt() * 2.0;
            let t = r * r * (-r * 0.33333333).exp() * (3.0 * c * c - 1.0);
            (t * t - 12.0) * -0.1
        }
        54 => field(p[0], -(x2 * x2 + z2 * z2 - y)),
        55 => field(p[0], -(x2 * x2 - z2 * z2 - y)),
        56 => field(
            p[0],
            -((x2 + z2) * y * y + p[2] * p[2] * (x2 + z2) - p[2] * p[2] * p[1] * p[1]),
        ),
        57 => (x * x + y * y + z * z).sqrt(),
        58 => ridge(DVec3::new(x, y, z), p, noise),
        59 => ridged_mf(DVec3::new(x, y, z), p, noise, cache),
        60 => {
            let (a, b, c) = (p[1] - p[0], p[2] - p[0], p[3] - p[0]);
            let bx = box_side(x, a, p[0] - p[1]);
            let by = box_side(y, b, p[0] - p[2]);
            let bz = box_side(z, c, p[0] - p[3]);
            -p[0] + (bx * bx + by * by + bz * bz).sqrt() - 1e-6
        }
        61 => -p[0] + (x * x + y * y + z * z).sqrt(),
        62 => {
            let (e1, e2, e3) = ellipsoids(x2, y2, z2, p[0], p[1]);
            let r = (-(x2 + y2 + z2) * p[3]).exp() * p[4] - e1 - e2 - e3;
            -r * p[2]
        }
        63 => -(p[0] * (p[1] * x).cos() * (p[2] * z).cos() * (-p[3] * (x * x + z * z)).exp() - y),
        64 => spiral(x, y, z, p),
        65 => field(p[0], -(x2 * y2 + x2 * z2 + y2 * z2 + x * y * z)),
        66 => {
            let q = p[3] * p[3];
            field(p[0], -((p[2] - x) * (y * y + z * z) - q * p[1] * x2 - q * x2 * x))
        }
        67 => {
            let (x, y) = sor(x, y, z, p[4], p[5], p[6]);
            let (x2, y2) = (x * x, y * y);
            let q = p[3] * p[3];
            field(p[0], -((p[2] - x) * y2 - q * p[1] * x2 - q * x2 * x))
        }
        68 => {
            let (e, n) = (2.0 / p[0], 1.0 / p[1]);
            1.0 - (((x.abs().powf(e) + y.abs().powf(e)).powf(p[0] * n)) + z.abs().powf(2.0 * n)).powf(p[1] * 0.5)
        }
        69 => x.atan2(z),
        70 => {
            let a = (x * x + z * z).sqrt() - p[0];
            -p[1] + (a * a + y * y).sqrt()
        }
        71 => {
            let (ph, th) = (p[1] * p[1], p[2] * p[2]);
            field(
                p[0],
                -(x2 * x2 + y2 * y2 + z2 * z2 + 2.0 * x2 * y2 + 2.0 * x2 * z2 + 2.0 * y2 * z2 - 2.0 * (ph + th) * x2
                    + 2.0 * (ph - th) * y2
                    - 2.0 * (ph + th) * z2
                    + (ph - th) * (ph - th)),
            )
        }
        72 => field(
            p[0],
            -(4.0 * (x2 * x2 + (y2 + z2) * (y2 + z2)) + 17.0 * x2 * (y2 + z2) - 20.0 * (x2 + y2 + z2) + 17.0),
        ),
        73 => field(p[0], -(x * x - y * z * z)),
        74 => field(p[0], -(p[1] * (y - 1.0) + (x * x + z * z) * y)),
        75 => {
            let (x, y) = sor(x, y, z, p[3], p[4], p[5]);
            let x2 = x * x;
            field(p[0], -(p[1] * p[1] * y + x2 * y - p[2]))
        }
        76 => noise(DVec3::new(x, y, z), scene_generator),
        78 => noise(DVec3::new(x, y, z), generator(p[0])),
        _ => 0.0,
    }
}

/// C++ `std::max`: `a` unless `b` is strictly greater (so `max(NaN, b)` is NaN, `max(a, NaN)` is `a`).
fn max(a: f64, b: f64) -> f64 {
    if a < b {
        b
    } else {
        a
    }
}

/// C++ `std::min`: `a` unless `b` is strictly smaller.
fn min(a: f64, b: f64) -> f64 {
    if b < a {
        b
    } else {
        a
    }
}

/// The "field strength" clamp `min(10, max(p0·r, −10))`.
fn field(p0: f64, r: f64) -> f64 {
    min(10.0, max(p0 * r, -10.0))
}

/// C's `(int)v` on x86: truncation, with NaN and out-of-range values giving `i32::MIN`.
fn c_int(v: f64) -> i32 {
    if v > -2_147_483_649.0 && v < 2_147_483_648.0 {
        v as i32
    } else {
        i32::MIN
    }
}

/// Noise generator selected by a parameter: `(int)p & 3`, with 0 behaving as 1.
fn generator(p: f64) -> u8 {
    match c_int(p) & 3 {
        0 | 1 => 1,
        2 => 2,
        _ => 3,
    }
}

/// `x` moved to `eps` on the y axis (`x == 0 && z == 0`), where atan2 is degenerate.
fn nudge(x: f64, z: f64, eps: f64) -> f64 {
    if x == 0.0 && z == 0.0 {
        eps
    } else {
        x
    }
}

/// The "surface of revolution" switch of the 2D curves: when `switch > 0`, revolves the curve
/// around the y axis (`x = √(x² + z²) − offset`) and rotates it by `angle` degrees in the x-y plane.
/// Returns the new (x, y).
fn sor(x: f64, y: f64, z: f64, switch: f64, offset: f64, angle: f64) -> (f64, f64) {
    if switch > 0.0 {
        let r = (x * x + z * z).sqrt() - offset;
        let th = angle * (PI / 180.0);
        if th != 0.0 {
            let (s, c) = (th.sin(), th.cos());
            (r * c - y * s, r * s + y * c)
        } else {
            (r, y)
        }
    } else {
        (x, y)
    }
}

/// The three crossed "ellipsoid" exponentials shared by f_cross_ellipsoids, f_flange_cover,
/// f_isect_ellipsoids and f_spikes.
fn ellipsoids(x2: f64, y2: f64, z2: f64, p0: f64, p1: f64) -> (f64, f64, f64) {
    (
        (-(x2 * p0 + y2 * p0 + z2) * p1).exp(),
        (-(x2 * p0 + y2 + z2 * p0) * p1).exp(),
        (-(x2 + y2 * p0 + z2 * p0) * p1).exp(),
    )
}

/// f_rounded_box's distance outside the slab `[−half, half]` along one axis; `low` is `−half`
/// computed as `P0 − Pi`.
fn box_side(v: f64, half: f64, low: f64) -> f64 {
    let upper = if v < half { 0.0 } else { v - half };
    let lower = if v > -half { 0.0 } else { low - v };
    max(lower, upper)
}

/// The superellipse `(|a|^e + |b|^e)^outer` of the helix and spiral cross sections.
fn superellipse(a: f64, b: f64, e: f64, outer: f64) -> f64 {
    (a.abs().powf(e) + b.abs().powf(e)).powf(outer)
}

/// Internal 8, f_boy_surface.
fn boy_surface(x: f64, y: f64, z: f64, p: &[f64]) -> f64 {
    let (x2, y2, z2) = (x * x, y * y, z * z);
    let w = 1.0 - z;
    let ph = x2 + y2;
    let s2 = 2.0_f64.sqrt();
    let r = p[1]
        * (64.0 * w * w * w * z2 * z - 48.0 * w * w * z2 * (3.0 * x2 + 3.0 * y2 + 2.0 * z2)
            + 12.0 * w * z * (27.0 * ph * ph - 24.0 * z2 * ph + 36.0 * s2 * y * z * (y2 - 3.0 * x2) + 4.0 * z2 * z2)
            + (9.0 * x2 + 9.0 * y2 - 2.0 * z2)
                * (-81.0 * ph * ph - 72.0 * z2 * ph + 108.0 * s2 * x * z * (x2 - 3.0 * y2) + 4.0 * z2 * z2));
    field(p[0], r)
}

/// Internal 9, f_comma.
fn comma(x: f64, y: f64, z: f64, p0: f64) -> f64 {
    let x = nudge(x, z, 1e-4);
    let th = z.atan2(x);
    let a = x + p0 * 0.25;
    let r = (a * a + z * z).sqrt();
    let b = r - p0 * 0.75;
    let t = (th * 0.5).cos() * p0 * 0.5 - (b * b + y * y).sqrt();
    let t = min(z, t);
    let c = x - p0 * 0.5;
    let r = p0 * 0.5 - (c * c + z * z + y * y).sqrt();
    -max(t, r)
}

/// Internal 16, f_dupin_cyclid.
fn dupin_cyclid(x: f64, y: f64, x2: f64, y2: f64, z2: f64, p: &[f64]) -> f64 {
    let r2 = p[5] * p[5];
    let ph = p[2] * p[2];
    let th = p[4] * p[4];
    let a = p[3] + p[1];
    let p1 = ph - th - a * a;
    let b = p[3] - p[1];
    let p2 = ph - th - b * b;
    let p3 = p[3] * p[3];
    let p4 = p[1] * p[1];
    field(
        p[0],
        -(p1 * p2 * (x2 * x2 + y2 * y2 + z2 * z2)
            + 2.0 * (p1 * p2 * (x2 * y2 + x2 * z2 + y2 * z2))
            + 2.0
                * r2
                * ((-th - p3 + ph + p4) * (2.0 * x * p[3] + 2.0 * y * p[4] - r2) - 4.0 * p[4] * ph * y)
                * (x2 + y2 + z2)
            + 4.0 * r2 * r2 * (p[3] * x + p[4] * y) * (-r2 + p[4] * y + p[3] * x)
            + 4.0 * r2 * r2 * p4 * y2
            + r2 * r2 * r2 * r2),
    )
}

/// Internal 24, f_helical_torus.
fn helical_torus(x: f64, y: f64, z: f64, p: &[f64]) -> f64 {
    let big_r = (x * x + z * z).sqrt();
    let x = nudge(x, z, 1e-6);
    let ph = x.atan2(z);
    let t = (big_r - p[0]).atan2(y);
    let a = big_r - p[0];
    let r = (a * a + y * y).sqrt();
    let mut th = (ph * p[1] + t * p[2]) % TAU;
    if th < 0.0 {
        th += TAU;
    }
    let t = ((th - PI) * p[8]).atan2(r - p[5]);
    let t = (t * p[7] + ph * p[9]).cos() * p[3] + p[4];
    let big_r = p[4] + p[5] - p[0] - big_r;
    let th = th - PI;
    let b = r - p[5];
    let t = t - min((b * b + th * th * p[6]).sqrt(), r + p[5]);
    -max(big_r, t)
}

/// Internal 25, f_helix1.
fn helix1(x: f64, y: f64, z: f64, p: &[f64]) -> f64 {
    let r = (x * x + z * z).sqrt();
    let x = nudge(x, z, 1e-6);
    let mut th = (z.atan2(x) * p[0] + y * p[1] * p[0]) % TAU;
    if th < 0.0 {
        th += TAU;
    }
    let mut cz = (th - PI) / p[4] / (p[1] * p[0]);
    let mut cx = r - p[3];
    let d = if p[5] == 1.0 {
        (cx * cx + cz * cz).sqrt()
    } else {
        if p[6] != 0.0 {
            let a = p[6] * PI / 180.0;
            let (s, c) = (a.sin(), a.cos());
            (cx, cz) = (cx * c - cz * s, cx * s + cz * c);
        }
        if p[5] != 0.0 {
            superellipse(cx, cz, 2.0 / p[5], p[5] * 0.5)
        } else {
            max(cx.abs(), cz.abs())
        }
    };
    -p[2] + min(p[3] + r, d)
}

/// Internal 26, f_helix2.
fn helix2(x: f64, y: f64, z: f64, p: &[f64]) -> f64 {
    let a = y * p[1];
    let (c, s) = (a.cos(), a.sin());
    let u = x - p[3] * c;
    let w = z - p[3] * s;
    let cx = u * c + w * s;
    let cz = -u * s + w * c;
    if p[5] == 1.0 {
        (cx * cx + cz * cz).sqrt() - p[2]
    } else if p[5] != 0.0 {
        superellipse(cx, cz, 2.0 / p[5], p[5] * 0.5) - p[2]
    } else {
        max(cx.abs(), cz.abs()) - p[2]
    }
}

/// Internals 27 and 28, f_hex_x and f_hex_y.
fn hex(x: f64, y: f64, hex_y: bool) -> f64 {
    let s3 = 3.0_f64.sqrt();
    let mut a = (x.abs() % s3 - s3 / 2.0).abs();
    let mut b = (y.abs() % 3.0 - 1.5).abs();
    let a1 = s3 / 2.0 - a;
    let b1 = 1.5 - b;
    if a * a + b * b > a1 * a1 + b1 * b1 {
        (a, b) = (a1, b1);
    }
    let inside = b.atan2(a) < PI / 6.0;
    match (hex_y, inside) {
        (false, true) => a,
        (false, false) => (PI / 3.0).cos() * a + (PI / 3.0).sin() * b,
        (true, true) => b,
        (true, false) => (-(PI / 3.0).sin() * a + (PI / 3.0).cos() * b).abs(),
    }
}

/// Internal 40, f_mesh1.
fn mesh1(x: f64, y: f64, z: f64, p: &[f64]) -> f64 {
    let strand = |a: f64, period: f64, q: f64| {
        let mut r = a % (2.0 * period);
        if r < 0.0 {
            r += 2.0 * period;
        }
        // A sign test rather than `abs`, which would clear the sign of a NaN (POV-Ray gives -nan).
        let r = r - period;
        let r = if r < 0.0 { -r } else { r };
        let r = r * p[2];
        let s = q * p[4];
        -(s * s + r * r).sqrt()
    };
    let a = PI / p[0];
    let b = PI / p[1];
    let t = strand(x, p[0], y - (z * b).cos() * p[3]);
    let t = max(strand(x - p[0], p[0], y + (z * b).cos() * p[3]), t);
    let t = max(strand(z, p[1], y + (x * a).cos() * p[3]), t);
    -max(strand(z - p[1], p[1], y - (x * a).cos() * p[3]), t)
}

/// Internal 64, f_spiral.
fn spiral(x: f64, y: f64, z: f64, p: &[f64]) -> f64 {
    let r = (x * x + z * z).sqrt();
    let x = nudge(x, z, 1e-6);
    let r = r + p[0] * z.atan2(x) / TAU;
    let d = r % p[0] - p[0] * 0.5;
    let d = if p[5] == 1.0 {
        (d * d + y * y).sqrt()
    } else {
        if p[5] != 0.0 {
            let e = 2.0 / p[5];
            superellipse(d, y, e, 1.0 / e)
        } else {
            max(d.abs(), y.abs())
        }
    };
    let big_r = (x * x + y * y + z * z).sqrt();
    -min(p[2] - big_r, p[1] - min(d, big_r))
}

/// Internal 29, f_hetero_mf.
fn hetero_mf(pt: DVec3, p: &[f64], noise: &dyn Fn(DVec3, u8) -> f64) -> f64 {
    let (h, lacunarity, octaves, offset) = (p[0], p[1], p[2], p[3]);
    let t = c_int(p[4]);
    let g = generator(p[5]);
    let mut s = (noise(pt, g) * 2.0 - 1.0) + offset;
    let mut v = pt * lacunarity;
    let m = lacunarity.powf(-h);
    let mut ea = m;
    let mut i = 1;
    while f64::from(i) < octaves {
        let mut inc = ((noise(v, g) * 2.0 - 1.0) + offset) * ea;
        for _ in 0..t {
            inc *= s;
        }
        s += inc;
        v *= lacunarity;
        ea *= m;
        i += 1;
    }
    let rem = octaves - f64::from(c_int(octaves));
    if rem != 0.0 {
        let inc = ((noise(v, g) * 2.0 - 1.0) + offset) * ea;
        s += rem * inc * s;
    }
    s
}

/// Internal 58, f_ridge.
fn ridge(pt: DVec3, p: &[f64], noise: &dyn Fn(DVec3, u8) -> f64) -> f64 {
    let (lambda, omega, off, ridge) = (p[0], p[2], p[3], p[4]);
    let octaves = c_int(p[1]);
    let g = generator(p[5]);
    let rs = 1.0 / max(ridge, 1.0 - ridge);
    let sc = 1.0 / max(off, 1.0 - off);
    let res = p[1] - f64::from(octaves);
    let term = |q: DVec3| (noise(q, g) - ridge).abs() * rs - off;
    let mut value = term(pt);
    let mut total = 1.0;
    let mut l = lambda;
    let mut o = omega;
    for _ in 2..=octaves {
        value += o * term(pt * l);
        total += o;
        l *= lambda;
        o *= omega;
    }
    if res != 0.0 {
        value += o * term(pt * l) * res;
        total += o * res;
    }
    value * sc / total
}

/// Internal 59, f_ridged_mf.
fn ridged_mf(pt: DVec3, p: &[f64], noise: &dyn Fn(DVec3, u8) -> f64, cache: &RidgedCache) -> f64 {
    let (h, lacunarity, octaves, offset, gain) = (p[0], p[1], p[2], p[3], p[4]);
    let g = generator(p[5]);
    // The table holds pow(f_i, −H) for i = 0 … octaves of the first call.
    let table = cache.get_or_init(|| {
        let mut table = Vec::new();
        let mut f = 1.0_f64;
        let mut i = 0_u32;
        while i < RIDGED_TABLE_MAX && f64::from(i) <= octaves {
            table.push(f.powf(-h));
            f *= lacunarity;
            i += 1;
        }
        table
    });
    let mut pt = pt;
    let mut s = offset - (noise(pt, g) * 2.0 - 1.0).abs();
    s *= s;
    let mut result = s;
    let mut f = 1.0_f64;
    let mut i = 1_u32;
    while f64::from(i) < octaves {
        pt *= lacunarity;
        f *= lacunarity;
        let w = (s * gain).clamp(0.0, 1.0);
        s = offset - (noise(pt, g) * 2.0 - 1.0).abs();
        s *= s;
        s *= w;
        // Past the table POV-Ray reads undefined memory; use this call's exponent instead.
        let ea = table.get(i as usize).copied().unwrap_or_else(|| f.powf(-h));
        result += s * ea;
        i += 1;
    }
    result
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::RefCell;

    fn eval(n: u32, args: &[f64]) -> f64 {
        call(n, args, &|_, _| 0.5, 2, &RidgedCache::default())
    }

    /// Values printed by Debian POV-Ray 3.7.0.10 with `#debug str(f_NAME(…), 0, 17)` (C `%.17f`),
    /// as (function number, arguments, printed value).
    #[rustfmt::skip]
    const POVRAY: &[(u32, &[f64], &str)] = &[
        (0, &[0.375, -0.875, 1.375, 0.75, -0.375, 1.0, 1.375, 30.0], "0.37500000000000000"),
        (1, &[1.5, 1.25, 1.5, -0.5, 0.625, 1.0, 1.0, 30.0], "0.27762172338840996"),
        (2, &[0.375, -0.125, 0.125, 0.5, 1.375, 1.0, -0.75, 30.0], "-0.21564837406338638"),
        (3, &[0.625, 1.25, -0.25, 0.5, -1.25, 1.0, 1.5, 30.0], "-1.25000000000000000"),
        (4, &[1.25, 1.5, 1.375, 0.00390625, 1.25], "-0.14090061187744141"),
        (5, &[1.0, -1.0, 0.625, -0.75, 0.125], "4.41668701171875000"),
        (6, &[-1.375, 1.5, -0.125, 1.0, 0.125, 0.25, -1.125, 1.375], "-0.08212327957153320"),
        (7, &[1.375, -1.0, 1.5, -0.25, 0.0, -0.25, -0.125], "0.37500000000000000"),
        (8, &[-0.75, -0.25, 0.125, 0.125, -0.25], "6.09483397486940071"),
        (9, &[0.75, -0.75, 0.125, 1.0], "0.29476839590919018"),
        (10, &[-0.75, -1.375, 1.375, -0.625, 1.5, -1.5, -0.5], "21.84576869737163562"),
        (11, &[0.5, -0.25, 1.5, 0.75], "0.60937500000000000"),
        (12, &[1.25, 0.125, 0.875, -1.125], "1.21069335937500000"),
        (13, &[-0.25, 1.0, 0.875, 1.5], "0.28234863281250000"),
        (14, &[-0.625, -0.625, 0.25, -0.125], "0.00122070312500000"),
        (15, &[-1.0, -0.75, -0.125, 0.375, 0.875, 1.0, 1.0, -0.5, -45.0], "1.53184850790833771"),
        (16, &[0.875, -0.25, -0.25, 0.01953125, 1.25, 0.25, -0.875, 1.125, 1.25], "-0.85968794766813517"),
        (17, &[1.5, -1.0, -0.25, -0.75, 0.75, 1.125], "1.38102373712402215"),
        (18, &[-1.25, -1.125, 0.125, -1.5], "-1.84407082212314677"),
        (19, &[-1.0, 0.25, 1.25, -0.625, -0.125, -0.625, -1.25], "0.58868342608383539"),
        (20, &[-0.75, -0.375, -0.625, 1.25, 0.25, 0.875], "2.04467773437500000"),
        (21, &[-0.5, 0.375, 0.5, 0.125, 1.125, 0.125, 1.0, -1.25, -45.0], "0.58980838298096194"),
        (22, &[-0.375, -0.5, -1.0, 0.75], "-0.93286514282226562"),
        (23, &[1.125, 1.375, -0.5, 0.0078125], "-0.38874072432518003"),
        (24, &[-1.125, 0.375, -0.75, 1.0, 3.0, 2.0, 0.1, 0.2, 0.4, 1.0, 1.0, 0.5, 0.25], "0.75471151965060013"),
        (25, &[0.75, 1.125, 0.625, 2.0, 1.0, 0.25, 1.0, 0.5, 0.5, 20.0], "0.21324361069481912"),
        (26, &[-1.375, 0.5, -1.0, -0.75, 1.0, 0.875, -1.25, 0.75, 0.75, -0.625], "-0.41421972283150238"),
        (27, &[0.375, 0.75, 1.375, -0.875], "0.83701905283832900"),
        (28, &[-0.875, -1.25, -1.0, 0.875], "0.11722777168861617"),
        (30, &[-1.125, 0.875, 0.625, 1.33514404296875e-05], "0.03401453452534042"),
        (31, &[1.0, -1.5, 0.875, -1.125, 0.625, -0.875], "4.59365844726562500"),
        (32, &[0.625, 1.25, -0.25, -1.5, -1.125, -0.5, -1.5], "-1.48013375300192318"),
        (33, &[-0.875, -1.375, -1.125, 1.0, 0.875, 1.125], "-3.15625000000000000"),
        (34, &[0.875, 1.375, -0.75, 0.75, -0.75, 1.0, 1.0, 0.25, -45.0], "6.41922063230232709"),
        (35, &[0.375, -0.25, -0.5, 1.375], "-3.06910276412963867"),
        (36, &[0.25, 1.0, 0.25, 1.25], "-0.94238281250000000"),
        (37, &[-0.75, 0.0, 0.75, 0.25, 0.125, 0.875, 1.25], "-0.01257324218750000"),
        (38, &[-1.0, -0.75, -0.875, -0.375], "0.49804687500000000"),
        (39, &[0.0, -0.75, 1.5, -0.875, -0.125, 0.25, 1.0, -1.5, -45.0], "6.50057601928711115"),
        (40, &[-0.25, 1.125, -1.5, 0.5, 0.5, 1.0, 0.1, 1.0], "1.05504739230045952"),
        (41, &[1.125, -1.375, -0.75, 0.013671875], "-0.29495000839233398"),
        (42, &[0.25, 0.625, 0.375, 0.625], "0.69335937500000000"),
        (43, &[-1.375, 0.125, -0.25, -1.5], "2.66748046875000000"),
        (44, &[0.5, -0.25, 0.625, -0.5, 1.125, 1.375, -0.875], "1.34739685058593750"),
        (45, &[-0.625, 0.875, -1.125, 0.125], "-0.09765625000000000"),
        (46, &[-1.25, -1.0, -0.875, -0.0234375, -0.25, -0.375], "0.26365470886230469"),
        (47, &[-0.5, 0.375, -0.875], "1.21456685064302405"),
        (48, &[-0.125, 0.25, 0.125, 0.375], "-0.03350830078125000"),
        (49, &[0.875, -0.25, -0.875, -1.375], "-1.02352905273437500"),
        (50, &[1.5, -1.125, -1.125, -0.125, 0.125, 1.0, -0.875, 1.0, 1.25, 17.5], "0.01519725214409251"),
        (51, &[-1.375, 1.125, 0.125, -1.5, -0.5, -0.625, -1.125, -0.25], "6.23644405292965764"),
        (52, &[0.625, 0.75, -1.0, 5.0, 0.75, 0.75, -1.125, 0.125, -1.125], "0.80412515311314769"),
        (53, &[0.875, 1.25, 1.25, -0.5], "1.12676390550867001"),
        (54, &[0.125, 0.625, -0.875, 1.5], "0.05786132812500000"),
        (55, &[-0.625, -1.5, 0.5, -1.125], "1.78884887695312500"),
        (56, &[-0.75, 0.0, 0.625, 0.75, 0.125, 0.25], "-0.04394531250000000"),
        (57, &[0.75, -0.875, 1.0], "1.52581945196671276"),
        (60, &[0.3, 0.2, 0.1, 0.1, 0.5, 0.5, 0.5], "-0.10000100000000001"),
        (61, &[0.3, 0.4, 1.2, 1.0], "0.30000000000000004"),
        (62, &[0.0, 1.5, -0.375, -0.25, 0.5, 0.5, -0.625, -0.625], "2.84910698407024343"),
        (63, &[1.5, -0.125, -0.625, 0.125, 0.25, 0.75, -0.375], "-0.40432719318050259"),
        (64, &[-0.375, 1.125, 1.125, 0.5, 0.25, 1.0, 0.625, -1.375, 2.0], "0.96145821815053401"),
        (65, &[0.0, 1.0, -0.75, -0.5], "0.28125000000000000"),
        (66, &[0.125, 0.5, -1.0, 1.0, -0.25, -0.375, 1.25], "0.62194824218750000"),
        (67, &[0.625, -1.0, 1.5, -1.25, 0.5, -0.625, 0.25, 1.0, -0.5, 17.5], "-1.56197881581833231"),
        (68, &[-0.625, 1.0, 0.5, 0.5, 1.5], "-0.31817831107523964"),
        (69, &[-0.375, -0.875, 0.375], "-0.78539816339744828"),
        (70, &[-0.125, -1.5, 0.875, 1.0, 0.0], "1.50448763605209845"),
        (71, &[1.25, -1.25, 1.5, 0.021484375, -1.0, -1.125], "-0.23322820663452148"),
        (72, &[0.125, 0.875, -0.25, -0.75], "2.31683349609375000"),
        (73, &[1.5, -1.25, 1.5, 0.75], "-3.79687500000000000"),
        (74, &[-0.5, -1.375, 1.0, 1.5, -0.5], "0.79687500000000000"),
        (75, &[1.125, 0.5, -0.75, 0.125, -0.875, -0.75, 1.0, 0.375, -45.0], "-0.01546381271213304"),
        (0, &[0.5, -0.25, 0.75, 1.0, 2.0, -1.0, 0.5, 0.0], "-0.06250000000000000"),
        (9, &[0.0, 0.25, 0.0, 1.0], "0.05892755344498812"),
        (53, &[0.0, 0.5, 0.0, 1.0], "0.99463315101894600"),
        (64, &[0.0, 0.3, 0.0, 0.5, 0.1, 1.0, 0.0, 0.0, 1.0], "0.20000000000166665"),
        (64, &[0.4, 0.3, -0.2, 0.5, 0.1, 1.0, 0.0, 0.0, 0.0], "0.19999999999999998"),
        (25, &[0.4, 0.3, -0.2, 2.0, 1.0, 0.1, 0.4, 10.0, 1.0, 0.0], "0.04842438728163634"),
        (25, &[0.4, 0.3, -0.2, 2.0, 1.0, 0.1, 0.4, 10.0, 0.0, 0.0], "0.04071487177940902"),
        (25, &[0.4, 0.3, -0.2, 2.0, 1.0, 0.1, 0.4, 10.0, 0.5, 30.0], "0.04553066213517637"),
        (26, &[0.4, 0.3, -0.2, 2.0, 1.0, 0.25, 1.0, 0.5, 1.0, 0.0], "0.49427071107497633"),
        (26, &[0.4, 0.3, -0.2, 2.0, 1.0, 0.25, 1.0, 0.5, 0.0, 0.0], "0.42696944568202544"),
        (18, &[0.5, 0.25, 1.5, 1.0], "-0.07788085937500000"),
        (28, &[0.3, 1.2, 0.0, 0.0], "0.30000000000000004"),
        (27, &[0.9, 0.1, 0.0, 0.0], "0.83205080756887717"),
        (51, &[0.5, 0.5, 0.5, -6.0, 0.0, 0.0, 0.0, 0.0], "5.70710678118654791"),
        (4, &[1.0, 2.0, 3.0, 0.1, 1.0], "-10.00000000000000000"),
    ];

    #[test]
    fn matches_povray() {
        for &(n, args, expected) in POVRAY {
            assert_eq!(format!("{:.17}", eval(n, args)), expected, "internal({n}) at {args:?}");
        }
    }

    #[test]
    fn arities() {
        assert_eq!(arity(0), Some(8));
        assert_eq!(arity(24), Some(13));
        assert_eq!(arity(47), Some(3));
        assert_eq!(arity(61), Some(4));
        assert_eq!(arity(77), Some(3));
        assert_eq!(arity(78), Some(4));
        assert_eq!(arity(79), None);
        assert_eq!(arity(u32::MAX), None);
    }

    #[test]
    fn nan_like_povray() {
        // POV-Ray: f_cubic_saddle(NaN, 0, 0, 1) and f_cubic_saddle(1, 0, 0, NaN) print 10.
        assert_eq!(eval(12, &[f64::NAN, 0.0, 0.0, 1.0]), 10.0);
        assert_eq!(eval(12, &[1.0, 0.0, 0.0, f64::NAN]), 10.0);
        // POV-Ray prints -nan for f_mesh1 with a zero z period.
        let v = eval(40, &[0.5, 0.0, 3.0, 0.5, 0.0, -1.0, -1.0, -1.0]);
        assert!(v.is_nan() && v.is_sign_negative());
    }

    #[test]
    fn noise_generators() {
        let by_generator = |_: DVec3, g: u8| f64::from(g);
        let cache = RidgedCache::default();
        for (p0, g) in [
            (0.0, 1.0),
            (1.0, 1.0),
            (2.0, 2.0),
            (2.9, 2.0),
            (3.0, 3.0),
            (4.0, 1.0),
            (7.0, 3.0),
            (-1.0, 3.0),
        ] {
            assert_eq!(call(78, &[0.1, 0.2, 0.3, p0], &by_generator, 2, &cache), g, "P0 = {p0}");
        }
        assert_eq!(call(76, &[0.1, 0.2, 0.3], &by_generator, 3, &cache), 3.0);
        assert_eq!(call(77, &[0.1, 0.2, 0.3], &by_generator, 3, &cache), 0.0);
    }

    /// Runs internal `n` with a constant noise value, returning the result and the noise calls.
    fn with_noise(n: u32, args: &[f64], value: f64, cache: &RidgedCache) -> (f64, Vec<(DVec3, u8)>) {
        let calls = RefCell::new(Vec::new());
        let noise = |p: DVec3, g: u8| {
            calls.borrow_mut().push((p, g));
            value
        };
        let v = call(n, args, &noise, 2, cache);
        (v, calls.into_inner())
    }

    #[test]
    fn ridge_structure() {
        // λ 2, octaves 2.5, ω 0.5, offset 0.25, ridge 0.5, generator 6 & 3 = 2.
        let (v, calls) = with_noise(
            58,
            &[1.0, 2.0, 3.0, 2.0, 2.5, 0.5, 0.25, 0.5, 6.0],
            0.75,
            &RidgedCache::default(),
        );
        let p = DVec3::new(1.0, 2.0, 3.0);
        assert_eq!(calls, vec![(p, 2), (p * 2.0, 2), (p * 4.0, 2)]);
        // Octave term 0.25; value 0.25 + 0.5·0.25 + 0.25·0.25·0.5; total 1 + 0.5 + 0.125; scale 4/3.
        assert_eq!(v, 0.40625 * (1.0 / 0.75) / 1.625);
    }

    #[test]
    fn hetero_mf_structure() {
        // H 1, lacunarity 2, octaves 2.5 (two full passes), offset 1, T 1, generator 3.
        let (v, calls) = with_noise(
            29,
            &[1.0, 2.0, 3.0, 1.0, 2.0, 2.5, 1.0, 1.0, 3.0],
            0.5,
            &RidgedCache::default(),
        );
        let p = DVec3::new(1.0, 2.0, 3.0);
        assert_eq!(calls, vec![(p, 3), (p * 2.0, 3), (p * 4.0, 3), (p * 8.0, 3)]);
        // s: 1 → 1.5 → 1.875 → + 0.5·0.125·1.875.
        assert_eq!(v, 1.9921875);
    }

    #[test]
    fn ridged_mf_structure_and_cache() {
        // H 1, lacunarity 2, octaves 3, offset 1, gain 2, generator 0 → 1.
        let args = [1.0, 2.0, 3.0, 1.0, 2.0, 3.0, 1.0, 2.0, 0.0];
        let cache = RidgedCache::default();
        let (v, calls) = with_noise(59, &args, 0.75, &cache);
        let p = DVec3::new(1.0, 2.0, 3.0);
        assert_eq!(calls, vec![(p, 1), (p * 2.0, 1), (p * 4.0, 1)]);
        // 0.25 + 0.125·2^-1 + 0.0625·4^-1
        assert_eq!(v, 0.328125);
        // The exponent table of the first call is reused with H = 0 …
        let h0 = [1.0, 2.0, 3.0, 0.0, 2.0, 3.0, 1.0, 2.0, 0.0];
        assert_eq!(with_noise(59, &h0, 0.75, &cache).0, 0.328125);
        // … while a new function object computes its own.
        assert_eq!(with_noise(59, &h0, 0.75, &RidgedCache::default()).0, 0.4375);
    }

    #[test]
    fn ridged_cache_is_sync() {
        fn assert_sync<T: Sync + Send>() {}
        assert_sync::<RidgedCache>();
    }
}
