//! Whitted recursion as POV-Ray 3.7 does it: closest hit, layered texture
//! shading top layer first, light sources with shadow rays, transmission and
//! refraction with an interior stack, reflection, trace-level and ADC
//! limits. Colours are `f32` throughout, like POV-Ray's.

mod atmosphere;
mod dispersion;
mod lighting;
pub mod media;

use crate::interior::InteriorStack;
use crate::intersect::{closest_hit, inside, Hit, Scratch};
use crate::prepare::PreparedScene;
use crate::ray::{Ray, RayKind};
use crate::{normal, pigment};
use glam::DVec3;
use rovray_scene::{Behaviour, Finish, Rgb, Rgbft, Scene, Texture};

/// Hits closer than this along a ray are ignored (self-intersection guard).
pub const MIN_ISECT_DEPTH: f64 = 1e-4;

/// A traced colour: premultiplied RGB and the remaining transmittance.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TraceColour {
    /// Colour.
    pub rgb: Rgb,
    /// How much of what lies behind shows through (1 − alpha).
    pub t: f32,
}

/// Ray counts for the statistics line.
#[derive(Clone, Copy, Debug, Default)]
pub struct RayStats {
    /// Camera rays.
    pub camera: u64,
    /// Shadow rays.
    pub shadow: u64,
    /// Reflected rays.
    pub reflected: u64,
    /// Refracted and transmitted rays.
    pub transmitted: u64,
}

impl RayStats {
    /// Sum of two counts.
    pub fn add(&mut self, o: &RayStats) {
        self.camera += o.camera;
        self.shadow += o.shadow;
        self.reflected += o.reflected;
        self.transmitted += o.transmitted;
    }

    /// All rays.
    pub fn total(&self) -> u64 {
        self.camera + self.shadow + self.reflected + self.transmitted
    }
}

/// The textures a mesh triangle brings itself.
enum MeshTextures<'a> {
    /// `texture { T }` on the triangle.
    One(&'a Texture),
    /// `texture_list { A, B, C }`, with the weights at the hit.
    Three([(&'a Texture, f32); 3]),
}

/// A mesh triangle's own textures at a hit (not when the interior texture
/// is shown).
fn mesh_triangle_textures<'a>(
    leaf: &'a crate::prepare::Leaf,
    hit: &Hit,
    p: DVec3,
    interior_shown: bool,
) -> Option<MeshTextures<'a>> {
    let crate::shapes::Primitive::Mesh(m) = &leaf.prim else {
        return None;
    };
    if interior_shown || m.data().textures.is_empty() {
        return None;
    }
    let data = m.data();
    let tri = &data.triangles[hit.kind as usize];
    let textures = data.texture_indices(hit.kind as usize);
    if tri.three_textures {
        let w = m.texture_weights(hit.kind, p, leaf.transform.as_deref());
        let t = |k: usize| -> &'a Texture { &data.textures[textures[k] as usize] };
        return Some(MeshTextures::Three([(t(0), w[0]), (t(1), w[1]), (t(2), w[2])]));
    }
    (textures[0] >= 0).then(|| MeshTextures::One(&data.textures[textures[0] as usize]))
}

/// What shading a hit needs besides its texture.
struct SurfacePoint<'r> {
    ray: &'r Ray,
    kind: RayKind,
    hit: &'r Hit,
    point: DVec3,
    /// Unit normal facing the viewer (before any normal perturbation).
    normal: DVec3,
    level: u32,
    weight: f32,
    stack: &'r InteriorStack,
}

/// A recorded reflection of one texture layer, traced after transmission.
#[derive(Clone, Copy)]
struct PendingReflection {
    weight: f32,
    normal: DVec3,
    amount: Rgb,
    exponent: f32,
    irid: rovray_scene::Irid,
}

const MAX_LAYERS: usize = 16;

/// Per-thread tracing state.
pub struct Tracer<'a> {
    prepared: &'a PreparedScene,
    scene: &'a Scene,
    scratch: Scratch,
    /// Rays traced so far.
    pub stats: RayStats,
    modern_opacity: bool,
    /// Rays that miss use 3.7's sky rule.
    modern_sky: bool,
    /// `+UA`: the background's transparency is kept.
    alpha: bool,
    background: atmosphere::Background,
    /// Position in the uniform random sequence (area-light jitter).
    random_index: usize,
    /// Scratch grid of area-light samples.
    area_grid: Vec<Option<Rgb>>,
    /// Each light's shadowed colour, per intersection of the current ray
    /// tree (indexed by `depth`).
    light_caches: Vec<Vec<Option<Rgb>>>,
    /// Number of intersections being shaded (nesting of `surface_colour`).
    depth: usize,
    /// POV-Ray's shadow cache: per light, the last object that blocked it
    /// fully, for shadow rays from first hits and from deeper ones. It is
    /// tested first, with the general (smaller) minimum distance.
    shadow_cache: Vec<[Option<u32>; 2]>,
    /// Position in the media's own random sequence.
    media_random_index: usize,
    /// The spectral band the ray being traced belongs to, inside a
    /// dispersing refraction.
    band: Option<dispersion::SpectralBand>,
    /// `crand`'s generator, from 0 in every block (so images do not depend
    /// on which thread rendered a block).
    crand_state: u32,
    /// Lists of finished media integrations, for the next ones.
    media_buffers: Vec<media::MediaBuffers>,
    /// Lists for the media of interiors, kept between rays.
    media_lists: Vec<Vec<&'a media::MediaInfo>>,
    /// Lists for the texture-map patterns around the texture being
    /// shaded, kept between surfaces.
    warp_lists: Vec<Vec<&'a rovray_scene::Pattern>>,
    /// The atmosphere's media, listed once (taken out while they are
    /// integrated, so nested integrations list them again).
    atmosphere: Vec<&'a media::MediaInfo>,
    /// Transparent surfaces the shadow rays of the current camera ray may
    /// still pass; when spent, shadow rays count as blocked.
    pub(crate) shadow_budget: u32,
    /// Rays the current camera ray's tree may still trace.
    ray_budget: u32,
}

/// Transparent surfaces all the shadow rays of one camera ray's tree pass
/// at most: bounds the work degenerate geometry can cause per pixel.
const SHADOW_SURFACES_PER_CAMERA_RAY: u32 = 200_000;

/// Rays one camera ray's tree traces at most: reflection and continued
/// rays branch, and degenerate geometry could make the tree astronomical.
/// Weights (adc_bailout) keep real trees far smaller.
const RAYS_PER_CAMERA_RAY: u32 = 100_000;

/// Surfaces being shaded inside each other at most (rays continued straight
/// through surfaces do not raise the trace level); no real scene comes near.
const MAX_NESTED_SURFACES: usize = 1000;

/// 1 − f − t (3.7) or the legacy formula.
fn opacity(c: Rgbft, modern: bool) -> f32 {
    if modern {
        1.0 - c.f - c.t
    } else {
        1.0 - (c.f * c.r.max(c.g).max(c.b) + c.t)
    }
}

/// POV-Ray's metallic highlight attenuation at normalised angle `x`.
fn metallic_fresnel(x: f64) -> f32 {
    let f = 0.014567225 / ((x - 1.12) * (x - 1.12)) - 0.011612903;
    f.clamp(0.0, 1.0) as f32
}

fn metallic_tint(c: Rgb, amount: f32, pigment: Rgb, cos: f64) -> Rgb {
    if amount == 0.0 {
        return c;
    }
    let x = cos.clamp(-1.0, 1.0).acos() / std::f64::consts::FRAC_PI_2;
    let k = amount * (1.0 - metallic_fresnel(x));
    c * (Rgb::WHITE + (pigment - Rgb::WHITE) * k)
}

impl<'a> Tracer<'a> {
    /// The atmosphere's media for one integration (listed anew only when an
    /// enclosing integration holds the list); put back afterwards.
    fn take_atmosphere(&mut self) -> Vec<&'a media::MediaInfo> {
        match self.atmosphere.is_empty() {
            false => std::mem::take(&mut self.atmosphere),
            true => self.prepared.atmosphere.iter().collect(),
        }
    }

    /// A tracer for one thread; `alpha` keeps the background's transmit.
    pub fn new(prepared: &'a PreparedScene, scene: &'a Scene, alpha: bool) -> Self {
        let modern_opacity = scene.version.has(Behaviour::ModernOpacity);
        Tracer {
            prepared,
            scene,
            scratch: Scratch::default(),
            stats: RayStats::default(),
            modern_opacity,
            modern_sky: scene.version.has(Behaviour::ModernSky),
            alpha,
            background: atmosphere::Background::new(scene, alpha),
            random_index: 0,
            area_grid: Vec::new(),
            light_caches: Vec::new(),
            depth: 0,
            shadow_cache: vec![[None; 2]; scene.lights.len()],
            media_random_index: 0,
            crand_state: 0,
            band: None,
            media_buffers: Vec::new(),
            atmosphere: prepared.atmosphere.iter().collect(),
            warp_lists: Vec::new(),
            media_lists: Vec::new(),
            shadow_budget: SHADOW_SURFACES_PER_CAMERA_RAY,
            ray_budget: RAYS_PER_CAMERA_RAY,
        }
    }

    /// The interiors containing `p` (a camera ray's starting stack).
    pub fn containing_interiors(&self, p: DVec3) -> InteriorStack {
        let prepared = self.prepared;
        // Bounded objects first, then unbounded ones, each in scene order.
        let mut found: Vec<u32> = Vec::new();
        prepared.bvh.containing(p, |item| {
            if inside(prepared, &prepared.items[item as usize].node, p) {
                found.push(item);
            }
        });
        found.sort_unstable();
        for &item in &prepared.unbounded {
            if inside(prepared, &prepared.items[item as usize].node, p) {
                found.push(item);
            }
        }
        let mut s = InteriorStack::default();
        for item in found {
            s.push(prepared.items[item as usize].interior);
        }
        s
    }

    /// Traces a camera ray.
    pub fn trace_camera_ray(&mut self, ray: &Ray, stack: &InteriorStack) -> TraceColour {
        self.stats.camera += 1;
        self.shadow_budget = SHADOW_SURFACES_PER_CAMERA_RAY;
        self.ray_budget = RAYS_PER_CAMERA_RAY;
        self.trace(ray, RayKind::Image, 0, 1.0, stack, false)
    }

    /// POV-Ray's `TraceRay`: `level` is the trace level of the surface the
    /// ray leaves. The level check applies to every ray; a continued ray
    /// (straight through a surface with relative ior 1) does not raise the
    /// level of the surface it reaches.
    fn trace(
        &mut self,
        ray: &Ray,
        kind: RayKind,
        level: u32,
        weight: f32,
        stack: &InteriorStack,
        continued: bool,
    ) -> TraceColour {
        let settings = &self.scene.settings;
        // NaN weights (degenerate textures) stop like tiny ones; rays that
        // continue through surface after surface without raising the level
        // stop at the nesting cap, on a stack that grows as they go deeper.
        if level >= settings.max_trace_level
            || weight.is_nan()
            || weight < settings.adc_bailout
            || self.depth >= MAX_NESTED_SURFACES
            || self.ray_budget == 0
        {
            return TraceColour::default();
        }
        self.ray_budget -= 1;
        stacker::maybe_grow(64 * 1024, 1024 * 1024, || {
            self.trace_within_limits(ray, kind, level, weight, stack, continued)
        })
    }

    /// [`Tracer::trace`] once the limits have been checked.
    fn trace_within_limits(
        &mut self,
        ray: &Ray,
        kind: RayKind,
        level: u32,
        weight: f32,
        stack: &InteriorStack,
        continued: bool,
    ) -> TraceColour {
        let level = if continued { level } else { level + 1 };
        let hit = closest_hit(
            self.prepared,
            ray,
            kind,
            MIN_ISECT_DEPTH,
            f64::INFINITY,
            &mut self.scratch,
        );
        let hollow = stack.is_hollow(&self.prepared.interior_hollow);
        let (mut colour, depth) = match hit {
            Some(hit) => {
                let mut c = self.surface_colour(ray, kind, &hit, level, weight, stack);
                // The media of the interiors the ray runs through, up to the hit.
                if stack.depth() > 0 && hollow {
                    let medias = self.interior_media(stack);
                    if !medias.is_empty() {
                        self.compute_media(&medias, ray, hit.t, &mut c.rgb, &mut c.t, false, stack);
                    }
                    self.give_back_media(medias);
                }
                (c, hit.t)
            }
            None => {
                let alpha = self.alpha && kind != RayKind::Reflection;
                (self.sky_colour(ray.direction, alpha), atmosphere::MISS_DEPTH)
            }
        };
        let scene = self.scene;
        if hollow {
            if !scene.rainbows.is_empty() {
                self.apply_rainbows(ray, depth, &mut colour);
            }
            if !self.prepared.atmosphere.is_empty() {
                let medias = self.take_atmosphere();
                self.compute_media(&medias, ray, depth, &mut colour.rgb, &mut colour.t, false, stack);
                self.atmosphere = medias;
            }
            if !scene.fogs.is_empty() {
                self.apply_fogs(ray, depth, &mut colour);
            }
        }
        colour
    }

    /// The colour of a hit surface; `level` is its trace level.
    fn surface_colour(
        &mut self,
        ray: &Ray,
        kind: RayKind,
        hit: &Hit,
        level: u32,
        weight: f32,
        stack: &InteriorStack,
    ) -> TraceColour {
        let prepared = self.prepared;
        let d = ray.direction;
        let p = ray.at(hit.t);
        let leaf = &prepared.leaves[hit.leaf as usize];
        let raw = hit.normal(prepared, p);
        let outward = if leaf.inverse { -raw } else { raw };
        let from_inside = outward.dot(d) > 0.0;
        let n = if from_inside { -outward } else { outward };
        let mat = &prepared.materials[leaf.material as usize];
        let texture = match (&mat.interior_texture, from_inside) {
            (Some(t), true) => t,
            _ => &mat.texture,
        };
        // Each intersection has its own light colour cache, shared by all
        // the textures of a texture map at it.
        if self.light_caches.len() <= self.depth {
            self.light_caches.push(Vec::new());
        }
        let slot = &mut self.light_caches[self.depth];
        slot.clear();
        slot.resize(self.scene.lights.len(), None);
        self.depth += 1;
        let at = SurfacePoint {
            ray,
            kind,
            hit,
            point: p,
            normal: n,
            level,
            weight,
            stack,
        };
        // uv coordinates, for the objects that have uv-mapped textures.
        let uv = mat.uv_mapped.then(|| {
            let part = (hit.kind, hit.param);
            leaf.prim
                .uv(p, part, leaf.transform.as_deref(), mat.uv_transform.as_deref())
        });
        let outer_uv = crate::pattern::set_surface_uv(uv);
        // One list per nesting level (reflections shade inside shading).
        let mut warps = self.warp_lists.pop().unwrap_or_default();
        let c = match mesh_triangle_textures(leaf, hit, p, from_inside && mat.interior_texture.is_some()) {
            Some(MeshTextures::One(t)) => self.texture_colour(t, p, &mut warps, &at),
            Some(MeshTextures::Three(list)) => {
                let mut sum = TraceColour::default();
                for (t, w) in list {
                    let c = self.texture_colour(t, p, &mut warps, &at);
                    sum.rgb += c.rgb * w;
                    sum.t += c.t * w;
                }
                sum
            }
            None => match &leaf.prim {
                crate::shapes::Primitive::Blob(b)
                    if b.has_component_textures() && !(from_inside && mat.interior_texture.is_some()) =>
                {
                    let mut sum = TraceColour::default();
                    let found = b.component_textures(p, leaf.transform.as_deref(), |t, w| {
                        let c = self.texture_colour(t.unwrap_or(texture), p, &mut warps, &at);
                        sum.rgb += c.rgb * w;
                        sum.t += c.t * w;
                    });
                    if found {
                        sum
                    } else {
                        self.texture_colour(texture, p, &mut warps, &at)
                    }
                }
                _ => self.texture_colour(texture, p, &mut warps, &at),
            },
        };
        warps.clear();
        self.warp_lists.push(warps);
        crate::pattern::set_surface_uv(outer_uv);
        self.depth -= 1;
        c
    }

    /// The lit colour of a texture evaluated at pattern point `q` (the hit
    /// point, or where the patterns of enclosing texture maps put it).
    fn texture_colour<'t>(
        &mut self,
        texture: &'t Texture,
        q: DVec3,
        warps: &mut Vec<&'t rovray_scene::Pattern>,
        at: &SurfacePoint,
    ) -> TraceColour {
        let Some(map) = &texture.map else {
            return self.lighted_texture(texture, q, warps, at);
        };
        if map.pattern.kind == rovray_scene::PatternKind::UvMapping {
            return match map.entries.entries.first() {
                Some((_, sub)) => self.texture_colour(sub, crate::pattern::uv_point(), warps, at),
                None => TraceColour::default(),
            };
        }
        if let rovray_scene::PatternKind::MaterialMap(image) = &map.pattern.kind {
            let q = crate::pattern::warp_point(&map.pattern, q);
            let i = crate::image_map::material_index(image, q, map.entries.entries.len());
            warps.push(&map.pattern);
            let c = match map.entries.entries.get(i) {
                Some((_, sub)) => self.texture_colour(sub, q, warps, at),
                None => TraceColour::default(),
            };
            warps.pop();
            return c;
        }
        let patterns = &self.prepared.patterns;
        warps.push(&map.pattern);
        let entries = &map.entries.entries;
        let result = if map.average {
            let q = crate::pattern::warp_point(&map.pattern, q);
            let mut sum = TraceColour::default();
            let mut total = 0.0f32;
            for (w, t) in entries {
                let c = self.texture_colour(t, q, warps, at);
                sum.rgb += c.rgb * *w;
                sum.t += c.t * *w;
                total += *w;
            }
            TraceColour {
                rgb: sum.rgb / total,
                t: sum.t / total,
            }
        } else {
            crate::pattern::set_surface(Some(crate::pattern::Surface {
                normal: at.normal,
                point: at.point,
                direction: at.ray.direction,
            }));
            let (v, q) = crate::pattern::value(patterns, &map.pattern, q);
            crate::pattern::set_surface(None);
            let (prev, cur, f) = pigment::search(&map.entries, v);
            let c = self.texture_colour(&entries[cur].1, q, warps, at);
            if prev == cur {
                c
            } else {
                let c2 = self.texture_colour(&entries[prev].1, q, warps, at);
                let (v1, v2) = (f, 1.0 - f);
                TraceColour {
                    rgb: c.rgb * v1 + c2.rgb * v2,
                    t: c.t * v1 + c2.t * v2,
                }
            }
        };
        warps.pop();
        result
    }

    /// A plain (layered) texture: layers top down, then transmission and
    /// the recorded reflections. Patterns are evaluated at `q`; lighting,
    /// reflection and refraction happen at the real hit point.
    fn lighted_texture(
        &mut self,
        texture: &Texture,
        q: DVec3,
        warps: &[&rovray_scene::Pattern],
        at: &SurfacePoint,
    ) -> TraceColour {
        let prepared = self.prepared;
        let settings = &self.scene.settings;
        let (ray, p, n, stack, weight) = (at.ray, at.point, at.normal, at.stack, at.weight);
        let d = ray.direction;
        let leaf = &prepared.leaves[at.hit.leaf as usize];
        let mat = &prepared.materials[leaf.material as usize];

        let mut result = Rgb::BLACK;
        let mut fil = Rgb::WHITE;
        let mut trans = 1.0f32;
        let mut reflections = [None::<PendingReflection>; MAX_LAYERS];
        let mut top_finish: Option<&Finish> = None;
        let mut top_normal = n;
        let mut light_cache = std::mem::take(&mut self.light_caches[self.depth - 1]);
        // The normal `slope` sees: the last perturbed one (POV-Ray's PNormal).
        let mut surface_normal = n;
        for (i, layer) in texture.layers.iter().rev().enumerate().take(MAX_LAYERS) {
            if trans <= settings.adc_bailout {
                break;
            }
            let nl = match &layer.normal {
                Some(bumps) => normal::perturb_warped(&prepared.patterns, bumps, q, n, warps),
                None => n,
            };
            if layer.normal.is_some() {
                surface_normal = nl;
            }
            if top_finish.is_none() {
                top_finish = Some(&layer.finish);
                top_normal = nl;
            }
            let cos_i = -d.dot(nl);
            crate::pattern::set_surface(Some(crate::pattern::Surface {
                normal: surface_normal,
                point: p,
                direction: d,
            }));
            let c = pigment::evaluate(&prepared.patterns, &layer.pigment, q);
            crate::pattern::set_surface(None);
            let f = &layer.finish;
            let w = weight * trans;
            let (amount, r_weight) = self.reflectivity(f, cos_i, c.rgb(), mat.interior, stack, w);
            if amount != Rgb::BLACK {
                reflections[i] = Some(PendingReflection {
                    weight: r_weight,
                    normal: nl,
                    amount,
                    exponent: f.reflection_exponent,
                    irid: f.irid,
                });
            }
            let att = opacity(c, self.modern_opacity);
            let mut local = c.rgb() * f.ambient * settings.ambient_light * att + c.rgb() * f.emission * att;
            if f.diffuse != 0.0 || f.diffuse_back != 0.0 || f.specular != 0.0 || f.phong != 0.0 {
                let shading = lighting::LayerShading {
                    finish: f,
                    colour: c.rgb(),
                    opacity: att,
                    point: p,
                    normal: nl,
                    view: d,
                    double_illuminate: mat.flags.double_illuminate,
                    irid_wavelength: settings.irid_wavelength,
                    noise_generator: settings.noise_generator,
                };
                // POV-Ray adds the global lights first, then the object's
                // light-group lights.
                let lights = &self.scene.lights;
                let global = lights.iter().enumerate().filter(|(_, l)| l.group == 0);
                let grouped = lights.iter().enumerate().filter(|(_, l)| l.group != 0);
                for (index, light) in global.chain(grouped) {
                    if mat.lit_by(light) {
                        local += self.light_contribution(index, light, &shading, stack, &mut light_cache);
                    }
                }
            }
            result += local * fil;
            fil *= c.transmittance();
            if f.conserve_energy {
                fil *= (Rgb::WHITE - amount).map(|x| x.min(1.0));
            }
            trans = fil.grey().abs().min(1.0);
        }
        self.light_caches[self.depth - 1] = light_cache;

        let mut out_t = 0.0f32;
        let mut tir = false;
        if trans > settings.adc_bailout {
            let tw = weight * fil.max_abs();
            if let Some(tf) = top_finish {
                let (col, was_tir, fade) =
                    self.transmit(ray, at.kind, at.hit, p, (top_normal, n), at.level, tw, stack, tf);
                tir = was_tir;
                if tir {
                    result += fade * col.rgb;
                } else {
                    result += fade * col.rgb * fil;
                    out_t = fade.grey() * col.t * trans;
                }
            }
        }

        for r in reflections.iter().flatten() {
            if tir && (r.normal - top_normal).abs().max_element() <= 1e-10 {
                continue;
            }
            let col = self.reflect(ray, p, r.normal, n, at.level, r.weight, stack, &r.irid);
            let col = if r.exponent != 1.0 {
                col.map(|x| x.max(0.0).powf(1.0 / r.exponent))
            } else {
                col
            };
            result += r.amount * col;
        }
        TraceColour { rgb: result, t: out_t }
    }

    /// Reflection amount of a layer and the weight of its reflected ray.
    fn reflectivity(
        &self,
        f: &Finish,
        cos_i: f64,
        pigment: Rgb,
        interior: usize,
        stack: &InteriorStack,
        w: f32,
    ) -> (Rgb, f32) {
        let (min, max) = (f.reflection_min, f.reflection_max);
        let mut r;
        let weight;
        if f.fresnel {
            let n = self.fresnel_ior(interior, stack);
            let c = cos_i;
            let s = n * n + c * c - 1.0;
            if s > 0.0 {
                let g = s.sqrt();
                let fr = 0.5 * (g - c).powi(2) / (g + c).powi(2)
                    * (1.0 + (c * (g + c) - 1.0).powi(2) / (c * (g - c) + 1.0).powi(2));
                let fr = fr.clamp(0.0, 1.0) as f32;
                r = max * fr + min * (1.0 - fr);
            } else {
                r = max;
            }
            weight = w * r.max_channel();
        } else {
            let x = 1.0 - cos_i;
            let ff = if f.reflection_falloff == 1.0 {
                x
            } else {
                x.powf(f.reflection_falloff as f64)
            } as f32;
            r = if ff.abs() < 1e-10 {
                min
            } else if (ff - 1.0).abs() < 1e-10 {
                max
            } else {
                max * ff + min * (1.0 - ff)
            };
            weight = w * max.max_channel().max(min.max_channel());
        }
        if f.reflection_metallic != 0.0 {
            r = metallic_tint(r, f.reflection_metallic, pigment, cos_i);
        }
        (r, weight)
    }

    /// The relative index of refraction the Fresnel reflection uses (POV-Ray's
    /// `ComputeRelativeIOR`, which differs from the refraction stack logic).
    fn fresnel_ior(&self, interior: usize, stack: &InteriorStack) -> f64 {
        let iors = &self.prepared.interiors;
        let atm = self.scene.settings.ior as f64;
        let ior = iors[interior].ior as f64;
        match stack.top() {
            None => ior / atm,
            Some(_) if stack.contains(interior) && stack.depth() == 1 => atm / ior,
            Some(top) if stack.contains(interior) => iors[top].ior as f64 / ior,
            Some(top) => ior / iors[top].ior as f64,
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn reflect(
        &mut self,
        ray: &Ray,
        p: DVec3,
        nl: DVec3,
        raw: DVec3,
        level: u32,
        weight: f32,
        stack: &InteriorStack,
        irid: &rovray_scene::Irid,
    ) -> Rgb {
        let d = ray.direction;
        let mut r = d - nl * (2.0 * d.dot(nl));
        if r.dot(raw) < 0.0 {
            r = if r.dot(nl) < 0.0 {
                d - raw * (2.0 * d.dot(raw))
            } else {
                r - raw * (2.0 * r.dot(raw))
            };
        }
        let refl = Ray::new(p, r.normalize());
        self.stats.reflected += 1;
        let col = self.trace(&refl, RayKind::Reflection, level, weight, stack, false).rgb;
        if irid.amount > 0.0 {
            let s = &self.scene.settings;
            return col * lighting::irid_factor(irid, s.irid_wavelength, s.noise_generator, refl.direction, d, nl, p);
        }
        col
    }

    /// Transmission through the surface: the traced colour, whether total
    /// internal reflection happened, and the interior fade factor.
    #[allow(clippy::too_many_arguments)]
    fn transmit(
        &mut self,
        ray: &Ray,
        kind: RayKind,
        hit: &Hit,
        p: DVec3,
        (n, raw): (DVec3, DVec3),
        level: u32,
        weight: f32,
        stack: &InteriorStack,
        top_finish: &Finish,
    ) -> (TraceColour, bool, Rgb) {
        let iors = &self.prepared.interiors;
        let mat = &self.prepared.materials[self.prepared.leaves[hit.leaf as usize].material as usize];
        let id = mat.interior;
        let atm = self.scene.settings.ior as f64;
        let ior = iors[id].ior as f64;
        let mut next = *stack;
        let mut fade = Rgb::splat(iors[id].old_refraction);
        let disp = iors[id].dispersion as f64;
        let mut bands = iors[id].dispersion_samples;
        // Relative index of refraction and dispersion across the surface.
        let (rel, rel_disp) = match stack.top() {
            None => {
                next.push(id);
                (atm / ior, 1.0 / disp)
            }
            Some(top) if top == id => {
                fade *= interior_fade(&iors[id], hit.t);
                next.pop();
                match next.top() {
                    None => (ior / atm, disp),
                    Some(t) => {
                        bands = bands.max(iors[t].dispersion_samples);
                        (ior / iors[t].ior as f64, disp / iors[t].dispersion as f64)
                    }
                }
            }
            Some(_) if stack.contains(id) => {
                fade *= interior_fade(&iors[id], hit.t);
                next.remove(id);
                (1.0, 1.0)
            }
            Some(top) => {
                let r = (iors[top].ior as f64 / ior, iors[top].dispersion as f64 / disp);
                next.push(id);
                r
            }
        };
        self.stats.transmitted += 1;
        if (rel - 1.0).abs() < 1e-10 && (rel_disp - 1.0).abs() < 1e-10 {
            let through = Ray::new(p, ray.direction);
            return (self.trace(&through, kind, level, weight, &next, true), false, fade);
        }
        let refraction = Refraction {
            ray,
            kind,
            p,
            n,
            raw,
            level,
            weight,
            stack,
            next: &next,
            irid: &top_finish.irid,
        };
        if (rel_disp - 1.0).abs() < 1e-10 {
            let (c, tir) = self.refract(&refraction, rel);
            return (c, tir, fade);
        }
        if let Some(band) = self.band {
            let (c, tir) = self.refract(&refraction, band.ior(rel, rel_disp));
            return (c, tir, fade);
        }
        // One refraction per band, weighted by the band's hue; the rays
        // below stay in their band.
        let mut sum = Rgb::BLACK;
        for i in 0..bands {
            let band = dispersion::SpectralBand::new(i, bands);
            self.band = Some(band);
            let (c, _) = self.refract(&refraction, band.ior(rel, rel_disp));
            let [r, g, b] = band.hue();
            sum += c.rgb * Rgb::new(r, g, b);
        }
        self.band = None;
        let rgb = sum / bands as f32;
        (TraceColour { rgb, t: 0.0 }, false, fade)
    }

    /// A ray refracted by relative index `rel` (Heckbert's method), or the
    /// reflection when the refraction is total internal reflection.
    fn refract(&mut self, r: &Refraction, rel: f64) -> (TraceColour, bool) {
        let d = r.ray.direction;
        let c = -d.dot(r.n);
        let t = 1.0 + rel * rel * (c * c - 1.0);
        if t < 0.0 {
            let col = self.reflect(r.ray, r.p, r.n, r.raw, r.level, r.weight, r.stack, r.irid);
            return (TraceColour { rgb: col, t: 0.0 }, true);
        }
        let dir = d * rel + r.n * (rel * c - t.sqrt());
        let refr = Ray::new(r.p, dir);
        (self.trace(&refr, r.kind, r.level, r.weight, r.next, false), false)
    }
}

/// What a refraction at one surface point needs besides its index.
struct Refraction<'r> {
    ray: &'r Ray,
    kind: RayKind,
    p: DVec3,
    /// The (perturbed) normal facing the ray.
    n: DVec3,
    /// The unperturbed normal facing the ray (total internal reflection
    /// is kept on its side of the surface).
    raw: DVec3,
    level: u32,
    weight: f32,
    stack: &'r InteriorStack,
    next: &'r InteriorStack,
    irid: &'r rovray_scene::Irid,
}

/// Attenuation of light travelling `t` inside an interior.
fn interior_fade(i: &rovray_scene::Interior, t: f64) -> Rgb {
    if i.fade_distance.abs() <= 1e-10 {
        return Rgb::WHITE;
    }
    let fc = i.fade_colour;
    if i.fade_power >= 1000.0 {
        let k = t / i.fade_distance as f64;
        Rgb::new(
            (-(1.0 - fc.r as f64) * k).exp() as f32,
            (-(1.0 - fc.g as f64) * k).exp() as f32,
            (-(1.0 - fc.b as f64) * k).exp() as f32,
        )
    } else {
        let k = (1.0 + (t / i.fade_distance as f64).powf(i.fade_power as f64)) as f32;
        fc + (Rgb::WHITE - fc) / k
    }
}
