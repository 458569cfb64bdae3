//! `julia_fractal` as POV-Ray 3.7 traces it: the ray marches through the
//! bounding sphere by distance estimates (at least the precision step),
//! and a change between escaping and staying is bisected down to 1e-7;
//! normals are the gradient of the last iterate. Quaternion sqr and cube,
//! hypercomplex sqr, cube (really z²) and reciprocal.

use super::PrimHit;
use crate::ray::Ray;
use glam::DVec3;
use rovray_scene::{JuliaAlgebra, JuliaFractal, JuliaFunction, Transform};

/// fractal.cpp's tolerance.
const TOL: f64 = 1e-7;
/// hcmplx.cpp's tolerance.
const HTOL: f64 = 1e-8;

type Q = [f64; 4];

thread_local! {
    /// The iterates of the last point tested, kept between rays.
    static ITERATES: std::cell::Cell<Vec<Q>> = const { std::cell::Cell::new(Vec::new()) };
}

/// A prepared Julia fractal.
#[derive(Clone, Debug)]
pub struct Julia {
    f: JuliaFractal,
    radius: f64,
    radius2: f64,
    exit: f64,
    /// In CSG every crossing is reported, not only the first.
    pub in_csg: bool,
}

fn hmult(p1: Q, p2: Q) -> Q {
    let [x1, y1, z1, w1] = p1;
    let [x2, y2, z2, w2] = p2;
    [
        x1 * x2 - y1 * y2 - z1 * z2 + w1 * w2,
        y1 * x2 + x1 * y2 - w1 * z2 - z1 * w2,
        z1 * x2 - w1 * y2 + x1 * z2 - y1 * w2,
        w1 * x2 + z1 * y2 + y1 * z2 + x1 * w2,
    ]
}

fn hsqr([x, y, z, w]: Q) -> Q {
    [
        x * x - y * y - z * z + w * w,
        2.0 * (x * y - z * w),
        2.0 * (z * x - w * y),
        2.0 * (w * x + z * y),
    ]
}

/// 1/z in the hypercomplex algebra (None where it is undefined).
fn hrecip([x, y, z, w]: Q) -> Option<Q> {
    let det = ((x - w) * (x - w) + (y + z) * (y + z)) * ((x + w) * (x + w) + (y - z) * (y - z));
    if det == 0.0 {
        return None;
    }
    let m = x * x + y * y + z * z + w * w;
    let t = x * w - y * z;
    Some([
        (x * m - 2.0 * w * t) / det,
        (-y * m - 2.0 * z * t) / det,
        (-z * m - 2.0 * y * t) / det,
        (w * m - 2.0 * x * t) / det,
    ])
}

impl Julia {
    /// Bounds and escape value of a fractal.
    pub fn new(f: &JuliaFractal) -> Self {
        let (radius, exit) = match f.algebra {
            JuliaAlgebra::Quaternion => {
                let [cx, cy, cz, ct] = f.c;
                let r = (1.0 + (cx * cx + cy * cy + cz * cz + ct * ct).sqrt() + TOL).min(2.0);
                (r, r * r + TOL)
            }
            JuliaAlgebra::Hypercomplex => (4.0, 16.0),
        };
        Julia {
            f: f.clone(),
            radius,
            radius2: radius * radius,
            exit,
            in_csg: false,
        }
    }

    /// The 4-D start point of an object-space point.
    fn lift(&self, p: DVec3) -> Q {
        let (s, d) = self.f.slice;
        let w = (((d - s[0] * p.x) - s[1] * p.y) - s[2] * p.z) / s[3];
        [p.x, p.y, p.z, w]
    }

    /// One iteration from `z`; None when `z` has escaped (with its norm).
    fn step(&self, z: Q) -> Result<Q, f64> {
        let [x, y, zz, w] = z;
        let [cx, cy, cz, ct] = self.f.c;
        match (self.f.algebra, self.f.function) {
            (JuliaAlgebra::Quaternion, JuliaFunction::Cube) => {
                let d = y * y + zz * zz + w * w;
                let x2 = x * x;
                if d + x2 > self.exit {
                    return Err(d + x2);
                }
                let tmp = 3.0 * x2 - d;
                Ok([x * (x2 - 3.0 * d) + cx, y * tmp + cy, zz * tmp + cz, w * tmp + ct])
            }
            (JuliaAlgebra::Quaternion, _) => {
                let d = y * y + zz * zz + w * w;
                let x2 = x * x;
                if d + x2 > self.exit {
                    return Err(d + x2);
                }
                let x = 2.0 * x;
                Ok([x2 - d + cx, x * y + cy, x * zz + cz, x * w + ct])
            }
            (JuliaAlgebra::Hypercomplex, JuliaFunction::Sqr) => {
                let yz = y * y + zz * zz;
                let xw = x * x + w * w;
                if xw + yz > self.exit {
                    return Err(xw + yz);
                }
                Ok([
                    xw - yz + cx,
                    2.0 * (x * y - zz * w) + cy,
                    2.0 * (x * zz - w * y) + cz,
                    2.0 * (x * w + y * zz) + ct,
                ])
            }
            (JuliaAlgebra::Hypercomplex, f) => {
                let norm = x * x + y * y + zz * zz + w * w;
                if norm > self.exit {
                    return Err(norm);
                }
                let s = if f == JuliaFunction::Cube {
                    hsqr(z)
                } else {
                    hrecip(z).unwrap_or([0.0; 4])
                };
                Ok([s[0] + cx, s[1] + cy, s[2] + cz, s[3] + ct])
            }
        }
    }

    /// Iterates from `p`: whether it stays, the stack of iterates, and on
    /// escape the loop index and the escaped norm.
    fn iterate(&self, p: DVec3, stack: &mut Vec<Q>) -> Result<(), (usize, f64)> {
        stack.clear();
        stack.push(self.lift(p));
        for i in 1..=self.f.iterations {
            match self.step(stack[i - 1]) {
                Ok(z) => stack.push(z),
                Err(norm) => return Err((i, norm)),
            }
        }
        Ok(())
    }

    /// [`Julia::iterate`] with the march step: the precision inside, a
    /// distance estimate outside.
    fn d_iterate(&self, p: DVec3, d: DVec3, stack: &mut Vec<Q>) -> (bool, f64) {
        let (i, norm) = match self.iterate(p, stack) {
            Ok(()) => return (true, self.f.step),
            Err(e) => e,
        };
        if self.f.algebra == JuliaAlgebra::Hypercomplex {
            let h = self.normal_from(stack, i - 1);
            let mut step = h.dot(d);
            if step < -HTOL {
                step *= -2.0;
                if norm > self.f.step * step && norm < 30.0 * self.f.step * step {
                    return (false, norm / step);
                }
            }
            return (false, self.f.step);
        }
        let cube = self.f.function == JuliaFunction::Cube;
        let [mut x, mut y, mut z, mut w] = stack[0];
        let mut pow = if cube { 1.0 / 3.0 } else { 0.5 };
        for e in stack.iter().take(i).skip(1) {
            let [xx1, yy1, zz1, ww1] = *e;
            let (xx, yy, zz);
            if cube {
                xx = x * xx1 - y * yy1 - z * zz1 - w * ww1;
                yy = x * yy1 + y * xx1 - z * ww1 + w * zz1;
                zz = x * zz1 + y * ww1 + z * xx1 - w * yy1;
                w = x * ww1 - y * zz1 + z * yy1 + w * xx1;
                pow /= 3.0;
            } else {
                xx = x * xx1 - y * yy1 - z * zz1 - w * ww1;
                yy = x * yy1 + y * xx1 + w * zz1 - z * ww1;
                zz = x * zz1 + z * xx1 + y * ww1 - w * yy1;
                w = x * ww1 + w * xx1 + z * yy1 - y * zz1;
                pow /= 2.0;
            }
            x = xx;
            y = yy;
            z = zz;
        }
        (false, pow * (norm / (x * x + y * y + z * z + w * w)).sqrt() * norm.ln())
    }

    /// The gradient from the first `n_max` + 1 iterates on `stack`.
    fn normal_from(&self, stack: &[Q], n_max: usize) -> DVec3 {
        let at = |i: usize| stack.get(i).copied().unwrap_or([0.0; 4]);
        match self.f.algebra {
            JuliaAlgebra::Quaternion => {
                let mut rows = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]];
                let [mut x, mut y, mut z, mut w] = at(0);
                for i in 1..=n_max {
                    if self.f.function == JuliaFunction::Cube {
                        let tmp = y * y + z * z + w * w;
                        let x2 = x * x;
                        let x3 = x2 - tmp;
                        let x4 = 3.0 * x2 - tmp;
                        for r in rows.iter_mut() {
                            let [a, b, c, e] = *r;
                            let dt = 2.0 * (b * y + c * z + e * w);
                            let dt2 = 6.0 * x * a - dt;
                            *r = [
                                (a * x3 - x * dt) * 3.0,
                                b * x4 + y * dt2,
                                c * x4 + z * dt2,
                                e * x4 + w * dt2,
                            ];
                        }
                    } else {
                        for r in rows.iter_mut() {
                            let [a, b, c, e] = *r;
                            let t = a * x - b * y - c * z - e * w;
                            *r = [t, a * y + x * b, a * z + x * c, a * w + x * e];
                        }
                    }
                    [x, y, z, w] = at(i);
                }
                let dot = |r: [f64; 4]| r[0] * x + r[1] * y + r[2] * z + r[3] * w;
                DVec3::new(dot(rows[0]), dot(rows[1]), dot(rows[2]))
            }
            JuliaAlgebra::Hypercomplex => {
                let mut run = at(0);
                let mut pow = 2.0;
                for i in 1..n_max {
                    match self.f.function {
                        JuliaFunction::Reciprocal => {
                            let r = hrecip(at(i)).unwrap_or([0.0; 4]);
                            let s = hsqr(r);
                            run = hmult(run, [-s[0], -s[1], -s[2], -s[3]]);
                        }
                        _ => {
                            run = hmult(at(i), run);
                            pow *= 2.0;
                        }
                    }
                }
                let mut n = at(n_max);
                if self.f.function == JuliaFunction::Sqr {
                    n = n.map(|c| c * pow);
                }
                let [x, y, z, w] = run;
                DVec3::new(
                    x * n[0] + y * n[1] + z * n[2] + w * n[3],
                    -y * n[0] + x * n[1] - w * n[2] + z * n[3],
                    -z * n[0] - w * n[1] + x * n[2] + y * n[3],
                )
            }
        }
    }

    /// Pushes the surface crossings of a world ray.
    pub fn intersect(&self, ray: &Ray, transform: Option<&Transform>, out: &mut Vec<PrimHit>) {
        let mut stack = ITERATES.take();
        self.intersect_with(ray, transform, out, &mut stack);
        ITERATES.set(stack);
    }

    fn intersect_with(&self, ray: &Ray, transform: Option<&Transform>, out: &mut Vec<PrimHit>, stack: &mut Vec<Q>) {
        let (o, mut d, len) = match transform {
            Some(t) => {
                let d = t.inverse_direction(ray.direction);
                let l2 = d.dot(d);
                if l2 == 0.0 {
                    return;
                }
                let len = if l2 != 1.0 { 1.0 / l2.sqrt() } else { 1.0 };
                (t.inverse_point(ray.origin), d, len)
            }
            None => (ray.origin, ray.direction, 1.0),
        };
        if len != 1.0 {
            d *= len;
        }
        // The bounding sphere.
        let oc = DVec3::ZERO - o;
        let oc2 = oc.dot(oc);
        let tca = oc.dot(d);
        if oc2 >= self.radius2 && tca < 1e-10 {
            return;
        }
        let h2 = self.radius2 - oc2 + tca * tca;
        if h2 <= 1e-10 {
            return;
        }
        let mut depth = tca - h2.sqrt();
        let depth_max = tca + h2.sqrt();
        if depth_max < TOL {
            return;
        }
        if depth < TOL {
            depth = TOL;
        }
        let mut next = d * depth + o;
        let (mut cur, mut dist) = self.d_iterate(next, d, stack);
        if cur {
            next += d * (2.0 * TOL);
            depth += 2.0 * TOL;
            if depth > depth_max {
                return;
            }
            (cur, dist) = self.d_iterate(next, d, stack);
        }
        let prec = self.f.step;
        while depth < depth_max {
            let mut ip;
            let (nxt, dist_next);
            loop {
                if dist < prec {
                    dist = prec;
                }
                depth += dist;
                if depth > depth_max {
                    return;
                }
                ip = next;
                next += d * dist;
                let (n, dn) = self.d_iterate(next, d, stack);
                if n != cur {
                    depth -= dist;
                    nxt = n;
                    dist_next = dn;
                    break;
                }
                dist = dn;
            }
            while dist > TOL {
                dist *= 0.5;
                let mid = ip + d * dist;
                if self.iterate(mid, stack).is_ok() == cur {
                    ip = mid;
                    depth += dist;
                    if depth > depth_max {
                        return;
                    }
                }
            }
            if !cur {
                ip += d * dist;
                depth += dist;
            }
            out.push(PrimHit {
                t: depth * len,
                kind: 0,
                param: 0.0,
            });
            if !self.in_csg {
                return;
            }
            dist = dist_next;
            cur = nxt;
        }
    }

    /// The unit normal at world point `p`.
    pub fn normal(&self, p: DVec3, transform: Option<&Transform>) -> DVec3 {
        let local = transform.map_or(p, |t| t.inverse_point(p));
        let mut stack = ITERATES.take();
        let _ = self.iterate(local, &mut stack);
        let n = self.normal_from(&stack, self.f.iterations);
        ITERATES.set(stack);
        let n = match transform {
            Some(t) => t.normal(n),
            None => n,
        };
        n.normalize_or_zero()
    }

    /// Whether a local point stays in the set.
    pub fn inside_local(&self, p: DVec3) -> bool {
        let mut stack = ITERATES.take();
        let inside = self.iterate(p, &mut stack).is_ok();
        ITERATES.set(stack);
        inside
    }

    /// The local bounding box (the bounding sphere's cube).
    pub fn local_bounds(&self) -> (DVec3, DVec3) {
        (DVec3::splat(-self.radius), DVec3::splat(self.radius))
    }
}
