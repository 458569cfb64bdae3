//! POV-Ray 3.7's polynomial root finders: closed-form quadratic, cubic and
//! quartic (Vieta's resolvent-cubic method) and the Sturm-sequence solver,
//! with its constants and its quirks, so edge pixels of tori and polynomial
//! surfaces match. Coefficients are given highest power first.

const SMALL_ENOUGH: f64 = 1e-10;
const RELERROR: f64 = 1e-12;
const MAX_ITERATIONS: usize = 50;
const FUDGE_FACTOR1: f64 = 1e12;
const TWO_M_PI_3: f64 = 2.094_395_102_393_195_4;
const FOUR_M_PI_3: f64 = 4.188_790_204_786_390_8;
/// Upper end of the Sturm search interval.
const MAX_DISTANCE: f64 = 1e7;

/// Most roots a solved polynomial has (POV-Ray's highest order is 35).
const MAX_ROOTS: usize = 36;

/// The real roots of a polynomial, held on the stack so that no ray
/// allocates for them.
#[derive(Clone, Copy, Debug)]
pub struct Roots {
    len: usize,
    values: [f64; MAX_ROOTS],
}

impl Roots {
    /// No roots.
    pub const fn new() -> Self {
        Roots {
            len: 0,
            values: [0.0; MAX_ROOTS],
        }
    }

    /// These roots.
    pub fn of(values: &[f64]) -> Self {
        let mut r = Roots::new();
        for &v in values {
            r.push(v);
        }
        r
    }

    /// Adds a root (beyond the most a polynomial can have, none is added).
    pub fn push(&mut self, v: f64) {
        if self.len < MAX_ROOTS {
            self.values[self.len] = v;
            self.len += 1;
        }
    }
}

impl Default for Roots {
    fn default() -> Self {
        Roots::new()
    }
}

impl std::ops::Deref for Roots {
    type Target = [f64];
    fn deref(&self) -> &[f64] {
        &self.values[..self.len]
    }
}

impl std::ops::DerefMut for Roots {
    fn deref_mut(&mut self) -> &mut [f64] {
        &mut self.values[..self.len]
    }
}

impl IntoIterator for Roots {
    type Item = f64;
    type IntoIter = std::iter::Take<std::array::IntoIter<f64, MAX_ROOTS>>;
    fn into_iter(self) -> Self::IntoIter {
        self.values.into_iter().take(self.len)
    }
}

impl<'a> IntoIterator for &'a Roots {
    type Item = &'a f64;
    type IntoIter = std::slice::Iter<'a, f64>;
    fn into_iter(self) -> Self::IntoIter {
        self.iter()
    }
}

/// All real roots of `c[0]·x^n + … + c[n]` as POV-Ray's `Solve_Polynomial`
/// finds them; `sturm` forces Sturm sequences, `epsilon` enables root
/// elimination for tiny constant terms.
pub fn solve_polynomial(n: usize, c0: &[f64], sturm: bool, epsilon: f64) -> Roots {
    let mut i = 0;
    while i < n && c0[i].abs() < SMALL_ENOUGH {
        i += 1;
    }
    let n = n - i;
    let c = &c0[i..];
    match n {
        0 => Roots::new(),
        1 => {
            if c[0] != 0.0 {
                Roots::of(&[-c[1] / c[0]])
            } else {
                Roots::new()
            }
        }
        2 => solve_quadratic(c),
        3 => {
            if epsilon > 0.0 && c[2] != 0.0 && (c[3] / c[2]).abs() < epsilon {
                return solve_quadratic(&c[..3]);
            }
            if sturm {
                polysolve(3, c)
            } else {
                solve_cubic(c)
            }
        }
        4 => {
            if epsilon > 0.0 && c[3] != 0.0 && (c[4] / c[3]).abs() < epsilon {
                return if sturm {
                    polysolve(3, &c[..4])
                } else {
                    solve_cubic(&c[..4])
                };
            }
            let sturm = sturm || difficult_coeffs(4, c);
            if sturm {
                polysolve(4, c)
            } else {
                solve_quartic(c)
            }
        }
        _ => polysolve(n, c),
    }
}

/// `x[0]t² + x[1]t + x[2]`.
fn solve_quadratic(x: &[f64]) -> Roots {
    let mut a = x[0];
    let mut b = -x[1];
    let mut c = x[2];
    if a == 0.0 {
        return if b == 0.0 { Roots::new() } else { Roots::of(&[c / b]) };
    }
    b /= a;
    c /= a;
    a = 1.0;
    let d = b * b - (4.0 * a) * c;
    if d > -SMALL_ENOUGH && d < SMALL_ENOUGH {
        return Roots::of(&[(0.5 * b) / a]);
    }
    if d < 0.0 {
        return Roots::new();
    }
    let s = d.sqrt();
    let t = 2.0 * a;
    Roots::of(&[(b + s) / t, (b - s) / t])
}

/// `x[0]t³ + x[1]t² + x[2]t + x[3]`.
fn solve_cubic(x: &[f64]) -> Roots {
    if x[0] == 0.0 {
        return solve_quadratic(&x[1..]);
    }
    let (a1, a2, a3) = if x[0] != 1.0 {
        (x[1] / x[0], x[2] / x[0], x[3] / x[0])
    } else {
        (x[1], x[2], x[3])
    };
    let a1sq = a1 * a1;
    let q = (a1sq - 3.0 * a2) / 9.0;
    let r = (a1 * (a1sq - 4.5 * a2) + 13.5 * a3) / 27.0;
    let q3 = (q * q) * q;
    let r2 = r * r;
    let d = q3 - r2;
    let an = a1 / 3.0;
    if d >= 0.0 {
        let theta = (r / q3.sqrt()).acos() / 3.0;
        let sq = -2.0 * q.sqrt();
        Roots::of(&[
            sq * theta.cos() - an,
            sq * (theta + TWO_M_PI_3).cos() - an,
            sq * (theta + FOUR_M_PI_3).cos() - an,
        ])
    } else {
        let sq = ((r2 - q3).sqrt() + r.abs()).powf(1.0 / 3.0);
        if r < 0.0 {
            Roots::of(&[(sq + q / sq) - an])
        } else {
            Roots::of(&[-(sq + q / sq) - an])
        }
    }
}

/// `x[0]t⁴ + … + x[4]` by the resolvent cubic.
fn solve_quartic(x: &[f64]) -> Roots {
    let (c1, c2, c3, c4) = if x[0] != 1.0 {
        (x[1] / x[0], x[2] / x[0], x[3] / x[0], x[4] / x[0])
    } else {
        (x[1], x[2], x[3], x[4])
    };
    let c12 = c1 * c1;
    let p = -0.375 * c12 + c2;
    let q = 0.125 * c12 * c1 - 0.5 * c1 * c2 + c3;
    let r = (-0.01171875 * c12) * c12 + 0.0625 * c12 * c2 - 0.25 * c1 * c3 + c4;
    let cubic = [1.0, -0.5 * p, -r, ((0.5 * r) * p) - ((0.125 * q) * q)];
    let roots = solve_cubic(&cubic);
    let Some(&z) = roots.first() else {
        return Roots::new();
    };
    let mut d1 = 2.0 * z - p;
    let d2;
    if d1 < 0.0 {
        if d1 > -SMALL_ENOUGH {
            d1 = 0.0;
        } else {
            return Roots::new();
        }
    }
    if d1 < SMALL_ENOUGH {
        let v = z * z - r;
        if v < 0.0 {
            return Roots::new();
        }
        d2 = v.sqrt();
    } else {
        d1 = d1.sqrt();
        d2 = (0.5 * q) / d1;
    }
    let q1 = d1 * d1;
    let q2 = -0.25 * c1;
    let mut out = Roots::new();
    let p = q1 - 4.0 * (z - d2);
    if p == 0.0 {
        out.push(-0.5 * d1 - q2);
    } else if p > 0.0 {
        let s = p.sqrt();
        out.push(-0.5 * (d1 + s) + q2);
        out.push(-0.5 * (d1 - s) + q2);
    }
    let p = q1 - 4.0 * (z + d2);
    if p == 0.0 {
        out.push(0.5 * d1 - q2);
    } else if p > 0.0 {
        let s = p.sqrt();
        out.push(0.5 * (d1 + s) + q2);
        out.push(0.5 * (d1 - s) + q2);
    }
    out
}

/// POV-Ray's (old) test for badly scaled coefficients, signed quirk included.
fn difficult_coeffs(n: usize, x: &[f64]) -> bool {
    let mut biggest = 0.0f64;
    for &v in &x[..=n] {
        if v.abs() > biggest {
            biggest = v;
        }
    }
    if biggest == 0.0 {
        return false;
    }
    x[..=n].iter().any(|&v| v != 0.0 && (biggest / v).abs() > FUDGE_FACTOR1)
}

/// A polynomial with ascending coefficients (constant first), held in
/// place so that building a Sturm sequence allocates nothing.
#[derive(Clone, Copy)]
struct Poly {
    ord: usize,
    coef: [f64; MAX_ROOTS],
}

thread_local! {
    /// The Sturm sequence of the polynomial being solved, kept per thread
    /// between solves.
    static STURM: std::cell::RefCell<Vec<Poly>> = const { std::cell::RefCell::new(Vec::new()) };
}

impl Poly {
    fn eval(&self, x: f64) -> f64 {
        let mut v = self.coef[self.ord];
        for i in (0..self.ord).rev() {
            v = v * x + self.coef[i];
        }
        v
    }
}

/// Remainder of `u / v` (v's leading coefficient is ±1), trimmed.
fn modp(u: &Poly, v: &Poly) -> Poly {
    let mut r = *u;
    if u.ord < v.ord {
        return r;
    }
    if v.coef[v.ord] < 0.0 {
        let mut k = u.ord as i64 - v.ord as i64 - 1;
        while k >= 0 {
            r.coef[k as usize] = -r.coef[k as usize];
            k -= 2;
        }
        for k in (0..=u.ord - v.ord).rev() {
            for j in (k..v.ord + k).rev() {
                r.coef[j] = -r.coef[j] - r.coef[v.ord + k] * v.coef[j - k];
            }
        }
    } else {
        for k in (0..=u.ord - v.ord).rev() {
            for j in (k..v.ord + k).rev() {
                r.coef[j] -= r.coef[v.ord + k] * v.coef[j - k];
            }
        }
    }
    let mut k = v.ord as i64 - 1;
    while k >= 0 && r.coef[k as usize].abs() < SMALL_ENOUGH {
        r.coef[k as usize] = 0.0;
        k -= 1;
    }
    r.ord = k.max(0) as usize;
    r
}

fn build_sturm(ord: usize, s0: Poly, seq: &mut Vec<Poly>) {
    seq.clear();
    seq.push(s0);
    let f = (seq[0].coef[ord] * ord as f64).abs();
    let mut s1 = Poly {
        ord: ord - 1,
        coef: [0.0; MAX_ROOTS],
    };
    for i in 1..=ord {
        s1.coef[i - 1] = (seq[0].coef[i] * i as f64) / f;
    }
    seq.push(s1);
    loop {
        let n = seq.len();
        let mut r = modp(&seq[n - 2], &seq[n - 1]);
        if r.ord > 0 {
            let f = -r.coef[r.ord].abs();
            for i in (0..=r.ord).rev() {
                r.coef[i] /= f;
            }
            seq.push(r);
        } else {
            r.coef[0] = -r.coef[0];
            seq.push(r);
            return;
        }
    }
}

fn changes(values: impl Iterator<Item = f64>) -> i64 {
    let mut count = 0;
    let mut last: Option<f64> = None;
    for f in values {
        if let Some(lf) = last {
            if lf == 0.0 || lf * f < 0.0 {
                count += 1;
            }
        }
        last = Some(f);
    }
    count
}

fn num_changes(seq: &[Poly], a: f64) -> i64 {
    changes(seq.iter().map(|p| p.eval(a)))
}

fn regula_falsa(p: &Poly, mut a: f64, mut b: f64) -> Option<f64> {
    let mut fa = p.eval(a);
    let mut fb = p.eval(b);
    if fa * fb > 0.0 {
        return None;
    }
    if fa.abs() < SMALL_ENOUGH {
        return Some(a);
    }
    if fb.abs() < SMALL_ENOUGH {
        return Some(b);
    }
    let mut lfx = fa;
    for _ in 0..MAX_ITERATIONS {
        let x = (fb * a - fa * b) / (fb - fa);
        let fx = p.eval(x);
        if x.abs() > RELERROR {
            if (fx / x).abs() < RELERROR {
                return Some(x);
            }
        } else if fx.abs() < RELERROR {
            return Some(x);
        }
        if fa < 0.0 {
            if fx < 0.0 {
                a = x;
                fa = fx;
                if lfx * fx > 0.0 {
                    fb /= 2.0;
                }
            } else {
                b = x;
                fb = fx;
                if lfx * fx > 0.0 {
                    fa /= 2.0;
                }
            }
        } else if fx < 0.0 {
            b = x;
            fb = fx;
            if lfx * fx > 0.0 {
                fa /= 2.0;
            }
        } else {
            a = x;
            fa = fx;
            if lfx * fx > 0.0 {
                fb /= 2.0;
            }
        }
        if (b - a).abs() < RELERROR {
            return Some(x);
        }
        lfx = fx;
    }
    None
}

fn converged(min: f64, max: f64, mid: f64) -> bool {
    if mid.abs() > RELERROR {
        ((max - min) / mid).abs() < RELERROR
    } else {
        (max - min).abs() < RELERROR
    }
}

fn sbisect(seq: &[Poly], mut min: f64, mut max: f64, mut atmin: i64, mut atmax: i64, out: &mut Roots) {
    if atmin - atmax == 1 {
        if let Some(r) = regula_falsa(&seq[0], min, max) {
            out.push(r);
            return;
        }
        let mut mid = min;
        for _ in 0..MAX_ITERATIONS {
            mid = (min + max) / 2.0;
            let atmid = num_changes(seq, mid);
            if atmid < atmax || atmid > atmin {
                return;
            }
            if converged(min, max, mid) {
                out.push(mid);
                return;
            }
            if atmin - atmid == 0 {
                min = mid;
            } else {
                max = mid;
            }
        }
        out.push(mid);
        return;
    }
    let mut mid = min;
    for _ in 0..MAX_ITERATIONS {
        mid = (min + max) / 2.0;
        let atmid = num_changes(seq, mid);
        if atmid < atmax || atmid > atmin {
            return;
        }
        if converged(min, max, mid) {
            out.push(mid);
            return;
        }
        let n1 = atmin - atmid;
        let n2 = atmid - atmax;
        if n1 != 0 && n2 != 0 {
            sbisect(seq, min, mid, atmin, atmid, out);
            sbisect(seq, mid, max, atmid, atmax, out);
            return;
        }
        if n1 == 0 {
            min = mid;
            atmin = atmid;
        } else {
            max = mid;
            atmax = atmid;
        }
    }
    out.push(mid);
}

/// The Sturm-sequence solver: roots in [0, 1e7], increasing.
fn polysolve(order: usize, c: &[f64]) -> Roots {
    STURM.with_borrow_mut(|seq| polysolve_in(order, c, seq))
}

fn polysolve_in(order: usize, c: &[f64], seq: &mut Vec<Poly>) -> Roots {
    let mut s0 = Poly {
        ord: order,
        coef: [0.0; MAX_ROOTS],
    };
    for i in 0..=order {
        s0.coef[order - i] = c[i] / c[0];
    }
    build_sturm(order, s0, seq);
    let seq = &seq[..];
    let at_inf = changes(seq.iter().map(|p| p.coef[p.ord]));
    let at_zero = changes(seq.iter().map(|p| p.coef[0]));
    if at_zero - at_inf == 0 {
        return Roots::new();
    }
    let atmin = num_changes(seq, 0.0);
    let atmax = num_changes(seq, MAX_DISTANCE);
    if atmin - atmax == 0 {
        return Roots::new();
    }
    let mut out = Roots::new();
    sbisect(seq, 0.0, MAX_DISTANCE, atmin, atmax, &mut out);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sorted(roots: Roots) -> Vec<f64> {
        let mut v = roots.to_vec();
        v.sort_by(|a, b| a.partial_cmp(b).unwrap());
        v
    }

    #[test]
    fn roots_hold_as_many_as_a_polynomial_has() {
        let mut r = Roots::new();
        for i in 0..40 {
            r.push(i as f64);
        }
        assert_eq!(r.len(), MAX_ROOTS, "pushes beyond the capacity are dropped");
        assert_eq!(Roots::of(&[2.0, 1.0]).into_iter().collect::<Vec<_>>(), vec![2.0, 1.0]);
    }

    fn close(a: &[f64], b: &[f64]) -> bool {
        a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-8)
    }

    #[test]
    fn quartic_with_four_roots() {
        // (t-1)(t-2)(t-3)(t-4) = t⁴ − 10t³ + 35t² − 50t + 24
        let c = [1.0, -10.0, 35.0, -50.0, 24.0];
        let closed = sorted(solve_polynomial(4, &c, false, 1e-4));
        let sturm = sorted(solve_polynomial(4, &c, true, 1e-4));
        assert!(close(&closed, &[1.0, 2.0, 3.0, 4.0]), "{closed:?}");
        assert!(close(&sturm, &[1.0, 2.0, 3.0, 4.0]), "{sturm:?}");
    }

    #[test]
    fn cubic_and_quadratic() {
        let c = [1.0, -6.0, 11.0, -6.0];
        assert!(close(&sorted(solve_polynomial(3, &c, false, 0.0)), &[1.0, 2.0, 3.0]));
        assert!(close(&sorted(solve_polynomial(3, &c, true, 0.0)), &[1.0, 2.0, 3.0]));
        assert!(close(
            &sorted(solve_polynomial(2, &[1.0, -3.0, 2.0], false, 0.0)),
            &[1.0, 2.0]
        ));
        assert!(solve_polynomial(2, &[1.0, 0.0, 1.0], false, 0.0).is_empty());
    }

    #[test]
    fn leading_zeros_reduce_the_order() {
        let c = [0.0, 0.0, 1.0, -3.0, 2.0];
        assert!(close(&sorted(solve_polynomial(4, &c, false, 0.0)), &[1.0, 2.0]));
    }
}
