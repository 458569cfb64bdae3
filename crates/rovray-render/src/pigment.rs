//! Evaluating pigments at a point: pattern value, frequency/phase, wave
//! shaping and map lookup, as POV-Ray computes them.

use glam::DVec3;
use rovray_scene::{BlendMap, Pattern, PatternKind, Pigment, Rgbft, Warp, Wave};

const EPS: f64 = 1e-10;

/// The pigment's colour at world point `p`.
pub fn evaluate(pigment: &Pigment, p: DVec3) -> Rgbft {
    match pigment {
        Pigment::Solid(c) => *c,
        Pigment::Colours { pattern, map } => {
            let v = pattern_value(pattern, p);
            lookup(map, v, |c| *c)
        }
        Pigment::Pigments { pattern, map } => {
            let v = pattern_value(pattern, p);
            lookup(map, v, |q| evaluate(q, p))
        }
    }
}

/// The pattern value after warps, frequency, phase and wave.
pub fn pattern_value(pattern: &Pattern, p: DVec3) -> f32 {
    let mut q = p;
    for w in &pattern.warps {
        match w {
            Warp::Transform(t) => q = t.inverse_point(q),
        }
    }
    let raw = raw_value(&pattern.kind, q);
    let mut v = raw;
    if pattern.frequency != 0.0 {
        v = (v * pattern.frequency as f64 + pattern.phase as f64) % 1.00001;
    }
    if v < 0.0 {
        v -= v.floor();
    }
    wave(pattern.wave, v) as f32
}

fn raw_value(kind: &PatternKind, p: DVec3) -> f64 {
    match kind {
        PatternKind::Checker => {
            let k = (p.x + EPS).floor() + (p.y + EPS).floor() + (p.z + EPS).floor();
            if (k as i64).rem_euclid(2) == 1 {
                1.0
            } else {
                0.0
            }
        }
        PatternKind::Gradient(g) => {
            let s = p.dot(*g);
            if s > 1.0 {
                s % 1.0
            } else {
                s
            }
        }
    }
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

/// `sin(2π·frac(v))` the way POV-Ray computes it.
fn cycloidal(v: f64) -> f64 {
    if v >= 0.0 {
        ((v - v.floor()) * 50000.0 / 50000.0 * std::f64::consts::TAU).sin()
    } else {
        -((-(v + (-v).floor())) * 50000.0 / 50000.0 * std::f64::consts::TAU).sin()
    }
}

/// Map lookup: entries in written order, linear blend between the two
/// entries that bracket `v`.
fn lookup<T>(map: &BlendMap<T>, v: f32, colour: impl Fn(&T) -> Rgbft) -> Rgbft {
    let e = &map.entries;
    let Some(last) = e.last() else { return Rgbft::default() };
    if v >= last.0 {
        return colour(&last.1);
    }
    let mut prev = 0;
    let mut cur = 0;
    while cur < e.len() && v > e[cur].0 {
        prev = cur;
        cur += 1;
    }
    if cur < e.len() && v == e[cur].0 {
        prev = cur;
    }
    if prev == cur {
        return colour(&e[cur].1);
    }
    let f = (v - e[prev].0) / (e[cur].0 - e[prev].0);
    let a = colour(&e[prev].1).to_array();
    let b = colour(&e[cur].1).to_array();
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

    #[test]
    fn checker_alternates() {
        assert_eq!(raw_value(&PatternKind::Checker, DVec3::new(0.5, 0.5, 0.5)), 0.0);
        assert_eq!(raw_value(&PatternKind::Checker, DVec3::new(1.5, 0.5, 0.5)), 1.0);
        assert_eq!(raw_value(&PatternKind::Checker, DVec3::new(-0.5, 0.5, 0.5)), 1.0);
    }
}
