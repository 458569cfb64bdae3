//! The SDL's `spline { … }` values: keyed vectors interpolated as POV-Ray
//! 3.7 interpolates them, used by spline calls `S(t)` in scene expressions
//! and by `function { spline { … } }`.

/// How a spline interpolates between its keys.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum SplineInterpolation {
    /// `linear_spline` (the default).
    #[default]
    Linear,
    /// `quadratic_spline`: a parabola through three neighbouring keys.
    Quadratic,
    /// `cubic_spline`: Catmull-Rom, defined from the second key to the
    /// next-to-last.
    CatmullRom,
    /// `natural_spline`: a natural cubic spline through all keys.
    Natural,
}

/// One key of a spline.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SplineEntry {
    /// The parameter value.
    pub key: f64,
    /// The value at the key (all five components are interpolated).
    pub value: [f64; 5],
}

/// A spline: entries sorted by key, the interpolation, and the number of
/// components a call returns.
#[derive(Clone, Debug, PartialEq)]
pub struct Spline {
    /// Interpolation type.
    pub kind: SplineInterpolation,
    /// Entries in increasing key order, keys distinct.
    entries: Vec<SplineEntry>,
    /// Components of the result (2 to 5): the largest entry size.
    pub terms: u8,
    /// Second derivatives per entry and component for `natural_spline`.
    natural: Vec<[f64; 5]>,
}

impl Spline {
    /// An empty spline of `kind` returning `terms` components.
    pub fn new(kind: SplineInterpolation, terms: u8) -> Self {
        Spline {
            kind,
            entries: Vec::new(),
            terms,
            natural: Vec::new(),
        }
    }

    /// The entries in key order.
    pub fn entries(&self) -> &[SplineEntry] {
        &self.entries
    }

    /// Adds an entry in key order. A key already present gets the new value,
    /// except a key equal to the largest one, which POV-Ray 3.7 drops.
    pub fn insert(&mut self, key: f64, value: [f64; 5]) {
        let i = self.segment_end(key);
        if i < self.entries.len() && self.entries[i].key == key {
            self.entries[i].value = value;
        } else if !(i == self.entries.len() && self.entries.last().is_some_and(|e| e.key == key)) {
            self.entries.insert(i, SplineEntry { key, value });
        }
        self.natural.clear();
    }

    /// The same entries under another interpolation.
    pub fn with_kind(&self, kind: SplineInterpolation) -> Self {
        let mut s = self.clone();
        s.kind = kind;
        s.prepare();
        s
    }

    /// Computes what evaluation needs (natural-spline coefficients); call
    /// after the last `insert`.
    pub fn prepare(&mut self) {
        self.natural = if self.kind == SplineInterpolation::Natural && self.entries.len() > 1 {
            natural_coefficients(&self.entries)
        } else {
            Vec::new()
        };
    }

    /// The index of the first entry whose key exceeds `t` (0 when `t` is at
    /// or before the first key, the entry count when at or after the last).
    fn segment_end(&self, t: f64) -> usize {
        let e = &self.entries;
        match (e.first(), e.last()) {
            (None, _) | (_, None) => 0,
            (Some(f), _) if t <= f.key => 0,
            (_, Some(l)) if t >= l.key => e.len(),
            _ => e.partition_point(|x| x.key < t),
        }
    }

    /// The spline's value at `t`; components past `terms` are meaningless.
    pub fn eval(&self, t: f64) -> [f64; 5] {
        let e = &self.entries;
        let n = e.len();
        if n == 0 {
            return [0.0; 5];
        }
        if n == 1 {
            return e[0].value;
        }
        let i = self.segment_end(t);
        let mut v = [0.0; 5];
        for (k, out) in v.iter_mut().enumerate() {
            *out = match self.kind {
                SplineInterpolation::CatmullRom => {
                    if n == 2 {
                        (e[0].value[k] + e[1].value[k]) / 2.0
                    } else if i < 2 {
                        e[1].value[k]
                    } else if i >= n - 1 {
                        e[n - 2].value[k]
                    } else {
                        catmull_rom(e, i - 1, k, t)
                    }
                }
                _ if i == 0 => e[0].value[k],
                _ if i >= n => e[n - 1].value[k],
                SplineInterpolation::Linear => linear(e, i - 1, k, t),
                SplineInterpolation::Quadratic if n == 2 => linear(e, i - 1, k, t),
                SplineInterpolation::Quadratic => quadratic(e, if i > 1 { i - 1 } else { i }, k, t),
                SplineInterpolation::Natural => self.natural_at(i - 1, k, t),
            };
        }
        v
    }

    fn natural_at(&self, i: usize, k: usize, t: f64) -> f64 {
        let e = &self.entries;
        let (c0, c1) = match (self.natural.get(i), self.natural.get(i + 1)) {
            (Some(a), Some(b)) => (a[k], b[k]),
            _ => (0.0, 0.0),
        };
        let h = e[i + 1].key - e[i].key;
        let d = t - e[i].key;
        let inner = c0 / 2.0 + d * (c1 - c0) / (6.0 * h);
        let slope = -(h / 6.0) * (c1 + 2.0 * c0) + (e[i + 1].value[k] - e[i].value[k]) / h + d * inner;
        e[i].value[k] + d * slope
    }
}

/// Straight line between entries `i` and `i + 1`.
fn linear(e: &[SplineEntry], i: usize, k: usize, t: f64) -> f64 {
    let (p1, p2) = (e[i].key, e[i + 1].key);
    let (v1, v2) = (e[i].value[k], e[i + 1].value[k]);
    (t - p1) * (v2 - v1) / (p2 - p1) + v1
}

/// The parabola through entries `i - 1`, `i` and `i + 1`, as a·t² + b·t + c.
fn quadratic(e: &[SplineEntry], i: usize, k: usize, t: f64) -> f64 {
    let (p1, p2, p3) = (e[i - 1].key, e[i].key, e[i + 1].key);
    let (v1, v2, v3) = (e[i - 1].value[k], e[i].value[k], e[i + 1].value[k]);
    let n = (p2 - p1) * (p3 - p1) * (p3 - p2);
    let a = (-p2 * v1 + p3 * v1 + p1 * v2 - p3 * v2 - p1 * v3 + p2 * v3) / n;
    let b = (p2 * p2 * v1 - p3 * p3 * v1 - p1 * p1 * v2 + p3 * p3 * v2 + p1 * p1 * v3 - p2 * p2 * v3) / n;
    let c = (-p2 * p2 * p3 * v1 + p2 * p3 * p3 * v1 + p1 * p1 * p3 * v2 - p1 * p3 * p3 * v2 - p1 * p1 * p2 * v3
        + p1 * p2 * p2 * v3)
        / n;
    (a * t + b) * t + c
}

/// Hermite segment from entry `i` to `i + 1` with Catmull-Rom tangents
/// (averaged neighbouring slopes scaled to the segment).
fn catmull_rom(e: &[SplineEntry], i: usize, k: usize, t: f64) -> f64 {
    let dt = e[i + 1].key - e[i].key;
    let u = (t - e[i].key) / dt;
    let slope = |a: usize| (e[a + 1].value[k] - e[a].value[k]) / (e[a + 1].key - e[a].key);
    let dp0 = (slope(i - 1) + slope(i)) / 2.0 * dt;
    let dp1 = (slope(i + 1) + slope(i)) / 2.0 * dt;
    let (u2, u3) = (u * u, u * u * u);
    e[i].value[k] * (2.0 * u3 - 3.0 * u2 + 1.0)
        + e[i + 1].value[k] * (3.0 * u2 - 2.0 * u3)
        + dp0 * (u3 - 2.0 * u2 + u)
        + dp1 * (u3 - u2)
}

/// Second derivatives of the natural cubic spline through `e` (zero at both
/// ends), per entry and component.
fn natural_coefficients(e: &[SplineEntry]) -> Vec<[f64; 5]> {
    let columns: Vec<Vec<f64>> = (0..5).map(|k| natural_component(e, k)).collect();
    (0..e.len()).map(|i| std::array::from_fn(|k| columns[k][i])).collect()
}

/// Second derivatives of component `k`, by forward elimination of the
/// tridiagonal system and back substitution.
fn natural_component(e: &[SplineEntry], k: usize) -> Vec<f64> {
    let n = e.len();
    let mut c = vec![0.0; n];
    if n < 3 {
        return c;
    }
    let h: Vec<f64> = e.windows(2).map(|w| w[1].key - w[0].key).collect();
    let b: Vec<f64> = e
        .windows(2)
        .zip(&h)
        .map(|(w, h)| (w[1].value[k] - w[0].value[k]) / h)
        .collect();
    let mut u = vec![0.0; n];
    let mut v = vec![0.0; n];
    u[1] = 2.0 * (h[0] + h[1]);
    v[1] = 6.0 * (b[1] - b[0]);
    for i in 2..n - 1 {
        u[i] = 2.0 * (h[i] + h[i - 1]) - h[i - 1] * h[i - 1] / u[i - 1];
        v[i] = 6.0 * (b[i] - b[i - 1]) - h[i - 1] * v[i - 1] / u[i - 1];
    }
    for i in (1..n - 1).rev() {
        c[i] = (v[i] - h[i] * c[i + 1]) / u[i];
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spline(kind: SplineInterpolation, keys: &[(f64, [f64; 3])]) -> Spline {
        let mut s = Spline::new(kind, 3);
        for (k, v) in keys {
            s.insert(*k, [v[0], v[1], v[2], 0.0, 0.0]);
        }
        s.prepare();
        s
    }

    const KEYS: [(f64, [f64; 3]); 5] = [
        (0.0, [0.0, 0.0, 0.0]),
        (1.0, [1.0, 2.0, 3.0]),
        (2.0, [4.0, 1.0, 0.0]),
        (3.0, [2.0, 2.0, 2.0]),
        (5.0, [0.0, 1.0, 7.0]),
    ];

    fn close(a: [f64; 5], b: [f64; 3]) {
        for k in 0..3 {
            assert!((a[k] - b[k]).abs() < 1e-12, "{a:?} vs {b:?}");
        }
    }

    // Reference values printed by POV-Ray 3.7.0.10 with vstr(…, 0, 17).
    #[test]
    #[allow(clippy::excessive_precision)]
    fn matches_povray_values() {
        let c = spline(SplineInterpolation::CatmullRom, &KEYS);
        close(c.eval(1.1), [1.2415, 2.0125, 2.9205]);
        close(c.eval(2.5), [3.25, 1.46875, 0.65625]);
        close(c.eval(-1.0), [1.0, 2.0, 3.0]);
        close(c.eval(3.9), [2.0, 2.0, 2.0]);
        let n = spline(SplineInterpolation::Natural, &KEYS);
        close(
            n.eval(0.4),
            [0.09916279069767436, 1.12232558139534855, 1.85441860465116215],
        );
        close(
            n.eval(3.9),
            [0.43980813953488340, 2.14774127906976720, 4.58009593023255857],
        );
        let q = spline(SplineInterpolation::Quadratic, &KEYS);
        close(q.eval(0.4), [0.16, 1.16, 1.92]);
        close(
            q.eval(4.6),
            [0.18666666666666742, 1.51999999999999957, 5.89333333333333620],
        );
        let l = spline(SplineInterpolation::Linear, &KEYS);
        close(l.eval(3.9), [1.1, 1.55, 4.25]);
        close(l.eval(6.0), [0.0, 1.0, 7.0]);
    }

    #[test]
    fn keys_sort_and_the_largest_key_is_not_replaced() {
        let mut s = Spline::new(SplineInterpolation::Linear, 2);
        for (k, v) in [(0.0, 1.0), (1.0, 2.0), (1.0, 5.0), (0.5, 7.0), (0.0, 3.0)] {
            s.insert(k, [v, v, 0.0, 0.0, 0.0]);
        }
        let keys: Vec<f64> = s.entries().iter().map(|e| e.key).collect();
        assert_eq!(keys, [0.0, 0.5, 1.0]);
        assert_eq!(s.eval(1.0)[0], 2.0);
        assert_eq!(s.eval(0.0)[0], 3.0);
        assert_eq!(s.eval(0.75)[0], 4.5);
    }

    #[test]
    fn short_cubic_splines_degrade_as_povray_does() {
        let two = spline(SplineInterpolation::CatmullRom, &KEYS[..2]);
        close(two.eval(0.2), [0.5, 1.0, 1.5]);
        let three = spline(SplineInterpolation::CatmullRom, &KEYS[..3]);
        close(three.eval(1.7), [1.0, 2.0, 3.0]);
    }
}
