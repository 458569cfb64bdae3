//! Objects: shapes, CSG trees, their transformations, textures and flags.

use crate::{Interior, LightSource, Span, Texture, Transform};
use glam::DVec3;
use std::sync::Arc;

/// A CSG operation as the renderer evaluates it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CsgOp {
    /// All surfaces of all children.
    Union,
    /// The union's outer surface only.
    Merge,
    /// Surfaces inside every other child (`difference` inverts its later children).
    Intersection,
}

/// A CSG node.
#[derive(Clone, Debug, PartialEq)]
pub struct Csg {
    /// The operation.
    pub op: CsgOp,
    /// Children in written order.
    pub children: Vec<Object>,
}

/// The geometry of an object.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    /// `sphere { centre, radius }`.
    Sphere {
        /// Centre (in local space when the object has a transform).
        centre: DVec3,
        /// Radius.
        radius: f64,
    },
    /// `box { corner1, corner2 }`, corners sorted per axis.
    Box {
        /// Smallest corner.
        min: DVec3,
        /// Largest corner.
        max: DVec3,
    },
    /// `plane { normal, distance }`: points with `normal·p = distance`.
    Plane {
        /// Unit normal.
        normal: DVec3,
        /// Distance from the origin along the normal.
        distance: f64,
    },
    /// A CSG combination.
    Csg(Csg),
    /// A light source placed inside a CSG; lifted into the scene's light list.
    Light(Box<LightSource>),
}

/// Yes/no object modifiers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct ObjectFlags {
    /// `no_shadow`: casts no shadow.
    pub no_shadow: bool,
    /// `no_image`: invisible to camera rays.
    pub no_image: bool,
    /// `no_reflection`: invisible in reflections.
    pub no_reflection: bool,
    /// `inverse`: inside and outside swapped.
    pub inverse: bool,
    /// `hollow`: atmosphere is computed inside (None: not set, inherited).
    pub hollow: Option<bool>,
    /// `double_illuminate`: lit from both sides.
    pub double_illuminate: bool,
}

/// A transformation statement, so shapes can absorb simple ones exactly as
/// POV-Ray does (a translated sphere keeps a plain centre, …).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TransformOp {
    /// `translate v`.
    Translate(DVec3),
    /// `rotate v`.
    Rotate(DVec3),
    /// `scale v`.
    Scale(DVec3),
    /// `matrix` or `transform`.
    General,
}

/// An object of the scene.
#[derive(Clone, Debug, PartialEq)]
pub struct Object {
    /// Geometry.
    pub shape: Shape,
    /// Local → world transformation for shapes that could not absorb one.
    pub transform: Option<Transform>,
    /// Outside texture (None: inherited from the parent, then the default).
    pub texture: Option<Arc<Texture>>,
    /// Texture seen from inside.
    pub interior_texture: Option<Arc<Texture>>,
    /// Interior (None: inherited, then the default).
    pub interior: Option<Arc<Interior>>,
    /// Flags.
    pub flags: ObjectFlags,
    /// Where the object was written.
    pub span: Span,
}

impl Object {
    /// An untextured, untransformed object.
    pub fn new(shape: Shape, span: Span) -> Self {
        Object {
            shape,
            transform: None,
            texture: None,
            interior_texture: None,
            interior: None,
            flags: ObjectFlags::default(),
            span,
        }
    }

    /// Applies a transformation statement to the object and to every texture
    /// already attached to it.
    pub fn apply(&mut self, op: TransformOp, t: &Transform) {
        self.apply_geometry(op, t);
        self.transform_textures(t);
    }

    fn transform_textures(&mut self, t: &Transform) {
        if let Some(tex) = &mut self.texture {
            Arc::make_mut(tex).transform(t);
        }
        if let Some(tex) = &mut self.interior_texture {
            Arc::make_mut(tex).transform(t);
        }
    }

    fn compose(&mut self, t: &Transform) {
        self.transform = Some(match &self.transform {
            Some(old) => old.then(t),
            None => *t,
        });
    }

    fn apply_geometry(&mut self, op: TransformOp, t: &Transform) {
        let has_transform = self.transform.is_some();
        match &mut self.shape {
            Shape::Sphere { centre, radius } if !has_transform => match op {
                TransformOp::Translate(v) => *centre += v,
                TransformOp::Rotate(_) => *centre = t.point(*centre),
                TransformOp::Scale(v) if v.x == v.y && v.x == v.z => {
                    *centre *= v.x;
                    *radius *= v.x.abs();
                }
                _ => self.transform = Some(*t),
            },
            Shape::Box { min, max } if !has_transform => match op {
                TransformOp::Translate(v) => {
                    *min += v;
                    *max += v;
                }
                TransformOp::Scale(v) => {
                    let a = *min * v;
                    let b = *max * v;
                    *min = a.min(b);
                    *max = a.max(b);
                }
                _ => self.transform = Some(*t),
            },
            Shape::Plane { normal, distance } => {
                let p = t.point(*normal * *distance);
                let n = t.normal(*normal).normalize();
                *normal = n;
                *distance = n.dot(p);
            }
            Shape::Csg(csg) => {
                for c in &mut csg.children {
                    c.apply(op, t);
                }
            }
            Shape::Light(light) => light.transform(t),
            _ => self.compose(t),
        }
    }

    /// Turns inside and outside around (`inverse`, or a subtracted child).
    pub fn invert(&mut self) {
        match &mut self.shape {
            Shape::Csg(csg) => {
                csg.op = match csg.op {
                    CsgOp::Union | CsgOp::Merge => CsgOp::Intersection,
                    CsgOp::Intersection => CsgOp::Merge,
                };
                for c in &mut csg.children {
                    c.invert();
                }
            }
            _ => self.flags.inverse = !self.flags.inverse,
        }
    }
}
