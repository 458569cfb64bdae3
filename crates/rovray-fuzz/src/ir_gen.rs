//! Builds scene IR straight from fuzzer bytes, bypassing the parser, so the
//! renderer meets what no parse would hand it: NaN and infinite numbers,
//! zero and negative scales, degenerate shapes, deep CSG.

use arbitrary::{Result, Unstructured};
use glam::DVec3;
use rovray_scene::{
    Csg, CsgOp, LightSource, Object, Pigment, Rgb, Rgbft, Scene, Shape, Span, Texture, Transform, TransformOp,
};
use std::sync::Arc;

/// A whole scene: a camera, one to three lights, one to six objects.
pub fn scene(u: &mut Unstructured) -> Result<Scene> {
    let mut s = Scene::default();
    s.camera.location = DVec3::new(0.0, 0.0, -5.0) + vector(u)? * 0.1;
    let lights = u.int_in_range(1..=3)?;
    for _ in 0..lights {
        s.lights
            .push(LightSource::point(vector(u)?, Rgb::WHITE, Span::default()));
    }
    s.settings.max_trace_level = u.int_in_range(1..=6)?;
    let objects = u.int_in_range(1..=6)?;
    for _ in 0..objects {
        s.objects.push(object(u, 0)?);
    }
    Ok(s)
}

/// Mostly ordinary numbers, sometimes the ones that break arithmetic.
fn number(u: &mut Unstructured) -> Result<f64> {
    Ok(match u.int_in_range(0..=31)? {
        0 => f64::NAN,
        1 => f64::INFINITY,
        2 => -f64::INFINITY,
        3 => 0.0,
        4 => 1e-12,
        5 => 1e12,
        6 => f64::from_bits(u.arbitrary()?),
        _ => u.int_in_range(-300i32..=300)? as f64 / 50.0,
    })
}

fn vector(u: &mut Unstructured) -> Result<DVec3> {
    Ok(DVec3::new(number(u)?, number(u)?, number(u)?))
}

fn object(u: &mut Unstructured, depth: u32) -> Result<Object> {
    let shape = if depth < 4 && u.ratio(1, 4)? {
        let op = [CsgOp::Union, CsgOp::Merge, CsgOp::Intersection][u.int_in_range(0..=2)?];
        let n = u.int_in_range(1..=3)?;
        let mut children = Vec::new();
        for _ in 0..n {
            children.push(object(u, depth + 1)?);
        }
        Shape::Csg(Csg {
            op,
            children,
            light_group: None,
            placement: None,
        })
    } else {
        leaf(u)?
    };
    let mut o = Object::new(shape, Span::default());
    let csg = matches!(o.shape, Shape::Csg(_));
    if !csg {
        o.texture = Some(Arc::new(texture(u)?));
        o.interior = Some(Arc::new(Default::default()));
    }
    o.flags.inverse = u.ratio(1, 8)?;
    o.flags.no_shadow = u.ratio(1, 8)?;
    for _ in 0..u.int_in_range(0..=2)? {
        let (op, t) = match u.int_in_range(0..=3)? {
            0 => {
                let v = vector(u)?;
                (TransformOp::Translate(v), Transform::translation(v))
            }
            1 => {
                let v = vector(u)?;
                (TransformOp::Rotate(v), Transform::rotation(v))
            }
            2 => {
                let v = vector(u)?;
                (TransformOp::Scale(v), Transform::scaling(v))
            }
            _ => {
                let mut m = [0.0; 12];
                for x in &mut m {
                    *x = number(u)?;
                }
                match Transform::from_pov_matrix(m) {
                    Some(t) => (TransformOp::General, t),
                    None => continue,
                }
            }
        };
        o.apply(op, &t);
    }
    Ok(o)
}

fn leaf(u: &mut Unstructured) -> Result<Shape> {
    Ok(match u.int_in_range(0..=8)? {
        0 => Shape::Sphere {
            centre: vector(u)?,
            radius: number(u)?,
        },
        1 => {
            let (a, b) = (vector(u)?, vector(u)?);
            Shape::Box {
                min: a.min(b),
                max: a.max(b),
            }
        }
        2 => Shape::Plane {
            normal: vector(u)?.normalize_or(DVec3::Y),
            distance: number(u)?,
        },
        3 => Shape::Cylinder {
            apex: vector(u)?,
            base: vector(u)?,
            radius: number(u)?,
            open: u.arbitrary()?,
        },
        4 => Shape::Cone {
            apex: vector(u)?,
            apex_radius: number(u)?,
            base: vector(u)?,
            base_radius: number(u)?,
            open: u.arbitrary()?,
        },
        5 => Shape::Disc {
            centre: vector(u)?,
            normal: vector(u)?,
            radius: number(u)?,
            hole: number(u)?,
        },
        6 => Shape::Torus {
            major: number(u)?,
            minor: number(u)?,
            sturm: u.arbitrary()?,
        },
        7 => Shape::Triangle {
            points: [vector(u)?, vector(u)?, vector(u)?],
        },
        _ => {
            let mut coeffs = [0.0; 10];
            for c in &mut coeffs {
                *c = number(u)?;
            }
            Shape::Quadric { coeffs }
        }
    })
}

/// A plain texture, sometimes transparent, reflective or refractive.
fn texture(u: &mut Unstructured) -> Result<Texture> {
    let mut t = Texture::default();
    let layer = &mut t.layers[0];
    let c = |u: &mut Unstructured| -> Result<f32> { Ok(number(u)? as f32) };
    layer.pigment = Pigment::Solid(Rgbft::new(c(u)?, c(u)?, c(u)?, c(u)?, c(u)?));
    if u.ratio(1, 3)? {
        let r = c(u)?;
        layer.finish.reflection_min = Rgb::splat(r);
        layer.finish.reflection_max = Rgb::splat(r);
    }
    layer.finish.phong = c(u)?;
    Ok(t)
}
