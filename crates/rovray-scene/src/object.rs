//! Objects: shapes, CSG trees, their transformations, textures and flags.

use crate::{Interior, LightSource, MeshData, Span, Texture, Transform};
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
    /// A `light_group`: Some(`global_lights`). Its lights illuminate only
    /// its objects, which see the scene's other lights only with
    /// `global_lights on`.
    pub light_group: Option<bool>,
    /// The transformations applied to the CSG after it was written. POV-Ray
    /// computes an intersection's box where it is written and transforms
    /// that box afterwards, so a plane perpendicular to an axis there still
    /// cuts the box after a rotation tilts it.
    pub placement: Option<Box<Transform>>,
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
    /// `cylinder { apex, base, radius }`: the first point is the apex.
    Cylinder {
        /// First point (z = 1 in the cylinder's own space).
        apex: DVec3,
        /// Second point (z = 0).
        base: DVec3,
        /// Radius.
        radius: f64,
        /// `open`: no caps.
        open: bool,
    },
    /// `cone { apex, apex_radius, base, base_radius }` as written.
    Cone {
        /// First point.
        apex: DVec3,
        /// Radius at the first point.
        apex_radius: f64,
        /// Second point.
        base: DVec3,
        /// Radius at the second point.
        base_radius: f64,
        /// `open`: no caps.
        open: bool,
    },
    /// `disc { centre, normal, radius [, hole] }`.
    Disc {
        /// Centre.
        centre: DVec3,
        /// Unit normal.
        normal: DVec3,
        /// Outer radius.
        radius: f64,
        /// Hole radius.
        hole: f64,
    },
    /// `torus { major, minor }` in the xz plane.
    Torus {
        /// Major radius.
        major: f64,
        /// Minor radius.
        minor: f64,
        /// Solve with Sturm sequences.
        sturm: bool,
    },
    /// `quadric`: `a x² + b y² + c z² + d xy + e xz + f yz + g x + h y + i z + j`,
    /// coefficients in that order, in world space (transformations are absorbed).
    Quadric {
        /// The ten coefficients.
        coeffs: [f64; 10],
    },
    /// `poly`, `cubic`, `quartic`, `polynomial`: coefficients of the
    /// monomials in POV-Ray's order (descending powers of x, then y, then z).
    Poly {
        /// Order (2..=35).
        order: u32,
        /// (order+1)(order+2)(order+3)/6 coefficients.
        coeffs: Vec<f64>,
        /// Solve with Sturm sequences.
        sturm: bool,
    },
    /// `triangle { p1, p2, p3 }` (transformations are absorbed).
    Triangle {
        /// Corners.
        points: [DVec3; 3],
    },
    /// `smooth_triangle { p1, n1, p2, n2, p3, n3 }` (transformations absorbed).
    SmoothTriangle {
        /// Corners.
        points: [DVec3; 3],
        /// Normals at the corners.
        normals: [DVec3; 3],
    },
    /// `mesh` or `mesh2` (transformations are stored).
    Mesh(Arc<MeshData>),
    /// `polygon`: closed loops in the plane z = 0 of the object's own space
    /// (its transformation holds the frame the points were written in).
    Polygon {
        /// The 2-D points of all loops, each loop closed by repeating its first point.
        points: Vec<[f64; 2]>,
    },
    /// `parametric { … }` (transformations are stored).
    Parametric(Box<crate::Parametric>),
    /// `sphere_sweep { … }`: a sphere moved along a spline through its
    /// modelling spheres (centres and radii, already transformed where
    /// POV-Ray applies translations, rotations and uniform scales to them).
    SphereSweep {
        /// How the modelling spheres are joined.
        spline: SweepSpline,
        /// Modelling spheres: centre and radius.
        spheres: Vec<(DVec3, f64)>,
        /// `tolerance`: hits nearer than this are ignored.
        tolerance: f64,
    },
    /// `ovus { bottom_radius, top_radius }` with `top < 2 · bottom`
    /// (transformations are stored).
    Ovus {
        /// Radius of the bottom sphere, centred at the origin.
        bottom: f64,
        /// Radius of the top sphere, centred at `<0, bottom, 0>`.
        top: f64,
        /// Force Sturm sequences for the connection's quartic.
        sturm: bool,
    },
    /// `superellipsoid { <e, n> }` (transformations are stored).
    Superellipsoid {
        /// East-west exponent.
        e: f64,
        /// North-south exponent.
        n: f64,
    },
    /// `lathe`: a 2-D spline `<r, h>` rotated about the y axis.
    Lathe {
        /// Spline type.
        spline: SplineKind,
        /// Control points.
        points: Vec<[f64; 2]>,
        /// Solve with Sturm sequences.
        sturm: bool,
    },
    /// `sor`: a surface of revolution through points `<r, h>`.
    Sor {
        /// Control points.
        points: Vec<[f64; 2]>,
        /// Without caps.
        open: bool,
        /// Solve with Sturm sequences.
        sturm: bool,
    },
    /// `prism`: a 2-D spline `<x, z>` swept along y between two heights.
    Prism {
        /// Spline type.
        spline: SplineKind,
        /// `conic_sweep`: the cross-section scales with the height.
        conic: bool,
        /// Lower height.
        h1: f64,
        /// Upper height.
        h2: f64,
        /// Control points (closed loops; empty when POV-Ray ignores the prism).
        points: Vec<[f64; 2]>,
        /// Without caps.
        open: bool,
        /// Solve with Sturm sequences.
        sturm: bool,
    },
    /// `blob`: a density field of spheres and cylinders.
    Blob {
        /// The surface is where the density equals this.
        threshold: f64,
        /// Components in POV-Ray's order (reverse of the written order).
        components: Vec<BlobComponent>,
        /// Solve with Sturm sequences.
        sturm: bool,
    },
    /// One glyph of a `text` object, extruded along z; the object's
    /// transformation places it along the string.
    Glyph {
        /// Outline and depth (shared by the characters that use it).
        glyph: Arc<crate::Glyph>,
    },
    /// `isosurface`: the zero set of a function.
    Isosurface(Box<crate::Isosurface>),
    /// `height_field`: a grid of heights in the unit cube.
    HeightField(Box<crate::HeightField>),
    /// `bicubic_patch`.
    BicubicPatch(Box<crate::BicubicPatch>),
    /// `julia_fractal`.
    JuliaFractal(Box<crate::JuliaFractal>),
    /// A CSG combination.
    Csg(Csg),
    /// A light source placed inside a CSG; lifted into the scene's light list.
    Light(Box<LightSource>),
}

/// One component of a blob.
#[derive(Clone, Debug, PartialEq)]
pub struct BlobComponent {
    /// Sphere or cylinder.
    pub kind: BlobKind,
    /// Radius of influence.
    pub radius: f64,
    /// Density at the centre (may be negative).
    pub strength: f64,
    /// The component's own placement (ellipsoids, cylinders).
    pub transform: Option<Transform>,
    /// The component's own texture.
    pub texture: Option<Arc<Texture>>,
}

/// Blob component shapes.
#[derive(Clone, Debug, PartialEq)]
pub enum BlobKind {
    /// A sphere around a centre (an ellipsoid when it has a transformation).
    Sphere {
        /// Centre.
        centre: DVec3,
    },
    /// A cylinder with hemispherical ends, in its own frame from z = 0 to `length`.
    Cylinder {
        /// Length of the axis.
        length: f64,
    },
}

/// How the points of a lathe or prism are joined.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SplineKind {
    /// Straight segments.
    Linear,
    /// Quadratic segments (the first point only sets a tangent).
    Quadratic,
    /// Catmull-Rom segments.
    Cubic,
    /// Bezier segments of four points each.
    Bezier,
}

/// The spline of a sphere sweep.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SweepSpline {
    /// `linear_spline`: straight segments between consecutive spheres.
    Linear,
    /// `cubic_spline`: Catmull-Rom segments (the first and last spheres
    /// only shape the ends).
    CatmullRom,
    /// `b_spline`: uniform cubic B-spline segments (approximating).
    BSpline,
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
    /// In a light group without `global_lights`: lit only by the group's
    /// lights.
    pub no_global_lights: bool,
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
    /// Local → world transformation for shapes that could not absorb one
    /// (boxed: most objects have none, and big scenes have many objects).
    pub transform: Option<Box<Transform>>,
    /// Outside texture (None: inherited from the parent, then the default).
    pub texture: Option<Arc<Texture>>,
    /// Texture seen from inside.
    pub interior_texture: Option<Arc<Texture>>,
    /// Interior (None: inherited, then the default).
    pub interior: Option<Arc<Interior>>,
    /// Flags.
    pub flags: ObjectFlags,
    /// `clipped_by`: only surface points inside every one of these count,
    /// and only points inside all of them are inside the object.
    pub clip: Vec<Object>,
    /// `bounded_by`: a ray must hit (or start inside) every one of these
    /// for the object to be tested at all.
    pub bound: Vec<Object>,
    /// Every transformation applied to the object, composed (POV-Ray's
    /// `UV_Trans`): uv coordinates of spheres are taken in this space.
    pub uv_transform: Option<Box<Transform>>,
    /// The innermost light group holding the object (0: none; set by
    /// lowering): only that group's lights illuminate it, besides the
    /// global lights.
    pub light_group: u32,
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
            clip: Vec::new(),
            bound: Vec::new(),
            uv_transform: None,
            light_group: 0,
            span,
        }
    }

    /// Applies a transformation statement to the object and to every texture
    /// already attached to it.
    pub fn apply(&mut self, op: TransformOp, t: &Transform) {
        for o in self.bound.iter_mut().chain(self.clip.iter_mut()) {
            o.apply(op, t);
        }
        self.apply_geometry(op, t);
        self.transform_textures(t);
        match &mut self.uv_transform {
            Some(u) => **u = u.then(t),
            None => self.uv_transform = Some(Box::new(*t)),
        }
    }

    fn transform_textures(&mut self, t: &Transform) {
        if let Shape::Blob { components, .. } = &mut self.shape {
            for c in components.iter_mut() {
                if let Some(tex) = &mut c.texture {
                    Arc::make_mut(tex).transform(t);
                }
            }
        }
        if let Shape::Mesh(data) = &mut self.shape {
            if !data.textures.is_empty() {
                for tex in &mut Arc::make_mut(data).textures {
                    Arc::make_mut(tex).transform(t);
                }
            }
        }
        if let Some(tex) = &mut self.texture {
            Arc::make_mut(tex).transform(t);
        }
        if let Some(tex) = &mut self.interior_texture {
            Arc::make_mut(tex).transform(t);
        }
        if let Some(i) = &mut self.interior {
            if !i.media.is_empty() {
                for m in &mut Arc::make_mut(i).media {
                    m.transform(t);
                }
            }
        }
    }

    /// Transforms the geometry only (not textures, clips or bounds), for
    /// computing boxes in another frame.
    pub fn transform_geometry(&mut self, t: &Transform) {
        self.apply_geometry(TransformOp::General, t);
    }

    fn compose(&mut self, t: &Transform) {
        self.transform = Some(Box::new(match &self.transform {
            Some(old) => old.then(t),
            None => *t,
        }));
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
                _ => self.transform = Some(Box::new(*t)),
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
                _ => self.transform = Some(Box::new(*t)),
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
                csg.placement = Some(Box::new(match &csg.placement {
                    Some(p) => p.then(t),
                    None => *t,
                }));
            }
            Shape::Light(light) => light.transform(op, t),
            Shape::Triangle { points } => {
                for p in points.iter_mut() {
                    *p = match op {
                        TransformOp::Translate(v) => *p + v,
                        TransformOp::Scale(v) => *p * v,
                        _ => t.point(*p),
                    };
                }
            }
            Shape::SmoothTriangle { points, normals } => {
                for (p, n) in points.iter_mut().zip(normals.iter_mut()) {
                    match op {
                        TransformOp::Translate(v) => *p += v,
                        TransformOp::Scale(v) => {
                            *p *= v;
                            let m = *n / v;
                            *n = m * (1.0 / m.length());
                        }
                        _ => {
                            *p = t.point(*p);
                            *n = t.normal(*n);
                        }
                    }
                }
            }
            // POV-Ray moves the modelling spheres themselves until a
            // transformation it cannot apply to them (a non-uniform scale).
            Shape::SphereSweep { spheres, .. } if !has_transform => match op {
                TransformOp::Translate(v) => spheres.iter_mut().for_each(|(c, _)| *c += v),
                TransformOp::Rotate(_) => spheres.iter_mut().for_each(|(c, _)| *c = t.point(*c)),
                TransformOp::Scale(v) if v.x == v.y && v.x == v.z => spheres.iter_mut().for_each(|(c, r)| {
                    *c *= v.x;
                    *r *= v.x;
                }),
                _ => self.compose(t),
            },
            Shape::Quadric { coeffs } => *coeffs = transform_quadric(coeffs, t),
            Shape::BicubicPatch(patch) => {
                for p in patch.points.iter_mut().flatten() {
                    *p = match op {
                        TransformOp::Translate(v) => *p + v,
                        TransformOp::Scale(v) => *p * v,
                        _ => t.point(*p),
                    };
                }
            }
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
            Shape::Quadric { coeffs } => {
                // POV-Ray negates a quadric's coefficients (flipping its
                // gradient normal too) and also toggles the flag.
                for c in coeffs.iter_mut() {
                    *c = -*c;
                }
                self.flags.inverse = !self.flags.inverse;
            }
            _ => self.flags.inverse = !self.flags.inverse,
        }
    }
}

/// A quadric's coefficients after a transformation: with the quadric as an
/// upper-triangular 4×4 matrix Q (row-vector convention), Q' = Mi·Q·Miᵀ.
fn transform_quadric(c: &[f64; 10], t: &Transform) -> [f64; 10] {
    let [a2x, a2y, a2z, axy, axz, ayz, ax, ay, az, a0] = *c;
    let q = [
        [a2x, axy, axz, ax],
        [0.0, a2y, ayz, ay],
        [0.0, 0.0, a2z, az],
        [0.0, 0.0, 0.0, a0],
    ];
    // POV-Ray's row-vector inverse matrix is the transpose of glam's.
    let mut mi = [[0.0; 4]; 4];
    for (i, row) in mi.iter_mut().enumerate() {
        let col = t.inverse.col(i);
        *row = [col.x, col.y, col.z, col.w];
    }
    let mul = |a: &[[f64; 4]; 4], b: &[[f64; 4]; 4]| {
        let mut r = [[0.0; 4]; 4];
        for i in 0..4 {
            for j in 0..4 {
                r[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j] + a[i][3] * b[3][j];
            }
        }
        r
    };
    let mut mit = [[0.0; 4]; 4];
    for i in 0..4 {
        for j in 0..4 {
            mit[i][j] = mi[j][i];
        }
    }
    let m = mul(&mul(&mi, &q), &mit);
    [
        m[0][0],
        m[1][1],
        m[2][2],
        m[0][1] + m[1][0],
        m[0][2] + m[2][0],
        m[1][2] + m[2][1],
        m[0][3] + m[3][0],
        m[1][3] + m[3][1],
        m[2][3] + m[3][2],
        m[3][3],
    ]
}
