//! Polynomial surfaces (`poly`, `cubic`, `quartic`, `polynomial`): the ray is
//! substituted into the polynomial in POV-Ray's term order and the
//! univariate polynomial solved; order 2 uses its own quadratic.

use super::{local_unit_ray, PrimHit};
use crate::polysolv::{solve_polynomial, Roots};
use crate::ray::Ray;
use glam::DVec3;
use rovray_scene::Transform;

const DEPTH_TOLERANCE: f64 = 1e-4;
const ROOT_TOLERANCE: f64 = 1e-4;
const INSIDE_TOLERANCE: f64 = 1e-4;
const COEFF_LIMIT: f64 = 1e-20;

/// A polynomial surface with its monomials' exponents precomputed.
#[derive(Clone, Debug)]
pub struct Poly {
    order: usize,
    coeffs: Vec<f64>,
    /// Exponents (i, j, k) of each coefficient's monomial x^i y^j z^k.
    terms: Vec<(usize, usize, usize)>,
    sturm: bool,
    /// Binomial coefficients C(n, k) at `n * (order + 1) + k`.
    binomials: Vec<f64>,
}

fn binomial(n: usize, k: usize) -> f64 {
    let mut r = 1.0;
    for i in 0..k {
        r = r * (n - i) as f64 / (i + 1) as f64;
    }
    r
}

fn powers(v: f64, n: usize) -> [f64; MAX_TERMS] {
    let mut p = [1.0; MAX_TERMS];
    for m in 1..=n {
        p[m] = if m == 1 { v } else { v * p[m - 1] };
    }
    p
}

/// Powers 0 to 35, POV-Ray's largest polynomial order: kept on the stack,
/// since polynomials are intersected once per ray.
const MAX_TERMS: usize = 36;

impl Poly {
    /// A polynomial of `order` with coefficients in POV-Ray's order.
    pub fn new(order: usize, coeffs: Vec<f64>, sturm: bool) -> Poly {
        let mut terms = Vec::with_capacity(coeffs.len());
        for i in (0..=order).rev() {
            for j in (0..=order - i).rev() {
                for k in (0..=order - i - j).rev() {
                    terms.push((i, j, k));
                }
            }
        }
        let binomials = (0..=order)
            .flat_map(|n| (0..=order).map(move |k| if k <= n { binomial(n, k) } else { 0.0 }))
            .collect();
        Poly {
            order,
            coeffs,
            terms,
            sturm,
            binomials,
        }
    }

    /// Pushes the hits of a world ray.
    pub fn intersect(&self, ray: &Ray, transform: Option<&Transform>, out: &mut Vec<PrimHit>) {
        let (p, d, len) = local_unit_ray(ray, transform);
        let roots = if self.order == 2 {
            self.quadratic(p, d)
        } else {
            self.general(p, d)
        };
        for (i, &t) in roots.iter().enumerate() {
            if t > DEPTH_TOLERANCE && !roots[..i].contains(&t) {
                out.push(PrimHit {
                    t: t / len,
                    kind: 0,
                    param: 0.0,
                });
            }
        }
    }

    fn quadratic(&self, p: DVec3, d: DVec3) -> Roots {
        let a = &self.coeffs;
        let (x, y, z) = (p.x, p.y, p.z);
        let (xx, yy, zz) = (d.x, d.y, d.z);
        let ac =
            a[0] * (xx * xx) + a[1] * xx * yy + a[2] * xx * zz + a[4] * (yy * yy) + a[5] * yy * zz + a[7] * (zz * zz);
        let bc = 2.0 * a[0] * x * xx
            + a[1] * (x * yy + xx * y)
            + a[2] * (x * zz + xx * z)
            + a[3] * xx
            + 2.0 * a[4] * y * yy
            + a[5] * (y * zz + yy * z)
            + a[6] * yy
            + 2.0 * a[7] * z * zz
            + a[8] * zz;
        let cc = a[0] * (x * x)
            + a[1] * x * y
            + a[2] * x * z
            + a[3] * x
            + a[4] * (y * y)
            + a[5] * y * z
            + a[6] * y
            + a[7] * (z * z)
            + a[8] * z
            + a[9];
        if ac.abs() < COEFF_LIMIT {
            if bc.abs() < COEFF_LIMIT {
                return Roots::new();
            }
            return Roots::of(&[-cc / bc]);
        }
        let disc = bc * bc - (4.0 * ac) * cc;
        if disc < 0.0 {
            return Roots::new();
        }
        let s = disc.sqrt();
        Roots::of(&[(-bc + s) / (2.0 * ac), (-bc - s) / (2.0 * ac)])
    }

    fn general(&self, p: DVec3, d: DVec3) -> Roots {
        let n = self.order;
        let (px, py, pz) = (powers(p.x, n), powers(p.y, n), powers(p.z, n));
        let (dx, dy, dz) = (powers(d.x, n), powers(d.y, n), powers(d.z, n));
        let choose = |a: usize, b: usize| self.binomials[a * (n + 1) + b];
        let mut eqn = [0.0; MAX_TERMS];
        let mut term = 0;
        let mut tx = [0.0; MAX_TERMS];
        let mut ty = [0.0; MAX_TERMS];
        let mut tz = [0.0; MAX_TERMS];
        for i in (0..=n).rev() {
            for h in 0..=i {
                tx[h] = (choose(i, h) * dx[i - h]) * px[h];
            }
            for j in (0..=n - i).rev() {
                for h in 0..=j {
                    ty[h] = (choose(j, h) * dy[j - h]) * py[h];
                }
                for k in (0..=n - i - j).rev() {
                    let c = self.coeffs[term];
                    if c != 0.0 {
                        for h in 0..=k {
                            tz[h] = (choose(k, h) * dz[k - h]) * pz[h];
                        }
                        let offset = n - (i + j + k);
                        for i1 in 0..=i {
                            for j1 in 0..=j {
                                for k1 in 0..=k {
                                    let mut val = c;
                                    val *= tx[i1];
                                    val *= ty[j1];
                                    val *= tz[k1];
                                    eqn[offset + i1 + j1 + k1] += val;
                                }
                            }
                        }
                    }
                    term += 1;
                }
            }
        }
        let Some(s) = eqn[..=n].iter().position(|&e| e != 0.0) else {
            return Roots::new();
        };
        let deg = n - s;
        if deg <= 1 {
            return Roots::new();
        }
        solve_polynomial(deg, &eqn[s..=n], self.sturm, ROOT_TOLERANCE)
    }

    /// The polynomial's value at local point `q`.
    fn value(&self, q: DVec3) -> f64 {
        let n = self.order;
        let (x, y, z) = (powers(q.x, n), powers(q.y, n), powers(q.z, n));
        let mut f = 0.0;
        for (c, &(i, j, k)) in self.coeffs.iter().zip(&self.terms) {
            if *c != 0.0 {
                f += c * x[i] * y[j] * z[k];
            }
        }
        f
    }

    /// Gradient normal at world point `p`.
    pub fn normal(&self, p: DVec3, transform: Option<&Transform>) -> DVec3 {
        let q = transform.map_or(p, |t| t.inverse_point(p));
        let n = self.order;
        let (x, y, z) = (powers(q.x, n), powers(q.y, n), powers(q.z, n));
        let mut g = DVec3::ZERO;
        for (a, &(i, j, k)) in self.coeffs.iter().zip(&self.terms) {
            if *a == 0.0 {
                continue;
            }
            if i >= 1 {
                g.x += (i as f64 * a) * (x[i - 1] * y[j] * z[k]);
            }
            if j >= 1 {
                g.y += (j as f64 * a) * (x[i] * y[j - 1] * z[k]);
            }
            if k >= 1 {
                g.z += (k as f64 * a) * (x[i] * y[j] * z[k - 1]);
            }
        }
        let g = match transform {
            Some(t) => t.normal(g),
            None => g,
        };
        let l2 = g.length_squared();
        if l2 > 0.0 {
            g * (1.0 / l2.sqrt())
        } else {
            DVec3::X
        }
    }

    /// Inside test in local space (`f < 1e-4`).
    pub fn inside_local(&self, q: DVec3) -> bool {
        self.value(q) < INSIDE_TOLERANCE
    }
}
