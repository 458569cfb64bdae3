//! The `object` pattern's inside test: the pattern's object is prepared as
//! a one-object scene the first time any thread evaluates it.

use crate::intersect::inside;
use crate::prepare::PreparedScene;
use glam::DVec3;
use rovray_scene::{ObjectPattern, Scene};
use std::sync::Arc;

/// Whether pattern-space point `p` is inside the pattern's object.
pub fn contains(pattern: &ObjectPattern, p: DVec3) -> bool {
    let prepared = pattern.prepared.get_or_init(|| {
        let scene = Scene {
            objects: vec![pattern.object.clone()],
            ..Scene::default()
        };
        Arc::new(PreparedScene::new(&scene))
    });
    let Some(scene) = prepared.downcast_ref::<PreparedScene>() else {
        return false;
    };
    scene.items.iter().any(|item| inside(scene, &item.node, p))
}
