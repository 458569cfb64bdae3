//! Single rays against a prepared scene, without rendering an image: what
//! the micro-benchmarks time (intersection per shape, BVH build and
//! traversal, shading), through the same code paths a render takes.

use crate::intersect::{closest_hit, Scratch};
use crate::prepare::PreparedScene;
use crate::ray::{Ray, RayKind};
use crate::trace::Tracer;
use glam::DVec3;
use rovray_scene::{Rgb, Scene};

/// A scene prepared once (bounding hierarchy built) for many rays.
pub struct Probe {
    scene: Scene,
    prepared: PreparedScene,
    scratch: Scratch,
}

impl Probe {
    /// Prepares `scene`: this is the bounding-hierarchy build.
    pub fn new(scene: &Scene) -> Self {
        Probe {
            scene: scene.clone(),
            prepared: PreparedScene::new(scene),
            scratch: Scratch::default(),
        }
    }

    /// Distance to the first surface the ray meets, as camera rays find it.
    pub fn first_hit(&mut self, origin: DVec3, direction: DVec3) -> Option<f64> {
        let ray = Ray::new(origin, direction);
        closest_hit(
            &self.prepared,
            &ray,
            RayKind::Image,
            1e-6,
            f64::INFINITY,
            &mut self.scratch,
        )
        .map(|h| h.t)
    }

    /// The summed colours of fully traced camera rays (lights, shadows,
    /// textures, reflection, refraction), for shading benchmarks.
    pub fn shade(&self, rays: &[(DVec3, DVec3)]) -> Rgb {
        let mut tracer = Tracer::new(&self.prepared, &self.scene, false);
        rays.iter().fold(Rgb::BLACK, |acc, &(o, d)| {
            let ray = Ray::new(o, d);
            let stack = tracer.containing_interiors(o);
            acc + tracer.trace_camera_ray(&ray, &stack).rgb
        })
    }
}
