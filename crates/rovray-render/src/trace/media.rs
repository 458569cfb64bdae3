//! Participating media along a ray segment as POV-Ray 3.7.0 integrates
//! them: the segment is split into lit and unlit intervals (spot and
//! cylinder cones), each sampled adaptively (method 3, with POV-Ray's
//! sub-sample spacing) or regularly with a variance test (methods 1 and
//! 2); samples add emission and in-scattered light from every light, and
//! the intervals' optical depths dim what lies behind.

use super::Tracer;
use crate::interior::InteriorStack;
use crate::ray::Ray;
use glam::DVec3;
use rovray_scene::{LightKind, Media, Pigment, Rgb};

/// A media with what its samples need precomputed.
#[derive(Clone, Debug)]
pub struct MediaInfo {
    /// The settings.
    pub media: Media,
    extinction: Rgb,
    use_extinction: bool,
    use_scattering: bool,
    /// Variance thresholds of methods 1 and 2 (index: samples − 1).
    thresholds: Vec<f64>,
}

impl MediaInfo {
    /// Prepares a media.
    pub fn new(m: &Media) -> Self {
        let extinction = m.absorption + m.scattering * m.extinction as f32;
        let nonzero = |c: Rgb| c.r != 0.0 || c.g != 0.0 || c.b != 0.0;
        let max = m.samples.1;
        let thresholds = if max > 1 {
            let t = crate::chi2::chi_square_inverse((max - 1) as f64, m.confidence);
            let t = if t > 0.0 { m.variance / t } else { m.variance * 1e-10 };
            (0..max)
                .map(|i| t * crate::chi2::chi_square_inverse((i + 1) as f64, m.confidence))
                .collect()
        } else {
            vec![0.0]
        };
        MediaInfo {
            media: m.clone(),
            extinction,
            use_extinction: nonzero(m.absorption) || nonzero(m.scattering),
            use_scattering: nonzero(m.scattering),
            thresholds,
        }
    }
}

/// One interval of the segment being integrated.
struct Interval {
    lit: bool,
    s0: f64,
    ds: f64,
    samples: usize,
    od: Rgb,
    te: Rgb,
    te2: Rgb,
}

/// The lists one media integration fills, kept by the tracer for the next
/// (integrations nest through shadow rays, so it keeps several).
#[derive(Default)]
pub(super) struct MediaBuffers {
    lights: Vec<LitStretch>,
    stretches: Vec<(bool, f64, f64)>,
    intervals: Vec<Interval>,
    starts: Vec<f64>,
    ends: Vec<f64>,
}

/// A light's stretch of the segment.
struct LitStretch {
    light: usize,
    s0: f64,
    s1: f64,
}

/// What every sample of one integration shares.
struct Pass<'m> {
    medias: &'m [&'m MediaInfo],
    origin: DVec3,
    dir: DVec3,
    shadow: bool,
    use_scattering: bool,
    lights: Vec<LitStretch>,
    stack: InteriorStack,
}

/// e^(−c) per channel.
fn exp_neg(c: Rgb) -> Rgb {
    Rgb::new(
        (-c.r as f64).exp() as f32,
        (-c.g as f64).exp() as f32,
        (-c.b as f64).exp() as f32,
    )
}

fn scale(c: Rgb, k: f64) -> Rgb {
    Rgb::new(
        (c.r as f64 * k) as f32,
        (c.g as f64 * k) as f32,
        (c.b as f64 * k) as f32,
    )
}

/// The colour distance of the adaptive sampling.
fn distance(a: Rgb, b: Rgb) -> f64 {
    (a.r - b.r).abs() as f64 + (a.g - b.g).abs() as f64 + (a.b - b.b).abs() as f64
}

/// The scattering phase for the cosine `alpha` between the light and
/// view directions, averaged over every media of the list.
fn phase(medias: &[&MediaInfo], alpha: f64) -> f64 {
    let mut k = 0.0;
    for m in medias {
        k += match m.media.scattering_type {
            2 => 0.576655375 * (1.0 + 9.0 * ((1.0 + alpha) / 2.0).powi(8)),
            3 => 0.495714547 * (1.0 + 50.0 * ((1.0 + alpha) / 2.0).powi(32)),
            4 => 0.799372013 * (1.0 + alpha * alpha),
            5 => {
                let g = m.media.eccentricity;
                (1.0 - g * g) / (1.0 + g * g - 2.0 * g * alpha).powf(1.5)
            }
            _ => 1.0,
        };
    }
    k / medias.len() as f64
}

/// The stretch of the ray inside a spotlight's or cylinder light's beam.
fn beam_interval(light: &rovray_scene::LightSource, o: DVec3, d: DVec3) -> Option<(f64, f64)> {
    let v1 = o - light.position;
    let dir = light.direction;
    let k1 = d.dot(dir);
    let k2 = v1.dot(dir);
    if k1 <= 0.0 && k2 < 0.0 {
        return None;
    }
    let k3 = v1.dot(d);
    let k4 = v1.dot(v1);
    if light.kind == LightKind::Cylinder {
        let a = 1.0 - k1 * k1;
        let b = k3 - k1 * k2;
        let c = k4 - k2 * k2 - light.falloff * light.falloff;
        let disc = b * b - a * c;
        if disc <= 1e-10 {
            return None;
        }
        let s = disc.sqrt();
        let (mut t1, mut t2) = ((-b + s) / a, (-b - s) / a);
        if t1 > t2 {
            std::mem::swap(&mut t1, &mut t2);
        }
        let (l1, l2) = (k2 + t1 * k1, k2 + t2 * k1);
        if l1 <= 0.0 && l2 <= 0.0 {
            return None;
        }
        if l1 <= 0.0 {
            t1 = 0.0;
        }
        if l2 <= 0.0 {
            t2 = (1e7 - k2) / k1;
        }
        return Some((t1, t2));
    }
    let cos = light.falloff;
    let m = 1.0 / (cos * cos);
    let l = v1.length();
    let in_cone = l > 1e-10 && k2 / l >= cos;
    let a = 1.0 - k1 * k1 * m;
    let b = k3 - k1 * k2 * m;
    let c = k4 - k2 * k2 * m;
    if a != 0.0 {
        let disc = b * b - a * c;
        if disc > 1e-10 {
            let s = disc.sqrt();
            let (mut t1, mut t2) = ((-b + s) / a, (-b - s) / a);
            if t1 > t2 {
                std::mem::swap(&mut t1, &mut t2);
            }
            let (l1, l2) = (k2 + t1 * k1, k2 + t2 * k1);
            return match (l1 <= 0.0, l2 <= 0.0) {
                (true, true) => None,
                (true, false) => Some(if in_cone {
                    (0.0, if t2 > 0.0 { t2 } else { 1e7 })
                } else {
                    (t2, 1e7)
                }),
                (false, true) => Some(if in_cone { (0.0, t1) } else { (t1, 1e7) }),
                (false, false) => Some((t1, t2)),
            };
        }
        if disc > -1e-10 {
            let t = -b / a;
            return Some(if in_cone { (0.0, t) } else { (t, 1e7) });
        }
        return None;
    }
    in_cone.then(|| (0.0, -c / b))
}

impl<'a> Tracer<'a> {
    /// The next number of the media's own random sequence.
    fn media_random(&mut self) -> f64 {
        let table = crate::noise::random_table();
        self.media_random_index = (self.media_random_index + 1) % table.len();
        table[self.media_random_index]
    }

    /// The media of the interiors on `stack`, in list order (in a list
    /// from the tracer's pool; hand it back with [`Tracer::give_back_media`]).
    pub(super) fn interior_media(&mut self, stack: &InteriorStack) -> Vec<&'a MediaInfo> {
        let prepared = self.prepared;
        let mut list = self.media_lists.pop().unwrap_or_default();
        list.extend(
            stack
                .ids()
                .iter()
                .flat_map(|&i| prepared.interior_media[i as usize].iter()),
        );
        list
    }

    /// Returns a list [`Tracer::interior_media`] gave out to the pool.
    pub(super) fn give_back_media(&mut self, mut list: Vec<&'a MediaInfo>) {
        list.clear();
        self.media_lists.push(list);
    }

    /// Integrates `medias` over `[0, depth]` of `ray`, changing `colour`
    /// (the light arriving from the segment's end) and `transmit`. Shadow
    /// rays only lose light.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn compute_media(
        &mut self,
        medias: &[&MediaInfo],
        ray: &Ray,
        depth: f64,
        colour: &mut Rgb,
        transmit: &mut f32,
        shadow: bool,
        stack: &InteriorStack,
    ) {
        let Some(&first) = medias.first() else { return };
        let mut imedia = first;
        let mut aa_threshold = f64::INFINITY;
        let mut use_ext = false;
        let mut use_sc = false;
        let mut all_const_light = shadow;
        for m in medias {
            if m.media.intervals > imedia.media.intervals {
                imedia = m;
            }
            aa_threshold = aa_threshold.min(m.media.aa_threshold);
            use_ext |= m.use_extinction;
            use_sc |= m.use_scattering;
            if let Some(head) = m.media.densities.first() {
                all_const_light &= matches!(head, Pigment::Solid(_));
            }
        }
        if shadow && !use_ext {
            return;
        }
        let mut buffers = self.media_buffers.pop().unwrap_or_default();
        let mut lights = std::mem::take(&mut buffers.lights);
        lights.clear();
        if !shadow {
            for (i, l) in self.scene.lights.iter().enumerate() {
                // Light-group lights are not matched to the media of their
                // group's objects: media scatter the global lights only.
                if !l.media_interaction || l.kind == LightKind::Fill || l.group != 0 {
                    continue;
                }
                let span = match l.kind {
                    LightKind::Spot | LightKind::Cylinder => beam_interval(l, ray.origin, ray.direction),
                    _ => Some((0.0, depth)),
                };
                if let Some((t1, t2)) = span {
                    if t1 < depth && t2 > 1e-3 {
                        lights.push(LitStretch {
                            light: i,
                            s0: t1.max(0.0),
                            s1: t2.min(depth),
                        });
                    }
                }
            }
        }
        lit_intervals(&lights, depth, &mut buffers);
        sample_intervals(&buffers.stretches, imedia, &mut buffers.intervals);
        let mut intervals = std::mem::take(&mut buffers.intervals);
        let mut pass = Pass {
            medias,
            origin: ray.origin,
            dir: ray.direction,
            shadow,
            use_scattering: use_sc,
            lights,
            stack: *stack,
        };
        if imedia.media.method == 3 && !all_const_light {
            for iv in &mut intervals {
                self.adaptive(&mut pass, iv, imedia, aa_threshold);
            }
        } else {
            self.regular(&mut pass, &mut intervals, imedia, all_const_light);
        }
        let mut od = Rgb::BLACK;
        let mut te = Rgb::BLACK;
        for iv in &intervals {
            let n = 1.0 / iv.samples as f64;
            te += scale(iv.te, n) * exp_neg(od);
            od += scale(iv.od, n);
        }
        let t = exp_neg(od);
        *colour = *colour * t + te;
        *transmit *= t.grey();
        buffers.lights = pass.lights;
        buffers.intervals = intervals;
        self.media_buffers.push(buffers);
    }

    /// Method 3: `N` samples spread over the interval (up to N/(N+1) of it)
    /// and refined recursively where neighbours differ.
    fn adaptive(&mut self, pass: &mut Pass, iv: &mut Interval, imedia: &MediaInfo, aa_threshold: f64) {
        let m = &imedia.media;
        let n = ((m.samples.0 as f64 / 2.0) as usize + 1).max(2);
        let dd = 1.0 / (n + 1) as f64;
        let jitter = m.jitter;
        let mut t = 0.0;
        let r = self.media_random();
        let (mut c0, mut o0) = self.sample(pass, iv, t + dd * jitter * (r - 0.5), 3);
        let mut te = Rgb::BLACK;
        let mut od = Rgb::BLACK;
        t += dd;
        for _ in 1..=n {
            let r = self.media_random();
            let (c1, o1) = self.sample(pass, iv, t + dd * jitter * (r - 0.5), 3);
            let (res, odres) = self.refine(
                pass,
                iv,
                (t - dd, t),
                (c0, c1),
                (o0, o1),
                m.aa_level - 1,
                jitter,
                aa_threshold,
            );
            te += res * exp_neg(scale(od, 1.0 / n as f64));
            od += odres;
            c0 = c1;
            o0 = o1;
            t += dd;
        }
        iv.samples = n;
        iv.te = te;
        iv.od = od;
    }

    #[allow(clippy::too_many_arguments)]
    fn refine(
        &mut self,
        pass: &mut Pass,
        iv: &mut Interval,
        (a, b): (f64, f64),
        (ca, cb): (Rgb, Rgb),
        (oa, ob): (Rgb, Rgb),
        depth: i32,
        jitter: f64,
        aa_threshold: f64,
    ) -> (Rgb, Rgb) {
        let mid = (a + b) / 2.0;
        let r = self.media_random();
        let (cm, om) = self.sample(pass, iv, mid + jitter * (b - a) * (r - 0.5), 3);
        if depth <= 0 {
            return (scale(ca + cm + cb, 1.0 / 3.0), scale(oa + om + ob, 1.0 / 3.0));
        }
        let third = |c: Rgb| scale(c, 1.0 / 3.0);
        let sixth = |c: Rgb| scale(c, 1.0 / 6.0);
        let (mut res, mut od);
        if distance(ca, cm) > aa_threshold {
            let (r, o) = self.refine(pass, iv, (a, mid), (ca, cm), (oa, om), depth - 1, jitter, aa_threshold);
            res = scale(r, 0.5);
            od = scale(o, 0.5);
        } else {
            res = third(ca) + sixth(cm);
            od = third(oa) + sixth(om);
        }
        if distance(cm, cb) > aa_threshold {
            let (r, o) = self.refine(pass, iv, (mid, b), (cm, cb), (om, ob), depth - 1, jitter, aa_threshold);
            res += scale(r, 0.5);
            od += scale(o, 0.5);
        } else {
            res += sixth(cm) + third(cb);
            od += sixth(om) + third(ob);
        }
        (res, od)
    }

    /// Methods 1 and 2 (and constant media on shadow rays): the minimum
    /// number of samples per interval, then more where the variance is high.
    fn regular(&mut self, pass: &mut Pass, intervals: &mut [Interval], imedia: &MediaInfo, all_const_light: bool) {
        let m = &imedia.media;
        let (min, max) = m.samples;
        for iv in intervals.iter_mut() {
            for j in 0..min {
                if m.method == 2 {
                    let d = (j as f64 + 0.5) / min as f64 + self.media_random() * m.jitter / min as f64;
                    self.sample(pass, iv, d, 2);
                } else {
                    let d = self.media_random();
                    self.sample(pass, iv, d, 1);
                }
                if all_const_light {
                    break;
                }
            }
        }
        if pass.shadow || max <= min {
            return;
        }
        for iv in intervals.iter_mut() {
            if iv.samples >= max {
                continue;
            }
            loop {
                let n = 1.0 / iv.samples as f64;
                let mean = scale(iv.te, n);
                let v = scale(scale(iv.te2, n) - mean * mean, n);
                let thr = imedia.thresholds[iv.samples - 1];
                if !(v.r as f64 >= thr || v.g as f64 >= thr || v.b as f64 >= thr) {
                    break;
                }
                let d = self.media_random();
                self.sample(pass, iv, d, 1);
                if iv.samples > max {
                    break;
                }
            }
        }
    }

    /// One sample at fraction `d0` of the interval: its emitted and
    /// in-scattered light (scaled by the interval length) and optical depth.
    fn sample(&mut self, pass: &mut Pass, iv: &mut Interval, d0: f64, method: u8) -> (Rgb, Rgb) {
        let x = d0 * iv.ds;
        let d1 = iv.s0 + x;
        let h = pass.origin + pass.dir * d1;
        let patterns = &self.prepared.patterns;
        let mut ext = Rgb::BLACK;
        let mut em = Rgb::BLACK;
        let mut sc = Rgb::BLACK;
        for m in pass.medias {
            let mut c = Rgb::WHITE;
            for density in &m.media.densities {
                c *= crate::pigment::evaluate(patterns, density, h).rgb();
            }
            ext += c * m.extinction;
            if !pass.shadow {
                em += c * m.media.emission;
                sc += c * m.media.scattering;
            }
        }
        let od = scale(ext, iv.ds);
        if method != 3 {
            iv.od += od;
        }
        if !pass.shadow && pass.use_scattering && iv.lit {
            for k in 0..pass.lights.len() {
                let stretch = &pass.lights[k];
                if stretch.s0 <= d1 && d1 <= stretch.s1 {
                    if let Some((lc, l)) = self.light_at(stretch.light, h, &pass.stack) {
                        let kp = phase(pass.medias, l.dot(pass.dir));
                        em += scale(sc, kp) * lc;
                    }
                }
            }
        }
        if method == 3 {
            em = scale(em, iv.ds);
        } else {
            let f = |e: f32| {
                let a = (-(e as f64) * x) as f32;
                ((a as f64).exp() as f32 as f64 * iv.ds) as f32
            };
            em *= Rgb::new(f(ext.r), f(ext.g), f(ext.b));
            iv.te += em;
            iv.te2 += em * em;
        }
        iv.samples += 1;
        (em, od)
    }
}

/// The lit and unlit stretches of `[0, depth]`, from the lights' stretches
/// (into `buffers.stretches`).
fn lit_intervals(lights: &[LitStretch], depth: f64, buffers: &mut MediaBuffers) {
    let MediaBuffers {
        stretches: out,
        starts: s0,
        ends: s1,
        ..
    } = buffers;
    out.clear();
    if lights.is_empty() {
        out.push((false, 0.0, depth));
        return;
    }
    s0.clear();
    s0.extend(lights.iter().map(|l| l.s0));
    s1.clear();
    s1.extend(lights.iter().map(|l| l.s1));
    s0.sort_by(f64::total_cmp);
    s1.sort_by(f64::total_cmp);
    if s0[0] > 0.0 {
        out.push((false, 0.0, s0[0]));
    }
    out.push((true, s0[0], s1[0]));
    for i in 1..s0.len() {
        let end = out.last().map_or(0.0, |l: &(bool, f64, f64)| l.2);
        if s0[i] > end {
            out.push((false, end, s0[i]));
            out.push((true, s0[i], s1[i]));
        } else if let Some(last) = out.last_mut() {
            last.2 = end.max(s1[i]);
        }
    }
    let end = out.last().map_or(0.0, |l| l.2);
    if end < depth {
        out.push((false, end, depth));
    }
}

/// The sampling intervals: each stretch split into equal pieces, lit
/// stretches getting the `ratio` share of the media's intervals (into
/// `out`).
fn sample_intervals(stretches: &[(bool, f64, f64)], imedia: &MediaInfo, out: &mut Vec<Interval>) {
    let m = &imedia.media;
    let count = stretches.len();
    let total = m.intervals.max(count);
    out.clear();
    let mut push = |lit: bool, s0: f64, s1: f64, n: usize| {
        let ds = (s1 - s0) / n as f64;
        for k in 0..n {
            out.push(Interval {
                lit,
                s0: s0 + ds * k as f64,
                ds,
                samples: 0,
                od: Rgb::BLACK,
                te: Rgb::BLACK,
                te2: Rgb::BLACK,
            });
        }
    };
    if count == 1 {
        let (lit, s0, s1) = stretches[0];
        let n = if !lit && m.densities.is_empty() { 1 } else { total };
        push(lit, s0, s1, n);
        return;
    }
    let sum: f64 = stretches
        .iter()
        .map(|s| if s.0 { m.ratio } else { 1.0 - m.ratio })
        .sum();
    let mut remaining = total;
    for (i, &(lit, s0, s1)) in stretches.iter().enumerate() {
        let w = if lit { m.ratio } else { 1.0 - m.ratio };
        let cap = remaining + i + 1 - count;
        let n = (((w / sum) * total as f64).floor() as usize + 1).min(cap);
        push(lit, s0, s1, n);
        remaining -= n;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn phases_match_povray_constants() {
        let mut m = Media::legacy();
        m.scattering_type = 4;
        let info = MediaInfo::new(&m);
        assert!((phase(&[&info], 0.0) - 0.799372013).abs() < 1e-12);
        m.scattering_type = 5;
        m.eccentricity = 0.0;
        let info = MediaInfo::new(&m);
        assert!((phase(&[&info], 0.3) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn lit_stretches_are_merged_and_gaps_filled() {
        let lights = vec![
            LitStretch {
                light: 0,
                s0: 2.0,
                s1: 4.0,
            },
            LitStretch {
                light: 1,
                s0: 3.0,
                s1: 6.0,
            },
        ];
        let mut buffers = MediaBuffers::default();
        lit_intervals(&lights, 10.0, &mut buffers);
        assert_eq!(
            buffers.stretches,
            vec![(false, 0.0, 2.0), (true, 2.0, 6.0), (false, 6.0, 10.0)]
        );
    }

    #[test]
    fn default_thresholds() {
        let mut m = Media::legacy();
        m.samples = (1, 8);
        let info = MediaInfo::new(&m);
        assert!((info.thresholds[6] - 7.8125e-3).abs() < 1e-9);
        assert!((info.thresholds[0] - 4.354e-5).abs() < 1e-7);
    }
}
