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
        PatternKind::Facets(f) => np = facets(f, q, np),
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

/// The random points of the cells around the last cell `facets` looked
/// at on this thread, with that cell's hash: POV-Ray keeps them from one
/// evaluation to the next and refills them only when the hash changes, so
/// a cell whose hash equals the previous cell's reuses its points. The
/// cache is kept the same way so that those pixels match too.
struct FacetsCells {
    /// The render they belong to (see [`start_render`]).
    render: usize,
    hash: usize,
    points: [DVec3; 81],
}

thread_local! {
    static FACETS_CELLS: std::cell::RefCell<FacetsCells> = const {
        std::cell::RefCell::new(FacetsCells {
            render: 0,
            hash: usize::MAX,
            points: [DVec3::ZERO; 81],
        })
    };
}

/// Counts renders, so each starts with empty `facets` caches, as each
/// POV-Ray render starts with fresh thread data.
static RENDERS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(1);

/// Marks the start of a render: caches of earlier renders are not reused.
pub fn start_render() {
    RENDERS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
}

/// `facets`: the (pattern-space) normal, or with `coords` the point,
/// scaled by 1/size, snaps to the nearest of one random point per unit cell
/// (the cell and its neighbours up to a knight's move away). Without
/// `coords` that point is the new normal; with it, the point's noise
/// gradient, made perpendicular to the normal, tilts the normal.
fn facets(f: &rovray_scene::Facets, q: DVec3, n: DVec3) -> DVec3 {
    const EPSILON: f64 = 1e-10;
    let n = n.normalize();
    let scale = if f.size < 1e-6 { 1e6 } else { 1.0 / f.size };
    let t = if f.coords != 0.0 { q } else { n } * scale;
    let u = crate::noise::random_table();
    let pick = |s: DVec3| {
        let cell = (s - DVec3::splat(EPSILON)).floor();
        let h = crate::noise::hash3d(cell.x as i64, cell.y as i64, cell.z as i64);
        let p = cell + DVec3::new(u[h % u.len()], u[(h + 1) % u.len()], u[(h + 2) % u.len()]);
        (h, p)
    };
    let distance = |d: DVec3| {
        if f.metric == 2.0 {
            d.length_squared()
        } else if f.metric == 1.0 {
            // POV-Ray sums the signed components here.
            d.x + d.y + d.z
        } else {
            d.x.abs().powf(f.metric) + d.y.abs().powf(f.metric) + d.z.abs().powf(f.metric)
        }
    };
    let nearest = FACETS_CELLS.with(|cells| {
        let mut cells = cells.borrow_mut();
        let hash = pick(t).0;
        let render = RENDERS.load(std::sync::atomic::Ordering::Relaxed);
        if hash != cells.hash || render != cells.render {
            cells.render = render;
            let mut i = 0;
            for ax in -2..=2 {
                for ay in -2..=2 {
                    for az in -2..=2 {
                        let far = [ax, ay, az].iter().filter(|a: &&i32| a.abs() == 2).count();
                        if far <= 1 {
                            cells.points[i] = pick(t + DVec3::new(ax as f64, ay as f64, az as f64)).1;
                            i += 1;
                        }
                    }
                }
            }
            cells.hash = hash;
        }
        let mut best = (distance(cells.points[0] - t), cells.points[0]);
        for &c in &cells.points[1..] {
            let d = distance(c - t);
            if d < best.0 {
                best = (d, c);
            }
        }
        best.1
    });
    if f.coords == 0.0 {
        return nearest;
    }
    let pert = dnoise(nearest);
    let along = n * pert.dot(n);
    n + (pert - along) * f.coords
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
