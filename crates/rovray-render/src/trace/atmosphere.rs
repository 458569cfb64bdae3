//! What lies along and beyond a ray: the sky (sky_sphere layers over the
//! background), rainbows and fog, with POV-Ray 3.7's formulas and its
//! legacy (< 3.7) sky rule.

use super::{TraceColour, Tracer};
use crate::pigment;
use crate::ray::Ray;
use glam::DVec3;
use rovray_scene::{Behaviour, Fog, FogKind, Rgb, Rgbft, Scene};

/// The depth POV-Ray gives a ray that hits nothing.
pub(super) const MISS_DEPTH: f64 = 2e10;

/// The background as the sky computation sees it, and the constant sky
/// colours used when there is no sky sphere.
pub(super) struct Background {
    /// Background colour after POV-Ray's parse-time adjustment.
    colour: Rgbft,
    /// Sky colour of rays that keep the background's alpha.
    plain_alpha: TraceColour,
    /// Sky colour of rays that do not (no `+UA`, or reflected rays).
    plain_opaque: TraceColour,
}

impl Background {
    /// Prepares the background of `scene`; `alpha` is `+UA`.
    pub(super) fn new(scene: &Scene, alpha: bool) -> Self {
        let bg = scene.background;
        let colour = if scene.version.has(Behaviour::ModernSky) {
            if alpha {
                bg
            } else {
                let k = 1.0 - bg.t;
                Rgbft::new(bg.r * k, bg.g * k, bg.b * k, 0.0, 0.0)
            }
        } else {
            Rgbft::new(bg.r, bg.g, bg.b, 0.0, if alpha { 1.0 } else { 0.0 })
        };
        let mut b = Background {
            colour,
            plain_alpha: TraceColour::default(),
            plain_opaque: TraceColour::default(),
        };
        let modern = scene.version.has(Behaviour::ModernSky);
        b.plain_alpha = b.composite(Rgb::BLACK, Rgb::WHITE, true, modern);
        b.plain_opaque = b.composite(Rgb::BLACK, Rgb::WHITE, false, modern);
        b
    }

    /// The background under sky layers that gave `col` and let `fil` through.
    fn composite(&self, mut col: Rgb, mut fil: Rgb, alpha: bool, modern: bool) -> TraceColour {
        if !modern {
            if alpha {
                return TraceColour {
                    rgb: Rgb::BLACK,
                    t: 1.0,
                };
            }
            return TraceColour {
                rgb: self.colour.rgb(),
                t: 0.0,
            };
        }
        let mut b = self.colour;
        if !alpha {
            b.f = 0.0;
            b.t = 0.0;
        }
        col += b.rgb() * (1.0 - b.f - b.t) * fil;
        fil *= b.transmittance();
        TraceColour {
            rgb: col,
            t: fil.grey().abs().min(1.0),
        }
    }
}

impl Tracer<'_> {
    /// The colour of a ray that hits nothing; `alpha`: the ray keeps the
    /// background's transparency (`+UA`, and not inside a reflection).
    pub(super) fn sky_colour(&self, dir: DVec3, alpha: bool) -> TraceColour {
        let bg = &self.background;
        let Some(sky) = &self.scene.sky_sphere else {
            return if alpha { bg.plain_alpha } else { bg.plain_opaque };
        };
        let patterns = &self.prepared.patterns;
        let p = sky.transform.as_ref().map_or(dir, |t| t.inverse_point(dir));
        if self.modern_sky {
            let mut col = Rgb::BLACK;
            let mut fil = Rgb::WHITE;
            for layer in sky.pigments.iter().rev() {
                let c = pigment::evaluate(patterns, layer, p);
                col += c.rgb() * (1.0 - c.f - c.t) * fil * sky.emission;
                fil *= c.transmittance();
            }
            return bg.composite(col, fil, alpha, true);
        }
        if alpha {
            return TraceColour {
                rgb: Rgb::BLACK,
                t: 1.0,
            };
        }
        let mut col = Rgb::BLACK;
        let mut f = Rgbft::new(1.0, 1.0, 1.0, 1.0, 1.0);
        let mut trans = 1.0f32;
        for layer in sky.pigments.iter().rev() {
            let c = pigment::evaluate(patterns, layer, p);
            col += c.rgb() * (trans * (1.0 - c.f - c.t));
            f = Rgbft::new(f.r * c.r, f.g * c.g, f.b * c.b, f.f * c.f, f.t * c.t);
            trans = f.f.abs() + f.t.abs();
        }
        col *= sky.emission;
        TraceColour {
            rgb: col + bg.colour.rgb() * f.transmittance(),
            t: 0.0,
        }
    }

    /// Rainbows seen along a hollow ray that went `depth` far.
    pub(super) fn apply_rainbows(&mut self, ray: &Ray, depth: f64, colour: &mut TraceColour) {
        let d = ray.direction;
        let mut sum = Rgb::BLACK;
        let mut tf = 1.0f32;
        let mut n = 0;
        for r in &self.scene.rainbows {
            if r.distance == 0.0 || r.width == 0.0 || r.colours.entries.is_empty() {
                continue;
            }
            let x = d.dot(r.right);
            let mut y = d.dot(r.up);
            let l = (x * x + y * y).sqrt();
            if l > 0.0 {
                y /= l;
            }
            let ang = y.clamp(-1.0, 1.0).acos().abs();
            if ang > r.arc_angle {
                continue;
            }
            let c = d.dot(r.antisolar);
            if c < 0.0 {
                continue;
            }
            let mut index = (c.clamp(-1.0, 1.0).acos() - r.angle) / r.width;
            if r.jitter > 0.0 {
                index += (2.0 * self.random() - 1.0) * r.jitter;
            }
            if !(0.0..=1.0 - 1e-10).contains(&index) {
                continue;
            }
            let cr = pigment::lookup(&r.colours, index as f32, |c| *c);
            let fade = if r.falloff_width > 0.0 && ang > r.falloff_angle {
                let t = (ang - r.falloff_angle) / r.falloff_width;
                (3.0 - 2.0 * t) * t * t
            } else {
                0.0
            };
            let k = ((-depth / r.distance).exp() as f32).max(fade as f32 * (1.0 - cr.t) + cr.t);
            let ki = 1.0 - k;
            let f = cr.f * ki;
            sum += colour.rgb * k * (Rgb::splat(1.0 - f) + cr.rgb() * f) + cr.rgb() * ki;
            tf *= k * cr.t;
            n += 1;
        }
        if n > 0 {
            colour.rgb = sum / n as f32;
            colour.t *= tf;
        }
    }

    /// Fog along a hollow ray from `ray.origin` that went `depth` far.
    pub(super) fn apply_fogs(&self, ray: &Ray, depth: f64, colour: &mut TraceColour) {
        let (att, added) = self.fogs_along(ray, depth, true);
        colour.rgb = added + att * colour.rgb;
        colour.t *= att.grey();
    }

    /// How much light the fogs let through along a shadow-ray segment
    /// (lights with `media_attenuation`).
    pub(super) fn fog_transmittance(&self, ray: &Ray, depth: f64) -> Rgb {
        self.fogs_along(ray, depth, false).0
    }

    /// The fogs' combined attenuation and (if `scatter`) added colour.
    fn fogs_along(&self, ray: &Ray, depth: f64, scatter: bool) -> (Rgb, Rgb) {
        let mut att_total = Rgb::WHITE;
        let mut added = Rgb::BLACK;
        for fog in &self.scene.fogs {
            if fog.distance.abs() <= 1e-10 {
                continue;
            }
            let att = (self.fog_attenuation(fog, ray, depth) as f32).max(fog.colour.t);
            let c = fog.colour;
            att_total *= (Rgb::splat(1.0 - c.f) + c.rgb() * c.f) * att;
            if scatter {
                added += c.rgb() * (1.0 - att);
            }
        }
        (att_total, added)
    }

    /// How much light one fog lets through over `depth`.
    fn fog_attenuation(&self, fog: &Fog, ray: &Ray, depth: f64) -> f64 {
        let rho = match fog.kind {
            FogKind::Constant => 1.0,
            FogKind::Ground { offset, alt } => {
                let y1 = ray.origin.dot(fog.up);
                let y2 = ray.at(depth).dot(fog.up);
                let s = (y1 - offset) / alt;
                let e = (y2 - offset) / alt;
                if s <= 0.0 && e <= 0.0 {
                    1.0
                } else if s <= 0.0 {
                    (e.atan() - s) / (e - s)
                } else if e <= 0.0 {
                    (s.atan() - e) / (s - e)
                } else if (s - e).abs() > 1e-10 {
                    (s.atan() - e.atan()) / (s - e)
                } else {
                    1.0 / (s * s + 1.0)
                }
            }
        };
        let mut width = depth;
        if let Some(turb) = &fog.turbulence {
            let mid = match fog.kind {
                FogKind::Constant => ray.at(depth / 2.0),
                FogKind::Ground { .. } => (ray.origin + ray.at(depth)) * 0.5,
            };
            let p = mid * turb.amount;
            let k = (-width / fog.distance).exp();
            let noise = crate::noise::turbulence(p, turb, self.prepared.patterns.noise_generator);
            width *= 1.0 - k * (noise * fog.turb_depth as f64).min(1.0);
        }
        (-width * rho / fog.distance).exp()
    }
}
