//! Evaluating pigments at a point: pattern value, then map lookup; maps of
//! pigments are evaluated at the pattern-space point, as in POV-Ray.

use crate::pattern::{value, warp_point, PatternContext};
use glam::DVec3;
use rovray_scene::{BlendMap, PatternKind, Pigment, Rgbft};

/// The pigment's colour at world point `p`.
pub fn evaluate(ctx: &PatternContext, pigment: &Pigment, p: DVec3) -> Rgbft {
    match pigment {
        Pigment::Solid(c) => *c,
        Pigment::Pigments { pattern, map } if pattern.kind == PatternKind::UvMapping => match map.entries.first() {
            Some((_, sub)) => evaluate(ctx, sub, crate::pattern::uv_point()),
            None => Rgbft::default(),
        },
        Pigment::Colours { pattern, map } if pattern.kind == PatternKind::Average => average(map, |c| *c),
        Pigment::Pigments { pattern, map } if pattern.kind == PatternKind::Average => {
            let q = warp_point(pattern, p);
            average(map, |sub| evaluate(ctx, sub, q))
        }
        Pigment::Colours { pattern, map } => {
            let (v, _) = value(ctx, pattern, p);
            lookup(map, v, |c| *c)
        }
        Pigment::Pigments { pattern, map } => {
            let (v, q) = value(ctx, pattern, p);
            lookup(map, v, |sub| evaluate(ctx, sub, q))
        }
        Pigment::Image(pattern) => match &pattern.kind {
            PatternKind::ImageMap(m) => crate::image_map::colour(m, warp_point(pattern, p)),
            _ => Rgbft::default(),
        },
    }
}

/// `average`: the entries mixed by their values (weights).
fn average<T>(map: &BlendMap<T>, colour: impl Fn(&T) -> Rgbft) -> Rgbft {
    let mut sum = [0.0f32; 5];
    let mut total = 0.0f32;
    for (w, e) in &map.entries {
        let c = colour(e).to_array();
        for i in 0..5 {
            sum[i] += *w * c[i];
        }
        total += *w;
    }
    Rgbft::new(
        sum[0] / total,
        sum[1] / total,
        sum[2] / total,
        sum[3] / total,
        sum[4] / total,
    )
}

/// The two map entries that bracket `v` (the same index twice when one
/// entry alone applies) and the blend fraction, as POV-Ray searches maps:
/// entries in written order.
pub fn search<T>(map: &BlendMap<T>, v: f32) -> (usize, usize, f32) {
    let (prev, cur) = bracket(map, v as f64);
    if prev == cur {
        return (cur, cur, 0.0);
    }
    let e = &map.entries;
    (prev, cur, (v - e[prev].0) / (e[cur].0 - e[prev].0))
}

/// [`search`] in double precision (normal and slope maps).
pub fn search_f64<T>(map: &BlendMap<T>, v: f64) -> (usize, usize, f64) {
    let (prev, cur) = bracket(map, v);
    if prev == cur {
        return (cur, cur, 0.0);
    }
    let e = &map.entries;
    (prev, cur, (v - e[prev].0 as f64) / (e[cur].0 as f64 - e[prev].0 as f64))
}

/// The two entries around `v` (the same one twice when it alone applies).
fn bracket<T>(map: &BlendMap<T>, v: f64) -> (usize, usize) {
    let e = &map.entries;
    let last = e.len().saturating_sub(1);
    if e.is_empty() || v >= e[last].0 as f64 {
        return (last, last);
    }
    let mut prev = 0;
    let mut cur = 0;
    while cur < e.len() && v > e[cur].0 as f64 {
        prev = cur;
        cur += 1;
    }
    if v == e[cur].0 as f64 {
        prev = cur;
    }
    (prev, cur)
}

/// Map lookup with a linear blend of the five channels.
pub fn lookup<T>(map: &BlendMap<T>, v: f32, colour: impl Fn(&T) -> Rgbft) -> Rgbft {
    if map.entries.is_empty() {
        return Rgbft::default();
    }
    let (prev, cur, f) = search(map, v);
    if prev == cur {
        return colour(&map.entries[cur].1);
    }
    let a = colour(&map.entries[prev].1).to_array();
    let b = colour(&map.entries[cur].1).to_array();
    let mut out = [0.0f32; 5];
    for i in 0..5 {
        out[i] = a[i] + f * (b[i] - a[i]);
    }
    Rgbft::from_array(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn map(entries: &[(f32, f32)]) -> BlendMap<Rgbft> {
        BlendMap {
            entries: entries
                .iter()
                .map(|&(v, r)| (v, Rgbft::new(r, 0.0, 0.0, 0.0, 0.0)))
                .collect(),
        }
    }

    #[test]
    fn map_lookup_follows_written_order() {
        let m = map(&[(0.2, 1.0), (0.5, 0.0), (0.5, 0.5)]);
        assert_eq!(lookup(&m, 0.1, |c| *c).r, 1.0);
        assert!((lookup(&m, 0.35, |c| *c).r - 0.5).abs() < 1e-6);
        assert_eq!(lookup(&m, 0.5, |c| *c).r, 0.5, "at the last value the last entry wins");
        // An unsorted map: [0.7 white][0.3 black] gives white below 0.3 and black above.
        let m = map(&[(0.7, 1.0), (0.3, 0.0)]);
        assert_eq!(lookup(&m, 0.2, |c| *c).r, 1.0);
        assert_eq!(lookup(&m, 0.5, |c| *c).r, 0.0);
    }
}
