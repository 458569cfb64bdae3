//! From POV-Ray options to the front end's and the renderer's settings, in
//! one place so the command and the conformance harness agree.

use crate::options::Options;
use rovray_render::{Antialias, RenderOptions};
use rovray_sdl::ParseOptions;
use std::path::{Path, PathBuf};

/// POV-Ray's include folder on Debian.
pub const SYSTEM_INCLUDE: &str = "/usr/share/povray-3.7/include";

/// Front-end settings: Library_Path is the scene's folder, the configured
/// paths, then the system include folder.
pub fn parse_options(o: &Options, input: &Path) -> ParseOptions {
    let mut library_paths = Vec::new();
    if let Some(dir) = input.parent() {
        library_paths.push(if dir.as_os_str().is_empty() {
            PathBuf::from(".")
        } else {
            dir.to_path_buf()
        });
    }
    library_paths.extend(o.library_paths.iter().cloned());
    let sys = PathBuf::from(SYSTEM_INCLUDE);
    if sys.is_dir() && !library_paths.contains(&sys) {
        library_paths.push(sys);
    }
    let frame = o.frames.0 as f64;
    ParseOptions {
        library_paths,
        working_dir: PathBuf::from("."),
        width: o.width,
        height: o.height,
        clock: o.clock.unwrap_or(0.0),
        clock_on: o.clock.is_some(),
        frames: (if o.frames.1 > o.frames.0 { frame } else { 0.0 }, 0.0, 0.0),
        clocks: (0.0, 0.0, 0.0),
        declares: o.declares.clone(),
        version: o.version.map(|v| (v * 100.0 + 0.5) as u32),
        limits: o.limits.clone(),
        io_policy: o.io_policy.clone(),
        services: Some(rovray_sdl::Services(std::rc::Rc::new(rovray_render::Services::new()))),
    }
}

/// Renderer settings from the image and anti-aliasing options.
pub fn render_options(o: &Options) -> RenderOptions {
    let antialias = o.antialias.then(|| Antialias {
        method: if o.aa_method == 2 { 2 } else { 1 },
        threshold: o.aa_threshold.clamp(0.0, 1.0) as f32,
        depth: o.aa_depth.clamp(1, 9),
        jitter: if o.jitter { o.jitter_amount.clamp(0.0, 1.0) } else { 0.0 },
        gamma: o.aa_gamma as f32,
    });
    RenderOptions {
        width: o.width,
        height: o.height,
        alpha: o.alpha,
        antialias,
    }
}
