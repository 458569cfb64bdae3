//! The escape-time fractal patterns `mandel`, `julia` and `magnet` as
//! POV-Ray 3.7 evaluates them: the iteration of each exponent in its own
//! arithmetic order, the bailout tests, and the interior and exterior
//! colouring types.

use rovray_scene::{Fractal, FractalKind};
use std::sync::OnceLock;

/// |z|² beyond which mandel and julia points escape.
const BAILOUT: f64 = 4.0;
/// |z|² beyond which magnet points escape.
const MAGNET_BAILOUT: f64 = 10000.0;

/// Binomial coefficients up to exponent 33 with the signs of the powers
/// of i folded in (negative where k & 2 ≠ 0).
fn binomials() -> &'static Vec<Vec<f64>> {
    static T: OnceLock<Vec<Vec<f64>>> = OnceLock::new();
    T.get_or_init(|| {
        let mut rows: Vec<Vec<i64>> = vec![vec![1]];
        for n in 1..=33usize {
            let prev = &rows[n - 1];
            let row = (0..=n)
                .map(|k| if k == 0 || k == n { 1 } else { prev[k - 1] + prev[k] })
                .collect();
            rows.push(row);
        }
        rows.iter()
            .map(|r| {
                r.iter()
                    .enumerate()
                    .map(|(k, &c)| if k & 2 != 0 { -(c as f64) } else { c as f64 })
                    .collect()
            })
            .collect()
    })
}

/// One step z ← z^n + c for the exponents without their own formula.
fn generic_power(a: f64, b: f64, n: usize) -> (f64, f64) {
    let c = &binomials()[n];
    let mut re = a.powf(n as f64);
    let mut k = 2;
    while k <= n {
        re += c[k] * a.powf((n - k) as f64) * b.powf(k as f64);
        k += 2;
    }
    let mut im = 0.0;
    let mut k = 1;
    while k <= n {
        im += c[k] * a.powf((n - k) as f64) * b.powf(k as f64);
        k += 2;
    }
    (re, im)
}

/// The value of an escaped point.
#[inline(never)]
fn exterior(f: &Fractal, col: u32, a: f64, b: f64) -> f64 {
    let (ty, ef) = f.exterior;
    match ty {
        0 => ef,
        1 => col as f64 / f.iterations as f64,
        2 => a * ef,
        3 => b * ef,
        4 => a * a * ef,
        5 => b * b * ef,
        6 => (a * a + b * b).sqrt() * ef,
        7 => (col % (ef as u32).max(1)) as f64 / ef,
        _ => (col % ((1.0 + ef) as u32).max(1)) as f64 / ef,
    }
}

/// The value of a point that never escaped.
#[inline(never)]
fn interior(f: &Fractal, a: f64, b: f64, mindist2: f64) -> f64 {
    let (ty, k) = f.interior;
    match ty {
        0 => k,
        1 => mindist2.sqrt() * k,
        2 => a * k,
        3 => b * k,
        4 => a * a * k,
        5 => b * b * k,
        // POV-Ray scales only b² here.
        _ => a * a + b * b * k,
    }
}

/// The raw pattern value at (x, y).
pub fn value(f: &Fractal, x: f64, y: f64) -> f64 {
    match f.kind {
        FractalKind::Mandel => escape(f, x, y, [x, y]),
        FractalKind::Julia(c) => escape(f, x, y, c),
        FractalKind::Magnet { second, julia } => magnet(f, x, y, second, julia),
    }
}

/// mandel and julia: z starts at the point and iterates z^n + c. Each
/// exponent gets its own loop, so the loop keeps its values in registers.
fn escape(f: &Fractal, x: f64, y: f64, c: [f64; 2]) -> f64 {
    match f.exponent {
        2 => escape_squared(f, x, y, c[0], c[1]),
        3 => escape_cubed(f, x, y, c[0], c[1]),
        4 => escape_fourth(f, x, y, c[0], c[1]),
        n => escape_power(f, x, y, c[0], c[1], n as usize),
    }
}

// Each exponent has its own function so that its loop is compiled alone
// and keeps every value in a register (sharing one function made the
// compiler spill z to the stack, a third slower).

/// z² + c.
#[inline(never)]
fn escape_squared(f: &Fractal, x: f64, y: f64, cr: f64, ci: f64) -> f64 {
    iterate(f, x, y, move |a, b, a2, b2| ((a2 - b2) + cr, (2.0 * a) * b + ci))
}

/// z³ + c.
#[inline(never)]
fn escape_cubed(f: &Fractal, x: f64, y: f64, cr: f64, ci: f64) -> f64 {
    iterate(f, x, y, move |a, b, a2, b2| {
        ((a2 * a - (3.0 * a) * b2) + cr, ((3.0 * a2) * b - b2 * b) + ci)
    })
}

/// z⁴ + c.
#[inline(never)]
fn escape_fourth(f: &Fractal, x: f64, y: f64, cr: f64, ci: f64) -> f64 {
    iterate(f, x, y, move |a, b, a2, b2| {
        (
            ((a2 * a2 - (6.0 * a2) * b2) + b2 * b2) + cr,
            4.0 * ((a2 * a) * b - (a * b2) * b) + ci,
        )
    })
}

/// zⁿ + c for the other exponents.
#[inline(never)]
fn escape_power(f: &Fractal, x: f64, y: f64, cr: f64, ci: f64, n: usize) -> f64 {
    iterate(f, x, y, move |a, b, _, _| {
        let (re, im) = generic_power(a, b, n);
        (re + cr, im + ci)
    })
}

/// The escape-time loop around one step `z ← step(a, b, a², b²)`.
#[inline(always)]
fn iterate(f: &Fractal, x: f64, y: f64, step: impl Fn(f64, f64, f64, f64) -> (f64, f64)) -> f64 {
    let iterations = f.iterations;
    let (mut a, mut b) = (x, y);
    let (mut a2, mut b2) = (x * x, y * y);
    let mut mindist2 = a2 + b2;
    let mut col = 0;
    let mut escaped = false;
    while col < iterations {
        let (na, nb) = step(a, b, a2, b2);
        a = na;
        b = nb;
        a2 = a * a;
        b2 = b * b;
        let dist2 = a2 + b2;
        mindist2 = if dist2 < mindist2 { dist2 } else { mindist2 };
        if dist2 > BAILOUT {
            escaped = true;
            break;
        }
        col += 1;
    }
    if escaped {
        exterior(f, col, a, b)
    } else {
        interior(f, a, b, mindist2)
    }
}

/// magnet 1 and 2: z ← (rational function of z and c)², escaping far out
/// or converging to 1.
fn magnet(f: &Fractal, x: f64, y: f64, second: bool, julia: Option<[f64; 2]>) -> f64 {
    let (c, mut a, mut b, mut mindist2) = match julia {
        None => ([x, y], 0.0, 0.0, MAGNET_BAILOUT),
        Some(c) => (c, x, y, x * x + y * y),
    };
    let (mut a2, mut b2) = (a * a, b * b);
    let (cr, ci) = (c[0], c[1]);
    for col in 0..f.iterations {
        let (t1r, t1i, t2r, t2i) = if second {
            let (c1r, c2r) = (cr - 1.0, cr - 2.0);
            let c1c2r = c1r * c2r - ci * ci;
            let c1c2i = (c1r + c2r) * ci;
            (
                a2 * a - 3.0 * a * b2 + 3.0 * (a * c1r - b * ci) + c1c2r,
                3.0 * a2 * b - b2 * b + 3.0 * (a * ci + b * c1r) + c1c2i,
                3.0 * (a2 - b2) + 3.0 * (a * c2r - b * ci) + c1c2r + 1.0,
                6.0 * a * b + 3.0 * (a * ci + b * c2r) + c1c2i,
            )
        } else {
            (
                (a2 - b2 + cr) - 1.0,
                2.0 * a * b + ci,
                (2.0 * a + cr) - 2.0,
                2.0 * b + ci,
            )
        };
        let d = t2r * t2r + t2i * t2i;
        a = (t1r * t2r + t1i * t2i) / d;
        b = (t1i * t2r - t1r * t2i) / d;
        let bb = b * b;
        b *= 2.0 * a;
        a = a * a - bb;
        a2 = a * a;
        b2 = b * b;
        let dist2 = a2 + b2;
        if dist2 < mindist2 {
            mindist2 = dist2;
        }
        if dist2 > MAGNET_BAILOUT || (a - 1.0) * (a - 1.0) + b2 < 1.0 / 10000.0 {
            return exterior(f, col, a, b);
        }
    }
    interior(f, a, b, mindist2)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fractal(kind: FractalKind, exponent: u32) -> Fractal {
        Fractal {
            kind,
            iterations: 50,
            exponent,
            exterior: (1, 1.0),
            interior: (0, 1.0),
        }
    }

    #[test]
    fn generic_powers_are_complex_powers() {
        // (1 + 2i)^5 = 41 − 38i.
        let (re, im) = generic_power(1.0, 2.0, 5);
        assert!((re - 41.0).abs() < 1e-9 && (im + 38.0).abs() < 1e-9, "{re} {im}");
    }

    #[test]
    fn mandel_escape_counts_and_interior() {
        let m = fractal(FractalKind::Mandel, 2);
        assert_eq!(value(&m, 0.0, 0.0), 1.0);
        // c = 1: z goes 1, 2, 5 and escapes at step index 1.
        assert!((value(&m, 1.0, 0.0) - 1.0 / 50.0).abs() < 1e-12);
        let mut six = fractal(FractalKind::Mandel, 2);
        six.interior = (6, 2.0);
        let v = value(&six, 0.1, 0.1);
        assert!((v - 0.0390436).abs() < 1e-6, "{v}");
    }
}
