//! The light a surface point receives from each light source, as POV-Ray
//! 3.7 computes it: the light ray (point, parallel and cylinder lights),
//! spot and cylinder cones, distance fading, shadow rays filtered by
//! transparent objects, `projected_through`, and area lights (hierarchical
//! corner sampling, jitter, circular and oriented grids, area
//! illumination), then diffuse, phong and specular terms.

use super::{interior_fade, metallic_tint, Tracer};
use crate::interior::InteriorStack;
use crate::intersect::{closest_item_hit, CachedBlocker};
use crate::pigment;
use crate::prepare::PreparedScene;
use crate::ray::{Ray, RayKind};
use glam::DVec3;
use rovray_scene::{AreaLight, Finish, Irid, LightKind, LightSource, Rgb, Texture, Turbulence};

/// Shadow rays ignore hits this close to either end.
const SHADOW_TOLERANCE: f64 = 1e-3;
/// Nearest hit of a `projected_through` object that counts.
const PROJECTION_MIN_DEPTH: f64 = 1e-4;

/// Transparent surfaces one shadow ray passes at most: far beyond any real
/// scene, it stops rays that degenerate geometry would keep busy for ever.
const MAX_SHADOW_SURFACES: u32 = 10_000;
/// Area-light corners differing by more than this are refined.
const AREA_THRESHOLD: f32 = 0.1;

/// What one texture layer looks like at the shaded point.
pub(super) struct LayerShading<'f> {
    /// The layer's finish.
    pub finish: &'f Finish,
    /// Pigment colour.
    pub colour: Rgb,
    /// Opacity of the layer.
    pub opacity: f32,
    /// Shaded point.
    pub point: DVec3,
    /// The layer's (perturbed) normal, facing the viewer.
    pub normal: DVec3,
    /// Viewing ray direction.
    pub view: DVec3,
    /// The object is lit from both sides.
    pub double_illuminate: bool,
    /// The scene's `irid_wavelength`.
    pub irid_wavelength: Rgb,
    /// The scene's noise generator (iridescence turbulence).
    pub noise_generator: u8,
}

/// Direction from `p` towards the light (unit) and the distance used for
/// the shadow ray and fading, for a light moved by `offset` (area sample).
pub(super) fn light_ray(light: &LightSource, p: DVec3, offset: DVec3) -> (DVec3, f64) {
    let c = light.position + offset;
    let (mut l, mut dist) = if light.kind == LightKind::Cylinder {
        let l = (c - light.point_at).normalize();
        (l, (c - p).dot(l))
    } else {
        let v = c - p;
        let d = v.length();
        (v / d, d)
    };
    if light.parallel {
        if light.area.is_none() {
            dist *= -light.direction.dot(l);
            l = -light.direction;
        } else {
            let v = (c - light.point_at).normalize();
            dist *= v.dot(l);
            l = v;
        }
    }
    (l, dist)
}

/// Hermite step from 0 at `lo` to 1 at `hi`.
fn smoothstep(lo: f64, hi: f64, x: f64) -> f64 {
    if x < lo {
        0.0
    } else if x >= hi {
        1.0
    } else {
        let u = (x - lo) / (hi - lo);
        (3.0 - 2.0 * u) * u * u
    }
}

/// Spot or cylinder cone and distance fading for a point `p` reached by
/// the light ray `(l, dist)`.
pub(super) fn attenuation(light: &LightSource, p: DVec3, l: DVec3, dist: f64) -> f64 {
    let mut a = 1.0;
    match light.kind {
        LightKind::Spot => {
            let mut c = l.dot(light.direction);
            if dist > 0.0 {
                c = -c;
            }
            if c <= 0.0 {
                return 0.0;
            }
            a = c.powf(light.tightness);
            if light.radius > 0.0 && c < light.radius {
                a *= smoothstep(light.falloff, light.radius, c);
            }
        }
        LightKind::Cylinder => {
            let v = p - light.position;
            let k = v.dot(light.direction);
            if k <= 0.0 {
                return 0.0;
            }
            let q = (v - light.direction * k).length();
            if q >= light.falloff {
                return 0.0;
            }
            let w = 1.0 - q / light.falloff;
            a = w.powf(light.tightness);
            if light.radius > 0.0 && q > light.radius {
                a *= smoothstep(0.0, 1.0 - light.radius / light.falloff, w);
            }
        }
        LightKind::Point | LightKind::Fill => {}
    }
    if a > 0.0 && light.fade_power > 0.0 && light.fade_distance.abs() > 1e-10 {
        a *= 2.0 / (1.0 + (dist / light.fade_distance).powf(light.fade_power));
    }
    a
}

/// The area axes, turned to face the point when `orient` is on.
fn area_axes(area: &AreaLight, l: DVec3) -> (DVec3, DVec3) {
    if !area.orient {
        return (area.axis1, area.axis2);
    }
    let k = if (l.z.abs() - 1.0).abs() < 0.01 {
        DVec3::Y
    } else {
        DVec3::Z
    };
    let size = area.axis1.length();
    let a1 = l.cross(k).normalize() * size;
    let a2 = l.cross(a1).normalize() * size;
    (a1, a2)
}

/// Offset of grid point `(ju, jv)` (possibly jittered) from the centre.
fn area_offset(area: &AreaLight, a1: DVec3, a2: DVec3, ju: f64, jv: f64) -> DVec3 {
    let (n1, n2) = (area.size1 as f64, area.size2 as f64);
    if area.circular {
        let u = ju / (n1 - 1.0) - 0.5 + 0.001;
        let v = jv / (n2 - 1.0) - 0.5 + 0.001;
        let s = u.abs().max(v.abs()) / (u * u + v * v).sqrt();
        return a1 * (u * s) + a2 * (v * s);
    }
    let mut o = DVec3::ZERO;
    if area.size1 > 1 {
        o += a1 * (ju / (n1 - 1.0) - 0.5);
    }
    if area.size2 > 1 {
        o += a2 * (jv / (n2 - 1.0) - 0.5);
    }
    o
}

/// Whether two corner colours differ enough to refine between them.
fn differ(a: Rgb, b: Rgb) -> bool {
    (a.r - b.r).abs() + (a.g - b.g).abs() + (a.b - b.b).abs() > AREA_THRESHOLD
}

/// A rectangle of the area-light grid, inclusive.
#[derive(Clone, Copy)]
struct GridRect {
    u1: u32,
    v1: u32,
    u2: u32,
    v2: u32,
}

impl Tracer<'_> {
    /// The next number of the tracer's uniform random sequence (POV-Ray's
    /// per-thread generator: it advances before it reads).
    pub(super) fn random(&mut self) -> f64 {
        let table = crate::noise::random_table();
        self.random_index = (self.random_index + 1) % table.len();
        table[self.random_index]
    }

    /// The contribution of light `index` to one texture layer; `cache`
    /// holds each light's shadowed colour at this intersection, shared by
    /// all layers.
    pub(super) fn light_contribution(
        &mut self,
        index: usize,
        light: &LightSource,
        s: &LayerShading,
        stack: &InteriorStack,
        cache: &mut [Option<Rgb>],
    ) -> Rgb {
        let p = s.point;
        let (l, dist) = light_ray(light, p, DVec3::ZERO);
        let full_area = light.area_illumination && light.area.is_some();
        let mut lc = if full_area {
            light.colour
        } else {
            light.colour * attenuation(light, p, l, dist) as f32
        };
        if lc.is_near_zero(1e-10) {
            return Rgb::BLACK;
        }
        let cos = s.normal.dot(l);
        let mut backside = false;
        if !s.double_illuminate && !light.area_illumination && cos < 1e-10 {
            if s.finish.diffuse_back != 0.0 {
                backside = true;
            } else {
                return Rgb::BLACK;
            }
        }
        if light.casts_shadows() {
            lc = match cache[index] {
                Some(c) => c,
                None => {
                    let c = self.light_shadow(index, light, p, l, dist, lc, stack);
                    cache[index] = Some(c);
                    c
                }
            };
        }
        if lc.is_near_zero(1e-10) {
            return Rgb::BLACK;
        }
        if full_area {
            return self.full_area_light(light, lc, s);
        }
        shade(light, s, lc, l, cos, backside, &mut self.crand_state)
    }

    /// `area_illumination`: every sample of the grid shaded on its own with
    /// an equal share of the (shadowed) light.
    fn full_area_light(&mut self, light: &LightSource, lc: Rgb, s: &LayerShading) -> Rgb {
        let area = light.area.as_ref().expect("area light");
        let share = lc / (area.size1 * area.size2) as f32;
        let (lc0, _) = light_ray(light, s.point, DVec3::ZERO);
        let (a1, a2) = area_axes(area, lc0);
        let mut sum = Rgb::BLACK;
        for v in 0..area.size2 {
            for u in 0..area.size1 {
                let (mut ju, mut jv) = (u as f64, v as f64);
                if area.jitter {
                    ju += self.random() - 0.5;
                    jv += self.random() - 0.5;
                }
                let offset = area_offset(area, a1, a2, ju, jv);
                let (l, dist) = light_ray(light, s.point, offset);
                let ls = share * attenuation(light, s.point, l, dist) as f32;
                if ls.is_near_zero(1e-10) {
                    continue;
                }
                let cos = s.normal.dot(l);
                let mut backside = false;
                if !s.double_illuminate && cos < 1e-10 {
                    if s.finish.diffuse_back != 0.0 {
                        backside = true;
                    } else {
                        continue;
                    }
                }
                sum += shade(light, s, ls, l, cos, backside, &mut self.crand_state);
            }
        }
        sum
    }

    /// The light of light `index` reaching a media sample at `h` (after
    /// attenuation and shadows) and the direction to it, or None.
    pub(super) fn light_at(&mut self, index: usize, h: DVec3, stack: &InteriorStack) -> Option<(Rgb, DVec3)> {
        let scene = self.scene;
        let light = &scene.lights[index];
        let (l, dist) = light_ray(light, h, DVec3::ZERO);
        let lc = light.colour * attenuation(light, h, l, dist) as f32;
        if lc.is_near_zero(1e-10) {
            return None;
        }
        let lc = if light.casts_shadows() {
            self.light_shadow(index, light, h, l, dist, lc, stack)
        } else {
            lc
        };
        (!lc.is_near_zero(1e-10)).then_some((lc, l))
    }

    /// The light colour `lc` after the shadow test along the centre ray
    /// `(l, dist)`, or over the area grid.
    #[allow(clippy::too_many_arguments)]
    fn light_shadow(
        &mut self,
        index: usize,
        light: &LightSource,
        p: DVec3,
        l: DVec3,
        dist: f64,
        lc: Rgb,
        stack: &InteriorStack,
    ) -> Rgb {
        let Some(area) = &light.area else {
            return self.point_shadow(index, light, p, l, dist, lc, stack);
        };
        let (a1, a2) = area_axes(area, l);
        let n = (area.size1 * area.size2) as usize;
        let mut grid = std::mem::take(&mut self.area_grid);
        grid.clear();
        grid.resize(n, None);
        let rect = GridRect {
            u1: 0,
            v1: 0,
            u2: area.size1 - 1,
            v2: area.size2 - 1,
        };
        let ctx = AreaContext {
            index,
            light,
            area,
            a1,
            a2,
            p,
            lc,
        };
        let c = self.area_rect(&ctx, rect, 0, stack, &mut grid);
        self.area_grid = grid;
        c
    }

    /// The mean light of a grid rectangle: its four corners, or its four
    /// quadrants when it is still subdivided.
    fn area_rect(
        &mut self,
        ctx: &AreaContext,
        r: GridRect,
        level: u32,
        stack: &InteriorStack,
        grid: &mut [Option<Rgb>],
    ) -> Rgb {
        let mut c = [Rgb::BLACK; 4];
        for (i, (u, v)) in [(r.u1, r.v1), (r.u2, r.v1), (r.u1, r.v2), (r.u2, r.v2)]
            .into_iter()
            .enumerate()
        {
            let slot = (u * ctx.area.size2 + v) as usize;
            c[i] = match grid[slot] {
                // POV-Ray marks an empty slot by a negative red.
                Some(col) if col.r >= 0.0 => col,
                _ => {
                    let (mut ju, mut jv) = (u as f64, v as f64);
                    if ctx.area.jitter {
                        ju += self.random() - 0.5;
                        jv += self.random() - 0.5;
                    }
                    let offset = area_offset(ctx.area, ctx.a1, ctx.a2, ju, jv);
                    let (l, dist) = light_ray(ctx.light, ctx.p, offset);
                    let col = self.point_shadow(ctx.index, ctx.light, ctx.p, l, dist, ctx.lc, stack);
                    grid[slot] = Some(col);
                    col
                }
            };
        }
        let big = r.u2 - r.u1 > 1 || r.v2 - r.v1 > 1;
        let uneven = differ(c[0], c[1]) || differ(c[1], c[3]) || differ(c[3], c[2]) || differ(c[2], c[0]);
        if big && (level < ctx.area.adaptive || uneven) {
            let mu = (r.u1 + r.u2) as f64 / 2.0;
            let mv = (r.v1 + r.v2) as f64 / 2.0;
            let (ul, uh) = (mu.floor() as u32, mu.ceil() as u32);
            let (vl, vh) = (mv.floor() as u32, mv.ceil() as u32);
            let quads = [
                GridRect {
                    u1: r.u1,
                    v1: r.v1,
                    u2: ul,
                    v2: vl,
                },
                GridRect {
                    u1: uh,
                    v1: r.v1,
                    u2: r.u2,
                    v2: vl,
                },
                GridRect {
                    u1: r.u1,
                    v1: vh,
                    u2: ul,
                    v2: r.v2,
                },
                GridRect {
                    u1: uh,
                    v1: vh,
                    u2: r.u2,
                    v2: r.v2,
                },
            ];
            for (i, q) in quads.into_iter().enumerate() {
                c[i] = self.area_rect(ctx, q, level + 1, stack, grid);
            }
        }
        (c[0] + c[1] + c[2] + c[3]) * 0.25
    }

    /// The light colour after one shadow ray: `projected_through` first,
    /// then every blocker between the point and the light.
    #[allow(clippy::too_many_arguments)]
    fn point_shadow(
        &mut self,
        index: usize,
        light: &LightSource,
        p: DVec3,
        l: DVec3,
        dist: f64,
        lc: Rgb,
        stack: &InteriorStack,
    ) -> Rgb {
        // A light at an infinite or undefined distance lights nothing.
        if !dist.is_finite() {
            return Rgb::BLACK;
        }
        let mut limit = dist - SHADOW_TOLERANCE;
        if let Some(node) = &self.prepared.projections[index] {
            let ray = Ray::new(p, l);
            let t =
                crate::intersect::nearest_hit_of(self.prepared, node, &ray, PROJECTION_MIN_DEPTH, &mut self.scratch);
            match t {
                Some(t) if t < dist => limit = t - 0.001,
                _ => return Rgb::BLACK,
            }
            if light.kind == LightKind::Fill {
                return lc;
            }
        }
        let level = usize::from(self.depth > 1);
        let mut passed_over = None;
        if let Some(item) = self.shadow_cache.get(index).and_then(|c| c[level]) {
            let ray = Ray::new(p, l);
            let range = (super::MIN_ISECT_DEPTH, limit);
            match crate::intersect::cached_blocker(self.prepared, item, &ray, range, &mut self.scratch) {
                CachedBlocker::Blocks => return Rgb::BLACK,
                CachedBlocker::Clear => passed_over = Some(item),
                CachedBlocker::Unknown => {}
            }
        }
        let attenuated = light.media_attenuation && light.media_interaction;
        let fogged = attenuated && !self.scene.fogs.is_empty();
        let atmos = attenuated && !self.prepared.atmosphere.is_empty();
        let cache = (index, level, passed_over);
        self.shadow_filter(p, l, limit, dist, lc, stack, (fogged, atmos), cache)
    }

    /// The atmosphere's media over `[0, depth]` of a shadow ray.
    fn shadow_atmosphere(&mut self, ray: &Ray, depth: f64, colour: &mut Rgb, inside: &InteriorStack) {
        let medias = self.take_atmosphere();
        let mut t = 0.0;
        self.compute_media(&medias, ray, depth, colour, &mut t, true, inside);
        self.atmosphere = medias;
    }

    /// The media of the interiors a shadow ray runs through, up to `depth`.
    fn shadow_interior_media(&mut self, ray: &Ray, depth: f64, colour: &mut Rgb, inside: &InteriorStack) {
        if inside.depth() == 0 || !inside.is_hollow(&self.prepared.interior_hollow) {
            return;
        }
        let medias = self.interior_media(inside);
        if !medias.is_empty() {
            let mut t = 0.0;
            self.compute_media(&medias, ray, depth, colour, &mut t, true, inside);
        }
        self.give_back_media(medias);
    }

    /// The light colour arriving at `p` along the shadow ray towards the
    /// light `dist` away (blockers counted up to `limit`): stopped by
    /// opaque objects, filtered by transparent ones, and dimmed by fog
    /// along hollow stretches by fog and the atmosphere's media when the
    /// light is attenuated by them (`fogged`, `atmos`); interior media dim
    /// it always. `cache` is the light's shadow cache slot and the item its
    /// test found clear along this ray.
    #[allow(clippy::too_many_arguments)]
    fn shadow_filter(
        &mut self,
        p: DVec3,
        l: DVec3,
        limit: f64,
        dist: f64,
        lc: Rgb,
        stack: &InteriorStack,
        (fogged, atmos): (bool, bool),
        cache: (usize, usize, Option<u32>),
    ) -> Rgb {
        let (light_index, level, mut passed_over) = cache;
        let prepared = self.prepared;
        let mut transparent_seen = false;
        let mut colour = lc;
        let mut origin = p;
        let mut remaining = limit;
        let mut to_light = dist;
        let mut inside = *stack;
        let mut surfaces = 0;
        loop {
            let ray = Ray::new(origin, l);
            self.stats.shadow += 1;
            let range = (SHADOW_TOLERANCE, remaining);
            let found = closest_item_hit(prepared, &ray, RayKind::Shadow, range, passed_over, &mut self.scratch);
            // Only the first ray starts where the cache test's did.
            passed_over = None;
            let Some((hit, item)) = found else {
                if to_light > SHADOW_TOLERANCE && inside.is_hollow(&prepared.interior_hollow) {
                    if atmos {
                        self.shadow_atmosphere(&ray, to_light, &mut colour, &inside);
                    }
                    if fogged {
                        colour *= self.fog_transmittance(&ray, to_light);
                    }
                }
                return colour;
            };
            let mat = &prepared.materials[prepared.leaves[hit.leaf as usize].material as usize];
            if mat.opaque {
                if !transparent_seen {
                    if let Some(c) = self.shadow_cache.get_mut(light_index) {
                        c[level] = Some(item);
                    }
                }
                return Rgb::BLACK;
            }
            transparent_seen = true;
            let q = ray.at(hit.t);
            let interior = &prepared.interiors[mat.interior];
            let leaf = &prepared.leaves[hit.leaf as usize];
            let caustics = (interior.caustics != 0.0).then(|| {
                // The surface normal (outward, inverse objects flipped),
                // turned to face the shadow ray's origin, as POV-Ray does.
                let mut raw = hit.normal(prepared, q);
                if leaf.inverse {
                    raw = -raw;
                }
                if raw.dot(l) > 0.0 {
                    raw = -raw;
                }
                Caustics {
                    raw_normal: raw,
                    light: l,
                    power: 45.0 * interior.caustics as f64,
                }
            });
            let caustics = caustics.as_ref();
            let mut warps = Vec::new();
            colour *= match super::mesh_triangle_textures(leaf, &hit, q, false) {
                Some(super::MeshTextures::One(t)) => texture_filter(prepared, t, q, caustics, &mut warps),
                Some(super::MeshTextures::Three(list)) => list.iter().fold(Rgb::BLACK, |acc, (t, w)| {
                    acc + texture_filter(prepared, t, q, caustics, &mut warps) * *w
                }),
                None => texture_filter(prepared, &mat.texture, q, caustics, &mut warps),
            };
            self.shadow_interior_media(&ray, hit.t, &mut colour, &inside);
            if !colour.is_near_zero(1e-10) && inside.is_hollow(&prepared.interior_hollow) {
                if atmos {
                    self.shadow_atmosphere(&ray, hit.t, &mut colour, &inside);
                }
                if fogged {
                    colour *= self.fog_transmittance(&ray, hit.t);
                }
            }
            if inside.contains(mat.interior) {
                if interior.fade_power > 0.0 && interior.fade_distance.abs() > 1e-10 {
                    colour *= interior_fade(interior, hit.t);
                }
                inside.remove(mat.interior);
            } else {
                inside.push(mat.interior);
            }
            // Degenerate geometry (coordinates so large that the step
            // rounds away, shapes that report a hit everywhere) would keep
            // the ray meeting surfaces for ever: call it blocked.
            surfaces += 1;
            self.shadow_budget = self.shadow_budget.saturating_sub(1);
            if colour.is_near_zero(1e-10) || q == origin || surfaces > MAX_SHADOW_SURFACES || self.shadow_budget == 0 {
                return Rgb::BLACK;
            }
            origin = q;
            remaining -= hit.t;
            to_light -= hit.t;
        }
    }
}

/// An interior's faked caustics at a shadow ray's hit: each layer lets
/// `1 + |N·L|^power` times the light through, N its perturbed normal.
struct Caustics {
    raw_normal: DVec3,
    light: DVec3,
    power: f64,
}

/// How much light a texture lets through at pattern point `q` (the
/// product over its layers; texture maps blend their entries' filters).
/// `warps` holds the enclosing texture maps' patterns (for normals).
fn texture_filter<'t>(
    prepared: &PreparedScene,
    texture: &'t Texture,
    q: DVec3,
    caustics: Option<&Caustics>,
    warps: &mut Vec<&'t rovray_scene::Pattern>,
) -> Rgb {
    let patterns = &prepared.patterns;
    if let Some(map) = &texture.map {
        let entries = &map.entries.entries;
        warps.push(&map.pattern);
        let filter = if map.average {
            let q = crate::pattern::warp_point(&map.pattern, q);
            let mut sum = Rgb::BLACK;
            let mut total = 0.0f32;
            for (w, t) in entries {
                sum += texture_filter(prepared, t, q, caustics, warps) * *w;
                total += *w;
            }
            sum / total
        } else {
            let (v, q) = crate::pattern::value(patterns, &map.pattern, q);
            let (prev, cur, f) = pigment::search(&map.entries, v);
            let c = texture_filter(prepared, &entries[cur].1, q, caustics, warps);
            if prev == cur {
                c
            } else {
                let c2 = texture_filter(prepared, &entries[prev].1, q, caustics, warps);
                c * f + c2 * (1.0 - f)
            }
        };
        warps.pop();
        return filter;
    }
    let mut colour = Rgb::WHITE;
    for layer in &texture.layers {
        let c = pigment::evaluate(patterns, &layer.pigment, q);
        colour *= c.transmittance();
        if let Some(k) = caustics {
            let n = match &layer.normal {
                Some(bumps) => crate::normal::perturb_warped(patterns, bumps, q, k.raw_normal, warps),
                None => k.raw_normal,
            };
            colour *= (1.0 + n.dot(k.light).abs().powf(k.power)) as f32;
        }
    }
    colour
}

/// POV-Ray's `POV_rand`: a linear congruential step of `state`, as a
/// fraction of 2³² − 1 (0 to 1).
fn pov_rand(state: &mut u32) -> f64 {
    *state = state.wrapping_mul(1_812_433_253).wrapping_add(12_345);
    *state as f64 / u32::MAX as f64
}

/// The fixed inputs of one area-light shadow evaluation.
struct AreaContext<'l> {
    index: usize,
    light: &'l LightSource,
    area: &'l AreaLight,
    a1: DVec3,
    a2: DVec3,
    p: DVec3,
    lc: Rgb,
}

/// Diffuse, phong and specular light `lc` arriving along `l`
/// (`cos = N·l`); fill lights and back sides get no highlights.
/// `crand` is the tracer's generator for `crand` darkening.
fn shade(light: &LightSource, s: &LayerShading, lc: Rgb, l: DVec3, cos: f64, backside: bool, crand: &mut u32) -> Rgb {
    let f = s.finish;
    let (n, d, c) = (s.normal, s.view, s.colour);
    let mut sum = Rgb::BLACK;
    let kd = if backside { f.diffuse_back } else { f.diffuse };
    if kd > 0.0 {
        let ca = cos.abs();
        let i = if f.brilliance == 1.0 {
            ca
        } else {
            ca.powf(f.brilliance as f64)
        };
        let mut k = i * (kd as f64 * s.opacity as f64);
        if f.crand > 0.0 {
            k -= pov_rand(crand) * f.crand as f64;
        }
        sum += c * (k as f32) * lc;
    }
    if light.kind != LightKind::Fill && !backside {
        if f.phong > 0.0 {
            let r = d - n * (2.0 * d.dot(n));
            let cr = r.dot(l);
            if cr > 0.0 {
                let i = if f.phong_size < 60.0 || cr > 0.0008 {
                    f.phong as f64 * cr.powf(f.phong_size as f64)
                } else {
                    0.0
                };
                sum += metallic_tint(lc, f.metallic, c, cos) * i as f32;
            }
        }
        if f.specular > 0.0 {
            let h = (l - d) * 0.5;
            let hl = h.length();
            if hl > 0.0 {
                let ch = h.dot(n) / hl;
                if ch > 0.0 {
                    let i = f.specular as f64 * ch.powf(f.roughness_exponent as f64);
                    sum += metallic_tint(lc, f.metallic, c, cos) * i as f32;
                }
            }
        }
    }
    if f.irid.amount > 0.0 {
        sum *= irid_factor(&f.irid, s.irid_wavelength, s.noise_generator, l, d, n, s.point);
    }
    sum
}

/// Thin-film interference: per channel `1 + amount·cos(φ/λ)` with the
/// phase from the film thickness (varied by turbulence) and the angles of
/// the light direction `l` and the eye direction to the normal.
pub(super) fn irid_factor(irid: &Irid, wavelengths: Rgb, gen: u8, l: DVec3, eye: DVec3, n: DVec3, p: DVec3) -> Rgb {
    let mut thickness = irid.thickness as f64;
    if irid.turbulence != 0.0 {
        let t = Turbulence {
            amount: DVec3::ONE,
            octaves: 5,
            omega: 0.5,
            lambda: 2.0,
        };
        let noise = 2.0 * crate::noise::turbulence(p, &t, gen) - 1.0;
        thickness *= 1.0 + noise * irid.turbulence as f64;
    }
    let phase = 2.0 * std::f64::consts::PI * thickness * (n.dot(l).abs() + n.dot(eye).abs());
    let k = |w: f32| (1.0 + irid.amount as f64 * (phase / w as f64).cos()) as f32;
    Rgb::new(k(wavelengths.r), k(wavelengths.g), k(wavelengths.b))
}

#[cfg(test)]
mod tests {
    use super::*;
    use rovray_scene::Span;

    fn light(kind: LightKind) -> LightSource {
        let mut l = LightSource::point(DVec3::new(0.0, 0.0, -10.0), Rgb::WHITE, Span::default());
        l.kind = kind;
        l.point_at = DVec3::ZERO;
        l.finish();
        l
    }

    #[test]
    fn fade_doubles_at_the_light_and_is_one_at_fade_distance() {
        let mut l = light(LightKind::Point);
        l.fade_distance = 5.0;
        l.fade_power = 2.0;
        let p = DVec3::ZERO;
        let (dir, dist) = light_ray(&l, p, DVec3::ZERO);
        assert!((attenuation(&l, p, dir, dist) - 0.4).abs() < 1e-12);
        l.fade_distance = 10.0;
        assert!((attenuation(&l, p, dir, dist) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn spot_cone_edges() {
        let mut l = light(LightKind::Spot);
        l.radius = 10f64.to_radians().cos();
        l.falloff = 20f64.to_radians().cos();
        let at = |deg: f64| {
            let p = DVec3::new(10.0 * deg.to_radians().tan(), 0.0, 0.0);
            let (dir, dist) = light_ray(&l, p, DVec3::ZERO);
            attenuation(&l, p, dir, dist)
        };
        assert_eq!(at(5.0), 1.0);
        assert_eq!(at(25.0), 0.0);
        let mid = at(15.0);
        assert!(mid > 0.0 && mid < 1.0, "{mid}");
    }

    #[test]
    fn parallel_light_uses_distance_to_its_plane() {
        let mut l = light(LightKind::Point);
        l.parallel = true;
        let p = DVec3::new(3.0, 0.0, 0.0);
        let (dir, dist) = light_ray(&l, p, DVec3::ZERO);
        assert_eq!(dir, DVec3::new(0.0, 0.0, -1.0));
        assert!((dist - 10.0).abs() < 1e-12);
    }

    #[test]
    fn cylinder_light_is_zero_outside_its_radius() {
        let mut l = light(LightKind::Cylinder);
        l.radius = 0.75;
        l.falloff = 1.0;
        l.parallel = true;
        let inside = DVec3::new(0.5, 0.0, 0.0);
        let (d, dist) = light_ray(&l, inside, DVec3::ZERO);
        assert_eq!(attenuation(&l, inside, d, dist), 1.0);
        let edge = DVec3::new(0.9, 0.0, 0.0);
        let (d, dist) = light_ray(&l, edge, DVec3::ZERO);
        assert!((attenuation(&l, edge, d, dist) - 0.352).abs() < 1e-9);
        let out = DVec3::new(1.1, 0.0, 0.0);
        let (d, dist) = light_ray(&l, out, DVec3::ZERO);
        assert_eq!(attenuation(&l, out, d, dist), 0.0);
    }

    #[test]
    fn circular_grid_corners_lie_on_the_disc() {
        let area = AreaLight {
            axis1: DVec3::X * 2.0,
            axis2: DVec3::Y * 2.0,
            size1: 3,
            size2: 3,
            jitter: false,
            adaptive: 100,
            circular: true,
            orient: false,
        };
        let o = area_offset(&area, area.axis1, area.axis2, 0.0, 0.0);
        assert!(
            (o.length() - 2f64.sqrt() * 0.499 * 2.0 / 2f64.sqrt()).abs() < 1e-9,
            "{o}"
        );
    }
}

#[cfg(test)]
mod crand_tests {
    #[test]
    fn pov_rand_follows_povrays_generator() {
        let mut state = 0u32;
        let first = super::pov_rand(&mut state);
        assert_eq!(state, 12_345);
        assert!((first - 12_345.0 / 4_294_967_295.0).abs() < 1e-18);
        let second = super::pov_rand(&mut state);
        assert_eq!(state, 12_345u32.wrapping_mul(1_812_433_253).wrapping_add(12_345));
        assert!((0.0..=1.0).contains(&second));
    }
}
