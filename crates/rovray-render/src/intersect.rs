//! Finding intersections: all hits of an object tree along a ray (CSG by
//! POV-Ray's rules: a child's surface point is kept when it lies inside, or
//! for merge outside, the other children), inside tests, and the closest hit
//! over the scene.

use crate::bvh::{Aabb, BoxRay};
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
    pub kind: u32,
    /// Where on that part (spline parameter).
    pub param: f64,
}

impl Hit {
    /// The leaf's outward unit normal at the hit (before `inverse`).
    pub fn normal(&self, scene: &PreparedScene, p: DVec3) -> DVec3 {
        let l = &scene.leaves[self.leaf as usize];
        l.prim.normal(p, self.kind, self.param, l.transform.as_deref())
    }
}

fn skipped(scene: &PreparedScene, leaf: &Leaf, kind: RayKind) -> bool {
    let f = &scene.materials[leaf.material as usize].flags;
    match kind {
        RayKind::Image => f.no_image,
        RayKind::Reflection => f.no_reflection,
        RayKind::Shadow => f.no_shadow,
        RayKind::Probe => false,
    }
}

/// POV-Ray's bounding box test: the ray enters the box before `max_t`
/// and leaves it beyond the minimum hit depth.
fn crosses_box(ray: &BoxRay, lo: DVec3, hi: DVec3, max_t: f64) -> bool {
    let t1 = (lo - ray.origin) * ray.inv_dir;
    let t2 = (hi - ray.origin) * ray.inv_dir;
    let tmin = t1.min(t2).max_element();
    let tmax = t1.max(t2).min_element();
    tmin <= tmax && tmin < max_t && tmax > BOUND_MIN_DEPTH
}

/// Hits of a bound object closer than this do not count.
const BOUND_MIN_DEPTH: f64 = 1e-4;

/// Whether `p` lies in the bounds (always, for unbounded).
fn contains(bounds: &Option<Aabb>, p: DVec3) -> bool {
    bounds.is_none_or(|(lo, hi)| p.cmpge(lo).all() && p.cmple(hi).all())
}

/// Whether world point `p` is inside `node`.
pub fn inside(scene: &PreparedScene, node: &Node, p: DVec3) -> bool {
    match node {
        Node::Leaf(i) => {
            let l = &scene.leaves[*i as usize];
            l.prim.inside(p, l.transform.as_deref()) != l.inside_inverted
        }
        Node::Clipped { inner, clips, .. } => clips.iter().all(|c| inside(scene, c, p)) && inside(scene, inner, p),
        Node::Csg {
            op,
            children,
            bounds,
            boxed,
        } => {
            let inside_child =
                |((c, b), &boxed): ((&Node, &Option<Aabb>), &bool)| (!boxed || contains(b, p)) && inside(scene, c, p);
            let mut pairs = children.iter().zip(bounds).zip(boxed);
            match op {
                CsgOp::Union | CsgOp::Merge => pairs.any(inside_child),
                CsgOp::Intersection => pairs.all(inside_child),
            }
        }
    }
}

/// Whether `p` is inside each child of a CSG node but child `skip`, in
/// order, lazily (a point outside a child's bounds is outside a boxed child).
fn inside_others<'n>(
    scene: &'n PreparedScene,
    (children, bounds, boxed): (&'n [Node], &'n [Option<Aabb>], &'n [bool]),
    skip: usize,
    p: DVec3,
) -> impl Iterator<Item = bool> + 'n {
    children
        .iter()
        .zip(bounds)
        .zip(boxed)
        .enumerate()
        .filter(move |&(j, _)| j != skip)
        .map(move |(_, ((c, b), &boxed))| (!boxed || contains(b, p)) && inside(scene, c, p))
}

/// Appends every hit of `node` along `ray` to `out`.
pub fn all_hits(
    scene: &PreparedScene,
    node: &Node,
    ray: &Ray,
    box_ray: &BoxRay,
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
                param: h.param,
            }));
        }
        Node::Clipped { inner, clips, bounds } => {
            let start = out.len();
            // Every bound object must be hit somewhere ahead or contain the origin.
            for b in bounds {
                all_hits(scene, b, ray, box_ray, RayKind::Probe, out, prim_scratch);
                let hit = out[start..].iter().any(|h| h.t >= BOUND_MIN_DEPTH);
                out.truncate(start);
                if !hit && !inside(scene, b, ray.origin) {
                    return;
                }
            }
            all_hits(scene, inner, ray, box_ray, kind, out, prim_scratch);
            if clips.is_empty() {
                return;
            }
            let mut w = start;
            for r in start..out.len() {
                let h = out[r];
                let p = ray.at(h.t);
                if clips.iter().all(|c| inside(scene, c, p)) {
                    out[w] = h;
                    w += 1;
                }
            }
            out.truncate(w);
        }
        Node::Csg {
            op,
            children,
            bounds,
            boxed,
        } => {
            for (i, child) in children.iter().enumerate() {
                if let Some((lo, hi)) = bounds[i] {
                    if box_ray.entry(lo, hi, f64::INFINITY).is_none() {
                        continue;
                    }
                }
                let start = out.len();
                all_hits(scene, child, ray, box_ray, kind, out, prim_scratch);
                if *op == CsgOp::Union {
                    continue;
                }
                let mut w = start;
                for r in start..out.len() {
                    let h = out[r];
                    let p = ray.at(h.t);
                    let mut others = inside_others(scene, (children, bounds, boxed), i, p);
                    let keep = match op {
                        CsgOp::Intersection => others.all(|x| x),
                        _ => !others.any(|x| x),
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

/// The scratch lists [`nearest_hit`] works in.
struct NearestLists<'s> {
    hits: &'s mut Vec<Hit>,
    prims: &'s mut Vec<crate::shapes::PrimHit>,
    owners: &'s mut Vec<u32>,
    order: &'s mut Vec<u32>,
}

/// Of an object tree's hits in `(min_t, max_t]`, the one closest-hit
/// selection keeps: the nearest, and of equally near ones the first in
/// [`all_hits`]'s order. An intersection tests its children's hits in
/// increasing distance and stops at the first inside all the others, instead
/// of testing every hit.
fn nearest_hit(
    scene: &PreparedScene,
    node: &Node,
    ray: &Ray,
    box_ray: &BoxRay,
    kind: RayKind,
    (min_t, max_t): (f64, f64),
    lists: &mut NearestLists,
) -> Option<Hit> {
    lists.hits.clear();
    match node {
        Node::Clipped { inner, clips, bounds } if clips.is_empty() => {
            // Every bound object must be hit somewhere ahead or contain the origin.
            for b in bounds {
                all_hits(scene, b, ray, box_ray, RayKind::Probe, lists.hits, lists.prims);
                let hit = lists.hits.iter().any(|h| h.t >= BOUND_MIN_DEPTH);
                lists.hits.clear();
                if !hit && !inside(scene, b, ray.origin) {
                    return None;
                }
            }
            nearest_hit(scene, inner, ray, box_ray, kind, (min_t, max_t), lists)
        }
        Node::Csg {
            op: CsgOp::Intersection,
            children,
            bounds,
            boxed,
        } => {
            lists.owners.clear();
            for (i, child) in children.iter().enumerate() {
                if let Some((lo, hi)) = bounds[i] {
                    if box_ray.entry(lo, hi, f64::INFINITY).is_none() {
                        continue;
                    }
                }
                all_hits(scene, child, ray, box_ray, kind, lists.hits, lists.prims);
                lists.owners.resize(lists.hits.len(), i as u32);
            }
            let hits = &*lists.hits;
            lists.order.clear();
            lists
                .order
                .extend((0..hits.len() as u32).filter(|&k| hits[k as usize].t > min_t && hits[k as usize].t <= max_t));
            // Stable: equally near hits keep their order.
            lists
                .order
                .sort_by(|&a, &b| hits[a as usize].t.total_cmp(&hits[b as usize].t));
            lists.order.iter().map(|&k| k as usize).find_map(|k| {
                let h = hits[k];
                let p = ray.at(h.t);
                let owner = lists.owners[k] as usize;
                inside_others(scene, (children, bounds, boxed), owner, p)
                    .all(|x| x)
                    .then_some(h)
            })
        }
        _ => {
            all_hits(scene, node, ray, box_ray, kind, lists.hits, lists.prims);
            let mut best: Option<Hit> = None;
            for h in lists.hits.iter() {
                if h.t > min_t && h.t <= max_t && best.is_none_or(|b| h.t < b.t) {
                    best = Some(*h);
                }
            }
            best
        }
    }
}

/// The nearest hit of one object tree at `t >= min_t`, visibility flags
/// ignored.
pub fn nearest_hit_of(scene: &PreparedScene, node: &Node, ray: &Ray, min_t: f64, scratch: &mut Scratch) -> Option<f64> {
    scratch.hits.clear();
    let box_ray = BoxRay::new(ray.origin, ray.direction);
    all_hits(
        scene,
        node,
        ray,
        &box_ray,
        RayKind::Probe,
        &mut scratch.hits,
        &mut scratch.prims,
    );
    scratch
        .hits
        .iter()
        .map(|h| h.t)
        .filter(|&t| t >= min_t)
        .min_by(f64::total_cmp)
}

/// Scratch buffers reused across rays of one thread.
#[derive(Default)]
pub struct Scratch {
    hits: Vec<Hit>,
    prims: Vec<crate::shapes::PrimHit>,
    stack: crate::bvh::TraversalStack,
    /// The child of an intersection each of `hits` came from.
    owners: Vec<u32>,
    /// `hits` in increasing distance.
    order: Vec<u32>,
}

/// The closest hit with `min_t < t < max_t`, skipping objects by `kind`.
/// Of hits at the same distance the one of the earlier object wins, as in
/// a walk over the objects in scene order. Shadow rays return the first
/// opaque hit found instead: any opaque blocker makes the shadow black.
pub fn closest_hit(
    scene: &PreparedScene,
    ray: &Ray,
    kind: RayKind,
    min_t: f64,
    max_t: f64,
    scratch: &mut Scratch,
) -> Option<Hit> {
    closest_item_hit(scene, ray, kind, (min_t, max_t), None, scratch).map(|(h, _)| h)
}

/// [`closest_hit`] with the index of the item (top-level object) hit,
/// between `min_t` and `max_t`; item `passed_over` is known to give no
/// hit there (see [`CachedBlocker::Clear`]) and is not tested again.
pub fn closest_item_hit(
    scene: &PreparedScene,
    ray: &Ray,
    kind: RayKind,
    (min_t, max_t): (f64, f64),
    passed_over: Option<u32>,
    scratch: &mut Scratch,
) -> Option<(Hit, u32)> {
    let box_ray = BoxRay::new(ray.origin, ray.direction);
    let mut best: Option<(Hit, u32)> = None;
    let shadow = kind == RayKind::Shadow;
    crate::shapes::set_shadow_rays(shadow);
    let Scratch {
        hits,
        prims,
        stack,
        owners,
        order,
    } = scratch;
    let mut test = |item: u32, limit: f64| -> f64 {
        if passed_over == Some(item) {
            return limit;
        }
        let it = &scene.items[item as usize];
        // Like POV-Ray's Find_Intersection, every object's own box is
        // tested (a tree leaf may hold several objects).
        if let Some((lo, hi)) = it.bounds {
            if !crosses_box(&box_ray, lo, hi, limit) {
                return limit;
            }
        }
        if let Some(&(lo, hi)) = it.crop.as_deref() {
            if !crosses_box(&box_ray, lo, hi, limit) {
                return limit;
            }
        }
        let mut limit = limit;
        let limit_before = limit;
        let mut consider = |h: Hit| {
            let earlier = best.is_none_or(|(_, b)| item < b);
            if h.t > min_t && (h.t < limit || (h.t == limit && earlier)) {
                limit = h.t;
                best = Some((h, item));
                if shadow && scene.materials[scene.leaves[h.leaf as usize].material as usize].opaque {
                    return true;
                }
            }
            false
        };
        match &it.node {
            // A plain primitive: its hits are considered directly.
            Node::Leaf(i) => {
                let l = &scene.leaves[*i as usize];
                if skipped(scene, l, kind) {
                    return limit;
                }
                prims.clear();
                l.prim.intersect(ray, l.transform.as_deref(), prims);
                for p in prims.iter() {
                    if consider(Hit {
                        t: p.t,
                        leaf: *i,
                        kind: p.kind,
                        param: p.param,
                    }) {
                        return -1.0;
                    }
                }
            }
            node => {
                let mut lists = NearestLists {
                    hits,
                    prims,
                    owners,
                    order,
                };
                if let Some(h) = nearest_hit(scene, node, ray, &box_ray, kind, (min_t, limit_before), &mut lists) {
                    if consider(h) {
                        return -1.0;
                    }
                }
            }
        }
        limit
    };
    let mut limit = max_t;
    for &item in &scene.unbounded {
        limit = test(item, limit);
        if limit < 0.0 {
            return best;
        }
    }
    scene.bvh.traverse(&box_ray, limit, stack, test);
    best
}

/// What POV-Ray's shadow cache test of one item found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CachedBlocker {
    /// An opaque surface of the item lies in range: the point is in shadow.
    Blocks,
    /// The item is a lone opaque shape with no hit in range (nor at its
    /// end): the shadow ray's search from the same point, whose range lies
    /// within this one, would test it for nothing.
    Clear,
    /// Not in shadow by this item; the search must test it as usual.
    Unknown,
}

/// POV-Ray's shadow cache test: whether `item` blocks the ray at or beyond
/// `min_t` and before `max_t` with an opaque surface ([`item_hit`]'s
/// nearest hit decides), and when it does not, whether the shadow search
/// along the same ray with a range inside this one may pass it over. A
/// lone shape's hits are its intersection list, which that search reads
/// the same way (isosurfaces, which cache by ray kind, excepted).
pub fn cached_blocker(
    scene: &PreparedScene,
    item: u32,
    ray: &Ray,
    (min_t, max_t): (f64, f64),
    scratch: &mut Scratch,
) -> CachedBlocker {
    let opaque = |leaf: u32| scene.materials[scene.leaves[leaf as usize].material as usize].opaque;
    let iso = |leaf: u32| {
        matches!(
            scene.leaves[leaf as usize].prim,
            crate::shapes::Primitive::Isosurface(_)
        )
    };
    let lone = matches!(scene.items[item as usize].node, Node::Leaf(i) if opaque(i) && !iso(i));
    if !lone {
        let hit = item_hit(scene, item, ray, min_t, max_t, scratch);
        return if hit.is_some_and(|h| opaque(h.leaf)) {
            CachedBlocker::Blocks
        } else {
            CachedBlocker::Unknown
        };
    }
    match item_hit(scene, item, ray, min_t, max_t, scratch) {
        Some(_) => CachedBlocker::Blocks,
        // item_hit leaves the item's hits in `scratch.hits`.
        None if scratch.hits.iter().any(|h| h.t == max_t) => CachedBlocker::Unknown,
        None => CachedBlocker::Clear,
    }
}

/// The nearest hit of one item at or beyond `min_t` and before `max_t`,
/// with its leaf (POV-Ray's test of a single object, as its shadow cache
/// does).
pub fn item_hit(
    scene: &PreparedScene,
    item: u32,
    ray: &Ray,
    min_t: f64,
    max_t: f64,
    scratch: &mut Scratch,
) -> Option<Hit> {
    scratch.hits.clear();
    let box_ray = BoxRay::new(ray.origin, ray.direction);
    let it = &scene.items[item as usize];
    // The item's boxes first, as the full search tests them: most rays that
    // try the cached blocker pass far from it.
    for &(lo, hi) in it.bounds.iter().chain(it.crop.as_deref()) {
        if !crosses_box(&box_ray, lo, hi, max_t) {
            return None;
        }
    }
    let node = &it.node;
    all_hits(
        scene,
        node,
        ray,
        &box_ray,
        RayKind::Shadow,
        &mut scratch.hits,
        &mut scratch.prims,
    );
    scratch
        .hits
        .iter()
        .filter(|h| h.t >= min_t && h.t < max_t)
        .min_by(|a, b| a.t.total_cmp(&b.t))
        .copied()
}
