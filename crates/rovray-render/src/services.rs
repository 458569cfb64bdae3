//! The renderer's answers to parse-time questions (`trace()`, `inside()`,
//! `min_extent()`, `max_extent()`, `vturbulence()`): objects are prepared
//! as they would be for rendering, and kept in a small cache because
//! scenes ask about the same object many times in a loop.

use crate::intersect::{closest_hit, inside, Scratch};
use crate::prepare::PreparedScene;
use crate::ray::{Ray, RayKind};
use crate::trace::MIN_ISECT_DEPTH;
use glam::DVec3;
use rovray_scene::{Function, GlobalSettings, Object, RenderServices, Scene, Turbulence};
use std::cell::RefCell;
use std::rc::Rc;

/// Objects prepared for queries, most recently used first.
const CACHE_SIZE: usize = 16;
/// The half-size POV-Ray gives unbounded boxes.
const HUGE_EXTENT: f64 = 1e10;

/// Parse-time services backed by the renderer's geometry and noise.
pub struct Services {
    cache: RefCell<Vec<(Rc<Object>, Rc<PreparedScene>)>>,
    /// Pattern settings for functions called while parsing, made from the
    /// scene's settings at the time of the call.
    patterns: RefCell<Rc<crate::pattern::PatternContext>>,
}

impl Default for Services {
    fn default() -> Self {
        let s = rovray_scene::GlobalSettings::default();
        Services {
            cache: RefCell::new(Vec::new()),
            patterns: RefCell::new(Rc::new(crate::pattern::PatternContext::new(
                s.noise_generator,
                s.number_of_waves,
            ))),
        }
    }
}

impl Services {
    /// Services with an empty cache.
    pub fn new() -> Self {
        Self::default()
    }

    /// The object prepared as a one-object scene.
    fn prepared(&self, o: &Rc<Object>) -> Rc<PreparedScene> {
        let mut cache = self.cache.borrow_mut();
        if let Some(i) = cache.iter().position(|(k, _)| Rc::ptr_eq(k, o)) {
            let entry = cache.remove(i);
            let p = entry.1.clone();
            cache.insert(0, entry);
            return p;
        }
        let scene = Scene {
            objects: vec![(**o).clone()],
            ..Scene::default()
        };
        let p = Rc::new(PreparedScene::new(&scene));
        cache.insert(0, (o.clone(), p.clone()));
        cache.truncate(CACHE_SIZE);
        p
    }
}

impl RenderServices for Services {
    fn extent(&self, object: &Rc<Object>) -> (DVec3, DVec3) {
        let p = self.prepared(object);
        let mut acc: Option<(DVec3, DVec3)> = None;
        for item in &p.items {
            let Some(b) = item.bounds else {
                return (DVec3::splat(-HUGE_EXTENT), DVec3::splat(HUGE_EXTENT));
            };
            acc = Some(match acc {
                None => b,
                Some(a) => (a.0.min(b.0), a.1.max(b.1)),
            });
        }
        acc.unwrap_or((DVec3::ZERO, DVec3::ZERO))
    }

    fn trace(&self, object: &Rc<Object>, origin: DVec3, direction: DVec3) -> Option<(DVec3, DVec3)> {
        let p = self.prepared(object);
        let ray = Ray::new(origin, direction);
        let mut scratch = Scratch::default();
        let hit = closest_hit(&p, &ray, RayKind::Probe, MIN_ISECT_DEPTH, f64::INFINITY, &mut scratch)?;
        let point = ray.at(hit.t);
        let n = hit.normal(&p, point);
        let n = if p.leaves[hit.leaf as usize].inverse { -n } else { n };
        Some((point, n))
    }

    fn inside(&self, object: &Rc<Object>, point: DVec3) -> bool {
        let p = self.prepared(object);
        p.items.iter().any(|item| inside(&p, &item.node, point))
    }

    fn internal_arity(&self, number: u32) -> Option<usize> {
        crate::function::internal_arity(number)
    }

    fn call_function(&self, function: &Function, args: &[f64], settings: &GlobalSettings) -> [f64; 5] {
        let current = self.patterns.borrow().clone();
        let ctx = if current.matches(settings.noise_generator, settings.number_of_waves) {
            current
        } else {
            let fresh = Rc::new(crate::pattern::PatternContext::new(
                settings.noise_generator,
                settings.number_of_waves,
            ));
            *self.patterns.borrow_mut() = fresh.clone();
            fresh
        };
        crate::function::call(function, args, &ctx)
    }

    fn vturbulence(&self, lambda: f64, omega: f64, octaves: u32, point: DVec3) -> DVec3 {
        let t = Turbulence {
            amount: DVec3::ONE,
            octaves,
            omega,
            lambda,
        };
        crate::noise::dturbulence(point, &t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rovray_scene::{Shape, Span};

    fn sphere() -> Rc<Object> {
        Rc::new(Object::new(
            Shape::Sphere {
                centre: DVec3::new(1.0, 0.0, 0.0),
                radius: 2.0,
            },
            Span::default(),
        ))
    }

    #[test]
    fn trace_finds_the_surface_and_its_normal() {
        let s = Services::new();
        let (p, n) = s.trace(&sphere(), DVec3::new(1.0, 0.0, -10.0), DVec3::Z).unwrap();
        assert!((p - DVec3::new(1.0, 0.0, -2.0)).length() < 1e-12);
        assert!((n - DVec3::new(0.0, 0.0, -1.0)).length() < 1e-12);
        assert!(s.trace(&sphere(), DVec3::new(5.0, 0.0, -10.0), DVec3::Z).is_none());
    }

    #[test]
    fn extent_and_inside() {
        let s = Services::new();
        let o = sphere();
        assert_eq!(s.extent(&o), (DVec3::new(-1.0, -2.0, -2.0), DVec3::new(3.0, 2.0, 2.0)));
        assert!(s.inside(&o, DVec3::new(2.0, 0.0, 0.0)));
        assert!(!s.inside(&o, DVec3::new(4.0, 0.0, 0.0)));
        let plane = Rc::new(Object::new(
            Shape::Plane {
                normal: DVec3::Y,
                distance: 0.0,
            },
            Span::default(),
        ));
        assert_eq!(s.extent(&plane).1, DVec3::splat(1e10));
    }
}
