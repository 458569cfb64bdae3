//! Property tests of the kernels: an intersection is the same seen through
//! a transformation and its inverse; CSG obeys A∪A = A, A∩A = A and
//! A−A = ∅ on rays (as volumes; and not merge(A, A) = A: a point on both
//! surfaces is inside or not by rounding, in POV-Ray too); the BVH finds what a walk
//! over every object finds; colour encodings round-trip.

use crate::intersect::{closest_hit, Scratch};
use crate::output::Curve;
use crate::prepare::PreparedScene;
use crate::ray::{Ray, RayKind};
use glam::DVec3;
use proptest::prelude::*;
use rovray_scene::{Csg, CsgOp, Object, Scene, Shape, Span, Transform, TransformOp};
use std::sync::Arc;

/// A leaf object with the texture and interior the renderer expects.
fn leaf(shape: Shape) -> Object {
    let mut o = Object::new(shape, Span::default());
    o.texture = Some(Arc::new(Default::default()));
    o.interior = Some(Arc::new(Default::default()));
    o
}

fn scene_of(objects: Vec<Object>) -> PreparedScene {
    PreparedScene::new(&Scene {
        objects,
        ..Default::default()
    })
}

/// The point where `ray` first meets the scene beyond a small distance.
fn first_point(p: &PreparedScene, ray: &Ray) -> Option<DVec3> {
    closest_hit(p, ray, RayKind::Image, 1e-6, f64::INFINITY, &mut Scratch::default()).map(|h| ray.at(h.t))
}

fn coord() -> impl Strategy<Value = f64> {
    -3.0..3.0f64
}

fn vec3() -> impl Strategy<Value = DVec3> {
    (coord(), coord(), coord()).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

fn direction() -> impl Strategy<Value = DVec3> {
    vec3()
        .prop_filter("non-zero", |d| d.length() > 0.1)
        .prop_map(|d| d.normalize())
}

/// Shapes of every analytic family, in their own space.
fn shape() -> impl Strategy<Value = Shape> {
    prop_oneof![
        (vec3(), 0.2..2.0f64).prop_map(|(centre, radius)| Shape::Sphere { centre, radius }),
        (vec3(), vec3()).prop_map(|(a, b)| Shape::Box {
            min: a.min(b) - 0.1,
            max: a.max(b) + 0.1
        }),
        (0.5..2.0f64, 0.1..0.5f64).prop_map(|(major, minor)| Shape::Torus {
            major,
            minor,
            sturm: false
        }),
        (vec3(), vec3(), 0.2..1.5f64)
            .prop_filter("distinct ends", |(a, b, _)| a.distance(*b) > 0.2)
            .prop_map(|(apex, base, radius)| Shape::Cylinder {
                apex,
                base,
                radius,
                open: false
            }),
        (vec3(), vec3(), 0.0..1.0f64, 0.2..1.5f64)
            .prop_filter("distinct ends", |(a, b, _, _)| a.distance(*b) > 0.2)
            .prop_map(|(apex, base, apex_radius, base_radius)| Shape::Cone {
                apex,
                apex_radius,
                base,
                base_radius,
                open: false
            }),
    ]
}

/// Rotation, non-uniform scale and translation.
fn transform() -> impl Strategy<Value = Transform> {
    (vec3(), (0.3..3.0f64, 0.3..3.0f64, 0.3..3.0f64), vec3()).prop_map(|(r, (sx, sy, sz), t)| {
        Transform::rotation(r * 60.0)
            .then(&Transform::scaling(DVec3::new(sx, sy, sz)))
            .then(&Transform::translation(t))
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn hits_agree_through_a_transform_and_its_inverse(
        s in shape(), t in transform(), origin in vec3(), d in direction()
    ) {
        let mut moved = leaf(s.clone());
        moved.apply(TransformOp::General, &t);
        let world = scene_of(vec![moved]);
        let local = scene_of(vec![leaf(s)]);
        let origin = origin * 4.0 - d * 10.0;
        let ray = Ray::new(origin, d);
        let back = Ray::new(t.inverse_point(origin), t.inverse_direction(d).normalize());
        let a = first_point(&world, &ray);
        let b = first_point(&local, &back).map(|p| t.point(p));
        match (a, b) {
            (Some(a), Some(b)) => prop_assert!(a.distance(b) < 1e-6 * (1.0 + a.length()), "{a} vs {b}"),
            (None, None) => {}
            (a, b) => prop_assert!(false, "transformed {a:?}, through the inverse {b:?}"),
        }
    }

    #[test]
    fn csg_of_an_object_with_itself_behaves_as_the_identities_say(
        s in shape(), origin in vec3(), d in direction()
    ) {
        let ray = Ray::new(origin * 4.0 - d * 10.0, d);
        let alone = first_point(&scene_of(vec![leaf(s.clone())]), &ray);
        let csg = |op: CsgOp, invert_second: bool| {
            let mut second = leaf(s.clone());
            if invert_second {
                second.invert();
            }
            let children = vec![leaf(s.clone()), second];
            let mut o = Object::new(Shape::Csg(Csg { op, children, light_group: None, placement: None }), Span::default());
            o.texture = Some(Arc::new(Default::default()));
            scene_of(vec![o])
        };
        // A union keeps every child's surface: its first hit is A's.
        let union = csg(CsgOp::Union, false);
        match (first_point(&union, &ray), alone) {
            (Some(a), Some(b)) => prop_assert!(a.distance(b) < 1e-12, "A ∪ A hit at {a}, A at {b}"),
            (None, None) => {}
            (a, b) => prop_assert!(false, "A ∪ A {a:?}, A {b:?}"),
        }
        // As volumes, at points along the ray, all three identities hold.
        // (Surfaces kept by inside tests, as in ∩ and −, are in or out by
        // rounding where two coincide, in POV-Ray as here.)
        let single = scene_of(vec![leaf(s.clone())]);
        let intersection = csg(CsgOp::Intersection, false);
        let difference = csg(CsgOp::Intersection, true);
        let inside = |p: &PreparedScene, x: DVec3| crate::intersect::inside(p, &p.items[0].node, x);
        for k in 0..200 {
            let x = ray.at(k as f64 * 0.1 + 0.013);
            let a = inside(&single, x);
            prop_assert_eq!(inside(&union, x), a, "A ∪ A ≠ A at {}", x);
            prop_assert_eq!(inside(&intersection, x), a, "A ∩ A ≠ A at {}", x);
            prop_assert!(!inside(&difference, x), "{} is inside A − A", x);
        }
    }

    #[test]
    fn an_intersection_yields_its_nearest_hit_inside_every_child(
        parts in proptest::collection::vec((shape(), any::<bool>()), 2..5),
        origin in vec3(), d in direction()
    ) {
        // Intersections (and differences: inverted children) test their
        // children's hits nearest first and stop early; the hit must be the
        // one every hit tested in written order gives.
        let children = parts
            .iter()
            .map(|(s, inverted)| {
                let mut o = leaf(s.clone());
                if *inverted {
                    o.invert();
                }
                o
            })
            .collect();
        let mut o = Object::new(
            Shape::Csg(Csg { op: CsgOp::Intersection, children, light_group: None, placement: None }),
            Span::default(),
        );
        o.texture = Some(Arc::new(Default::default()));
        let p = scene_of(vec![o]);
        let ray = Ray::new(origin * 4.0 - d * 10.0, d);
        let found = closest_hit(&p, &ray, RayKind::Image, 1e-6, f64::INFINITY, &mut Scratch::default());
        let mut hits = Vec::new();
        let box_ray = crate::bvh::BoxRay::new(ray.origin, ray.direction);
        crate::intersect::all_hits(&p, &p.items[0].node, &ray, &box_ray, RayKind::Image, &mut hits, &mut Vec::new());
        let mut reference: Option<crate::intersect::Hit> = None;
        for h in hits.iter().filter(|h| h.t > 1e-6) {
            if reference.is_none_or(|r| h.t < r.t) {
                reference = Some(*h);
            }
        }
        match (found, reference) {
            (Some(a), Some(b)) => prop_assert!(a.t == b.t && a.leaf == b.leaf, "{a:?} vs {b:?}"),
            (None, None) => {}
            (a, b) => prop_assert!(false, "nearest-first {a:?}, every hit {b:?}"),
        }
    }

    #[test]
    fn the_bvh_finds_the_nearest_of_all_spheres(
        spheres in proptest::collection::vec((vec3(), 0.05..0.6f64), 1..80),
        origin in vec3(), d in direction()
    ) {
        let objects = spheres
            .iter()
            .map(|&(c, r)| leaf(Shape::Sphere { centre: c * 5.0, radius: r }))
            .collect();
        let p = scene_of(objects);
        let ray = Ray::new(origin * 8.0, d);
        let found = closest_hit(&p, &ray, RayKind::Image, 1e-6, f64::INFINITY, &mut Scratch::default())
            .map(|h| h.t);
        // Every sphere by the quadratic formula.
        let brute = spheres
            .iter()
            .filter_map(|&(c, r)| {
                let oc = ray.origin - c * 5.0;
                let b = oc.dot(d);
                let disc = b * b - (oc.length_squared() - r * r);
                (disc >= 0.0).then(|| {
                    let s = disc.sqrt();
                    [-b - s, -b + s]
                })
            })
            .flatten()
            .filter(|&t| t > 1e-6)
            .fold(None, |best: Option<f64>, t| Some(best.map_or(t, |b| b.min(t))));
        match (found, brute) {
            (Some(a), Some(b)) => prop_assert!((a - b).abs() < 1e-7, "{a} vs {b}"),
            (None, None) => {}
            (a, b) => prop_assert!(false, "BVH {a:?}, every sphere {b:?}"),
        }
    }

    #[test]
    fn an_intersection_cut_by_planes_lies_in_its_box(
        s in shape(),
        planes in proptest::collection::vec((0..3usize, any::<bool>(), -1.0..1.0f64, any::<bool>()), 1..4),
        t in transform(), origin in vec3(), d in direction()
    ) {
        // Axis-aligned planes narrow an intersection's box where it is
        // written; after the transformation every hit must still lie in it.
        let mut children = vec![leaf(s)];
        for (axis, negative, distance, inverted) in planes {
            let mut normal = DVec3::ZERO;
            normal[axis] = if negative { -1.0 } else { 1.0 };
            let mut plane = leaf(Shape::Plane { normal, distance });
            if inverted {
                plane.invert();
            }
            children.push(plane);
        }
        let mut o = Object::new(
            Shape::Csg(Csg { op: CsgOp::Intersection, children, light_group: None, placement: None }),
            Span::default(),
        );
        o.texture = Some(Arc::new(Default::default()));
        o.apply(TransformOp::General, &t);
        let p = scene_of(vec![o]);
        let ray = Ray::new(origin * 4.0 - d * 10.0, d);
        let item = &p.items[0];
        if let Some(t) = crate::intersect::nearest_hit_of(&p, &item.node, &ray, 1e-6, &mut Scratch::default()) {
            let (lo, hi) = item.bounds.expect("a bounded child bounds the intersection");
            let x = ray.at(t);
            let slack = 1e-9 * (1.0 + x.length());
            prop_assert!(x.cmpge(lo - slack).all() && x.cmple(hi + slack).all(), "hit {} outside {:?}", x, (lo, hi));
        }
    }

    #[test]
    fn colour_curves_round_trip(v in 0.0..1.0f32, g in 0.3..3.5f32) {
        for curve in [Curve::Neutral, Curve::Srgb, Curve::power(g)] {
            let back = curve.decode(curve.encode(v));
            prop_assert!((back - v).abs() < 1e-5, "{curve:?}: {v} → {back}");
        }
    }

}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn png_files_hold_the_encoded_values(
        values in proptest::collection::vec(0.0..1.0f32, 12), sixteen in any::<bool>()
    ) {
        let pixels = values
            .chunks(3)
            .map(|c| crate::Pixel { rgb: rovray_scene::Rgb::new(c[0], c[1], c[2]), t: 0.0 })
            .collect();
        let img = crate::Image { width: 2, height: 2, pixels };
        let enc = crate::Encoding::for_scene(Some(1.0), Default::default(), Curve::Srgb);
        let bits = if sixteen { 16 } else { 8 };
        let path = std::env::temp_dir().join(format!("rovray-prop-{}-{bits}.png", std::process::id()));
        crate::output::write(&img, &path, crate::Format::Png, &enc, false, bits).expect("written");
        let back = image::open(&path).expect("read back").to_rgb32f();
        let _ = std::fs::remove_file(&path);
        let step = if sixteen { 65535.0 } else { 255.0 };
        for (k, v) in values.iter().enumerate() {
            let stored = back.as_raw()[k];
            let expected = enc.encode(*v);
            prop_assert!((stored - expected).abs() <= 0.5 / step + 1e-6, "{v}: stored {stored}, encoded {expected}");
        }
    }
}

/// abyss.pov's hull pieces: a body minus three axis planes, then rotated.
/// POV-Ray bounds the octant before the rotation (planes are turned around,
/// not flagged, when inverted), so the box lies within the rotated octant's.
#[test]
fn a_rotated_difference_with_planes_keeps_the_box_of_its_octant() {
    let plane = |normal: DVec3, inverted: bool| {
        let mut p = leaf(Shape::Plane { normal, distance: 0.0 });
        if inverted {
            p.invert();
        }
        // A difference inverts its later children.
        p.invert();
        p
    };
    let children = vec![
        leaf(Shape::Box {
            min: DVec3::splat(-1.0),
            max: DVec3::ONE,
        }),
        plane(DVec3::Y, false),
        plane(DVec3::Z, true),
        plane(DVec3::X, true),
    ];
    let mut o = Object::new(
        Shape::Csg(Csg {
            op: CsgOp::Intersection,
            children,
            light_group: None,
            placement: None,
        }),
        Span::default(),
    );
    o.texture = Some(Arc::new(Default::default()));
    let r = Transform::rotation(DVec3::new(0.0, -15.0, 0.0));
    o.apply(TransformOp::Rotate(DVec3::new(0.0, -15.0, 0.0)), &r);
    let (lo, hi) = scene_of(vec![o]).items[0].bounds.unwrap();
    // The octant x < 0, y > 0, z < 0 of the cube, rotated.
    let corners = (0..8).map(|k| {
        let c = DVec3::new(-(k & 1) as f64, ((k >> 1) & 1) as f64, -((k >> 2) & 1) as f64);
        r.point(c)
    });
    let (want_lo, want_hi) = corners.fold((DVec3::splat(f64::MAX), DVec3::splat(f64::MIN)), |(a, b), c| {
        (a.min(c), b.max(c))
    });
    assert!((lo - want_lo).abs().max_element() < 1e-5, "{lo} vs {want_lo}");
    assert!((hi - want_hi).abs().max_element() < 1e-5, "{hi} vs {want_hi}");
}
