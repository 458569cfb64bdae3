//! Parametric surfaces as POV-Ray finds them: the (u, v) rectangle is split
//! in halves, longer side first, as long as the ray still crosses the box
//! that bounds x(u, v), y(u, v) and z(u, v) over the patch (bounds from the
//! corner values and `max_gradient`), until the ray's interval through a
//! patch is shorter than `accuracy`; the nearest such patch is the hit.
//! Only that one hit is reported (the surface has no inside), and its
//! normal comes from finite differences at the patch's corner.

use super::{world_normal, PrimHit, EPSILON};
use crate::pattern::PatternContext;
use crate::ray::Ray;
use glam::DVec3;
use rovray_scene::{Function, IsoContainer, Parametric, Transform};
use std::sync::Arc;

/// POV-Ray's cap on sector numbers.
const MAX_SECTOR: i64 = 10_000_000;
/// Depth of the subdivision stack (POV-Ray's fixed arrays).
const STACK: usize = 32;

/// Bounds of each function over the sectors of the first levels.
#[derive(Clone, Debug)]
struct Precomputed {
    sectors: [i64; 3],
    low: [Vec<f64>; 3],
    hi: [Vec<f64>; 3],
}

/// A parametric surface, prepared.
#[derive(Clone, Debug)]
pub struct ParametricShape {
    functions: [Arc<Function>; 3],
    patterns: Arc<PatternContext>,
    container: IsoContainer,
    uv_min: [f64; 2],
    uv_max: [f64; 2],
    accuracy: f64,
    max_gradient: f64,
    precomputed: Option<Precomputed>,
}

/// Bounds of a function between two values `dx` apart, assuming it reaches
/// its maximum gradient over the whole span.
fn interval(dx: f64, a: f64, b: f64, max_gradient: f64) -> (f64, f64) {
    let dy = (a - b).abs();
    let ofs = (max_gradient * (dx - dy / max_gradient) / 2.0).max(0.0);
    (a.min(b) - ofs, a.max(b) + ofs)
}

impl ParametricShape {
    /// Prepares the surface, precomputing bounds where asked.
    pub fn new(p: &Parametric, patterns: Arc<PatternContext>) -> Self {
        let mut shape = ParametricShape {
            functions: p.functions.clone(),
            patterns,
            container: p.container,
            uv_min: p.uv_min,
            uv_max: p.uv_max,
            accuracy: p.accuracy,
            max_gradient: p.max_gradient,
            precomputed: None,
        };
        if let Some((depth, flags)) = p.precompute {
            let n = 1usize << depth;
            let mut pre = Precomputed {
                sectors: flags.map(|f| if f { n as i64 } else { 0 }),
                low: flags.map(|f| if f { vec![0.0; n] } else { Vec::new() }),
                hi: flags.map(|f| if f { vec![0.0; n] } else { Vec::new() }),
            };
            let last = 1usize << (depth - 1);
            shape.precompute(&mut pre, last, 1, p.uv_min, p.uv_max);
            shape.precomputed = Some(pre);
        }
        shape
    }

    fn eval(&self, k: usize, u: f64, v: f64) -> f64 {
        crate::function::call(&self.functions[k], &[u, v, 0.0], &self.patterns)[0]
    }

    /// Bounds of function `k` over the patch `low`–`hi` (less `accuracy`,
    /// as POV-Ray subtracts it).
    fn bounds(&self, k: usize, low: [f64; 2], hi: [f64; 2]) -> (f64, f64) {
        let a = self.accuracy;
        let f00 = self.eval(k, low[0], low[1]) - a;
        let f01 = self.eval(k, low[0], hi[1]) - a;
        let f10 = self.eval(k, hi[0], low[1]) - a;
        let f11 = self.eval(k, hi[0], hi[1]) - a;
        let g = self.max_gradient;
        let (min0, max0) = interval(hi[1] - low[1], f00, f01, g);
        let (min1, max1) = interval(hi[1] - low[1], f10, f11, g);
        let (_, hi_bound) = interval(hi[0] - low[0], max0, max1, g);
        let (lo_bound, _) = interval(hi[0] - low[0], min0, min1, g);
        (lo_bound, hi_bound)
    }

    /// POV-Ray's precomputation: node `node` covers the patch; leaves are
    /// the nodes from `last` on.
    fn precompute(&self, pre: &mut Precomputed, last: usize, node: usize, low: [f64; 2], hi: [f64; 2]) {
        if node >= last {
            for k in 0..3 {
                if pre.sectors[k] > 0 {
                    let (l, h) = self.bounds(k, low, hi);
                    pre.low[k][node] = l;
                    pre.hi[k][node] = h;
                }
            }
            return;
        }
        if hi[0] - low[0] < hi[1] - low[1] {
            let mid = (low[1] + hi[1]) / 2.0;
            self.precompute(pre, last, 2 * node, low, [hi[0], mid]);
            self.precompute(pre, last, 2 * node + 1, [low[0], mid], hi);
        } else {
            let mid = (low[0] + hi[0]) / 2.0;
            self.precompute(pre, last, 2 * node, low, [mid, hi[1]]);
            self.precompute(pre, last, 2 * node + 1, [mid, low[1]], hi);
        }
        for k in 0..3 {
            if pre.sectors[k] > 0 {
                let (a, b) = (2 * node, 2 * node + 1);
                pre.hi[k][node] = if pre.hi[k][a] > pre.hi[k][b] {
                    pre.hi[k][a]
                } else {
                    pre.hi[k][b]
                };
                pre.low[k][node] = if pre.low[k][a] < pre.low[k][b] {
                    pre.low[k][a]
                } else {
                    pre.low[k][b]
                };
            }
        }
    }

    /// The ray's interval inside the container, in world-ray units.
    fn container_span(&self, p: DVec3, d: DVec3) -> Option<(f64, f64)> {
        super::isosurface::container_span(&self.container, p, d).map(|(a, _, b, _)| (a, b))
    }

    /// Bounds of function `k` over the patch of `sector`.
    fn sector_bounds(&self, k: usize, sector: i64, low: [f64; 2], hi: [f64; 2]) -> (f64, f64) {
        if let Some(pre) = &self.precomputed {
            // POV-Ray never takes z's bounds for sector 0.
            if sector < pre.sectors[k] && (k < 2 || sector > 0) {
                return (pre.low[k][sector as usize], pre.hi[k][sector as usize]);
            }
        }
        self.bounds(k, low, hi)
    }

    /// Pushes the nearest hit of a world ray; its kind holds v (as `f32`
    /// bits) and its parameter u, for the normal.
    pub fn intersect(&self, ray: &Ray, transform: Option<&Transform>, out: &mut Vec<PrimHit>) {
        let (p, d) = match transform {
            Some(t) => (t.inverse_point(ray.origin), t.inverse_direction(ray.direction)),
            None => (ray.origin, ray.direction),
        };
        let Some((mut depth1, depth2)) = self.container_span(p, d) else {
            return;
        };
        if depth1 == depth2 {
            depth1 = 0.0;
        }
        depth1 += 4.0 * self.accuracy;
        if depth1 > depth2 {
            return;
        }
        let mut low = [[0.0f64; 2]; STACK];
        let mut hi = [[0.0f64; 2]; STACK];
        let mut sector = [0i64; STACK];
        low[0] = self.uv_min;
        hi[0] = self.uv_max;
        sector[0] = 1;
        let mut result = f64::INFINITY;
        let mut uv = [0.0; 2];
        let mut i: isize = 0;
        'patches: while i >= 0 {
            let k = i as usize;
            let (lo_v, hi_v) = (low[k], hi[k]);
            let mut len = hi_v[0] - lo_v[0];
            let mut split = 0;
            if hi_v[1] - lo_v[1] > len {
                len = hi_v[1] - lo_v[1];
                split = 1;
            }
            let mut potential = 0.0;
            let mut t_len: f64 = 0.0;
            // The ray's interval through each coordinate's slab, which
            // must overlap the container's and the other coordinates'.
            let mut spans: [Option<(f64, f64)>; 3] = [None; 3];
            for axis in 0..3 {
                let (l, h) = self.sector_bounds(axis, sector[k], lo_v, hi_v);
                if (d[axis] - 0.0).abs() < EPSILON {
                    if h < p[axis] || l > p[axis] {
                        i -= 1;
                        continue 'patches;
                    }
                    continue;
                }
                let mut a = (h - p[axis]) / d[axis];
                let mut b = (l - p[axis]) / d[axis];
                if a > b {
                    std::mem::swap(&mut a, &mut b);
                }
                if a > depth2 || b < depth1 {
                    i -= 1;
                    continue 'patches;
                }
                potential = a;
                if potential > result {
                    i -= 1;
                    continue 'patches;
                }
                for (pa, pb) in spans[..axis].iter().flatten() {
                    if a > *pb || b < *pa {
                        i -= 1;
                        continue 'patches;
                    }
                }
                // The widest interval (each is non-negative).
                if b - a > t_len {
                    t_len = b - a;
                }
                spans[axis] = Some((a, b));
            }
            if len > t_len {
                len = t_len;
            }
            if len < self.accuracy || k + 1 >= STACK {
                if result > potential && potential > depth1 {
                    result = potential;
                    uv = lo_v;
                }
                i -= 1;
            } else {
                sector[k] = (sector[k] * 2).min(MAX_SECTOR);
                sector[k + 1] = sector[k];
                sector[k] += 1;
                low[k + 1] = lo_v;
                hi[k + 1] = hi_v;
                let mid = (hi[k + 1][split] + low[k + 1][split]) / 2.0;
                hi[k + 1][split] = mid;
                low[k][split] = mid;
                i += 1;
            }
        }
        if result < depth2 {
            out.push(PrimHit {
                t: result,
                kind: (uv[1] as f32).to_bits(),
                param: uv[0],
            });
        }
    }

    /// uv coordinates of a hit: the surface's own (u, v) (v from the kind,
    /// u the parameter).
    pub fn uv(kind: u32, u: f64) -> [f64; 2] {
        [u, f32::from_bits(kind) as f64]
    }

    /// The normal at parameters (u, v) from finite differences.
    pub fn normal(&self, kind: u32, u: f64, transform: Option<&Transform>) -> DVec3 {
        let v = f32::from_bits(kind) as f64;
        let a = self.accuracy;
        let f = |u: f64, v: f64| DVec3::new(self.eval(0, u, v), self.eval(1, u, v), self.eval(2, u, v));
        let base = f(u, v);
        let ru = -base + f(u + a, v);
        let rv = -base + f(u, v + a);
        match transform {
            Some(_) => world_normal(ru.cross(rv), transform),
            None => super::normalize(ru.cross(rv)),
        }
    }

    /// Local bounding box: the container's.
    pub fn local_bounds(&self) -> (DVec3, DVec3) {
        match self.container {
            IsoContainer::Box { min, max } => (min, max),
            IsoContainer::Sphere { centre, radius } => (centre - radius, centre + radius),
        }
    }
}
