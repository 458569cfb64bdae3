//! rovray's ray-tracing core: renders a scene IR into a float image, in
//! independent 32×32 blocks on rayon's thread pool (so the result does not
//! depend on the number of threads), and writes it as PNG, PPM or OpenEXR.

mod aa;
mod bvh;
mod camera;
mod chi2;
mod focal_blur;
mod fractal;
mod function;
mod image_map;
mod interior;
mod intersect;
mod jitter;
mod mesh_camera;
mod noise;
mod normal;
mod object_pattern;
pub mod output;
mod pattern;
mod pigment;
mod polysolv;
mod prepare;
pub mod probe;
#[cfg(test)]
mod properties;
mod ray;
mod services;
mod shapes;
mod tiling;
mod trace;
mod warps;

pub use aa::Antialias;
pub use output::{Curve, Encoding, Format};
pub use services::Services;
pub use trace::RayStats;

use camera::CameraRays;
use prepare::PreparedScene;
use rayon::prelude::*;
use rovray_scene::{Rgb, Scene};
use std::collections::HashMap;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use trace::{TraceColour, Tracer};

/// POV-Ray's render block size.
pub const BLOCK: u32 = 32;

/// One pixel of the float image: premultiplied colour and transmittance.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Pixel {
    /// Colour in the scene's working space, unclipped.
    pub rgb: Rgb,
    /// 1 − alpha.
    pub t: f32,
}

/// A rendered image, rows top to bottom.
#[derive(Clone, Debug, PartialEq)]
pub struct Image {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// `width × height` pixels.
    pub pixels: Vec<Pixel>,
}

/// Settings of one render.
#[derive(Clone, Debug)]
pub struct RenderOptions {
    /// Image width.
    pub width: u32,
    /// Image height.
    pub height: u32,
    /// Keep background transparency (`+UA`).
    pub alpha: bool,
    /// Anti-aliasing, if on.
    pub antialias: Option<Antialias>,
}

/// The outcome of a render.
pub struct Rendered {
    /// The image.
    pub image: Image,
    /// Rays traced.
    pub stats: RayStats,
    /// Time spent setting the scene up for tracing (bounding trees,
    /// mesh trees, textures), before the first ray: what the render
    /// phase's rays per second leave out.
    pub setup: std::time::Duration,
}

impl From<TraceColour> for Pixel {
    fn from(c: TraceColour) -> Self {
        Pixel { rgb: c.rgb, t: c.t }
    }
}

/// Renders `scene`; `progress(done, total)` is called as blocks finish.
pub fn render(scene: &Scene, opts: &RenderOptions, progress: &(dyn Fn(usize, usize) + Sync)) -> Rendered {
    match render_resumable(scene, opts, progress, &RenderControl::default()) {
        Ok(r) => r,
        Err(_) => unreachable!("a render without a stop flag is never interrupted"),
    }
}

/// What lets a render stop early (Ctrl-C) and continue later (`+C`).
#[derive(Default)]
pub struct RenderControl<'a> {
    /// Set to stop: blocks not yet started are skipped.
    pub stop: Option<&'a AtomicBool>,
    /// Blocks finished by an earlier, interrupted render of the same scene
    /// and options, by block index (row-major over the image's blocks);
    /// they are taken as they are instead of being rendered again.
    pub finished: HashMap<u32, Vec<Pixel>>,
}

/// A render stopped before the end: the blocks finished so far, which
/// [`RenderControl::finished`] takes to complete it later.
pub struct Interrupted {
    /// Finished blocks by index.
    pub finished: HashMap<u32, Vec<Pixel>>,
    /// Blocks in the image.
    pub total: usize,
}

/// [`render`] under `control`: stops when its flag is set, and reuses the
/// blocks an interrupted render finished. Scenes with isosurfaces, whose
/// blocks depend on the ones before, reuse none (they render afresh).
pub fn render_resumable(
    scene: &Scene,
    opts: &RenderOptions,
    progress: &(dyn Fn(usize, usize) + Sync),
    control: &RenderControl,
) -> Result<Rendered, Interrupted> {
    normal::start_render();
    let setup_started = std::time::Instant::now();
    let prepared = PreparedScene::new(scene);
    let setup = setup_started.elapsed();
    let (w, h) = (opts.width, opts.height);
    let bx = w.div_ceil(BLOCK);
    let by = h.div_ceil(BLOCK);
    let total = (bx * by) as usize;
    let done = AtomicUsize::new(0);
    let cam = CameraRays::new(&scene.camera, &prepared.patterns, w, h);
    let blur = focal_blur::Blur::new(&scene.camera);
    let working = scene.settings.assumed_gamma.map_or(Curve::Neutral, Curve::power);
    let blocks: Vec<(u32, u32)> = (0..by).flat_map(|j| (0..bx).map(move |i| (i, j))).collect();
    let render_block = |&(i, j): &(u32, u32), start: shapes::IsoCache| {
        shapes::start_block(start);
        let mut tracer = Tracer::new(&prepared, scene, opts.alpha);
        let x0 = i * BLOCK;
        let y0 = j * BLOCK;
        let x1 = (x0 + BLOCK).min(w);
        let y1 = (y0 + BLOCK).min(h);
        let origin_stack = cam
            .single_origin()
            .then(|| tracer.containing_interiors(scene.camera.location));
        let mut sample = |x: f64, y: f64| {
            if let Some(blur) = &blur {
                // Lens rays start at different points: their interiors are found one by one.
                return blur.sample(
                    x,
                    y,
                    |x, y, n| cam.blurred_ray(blur, x, y, n),
                    |ray| {
                        let stack = tracer.containing_interiors(ray.origin);
                        tracer.trace_camera_ray(ray, &stack)
                    },
                );
            }
            if let Some(mesh) = &scene.camera.mesh {
                return mesh_camera::sample(
                    mesh,
                    |n| cam.mesh_ray(mesh, x, y, n),
                    |ray| {
                        let stack = tracer.containing_interiors(ray.origin);
                        tracer.trace_camera_ray(ray, &stack)
                    },
                );
            }
            // Where the projection sends no ray the sample is transparent black.
            let Some(ray) = cam.ray(x, y) else {
                return TraceColour {
                    rgb: Rgb::BLACK,
                    t: 1.0,
                };
            };
            let stack = origin_stack.unwrap_or_else(|| tracer.containing_interiors(ray.origin));
            tracer.trace_camera_ray(&ray, &stack)
        };
        let px: Vec<Pixel> = match &opts.antialias {
            None => (y0..y1)
                .flat_map(|y| (x0..x1).map(move |x| (x, y)))
                .map(|(x, y)| sample(x as f64, y as f64).into())
                .collect(),
            Some(aa) => {
                let rect = aa::BlockRect {
                    left: x0 as i32,
                    top: y0 as i32,
                    width: (x1 - x0) as i32,
                    height: (y1 - y0) as i32,
                };
                aa::render_block(aa, working, rect, &mut sample)
                    .into_iter()
                    .map(Pixel::from)
                    .collect()
            }
        };
        let n = done.fetch_add(1, Ordering::Relaxed) + 1;
        progress(n.min(total), total);
        (px, tracer.stats, shapes::end_block())
    };
    let reuse = !prepared.order_dependent;
    let stopped = || control.stop.is_some_and(|f| f.load(Ordering::Relaxed));
    let outcomes: Vec<Option<(Vec<Pixel>, RayStats, shapes::BlockCache)>> = blocks
        .par_iter()
        .enumerate()
        .map(|(k, b)| {
            let earlier = control
                .finished
                .get(&(k as u32))
                .filter(|px| reuse && px.len() == block_len(*b, w, h));
            if let Some(px) = earlier {
                let n = done.fetch_add(1, Ordering::Relaxed) + 1;
                progress(n.min(total), total);
                return Some((px.clone(), RayStats::default(), shapes::BlockCache::default()));
            }
            (!stopped()).then(|| render_block(b, shapes::IsoCache::default()))
        })
        .collect();
    if outcomes.iter().any(Option::is_none) {
        let finished = outcomes
            .into_iter()
            .enumerate()
            .filter(|_| reuse)
            .filter_map(|(k, o)| o.map(|(px, _, _)| (k as u32, px)))
            .collect();
        return Err(Interrupted { finished, total });
    }
    let mut results: Vec<(Vec<Pixel>, RayStats, shapes::BlockCache)> = outcomes.into_iter().flatten().collect();
    // Isosurfaces carry a cache from ray to ray that changes what is drawn,
    // and POV-Ray renders with one thread carry it from block to block. A
    // block's first cache lookup is the only one the incoming cache can
    // change: blocks whose lookup would have gone otherwise are rendered
    // again, in order, from the cache their predecessor left.
    if prepared.order_dependent {
        let mut incoming = shapes::IsoCache::default();
        for (k, b) in blocks.iter().enumerate() {
            if results[k].2.differs_from(&incoming) {
                results[k] = render_block(b, incoming);
            }
            incoming = results[k].2.after(incoming);
        }
    }
    let mut image = Image {
        width: w,
        height: h,
        pixels: vec![Pixel::default(); (w * h) as usize],
    };
    let mut stats = RayStats::default();
    for (&(i, j), (px, s, _)) in blocks.iter().zip(&results) {
        stats.add(s);
        let x0 = i * BLOCK;
        let y0 = j * BLOCK;
        let bw = (x0 + BLOCK).min(w) - x0;
        for (k, p) in px.iter().enumerate() {
            let x = x0 + k as u32 % bw;
            let y = y0 + k as u32 / bw;
            image.pixels[(y * w + x) as usize] = *p;
        }
    }
    Ok(Rendered { image, stats, setup })
}

/// Pixels in block `(i, j)` of a `w × h` image.
fn block_len((i, j): (u32, u32), w: u32, h: u32) -> usize {
    let bw = ((i + 1) * BLOCK).min(w) - i * BLOCK;
    let bh = ((j + 1) * BLOCK).min(h) - j * BLOCK;
    (bw * bh) as usize
}
