//! The render and check commands: options → parse → report → render
//! (interruptible, resumable) → atomic write → statistics.

use crate::EXIT_UNSUPPORTED;
use indicatif::{ProgressBar, ProgressStyle};
use rovray_cli::options::{Options, Output};
use rovray_cli::resume;
use rovray_cli::settings::{parse_options, render_options};
use rovray_render::{Encoding, Format, RenderControl};
use rovray_sdl::{Kind, ParseOutcome};
use signal_hook::consts::SIGINT;
use std::collections::HashMap;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::atomic::AtomicBool;
use std::sync::Arc;
use std::time::Instant;

/// Prints warnings and unsupported features; returns whether the scene can be rendered.
fn report(out: &ParseOutcome, show_warnings: bool) -> Result<(), ExitCode> {
    if show_warnings {
        for w in &out.warnings {
            eprint!("{}", w.render(&out.sources));
        }
    }
    match &out.result {
        Err(d) => {
            eprint!("{}", d.render(&out.sources));
            Err(ExitCode::from(if d.kind == Kind::Unsupported {
                EXIT_UNSUPPORTED
            } else {
                1
            }))
        }
        Ok(_) if !out.unsupported.is_empty() => {
            for d in &out.unsupported {
                eprint!("{}", d.render(&out.sources));
            }
            eprintln!(
                "rovray: the scene uses {} feature(s) rovray does not render yet; no image written",
                out.unsupported.len()
            );
            Err(ExitCode::from(EXIT_UNSUPPORTED))
        }
        Ok(_) => Ok(()),
    }
}

fn extension(f: Format) -> &'static str {
    match f {
        Format::Png => "png",
        Format::Ppm => "ppm",
        Format::Exr => "exr",
    }
}

/// `rovray [POV-Ray options]`.
pub fn render(args: &[String]) -> ExitCode {
    let o = match Options::from_args(args, true) {
        Ok(o) => o,
        Err(e) => {
            eprintln!("rovray: {e}");
            return ExitCode::from(1);
        }
    };
    let Some(input) = o.input.clone() else {
        eprintln!("rovray: no scene file given (use +Iscene.pov)");
        return ExitCode::from(1);
    };
    if o.width == 0 || o.height == 0 || o.width > 65_535 || o.height > 65_535 {
        eprintln!("rovray: image size {}x{} is out of range", o.width, o.height);
        return ExitCode::from(1);
    }
    if o.width as u64 * o.height as u64 > o.max_pixels {
        eprintln!(
            "rovray: image size {}x{} is more than {} pixels (limit --max-pixels)",
            o.width, o.height, o.max_pixels
        );
        return ExitCode::from(1);
    }
    if let Some(n) = o.threads {
        let _ = rayon::ThreadPoolBuilder::new().num_threads(n.max(1)).build_global();
    }
    let t0 = Instant::now();
    let out = rovray_sdl::parse_file(&input, parse_options(&o, &input));
    let parse_time = t0.elapsed();
    // The memory limit guards the evaluation only.
    rovray_sdl::memory::stop_counting();
    if let Err(code) = report(&out, o.verbose) {
        return code;
    }
    let mut scene = out.result.expect("checked above");
    if scene.settings.max_trace_level > o.max_trace_level {
        eprintln!(
            "rovray: warning: max_trace_level {} is above the limit; using {} (--max-trace-level)",
            scene.settings.max_trace_level, o.max_trace_level
        );
        scene.settings.max_trace_level = o.max_trace_level;
    }

    let t1 = Instant::now();
    let bar = ProgressBar::new(1);
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} blocks {elapsed}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let progress = |done: usize, total: usize| {
        bar.set_length(total as u64);
        bar.set_position(done as u64);
    };
    let opts = render_options(&o);
    let target = match &o.output {
        _ if !o.output_to_file => None,
        Output::Stdout => None,
        Output::File(p) => Some(with_extension(p, o.format)),
        Output::Default => {
            let stem = input.file_stem().unwrap_or_default();
            Some(PathBuf::from(stem).with_extension(extension(o.format)))
        }
    };
    // Ctrl-C stops the render between blocks and saves what is finished
    // next to the image; a second Ctrl-C ends rovray at once.
    let state = target.as_deref().map(resume::state_path);
    let key = resume::render_key(
        out.sources.files().iter().map(|f| f.text.as_str()),
        &format!("{opts:?} {:?} {:?} {:?}", o.limits, o.max_trace_level, o.version),
    );
    let stop = Arc::new(AtomicBool::new(false));
    let _ = signal_hook::flag::register_conditional_shutdown(SIGINT, 130, Arc::clone(&stop));
    let _ = signal_hook::flag::register(SIGINT, Arc::clone(&stop));
    let control = RenderControl {
        stop: Some(&stop),
        finished: match &state {
            Some(path) if o.continue_trace => resume::load(path, key),
            _ => HashMap::new(),
        },
    };
    if o.continue_trace && o.verbose && !control.finished.is_empty() {
        eprintln!("rovray: continuing: {} blocks already rendered", control.finished.len());
    }
    let rendered = match rovray_render::render_resumable(&scene, &opts, &progress, &control) {
        Ok(r) => r,
        Err(interrupted) => {
            bar.finish_and_clear();
            let saved = match &state {
                Some(path) if !interrupted.finished.is_empty() => resume::save(path, key, &interrupted.finished)
                    .map(|_| format!("; saved to {}, continue with +C", path.display())),
                _ => Ok(String::new()),
            };
            match saved {
                Ok(note) => eprintln!(
                    "rovray: interrupted after {} of {} blocks; no image written{note}",
                    interrupted.finished.len(),
                    interrupted.total
                ),
                Err(e) => eprintln!("rovray: interrupted; {e}"),
            }
            return ExitCode::from(130);
        }
    };
    bar.finish_and_clear();
    let render_time = t1.elapsed();

    if o.output_to_file {
        let enc = Encoding::for_scene(scene.settings.assumed_gamma, scene.version, o.file_gamma);
        let result = match &target {
            None => write_stdout(&rendered.image, o.format, &enc, o.alpha, o.bits),
            Some(p) => write_atomic(&rendered.image, p, o.format, &enc, o.alpha, o.bits),
        };
        if let Err(e) = result {
            eprintln!("rovray: {e}");
            return ExitCode::from(1);
        }
        if let Some(path) = &state {
            let _ = std::fs::remove_file(path);
        }
    }
    if o.verbose {
        let rays = rendered.stats.total();
        let setup = rendered.setup.as_secs_f64();
        // Rays per second of tracing: the render phase less its set-up.
        let tracing = (render_time.as_secs_f64() - setup).max(1e-9);
        eprintln!(
            "rovray: parse {:.3} s, render {:.3} s (set-up {setup:.3} s), {} rays ({:.2} M rays/s traced), {}x{}",
            parse_time.as_secs_f64(),
            render_time.as_secs_f64(),
            rays,
            rays as f64 / tracing / 1e6,
            o.width,
            o.height
        );
    }
    ExitCode::SUCCESS
}

/// POV-Ray appends the format's extension when the name has none.
fn with_extension(p: &Path, f: Format) -> PathBuf {
    if p.extension().is_some() {
        p.to_path_buf()
    } else {
        p.with_extension(extension(f))
    }
}

/// Writes to a temporary file beside the target, then renames it, so an
/// interrupted or failed write never leaves a partial image.
fn write_atomic(
    img: &rovray_render::Image,
    path: &Path,
    f: Format,
    enc: &Encoding,
    alpha: bool,
    bits: u32,
) -> Result<(), String> {
    let dir = path
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let name = path
        .file_name()
        .ok_or("output path has no file name")?
        .to_string_lossy();
    let tmp = dir.join(format!(".{name}.rovray-{}.tmp", std::process::id()));
    let result = rovray_render::output::write(img, &tmp, f, enc, alpha, bits)
        .and_then(|_| std::fs::rename(&tmp, path).map_err(|e| e.to_string()));
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result.map_err(|e| format!("cannot write {}: {e}", path.display()))
}

fn write_stdout(img: &rovray_render::Image, f: Format, enc: &Encoding, alpha: bool, bits: u32) -> Result<(), String> {
    let tmp = std::env::temp_dir().join(format!("rovray-stdout-{}.{}", std::process::id(), extension(f)));
    rovray_render::output::write(img, &tmp, f, enc, alpha, bits)?;
    let bytes = std::fs::read(&tmp).map_err(|e| e.to_string());
    let _ = std::fs::remove_file(&tmp);
    std::io::stdout().write_all(&bytes?).map_err(|e| e.to_string())
}

/// `rovray check FILE...`.
pub fn check(args: &[String]) -> ExitCode {
    let (flags, files): (Vec<String>, Vec<String>) = args.iter().cloned().partition(|a| a.starts_with("--"));
    let o = match Options::from_args(&flags, false) {
        Ok(o) => o,
        Err(e) => {
            eprintln!("rovray check: {e}");
            return ExitCode::from(1);
        }
    };
    if files.is_empty() {
        eprintln!("rovray check: no scene files given");
        return ExitCode::from(1);
    }
    let mut worst = 0u8;
    for f in &files {
        let path = PathBuf::from(f);
        let opts = parse_options(&o, &path);
        let out = rovray_sdl::parse_file(&path, opts);
        let code = match report(&out, false) {
            Ok(()) => 0,
            Err(_) if out.result.is_ok() => EXIT_UNSUPPORTED,
            Err(_) => 1,
        };
        if code == 0 {
            eprintln!("{f}: ok");
        }
        worst = worst.max(if code == 1 { 10 } else { code });
    }
    ExitCode::from(if worst == 10 { 1 } else { worst })
}
