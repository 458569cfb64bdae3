//! Finding intersections: all hits of an object tree along a ray (CSG by
//! POV-Ray's rules: a child's surface point is kept when it lies inside, or
//! for merge outside, the other children), inside tests, and the closest hit
//! over the scene.

use crate::prepare::{Leaf, Node, PreparedScene};
use crate::ray::{Ray, RayKind};
use glam::DVec3;
use rovray_scene::CsgOp;

/// An intersection with a leaf.
#[derive(Clone, Copy, Debug)]
pub struct Hit {
    /// Distance along the ray.
    pub t: f64,
    /// Index of the leaf hit.
    pub leaf: u32,
    /// Which part of the primitive was hit (for its normal).
    pub kind: u8,
}

impl Hit {
    /// The leaf's outward unit normal at the hit (before `inverse`).
    pub fn normal(&self, scene: &PreparedScene, p: DVec3) -> DVec3 {
        let l = &scene.leaves[self.leaf as usize];
        l.prim.normal(p, self.kind, l.transform.as_deref())
    }
}

fn skipped(scene: &PreparedScene, leaf: &Leaf, kind: RayKind) -> bool {
    let f = &scene.materials[leaf.material as usize].flags;
    match kind {
        RayKind::Image => f.no_image,
        RayKind::Reflection => f.no_reflection,
        RayKind::Shadow => f.no_shadow,
    }
}

/// Whether world point `p` is inside `node`.
pub fn inside(scene: &PreparedScene, node: &Node, p: DVec3) -> bool {
    match node {
        Node::Leaf(i) => {
            let l = &scene.leaves[*i as usize];
            l.prim.inside(p, l.transform.as_deref()) != l.inverse
        }
        Node::Csg { op, children } => match op {
            CsgOp::Union | CsgOp::Merge => children.iter().any(|c| inside(scene, c, p)),
            CsgOp::Intersection => children.iter().all(|c| inside(scene, c, p)),
        },
    }
}

/// Appends every hit of `node` along `ray` to `out`.
pub fn all_hits(
    scene: &PreparedScene,
    node: &Node,
    ray: &Ray,
    kind: RayKind,
    out: &mut Vec<Hit>,
    prim_scratch: &mut Vec<crate::shapes::PrimHit>,
) {
    match node {
        Node::Leaf(i) => {
            let l = &scene.leaves[*i as usize];
            if skipped(scene, l, kind) {
                return;
            }
            prim_scratch.clear();
            l.prim.intersect(ray, l.transform.as_deref(), prim_scratch);
            out.extend(prim_scratch.iter().map(|h| Hit {
                t: h.t,
                leaf: *i,
                kind: h.kind,
            }));
        }
        Node::Csg { op, children } => {
            for (i, child) in children.iter().enumerate() {
                let start = out.len();
                all_hits(scene, child, ray, kind, out, prim_scratch);
                if *op == CsgOp::Union {
                    continue;
                }
                let mut w = start;
                for r in start..out.len() {
                    let h = out[r];
                    let p = ray.at(h.t);
                    let others = children.iter().enumerate().filter(|&(j, _)| j != i);
                    let keep = match op {
                        CsgOp::Intersection => others.clone().all(|(_, c)| inside(scene, c, p)),
                        _ => !others.clone().any(|(_, c)| inside(scene, c, p)),
                    };
                    if keep {
                        out[w] = h;
                        w += 1;
                    }
                }
                out.truncate(w);
            }
        }
    }
}

/// Slab test of a ray against a box: may the ray hit it within `max_t`?
pub fn hits_box(ray: &Ray, inv_dir: DVec3, lo: DVec3, hi: DVec3, max_t: f64) -> bool {
    let t1 = (lo - ray.origin) * inv_dir;
    let t2 = (hi - ray.origin) * inv_dir;
    let tmin = t1.min(t2);
    let tmax = t1.max(t2);
    let near = tmin.x.max(tmin.y).max(tmin.z).max(0.0);
    let far = tmax.x.min(tmax.y).min(tmax.z).min(max_t);
    // Allow for rounding at grazing angles: the exact test follows anyway.
    near <= far * (1.0 + 1e-9) + 1e-9
}

/// Scratch buffers reused across rays of one thread.
#[derive(Default)]
pub struct Scratch {
    hits: Vec<Hit>,
    prims: Vec<crate::shapes::PrimHit>,
}

/// The closest hit with `min_t < t < max_t`, skipping objects by `kind`.
pub fn closest_hit(
    scene: &PreparedScene,
    ray: &Ray,
    kind: RayKind,
    min_t: f64,
    max_t: f64,
    scratch: &mut Scratch,
) -> Option<Hit> {
    let inv_dir = ray.direction.recip();
    let mut best: Option<Hit> = None;
    let mut limit = max_t;
    for root in &scene.roots {
        if let Some((lo, hi)) = root.bounds {
            if !hits_box(ray, inv_dir, lo, hi, limit) {
                continue;
            }
        }
        scratch.hits.clear();
        all_hits(scene, &root.node, ray, kind, &mut scratch.hits, &mut scratch.prims);
        for h in &scratch.hits {
            if h.t > min_t && h.t < limit {
                limit = h.t;
                best = Some(*h);
            }
        }
    }
    best
}
