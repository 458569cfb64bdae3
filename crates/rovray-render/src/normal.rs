//! Normal perturbation (`normal { }`) as POV-Ray computes it: the normal is
//! carried into pattern space, perturbed by the pattern's own normal
//! function or by its gradient sampled at four tetrahedral points, carried
//! back and normalised.

use crate::noise::{dnoise, noise};
use crate::pattern::{cycloidal, quilt_cubic, raw, shape, warp_point, PatternContext};
use glam::DVec3;
use rovray_scene::{Normal, PatternKind, Warp};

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
    if pattern.kind == PatternKind::Plain {
        return n;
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
            let k = -5.0 * a * 0.02 / delta;
            for dir in PYRAMID {
                let v = shape(pattern, raw(ctx, pattern, q + dir * delta)) as f64;
                np += dir * (v * k);
            }
        }
    }
    for w in pattern.warps.iter().rev() {
        if let Warp::Transform(t) = w {
            np = t.normal(np);
        }
    }
    np.normalize()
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
