//! Bicubic Bézier patches as POV-Ray 3.7 traces them: a tree of
//! de Casteljau sub-patches (split until flat enough or `u_steps` /
//! `v_steps` deep) with bounding spheres; each leaf is two flat triangles
//! between its corner points, shaded with the patch's own normals at the
//! triangle corners.

use super::PrimHit;
use crate::ray::Ray;
use glam::{DVec2, DVec3};
use rovray_scene::BicubicPatch;

/// Degeneracy tolerance of every test.
const EPS: f64 = 1e-10;
/// Hits closer than this are dropped.
const MIN_DEPTH: f64 = 1e-5;

type Points = [[DVec3; 4]; 4];

/// One flat triangle of a leaf with what its hits and normals need.
#[derive(Clone, Debug)]
struct Tri {
    v0: DVec3,
    /// Rows of the inverse of (edge 1, edge 2, unit normal).
    inv: [DVec3; 3],
    /// Patch normals at the three corners.
    normals: [DVec3; 3],
    /// Patch parameters (u, v) at the three corners.
    uv: [(f64, f64); 3],
}

/// A node of the subdivision tree.
#[derive(Clone, Debug)]
struct Node {
    centre: DVec3,
    radius2: f64,
    /// Child node indices, or the leaf's triangles.
    kind: NodeKind,
}

#[derive(Clone, Debug)]
enum NodeKind {
    Inner(Vec<usize>),
    Leaf(Box<[Option<Tri>; 2]>),
}

/// A prepared patch.
#[derive(Clone, Debug)]
pub struct Bicubic {
    nodes: Vec<Node>,
    lo: DVec3,
    hi: DVec3,
    /// `uv_vectors`: the texture coordinates of the corners.
    st: [DVec2; 4],
}

/// The point halfway between two points.
fn half(a: DVec3, b: DVec3) -> DVec3 {
    DVec3::new(0.5 * (a.x + b.x), 0.5 * (a.y + b.y), 0.5 * (a.z + b.z))
}

/// The de Casteljau halves of a row of four points.
fn split_row(a: [DVec3; 4]) -> ([DVec3; 4], [DVec3; 4]) {
    let l1 = half(a[0], a[1]);
    let h = half(a[1], a[2]);
    let l2 = half(l1, h);
    let r2 = half(a[2], a[3]);
    let r1 = half(h, r2);
    let l3 = half(l2, r1);
    ([a[0], l1, l2, l3], [l3, r1, r2, a[3]])
}

/// Halves along u (the first index).
fn split_u(q: &Points) -> (Points, Points) {
    let (mut l, mut r) = (*q, *q);
    for j in 0..4 {
        let (a, b) = split_row([q[0][j], q[1][j], q[2][j], q[3][j]]);
        for k in 0..4 {
            l[k][j] = a[k];
            r[k][j] = b[k];
        }
    }
    (l, r)
}

/// Halves along v (the second index).
fn split_v(q: &Points) -> (Points, Points) {
    let (mut l, mut r) = (*q, *q);
    for i in 0..4 {
        let (a, b) = split_row(q[i]);
        l[i] = a;
        r[i] = b;
    }
    (l, r)
}

fn sum_sqr(v: DVec3) -> f64 {
    v.x * v.x + v.y * v.y + v.z * v.z
}

/// The largest distance of the control points from the plane of three
/// corners, or −1 for a degenerate patch.
fn flatness(q: &Points) -> f64 {
    let same = |a: DVec3, b: DVec3| (a - b).length() < EPS;
    let v0 = q[0][0];
    let mut v1 = q[0][3];
    let v2;
    if same(v0, v1) {
        v1 = q[3][3];
        if same(v0, v1) {
            return -1.0;
        }
        v2 = q[3][0];
        if same(v1, v2) {
            return -1.0;
        }
    } else {
        v2 = q[3][0];
        if same(v1, v2) {
            return -1.0;
        }
    }
    let a = v0 - v1;
    let b = v2 - v1;
    let mut n = a.cross(b);
    let nn = sum_sqr(n);
    if nn <= EPS * sum_sqr(a) * sum_sqr(b) {
        return -1.0;
    }
    n *= 1.0 / nn.sqrt();
    let dp = 0.0 - n.dot(v0);
    let len = n.length();
    let mut dist: f64 = 0.0;
    for p in q.iter().flatten() {
        let d = if len < EPS { 0.0 } else { ((p.dot(n) + dp) / len).abs() };
        if d > dist {
            dist = d;
        }
    }
    dist
}

/// The patch normal ∂P/∂u × ∂P/∂v at (u, v), or (1, 0, 0) where degenerate.
fn patch_normal(cp: &Points, u: f64, v: f64) -> DVec3 {
    const C: [f64; 4] = [1.0, 3.0, 3.0, 1.0];
    let powers = |t: f64| {
        let (mut p, mut q, mut dp, mut dq) = ([1.0; 4], [1.0; 4], [0.0; 4], [0.0; 4]);
        for i in 1..4 {
            p[i] = p[i - 1] * t;
            q[i] = q[i - 1] * (1.0 - t);
            dp[i] = i as f64 * p[i - 1];
            dq[i] = -(i as f64) * q[i - 1];
        }
        (p, q, dp, dq)
    };
    let (pu, qu, dpu, dqu) = powers(u);
    let (pv, qv, dpv, dqv) = powers(v);
    let mut du = DVec3::ZERO;
    let mut dv = DVec3::ZERO;
    for i in 0..4 {
        for j in 0..4 {
            let c = C[i] * C[j];
            let ut = pu[i] * qu[3 - i];
            let vt = pv[j] * qv[3 - j];
            du += cp[i][j] * (c * vt * (dpu[i] * qu[3 - i] + pu[i] * dqu[3 - i]));
            dv += cp[i][j] * (c * ut * (dpv[j] * qv[3 - j] + pv[j] * dqv[3 - j]));
        }
    }
    let n = du.cross(dv);
    let t = n.dot(n);
    if t > EPS * sum_sqr(du) * sum_sqr(dv) {
        n * (1.0 / t.sqrt())
    } else {
        DVec3::X
    }
}

/// POV-Ray's 3×3 inverse: row k is column k of the true inverse.
fn inverse3(m0: DVec3, m1: DVec3, m2: DVec3) -> Option<[DVec3; 3]> {
    let o0 = DVec3::new(
        m1.y * m2.z - m1.z * m2.y,
        -(m1.x * m2.z - m1.z * m2.x),
        m1.x * m2.y - m1.y * m2.x,
    );
    let o1 = DVec3::new(
        -(m0.y * m2.z - m0.z * m2.y),
        m0.x * m2.z - m0.z * m2.x,
        -(m0.x * m2.y - m0.y * m2.x),
    );
    let o2 = DVec3::new(
        m0.y * m1.z - m0.z * m1.y,
        -(m0.x * m1.z - m0.z * m1.x),
        m0.x * m1.y - m0.y * m1.x,
    );
    let det = m0.x * m1.y * m2.z + m0.y * m1.z * m2.x + m0.z * m1.x * m2.y
        - m0.z * m1.y * m2.x
        - m0.x * m1.z * m2.y
        - m0.y * m1.x * m2.z;
    if det.abs() < EPS {
        return None;
    }
    let k = 1.0 / det;
    Some([o0 * k, o1 * k, o2 * k])
}

/// A leaf triangle with corner parameters `uv`, or None if degenerate.
fn triangle(cp: &Points, v: [DVec3; 3], uv: [(f64, f64); 3]) -> Option<Tri> {
    let b0 = v[1] - v[0];
    let b1 = v[2] - v[0];
    let mut b2 = b0.cross(b1);
    let dd = b2.dot(b2);
    if dd <= EPS * sum_sqr(b1) * sum_sqr(b0) {
        return None;
    }
    b2 *= 1.0 / dd.sqrt();
    let inv = inverse3(b0, b1, b2)?;
    let normals = uv.map(|(u, w)| patch_normal(cp, u, w));
    Some(Tri {
        v0: v[0],
        inv,
        normals,
        uv,
    })
}

impl Bicubic {
    /// Builds the subdivision tree of a patch.
    pub fn new(patch: &BicubicPatch) -> Self {
        let cp = &patch.points;
        let mut b = Bicubic {
            nodes: Vec::new(),
            lo: DVec3::splat(f64::MAX),
            hi: DVec3::splat(f64::MIN),
            st: patch.uv,
        };
        for p in cp.iter().flatten() {
            b.lo = b.lo.min(*p);
            b.hi = b.hi.max(*p);
        }
        b.node(patch, cp, (0.0, 1.0, 0.0, 1.0), 0);
        b
    }

    fn node(&mut self, patch: &BicubicPatch, q: &Points, (u0, u1, v0, v1): (f64, f64, f64, f64), depth: i64) -> usize {
        let mut c = DVec3::ZERO;
        for p in q.iter().flatten() {
            c += *p;
        }
        let c = c / 16.0;
        let mut r2: f64 = 0.0;
        for p in q.iter().flatten() {
            let d = *p - c;
            let dist = d.x * d.x + d.y * d.y + d.z * d.z;
            if dist > r2 {
                r2 = dist;
            }
        }
        let index = self.nodes.len();
        self.nodes.push(Node {
            centre: c,
            radius2: r2,
            kind: NodeKind::Inner(Vec::new()),
        });
        let d = flatness(q);
        let flat = d >= 0.0 && d < patch.flatness;
        let (su, sv) = (depth < patch.u_steps, depth < patch.v_steps);
        let kind = if flat || (!su && !sv) {
            let cp = &patch.points;
            let t1 = triangle(cp, [q[0][0], q[0][3], q[3][3]], [(u0, v0), (u0, v1), (u1, v1)]);
            let t2 = triangle(cp, [q[0][0], q[3][3], q[3][0]], [(u0, v0), (u1, v1), (u1, v0)]);
            NodeKind::Leaf(Box::new([t1, t2]))
        } else {
            let (um, vm) = ((u0 + u1) / 2.0, (v0 + v1) / 2.0);
            let mut children = Vec::new();
            if !su {
                let (l, h) = split_v(q);
                children.push(self.node(patch, &l, (u0, u1, v0, vm), depth + 1));
                children.push(self.node(patch, &h, (u0, u1, vm, v1), depth + 1));
            } else if !sv {
                let (l, h) = split_u(q);
                children.push(self.node(patch, &l, (u0, um, v0, v1), depth + 1));
                children.push(self.node(patch, &h, (um, u1, v0, v1), depth + 1));
            } else {
                let (l, h) = split_u(q);
                for (half_u, (a, b)) in [(l, (u0, um)), (h, (um, u1))] {
                    let (lv, hv) = split_v(&half_u);
                    children.push(self.node(patch, &lv, (a, b, v0, vm), depth + 1));
                    children.push(self.node(patch, &hv, (a, b, vm, v1), depth + 1));
                }
            }
            NodeKind::Inner(children)
        };
        self.nodes[index].kind = kind;
        index
    }

    /// Pushes every hit of a world ray (most recent first, as POV-Ray pops
    /// its stack, so a tie goes to the later triangle).
    pub fn intersect(&self, ray: &Ray, out: &mut Vec<PrimHit>) {
        let start = out.len();
        self.visit(0, ray, out);
        out[start..].reverse();
    }

    fn visit(&self, index: usize, ray: &Ray, out: &mut Vec<PrimHit>) {
        let node = &self.nodes[index];
        let v = node.centre - ray.origin;
        let dist1 = v.x * v.x + v.y * v.y + v.z * v.z;
        if dist1 >= node.radius2 {
            let d = ray.direction;
            let t = v.x * d.x + v.y * d.y + v.z * d.z;
            let dist2 = t * t;
            if !(dist2 > 0.0 && dist1 - dist2 <= node.radius2 + EPS) {
                return;
            }
        }
        match &node.kind {
            NodeKind::Inner(children) => {
                for &c in children {
                    self.visit(c, ray, out);
                }
            }
            NodeKind::Leaf(tris) => {
                for (k, tri) in tris.iter().enumerate() {
                    if let Some(tri) = tri {
                        if let Some(t) = hit_triangle(tri, ray) {
                            out.push(PrimHit {
                                t,
                                kind: (index * 2 + k) as u32,
                                param: 0.0,
                            });
                        }
                    }
                }
            }
        }
    }

    /// The texture coordinates at world point `p` of a hit on triangle
    /// `kind`: the patch parameters there (interpolated over the triangle)
    /// mapped bilinearly onto the `uv_vectors` corners, v running along the
    /// first edge and u across, as POV-Ray maps them.
    pub fn uv(&self, p: DVec3, kind: u32) -> [f64; 2] {
        let NodeKind::Leaf(tris) = &self.nodes[kind as usize / 2].kind else {
            return [0.0, 0.0];
        };
        let Some(tri) = &tris[kind as usize % 2] else {
            return [0.0, 0.0];
        };
        let q = p - tri.v0;
        let (a, b) = (q.dot(tri.inv[0]), q.dot(tri.inv[1]));
        let r = 1.0 - a - b;
        let [c0, c1, c2] = tri.uv;
        let u = r * c0.0 + a * c1.0 + b * c2.0;
        let v = r * c0.1 + a * c1.1 + b * c2.1;
        let st = &self.st;
        let lower = st[0] + (st[1] - st[0]) * v;
        let upper = st[3] + (st[2] - st[3]) * v;
        let t = lower + (upper - lower) * u;
        [t.x, t.y]
    }

    /// The smooth normal at world point `p` of a hit on triangle `kind`.
    pub fn normal(&self, p: DVec3, kind: u32) -> DVec3 {
        let NodeKind::Leaf(tris) = &self.nodes[kind as usize / 2].kind else {
            return DVec3::X;
        };
        let Some(tri) = &tris[kind as usize % 2] else {
            return DVec3::X;
        };
        let q = p - tri.v0;
        let (a, b) = (q.dot(tri.inv[0]), q.dot(tri.inv[1]));
        let r = 1.0 - a - b;
        let mut n = DVec3::ZERO;
        n += tri.normals[0] * r;
        n += tri.normals[1] * a;
        n += tri.normals[2] * b;
        let t = n.dot(n);
        if t > EPS {
            n * (1.0 / t.sqrt())
        } else {
            DVec3::X
        }
    }

    /// The box of the control points.
    pub fn bounds(&self) -> (DVec3, DVec3) {
        (self.lo, self.hi)
    }
}

/// The depth of a ray's hit on a leaf triangle (edges inclusive).
fn hit_triangle(tri: &Tri, ray: &Ray) -> Option<f64> {
    let (o, d) = (ray.origin, ray.direction);
    let den = d.dot(tri.inv[2]);
    if den.abs() < EPS {
        return None;
    }
    let depth = (tri.v0 - o).dot(tri.inv[2]) / den;
    if depth < MIN_DEPTH {
        return None;
    }
    let p = o + d * depth;
    let q = p - tri.v0;
    let (a, b) = (q.dot(tri.inv[0]), q.dot(tri.inv[1]));
    if a < 0.0 || b < 0.0 || a + b > 1.0 {
        return None;
    }
    Some(depth)
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec2;

    fn flat_patch(steps: i64) -> BicubicPatch {
        let mut points = [[DVec3::ZERO; 4]; 4];
        for (i, row) in points.iter_mut().enumerate() {
            for (j, p) in row.iter_mut().enumerate() {
                *p = DVec3::new(i as f64, j as f64, 0.0);
            }
        }
        BicubicPatch {
            points,
            flatness: 0.0,
            u_steps: steps,
            v_steps: steps,
            uv: [DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::Y],
        }
    }

    #[test]
    fn a_flat_patch_is_hit_at_its_plane_with_a_unit_normal() {
        let b = Bicubic::new(&flat_patch(2));
        assert_eq!(b.nodes.len(), 1 + 4 + 16);
        let mut out = Vec::new();
        b.intersect(&Ray::new(DVec3::new(1.3, 1.7, -5.0), DVec3::Z), &mut out);
        assert!(!out.is_empty());
        assert!(out.iter().all(|h| (h.t - 5.0).abs() < 1e-12));
        let n = b.normal(DVec3::new(1.3, 1.7, 0.0), out[0].kind);
        assert!((n.z.abs() - 1.0).abs() < 1e-12, "{n}");
    }

    #[test]
    fn de_casteljau_halves_meet_at_the_curve_midpoint() {
        let row = [
            DVec3::ZERO,
            DVec3::X,
            DVec3::new(2.0, 1.0, 0.0),
            DVec3::new(3.0, 1.0, 0.0),
        ];
        let (l, r) = split_row(row);
        assert_eq!(l[3], r[0]);
        assert_eq!(l[3], DVec3::new(1.5, 0.5, 0.0));
    }
}
