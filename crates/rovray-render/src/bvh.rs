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

/// A node: `count == 0` is an inner node whose children are the next node
/// and `first`; otherwise the items `order[first..first + count]`.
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

/// The hierarchy.
#[derive(Clone, Debug, Default)]
pub struct Bvh {
    nodes: Vec<BvhNode>,
    /// For each inner node, its children's boxes (unused for leaves).
    children: Vec<ChildBoxes>,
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

/// A box's centre, which the splits sort by (recomputed rather than
/// stored, to keep big builds small).
#[inline]
fn centroid(b: Aabb) -> DVec3 {
    (b.0 + b.1) * 0.5
}

fn union(a: Aabb, b: Aabb) -> Aabb {
    (a.0.min(b.0), a.1.max(b.1))
}

const EMPTY: Aabb = (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY));

/// A subtree built on its own, with node links relative to its first node.
struct Subtree {
    nodes: Vec<BvhNode>,
}

impl Bvh {
    /// Builds the tree over `boxes` (item `i` has box `boxes[i]`).
    pub fn build(boxes: &[Aabb]) -> Bvh {
        let mut order: Vec<u32> = (0..boxes.len() as u32).collect();
        if boxes.is_empty() {
            return Bvh::default();
        }
        let tree = build_range(boxes, &mut order, 0, 0);
        let nodes = tree.nodes;
        let children = (0..nodes.len())
            .map(|i| {
                let n = &nodes[i];
                if n.count > 0 {
                    return ChildBoxes::default();
                }
                let (a, b) = (&nodes[i + 1], &nodes[n.first as usize]);
                let mut c = ChildBoxes::default();
                for axis in 0..3 {
                    c.lo[axis] = [a.lo[axis], b.lo[axis]];
                    c.hi[axis] = [a.hi[axis], b.hi[axis]];
                }
                c
            })
            .collect();
        Bvh { nodes, children, order }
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
        mut limit: f64,
        stack: &mut Vec<(u32, f64)>,
        mut visit: impl FnMut(u32, f64) -> f64,
    ) {
        if self.nodes.is_empty() {
            return;
        }
        let root = &self.nodes[0];
        if ray.entry(root.lo, root.hi, limit).is_none() {
            return;
        }
        stack.clear();
        let (mut index, mut near) = (0u32, 0.0);
        loop {
            if near <= limit {
                let node = &self.nodes[index as usize];
                if node.count == 0 {
                    let (a, b) = (index + 1, node.first);
                    let [ta, tb] = ray.entries(&self.children[index as usize], limit);
                    match (ta < f64::INFINITY, tb < f64::INFINITY) {
                        (true, true) => {
                            let (first, second) = if ta <= tb {
                                ((a, ta), (b, tb))
                            } else {
                                ((b, tb), (a, ta))
                            };
                            stack.push(second);
                            (index, near) = first;
                            continue;
                        }
                        (true, false) => {
                            (index, near) = (a, ta);
                            continue;
                        }
                        (false, true) => {
                            (index, near) = (b, tb);
                            continue;
                        }
                        (false, false) => {}
                    }
                } else {
                    for &item in &self.order[node.first as usize..(node.first + node.count) as usize] {
                        limit = visit(item, limit);
                        if limit < 0.0 {
                            return;
                        }
                    }
                }
            }
            match stack.pop() {
                Some(next) => (index, near) = next,
                None => return,
            }
        }
    }

    /// Calls `visit(item)` for every item whose box contains `p`.
    pub fn containing(&self, p: DVec3, mut visit: impl FnMut(u32)) {
        if self.nodes.is_empty() {
            return;
        }
        let mut stack = [0u32; MAX_DEPTH];
        let mut top = 1;
        while top > 0 {
            top -= 1;
            let index = stack[top];
            let node = &self.nodes[index as usize];
            if p.cmplt(node.lo).any() || p.cmpgt(node.hi).any() {
                continue;
            }
            if node.count > 0 {
                for &item in &self.order[node.first as usize..(node.first + node.count) as usize] {
                    visit(item);
                }
            } else {
                stack[top] = node.first;
                stack[top + 1] = index + 1;
                top += 2;
            }
        }
    }
}

/// Builds the subtree over `order[..]` (whose items start at `offset` in
/// the full order) at `depth`.
fn build_range(boxes: &[Aabb], order: &mut [u32], offset: usize, depth: usize) -> Subtree {
    let bounds = order.iter().fold(EMPTY, |acc, &i| union(acc, boxes[i as usize]));
    let leaf = |order: &[u32]| Subtree {
        nodes: vec![BvhNode {
            lo: bounds.0,
            hi: bounds.1,
            first: offset as u32,
            count: order.len() as u32,
        }],
    };
    let n = order.len();
    if n <= MAX_LEAF || depth + 2 >= MAX_DEPTH {
        return leaf(order);
    }
    let Some(mid) = split(boxes, order, bounds) else {
        return leaf(order);
    };
    let (left, right) = order.split_at_mut(mid);
    let (l, r) = if n >= PARALLEL_BUILD {
        rayon::join(
            || build_range(boxes, left, offset, depth + 1),
            || build_range(boxes, right, offset + mid, depth + 1),
        )
    } else {
        (
            build_range(boxes, left, offset, depth + 1),
            build_range(boxes, right, offset + mid, depth + 1),
        )
    };
    let mut nodes = Vec::with_capacity(1 + l.nodes.len() + r.nodes.len());
    let right_index = 1 + l.nodes.len() as u32;
    nodes.push(BvhNode {
        lo: bounds.0,
        hi: bounds.1,
        first: right_index,
        count: 0,
    });
    relocate(&mut nodes, l.nodes, 1);
    relocate(&mut nodes, r.nodes, right_index);
    Subtree { nodes }
}

/// Appends a subtree's nodes, shifting its inner links by `base`.
fn relocate(nodes: &mut Vec<BvhNode>, sub: Vec<BvhNode>, base: u32) {
    nodes.extend(sub.into_iter().map(|mut n| {
        if n.count == 0 {
            n.first += base;
        }
        n
    }));
}

/// Partitions `order` by the best binned SAH split; returns the size of
/// the first part, or None when keeping a leaf is cheaper.
fn split(boxes: &[Aabb], order: &mut [u32], bounds: Aabb) -> Option<usize> {
    let (clo, chi) = order.iter().fold(EMPTY, |acc, &i| {
        let c = centroid(boxes[i as usize]);
        (acc.0.min(c), acc.1.max(c))
    });
    let extent = chi - clo;
    let axis = if extent.x >= extent.y && extent.x >= extent.z {
        0
    } else if extent.y >= extent.z {
        1
    } else {
        2
    };
    let n = order.len();
    if extent[axis] <= 0.0 {
        // Every centroid in one place: split in the middle of the list.
        return (n > MAX_LEAF * 4).then_some(n / 2);
    }
    let scale = BINS as f64 / extent[axis];
    let bin_of = |i: u32| (((centroid(boxes[i as usize])[axis] - clo[axis]) * scale) as usize).min(BINS - 1);
    let mut counts = [0usize; BINS];
    let mut bin_boxes = [EMPTY; BINS];
    for &i in order.iter() {
        let b = bin_of(i);
        counts[b] += 1;
        bin_boxes[b] = union(bin_boxes[b], boxes[i as usize]);
    }
    // Cost of splitting after bin k: sweep from the left and the right.
    let mut left_area = [0.0; BINS];
    let mut left_count = [0usize; BINS];
    let mut acc = EMPTY;
    let mut count = 0;
    for k in 0..BINS {
        acc = union(acc, bin_boxes[k]);
        count += counts[k];
        left_area[k] = surface_area(acc.0, acc.1);
        left_count[k] = count;
    }
    let mut best: Option<(f64, usize)> = None;
    let mut acc = EMPTY;
    let mut count = 0;
    for k in (1..BINS).rev() {
        acc = union(acc, bin_boxes[k]);
        count += counts[k];
        let cost = left_area[k - 1] * left_count[k - 1] as f64 + surface_area(acc.0, acc.1) * count as f64;
        if left_count[k - 1] > 0 && count > 0 && best.is_none_or(|(c, _)| cost < c) {
            best = Some((cost, k));
        }
    }
    let (cost, k) = best?;
    let area = surface_area(bounds.0, bounds.1);
    let leaf_cost = n as f64;
    let split_cost = TRAVERSAL_COST + if area > 0.0 { cost / area } else { leaf_cost };
    if split_cost >= leaf_cost && n <= MAX_LEAF * 4 {
        return None;
    }
    // Stable partition keeps equal items in their original order.
    let (mut a, mut b): (Vec<u32>, Vec<u32>) = order.iter().partition(|&&i| bin_of(i) < k);
    let mid = a.len();
    a.append(&mut b);
    order.copy_from_slice(&a);
    Some(mid)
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
