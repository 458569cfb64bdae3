//! The evaluating parser: a recursive-descent scene parser that pulls tokens
//! from a directive-executing token stream and builds IR values as it reads,
//! the way POV-Ray itself parses. Directives and macro calls may therefore
//! stand anywhere a token may.
//!
//! The work is split by topic: `stream` (cursors, directives and macro
//! expansion at token level), `directives`, `expr` (numeric and string
//! expressions), `colour`, `objects`, `texture`, `camera`, `light`,
//! `settings`, and `scene` (the top level).

mod atmosphere;
mod camera;
mod colour;
mod directives;
mod expr;
mod expr_cache;
mod fileio;
mod function;
mod functions;
mod guard;
mod heightfield;
mod image;
mod isosurface;
mod light;
mod material;
mod media;
mod mesh;
mod mesh_camera;
mod objects;
mod parametric;
mod patch;
mod pattern;
mod scene;
mod settings;
mod spline;
mod stream;
mod sweeps;
mod text;
mod texture;
mod transform;

use crate::diagnostic::Diagnostic;
use crate::intern::Interner;
use crate::limits::Limits;
use crate::source::SourceMap;
use crate::symbols::Scopes;
use rovray_scene::{Finish, LanguageVersion, Pigment, Scene, Texture};
use std::collections::HashMap;
use std::path::PathBuf;

use stream::{Cond, Cursor, Pending};

pub use fileio::FileHandle;

/// Result of a parsing step; the first error ends the parse, as in POV-Ray.
pub type PResult<T> = Result<T, Box<Diagnostic>>;

/// What the front end needs to know from the command line.
#[derive(Clone, Debug)]
pub struct ParseOptions {
    /// Folders searched for `#include` files after the working folder.
    pub library_paths: Vec<PathBuf>,
    /// Folder relative names are resolved against first.
    pub working_dir: PathBuf,
    /// `image_width`.
    pub width: u32,
    /// `image_height`.
    pub height: u32,
    /// `clock`.
    pub clock: f64,
    /// Whether a clock was given (`clock_on`).
    pub clock_on: bool,
    /// `frame_number`, `initial_frame`, `final_frame`.
    pub frames: (f64, f64, f64),
    /// `initial_clock`, `final_clock`, `clock_delta`.
    pub clocks: (f64, f64, f64),
    /// `Declare=NAME=VALUE` options.
    pub declares: Vec<(String, f64)>,
    /// Initial language version (`+MV`), in hundredths.
    pub version: Option<u32>,
    /// Resource limits.
    pub limits: Limits,
    /// File access rules (`#include`, `#fopen`).
    pub io_policy: crate::fileaccess::IoPolicy,
    /// The renderer's answers to `trace()`, `inside()`, `min_extent()`,
    /// `max_extent()` and `vturbulence()` (unsupported without it).
    pub services: Option<Services>,
}

/// A shared handle on the renderer's parse-time services.
#[derive(Clone)]
pub struct Services(pub std::rc::Rc<dyn rovray_scene::RenderServices>);

impl std::fmt::Debug for Services {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Services")
    }
}

impl Default for ParseOptions {
    fn default() -> Self {
        ParseOptions {
            library_paths: Vec::new(),
            working_dir: PathBuf::from("."),
            width: 160,
            height: 120,
            clock: 0.0,
            clock_on: false,
            frames: (0.0, 0.0, 0.0),
            clocks: (0.0, 0.0, 0.0),
            declares: Vec::new(),
            version: None,
            limits: Limits::default(),
            services: None,
            io_policy: Default::default(),
        }
    }
}

/// The defaults `#default` changes.
#[derive(Clone)]
struct Defaults {
    pigment: Pigment,
    normal: Option<rovray_scene::Normal>,
    finish: Finish,
}

impl Defaults {
    fn texture(&self) -> Texture {
        Texture::layered(vec![rovray_scene::Layer {
            pigment: self.pigment.clone(),
            normal: self.normal.clone(),
            finish: self.finish.clone(),
        }])
    }
}

/// The parser-evaluator for one scene.
pub struct Parser {
    sources: SourceMap,
    interner: Interner,
    scopes: Scopes,
    cursors: Vec<Cursor>,
    pushback: Vec<Pending>,
    /// The last identifier `next` returned, and whether it was a macro
    /// call held back: `unget` of that token then needs no lookup.
    last_ident: Option<(stream::Tok, bool)>,
    conds: Vec<Cond>,
    /// Compiled loop expressions by token position (`expr_cache.rs`).
    expr_cache: rovray_scene::CheapMap<u64, expr_cache::Entry>,
    /// Expression levels entered through the cache's entry points: only
    /// outermost expressions are cached.
    expr_depth: u32,
    /// The values of a compiled expression's identifiers, kept between
    /// expressions.
    expr_vals: Vec<crate::value::Num>,
    /// Directives are not executed at exactly this nesting (the top level of
    /// a `#declare` right-hand side, as in POV-Ray), so a declaration is bound
    /// before a following directive runs.
    directive_block: Option<stream::Nesting>,
    /// A one-token look-ahead is in progress: no directive may run.
    lookahead_only: bool,
    /// Lexed include files by path, reused when included again.
    file_cache: HashMap<PathBuf, rovray_scene::FileId>,
    options: ParseOptions,
    /// Which files may be read and written.
    access: crate::fileaccess::FileAccess,
    version: LanguageVersion,
    defaults: Defaults,
    scene: Scene,
    camera_seen: bool,
    /// `global_settings { noise_generator }`, if given.
    noise_generator: Option<u8>,
    assumed_gamma_seen: bool,
    /// A media `density { }` is being parsed (`density_map` is allowed).
    in_density: bool,
    /// A spline was declared (POV-Ray warns about the experimental feature).
    uses_splines: bool,
    /// Light groups numbered so far.
    light_groups: u32,
    warnings: Vec<Diagnostic>,
    unsupported: Vec<Diagnostic>,
    /// `seed()` streams.
    random_streams: Vec<u32>,
    loop_iterations: u64,
    /// Recursive constructs open right now (`Limits::max_nesting`).
    nesting: usize,
    /// Nesting of `{ }` in the tokens read so far.
    brace_depth: i64,
    /// Nesting of `( )` and `[ ]` in the tokens read so far.
    group_depth: i64,
    /// Tokens are being skipped after an unsupported feature: identifiers of
    /// unsupported values pass without a new report.
    skipping: bool,
    /// Array elements resolved at token level: hidden identifiers bound to
    /// the element's value, with the element's place (for by-reference
    /// macro arguments). A small ring, reused.
    element_slots: Vec<(crate::intern::Sym, crate::symbols::Place)>,
    next_element_slot: usize,
    /// Text written by `#debug`.
    debug_output: String,
    /// Whether `#debug` text also goes to stderr as it is produced.
    echo_debug: bool,
}

/// What parsing produced.
pub struct ParseOutcome {
    /// The scene, if parsing succeeded.
    pub result: Result<Scene, Box<Diagnostic>>,
    /// Valid features rovray cannot render yet.
    pub unsupported: Vec<Diagnostic>,
    /// Warnings.
    pub warnings: Vec<Diagnostic>,
    /// Every file read, for rendering diagnostics.
    pub sources: SourceMap,
    /// Text written by `#debug`.
    pub debug_output: String,
}

impl Parser {
    /// A parser with the given options.
    pub fn new(options: ParseOptions) -> Self {
        let mut version = LanguageVersion::default();
        if let Some(v) = options.version {
            version = LanguageVersion {
                number: v,
                explicit: true,
            };
        }
        Parser {
            sources: SourceMap::default(),
            interner: Interner::default(),
            scopes: Scopes::default(),
            cursors: Vec::new(),
            pushback: Vec::new(),
            last_ident: None,
            conds: Vec::new(),
            expr_cache: HashMap::default(),
            expr_depth: 0,
            expr_vals: Vec::new(),
            directive_block: None,
            lookahead_only: false,
            file_cache: HashMap::new(),
            access: crate::fileaccess::FileAccess::new(
                options.io_policy.clone(),
                &options.working_dir,
                &options.working_dir,
                &options.library_paths,
            ),
            options,
            version,
            defaults: Defaults {
                pigment: Pigment::default(),
                normal: None,
                finish: Finish::default(),
            },
            scene: Scene::default(),
            camera_seen: false,
            noise_generator: None,
            assumed_gamma_seen: false,
            in_density: false,
            uses_splines: false,
            light_groups: 0,
            warnings: Vec::new(),
            unsupported: Vec::new(),
            random_streams: Vec::new(),
            loop_iterations: 0,
            nesting: 0,
            brace_depth: 0,
            group_depth: 0,
            skipping: false,
            element_slots: Vec::new(),
            next_element_slot: 0,
            debug_output: String::new(),
            echo_debug: false,
        }
    }

    /// Also writes `#debug` text to stderr as it is produced.
    pub fn echo_debug(mut self, on: bool) -> Self {
        self.echo_debug = on;
        self
    }

    /// Parses the scene file at `path` (shown in messages as `name`).
    pub fn parse_file(mut self, path: PathBuf, name: String) -> ParseOutcome {
        let scene_dir = path.parent().map(PathBuf::from).unwrap_or_default();
        let o = &self.options;
        self.access =
            crate::fileaccess::FileAccess::new(o.io_policy.clone(), &scene_dir, &o.working_dir, &o.library_paths);
        let result = self.run(path, name);
        self.finish(result)
    }

    /// Parses scene text given directly (tests, `-` input).
    pub fn parse_text(mut self, text: &str, name: &str) -> ParseOutcome {
        let result = self
            .open_text(text.to_string(), PathBuf::from(name), name.to_string())
            .and_then(|file| self.run_file(file));
        self.finish(result)
    }

    fn run(&mut self, path: PathBuf, name: String) -> PResult<Scene> {
        let text = crate::source::read_source(&path).map_err(|e| {
            Box::new(Diagnostic::error(
                rovray_scene::Span::default(),
                format!("cannot read {}: {e}", path.display()),
            ))
        })?;
        // Valid UTF-8 (nearly every scene) is taken over without a copy.
        let text = String::from_utf8(text).unwrap_or_else(|e| String::from_utf8_lossy(e.as_bytes()).into_owned());
        let file = self.open_text(text, path, name)?;
        self.run_file(file)
    }

    fn finish(mut self, result: PResult<Scene>) -> ParseOutcome {
        self.cursors.clear();
        self.sources.drop_tokens();
        ParseOutcome {
            result,
            unsupported: self.unsupported,
            warnings: self.warnings,
            sources: self.sources,
            debug_output: self.debug_output,
        }
    }
}
