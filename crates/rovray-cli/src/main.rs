//! `rovray`: renders POV-Ray scenes with POV-Ray's own command line
//! (`rovray +Iscene.pov +Oout.png +W320 +H240`), and `rovray check` parses
//! scenes without rendering them.

mod render_cmd;

use std::process::ExitCode;

/// Makes glibc's malloc hand blocks of 256 KiB and more straight to the
/// system and back. By default it raises that limit after the first big
/// block is freed, so the lexer's token list and the tree builders'
/// scratch lists of a big mesh would stay resident for the whole render.
fn return_big_blocks_to_the_system() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: mallopt only changes allocator tuning; it is called before
    // any other thread exists.
    unsafe {
        libc::mallopt(libc::M_MMAP_THRESHOLD, 256 * 1024);
    }
}

/// Exit status for a valid scene that uses features rovray cannot render yet.
pub const EXIT_UNSUPPORTED: u8 = 3;

const HELP: &str = "\
rovray: renders POV-Ray 3.7 scenes.

usage:
  rovray [POV-Ray options] [scene.pov] [file.ini]
      e.g. rovray +Iscene.pov +Oscene.png +W640 +H480 +A0.3
      Options are POV-Ray's: +I +O +W +H +A[0.n] -A +AM +R +J +UA +F[N|N16|P|E]
      +L<path> +K +MV +C, INI files and Key=Value settings (Width=, Library_Path=, ...).
  rovray check FILE...
      Parse and evaluate without rendering. Exit 0: rovray renders everything
      the scene uses; 3: valid, but uses features rovray does not render yet
      (listed); 1: the scene has an error.

rovray's own options (for rendering and for check):
  --io-unrestricted       scenes may read and write files anywhere
  --io-read-only          scenes may not write files
  --max-macro-depth=N     nested macro calls and include files (1000)
  --max-include-depth=N   nested include files (64)
  --max-loop-iterations=N #while/#for iterations in one parse (100000000)
  --max-array-elements=N  elements in one array (50000000)
  --max-string-length=N   characters in one string (16777216)
  --max-nesting=N         parentheses, blocks and objects inside each other (1000)
  --max-object-depth=N    objects inside objects, however built (200)
  --max-memory=MIB        memory while the scene is evaluated (8192)
  --max-pixels=N          pixels in the image (100000000)
  --max-trace-level=N     largest max_trace_level a scene may ask for (256)

Ctrl-C stops a render and saves the finished blocks beside the image; +C
continues it (Continue_Trace=on).

exit status: 0 success, 1 error, 3 unsupported feature, 130 interrupted.
";

/// Counts allocations, so that `--max-memory` can stop a runaway scene.
#[global_allocator]
static ALLOCATOR: rovray_sdl::memory::CountingAllocator = rovray_sdl::memory::CountingAllocator;

fn main() -> ExitCode {
    return_big_blocks_to_the_system();
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        None | Some("--help") | Some("-h") => {
            print!("{HELP}");
            ExitCode::SUCCESS
        }
        Some("--version") => {
            println!("rovray {}", env!("CARGO_PKG_VERSION"));
            ExitCode::SUCCESS
        }
        Some("check") => render_cmd::check(&args[1..]),
        _ => render_cmd::render(&args),
    }
}
