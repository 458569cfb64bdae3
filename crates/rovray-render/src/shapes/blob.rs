//! Blobs: a density field summed from spheres, ellipsoids and cylinders
//! (with hemispherical ends). Along a ray each component contributes a
//! quartic inside its interval of influence; POV-Ray's event list, rebasing
//! of the ray parameter, Bernstein hull test and solver are reproduced.

use super::{local_unit_ray, normalize, PrimHit, MAX_DISTANCE};
use crate::polysolv::solve_polynomial;
use crate::ray::Ray;
use glam::DVec3;
use rovray_scene::{BlobComponent, BlobKind, Transform};

/// Nearest hit that counts (world units).
const MIN_DEPTH: f64 = 1e-2;
/// Element intervals starting closer than this start at 0.
const MIN_DIST: f64 = 1e-2;
/// Blobs with more entries than this get a box tree over them.
const TREE_MIN_ENTRIES: usize = 16;

/// A box around everything an entry can contribute to, slightly enlarged
/// (the tree only preselects; `interval` decides).
fn entry_box(e: &Entry) -> crate::bvh::Aabb {
    let r = e.rad2.sqrt();
    let around = |t: &Transform, lo: DVec3, hi: DVec3| {
        let mut b = (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY));
        for k in 0..8 {
            let c = DVec3::new(
                if k & 1 == 0 { lo.x } else { hi.x },
                if k & 2 == 0 { lo.y } else { hi.y },
                if k & 4 == 0 { lo.z } else { hi.z },
            );
            let w = t.point(c);
            b = (b.0.min(w), b.1.max(w));
        }
        b
    };
    let (lo, hi) = match &e.element {
        Element::Sphere(o) => (*o - DVec3::splat(r), *o + DVec3::splat(r)),
        Element::Ellipsoid(o, t) => around(t, *o - DVec3::splat(r), *o + DVec3::splat(r)),
        Element::BaseHemisphere(t) => around(t, DVec3::new(-r, -r, -r), DVec3::new(r, r, 0.0)),
        Element::ApexHemisphere(t, len) => around(t, DVec3::new(-r, -r, *len), DVec3::new(r, r, len + r)),
        Element::Cylinder(t, len) => around(t, DVec3::new(-r, -r, 0.0), DVec3::new(r, r, *len)),
    };
    let pad = (hi - lo).max_element() * 1e-6 + 1e-9;
    (lo - DVec3::splat(pad), hi + DVec3::splat(pad))
}

/// Shapes of the field's elements.
#[derive(Clone, Debug)]
enum Element {
    Sphere(DVec3),
    Ellipsoid(DVec3, Transform),
    BaseHemisphere(Transform),
    ApexHemisphere(Transform, f64),
    Cylinder(Transform, f64),
}

/// One element with its density coefficients `c0 r⁴ + c1 r² + c2`.
#[derive(Clone, Debug)]
struct Entry {
    element: Element,
    rad2: f64,
    c: [f64; 3],
    /// The component's own texture (a cylinder's three elements share it).
    texture: Option<std::sync::Arc<rovray_scene::Texture>>,
}

/// A blob.
#[derive(Clone, Debug)]
pub struct Blob {
    entries: Vec<Entry>,
    /// Boxes of the entries, for blobs with many components: a ray only
    /// visits the entries whose box it meets.
    tree: Option<std::sync::Arc<crate::bvh::Bvh>>,
    threshold: f64,
    sturm: bool,
    /// Inside CSG every hit is needed.
    pub in_csg: bool,
}

/// Local ray of an element: point, unit direction and the direction's length.
fn element_ray(t: &Transform, p: DVec3, d: DVec3) -> (DVec3, DVec3, f64) {
    let pp = t.inverse_point(p);
    let dd = t.inverse_direction(d);
    let l = dd.length();
    (pp, dd * (1.0 / l), l)
}

/// Lists a blob's ray test fills, kept per thread between rays.
#[derive(Default)]
struct Scratch {
    /// Elements whose boxes the ray crosses.
    found: Vec<usize>,
    /// The element tree's walk.
    stack: crate::bvh::TraversalStack,
    /// Where the ray enters and leaves each element: (bound, enter?, element).
    events: Vec<(f64, bool, usize)>,
    /// The quartic of each entered element.
    stored: Vec<(usize, [f64; 5])>,
}

thread_local! {
    static SCRATCH: std::cell::RefCell<Scratch> = std::cell::RefCell::new(Scratch::default());
    /// The entries found at a point (normals and inside tests).
    static ENTRIES_AT: std::cell::RefCell<Vec<usize>> = const { std::cell::RefCell::new(Vec::new()) };
}

impl Blob {
    /// POV-Ray's `Make_Blob`: a cylinder brings its two hemispheres.
    pub fn new(components: &[BlobComponent], threshold: f64, sturm: bool) -> Blob {
        let mut entries = Vec::new();
        for c in components {
            let rad2 = c.radius * c.radius;
            let s = c.strength;
            let coef = [s / (rad2 * rad2), -(2.0 * s) / rad2, s];
            let texture = c.texture.clone();
            let mut push = |element| {
                entries.push(Entry {
                    element,
                    rad2,
                    c: coef,
                    texture: texture.clone(),
                })
            };
            match (&c.kind, &c.transform) {
                (BlobKind::Sphere { centre }, None) => push(Element::Sphere(*centre)),
                (BlobKind::Sphere { centre }, Some(t)) => push(Element::Ellipsoid(*centre, *t)),
                (BlobKind::Cylinder { length }, t) => {
                    let t = t.unwrap_or_default();
                    push(Element::Cylinder(t, *length));
                    push(Element::BaseHemisphere(t));
                    push(Element::ApexHemisphere(t, *length));
                }
            }
        }
        let tree = (entries.len() > TREE_MIN_ENTRIES).then(|| {
            let boxes: Vec<crate::bvh::Aabb> = entries.iter().map(entry_box).collect();
            std::sync::Arc::new(crate::bvh::Bvh::build(&boxes))
        });
        Blob {
            entries,
            tree,
            threshold,
            sturm,
            in_csg: false,
        }
    }

    /// The entries the local ray may meet, in ascending order (the order
    /// the events are built in decides ties, so it stays the written one).
    fn candidates(&self, p: DVec3, d: DVec3, found: &mut Vec<usize>, stack: &mut crate::bvh::TraversalStack) {
        found.clear();
        let Some(tree) = &self.tree else {
            found.extend(0..self.entries.len());
            return;
        };
        tree.traverse(&crate::bvh::BoxRay::new(p, d), f64::INFINITY, stack, |i, limit| {
            found.push(i as usize);
            limit
        });
        found.sort_unstable();
    }

    /// The interval along the local ray where an element has influence.
    fn interval(e: &Entry, p: DVec3, d: DVec3) -> Option<(f64, f64)> {
        let clip = |x: f64| if x < MIN_DIST { 0.0 } else { x };
        let sphere = |v: DVec3, dd: DVec3| -> Option<(f64, f64)> {
            let b = v.dot(dd);
            let t = v.length_squared();
            let disc = b * b - t + e.rad2;
            if disc < 1e-10 {
                return None;
            }
            let s = disc.sqrt();
            Some((-b - s, -b + s))
        };
        let ordered = |tmin: f64, tmax: f64| -> Option<(f64, f64)> {
            if tmax == tmin {
                return None;
            }
            Some(if tmax < tmin { (tmax, tmin) } else { (tmin, tmax) })
        };
        match &e.element {
            Element::Sphere(o) => {
                let (tmin, tmax) = sphere(p - *o, d)?;
                ordered(clip(tmin), clip(tmax))
            }
            Element::Ellipsoid(o, t) => {
                let (pp, dd, l) = element_ray(t, p, d);
                let (tmin, tmax) = sphere(pp - *o, dd)?;
                ordered(clip(tmin / l), clip(tmax / l))
            }
            Element::BaseHemisphere(t) | Element::ApexHemisphere(t, _) => {
                let apex = matches!(e.element, Element::ApexHemisphere(..));
                let (mut pp, dd, l) = element_ray(t, p, d);
                if let Element::ApexHemisphere(_, len) = e.element {
                    pp.z -= len;
                }
                let (mut tmin, mut tmax) = sphere(pp, dd)?;
                if tmax < tmin {
                    std::mem::swap(&mut tmin, &mut tmax);
                }
                let z1 = pp.z + tmin * dd.z;
                let z2 = pp.z + tmax * dd.z;
                let (in1, in2) = if apex {
                    (z1 > 0.0, z2 > 0.0)
                } else {
                    (z1 < 0.0, z2 < 0.0)
                };
                let (out1, out2) = if apex {
                    (z1 <= 0.0, z2 <= 0.0)
                } else {
                    (z1 >= 0.0, z2 >= 0.0)
                };
                if out1 && out2 {
                    return None;
                }
                if in1 && in2 {
                    return Some((tmin / l, tmax / l));
                }
                let tp = -pp.z / dd.z;
                if out1 {
                    tmin = clip(tp);
                } else {
                    tmax = clip(tp);
                }
                Some((tmin / l, tmax / l))
            }
            Element::Cylinder(t, len) => {
                let (pp, dd, l) = element_ray(t, p, d);
                let (mut tmin, mut tmax) = (2e10f64, -2e10f64);
                let mut update = |k: f64| {
                    tmin = tmin.min(k);
                    tmax = tmax.max(k);
                };
                let a = dd.x * dd.x + dd.y * dd.y;
                if a > 1e-10 {
                    let b = pp.x * dd.x + pp.y * dd.y;
                    let c = pp.x * pp.x + pp.y * pp.y - e.rad2;
                    let disc = b * b - a * c;
                    if disc > 1e-10 {
                        let s = disc.sqrt();
                        for k in [(-b + s) / a, (-b - s) / a] {
                            let z = pp.z + k * dd.z;
                            if (0.0..=*len).contains(&z) {
                                update(k);
                            }
                        }
                    }
                }
                if dd.z.abs() > 1e-10 {
                    for h in [0.0, *len] {
                        let k = (h - pp.z) / dd.z;
                        let x = pp.x + k * dd.x;
                        let y = pp.y + k * dd.y;
                        if x * x + y * y <= e.rad2 {
                            update(k);
                        }
                    }
                }
                let (tmin, tmax) = (clip(tmin / l), clip(tmax / l));
                (tmin < tmax).then_some((tmin, tmax))
            }
        }
    }

    /// The element's quartic in the rebased parameter s of `P + s·D`.
    fn quartic(e: &Entry, p: DVec3, d: DVec3, m: f64) -> [f64; 5] {
        let (t0, t1, t2) = match &e.element {
            Element::Sphere(o) => {
                let v = p - *o;
                (v.length_squared(), v.dot(d), m * m)
            }
            Element::Ellipsoid(o, t) => {
                let v = t.inverse_point(p) - *o;
                let dd = t.inverse_direction(d);
                (v.length_squared(), v.dot(dd), dd.length_squared())
            }
            Element::BaseHemisphere(t) | Element::ApexHemisphere(t, _) => {
                let mut pp = t.inverse_point(p);
                if let Element::ApexHemisphere(_, len) = e.element {
                    pp.z -= len;
                }
                let dd = t.inverse_direction(d);
                (pp.length_squared(), pp.dot(dd), dd.length_squared())
            }
            Element::Cylinder(t, _) => {
                let pp = t.inverse_point(p);
                let dd = t.inverse_direction(d);
                (
                    pp.x * pp.x + pp.y * pp.y,
                    pp.x * dd.x + pp.y * dd.y,
                    dd.x * dd.x + dd.y * dd.y,
                )
            }
        };
        let [c0, c1, c2] = e.c;
        [
            c0 * t2 * t2,
            4.0 * c0 * t1 * t2,
            2.0 * c0 * (2.0 * t1 * t1 + t0 * t2) + c1 * t2,
            2.0 * t1 * (2.0 * c0 * t0 + c1),
            t0 * (c0 * t0 + c1) + c2,
        ]
    }

    /// Pushes the hits of a world ray.
    pub fn intersect(&self, ray: &Ray, transform: Option<&Transform>, out: &mut Vec<PrimHit>) {
        SCRATCH.with_borrow_mut(|scratch| self.intersect_with(ray, transform, out, scratch));
    }

    fn intersect_with(&self, ray: &Ray, transform: Option<&Transform>, out: &mut Vec<PrimHit>, scratch: &mut Scratch) {
        let (mut p, mut d, len) = local_unit_ray(ray, transform);
        let Scratch {
            found: candidates,
            stack,
            events,
            stored,
        } = scratch;
        self.candidates(p, d, candidates, stack);
        // Events: (bound, enter?, element).
        events.clear();
        for &i in candidates.iter() {
            let Some((tmin, tmax)) = Self::interval(&self.entries[i], p, d) else {
                continue;
            };
            let at = events.iter().position(|ev| ev.0 >= tmin).unwrap_or(events.len());
            events.insert(at, (tmin, true, i));
            let after = events[at + 1..]
                .iter()
                .position(|ev| ev.0 >= tmax)
                .map_or(events.len(), |k| at + 1 + k);
            events.insert(after, (tmax, false, i));
        }
        if events.is_empty() {
            return;
        }
        let start = if events[0].0 < 1e-3 { 0.0 } else { events[0].0 };
        for ev in events.iter_mut() {
            ev.0 -= start;
        }
        p += d * start;
        let mut m = events.iter().map(|e| e.0).fold(f64::NEG_INFINITY, f64::max);
        if m != 0.0 {
            d *= m;
            for ev in events.iter_mut() {
                ev.0 /= m;
            }
        } else {
            m = 1.0;
        }
        let mut coeffs = [0.0, 0.0, 0.0, 0.0, -self.threshold];
        // The quartic of each entered element, by element (few per ray).
        stored.clear();
        let mut in_flag = 0i32;
        let mut found = false;
        for i in 0..events.len() {
            let (bound, enter, el) = events[i];
            if enter {
                in_flag += 1;
                let q = Self::quartic(&self.entries[el], p, d, m);
                for k in 0..5 {
                    coeffs[k] += q[k];
                }
                stored.push((el, q));
            } else {
                let q = stored.iter().rev().find(|s| s.0 == el).map_or([0.0; 5], |s| s.1);
                for k in 0..5 {
                    coeffs[k] -= q[k];
                }
                in_flag -= 1;
                if in_flag == 0 {
                    continue;
                }
            }
            let Some(&(next, _, _)) = events.get(i + 1) else {
                continue;
            };
            if (next - bound).abs() < 1e-10 {
                continue;
            }
            let (l, w) = (bound, next - bound);
            let [c0, c1, c2, c3, c4] = coeffs;
            let n0 = c0 * w * w * w * w;
            let n1 = (c1 + 4.0 * c0 * l) * w * w * w;
            let n2 = (3.0 * l * (2.0 * c0 * l + c1) + c2) * w * w;
            let n3 = (2.0 * l * (2.0 * l * (c0 * l + 0.75 * c1) + c2) + c3) * w;
            let n4 = l * (l * (l * (c0 * l + c1) + c2) + c3) + c4;
            let b = [
                n4,
                n4 + 0.25 * n3,
                n4 + 0.5 * (n3 + n2 / 3.0),
                n4 + 0.5 * (1.5 * n3 + n2 + 0.5 * n1),
                n4 + n3 + n2 + n1 + n0,
            ];
            if b.iter().all(|&x| x >= 0.0) || b.iter().all(|&x| x <= 0.0) {
                continue;
            }
            for s in solve_polynomial(4, &coeffs, self.sturm, 1e-11) {
                if s < bound || s > next {
                    continue;
                }
                let depth = (s * m + start) / len;
                if depth > MIN_DEPTH && depth < MAX_DISTANCE {
                    out.push(PrimHit {
                        t: depth,
                        kind: 0,
                        param: 0.0,
                    });
                    found = true;
                }
            }
            if found && !self.in_csg {
                return;
            }
        }
    }

    /// The density of one element at a blob-space point.
    fn density(e: &Entry, x: DVec3) -> f64 {
        let f = |r2: f64| r2 * (r2 * e.c[0] + e.c[1]) + e.c[2];
        match &e.element {
            Element::Sphere(o) => {
                let r2 = (x - *o).length_squared();
                if r2 < e.rad2 {
                    f(r2)
                } else {
                    0.0
                }
            }
            Element::Ellipsoid(o, t) => {
                let r2 = (t.inverse_point(x) - *o).length_squared();
                if r2 < e.rad2 {
                    f(r2)
                } else {
                    0.0
                }
            }
            Element::BaseHemisphere(t) => {
                let q = t.inverse_point(x);
                let r2 = q.length_squared();
                if q.z <= 0.0 && r2 <= e.rad2 {
                    f(r2)
                } else {
                    0.0
                }
            }
            Element::ApexHemisphere(t, len) => {
                let mut q = t.inverse_point(x);
                q.z -= len;
                let r2 = q.length_squared();
                if q.z >= 0.0 && r2 <= e.rad2 {
                    f(r2)
                } else {
                    0.0
                }
            }
            Element::Cylinder(t, len) => {
                let q = t.inverse_point(x);
                let r2 = q.x * q.x + q.y * q.y;
                if (0.0..=*len).contains(&q.z) && r2 <= e.rad2 {
                    f(r2)
                } else {
                    0.0
                }
            }
        }
    }

    /// Calls `f` with each entry whose box holds local point `x`, in
    /// ascending order (the others add nothing to the field there).
    fn for_entries_at(&self, x: DVec3, mut f: impl FnMut(usize)) {
        let Some(tree) = &self.tree else {
            (0..self.entries.len()).for_each(f);
            return;
        };
        ENTRIES_AT.with_borrow_mut(|found| {
            found.clear();
            tree.containing(x, |i| found.push(i as usize));
            found.sort_unstable();
            found.iter().for_each(|&i| f(i));
        });
    }

    /// Whether any component has its own texture: then the surface's
    /// texture is the components' textures mixed by their field there.
    pub fn has_component_textures(&self) -> bool {
        self.entries.iter().any(|e| e.texture.is_some())
    }

    /// Calls `f` with the texture of each component that adds to the field
    /// at world point `p` (None: the blob's own texture) and its weight,
    /// the size of its field there; the weights sum to 1. POV-Ray's
    /// `Determine_Textures`. Returns false when no component reaches `p`.
    pub fn component_textures<'a>(
        &'a self,
        p: DVec3,
        transform: Option<&Transform>,
        mut f: impl FnMut(Option<&'a rovray_scene::Texture>, f32),
    ) -> bool {
        // Every entry, not just those of the tree at `x`: `f` shades, and
        // shading may look up entries of this blob again.
        let x = transform.map_or(p, |t| t.inverse_point(p));
        let total: f32 = self.entries.iter().map(|e| Self::density(e, x).abs() as f32).sum();
        if total <= 0.0 {
            return false;
        }
        let scale = 1.0 / total;
        for e in &self.entries {
            let d = Self::density(e, x).abs();
            if d > 0.0 {
                f(e.texture.as_deref(), d as f32 * scale);
            }
        }
        true
    }

    /// Inside test at a local point.
    pub fn inside_local(&self, x: DVec3) -> bool {
        let mut field = 0.0;
        self.for_entries_at(x, |i| field += Self::density(&self.entries[i], x));
        field > self.threshold - 1e-6
    }

    /// Outward normal at world point `p` (the field's negative gradient).
    pub fn normal(&self, p: DVec3, transform: Option<&Transform>) -> DVec3 {
        let x = transform.map_or(p, |t| t.inverse_point(p));
        let mut r = DVec3::ZERO;
        self.for_entries_at(x, |i| {
            let e = &self.entries[i];
            let val = |dist: f64| -2.0 * e.c[0] * dist - e.c[1];
            match &e.element {
                Element::Sphere(o) => {
                    let v = x - *o;
                    let dist = v.length_squared();
                    if dist <= e.rad2 {
                        r += v * val(dist);
                    }
                }
                Element::Ellipsoid(o, t) => {
                    let v = t.inverse_point(x) - *o;
                    let dist = v.length_squared();
                    if dist <= e.rad2 {
                        r += t.normal(v) * val(dist);
                    }
                }
                Element::BaseHemisphere(t) => {
                    let q = t.inverse_point(x);
                    let dist = q.length_squared();
                    if q.z <= 0.0 && dist <= e.rad2 {
                        r += t.normal(q) * val(dist);
                    }
                }
                Element::ApexHemisphere(t, len) => {
                    let mut q = t.inverse_point(x);
                    q.z -= len;
                    let dist = q.length_squared();
                    if q.z >= 0.0 && dist <= e.rad2 {
                        r += t.normal(q) * val(dist);
                    }
                }
                Element::Cylinder(t, len) => {
                    let q = t.inverse_point(x);
                    let dist = q.x * q.x + q.y * q.y;
                    if (0.0..=*len).contains(&q.z) && dist <= e.rad2 {
                        r += t.normal(DVec3::new(q.x, q.y, 0.0)) * val(dist);
                    }
                }
            }
        });
        let rr = r.dot(r);
        let r = if rr == 0.0 { DVec3::X } else { r * (1.0 / rr.sqrt()) };
        match transform {
            Some(t) => normalize(t.normal(r)),
            None => r,
        }
    }

    /// Local bounds: the influence spheres of the positive elements.
    pub fn local_bounds(&self) -> (DVec3, DVec3) {
        let mut lo = DVec3::splat(f64::INFINITY);
        let mut hi = DVec3::splat(f64::NEG_INFINITY);
        for e in self.entries.iter().filter(|e| e.c[2] > 0.0) {
            let (centre, r2, t) = match &e.element {
                Element::Sphere(o) => (*o, e.rad2, None),
                Element::Ellipsoid(o, t) => (*o, e.rad2, Some(t)),
                Element::BaseHemisphere(t) => (DVec3::ZERO, e.rad2, Some(t)),
                Element::ApexHemisphere(t, len) => (DVec3::new(0.0, 0.0, *len), e.rad2, Some(t)),
                Element::Cylinder(t, len) => (
                    DVec3::new(0.0, 0.0, len / 2.0),
                    e.rad2 + (len / 2.0) * (len / 2.0),
                    Some(t),
                ),
            };
            let (c, r) = match t {
                None => (centre, r2.sqrt()),
                Some(t) => {
                    let c = t.point(centre);
                    let r = r2.sqrt();
                    let (a, b) = super::transform_box(DVec3::ZERO, DVec3::splat(r), t);
                    let s = b - a;
                    let rr = s.x.max(s.y).max(s.z);
                    (c, (rr * rr + 1e-10).sqrt())
                }
            };
            lo = lo.min(c - r);
            hi = hi.max(c + r);
        }
        (lo, hi)
    }
}
