//! The inverse of the complemented chi-square distribution, which focal
//! blur and media use for their variance-based stopping thresholds.

/// The x with P(χ²_k > x) = `confidence`, for k degrees of freedom.
pub fn chi_square_inverse(k: f64, confidence: f64) -> f64 {
    2.0 * gamma_q_inverse(k / 2.0, confidence)
}

/// x with Q(a, x) = y, Q the regularised upper incomplete gamma function.
fn gamma_q_inverse(a: f64, y: f64) -> f64 {
    // Q falls from 1 at x = 0 towards 0: bracket, then bisect.
    let (mut lo, mut hi) = (0.0, a.max(1.0));
    while gamma_q(a, hi) > y {
        lo = hi;
        hi *= 2.0;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if gamma_q(a, mid) > y {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo <= 1e-15 * hi {
            break;
        }
    }
    0.5 * (lo + hi)
}

/// The regularised upper incomplete gamma function Q(a, x).
fn gamma_q(a: f64, x: f64) -> f64 {
    if x <= 0.0 {
        return 1.0;
    }
    let ln_prefix = a * x.ln() - x - ln_gamma(a);
    if x < a + 1.0 {
        // Series for P, then Q = 1 − P.
        let (mut term, mut sum, mut ap) = (1.0 / a, 1.0 / a, a);
        for _ in 0..1000 {
            ap += 1.0;
            term *= x / ap;
            sum += term;
            if term.abs() < sum.abs() * 1e-17 {
                break;
            }
        }
        1.0 - sum * ln_prefix.exp()
    } else {
        // Continued fraction for Q (modified Lentz).
        let tiny = 1e-300;
        let mut b = x + 1.0 - a;
        let mut c = 1.0 / tiny;
        let mut d = 1.0 / b;
        let mut h = d;
        for i in 1..1000 {
            let an = -(i as f64) * (i as f64 - a);
            b += 2.0;
            d = an * d + b;
            if d.abs() < tiny {
                d = tiny;
            }
            c = b + an / c;
            if c.abs() < tiny {
                c = tiny;
            }
            d = 1.0 / d;
            let delta = d * c;
            h *= delta;
            if (delta - 1.0).abs() < 1e-17 {
                break;
            }
        }
        ln_prefix.exp() * h
    }
}

/// ln Γ(a) (Lanczos approximation, g = 7).
fn ln_gamma(a: f64) -> f64 {
    const C: [f64; 9] = [
        0.999_999_999_999_809_9,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_1,
        -176.615_029_162_140_6,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_572e-6,
        1.505_632_735_149_311_6e-7,
    ];
    if a < 0.5 {
        return (std::f64::consts::PI / (std::f64::consts::PI * a).sin()).ln() - ln_gamma(1.0 - a);
    }
    let x = a - 1.0;
    let mut s = C[0];
    for (i, c) in C.iter().enumerate().skip(1) {
        s += c / (x + i as f64);
    }
    let t = x + 7.5;
    0.5 * (2.0 * std::f64::consts::PI).ln() + (x + 0.5) * t.ln() - t + s.ln()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chi_square_quantiles() {
        // P(χ²_1 > 2.705543) = 0.1 and P(χ²_10 > 15.98718) = 0.1.
        assert!((chi_square_inverse(1.0, 0.1) - 2.705543).abs() < 1e-5);
        assert!((chi_square_inverse(10.0, 0.1) - 15.98718).abs() < 1e-4);
        // P(χ²_2 > x) = e^(−x/2).
        assert!((chi_square_inverse(2.0, 0.5) - 2.0 * 2f64.ln()).abs() < 1e-9);
    }
}
