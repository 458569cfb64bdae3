//! Ray–primitive intersection, normals, inside tests and bounds for the
//! analytic primitives, with POV-Ray's tolerances. Hits record a distance and
//! a small kind tag (box side, cone cap …); normals are computed only for
//! the hit that is shaded.

mod basic;
mod bcyl;
mod bicubic;
mod blob;
mod cone;
mod disc;
mod glyph;
mod heightfield;
mod isosurface;
mod julia;
mod lathe;
mod ovus;
mod parametric;
mod poly;
mod prism;
mod quadric;
mod sor;
mod sphere_sweep;
mod spline;
mod superellipsoid;
mod torus;
mod triangle;

use crate::pattern::PatternContext;
use crate::ray::Ray;
use glam::DVec3;
use rovray_scene::{Shape, Transform};
use std::sync::Arc;

pub use basic::transform_box;
pub use isosurface::{end_block, set_shadow_rays, start_block, BlockCache, ClipTest, IsoCache};
pub use quadric::CRITICAL_LENGTH;

/// Intersections closer than this are ignored (POV-Ray's `DEPTH_TOLERANCE`).
pub const DEPTH_TOLERANCE: f64 = 1e-6;
/// Intersections farther than this are ignored.
pub const MAX_DISTANCE: f64 = 1e7;
/// Generic "nearly zero".
pub const EPSILON: f64 = 1e-10;

/// One intersection of a ray with a primitive.
#[derive(Clone, Copy, Debug)]
pub struct PrimHit {
    /// Distance along the world ray.
    pub t: f64,
    /// Which part was hit (box side, cone cap, mesh triangle …), for the normal.
    pub kind: u32,
    /// Where on that part (the spline parameter of lathes and prisms).
    pub param: f64,
}

/// A primitive's geometry in its own space.
#[derive(Clone, Debug)]
pub enum Primitive {
    /// Sphere.
    Sphere {
        /// Centre.
        centre: DVec3,
        /// Radius.
        radius: f64,
    },
    /// Axis-aligned box.
    Box {
        /// Smallest corner.
        min: DVec3,
        /// Largest corner.
        max: DVec3,
    },
    /// Plane `normal·p = distance` (normal unit).
    Plane {
        /// Unit normal.
        normal: DVec3,
        /// Distance along the normal.
        distance: f64,
    },
    /// Cylinder or cone in its canonical space.
    Cone(cone::Cone),
    /// Disc in its canonical space.
    Disc(disc::Disc),
    /// Torus in the xz plane.
    Torus(torus::Torus),
    /// Egg of two spheres and a spindle-torus connection.
    Ovus(ovus::Ovus),
    /// A sphere swept along a spline.
    SphereSweep(Box<sphere_sweep::SphereSweep>),
    /// A surface of three functions of (u, v).
    Parametric(Box<parametric::ParametricShape>),
    /// Quadric in world space.
    Quadric(Box<quadric::Quadric>),
    /// Polynomial surface.
    Poly(Box<poly::Poly>),
    /// Flat or smooth triangle in world space.
    Triangle(Box<triangle::Triangle>),
    /// Triangle mesh.
    Mesh(triangle::Mesh),
    /// Polygon in its plane.
    Polygon(triangle::Polygon),
    /// Superellipsoid.
    Superellipsoid(superellipsoid::Superellipsoid),
    /// Lathe.
    Lathe(Box<lathe::Lathe>),
    /// Surface of revolution.
    Sor(Box<sor::Sor>),
    /// Prism.
    Prism(Box<prism::Prism>),
    /// Blob.
    Blob(blob::Blob),
    /// One extruded glyph of a `text` object.
    Glyph(Box<glyph::GlyphShape>),
    /// Isosurface.
    Isosurface(Box<isosurface::IsoShape>),
    /// Height field.
    HeightField(Box<heightfield::HeightFieldShape>),
    /// Bicubic patch in world space.
    Bicubic(Box<bicubic::Bicubic>),
    /// Julia fractal.
    Julia(Box<julia::Julia>),
}

impl Primitive {
    /// The primitive for an IR shape and its transformation: the canonical
    /// transformation some shapes need (cylinder, cone, disc) is composed
    /// in front of the object's; `patterns` serves functions evaluated
    /// while tracing. Returns None for non-geometric shapes.
    pub fn from_shape(
        shape: &Shape,
        transform: Option<&Transform>,
        patterns: &Arc<PatternContext>,
    ) -> Option<(Primitive, Option<Transform>)> {
        let user = transform.copied();
        let with = |canonical: Transform| {
            Some(match &user {
                Some(u) => canonical.then(u),
                None => canonical,
            })
        };
        Some(match shape {
            Shape::Sphere { centre, radius } => (
                Primitive::Sphere {
                    centre: *centre,
                    radius: *radius,
                },
                user,
            ),
            Shape::Box { min, max } => (Primitive::Box { min: *min, max: *max }, user),
            Shape::Plane { normal, distance } => (
                Primitive::Plane {
                    normal: *normal,
                    distance: *distance,
                },
                user,
            ),
            Shape::Cylinder {
                apex,
                base,
                radius,
                open,
            } => {
                let (c, canonical) = cone::Cone::cylinder(*apex, *base, *radius, !open);
                (Primitive::Cone(c), with(canonical))
            }
            Shape::Cone {
                apex,
                apex_radius,
                base,
                base_radius,
                open,
            } => {
                let (c, canonical) = cone::Cone::tapered(*apex, *apex_radius, *base, *base_radius, !open);
                (Primitive::Cone(c), with(canonical))
            }
            Shape::Disc {
                centre,
                normal,
                radius,
                hole,
            } => {
                let (d, canonical) = disc::Disc::new(*centre, *normal, *radius, *hole, user.as_ref());
                (Primitive::Disc(d), with(canonical))
            }
            Shape::Torus { major, minor, sturm } => (
                Primitive::Torus(torus::Torus {
                    major: *major,
                    minor: *minor,
                    sturm: *sturm,
                }),
                user,
            ),
            Shape::Parametric(par) => (
                Primitive::Parametric(Box::new(parametric::ParametricShape::new(par, patterns.clone()))),
                user,
            ),
            Shape::SphereSweep {
                spline,
                spheres,
                tolerance,
            } => (
                Primitive::SphereSweep(Box::new(sphere_sweep::SphereSweep::new(*spline, spheres, *tolerance))),
                user,
            ),
            Shape::Ovus { bottom, top, sturm } => (Primitive::Ovus(ovus::Ovus::new(*bottom, *top, *sturm)), user),
            Shape::Quadric { coeffs } => (Primitive::Quadric(Box::new(quadric::Quadric { c: *coeffs })), None),
            Shape::Poly { order, coeffs, sturm } => (
                Primitive::Poly(Box::new(poly::Poly::new(*order as usize, coeffs.clone(), *sturm))),
                user,
            ),
            Shape::Triangle { points } => (
                Primitive::Triangle(Box::new(triangle::Triangle::new(*points, None))),
                None,
            ),
            Shape::SmoothTriangle { points, normals } => (
                Primitive::Triangle(Box::new(triangle::Triangle::new(*points, Some(*normals)))),
                None,
            ),
            Shape::Mesh(data) => (Primitive::Mesh(triangle::Mesh::new(data.clone())), user),
            Shape::Polygon { points } => (Primitive::Polygon(triangle::Polygon::new(points.clone())), user),
            Shape::Superellipsoid { e, n } => (
                Primitive::Superellipsoid(superellipsoid::Superellipsoid::new(*e, *n)),
                user,
            ),
            Shape::Lathe { spline, points, sturm } => (
                Primitive::Lathe(Box::new(lathe::Lathe::new(*spline, points, *sturm))),
                user,
            ),
            Shape::Sor { points, open, sturm } => {
                (Primitive::Sor(Box::new(sor::Sor::new(points, *open, *sturm))), user)
            }
            Shape::Prism {
                spline,
                conic,
                h1,
                h2,
                points,
                open,
                sturm,
            } => (
                Primitive::Prism(Box::new(prism::Prism::new(
                    *spline, *conic, *h1, *h2, points, *open, *sturm,
                ))),
                user,
            ),
            Shape::Blob {
                threshold,
                components,
                sturm,
            } => (Primitive::Blob(blob::Blob::new(components, *threshold, *sturm)), user),
            Shape::Glyph { glyph } => (Primitive::Glyph(Box::new(glyph::GlyphShape::new(glyph))), user),
            Shape::Isosurface(iso) => (
                Primitive::Isosurface(Box::new(isosurface::IsoShape::new(iso, patterns.clone()))),
                user,
            ),
            Shape::HeightField(hf) => (
                Primitive::HeightField(Box::new(heightfield::HeightFieldShape::new(hf))),
                with(heightfield::HeightFieldShape::canonical(hf)),
            ),
            Shape::JuliaFractal(f) => (Primitive::Julia(Box::new(julia::Julia::new(f))), user),
            Shape::BicubicPatch(patch) => (Primitive::Bicubic(Box::new(bicubic::Bicubic::new(patch))), None),
            Shape::Csg(_) | Shape::Light(_) => return None,
        })
    }

    /// Pushes every intersection with `ray` (world space) onto `out`.
    pub fn intersect(&self, ray: &Ray, transform: Option<&Transform>, out: &mut Vec<PrimHit>) {
        match self {
            Primitive::Sphere { centre, radius } => basic::sphere_hits(ray, transform, *centre, *radius, out),
            Primitive::Box { min, max } => basic::box_hits(ray, transform, *min, *max, out),
            Primitive::Plane { normal, distance } => basic::plane_hits(ray, transform, *normal, *distance, out),
            Primitive::Cone(c) => c.intersect(ray, transform, out),
            Primitive::Disc(d) => d.intersect(ray, transform, out),
            Primitive::Torus(t) => t.intersect(ray, transform, out),
            Primitive::Ovus(o) => o.intersect(ray, transform, out),
            Primitive::SphereSweep(s) => s.intersect(ray, transform, out),
            Primitive::Parametric(s) => s.intersect(ray, transform, out),
            Primitive::Quadric(q) => q.intersect(ray, out),
            Primitive::Poly(p) => p.intersect(ray, transform, out),
            Primitive::Triangle(t) => t.intersect(ray, out),
            Primitive::Mesh(m) => m.intersect(ray, transform, out),
            Primitive::Polygon(p) => p.intersect(ray, transform, out),
            Primitive::Superellipsoid(s) => s.intersect(ray, transform, s.in_csg, out),
            Primitive::Lathe(l) => l.intersect(ray, transform, out),
            Primitive::Sor(s) => s.intersect(ray, transform, out),
            Primitive::Prism(p) => p.intersect(ray, transform, out),
            Primitive::Blob(b) => b.intersect(ray, transform, out),
            Primitive::Glyph(g) => g.intersect(ray, transform, out),
            Primitive::Isosurface(i) => i.intersect(ray, transform, out),
            Primitive::HeightField(h) => h.intersect(ray, transform, out),
            Primitive::Bicubic(b) => b.intersect(ray, out),
            Primitive::Julia(j) => j.intersect(ray, transform, out),
        }
    }

    /// Outward unit normal at world point `p` of a hit of `kind`.
    pub fn normal(&self, p: DVec3, kind: u32, param: f64, transform: Option<&Transform>) -> DVec3 {
        match self {
            Primitive::Sphere { centre, radius } => basic::sphere_normal(p, *centre, *radius, transform),
            Primitive::Box { .. } => world_normal(basic::box_side_normal(kind), transform),
            Primitive::Plane { normal, .. } => world_normal(*normal, transform),
            Primitive::Cone(c) => c.normal(p, kind, transform),
            Primitive::Disc(d) => d.normal,
            Primitive::Torus(t) => t.normal(p, transform),
            Primitive::Ovus(o) => o.normal(p, kind, transform),
            Primitive::SphereSweep(s) => s.normal(p, kind, param, transform),
            Primitive::Parametric(s) => s.normal(kind, param, transform),
            Primitive::Quadric(q) => q.normal(p),
            Primitive::Poly(pl) => pl.normal(p, transform),
            Primitive::Triangle(t) => t.normal(p),
            Primitive::Mesh(m) => m.normal(p, kind, transform),
            Primitive::Polygon(_) => world_normal(DVec3::Z, transform),
            Primitive::Superellipsoid(s) => s.normal(p, transform),
            Primitive::Lathe(l) => l.normal(p, kind, param, transform),
            Primitive::Sor(s) => s.normal(p, kind, transform),
            Primitive::Prism(pr) => pr.normal(p, kind, param, transform),
            Primitive::Blob(b) => b.normal(p, transform),
            Primitive::Glyph(g) => g.normal(kind, param, transform),
            Primitive::Isosurface(i) => i.normal(p, kind, transform),
            Primitive::HeightField(h) => h.normal(p, kind, transform),
            Primitive::Bicubic(b) => b.normal(p, kind),
            Primitive::Julia(j) => j.normal(p, transform),
        }
    }

    /// The uv coordinates `uv_mapping` reads at world hit `p` on part
    /// `kind` at parameter `param` (as for the normal), computed as
    /// POV-Ray 3.7 computes them for this shape; shapes without their own
    /// (planes, cylinders, triangles …) use the hit's world x and y, as
    /// POV-Ray's default does. `uv_transform` is the object's composed
    /// transformation, which sphere coordinates are taken under.
    pub fn uv(
        &self,
        p: DVec3,
        (kind, param): (u32, f64),
        transform: Option<&Transform>,
        uv_transform: Option<&Transform>,
    ) -> [f64; 2] {
        match self {
            Primitive::Sphere { centre, .. } => basic::sphere_uv(p, *centre, transform, uv_transform),
            Primitive::Box { min, max } => basic::box_uv(p, *min, *max, kind, transform),
            Primitive::Torus(t) => t.uv(p, transform),
            Primitive::Ovus(o) => o.uv(p, transform),
            Primitive::Lathe(l) => l.uv(p, kind, param, transform),
            Primitive::Sor(s) => s.uv(p, kind, transform),
            Primitive::Bicubic(b) => b.uv(p, kind),
            Primitive::Parametric(_) => parametric::ParametricShape::uv(kind, param),
            Primitive::Mesh(m) => m.uv(kind, p, transform),
            _ => [p.x, p.y],
        }
    }

    /// Whether a world point is inside (before `inverse`).
    pub fn inside(&self, p: DVec3, transform: Option<&Transform>) -> bool {
        match self {
            Primitive::Quadric(q) => return q.inside(p),
            Primitive::Mesh(m) => return m.inside(p, transform),
            Primitive::Triangle(_) | Primitive::Polygon(_) | Primitive::Bicubic(_) | Primitive::Parametric(_) => {
                return false
            }
            _ => {}
        }
        let p = match transform {
            Some(t) => t.inverse_point(p),
            None => p,
        };
        match self {
            Primitive::Sphere { centre, radius } => (p - *centre).length_squared() < radius * radius,
            Primitive::Box { min, max } => p.cmpge(*min).all() && p.cmple(*max).all(),
            Primitive::Plane { normal, distance } => normal.dot(p) - distance < EPSILON,
            Primitive::Cone(c) => c.inside_local(p),
            Primitive::Disc(_) => p.z < 0.0,
            Primitive::Torus(t) => t.inside_local(p),
            Primitive::Ovus(o) => o.inside_local(p),
            Primitive::SphereSweep(s) => s.inside_local(p),
            Primitive::Poly(pl) => pl.inside_local(p),
            Primitive::Superellipsoid(s) => s.inside_local(p),
            Primitive::Lathe(l) => l.inside_local(p),
            Primitive::Sor(s) => s.inside_local(p),
            Primitive::Prism(pr) => pr.inside_local(p),
            Primitive::Blob(b) => b.inside_local(p),
            Primitive::Glyph(g) => g.inside_local(p),
            Primitive::Isosurface(i) => i.inside_local(p),
            Primitive::HeightField(h) => h.inside_local(p),
            Primitive::Julia(j) => j.inside_local(p),
            Primitive::Quadric(_)
            | Primitive::Mesh(_)
            | Primitive::Triangle(_)
            | Primitive::Polygon(_)
            | Primitive::Bicubic(_)
            | Primitive::Parametric(_) => {
                unreachable!("handled above")
            }
        }
    }

    /// Hands an isosurface or height field its `clipped_by` shapes (other primitives
    /// leave clipping to the tree).
    pub fn set_clips(&mut self, clips: Vec<ClipTest>) {
        match self {
            Primitive::Isosurface(i) => i.set_clips(clips),
            Primitive::HeightField(h) => h.set_clips(clips),
            _ => {}
        }
    }

    /// Marks the primitive as a CSG child: shapes that stop at their first
    /// hit when alone must then report all of them.
    pub fn set_in_csg(&mut self) {
        match self {
            Primitive::Superellipsoid(s) => s.in_csg = true,
            Primitive::Lathe(l) => l.in_csg = true,
            Primitive::Sor(s) => s.in_csg = true,
            Primitive::Blob(b) => b.in_csg = true,
            Primitive::HeightField(h) => h.in_csg = true,
            Primitive::Julia(j) => j.in_csg = true,
            Primitive::Mesh(m) => m.all_hits = true,
            _ => {}
        }
    }

    /// World-space bounding box, if the primitive is bounded.
    pub fn bounds(&self, transform: Option<&Transform>) -> Option<(DVec3, DVec3)> {
        let (lo, hi) = match self {
            Primitive::Sphere { centre, radius } => (*centre - radius.abs(), *centre + radius.abs()),
            Primitive::Box { min, max } => (*min, *max),
            Primitive::Cone(c) => c.local_bounds(),
            Primitive::Disc(d) => d.local_bounds(),
            Primitive::Torus(t) => t.local_bounds(),
            Primitive::Ovus(o) => o.local_bounds(),
            Primitive::SphereSweep(s) => s.local_bounds(),
            Primitive::Parametric(s) => s.local_bounds(),
            Primitive::Triangle(t) => return Some(t.bounds()),
            Primitive::Bicubic(b) => return Some(b.bounds()),
            Primitive::Mesh(m) => m.local_bounds(),
            Primitive::Polygon(p) => p.local_bounds(),
            Primitive::Superellipsoid(s) => s.local_bounds(),
            Primitive::Lathe(l) => l.local_bounds(),
            Primitive::Sor(s) => s.local_bounds(),
            Primitive::Prism(p) => p.local_bounds(),
            Primitive::Blob(b) => b.local_bounds(),
            Primitive::Glyph(g) => g.local_bounds(),
            Primitive::Isosurface(i) => i.local_bounds(),
            Primitive::HeightField(h) => h.local_bounds(),
            Primitive::Julia(j) => j.local_bounds(),
            Primitive::Plane { .. } | Primitive::Quadric(_) | Primitive::Poly(_) => return None,
        };
        Some(match transform {
            None => (lo, hi),
            Some(t) => transform_box(lo, hi, t),
        })
    }
}

/// The box of a quadric with coefficients `coeffs` clipped to `clip`.
pub fn quadric_clip_bounds(coeffs: &[f64; 10], clip: (DVec3, DVec3)) -> Option<(DVec3, DVec3)> {
    quadric::Quadric { c: *coeffs }.clip_bounds(clip.0, clip.1)
}

/// A local ray: origin and unit direction in the shape's space, and the
/// length the direction had (local distances divide by it).
pub fn local_unit_ray(ray: &Ray, transform: Option<&Transform>) -> (DVec3, DVec3, f64) {
    match transform {
        Some(t) => {
            let o = t.inverse_point(ray.origin);
            let d = t.inverse_direction(ray.direction);
            let len = d.length();
            (o, d * (1.0 / len), len)
        }
        None => (ray.origin, ray.direction, 1.0),
    }
}

/// Normalises like POV-Ray 3.7.0: multiply by the reciprocal length.
pub fn normalize(v: DVec3) -> DVec3 {
    v * (1.0 / v.length())
}

/// A local normal carried to world space and normalised.
pub fn world_normal(n: DVec3, transform: Option<&Transform>) -> DVec3 {
    match transform {
        Some(t) => normalize(t.normal(n)),
        None => n,
    }
}
