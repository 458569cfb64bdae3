//! Lowering of parsed objects into their final IR form, as POV-Ray
//! post-processes objects when they enter the scene: CSG children inherit
//! the parent's texture, interior and flags, untextured leaves get the
//! default texture, and light sources are lifted out of CSG trees.

use rovray_scene::{Interior, LightSource, Object, ObjectFlags, Shape, Texture};
use std::sync::Arc;

/// Finishes `o`; returns the object (None when only lights remain) and the lights in it.
pub fn lower_object(o: Object, default_texture: &Texture) -> (Option<Object>, Vec<LightSource>) {
    let mut lights = Vec::new();
    let default_texture = Arc::new(default_texture.clone());
    let default_interior = Arc::new(Interior::default());
    let inherited = Inherited {
        texture: None,
        interior: None,
        flags: ObjectFlags::default(),
    };
    let obj = lower(o, &inherited, &default_texture, &default_interior, &mut lights);
    (obj, lights)
}

struct Inherited {
    texture: Option<Arc<Texture>>,
    interior: Option<Arc<Interior>>,
    flags: ObjectFlags,
}

fn lower(
    mut o: Object,
    parent: &Inherited,
    default_texture: &Arc<Texture>,
    default_interior: &Arc<Interior>,
    lights: &mut Vec<LightSource>,
) -> Option<Object> {
    if o.texture.is_none() {
        o.texture = parent.texture.clone();
    }
    if o.interior.is_none() {
        o.interior = parent.interior.clone();
    }
    let pf = parent.flags;
    o.flags.no_shadow |= pf.no_shadow;
    o.flags.no_image |= pf.no_image;
    o.flags.no_reflection |= pf.no_reflection;
    o.flags.double_illuminate |= pf.double_illuminate;
    if o.flags.hollow.is_none() {
        o.flags.hollow = pf.hollow;
    }
    match o.shape {
        Shape::Light(mut light) => {
            // A looks_like object stands where the light is, as an
            // ordinary (shadowless) object.
            let looks = light.looks_like.take();
            lights.push(*light);
            let looks = *looks?;
            let inherited = Inherited {
                texture: o.texture.clone(),
                interior: o.interior.clone(),
                flags: o.flags,
            };
            lower(looks, &inherited, default_texture, default_interior, lights)
        }
        Shape::Csg(mut csg) => {
            let inherited = Inherited {
                texture: o.texture.clone(),
                interior: o.interior.clone(),
                flags: ObjectFlags {
                    inverse: false,
                    ..o.flags
                },
            };
            let children = std::mem::take(&mut csg.children);
            let had_children = !children.is_empty();
            csg.children = children
                .into_iter()
                .filter_map(|c| lower(c, &inherited, default_texture, default_interior, lights))
                .collect();
            if had_children && csg.children.is_empty() {
                return None;
            }
            o.shape = Shape::Csg(csg);
            if o.interior.is_none() {
                o.interior = Some(default_interior.clone());
            }
            Some(o)
        }
        _ => {
            if o.texture.is_none() {
                o.texture = Some(default_texture.clone());
            }
            if o.interior.is_none() {
                o.interior = Some(default_interior.clone());
            }
            Some(o)
        }
    }
}
