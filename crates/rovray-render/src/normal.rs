//! Normal perturbation (`normal { }`) as POV-Ray computes it: the normal is
//! carried into pattern space, perturbed by the pattern's own normal
//! function or by its gradient sampled at four tetrahedral points, carried
//! back and normalised.

use crate::noise::{dnoise, noise};
use crate::pattern::{cycloidal, quilt_cubic, raw, shaped, warp_point, PatternContext};
use crate::pigment::search_f64;
use glam::DVec3;
use rovray_scene::{BlendMap, Normal, NormalMap, PatternKind, Warp};

/// The four sample directions of the gradient estimate.
const PYRAMID: [DVec3; 4] = [
    DVec3::new(0.942809041, -0.333333333, 0.0),
    DVec3::new(-0.471404521, -0.333333333, 0.816496581),
    DVec3::new(-0.471404521, -0.333333333, -0.816496581),
    DVec3::new(0.0, 1.0, 0.0),
];

/// The perturbed unit normal at world point `p` for unit normal `n`.
pub fn perturb(ctx: &PatternContext, normal: &Normal, p: DVec3, n: DVec3) -> DVec3 {
    let pattern = &normal.pattern;
    match &pattern.kind {
        PatternKind::Plain => return n,
        // The entry perturbs the normal at <u, v, 0>, without warps.
        PatternKind::UvMapping => {
            return match &normal.map {
                Some(NormalMap::Normals(map)) if !map.entries.is_empty() => {
                    perturb(ctx, &map.entries[0].1, crate::pattern::uv_point(), n).normalize()
                }
                _ => n,
            }
        }
        _ => {}
    }
    let mut np = n;
    for w in &pattern.warps {
        if let Warp::Transform(t) = w {
            np = t.inverse_normal(np);
            if !normal.no_bump_scale {
                np = np.normalize();
            }
        }
    }
    let q = warp_point(pattern, p);
    let a = normal.amount as f64;
    let gen = pattern.noise_generator.unwrap_or(ctx.noise_generator);
    let slopes = match &normal.map {
        Some(NormalMap::Normals(map)) => {
            np = blend_normals(ctx, normal, map, q, np);
            return unwarp(pattern, np);
        }
        Some(NormalMap::Slopes(map)) => Some(map),
        None => None,
    };
    match &pattern.kind {
        PatternKind::Bumps => np += dnoise(q) * a,
        PatternKind::BumpMap(m) => np = crate::image_map::bump(m, q, np, a),
        PatternKind::Dents => np += dnoise(q) * (a * noise(q, gen).powi(3)),
        PatternKind::Wrinkles => {
            let mut sum = DVec3::ZERO;
            let mut scale = 1.0;
            for _ in 0..10 {
                sum += (dnoise(q * scale) / scale).abs();
                scale *= 2.0;
            }
            np += sum * a;
        }
        PatternKind::Ripples | PatternKind::Waves => {
            let count = ctx.wave_sources.len().max(1) as f64;
            let (f, phase) = (pattern.frequency as f64, pattern.phase as f64);
            for (s, fi) in &ctx.wave_sources {
                let d = q - *s;
                let len = d.length();
                if len == 0.0 {
                    continue;
                }
                let k = if matches!(pattern.kind, PatternKind::Ripples) {
                    a * cycloidal(len * f + phase)
                } else {
                    a * cycloidal(len * f * fi + phase) / fi
                };
                np += d * (k / (count * len));
            }
        }
        PatternKind::Quilted(c0, c1) => {
            let frac = |c: f64| {
                let f = if c >= 0.0 { c.floor() } else { -(-c).floor() - 1.0 };
                c - f
            };
            let v = DVec3::new(frac(q.x) - 0.5, frac(q.y) - 0.5, frac(q.z) - 0.5);
            let t = quilt_cubic(v.length(), *c0, *c1);
            np += v * (a * t);
        }
        _ => {
            let delta = normal.accuracy as f64;
            let k = (a * -5.0) * (0.02 / delta);
            for dir in PYRAMID {
                let v = shaped(pattern, raw(ctx, pattern, q + dir * delta));
                let h = slopes.map_or(v, |m| slope_height(m, v));
                np += dir * (h * k);
            }
        }
    }
    unwarp(pattern, np)
}

/// The normal carried back from pattern space and normalised.
fn unwarp(pattern: &rovray_scene::Pattern, mut np: DVec3) -> DVec3 {
    for w in pattern.warps.iter().rev() {
        if let Warp::Transform(t) = w {
            np = t.normal(np);
        }
    }
    np.normalize()
}

/// `normal_map`: the two entries around the pattern value perturb the
/// normal at the pattern point `q`, mixed linearly; `average` mixes all
/// entries by their weights.
fn blend_normals(ctx: &PatternContext, normal: &Normal, map: &BlendMap<Normal>, q: DVec3, np: DVec3) -> DVec3 {
    let pattern = &normal.pattern;
    if pattern.kind == PatternKind::Average {
        let mut sum = DVec3::ZERO;
        let mut total = 0.0f32;
        for (w, child) in &map.entries {
            sum += perturb(ctx, child, q, np) * *w as f64;
            total += *w;
        }
        return sum * (1.0 / total as f64);
    }
    let v = shaped(pattern, raw(ctx, pattern, q));
    let (prev, cur, t) = search_f64(map, v);
    let n_cur = perturb(ctx, &map.entries[cur].1, q, np);
    if prev == cur {
        return n_cur;
    }
    let n_prev = perturb(ctx, &map.entries[prev].1, q, np);
    n_prev * (1.0 - t) + n_cur * t
}

/// `slope_map`: a pattern value turned into a height by the Hermite
/// curve through the entries' heights and slopes (slopes not scaled by
/// the interval).
fn slope_height(map: &BlendMap<[f64; 2]>, v: f64) -> f64 {
    let (prev, cur, t) = search_f64(map, v);
    let [h2, s2] = map.entries[cur].1;
    if prev == cur {
        return h2;
    }
    let [h1, s1] = map.entries[prev].1;
    let mut r = t * t * t * (s1 + s2 + 2.0 * (h1 - h2));
    r += -t * t * (2.0 * s1 + s2 + 3.0 * (h1 - h2));
    r += t * s1 + h1;
    r
}

/// [`perturb`] for a layer inside texture maps: the normal is carried into
/// the space of each enclosing map pattern (`warps`, outermost first),
/// perturbed at pattern point `q`, and carried back.
pub fn perturb_warped(
    ctx: &PatternContext,
    normal: &Normal,
    q: DVec3,
    n: DVec3,
    warps: &[&rovray_scene::Pattern],
) -> DVec3 {
    if warps.is_empty() {
        return perturb(ctx, normal, q, n);
    }
    let mut m = n;
    for pattern in warps {
        for w in &pattern.warps {
            if let Warp::Transform(t) = w {
                m = t.inverse_normal(m);
            }
        }
        m = m.normalize();
    }
    let mut m = perturb(ctx, normal, q, m);
    for pattern in warps.iter().rev() {
        for w in pattern.warps.iter().rev() {
            if let Warp::Transform(t) = w {
                m = t.normal(m);
            }
        }
        m = m.normalize();
    }
    m
}
