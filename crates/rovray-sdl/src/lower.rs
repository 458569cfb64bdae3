//! Lowering of parsed objects into their final IR form, as POV-Ray
//! post-processes objects when they enter the scene: CSG children inherit
//! the parent's texture, interior and flags, untextured leaves get the
//! default texture, and light sources are lifted out of CSG trees.

use rovray_scene::{Interior, LightSource, Object, ObjectFlags, Shape, Texture};
use std::sync::Arc;

/// Finishes `o`; returns the object (None when only lights remain) and the
/// lights in it. Light groups are numbered from `groups` on (the scene's
/// count so far, updated).
pub fn lower_object(o: Object, default_texture: &Texture, groups: &mut u32) -> (Option<Object>, Vec<LightSource>) {
    let mut out = Lowering {
        lights: Vec::new(),
        default_texture: Arc::new(default_texture.clone()),
        default_interior: Arc::new(Interior::default()),
        groups,
    };
    let inherited = Inherited {
        texture: None,
        interior: None,
        flags: ObjectFlags::default(),
        light_group: 0,
    };
    let obj = out.lower(o, &inherited);
    (obj, out.lights)
}

struct Inherited {
    texture: Option<Arc<Texture>>,
    interior: Option<Arc<Interior>>,
    flags: ObjectFlags,
    /// The innermost enclosing light group (0: none).
    light_group: u32,
}

/// What lowering one top-level object collects and shares.
struct Lowering<'a> {
    lights: Vec<LightSource>,
    default_texture: Arc<Texture>,
    default_interior: Arc<Interior>,
    groups: &'a mut u32,
}

impl Lowering<'_> {
    fn lower(&mut self, mut o: Object, parent: &Inherited) -> Option<Object> {
        let (default_texture, default_interior) = (self.default_texture.clone(), self.default_interior.clone());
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
        o.flags.no_global_lights |= pf.no_global_lights;
        o.light_group = parent.light_group;
        if o.flags.hollow.is_none() {
            o.flags.hollow = pf.hollow;
        }
        match o.shape {
            Shape::Light(mut light) => {
                // A looks_like object stands where the light is, as an
                // ordinary (shadowless) object.
                let looks = light.looks_like.take();
                light.group = parent.light_group;
                self.lights.push(*light);
                let looks = *looks?;
                let inherited = Inherited {
                    texture: o.texture.clone(),
                    interior: o.interior.clone(),
                    flags: o.flags,
                    light_group: o.light_group,
                };
                self.lower(looks, &inherited)
            }
            Shape::Csg(mut csg) => {
                let mut light_group = o.light_group;
                let mut flags = ObjectFlags {
                    inverse: false,
                    ..o.flags
                };
                // As POV-Ray 3.7 renders nested light groups: objects see only
                // their innermost group's lights, and the outermost group's
                // global_lights decides for all of them.
                if let Some(global) = csg.light_group {
                    if light_group == 0 {
                        flags.no_global_lights = !global;
                    }
                    *self.groups += 1;
                    light_group = *self.groups;
                }
                let inherited = Inherited {
                    texture: o.texture.clone(),
                    interior: o.interior.clone(),
                    flags,
                    light_group,
                };
                let children = std::mem::take(&mut csg.children);
                let had_children = !children.is_empty();
                csg.children = children.into_iter().filter_map(|c| self.lower(c, &inherited)).collect();
                if had_children && csg.children.is_empty() {
                    return None;
                }
                o.shape = Shape::Csg(csg);
                if o.interior.is_none() {
                    o.interior = Some(default_interior);
                }
                Some(o)
            }
            _ => {
                if o.texture.is_none() {
                    o.texture = Some(default_texture);
                }
                if o.interior.is_none() {
                    o.interior = Some(default_interior);
                }
                Some(o)
            }
        }
    }
}
