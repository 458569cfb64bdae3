//! Turns the scene IR into the structures the tracer walks: primitives with
//! their transformations, a material table, interiors by identity, and a
//! bounding tree over the top-level objects.

use crate::bvh::{Aabb, Bvh};
use crate::shapes::Primitive;
use crate::trace::media::MediaInfo;
use glam::DVec3;
use rovray_scene::{CsgOp, Interior, Object, ObjectFlags, Scene, Shape, Texture, Transform};
use std::collections::HashMap;
use std::sync::Arc;

/// What a surface is made of.
pub struct Material {
    /// Outside texture.
    pub texture: Arc<Texture>,
    /// Texture seen from inside, if any.
    pub interior_texture: Option<Arc<Texture>>,
    /// Index into [`PreparedScene::interiors`].
    pub interior: usize,
    /// Visibility flags.
    pub flags: ObjectFlags,
    /// No layer can let light through: shadows stop at once.
    pub opaque: bool,
    /// The light group whose lights illuminate the object (0: none).
    pub light_group: u32,
    /// The object's composed transformations, for the uv coordinates of
    /// spheres (None for other shapes).
    pub uv_transform: Option<Box<Transform>>,
    /// Some texture of the object is uv-mapped: hits need uv coordinates.
    pub uv_mapped: bool,
}

impl Material {
    /// Whether `light` illuminates objects of this material: global lights
    /// unless the object's light group turned them off, group lights only
    /// inside their group.
    pub fn lit_by(&self, light: &rovray_scene::LightSource) -> bool {
        if light.group == 0 {
            !self.flags.no_global_lights
        } else {
            light.group == self.light_group
        }
    }
}

/// A primitive with its placement and material.
pub struct Leaf {
    /// Geometry.
    pub prim: Primitive,
    /// Local → world, when the primitive did not absorb it.
    pub transform: Option<Box<Transform>>,
    /// Inside and outside swapped (`inverse`): flips the normal.
    pub inverse: bool,
    /// The inside test is reversed: `inverse`, except for quadrics, whose
    /// inversion already negated their coefficients (as in POV-Ray).
    pub inside_inverted: bool,
    /// Index into [`PreparedScene::materials`].
    pub material: u32,
}

/// A node of an object tree.
pub enum Node {
    /// A primitive: index into [`PreparedScene::leaves`].
    Leaf(u32),
    /// A CSG operation over children.
    Csg {
        /// The operation.
        op: CsgOp,
        /// Children.
        children: Vec<Node>,
        /// Each child's world bounds (None: unbounded), to skip children a
        /// ray misses and inside tests of points far from them.
        bounds: Vec<Option<Aabb>>,
        /// Whether each child's inside lies within its bounds, so that a
        /// point outside them is known to be outside.
        boxed: Vec<bool>,
    },
    /// An object with `clipped_by` or `bounded_by`.
    Clipped {
        /// The object itself.
        inner: Box<Node>,
        /// Hits and inside points must be inside every clip object.
        clips: Vec<Node>,
        /// Rays must hit (or start inside) every bound object.
        bounds: Vec<Node>,
    },
}

/// A unit of the acceleration structure: a top-level object, or one child
/// of a top-level union (POV-Ray splits unions into the bounding tree).
pub struct Item {
    /// Its tree.
    pub node: Node,
    /// World bounds (None: unbounded).
    pub bounds: Option<Aabb>,
    /// A box rays must cross to reach the object: what remains of a
    /// `bounded_by` POV-Ray removed as unnecessary (its box crops the
    /// object, as POV-Ray's bounding box test does).
    pub crop: Option<Box<Aabb>>,
    /// The crop only applies when POV-Ray uses its bounding hierarchy
    /// (spheres, boxes, planes and polys skip their own box test).
    crop_needs_bvh: bool,
    /// Its object's interior (rays starting inside it begin there).
    pub interior: usize,
}

/// The scene ready for tracing.
pub struct PreparedScene {
    /// Object trees, in scene order.
    pub items: Vec<Item>,
    /// Bounding tree over the bounded items.
    pub bvh: Bvh,
    /// Items without bounds, tested by every ray.
    pub unbounded: Vec<u32>,
    /// Each light's `projected_through` object.
    pub projections: Vec<Option<Node>>,
    /// Whether each interior is hollow (atmosphere computed inside).
    pub interior_hollow: Vec<bool>,
    /// Every primitive of every object.
    pub leaves: Vec<Leaf>,
    /// Materials referenced by leaves.
    pub materials: Vec<Material>,
    /// Interiors, deduplicated by identity (shared interiors stay shared).
    pub interiors: Vec<Interior>,
    /// Scene-wide pattern settings.
    pub patterns: Arc<crate::pattern::PatternContext>,
    /// Some primitive keeps state from ray to ray (isosurfaces), so the
    /// image depends on the order rays are traced in.
    pub order_dependent: bool,
    /// The media of each interior, prepared.
    pub interior_media: Vec<Vec<MediaInfo>>,
    /// The atmosphere's media, prepared.
    pub atmosphere: Vec<MediaInfo>,
}

struct Builder {
    leaves: Vec<Leaf>,
    materials: Vec<Material>,
    interiors: Vec<Interior>,
    /// Interiors by the address of their shared value (looked up once per
    /// object).
    interior_ids: rovray_scene::CheapMap<*const Interior, usize>,
    hollow: Vec<bool>,
    /// Nesting inside CSG objects while building nodes.
    csg_depth: usize,
    /// Scene-wide pattern settings, for functions primitives evaluate.
    patterns: Arc<crate::pattern::PatternContext>,
}

impl Builder {
    fn interior(&mut self, i: &Option<Arc<Interior>>) -> usize {
        let Some(i) = i else {
            self.interiors.push(Interior::default());
            return self.interiors.len() - 1;
        };
        let key = Arc::as_ptr(i);
        if let Some(&id) = self.interior_ids.get(&key) {
            return id;
        }
        self.interiors.push((**i).clone());
        let id = self.interiors.len() - 1;
        self.interior_ids.insert(key, id);
        id
    }

    /// The tree of an object and its world bounds.
    fn node(&mut self, o: &Object) -> Option<(Node, Option<Aabb>)> {
        let (inner, bounds) = self.shape_node(o)?;
        if o.clip.is_empty() && o.bound.is_empty() {
            return Some((inner, bounds));
        }
        if let (Node::Leaf(i), Some(tests)) = (&inner, self.simple_clips(&o.clip)) {
            self.leaves[*i as usize].prim.set_clips(tests);
        }
        let mut clips = Vec::new();
        let mut clip_box: Option<Aabb> = None;
        for c in &o.clip {
            let Some((node, b)) = self.node(c) else { continue };
            clips.push(node);
            if let (Some(b), false) = (b, c.flags.inverse) {
                clip_box = Some(clip_box.map_or(b, |a| (a.0.max(b.0), a.1.min(b.1))));
            }
        }
        let bound_nodes: Vec<Node> = o.bound.iter().filter_map(|c| self.node(c)).map(|(n, _)| n).collect();
        let bounds = clipped_bounds(o, bounds, clip_box);
        Some((
            Node::Clipped {
                inner: Box::new(inner),
                clips,
                bounds: bound_nodes,
            },
            bounds,
        ))
    }

    /// The clip objects as plain primitives, if they all are.
    fn simple_clips(&self, clips: &[Object]) -> Option<Vec<crate::shapes::ClipTest>> {
        clips
            .iter()
            .map(|c| {
                if !c.clip.is_empty() {
                    return None;
                }
                let (prim, transform) = Primitive::from_shape(&c.shape, c.transform.as_deref(), &self.patterns)?;
                let inverted = c.flags.inverse && !matches!(prim, Primitive::Quadric(_));
                Some(crate::shapes::ClipTest {
                    prim,
                    transform,
                    inverted,
                })
            })
            .collect()
    }

    /// The tree of an object's shape (without clips and bounds).
    fn shape_node(&mut self, o: &Object) -> Option<(Node, Option<Aabb>)> {
        if !matches!(o.shape, Shape::Light(_)) {
            self.mark_hollow(o);
        }
        match &o.shape {
            Shape::Csg(csg) => {
                self.csg_depth += 1;
                let mut children = Vec::new();
                let mut bounds = Vec::new();
                let mut sources = Vec::new();
                for c in &csg.children {
                    if let Some((n, b)) = self.node(c) {
                        children.push(n);
                        bounds.push(b);
                        sources.push(c);
                    }
                }
                self.csg_depth -= 1;
                let total = match csg.op {
                    CsgOp::Intersection => {
                        let world = intersection_bounds(&sources, &bounds);
                        let written = csg
                            .placement
                            .as_deref()
                            .and_then(|p| self.written_frame_bounds(&sources, p));
                        match (world, written) {
                            (Some(a), Some(b)) => Some((a.0.max(b.0), a.1.min(b.1))),
                            (a, b) => a.or(b),
                        }
                    }
                    op => csg_bounds(op, &bounds),
                };
                let boxed = children.iter().map(|n| self.inside_within_box(n)).collect();
                Some((
                    Node::Csg {
                        op: csg.op,
                        children,
                        bounds,
                        boxed,
                    },
                    total,
                ))
            }
            Shape::Light(_) => None,
            shape => {
                let (mut prim, transform) = Primitive::from_shape(shape, o.transform.as_deref(), &self.patterns)?;
                if self.csg_depth > 0 {
                    prim.set_in_csg();
                }
                // A clipped mesh's nearest hit may be clipped away.
                if let (Primitive::Mesh(m), false) = (&mut prim, o.clip.is_empty()) {
                    m.all_hits = true;
                }
                let texture = o.texture.clone().unwrap_or_default();
                let mesh_transparent = match shape {
                    Shape::Mesh(m) => m.textures.iter().any(|t| t.may_be_transparent()),
                    _ => false,
                };
                let opaque = !texture.may_be_transparent() && !mesh_transparent;
                let uv_mapped = texture.uses_uv_mapping()
                    || o.interior_texture.as_ref().is_some_and(|t| t.uses_uv_mapping())
                    || matches!(shape, Shape::Mesh(m) if m.textures.iter().any(|t| t.uses_uv_mapping()));
                let interior = self.interior(&o.interior);
                self.materials.push(Material {
                    texture,
                    interior_texture: o.interior_texture.clone(),
                    interior,
                    flags: o.flags,
                    opaque,
                    light_group: o.light_group,
                    uv_transform: o
                        .uv_transform
                        .clone()
                        .filter(|_| uv_mapped && matches!(prim, Primitive::Sphere { .. })),
                    uv_mapped,
                });
                let inverse = o.flags.inverse;
                let bounds = if inverse { None } else { prim.bounds(transform.as_ref()) };
                let inside_inverted = inverse && !matches!(prim, Primitive::Quadric(_));
                self.leaves.push(Leaf {
                    inside_inverted,
                    prim,
                    transform: transform.map(Box::new),
                    inverse,
                    material: self.materials.len() as u32 - 1,
                });
                Some((Node::Leaf(self.leaves.len() as u32 - 1), bounds))
            }
        }
    }

    /// Adds the items of a top-level object: a union's children become
    /// items of their own, recursively.
    fn items(&mut self, o: &Object, items: &mut Vec<Item>) {
        if let Shape::Csg(csg) = &o.shape {
            // Unions are split into their children unless clipped or bounded.
            if csg.op == CsgOp::Union && o.clip.is_empty() && o.bound.is_empty() {
                self.mark_hollow(o);
                for c in &csg.children {
                    self.items(c, items);
                }
                return;
            }
        }
        let interior = self.interior(&o.interior);
        if bound_removable(o) {
            // POV-Ray's Remove_Bounds: the bound goes, its box stays.
            let crop = self.bound_box(&o.bound);
            let mut plain = o.clone();
            plain.bound.clear();
            if let Some((node, bounds)) = self.node(&plain) {
                let crop = match (crop, bounds) {
                    (Some(c), Some(b)) if volume(c) < volume(b) => Some(single_precision(c)),
                    (Some(c), None) => Some(single_precision(c)),
                    _ => None,
                };
                items.push(Item {
                    node,
                    bounds,
                    crop: crop.map(Box::new),
                    crop_needs_bvh: skips_own_box_test(o),
                    interior,
                });
            }
            return;
        }
        if let Some((node, bounds)) = self.node(o) {
            items.push(Item {
                node,
                bounds,
                crop: None,
                crop_needs_bvh: false,
                interior,
            });
        }
    }

    /// The box of an intersection computed where it was written, then
    /// carried through the transformations applied to it since (`placement`),
    /// as POV-Ray bounds intersections: a plane perpendicular to an axis in
    /// that frame cuts the box even after a rotation tilts it. None when no
    /// such plane helps or a child's box cannot be computed here.
    fn written_frame_bounds(&self, children: &[&Object], placement: &Transform) -> Option<Aabb> {
        let back = placement.inverted();
        let mut local = Vec::with_capacity(children.len());
        for c in children {
            if !c.clip.is_empty() || !c.bound.is_empty() {
                return None;
            }
            let mut l = (*c).clone();
            l.transform_geometry(&back);
            local.push(l);
        }
        let cuts = local
            .iter()
            .any(|c| matches!(c.shape, Shape::Plane { normal, .. } if plane_half_space(normal, 0.0).is_some()));
        if !cuts {
            return None;
        }
        let boxes = local.iter().map(|c| self.plain_bounds(c)).collect::<Option<Vec<_>>>()?;
        let refs: Vec<&Object> = local.iter().collect();
        let (lo, hi) = intersection_bounds(&refs, &boxes)?;
        // POV-Ray does not use a degenerate box.
        if lo.cmpgt(hi).any() || (hi - lo).max_element() > crate::shapes::CRITICAL_LENGTH {
            return None;
        }
        Some(crate::shapes::transform_box(lo, hi, placement))
    }

    /// An object's world box without building its tree: None when it has
    /// clips or bounds (or is a light), Some(None) when it is unbounded.
    fn plain_bounds(&self, o: &Object) -> Option<Option<Aabb>> {
        if !o.clip.is_empty() || !o.bound.is_empty() {
            return None;
        }
        match &o.shape {
            Shape::Csg(csg) => {
                let kids: Vec<&Object> = csg
                    .children
                    .iter()
                    .filter(|c| !matches!(c.shape, Shape::Light(_)))
                    .collect();
                let boxes = kids.iter().map(|c| self.plain_bounds(c)).collect::<Option<Vec<_>>>()?;
                Some(match csg.op {
                    CsgOp::Intersection => intersection_bounds(&kids, &boxes),
                    op => csg_bounds(op, &boxes),
                })
            }
            Shape::Light(_) => None,
            shape => {
                let (prim, transform) = Primitive::from_shape(shape, o.transform.as_deref(), &self.patterns)?;
                Some(if o.flags.inverse {
                    None
                } else {
                    prim.bounds(transform.as_ref())
                })
            }
        }
    }

    /// Whether the inside of `node` lies within its box: not for discs
    /// (a half-space) and height fields (inside reaches below the field).
    fn inside_within_box(&self, node: &Node) -> bool {
        match node {
            Node::Leaf(i) => !matches!(
                self.leaves[*i as usize].prim,
                Primitive::Disc(_) | Primitive::HeightField(_)
            ),
            Node::Csg { children, .. } => children.iter().all(|c| self.inside_within_box(c)),
            Node::Clipped { inner, clips, .. } => {
                self.inside_within_box(inner) && clips.iter().all(|c| self.inside_within_box(c))
            }
        }
    }

    /// The intersection of the boxes of the non-inverted objects (None if
    /// none of them is bounded).
    fn bound_box(&mut self, objects: &[Object]) -> Option<Aabb> {
        let mut acc: Option<Aabb> = None;
        for o in objects {
            if let Some((_, Some(b))) = self.node(o) {
                acc = Some(match acc {
                    None => b,
                    Some(a) => (a.0.max(b.0), a.1.min(b.1)),
                });
            }
        }
        acc
    }

    /// Sets the hollow flag of an object's interior (parents first, then
    /// children: with a shared interior the last child decides, as in POV-Ray).
    fn mark_hollow(&mut self, o: &Object) {
        let id = self.interior(&o.interior);
        self.hollow.resize(self.interiors.len(), false);
        self.hollow[id] = o.flags.hollow.unwrap_or(false);
    }
}

/// Objects POV-Ray's bounding hierarchy needs before it is built.
const BOUNDING_THRESHOLD: usize = 3;

/// Whether POV-Ray's Remove_Bounds drops this top-level object's
/// `bounded_by`: not for CSG, polynomials and quadrics (which keep theirs).
fn bound_removable(o: &Object) -> bool {
    !o.bound.is_empty() && !matches!(o.shape, Shape::Csg(_) | Shape::Poly { .. } | Shape::Quadric { .. })
}

/// Shapes whose own intersection skips the bounding box test.
fn skips_own_box_test(o: &Object) -> bool {
    matches!(
        o.shape,
        Shape::Sphere { .. } | Shape::Box { .. } | Shape::Plane { .. } | Shape::Poly { .. }
    )
}

/// A box as POV-Ray stores it: corner and size in single precision.
fn single_precision(b: Aabb) -> Aabb {
    let lo = b.0.as_vec3().as_dvec3();
    let size = (b.1 - b.0).as_vec3().as_dvec3();
    (lo, lo + size)
}

/// The box POV-Ray gives a clipped object: the clip objects' common box
/// replaces the object's own when it is smaller (by volume; the two are
/// not intersected), and a quadric is first narrowed to the clip box.
fn clipped_bounds(o: &Object, own: Option<Aabb>, clip: Option<Aabb>) -> Option<Aabb> {
    let Some(clip) = clip else { return own };
    let own = match &o.shape {
        Shape::Quadric { coeffs } => crate::shapes::quadric_clip_bounds(coeffs, clip).or(own),
        _ => own,
    };
    match own {
        Some(b) if volume(b) <= volume(clip) => Some(b),
        _ => Some(clip),
    }
}

/// Volume of a box (negative when it is empty).
fn volume(b: Aabb) -> f64 {
    let d = b.1 - b.0;
    d.x * d.y * d.z
}

/// Bounds of a union or merge from its children's (None when unbounded).
fn csg_bounds(op: CsgOp, children: &[Option<Aabb>]) -> Option<Aabb> {
    debug_assert!(op != CsgOp::Intersection);
    children.iter().try_fold(None, |acc: Option<Aabb>, b| {
        let b = (*b)?;
        Some(Some(match acc {
            None => b,
            Some(a) => (a.0.min(b.0), a.1.max(b.1)),
        }))
    })?
}

/// Half of POV-Ray's `BOUND_HUGE`: the extent of a box side with no limit.
const UNLIMITED: f64 = 1e10;

/// The half-space box of a plane perpendicular to an axis (POV-Ray's
/// `Compute_Plane_Min_Max`): such a plane limits its intersection's box on
/// one side. A tilted plane limits nothing.
///
/// The limit lies a little beyond the plane. POV-Ray's box has a face in
/// the plane, rounded to single precision along its chain of transformed
/// boxes; rays that graze that face would be decided by rounding this box
/// cannot reproduce, so here the box only culls and the surfaces decide.
fn plane_half_space(normal: DVec3, distance: f64) -> Option<Aabb> {
    const EPSILON: f64 = 1e-10;
    const MARGIN: f64 = 1e-6;
    let axis = (0..3).find(|&a| (0..3).all(|o| o == a || normal[o].abs() < EPSILON))?;
    let mut lo = DVec3::splat(-UNLIMITED);
    let mut hi = DVec3::splat(UNLIMITED);
    // Inside is normal·p < distance.
    let limit = distance / normal[axis];
    let margin = (limit.abs() + 1.0) * MARGIN;
    if normal[axis] > 0.0 {
        hi[axis] = limit + margin;
    } else {
        lo[axis] = limit - margin;
    }
    Some((lo, hi))
}

/// Bounds of an intersection as POV-Ray computes them: the common box of
/// the children, leaving out height fields (their inside reaches below
/// their box), cut by axis-aligned planes, and narrowing quadrics to the
/// box of the others, last.
fn intersection_bounds(children: &[&Object], boxes: &[Option<Aabb>]) -> Option<Aabb> {
    let meet = |acc: Option<Aabb>, b: Aabb| Some(acc.map_or(b, |a: Aabb| (a.0.max(b.0), a.1.min(b.1))));
    let mut acc: Option<Aabb> = None;
    let mut half_spaces: Option<Aabb> = None;
    for (c, b) in children.iter().zip(boxes) {
        match (&c.shape, b) {
            // POV-Ray inverts a plane by turning it around, so an inverted
            // plane limits the box too.
            (Shape::Plane { normal, distance }, _) => {
                let side = if c.flags.inverse { -1.0 } else { 1.0 };
                if let Some(h) = plane_half_space(*normal * side, *distance * side) {
                    half_spaces = meet(half_spaces, h);
                }
            }
            (Shape::HeightField(_) | Shape::Quadric { .. }, _) => {}
            (_, Some(b)) => acc = meet(acc, *b),
            _ => {}
        }
    }
    // Planes alone leave the intersection unbounded.
    if let (Some(a), Some(h)) = (acc, half_spaces) {
        acc = meet(Some(a), h);
    }
    for c in children {
        if let (Shape::Quadric { coeffs }, false) = (&c.shape, c.flags.inverse) {
            let around = acc
                .or(half_spaces)
                .unwrap_or((DVec3::splat(-UNLIMITED), DVec3::splat(UNLIMITED)));
            if let Some(q) = crate::shapes::quadric_clip_bounds(coeffs, around) {
                acc = meet(acc, q);
            }
        }
    }
    acc
}

impl PreparedScene {
    /// Prepares the objects of `scene`.
    pub fn new(scene: &Scene) -> Self {
        let mut b = Builder {
            leaves: Vec::new(),
            materials: Vec::new(),
            interiors: Vec::new(),
            interior_ids: HashMap::default(),
            hollow: Vec::new(),
            csg_depth: 0,
            patterns: Arc::new(crate::pattern::PatternContext::new(
                scene.settings.noise_generator,
                scene.settings.number_of_waves,
            )),
        };
        let mut items = Vec::new();
        for o in scene.objects.iter().filter(|o| !matches!(o.shape, Shape::Light(_))) {
            b.items(o, &mut items);
        }
        // POV-Ray builds its bounding hierarchy from 3 objects on (light
        // sources count); without it some shapes skip their box test.
        if items.len() + scene.lights.len() < BOUNDING_THRESHOLD {
            for it in &mut items {
                if it.crop_needs_bvh {
                    it.crop = None;
                }
            }
        }
        let projections = scene
            .lights
            .iter()
            .map(|l| l.projected_through.as_ref().and_then(|o| b.node(o)).map(|(n, _)| n))
            .collect();
        let bounded: Vec<u32> = (0..items.len() as u32)
            .filter(|&i| items[i as usize].bounds.is_some())
            .collect();
        let unbounded = (0..items.len() as u32)
            .filter(|&i| items[i as usize].bounds.is_none())
            .collect();
        let boxes: Vec<Aabb> = bounded.iter().map(|&i| items[i as usize].bounds.unwrap()).collect();
        let mut bvh = Bvh::build(&boxes);
        bvh.renumber(&bounded);
        let order_dependent = b.leaves.iter().any(|l| matches!(l.prim, Primitive::Isosurface(_)));
        PreparedScene {
            order_dependent,
            items,
            bvh,
            unbounded,
            projections,
            interior_hollow: {
                let mut h = b.hollow;
                h.resize(b.interiors.len(), false);
                h
            },
            leaves: b.leaves,
            materials: b.materials,
            interior_media: b
                .interiors
                .iter()
                .map(|i| i.media.iter().map(MediaInfo::new).collect())
                .collect(),
            atmosphere: scene.atmosphere.iter().map(MediaInfo::new).collect(),
            interiors: b.interiors,
            patterns: b.patterns,
        }
    }
}
