//! Isosurfaces, intersected as POV-Ray 3.7 does: the ray is clipped to the
//! container, the container's surface counts where the function is
//! negative on it (unless `open`), and roots are found by depth-first
//! bisection that discards intervals where the function, bounded by
//! `max_gradient`, cannot change sign.
//!
//! POV-Ray also keeps a per-thread "no root near here" cache: after a ray
//! finds no root, later rays whose search interval ends lie close to the
//! stored ones are declared misses without evaluating anything. The cache
//! is not conservative, so it decides which pixels are drawn; rovray keeps
//! the same state, and the renderer redoes the blocks whose first lookup
//! would have gone otherwise with the cache POV-Ray's single-thread order
//! hands them.

use super::basic::box_slabs;
use super::{PrimHit, EPSILON};
use crate::pattern::PatternContext;
use crate::ray::Ray;
use glam::DVec3;
use rovray_scene::{Function, IsoContainer, Isosurface, Transform};
use std::cell::RefCell;
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use std::sync::Arc;

/// The slab test's "infinitely far".
const BOUND_HUGE: f64 = 2e10;

/// Hit kind of roots (container hits use box side + 1).
const SURFACE: u32 = 0;

/// Source of object identities for the cache.
static NEXT_ID: AtomicUsize = AtomicUsize::new(1);

/// The cache part of the per-thread state: what one ray leaves for the next.
#[derive(Clone, Copy, Debug, Default)]
pub struct IsoCache {
    /// The cache holds a segment without roots.
    cache: bool,
    /// Which isosurface armed it.
    current: usize,
    /// The segment's ends, in object space.
    a: DVec3,
    b: DVec3,
    /// The smallest function value sampled on it.
    fmax: f64,
}

/// The first cache lookup of a block: the only one whose outcome can depend
/// on the cache the block starts with (every lookup rewrites the cache).
#[derive(Clone, Copy, Debug)]
pub struct FirstLookup {
    id: usize,
    a: DVec3,
    b: DVec3,
    max_gradient: f64,
}

impl FirstLookup {
    /// Whether the lookup would have declared a miss with cache `c`.
    fn hits(&self, c: &IsoCache) -> bool {
        if !c.cache || c.current != self.id {
            return false;
        }
        let lb = (self.a - c.a).length();
        let le = (self.b - c.b).length();
        c.fmax - self.max_gradient * lb.max(le) > 0.0
    }
}

/// What a block did with the cache: its first lookup (None: it made none)
/// and the cache it leaves.
#[derive(Clone, Copy, Debug, Default)]
pub struct BlockCache {
    first: Option<FirstLookup>,
    last: IsoCache,
}

impl BlockCache {
    /// Whether the block, rendered from an empty cache, would have drawn
    /// differently had it started with `incoming` (so it must be redone).
    pub fn differs_from(&self, incoming: &IsoCache) -> bool {
        self.first.is_some_and(|f| f.hits(incoming))
    }

    /// The cache after the block, given the one it started with.
    pub fn after(&self, incoming: IsoCache) -> IsoCache {
        if self.first.is_some() {
            self.last
        } else {
            incoming
        }
    }
}

/// The per-thread state POV-Ray's isosurface code keeps between rays.
#[derive(Default)]
struct ThreadState {
    cache: IsoCache,
    /// The ray being traced is a shadow ray (which never arms the cache).
    shadow: bool,
    /// The block's first lookup, once made.
    first: Option<FirstLookup>,
}

thread_local! {
    static STATE: RefCell<ThreadState> = RefCell::new(ThreadState::default());
}

/// Starts a block with cache `c` (as the previous block left it).
pub fn start_block(c: IsoCache) {
    STATE.with(|s| {
        *s.borrow_mut() = ThreadState {
            cache: c,
            ..ThreadState::default()
        }
    });
}

/// What the block since `start_block` did with the cache.
pub fn end_block() -> BlockCache {
    STATE.with(|s| {
        let s = s.borrow();
        BlockCache {
            first: s.first,
            last: s.cache,
        }
    })
}

/// Tells the isosurfaces whether the rays that follow are shadow rays.
pub fn set_shadow_rays(shadow: bool) {
    STATE.with(|s| s.borrow_mut().shadow = shadow);
}

/// A prepared isosurface.
#[derive(Debug)]
pub struct IsoShape {
    function: Arc<Function>,
    patterns: Arc<PatternContext>,
    container: IsoContainer,
    threshold: f64,
    accuracy: f64,
    max_trace: u32,
    closed: bool,
    evaluate: Option<[f64; 3]>,
    /// `max_gradient`; with `evaluate` it grows as rays find steeper slopes.
    max_gradient: AtomicU64,
    id: usize,
    /// The object's `clipped_by` shapes: POV-Ray tests them inside the
    /// root search, where a clipped hit still counts towards `max_trace`.
    clips: Vec<ClipTest>,
}

/// One `clipped_by` shape, as isosurfaces and height fields test it during
/// their root search.
#[derive(Clone, Debug)]
pub struct ClipTest {
    /// Its geometry.
    pub prim: super::Primitive,
    /// Its placement.
    pub transform: Option<Transform>,
    /// `inverse`: the outside counts.
    pub inverted: bool,
}

/// Whether a world point survives every clip shape.
pub fn unclipped(clips: &[ClipTest], p: DVec3) -> bool {
    clips
        .iter()
        .all(|c| c.prim.inside(p, c.transform.as_ref()) != c.inverted)
}

impl Clone for IsoShape {
    fn clone(&self) -> Self {
        IsoShape {
            function: self.function.clone(),
            patterns: self.patterns.clone(),
            container: self.container,
            threshold: self.threshold,
            accuracy: self.accuracy,
            max_trace: self.max_trace,
            closed: self.closed,
            evaluate: self.evaluate,
            max_gradient: AtomicU64::new(self.max_gradient.load(Ordering::Relaxed)),
            id: NEXT_ID.fetch_add(1, Ordering::Relaxed),
            clips: self.clips.clone(),
        }
    }
}

/// One sample of the search: a ray distance and the (sign-adjusted) value.
#[derive(Clone, Copy)]
struct Sample {
    t: f64,
    f: f64,
}

/// What one root search works with.
struct Search<'a> {
    iso: &'a IsoShape,
    p: DVec3,
    v: DVec3,
    /// |v|: local length per unit of ray distance.
    len: f64,
    /// +1 or −1: which sign counts as inside for the current segment.
    sign: f64,
    max_gradient: f64,
    /// The smallest value sampled so far.
    fmax: f64,
}

impl Search<'_> {
    fn g(&self, t: f64) -> f64 {
        self.iso.g(self.p + self.v * t)
    }

    /// POV-Ray's recursive subdivision: the nearest leaf interval whose
    /// right end is inside gives the root.
    fn subdivide(&mut self, e1: Sample, e2: Sample, mut dt: f64, delta: f64, k: f64) -> Option<f64> {
        if let Some([_, p1, _]) = self.iso.evaluate {
            let est = (e2.f - e1.f).abs() * k;
            if self.max_gradient < est * p1 {
                self.max_gradient = est * p1 * p1;
                dt = self.max_gradient * self.len * delta;
            }
        }
        if delta < self.iso.accuracy {
            return (e2.f < 0.0).then_some(e2.t);
        }
        if e1.f + e2.f - dt < 0.0 {
            let delta = delta * 0.5;
            let dt = dt * 0.5;
            let t = e1.t + delta;
            let m = Sample {
                t,
                f: self.sign * self.g(t),
            };
            self.fmax = self.fmax.min(m.f);
            return self
                .subdivide(e1, m, dt, delta, 2.0 * k)
                .or_else(|| self.subdivide(m, e2, dt, delta, 2.0 * k));
        }
        None
    }

    /// The first root in [a, b], consulting and maintaining the cache.
    fn find_root(&mut self, a: f64, b: f64, state: &mut ThreadState) -> Option<f64> {
        let iso = self.iso;
        let lookup = FirstLookup {
            id: iso.id,
            a: self.p + self.v * a,
            b: self.p + self.v * b,
            max_gradient: self.max_gradient,
        };
        if state.first.is_none() {
            state.first = Some(lookup);
        }
        if lookup.hits(&state.cache) {
            return None;
        }
        state.cache.cache = false;
        let mut e1 = Sample {
            t: a,
            f: self.sign * self.g(a),
        };
        self.fmax = e1.f;
        if !iso.closed && e1.f < 0.0 {
            self.sign = -self.sign;
            e1.f = -e1.f;
        }
        let e2 = Sample {
            t: b,
            f: self.sign * self.g(b),
        };
        self.fmax = self.fmax.min(e2.f);
        let delta = b - a;
        if let Some([p0, _, p2]) = iso.evaluate {
            if self.max_gradient > p0 {
                self.max_gradient *= p2;
            }
        }
        let dt = self.max_gradient * self.len * delta;
        let root = self.subdivide(e1, e2, dt, delta, 1.0 / (self.len * delta));
        state.cache.fmax = self.fmax;
        if root.is_none() && !state.shadow {
            state.cache.cache = true;
            state.cache.a = lookup.a;
            state.cache.b = lookup.b;
            state.cache.current = iso.id;
        }
        root
    }
}

impl IsoShape {
    /// Prepares an isosurface; `patterns` serves the function's patterns.
    pub fn new(iso: &Isosurface, patterns: Arc<PatternContext>) -> Self {
        IsoShape {
            function: iso.function.clone(),
            patterns,
            container: iso.container,
            threshold: iso.threshold,
            accuracy: iso.accuracy,
            max_trace: iso.max_trace,
            closed: iso.closed,
            evaluate: iso.evaluate,
            max_gradient: AtomicU64::new(iso.max_gradient.to_bits()),
            id: NEXT_ID.fetch_add(1, Ordering::Relaxed),
            clips: Vec::new(),
        }
    }

    /// Lets the root search test the object's `clipped_by` shapes.
    pub fn set_clips(&mut self, clips: Vec<ClipTest>) {
        self.clips = clips;
    }

    fn unclipped(&self, p: DVec3) -> bool {
        unclipped(&self.clips, p)
    }

    fn f(&self, q: DVec3) -> f64 {
        crate::function::call(&self.function, &[q.x, q.y, q.z], &self.patterns)[0]
    }

    /// The function relative to the threshold: negative inside.
    fn g(&self, q: DVec3) -> f64 {
        self.f(q) - self.threshold
    }

    /// The ray's interval inside the container, with the box sides there.
    fn container_span(&self, p: DVec3, v: DVec3) -> Option<(f64, u32, f64, u32)> {
        container_span(&self.container, p, v)
    }

    /// Pushes the isosurface's hits along `ray`.
    pub fn intersect(&self, ray: &Ray, transform: Option<&Transform>, out: &mut Vec<PrimHit>) {
        let (p, v) = match transform {
            Some(t) => (t.inverse_point(ray.origin), t.inverse_direction(ray.direction)),
            None => (ray.origin, ray.direction),
        };
        let Some((t1, s1, t2, s2)) = self.container_span(p, v) else {
            return;
        };
        let mut t1 = t1.max(0.0);
        let mut t2 = t2;
        let acc = self.accuracy;
        let mut search = Search {
            iso: self,
            p,
            v,
            len: v.length(),
            sign: 1.0,
            max_gradient: f64::from_bits(self.max_gradient.load(Ordering::Relaxed)),
            fmax: 0.0,
        };
        let mg = search.max_gradient;
        let start = out.len();
        let mut traced = 0;
        let container_hit = |t: f64, side: u32| PrimHit {
            t,
            kind: match self.container {
                IsoContainer::Box { .. } => side + 1,
                IsoContainer::Sphere { .. } => SURFACE,
            },
            param: 0.0,
        };
        if self.closed {
            if t1 > acc {
                if search.g(t1) < 0.0 && self.unclipped(ray.at(t1)) {
                    out.push(container_hit(t1, s1));
                    traced = 1;
                    search.sign = -1.0;
                }
            } else {
                if search.g(t1) < 4.0 * mg * acc {
                    t1 = 5.0 * acc;
                    if search.g(t1) < 0.0 {
                        search.sign = -1.0;
                    }
                }
                if search.g(t2) < 0.0 && self.unclipped(ray.at(t2)) {
                    out.push(container_hit(t2, s2));
                }
            }
        }
        t2 = t2.min(BOUND_HUGE);
        t1 = t1.min(t2);
        let mut tmin = t1;
        let tmax = t2;
        if tmax - tmin < acc {
            if out.len() > start {
                out.pop();
            }
            return;
        }
        if t1 < acc && search.sign == 1.0 {
            let g = search.g(tmin);
            if g.abs() < 4.0 * mg * acc {
                tmin = 5.0 * acc;
                if search.g(tmin) < 0.0 {
                    search.sign = -1.0;
                }
            }
        }
        STATE.with(|state| {
            let mut state = state.borrow_mut();
            while traced < self.max_trace {
                let Some(r) = search.find_root(tmin, tmax, &mut state) else {
                    break;
                };
                if self.unclipped(ray.at(r)) {
                    out.push(PrimHit {
                        t: r,
                        kind: SURFACE,
                        param: 0.0,
                    });
                }
                tmin = r + 5.0 * acc;
                if tmax - tmin < acc {
                    break;
                }
                search.sign = -search.sign;
                traced += 1;
            }
        });
        if self.evaluate.is_some() {
            let _ = self
                .max_gradient
                .fetch_update(Ordering::Relaxed, Ordering::Relaxed, |old| {
                    (search.max_gradient > f64::from_bits(old)).then_some(search.max_gradient.to_bits())
                });
        }
    }

    /// The outward unit normal at world point `p` of a hit of `kind`.
    pub fn normal(&self, p: DVec3, kind: u32, transform: Option<&Transform>) -> DVec3 {
        let q = transform.map_or(p, |t| t.inverse_point(p));
        let n = if kind != SURFACE {
            super::basic::box_side_normal(kind - 1)
        } else {
            match self.container {
                IsoContainer::Sphere { centre, radius } if ((q - centre).length() - radius).abs() < EPSILON => {
                    (q - centre) / radius
                }
                _ => {
                    let a = self.accuracy;
                    let f0 = self.f(q);
                    let n = DVec3::new(
                        self.f(q + DVec3::new(a, 0.0, 0.0)) - f0,
                        self.f(q + DVec3::new(0.0, a, 0.0)) - f0,
                        self.f(q + DVec3::new(0.0, 0.0, a)) - f0,
                    );
                    if n == DVec3::ZERO {
                        DVec3::X
                    } else {
                        super::normalize(n)
                    }
                }
            }
        };
        // POV-Ray always has a transformation here, so the normal is
        // carried through it and normalised a second time.
        match transform {
            Some(t) => super::normalize(t.normal(n)),
            None => super::normalize(n),
        }
    }

    /// Whether an object-space point is inside (before `inverse`).
    pub fn inside_local(&self, q: DVec3) -> bool {
        let in_container = match self.container {
            IsoContainer::Box { min, max } => q.cmpge(min).all() && q.cmple(max).all(),
            IsoContainer::Sphere { centre, radius } => (centre - q).length_squared() <= radius * radius,
        };
        in_container && self.g(q) <= 0.0
    }

    /// The container's box in object space.
    pub fn local_bounds(&self) -> (DVec3, DVec3) {
        match self.container {
            IsoContainer::Box { min, max } => (min, max),
            IsoContainer::Sphere { centre, radius } => (centre - radius, centre + radius),
        }
    }
}

/// The interval of the ray `p + t·v` inside an isosurface or parametric
/// container (t in units of `v`), with the box sides there.
pub(super) fn container_span(container: &IsoContainer, p: DVec3, v: DVec3) -> Option<(f64, u32, f64, u32)> {
    match *container {
        IsoContainer::Box { min, max } => box_slabs(p, v, min, max),
        IsoContainer::Sphere { centre, radius } => {
            let len = v.length();
            let u = v / len;
            let oc = centre - p;
            let l2 = oc.length_squared();
            let tau = oc.dot(u);
            let r2 = radius * radius;
            if l2 >= r2 && tau < EPSILON {
                return None;
            }
            let h = r2 - l2 + tau * tau;
            if h <= EPSILON {
                return None;
            }
            let h = h.sqrt();
            Some(((tau - h) / len, 0, (tau + h) / len, 0))
        }
    }
}
