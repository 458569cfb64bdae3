//! Turns the scene IR into the structures the tracer walks: primitives with
//! their transformations, a material table, interiors by identity, and the
//! bounds of top-level objects.

use crate::shapes::Primitive;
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
}

/// A primitive with its placement and material.
pub struct Leaf {
    /// Geometry.
    pub prim: Primitive,
    /// Local → world, when the primitive did not absorb it.
    pub transform: Option<Box<Transform>>,
    /// Inside and outside swapped.
    pub inverse: bool,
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
    },
}

/// A top-level object.
pub struct Root {
    /// Its tree.
    pub node: Node,
    /// World bounds (None: unbounded).
    pub bounds: Option<(DVec3, DVec3)>,
    /// Interior of the whole object (for rays starting inside it).
    pub interior: usize,
}

/// The scene ready for tracing.
pub struct PreparedScene {
    /// Top-level objects.
    pub roots: Vec<Root>,
    /// Every primitive of every object.
    pub leaves: Vec<Leaf>,
    /// Materials referenced by leaves.
    pub materials: Vec<Material>,
    /// Interiors, deduplicated by identity (shared interiors stay shared).
    pub interiors: Vec<Interior>,
    /// Scene-wide pattern settings.
    pub patterns: crate::pattern::PatternContext,
}

struct Builder {
    leaves: Vec<Leaf>,
    materials: Vec<Material>,
    interiors: Vec<Interior>,
    interior_ids: HashMap<*const Interior, usize>,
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

    fn node(&mut self, o: &Object) -> Option<Node> {
        match &o.shape {
            Shape::Csg(csg) => Some(Node::Csg {
                op: csg.op,
                children: csg.children.iter().filter_map(|c| self.node(c)).collect(),
            }),
            Shape::Light(_) => None,
            shape => {
                let (prim, transform) = Primitive::from_shape(shape, o.transform.as_ref())?;
                let texture = o.texture.clone().unwrap_or_default();
                let opaque = !texture.may_be_transparent();
                let interior = self.interior(&o.interior);
                self.materials.push(Material {
                    texture,
                    interior_texture: o.interior_texture.clone(),
                    interior,
                    flags: o.flags,
                    opaque,
                });
                self.leaves.push(Leaf {
                    prim,
                    transform: transform.map(Box::new),
                    inverse: o.flags.inverse,
                    material: self.materials.len() as u32 - 1,
                });
                Some(Node::Leaf(self.leaves.len() as u32 - 1))
            }
        }
    }
}

/// World bounds of a node (None when some part is unbounded and matters).
pub fn node_bounds(leaves: &[Leaf], n: &Node) -> Option<(DVec3, DVec3)> {
    match n {
        Node::Leaf(i) => {
            let l = &leaves[*i as usize];
            if l.inverse {
                return None;
            }
            l.prim.bounds(l.transform.as_deref())
        }
        Node::Csg { op, children } => {
            let mut acc: Option<(DVec3, DVec3)> = None;
            match op {
                CsgOp::Union | CsgOp::Merge => {
                    for c in children {
                        let b = node_bounds(leaves, c)?;
                        acc = Some(match acc {
                            None => b,
                            Some(a) => (a.0.min(b.0), a.1.max(b.1)),
                        });
                    }
                }
                CsgOp::Intersection => {
                    for c in children {
                        if let Some(b) = node_bounds(leaves, c) {
                            acc = Some(match acc {
                                None => b,
                                Some(a) => (a.0.max(b.0), a.1.min(b.1)),
                            });
                        }
                    }
                }
            }
            acc
        }
    }
}

impl PreparedScene {
    /// Prepares the objects of `scene`.
    pub fn new(scene: &Scene) -> Self {
        let mut b = Builder {
            leaves: Vec::new(),
            materials: Vec::new(),
            interiors: Vec::new(),
            interior_ids: HashMap::new(),
        };
        let mut roots = Vec::new();
        for o in &scene.objects {
            if let Some(node) = b.node(o) {
                let interior = b.interior(&o.interior);
                let bounds = node_bounds(&b.leaves, &node);
                roots.push(Root { node, bounds, interior });
            }
        }
        let s = &scene.settings;
        PreparedScene {
            roots,
            leaves: b.leaves,
            materials: b.materials,
            interiors: b.interiors,
            patterns: crate::pattern::PatternContext::new(s.noise_generator, s.number_of_waves),
        }
    }
}
