//! Pattern values as POV-Ray computes them: the point is carried through the
//! pattern's warps and classic turbulence into pattern space, the raw
//! pattern function is evaluated, then frequency, phase and the wave shape
//! are applied.

use crate::noise::{dnoise, dturbulence, hash3d, lcg, noise, random_table, turbulence};
use glam::DVec3;
use rovray_scene::{Crackle, Pattern, PatternKind, Warp, Wave};
use std::cell::Cell;

const EPS: f64 = 1e-10;

/// Scene-wide pattern settings.
#[derive(Debug)]
pub struct PatternContext {
    /// Noise generator of patterns that do not choose one.
    pub noise_generator: u8,
    /// Wave sources of `ripples` and `waves`: centre and frequency.
    pub wave_sources: Vec<(DVec3, f64)>,
}

impl PatternContext {
    /// Settings for a scene.
    pub fn new(noise_generator: u8, number_of_waves: u32) -> Self {
        let mut r: i32 = -560_851_967;
        let wave_sources = (0..number_of_waves)
            .map(|i| {
                r = lcg(r);
                let f = ((r >> 16) & 0x7FFF) as f64 * 0.000030518509476 + 0.01;
                (dnoise(DVec3::new(i as f64, 0.0, 0.0)).normalize_or_zero(), f)
            })
            .collect();
        PatternContext {
            noise_generator,
            wave_sources,
        }
    }

    /// Whether the context was made for these settings.
    pub fn matches(&self, noise_generator: u8, number_of_waves: u32) -> bool {
        self.noise_generator == noise_generator && self.wave_sources.len() == number_of_waves as usize
    }

    fn generator(&self, p: &Pattern) -> u8 {
        p.noise_generator.unwrap_or(self.noise_generator)
    }
}

/// `sin(2π·frac(v))` the way POV-Ray computes it.
pub fn cycloidal(v: f64) -> f64 {
    if v >= 0.0 {
        ((v - v.floor()) * 50000.0 / 50000.0 * std::f64::consts::TAU).sin()
    } else {
        -((-(v + (-v).floor())) * 50000.0 / 50000.0 * std::f64::consts::TAU).sin()
    }
}

fn clipd(r: f64) -> f64 {
    if r < 0.0 {
        1.0
    } else if r > 1.0 {
        0.0
    } else {
        1.0 - r
    }
}

/// `c − floor(c)` with POV-Ray's FLOOR, which maps exact negative integers to 1.
fn frac_floor(c: f64) -> f64 {
    let f = if c >= 0.0 { c.floor() } else { -(-c).floor() - 1.0 };
    c - f
}

/// The point in pattern space: warps in list order, then the classic
/// turbulence unless the pattern uses it itself.
pub fn warp_point(pattern: &Pattern, p: DVec3) -> DVec3 {
    let mut q = p;
    for w in &pattern.warps {
        q = match w {
            Warp::Transform(t) => t.inverse_point(q),
            Warp::Turbulence(t) => q + dturbulence(q, t) * t.amount,
            Warp::Repeat {
                axis,
                width,
                offset,
                flip,
            } => crate::warps::repeat(q, *axis, *width, *offset, *flip),
            Warp::BlackHole(b) => crate::warps::black_hole(q, b),
            Warp::Mapping {
                kind,
                orientation,
                dist_exp,
            } => crate::warps::mapping(q, *kind, *orientation, *dist_exp),
        };
    }
    if let Some(t) = &pattern.turbulence {
        if !pattern.kind.uses_turbulence_internally() && t.amount != DVec3::ZERO {
            q += dturbulence(q, t) * t.amount;
        }
    }
    q
}

/// Frequency, phase and wave applied to a raw value, in single precision
/// as colour maps use it.
pub fn shape(pattern: &Pattern, raw: f64) -> f32 {
    shaped(pattern, raw) as f32
}

/// Frequency, phase and wave applied to a raw value.
pub fn shaped(pattern: &Pattern, raw: f64) -> f64 {
    let mut v = raw;
    if pattern.frequency != 0.0 {
        v = (v * pattern.frequency as f64 + pattern.phase as f64) % 1.00001;
    }
    if v < 0.0 {
        v -= v.floor();
    }
    wave(pattern.wave, v)
}

fn wave(w: Wave, v: f64) -> f64 {
    match w {
        Wave::Ramp => v,
        Wave::Triangle => {
            let o = v - v.floor();
            if o >= 0.5 {
                2.0 * (1.0 - o)
            } else {
                2.0 * o
            }
        }
        Wave::Sine => (1.0 + cycloidal(v)) / 2.0,
        Wave::Scallop => cycloidal(v / 2.0).abs(),
        Wave::Cubic => v * v * (3.0 - 2.0 * v),
        Wave::Poly(e) => v.powf(e as f64),
    }
}

/// The pattern's value at world point `p`, and the pattern-space point
/// (where maps of pigments or textures are evaluated).
pub fn value(ctx: &PatternContext, pattern: &Pattern, p: DVec3) -> (f32, DVec3) {
    let q = warp_point(pattern, p);
    (shape(pattern, raw(ctx, pattern, q)), q)
}

/// The surface being shaded, as patterns that depend on it see it.
#[derive(Clone, Copy, Debug)]
pub struct Surface {
    /// The normal (perturbed, facing the viewer), for `slope` and `aoi`.
    pub normal: DVec3,
    /// The world point, for `slope`'s `point_at`.
    pub point: DVec3,
    /// The direction of the ray that hit it, for `aoi`.
    pub direction: DVec3,
}

thread_local! {
    /// The shaded surface; None outside surface shading.
    static SURFACE: Cell<Option<Surface>> = const { Cell::new(None) };
}

thread_local! {
    /// The shaded surface's uv coordinates, for `uv_mapping`; None where the
    /// surface has none.
    static SURFACE_UV: Cell<Option<[f64; 2]>> = const { Cell::new(None) };
}

/// Sets the uv coordinates `uv_mapping` reads; returns the previous ones,
/// to restore after the surface is shaded (reflections shade others).
pub fn set_surface_uv(uv: Option<[f64; 2]>) -> Option<[f64; 2]> {
    SURFACE_UV.with(|s| s.replace(uv))
}

/// The point `uv_mapping` evaluates its entry at: `<u, v, 0>` of the
/// shaded surface (the origin without one).
pub fn uv_point() -> DVec3 {
    let [u, v] = SURFACE_UV.with(|s| s.get()).unwrap_or([0.0, 0.0]);
    DVec3::new(u, v, 0.0)
}

/// Sets (or clears) the surface that `slope` and `aoi` patterns read while
/// a layer's pigment is evaluated, as POV-Ray hands patterns the
/// intersection and the ray.
pub fn set_surface(surface: Option<Surface>) {
    SURFACE.with(|s| s.set(surface));
}

/// `slope`: 0 without a surface.
fn slope(sl: &rovray_scene::Slope, p: DVec3) -> f64 {
    let Some(Surface { normal: n, point, .. }) = SURFACE.with(|s| s.get()) else {
        return 0.0;
    };
    let wrap = |v: f64| if v < 0.0 { 1.0 + v % 1.0 } else { v % 1.0 };
    let dir = if sl.point_at {
        (sl.direction - point).normalize_or_zero()
    } else {
        sl.direction
    };
    let mut s = n.dot(dir).clamp(-1.0, 1.0);
    s = s.asin() / std::f64::consts::PI * 2.0;
    s = (s + 1.0) * 0.5;
    if sl.range.1 != 0.0 {
        s = (s - sl.range.0) / sl.range.1;
    }
    let Some((a, (lo, width))) = sl.altitude else {
        return if s == 1.0 { 1.0 - EPS } else { wrap(s) };
    };
    let mut h = p.dot(a);
    if width != 0.0 {
        h = (h - lo) / width;
    }
    let w = sl.weights.0 * s + sl.weights.1 * h;
    if w - 1.0 < EPS && w >= 1.0 {
        w - EPS
    } else {
        wrap(w)
    }
}

/// The raw pattern function at pattern-space point `p`.
pub fn raw(ctx: &PatternContext, pattern: &Pattern, p: DVec3) -> f64 {
    let gen = ctx.generator(pattern);
    match &pattern.kind {
        PatternKind::Plain | PatternKind::Average | PatternKind::UvMapping | PatternKind::MaterialMap(_) => 0.0,
        PatternKind::Function(f) => {
            let v = crate::function::call(f, &[p.x, p.y, p.z], ctx)[0];
            if v > 1.0 {
                v % 1.0
            } else {
                v
            }
        }
        PatternKind::ImagePattern(m) => crate::image_map::pattern_value(m, p),
        PatternKind::ImageMap(m) => crate::image_map::pattern_value(m, p),
        PatternKind::BumpMap(_) | PatternKind::Facets(_) => 0.0,
        PatternKind::PigmentPattern(pigment) => {
            let c = crate::pigment::evaluate(ctx, pigment, p);
            (0.297 * c.r as f64 + 0.589 * c.g as f64 + 0.114 * c.b as f64) as f32 as f64
        }
        PatternKind::Checker => {
            let k = (p.x + EPS).floor() + (p.y + EPS).floor() + (p.z + EPS).floor();
            if (k as i64).rem_euclid(2) == 1 {
                1.0
            } else {
                0.0
            }
        }
        PatternKind::Hexagon => hexagon(p),
        PatternKind::Square => square(p),
        PatternKind::Triangular => triangular(p),
        PatternKind::Cubic => cubic(p),
        PatternKind::Tiling(n) => crate::tiling::value(*n, p.x, p.z),
        PatternKind::Brick { size, mortar } => brick(p, *size, *mortar),
        PatternKind::Gradient(g) => {
            let s = p.dot(*g);
            if s > 1.0 {
                s % 1.0
            } else {
                s
            }
        }
        PatternKind::Radial => {
            if p.x.abs() < 0.001 && p.z.abs() < 0.001 {
                0.25
            } else {
                0.25 + (p.x.atan2(p.z) + std::f64::consts::PI) / std::f64::consts::TAU
            }
        }
        PatternKind::Onion => p.length() % 1.0,
        PatternKind::Leopard => {
            let s = (p.x.sin() + p.y.sin() + p.z.sin()) / 3.0;
            s * s
        }
        PatternKind::Spherical => clipd(p.length()),
        PatternKind::Boxed => clipd(p.x.abs().max(p.y.abs()).max(p.z.abs())),
        PatternKind::Cylindrical => clipd((p.x * p.x + p.z * p.z).sqrt()),
        PatternKind::Planar => clipd(p.y.abs()),
        PatternKind::Bozo | PatternKind::Spotted | PatternKind::Bumps => noise(p, gen),
        PatternKind::Dents => noise(p, gen).powi(3),
        PatternKind::Wrinkles => {
            let c = |n: f64| if gen > 1 { (2.0 * n - 0.5).clamp(0.0, 1.0) } else { n };
            let mut sum = c(noise(p, gen));
            let (mut scale, mut weight) = (2.0, 0.5);
            for _ in 1..10 {
                sum += weight * c(noise(p * scale, gen));
                scale *= 2.0;
                weight *= 0.5;
            }
            sum / 2.0
        }
        PatternKind::Granite => {
            let mut sum = 0.0;
            let mut freq = 1.0;
            for _ in 0..6 {
                let n = noise(p * (4.0 * freq), gen);
                let t = if gen > 1 {
                    (1.0 - 2.0 * n).abs().min(0.5)
                } else {
                    (0.5 - n).abs()
                };
                sum += t / freq;
                freq *= 2.0;
            }
            sum
        }
        PatternKind::Marble => match &pattern.turbulence {
            Some(t) => p.x + t.amount.x * turbulence(p, t, gen),
            None => p.x,
        },
        PatternKind::Wood => {
            let (qx, qy) = match &pattern.turbulence {
                Some(t) => {
                    let d = dturbulence(p, t);
                    (
                        p.x + cycloidal((p.x + d.x) * t.amount.x),
                        p.y + cycloidal((p.y + d.y) * t.amount.y),
                    )
                }
                None => (p.x, p.y),
            };
            (qx * qx + qy * qy).sqrt()
        }
        PatternKind::Agate(agate_turb) => {
            let t = pattern.turbulence.unwrap_or_default();
            let n = 0.5 * (cycloidal(1.3 * agate_turb * turbulence(p, &t, gen) + 1.1 * p.z) + 1.0);
            if n < 0.0 {
                0.0
            } else {
                n.min(1.0).powf(0.77)
            }
        }
        PatternKind::Crackle(c) => crackle(p, c, gen),
        PatternKind::Cells => {
            let u = random_table();
            u[hash3d(
                (p.x + EPS).floor() as i64,
                (p.y + EPS).floor() as i64,
                (p.z + EPS).floor() as i64,
            ) % u.len()]
        }
        PatternKind::Ripples => {
            let n = ctx.wave_sources.len().max(1) as f64;
            let (f, phase) = (pattern.frequency as f64, pattern.phase as f64);
            let sum: f64 = ctx
                .wave_sources
                .iter()
                .map(|(s, _)| {
                    let mut d = (p - *s).length();
                    if d == 0.0 {
                        d = 1.0;
                    }
                    cycloidal(d * f + phase)
                })
                .sum();
            0.5 * (1.0 + sum / n)
        }
        PatternKind::Waves => {
            let n = ctx.wave_sources.len().max(1) as f64;
            let (f, phase) = (pattern.frequency as f64, pattern.phase as f64);
            let sum: f64 = ctx
                .wave_sources
                .iter()
                .map(|(s, fi)| {
                    let mut d = (p - *s).length();
                    if d == 0.0 {
                        d = 1.0;
                    }
                    cycloidal(d * f * fi + phase) / fi
                })
                .sum();
            0.2 * (2.5 + sum / n)
        }
        PatternKind::Quilted(c0, c1) => {
            let q = DVec3::new(frac_floor(p.x) - 0.5, frac_floor(p.y) - 0.5, frac_floor(p.z) - 0.5);
            let t = q.length();
            let t = quilt_cubic(t, *c0, *c1);
            (q.x.abs() + q.y.abs() + q.z.abs()) * t / 3.0
        }
        PatternKind::Spiral1(arms) | PatternKind::Spiral2(arms) => {
            // A classic turbulence both moves the point (warp_point) and adds here.
            let turb = pattern
                .turbulence
                .as_ref()
                .map_or(0.0, |t| t.amount.x * turbulence(p, t, gen));
            let rad = (p.x * p.x + p.y * p.y).sqrt();
            let phi = if rad == 0.0 {
                0.0
            } else if p.x < 0.0 {
                3.0 * std::f64::consts::FRAC_PI_2 - (p.y / rad).asin()
            } else {
                std::f64::consts::FRAC_PI_2 + (p.y / rad).asin()
            };
            let s = p.z + rad + *arms as f64 * phi / std::f64::consts::TAU + turb;
            if matches!(pattern.kind, PatternKind::Spiral1(_)) {
                s
            } else {
                wave(Wave::Triangle, rad) + wave(Wave::Triangle, s)
            }
        }
        PatternKind::Fractal(f) => crate::fractal::value(f, p.x, p.y),
        PatternKind::Slope(sl) => slope(sl, p),
        PatternKind::Aoi => match SURFACE.with(|s| s.get()) {
            Some(s) => {
                let cos = s.normal.normalize_or_zero().dot(s.direction.normalize_or_zero());
                cos.clamp(-1.0, 1.0).acos() / std::f64::consts::PI
            }
            None => 0.0,
        },
        PatternKind::Object(o) => {
            if crate::object_pattern::contains(o, p) {
                1.0
            } else {
                0.0
            }
        }
        PatternKind::DensityFile(g) => density(g, p),
    }
}

/// The quilted pattern's cubic blend.
pub fn quilt_cubic(t: f64, c0: f64, c1: f64) -> f64 {
    let it = 1.0 - t;
    (t * t * t + 3.0 * t * it * it * c0 + 3.0 * t * t * it * c1) * 1.154700538
}

/// `square`: the parities of the unit cell's x and z.
fn square(p: DVec3) -> f64 {
    let odd = |v: f64| (v.floor() as i64) & 1 == 1;
    match (odd(p.x), odd(p.z)) {
        (false, false) => 0.0,
        (false, true) => 1.0,
        (true, true) => 2.0,
        (true, false) => 3.0,
    }
}

/// `triangular`: six colours around each vertex of a unit triangle grid.
fn triangular(p: DVec3) -> f64 {
    const SQRT3: f64 = 1.7320508075688772;
    let xs = p.x - 3.0 * (p.x / 3.0).floor();
    let mut zs = p.z - SQRT3 * (p.z / SQRT3).floor();
    // Three unit columns, each with a lower half and a mirrored upper half.
    let column = xs.floor();
    let u = xs - column;
    let upper = zs >= SQRT3 / 2.0;
    if upper {
        zs = SQRT3 - zs;
    }
    let rest = 1.0 - u;
    let corner = if u != 0.0 && rest != 0.0 {
        match ((zs / u) < SQRT3, (zs / rest) < SQRT3) {
            (true, true) => 0.0,
            (false, true) => 1.0,
            (true, false) => 3.0,
            (false, false) => 0.0,
        }
    } else {
        1.0
    };
    let shift = 2.0 * column;
    let v = if (corner as i32) & 1 == 1 {
        (corner + shift) % 6.0
    } else {
        (6.0 + corner - shift) % 6.0
    };
    if upper {
        5.0 - v
    } else {
        v
    }
}

/// `cubic`: which of the six axis pyramids holds the point.
fn cubic(p: DVec3) -> f64 {
    let a = p.abs();
    if p.x >= 0.0 && p.x >= a.y && p.x >= a.z {
        0.0
    } else if p.y >= 0.0 && p.y >= a.x && p.y >= a.z {
        1.0
    } else if p.z >= 0.0 && p.z >= a.x && p.z >= a.y {
        2.0
    } else if p.x < 0.0 && p.x <= -a.y && p.x <= -a.z {
        3.0
    } else if p.y < 0.0 && p.y <= -a.x && p.y <= -a.z {
        4.0
    } else {
        5.0
    }
}

fn hexagon(p: DVec3) -> f64 {
    let x = p.x.abs();
    let z = if p.z >= 0.0 { p.z } else { 5.196152424 - p.z.abs() };
    let modulo6 = |a: f64| a - (a / 6.0).floor() * 6.0;
    let xs = modulo6(x / 0.5);
    let zs = modulo6(z / 0.866025404);
    let xm = (xs.floor() as i64).rem_euclid(6);
    let zm = (zs.floor() as i64).rem_euclid(6);
    match xm {
        0 | 5 => match zm {
            0 | 5 => 0.0,
            1 | 2 => 1.0,
            _ => 2.0,
        },
        2 | 3 => match zm {
            0 | 1 => 2.0,
            2 | 3 => 0.0,
            _ => 1.0,
        },
        _ => {
            let mut xl = xs - xm as f64;
            let zl = zs - zm as f64;
            if (xm + zm) % 2 == 1 {
                xl = 1.0 - xl;
            }
            if xl == 0.0 {
                xl = 0.0001;
            }
            if zl / xl < 1.0 {
                match zm {
                    0 | 3 => 0.0,
                    2 | 5 => 1.0,
                    _ => 2.0,
                }
            } else {
                match zm {
                    0 | 3 => 2.0,
                    2 | 5 => 0.0,
                    _ => 1.0,
                }
            }
        }
    }
}

fn brick(p: DVec3, size: DVec3, mortar: f64) -> f64 {
    let fr = |a: f64| {
        let f = a - a.trunc();
        if f < 0.0 {
            f + 1.0
        } else {
            f
        }
    };
    let f = mortar + 1e-10;
    let (x, y, z) = (p.x + f, p.y + f, p.z + f);
    let (mw, mh, md) = (mortar / size.x, mortar / size.y, mortar / size.z);
    if fr(y / size.y) <= mh {
        return 0.0;
    }
    let b = fr(y / (2.0 * size.y));
    if (fr(x / size.x) <= mw && b <= 0.5)
        || (fr(x / size.x + 0.5) <= mw && b > 0.5)
        || (fr(z / size.z) <= md && b > 0.5)
        || (fr(z / size.z + 0.5) <= md && b <= 0.5)
    {
        return 0.0;
    }
    1.0
}

fn crackle(p: DVec3, c: &Crackle, gen: u8) -> f64 {
    let u = random_table();
    let cell = |v: f64| (v - EPS).floor() as i64;
    let (cx, cy, cz) = (cell(p.x), cell(p.y), cell(p.z));
    let mut best = [f64::INFINITY; 3];
    let mut closest = DVec3::ZERO;
    for dx in -2i64..=2 {
        for dy in -2i64..=2 {
            for dz in -2i64..=2 {
                if [dx, dy, dz].iter().filter(|d| d.abs() == 2).count() > 1 {
                    continue;
                }
                let (i, j, k) = (cx + dx, cy + dy, cz + dz);
                let s = hash3d(i & 4095, j & 4095, k & 4095);
                let pt = DVec3::new(
                    i as f64 + u[s % 32768],
                    j as f64 + u[(s + 1) % 32768],
                    k as f64 + u[(s + 2) % 32768],
                );
                let d = pt - p;
                let dist = if c.metric == 2.0 {
                    d.length_squared()
                } else if c.metric == 1.0 {
                    d.x.abs() + d.y.abs() + d.z.abs()
                } else {
                    d.x.abs().powf(c.metric) + d.y.abs().powf(c.metric) + d.z.abs().powf(c.metric)
                };
                if dist < best[0] {
                    best = [dist, best[0], best[1]];
                    closest = pt;
                } else if dist < best[1] {
                    best = [best[0], dist, best[1]];
                } else if dist < best[2] {
                    best[2] = dist;
                }
            }
        }
    }
    if c.solid {
        return noise(closest, gen).clamp(0.0, 1.0);
    }
    let offset = if c.metric == 2.0 {
        c.offset * c.offset
    } else if c.metric == 1.0 {
        c.offset
    } else {
        c.offset.powf(c.metric)
    };
    let d = best.map(|m| {
        let m = m + offset;
        if c.metric == 2.0 {
            m.sqrt()
        } else if c.metric == 1.0 {
            m
        } else {
            m.powf(1.0 / c.metric)
        }
    });
    (c.form.x * d[0] + c.form.y * d[1] + c.form.z * d[2]).clamp(0.0, 1.0)
}

/// `density_file`: the voxel value at `p` in the unit cube (0 outside).
fn density(g: &rovray_scene::DensityGrid, p: DVec3) -> f64 {
    if !(0.0..1.0).contains(&p.x) || !(0.0..1.0).contains(&p.y) || !(0.0..1.0).contains(&p.z) {
        return 0.0;
    }
    let [sx, sy, sz] = g.size;
    let at = |x: usize, y: usize, z: usize| g.values[(z * sy + y) * sx + x];
    match g.interpolate {
        1 => {
            let axis = |v: f64, s: usize| {
                let vv = v * s as f64;
                let i = vv as usize;
                (i, (i + 1) % s, vv - vv.floor())
            };
            let (x1, x2, fx) = axis(p.x, sx);
            let (y1, y2, fy) = axis(p.y, sy);
            let (z1, z2, fz) = axis(p.z, sz);
            let lerp = |a: f64, b: f64, t: f64| a * (1.0 - t) + b * t;
            let y_lo = lerp(
                lerp(at(x1, y1, z1), at(x2, y1, z1), fx),
                lerp(at(x1, y2, z1), at(x2, y2, z1), fx),
                fy,
            );
            let y_hi = lerp(
                lerp(at(x1, y1, z2), at(x2, y1, z2), fx),
                lerp(at(x1, y2, z2), at(x2, y2, z2), fx),
                fy,
            );
            lerp(y_lo, y_hi, fz)
        }
        _ => at(
            (p.x * sx as f64) as usize,
            (p.y * sy as f64) as usize,
            (p.z * sz as f64) as usize,
        ),
    }
}
