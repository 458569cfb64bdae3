//! A bounding volume hierarchy over boxes: built with the binned surface
//! area heuristic (big halves in parallel), traversed near child first with
//! the current closest distance pruning boxes beyond it. It stores item
//! indices only, so the same tree serves scene objects and, later, mesh
//! triangles.

use glam::DVec3;

/// An axis-aligned box.
pub type Aabb = (DVec3, DVec3);

/// Items per leaf at most.
const MAX_LEAF: usize = 4;
/// Centroid bins per split search.
const BINS: usize = 16;
/// Ranges at least this big build their halves on two threads.
const PARALLEL_BUILD: usize = 4096;
/// Traversal cost relative to one item test, for the heuristic.
const TRAVERSAL_COST: f64 = 1.0;
/// Deepest tree the traversal stack holds.
const MAX_DEPTH: usize = 64;

/// A node as the build makes it: `count == 0` is an inner node whose
/// children are the next node and the node `first` places after it;
/// otherwise the items `order[first..first + count]`.
#[derive(Clone, Copy, Debug)]
struct BvhNode {
    lo: DVec3,
    hi: DVec3,
    first: u32,
    count: u32,
}

/// The boxes of an inner node's two children, axis by axis, so that one
/// ray meets both in the same two-lane operations.
#[derive(Clone, Copy, Debug, Default)]
struct ChildBoxes {
    lo: [[f64; 2]; 3],
    hi: [[f64; 2]; 3],
}

/// A child: an inner node (`count == 0`: `first` indexes the inner
/// nodes) or a leaf, the items in slots `first..first + count` of the
/// order. Public only as the element of [`TraversalStack`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NodeRef {
    first: u32,
    count: u32,
}

/// The scratch stack of tree walks, kept between rays by the callers.
pub type TraversalStack = Vec<(NodeRef, f64)>;

/// An inner node as the walk reads it: both children's boxes and where
/// they lead, in one record (leaves have none of their own).
#[derive(Clone, Copy, Debug)]
struct Inner {
    boxes: ChildBoxes,
    child: [NodeRef; 2],
}

/// The hierarchy.
#[derive(Clone, Debug, Default)]
pub struct Bvh {
    /// The root and its box (None when there are no items).
    root: Option<(NodeRef, Aabb)>,
    /// The inner nodes, the root first, each one's first child next.
    inner: Vec<Inner>,
    order: Vec<u32>,
}

/// A ray prepared for box tests.
#[derive(Clone, Copy, Debug)]
pub struct BoxRay {
    /// Origin.
    pub origin: DVec3,
    /// Component-wise reciprocal direction.
    pub inv_dir: DVec3,
    /// Some direction component is zero: its slab test may give 0 × ∞,
    /// which [`BoxRay::entry`]'s `min` and `max` resolve their own way.
    axis_parallel: bool,
}

impl BoxRay {
    /// Prepares a ray with this origin and direction.
    pub fn new(origin: DVec3, direction: DVec3) -> Self {
        let inv_dir = direction.recip();
        BoxRay {
            origin,
            inv_dir,
            axis_parallel: !inv_dir.is_finite(),
        }
    }

    /// Where the ray enters each of two child boxes before `max_t`, exactly
    /// as [`BoxRay::entry`] finds it; `f64::INFINITY` where it misses.
    #[inline(always)]
    fn entries(&self, c: &ChildBoxes, max_t: f64) -> [f64; 2] {
        if self.axis_parallel {
            let lane = |k: usize| {
                let lo = DVec3::new(c.lo[0][k], c.lo[1][k], c.lo[2][k]);
                let hi = DVec3::new(c.hi[0][k], c.hi[1][k], c.hi[2][k]);
                self.entry(lo, hi, max_t).unwrap_or(f64::INFINITY)
            };
            return [lane(0), lane(1)];
        }
        // With every inverse finite no NaN can arise, so plain comparisons
        // (one two-lane instruction each) give what `min` and `max` give.
        let o = self.origin.to_array();
        let inv = self.inv_dir.to_array();
        let mut near = [0.0f64; 2];
        let mut far = [max_t; 2];
        for axis in 0..3 {
            for lane in 0..2 {
                let t1 = (c.lo[axis][lane] - o[axis]) * inv[axis];
                let t2 = (c.hi[axis][lane] - o[axis]) * inv[axis];
                let (lo, hi) = if t1 < t2 { (t1, t2) } else { (t2, t1) };
                near[lane] = if near[lane] > lo { near[lane] } else { lo };
                far[lane] = if far[lane] < hi { far[lane] } else { hi };
            }
        }
        let hit = |lane: usize| near[lane] <= far[lane] * (1.0 + 1e-9) + 1e-9;
        [
            if hit(0) { near[0] } else { f64::INFINITY },
            if hit(1) { near[1] } else { f64::INFINITY },
        ]
    }

    /// Distance at which the ray enters the box, if it meets it before
    /// `max_t` (0 when it starts inside). Slightly generous, since an exact
    /// test follows.
    #[inline]
    pub fn entry(&self, lo: DVec3, hi: DVec3, max_t: f64) -> Option<f64> {
        let t1 = (lo - self.origin) * self.inv_dir;
        let t2 = (hi - self.origin) * self.inv_dir;
        let tmin = t1.min(t2);
        let tmax = t1.max(t2);
        let near = tmin.x.max(tmin.y).max(tmin.z).max(0.0);
        let far = tmax.x.min(tmax.y).min(tmax.z).min(max_t);
        (near <= far * (1.0 + 1e-9) + 1e-9).then_some(near)
    }
}

fn surface_area(lo: DVec3, hi: DVec3) -> f64 {
    let d = (hi - lo).max(DVec3::ZERO);
    2.0 * (d.x * d.y + d.y * d.z + d.z * d.x)
}

/// A box's centre, which the splits sort by.
#[inline]
fn centroid(b: Aabb) -> DVec3 {
    (b.0 + b.1) * 0.5
}

fn union(a: Aabb, b: Aabb) -> Aabb {
    (a.0.min(b.0), a.1.max(b.1))
}

const EMPTY: Aabb = (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY));

/// The box around a range's items and the box around their centres.
#[derive(Clone, Copy)]
struct Extent {
    bounds: Aabb,
    centres: Aabb,
}

impl Extent {
    fn of(boxes: &[Aabb], order: &[u32]) -> Extent {
        order.iter().fold(
            Extent {
                bounds: EMPTY,
                centres: EMPTY,
            },
            |acc, &i| {
                let c = centroid(boxes[i as usize]);
                Extent {
                    bounds: union(acc.bounds, boxes[i as usize]),
                    centres: union(acc.centres, (c, c)),
                }
            },
        )
    }

    fn union(self, o: Extent) -> Extent {
        Extent {
            bounds: union(self.bounds, o.bounds),
            centres: union(self.centres, o.centres),
        }
    }
}

impl Bvh {
    /// Builds the tree over `boxes` (item `i` has box `boxes[i]`).
    pub fn build(boxes: &[Aabb]) -> Bvh {
        if boxes.is_empty() {
            return Bvh::default();
        }
        let (nodes, order) = build_nodes(boxes);
        let (root, inner) = pack(&nodes);
        Bvh {
            root: Some(root),
            inner,
            order,
        }
    }

    /// Replaces every item index `i` by `ids[i]` (the tree was built over
    /// a subset of a larger list).
    pub fn renumber(&mut self, ids: &[u32]) {
        for i in &mut self.order {
            *i = ids[*i as usize];
        }
    }

    /// Calls `visit(item, limit)` for every item whose box the ray may meet
    /// before `limit`, nearer boxes first; `visit` returns the new limit
    /// (a negative limit ends the walk). `stack` is scratch space reused
    /// between rays, so that no ray allocates or clears memory; the walk
    /// goes on into the nearer child directly and keeps only farther ones.
    #[inline]
    pub fn traverse(
        &self,
        ray: &BoxRay,
        limit: f64,
        stack: &mut TraversalStack,
        mut visit: impl FnMut(u32, f64) -> f64,
    ) {
        self.traverse_slots(ray, limit, stack, |slot, limit| visit(self.order[slot], limit))
    }

    /// The items in tree order: a leaf's items are side by side, so data
    /// kept in this order (see [`Bvh::traverse_slots`]) is read together.
    pub fn order(&self) -> &[u32] {
        &self.order
    }

    /// [`Bvh::traverse`] that passes each item's slot in [`Bvh::order`]
    /// rather than the item.
    #[inline]
    pub fn traverse_slots(
        &self,
        ray: &BoxRay,
        mut limit: f64,
        stack: &mut TraversalStack,
        mut visit: impl FnMut(usize, f64) -> f64,
    ) {
        let Some((root, (lo, hi))) = self.root else {
            return;
        };
        if ray.entry(lo, hi, limit).is_none() {
            return;
        }
        stack.clear();
        let (mut node, mut near) = (root, 0.0);
        loop {
            if near <= limit {
                if node.count == 0 {
                    let inner = &self.inner[node.first as usize];
                    let [a, b] = inner.child;
                    let [ta, tb] = ray.entries(&inner.boxes, limit);
                    match (ta < f64::INFINITY, tb < f64::INFINITY) {
                        (true, true) => {
                            let (first, second) = if ta <= tb {
                                ((a, ta), (b, tb))
                            } else {
                                ((b, tb), (a, ta))
                            };
                            stack.push(second);
                            (node, near) = first;
                            continue;
                        }
                        (true, false) => {
                            (node, near) = (a, ta);
                            continue;
                        }
                        (false, true) => {
                            (node, near) = (b, tb);
                            continue;
                        }
                        (false, false) => {}
                    }
                } else {
                    for slot in node.first as usize..(node.first + node.count) as usize {
                        limit = visit(slot, limit);
                        if limit < 0.0 {
                            return;
                        }
                    }
                }
            }
            match stack.pop() {
                Some(next) => (node, near) = next,
                None => return,
            }
        }
    }

    /// Calls `visit(item)` for every item whose box contains `p`, the first
    /// child's items before the second's.
    pub fn containing(&self, p: DVec3, mut visit: impl FnMut(u32)) {
        let Some((root, (lo, hi))) = self.root else {
            return;
        };
        if p.cmplt(lo).any() || p.cmpgt(hi).any() {
            return;
        }
        let mut stack = [root; MAX_DEPTH];
        let mut top = 1;
        while top > 0 {
            top -= 1;
            let node = stack[top];
            if node.count > 0 {
                for &item in &self.order[node.first as usize..(node.first + node.count) as usize] {
                    visit(item);
                }
                continue;
            }
            let inner = &self.inner[node.first as usize];
            for k in [1, 0] {
                let c = &inner.boxes;
                let lo = DVec3::new(c.lo[0][k], c.lo[1][k], c.lo[2][k]);
                let hi = DVec3::new(c.hi[0][k], c.hi[1][k], c.hi[2][k]);
                if !(p.cmplt(lo).any() || p.cmpgt(hi).any()) {
                    stack[top] = inner.child[k];
                    top += 1;
                }
            }
        }
    }
}

/// The tree over (at least one) `boxes` as the build makes it, and the
/// items in tree order.
fn build_nodes(boxes: &[Aabb]) -> (Nodes, Vec<u32>) {
    let mut order: Vec<u32> = (0..boxes.len() as u32).collect();
    let extent = Extent::of(boxes, &order);
    let mut nodes = Nodes::default();
    build_range(boxes, &mut order, 0, 0, extent, &mut nodes, &mut Scratch::default());
    (nodes, order)
}

/// The nodes of a build in the order made, in pieces, so that a subtree
/// built on another thread is moved in whole rather than copied at every
/// level above it. An inner node's `first` counts from the node itself
/// (the next node is its first child).
#[derive(Default)]
struct Nodes {
    pieces: Vec<Vec<BvhNode>>,
    len: usize,
}

impl Nodes {
    /// Appends a node; returns where it went, for [`Nodes::link`].
    fn push(&mut self, node: BvhNode) -> (usize, usize) {
        if self.pieces.is_empty() {
            self.pieces.push(Vec::new());
        }
        let piece = self.pieces.len() - 1;
        self.pieces[piece].push(node);
        self.len += 1;
        (piece, self.pieces[piece].len() - 1)
    }

    /// Points the inner node pushed at `slot` (the `at`-th node) at the
    /// node that comes next.
    fn link(&mut self, slot: (usize, usize), at: usize) {
        self.pieces[slot.0][slot.1].first = (self.len - at) as u32;
    }

    /// Appends another list's nodes.
    fn append(&mut self, other: Nodes) {
        self.pieces.extend(other.pieces);
        self.len += other.len;
    }

    /// Every node with its index, in order.
    fn iter(&self) -> impl Iterator<Item = (usize, &BvhNode)> {
        self.pieces.iter().flatten().enumerate()
    }

    /// Node `i` (`starts` holding where each piece starts).
    fn get(&self, starts: &[usize], i: usize) -> &BvhNode {
        let piece = starts.partition_point(|&s| s <= i) - 1;
        &self.pieces[piece][i - starts[piece]]
    }

    /// Where each piece starts, for [`Nodes::get`].
    fn starts(&self) -> Vec<usize> {
        let mut at = 0;
        self.pieces
            .iter()
            .map(|p| {
                at += p.len();
                at - p.len()
            })
            .collect()
    }

    /// One list, inner nodes' `first` made indices (the form the
    /// reference build in the tests gives).
    #[cfg(test)]
    fn flatten(self) -> Vec<BvhNode> {
        let mut out = Vec::with_capacity(self.len);
        for piece in self.pieces {
            for mut node in piece {
                if node.count == 0 {
                    node.first += out.len() as u32;
                }
                out.push(node);
            }
        }
        out
    }
}

/// The walk's form of a built tree: inner nodes only, each holding its
/// children's boxes and references, numbered in the build's order.
fn pack(nodes: &Nodes) -> ((NodeRef, Aabb), Vec<Inner>) {
    use rayon::prelude::*;
    let starts = nodes.starts();
    let at = |i: usize| nodes.get(&starts, i);
    // The inner nodes in order; each one's number is its place here.
    let inner_nodes: Vec<usize> = nodes.iter().filter(|(_, n)| n.count == 0).map(|(i, _)| i).collect();
    let mut inner_index = vec![0u32; nodes.len];
    for (k, &i) in inner_nodes.iter().enumerate() {
        inner_index[i] = k as u32;
    }
    let refer = |i: usize| match at(i) {
        n if n.count == 0 => NodeRef {
            first: inner_index[i],
            count: 0,
        },
        n => NodeRef {
            first: n.first,
            count: n.count,
        },
    };
    let inner = inner_nodes
        .par_iter()
        .with_min_len(4096)
        .map(|&i| {
            let second = i + at(i).first as usize;
            let (a, b) = (at(i + 1), at(second));
            let mut boxes = ChildBoxes::default();
            for axis in 0..3 {
                boxes.lo[axis] = [a.lo[axis], b.lo[axis]];
                boxes.hi[axis] = [a.hi[axis], b.hi[axis]];
            }
            Inner {
                boxes,
                child: [refer(i + 1), refer(second)],
            }
        })
        .collect();
    let root = at(0);
    ((refer(0), (root.lo, root.hi)), inner)
}

/// Work space of the splits one thread makes, reused from split to split.
#[derive(Default)]
struct Scratch {
    /// Each item's bin.
    bin_at: Vec<u8>,
    /// The items going to the second part, while the first is compacted.
    second: Vec<u32>,
}

/// Appends the subtree over `order[..]` (whose items start at `offset` in
/// the full order, at `depth`, with this extent) to `nodes`. Big halves
/// build on two threads, the second into a list of its own that is then
/// moved in behind the first.
fn build_range(
    boxes: &[Aabb],
    order: &mut [u32],
    offset: usize,
    depth: usize,
    extent: Extent,
    nodes: &mut Nodes,
    scratch: &mut Scratch,
) {
    let n = order.len();
    let leaf = |nodes: &mut Nodes| {
        nodes.push(BvhNode {
            lo: extent.bounds.0,
            hi: extent.bounds.1,
            first: offset as u32,
            count: n as u32,
        });
    };
    if n <= MAX_LEAF || depth + 2 >= MAX_DEPTH {
        return leaf(nodes);
    }
    let Some((mid, left_extent, right_extent)) = split(boxes, order, extent, scratch) else {
        return leaf(nodes);
    };
    let at = nodes.len;
    let slot = nodes.push(BvhNode {
        lo: extent.bounds.0,
        hi: extent.bounds.1,
        first: 0,
        count: 0,
    });
    let (left, right) = order.split_at_mut(mid);
    if n >= PARALLEL_BUILD {
        let ((), right_nodes) = rayon::join(
            || build_range(boxes, left, offset, depth + 1, left_extent, nodes, scratch),
            || {
                let mut sub = Nodes::default();
                let mut own = Scratch::default();
                build_range(boxes, right, offset + mid, depth + 1, right_extent, &mut sub, &mut own);
                sub
            },
        );
        nodes.link(slot, at);
        nodes.append(right_nodes);
    } else {
        build_range(boxes, left, offset, depth + 1, left_extent, nodes, scratch);
        nodes.link(slot, at);
        build_range(boxes, right, offset + mid, depth + 1, right_extent, nodes, scratch);
    }
}

/// One centroid bin of a split search.
#[derive(Clone, Copy)]
struct Bin {
    count: usize,
    extent: Extent,
}

/// A bin while items are added: each bound in four lanes (the fourth
/// unused), so that an item's update is one full-width min or max per
/// bound and the next item's update of the same bin need not wait on a
/// partial store. The lanes take `DVec3::min` and `max`'s choices.
#[derive(Clone, Copy)]
struct WideBin {
    count: usize,
    lo: [f64; 4],
    hi: [f64; 4],
    centre_lo: [f64; 4],
    centre_hi: [f64; 4],
}

impl WideBin {
    const EMPTY: WideBin = WideBin {
        count: 0,
        lo: [f64::INFINITY; 4],
        hi: [f64::NEG_INFINITY; 4],
        centre_lo: [f64::INFINITY; 4],
        centre_hi: [f64::NEG_INFINITY; 4],
    };

    #[inline(always)]
    fn add(&mut self, bounds: Aabb, centre: DVec3) {
        let wide = |v: DVec3| [v.x, v.y, v.z, 0.0];
        let (lo, hi, c) = (wide(bounds.0), wide(bounds.1), wide(centre));
        self.count += 1;
        for k in 0..4 {
            self.lo[k] = if self.lo[k] < lo[k] { self.lo[k] } else { lo[k] };
            self.hi[k] = if self.hi[k] > hi[k] { self.hi[k] } else { hi[k] };
            self.centre_lo[k] = if self.centre_lo[k] < c[k] {
                self.centre_lo[k]
            } else {
                c[k]
            };
            self.centre_hi[k] = if self.centre_hi[k] > c[k] {
                self.centre_hi[k]
            } else {
                c[k]
            };
        }
    }

    fn bin(self) -> Bin {
        let narrow = |v: [f64; 4]| DVec3::new(v[0], v[1], v[2]);
        Bin {
            count: self.count,
            extent: Extent {
                bounds: (narrow(self.lo), narrow(self.hi)),
                centres: (narrow(self.centre_lo), narrow(self.centre_hi)),
            },
        }
    }
}

/// Partitions `order` by the best binned SAH split; returns the size of
/// the first part and both parts' extents, or None when keeping a leaf is
/// cheaper. The parts' extents are unions of their bins', which equal the
/// unions of their items' (`min` and `max` are exact; boxes holding NaN,
/// which no bounded object has, may come out otherwise).
fn split(boxes: &[Aabb], order: &mut [u32], extent: Extent, scratch: &mut Scratch) -> Option<(usize, Extent, Extent)> {
    let (clo, chi) = extent.centres;
    let c = chi - clo;
    let axis = if c.x >= c.y && c.x >= c.z {
        0
    } else if c.y >= c.z {
        1
    } else {
        2
    };
    let n = order.len();
    if c[axis] <= 0.0 {
        // Every centroid in one place: split in the middle of the list.
        if n <= MAX_LEAF * 4 {
            return None;
        }
        let mid = n / 2;
        return Some((mid, Extent::of(boxes, &order[..mid]), Extent::of(boxes, &order[mid..])));
    }
    let scale = BINS as f64 / c[axis];
    // Through i32, whose conversion is cheaper, to the same bin as
    // `(x as usize).min(BINS - 1)` for every x (NaN and negatives give 0).
    let bin_of = |centre: DVec3| (((centre[axis] - clo[axis]) * scale) as i32).clamp(0, BINS as i32 - 1) as usize;
    let none = Extent {
        bounds: EMPTY,
        centres: EMPTY,
    };
    let mut wide_bins = [WideBin::EMPTY; BINS];
    // Each item's bin, for the partition below.
    let bin_at = &mut scratch.bin_at;
    bin_at.clear();
    bin_at.resize(n, 0);
    // Neighbouring items mostly share a bin: the bin being filled is kept
    // aside (in registers) until an item of another bin comes.
    let (mut filling, mut bin) = (0, wide_bins[0]);
    for (slot, &i) in bin_at.iter_mut().zip(order.iter()) {
        let bounds = boxes[i as usize];
        let centre = centroid(bounds);
        let b = bin_of(centre);
        *slot = b as u8;
        if b != filling {
            wide_bins[filling] = bin;
            (filling, bin) = (b, wide_bins[b]);
        }
        bin.add(bounds, centre);
    }
    wide_bins[filling] = bin;
    let bins = wide_bins.map(WideBin::bin);
    // Cost of splitting after bin k: sweep from the left and the right.
    let mut left_area = [0.0; BINS];
    let mut left_count = [0usize; BINS];
    let mut acc = EMPTY;
    let mut count = 0;
    for k in 0..BINS {
        acc = union(acc, bins[k].extent.bounds);
        count += bins[k].count;
        left_area[k] = surface_area(acc.0, acc.1);
        left_count[k] = count;
    }
    let mut best: Option<(f64, usize)> = None;
    let mut acc = EMPTY;
    let mut count = 0;
    for k in (1..BINS).rev() {
        acc = union(acc, bins[k].extent.bounds);
        count += bins[k].count;
        let cost = left_area[k - 1] * left_count[k - 1] as f64 + surface_area(acc.0, acc.1) * count as f64;
        if left_count[k - 1] > 0 && count > 0 && best.is_none_or(|(c, _)| cost < c) {
            best = Some((cost, k));
        }
    }
    let (cost, k) = best?;
    let area = surface_area(extent.bounds.0, extent.bounds.1);
    let leaf_cost = n as f64;
    let split_cost = TRAVERSAL_COST + if area > 0.0 { cost / area } else { leaf_cost };
    if split_cost >= leaf_cost && n <= MAX_LEAF * 4 {
        return None;
    }
    // Stable partition keeps equal items in their original order.
    let mid = left_count[k - 1];
    let second = &mut scratch.second;
    second.clear();
    let mut w = 0;
    for r in 0..n {
        let i = order[r];
        if (bin_at[r] as usize) < k {
            order[w] = i;
            w += 1;
        } else {
            second.push(i);
        }
    }
    order[mid..].copy_from_slice(second);
    let gather = |bins: &[Bin]| bins.iter().fold(none, |acc, b| acc.union(b.extent));
    Some((mid, gather(&bins[..k]), gather(&bins[k..])))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit_boxes(n: usize) -> Vec<Aabb> {
        (0..n)
            .map(|i| {
                let c = DVec3::new(
                    (i % 17) as f64 * 3.0,
                    (i / 17 % 13) as f64 * 3.0,
                    (i / 221) as f64 * 3.0,
                );
                (c - 0.5, c + 0.5)
            })
            .collect()
    }

    #[test]
    fn paired_child_tests_agree_with_the_single_box_test() {
        // Two-lane tests of a node's children give exactly what `entry`
        // gives, axis-parallel rays in a box's face plane (0 × ∞) included.
        let boxes = [
            (DVec3::new(0.0, -1.0, 2.0), DVec3::new(1.0, 1.0, 3.0)),
            (DVec3::new(-2.0, 0.0, 1.0), DVec3::new(0.0, 0.5, 4.0)),
        ];
        let mut c = ChildBoxes::default();
        for axis in 0..3 {
            c.lo[axis] = [boxes[0].0[axis], boxes[1].0[axis]];
            c.hi[axis] = [boxes[0].1[axis], boxes[1].1[axis]];
        }
        let mut rays = vec![
            (DVec3::new(0.0, 0.0, -5.0), DVec3::Z),
            (DVec3::new(0.0, 0.5, 0.0), DVec3::Z),
            (DVec3::new(1.0, 0.0, 0.0), DVec3::Z),
            (DVec3::new(-3.0, 0.0, 2.5), DVec3::X),
            (DVec3::new(0.5, 5.0, 2.5), -DVec3::Y),
        ];
        for k in 0..200 {
            let f = k as f64;
            let o = DVec3::new(
                (f * 0.37).sin() * 4.0,
                (f * 0.71).cos() * 4.0,
                (f * 0.13).sin() * 6.0 - 2.0,
            );
            let d = DVec3::new((f * 1.3).cos(), (f * 0.9).sin(), (f * 0.4).cos()).normalize();
            rays.push((o, d));
        }
        for (o, d) in rays {
            let ray = BoxRay::new(o, d);
            for max_t in [f64::INFINITY, 3.0] {
                let want = boxes.map(|(lo, hi)| ray.entry(lo, hi, max_t).unwrap_or(f64::INFINITY));
                let got = ray.entries(&c, max_t);
                assert_eq!(got, want, "{o} {d} to {max_t}");
            }
        }
    }

    #[test]
    fn traversal_finds_every_box_a_ray_crosses_and_few_others() {
        let boxes = unit_boxes(2000);
        let bvh = Bvh::build(&boxes);
        for (o, d) in [
            (DVec3::new(-5.0, 0.1, 0.2), DVec3::X),
            (DVec3::new(-5.0, -5.0, -5.0), DVec3::ONE.normalize()),
            (DVec3::new(9.1, 30.0, 6.2), -DVec3::Y),
        ] {
            let ray = BoxRay::new(o, d);
            let mut seen = Vec::new();
            bvh.traverse(&ray, f64::INFINITY, &mut Vec::new(), |i, limit| {
                seen.push(i);
                limit
            });
            seen.sort();
            let expected: Vec<u32> = (0..boxes.len() as u32)
                .filter(|&i| {
                    let (lo, hi) = boxes[i as usize];
                    ray.entry(lo, hi, f64::INFINITY).is_some()
                })
                .collect();
            assert!(!expected.is_empty());
            assert!(
                expected.iter().all(|i| seen.contains(i)),
                "{seen:?} misses some of {expected:?}"
            );
            assert!(
                seen.len() <= expected.len() * 8,
                "{} visited for {}",
                seen.len(),
                expected.len()
            );
        }
    }

    #[test]
    fn nearer_boxes_come_first_and_the_limit_prunes() {
        let boxes = unit_boxes(2000);
        let bvh = Bvh::build(&boxes);
        let ray = BoxRay::new(DVec3::new(-5.0, 0.0, 0.0), DVec3::X);
        let mut seen = Vec::new();
        // Stop at the first box: distance to its front face.
        bvh.traverse(&ray, f64::INFINITY, &mut Vec::new(), |i, limit| {
            seen.push(i);
            let (lo, hi) = boxes[i as usize];
            ray.entry(lo, hi, f64::INFINITY).map_or(limit, |t| limit.min(t))
        });
        assert!(seen.contains(&0), "the nearest box is visited first");
        assert!(seen.len() <= MAX_LEAF, "farther boxes are pruned: {seen:?}");
    }

    #[test]
    fn containing_lists_the_boxes_around_a_point() {
        let boxes = unit_boxes(500);
        let bvh = Bvh::build(&boxes);
        let mut seen = Vec::new();
        bvh.containing(DVec3::new(3.2, 2.9, 0.0), |i| seen.push(i));
        assert!(seen.contains(&(1 + 17)));
        assert!(seen.len() <= MAX_LEAF * 2, "{seen:?}");
    }

    /// The build as first written: every level recomputes its boxes and
    /// centres from the items and each subtree gets its own node list.
    fn reference_build(boxes: &[Aabb]) -> (Vec<BvhNode>, Vec<u32>) {
        fn range(boxes: &[Aabb], order: &mut [u32], offset: usize, depth: usize) -> Vec<BvhNode> {
            let bounds = order.iter().fold(EMPTY, |acc, &i| union(acc, boxes[i as usize]));
            let leaf = vec![BvhNode {
                lo: bounds.0,
                hi: bounds.1,
                first: offset as u32,
                count: order.len() as u32,
            }];
            let n = order.len();
            if n <= MAX_LEAF || depth + 2 >= MAX_DEPTH {
                return leaf;
            }
            let (clo, chi) = order.iter().fold(EMPTY, |acc, &i| {
                let c = centroid(boxes[i as usize]);
                (acc.0.min(c), acc.1.max(c))
            });
            let e = chi - clo;
            let axis = if e.x >= e.y && e.x >= e.z {
                0
            } else if e.y >= e.z {
                1
            } else {
                2
            };
            let mid = if e[axis] <= 0.0 {
                if n <= MAX_LEAF * 4 {
                    return leaf;
                }
                n / 2
            } else {
                let bin_of = |i: u32| {
                    (((centroid(boxes[i as usize])[axis] - clo[axis]) * (BINS as f64 / e[axis])) as usize).min(BINS - 1)
                };
                let mut best: Option<(f64, usize)> = None;
                for k in 1..BINS {
                    let side = |left: bool| {
                        order
                            .iter()
                            .filter(|&&i| (bin_of(i) < k) == left)
                            .fold((EMPTY, 0usize), |(b, c), &i| (union(b, boxes[i as usize]), c + 1))
                    };
                    let ((lb, lc), (rb, rc)) = (side(true), side(false));
                    let cost = surface_area(lb.0, lb.1) * lc as f64 + surface_area(rb.0, rb.1) * rc as f64;
                    if lc > 0 && rc > 0 && best.is_none_or(|(c, _)| cost <= c) {
                        best = Some((cost, k));
                    }
                }
                let Some((cost, k)) = best else { return leaf };
                let area = surface_area(bounds.0, bounds.1);
                let split_cost = TRAVERSAL_COST + if area > 0.0 { cost / area } else { n as f64 };
                if split_cost >= n as f64 && n <= MAX_LEAF * 4 {
                    return leaf;
                }
                let (mut a, mut b): (Vec<u32>, Vec<u32>) = order.iter().partition(|&&i| bin_of(i) < k);
                let mid = a.len();
                a.append(&mut b);
                order.copy_from_slice(&a);
                mid
            };
            let (left, right) = order.split_at_mut(mid);
            let l = range(boxes, left, offset, depth + 1);
            let r = range(boxes, right, offset + mid, depth + 1);
            let mut nodes = vec![BvhNode {
                lo: bounds.0,
                hi: bounds.1,
                first: 1 + l.len() as u32,
                count: 0,
            }];
            for (sub, base) in [(l, 1), (r, nodes[0].first)] {
                nodes.extend(sub.into_iter().map(|mut node| {
                    if node.count == 0 {
                        node.first += base;
                    }
                    node
                }));
            }
            nodes
        }
        let mut order: Vec<u32> = (0..boxes.len() as u32).collect();
        let nodes = range(boxes, &mut order, 0, 0);
        (nodes, order)
    }

    /// Point `i` of a fixed scatter over the box from 0 to `size`.
    fn scattered(i: usize, size: DVec3) -> DVec3 {
        let f = i as f64;
        DVec3::new((f * 0.618).fract(), (f * 0.414).fract(), (f * 0.303).fract()) * size
    }

    #[test]
    fn the_build_gives_the_reference_tree() {
        // Scattered boxes of mixed sizes, enough for the parallel levels,
        // plus clusters of identical centres.
        let mut boxes: Vec<Aabb> = (0..20_000)
            .map(|i| {
                let f = i as f64;
                let c = scattered(i, DVec3::new(40.0, 9.0, 25.0));
                let r = DVec3::new(0.1 + (f * 0.77).fract(), 0.05 + (f * 0.33).fract() * 2.0, 0.2);
                (c - r, c + r)
            })
            .collect();
        boxes.extend(std::iter::repeat_n((DVec3::splat(3.0), DVec3::splat(4.0)), 300));
        boxes.extend(unit_boxes(3000));
        for set in [&boxes[..], &boxes[..37], &boxes[19_900..20_300], &boxes[20_000..]] {
            let (built, built_order) = build_nodes(set);
            let built = built.flatten();
            let (nodes, order) = reference_build(set);
            assert_eq!(built_order, order);
            assert_eq!(built.len(), nodes.len());
            for (a, b) in built.iter().zip(&nodes) {
                assert_eq!((a.lo, a.hi, a.first, a.count), (b.lo, b.hi, b.first, b.count));
            }
        }
    }

    /// The walk over the build's nodes, as first written (one box test per
    /// node, the nearer child first), calling `visit` as `traverse` does.
    fn reference_walk(nodes: &[BvhNode], order: &[u32], ray: &BoxRay, mut visit: impl FnMut(u32, f64) -> f64) {
        let mut limit = f64::INFINITY;
        if ray.entry(nodes[0].lo, nodes[0].hi, limit).is_none() {
            return;
        }
        let mut stack = vec![(0usize, 0.0)];
        while let Some((i, near)) = stack.pop() {
            if near > limit {
                continue;
            }
            let n = nodes[i];
            if n.count > 0 {
                for &item in &order[n.first as usize..(n.first + n.count) as usize] {
                    limit = visit(item, limit);
                }
                continue;
            }
            let (a, b) = (i + 1, n.first as usize);
            let t = |k: usize| ray.entry(nodes[k].lo, nodes[k].hi, limit).unwrap_or(f64::INFINITY);
            let mut both = [(a, t(a)), (b, t(b))];
            if both[0].1 > both[1].1 {
                both.swap(0, 1);
            }
            for &(k, tk) in both.iter().rev() {
                if tk < f64::INFINITY {
                    stack.push((k, tk));
                }
            }
        }
    }

    #[test]
    fn the_walk_visits_what_the_reference_walk_visits_in_its_order() {
        let boxes: Vec<Aabb> = (0..5000)
            .map(|i| {
                let c = scattered(i, DVec3::splat(30.0));
                (c - 0.4 - (i as f64 * 0.1).fract(), c + 0.4)
            })
            .collect();
        let (nodes, order) = build_nodes(&boxes);
        let nodes = nodes.flatten();
        let bvh = Bvh::build(&boxes);
        let mut stack = TraversalStack::new();
        for k in 0..300 {
            let f = k as f64;
            let o = DVec3::new(
                (f * 0.37).sin() * 40.0,
                (f * 0.71).cos() * 40.0,
                (f * 0.13).sin() * 40.0,
            );
            let mut d = (DVec3::splat(15.0) - o).normalize() + DVec3::new((f * 1.3).cos(), (f * 0.9).sin(), 0.0) * 0.2;
            if k % 10 == 0 {
                d = DVec3::X;
            }
            let ray = BoxRay::new(o, d);
            // Without pruning, and pruning beyond each visited box's entry
            // plus one, as a closest-hit search would.
            for prune in [false, true] {
                let step = |item: u32, limit: f64| {
                    let (lo, hi) = boxes[item as usize];
                    match ray.entry(lo, hi, f64::INFINITY) {
                        Some(t) if prune => limit.min(t + 1.0),
                        _ => limit,
                    }
                };
                let (mut want, mut got) = (Vec::new(), Vec::new());
                reference_walk(&nodes, &order, &ray, |i, l| {
                    want.push((i, l));
                    step(i, l)
                });
                bvh.traverse(&ray, f64::INFINITY, &mut stack, |i, l| {
                    got.push((i, l));
                    step(i, l)
                });
                assert_eq!(got, want, "ray {k}, pruning {prune}");
            }
        }
        // Points: the same items, first child first.
        for k in 0..200 {
            let f = k as f64;
            let p = DVec3::new(
                (f * 0.37).fract() * 30.0,
                (f * 0.71).fract() * 30.0,
                (f * 0.13).fract() * 30.0,
            );
            let mut got = Vec::new();
            bvh.containing(p, |i| got.push(i));
            let mut want = Vec::new();
            let mut stack = vec![0usize];
            while let Some(i) = stack.pop() {
                let n = nodes[i];
                if p.cmplt(n.lo).any() || p.cmpgt(n.hi).any() {
                    continue;
                }
                if n.count > 0 {
                    want.extend_from_slice(&order[n.first as usize..(n.first + n.count) as usize]);
                } else {
                    stack.push(n.first as usize);
                    stack.push(i + 1);
                }
            }
            assert_eq!(got, want, "point {k}");
        }
    }

    #[test]
    fn building_is_deterministic_and_handles_identical_boxes() {
        let boxes = vec![(DVec3::ZERO, DVec3::ONE); 100];
        let a = Bvh::build(&boxes);
        let b = Bvh::build(&boxes);
        assert_eq!(a.order, b.order);
        let mut n = 0;
        a.traverse(
            &BoxRay::new(DVec3::splat(-1.0), DVec3::ONE.normalize()),
            f64::INFINITY,
            &mut Vec::new(),
            |_, l| {
                n += 1;
                l
            },
        );
        assert_eq!(n, 100);
    }
}
