//! The four fuzz targets of issue 8, as plain functions so that cargo-fuzz
//! (libFuzzer, in `fuzz/`) and the ordinary test suite (a short smoke run
//! on stable Rust) exercise the same code: the lexer, the parser-evaluator
//! on arbitrary bytes, the parser-evaluator and renderer on generated valid
//! scenes, and the renderer on generated scene IR. Each returns normally
//! for any input; a panic, hang or runaway allocation is a finding.

pub mod ir_gen;
pub mod sdl_gen;

use arbitrary::Unstructured;
use rovray_render::RenderOptions;
use rovray_sdl::{IoPolicy, Limits, ParseOptions};

/// The evaluator limits under fuzzing: small, so that one input never
/// runs for long or allocates much, yet far above what the seeds need.
pub fn fuzz_limits() -> Limits {
    Limits {
        max_macro_depth: 200,
        max_include_depth: 8,
        max_loop_iterations: 20_000,
        max_array_elements: 100_000,
        max_string_len: 1 << 16,
        max_nesting: 200,
        max_object_depth: 50,
        max_memory: usize::MAX,
    }
}

/// Parse settings under fuzzing: tiny image, the system includes, no writing.
pub fn fuzz_parse_options() -> ParseOptions {
    let mut library_paths = Vec::new();
    let sys = std::path::PathBuf::from("/usr/share/povray-3.7/include");
    if sys.is_dir() {
        library_paths.push(sys);
    }
    ParseOptions {
        library_paths,
        width: 8,
        height: 6,
        limits: fuzz_limits(),
        io_policy: IoPolicy::ReadOnly,
        services: Some(rovray_sdl::Services(std::rc::Rc::new(rovray_render::Services::new()))),
        ..Default::default()
    }
}

/// Renders at 3×2 without anti-aliasing: enough to reach every shading path.
fn render_tiny(scene: &rovray_scene::Scene) {
    let opts = RenderOptions {
        width: 3,
        height: 2,
        alpha: false,
        antialias: None,
    };
    let mut scene = scene.clone();
    scene.settings.max_trace_level = scene.settings.max_trace_level.min(5);
    let _ = rovray_render::render(&scene, &opts, &|_, _| {});
}

/// Target `lex`: the lexer on arbitrary text.
pub fn lex(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    let mut interner = rovray_sdl::intern::Interner::default();
    let _ = rovray_sdl::lexer::lex(&text, &mut interner);
}

/// Target `parse`: the whole parser-evaluator on arbitrary text; errors are
/// fine, and each diagnostic must render.
pub fn parse(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    let out = rovray_sdl::parse_text(&text, "fuzz.pov", fuzz_parse_options());
    if let Err(d) = &out.result {
        let _ = d.render(&out.sources);
    }
    for d in out.warnings.iter().chain(&out.unsupported) {
        let _ = d.render(&out.sources);
    }
}

/// Target `generated`: a valid scene written by [`sdl_gen`] from the
/// bytes, parsed, evaluated and, when rovray supports all of it, rendered.
pub fn generated(data: &[u8]) {
    let mut u = Unstructured::new(data);
    let Ok(text) = sdl_gen::scene(&mut u) else {
        return;
    };
    let out = rovray_sdl::parse_text(&text, "generated.pov", fuzz_parse_options());
    match &out.result {
        Ok(scene) if out.unsupported.is_empty() => render_tiny(scene),
        Ok(_) => {}
        Err(d) => {
            let _ = d.render(&out.sources);
        }
    }
}

/// Target `render_ir`: the renderer on scene IR built directly from the
/// bytes, with values (NaN, infinities, zero scales) no parser would pass.
pub fn render_ir(data: &[u8]) {
    let mut u = Unstructured::new(data);
    if let Ok(scene) = ir_gen::scene(&mut u) {
        render_tiny(&scene);
    }
}

/// A fuzz target: takes any bytes, must return normally.
pub type Target = fn(&[u8]);

/// Every target by name, for the smoke test and the regression runner.
pub const TARGETS: [(&str, Target); 4] = [
    ("lex", lex),
    ("parse", parse),
    ("generated", generated),
    ("render_ir", render_ir),
];
