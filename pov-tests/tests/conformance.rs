//! Renders every scene in pov-tests/scenes with rovray and compares it with
//! POV-Ray's reference image in pov-tests/reference. Every scene must be
//! exact; a scene whose first line reads `// tolerance: close (reason)` only
//! needs to be close, and one whose first line reads `// tolerance:
//! statistics (reason)` (random per pixel, as `crand`) must agree in each
//! tile's mean and noise strength. A failing scene leaves rovray | reference
//! | difference in pov-tests/out/NAME.png.

use libtest_mimic::{Arguments, Failed, Trial};
use pov_tests::{compare, render_file, scene_options, side_by_side, statistics_differ, Verdict};
use std::path::{Path, PathBuf};

const WIDTH: u32 = 160;
const HEIGHT: u32 = 120;

fn check(scene: &Path, reference: &Path, out_dir: &Path) -> Result<(), Failed> {
    let text = std::fs::read_to_string(scene).map_err(|e| e.to_string())?;
    let close_ok = text
        .lines()
        .next()
        .is_some_and(|l| l.starts_with("// tolerance: close"));
    let reference = image::open(reference).map_err(|e| format!("reference: {e}"))?.to_rgb8();
    let ours = render_file(scene, WIDTH, HEIGHT, &scene_options(&text))?;
    if text.starts_with("// tolerance: statistics") {
        return match statistics_differ(&ours, &reference) {
            None => Ok(()),
            Some(why) => Err(why.into()),
        };
    }
    let c = compare(&ours, &reference);
    let ok = c.verdict == Verdict::Exact || (close_ok && c.verdict == Verdict::Close);
    if ok {
        return Ok(());
    }
    std::fs::create_dir_all(out_dir).map_err(|e| e.to_string())?;
    let name = scene.file_stem().unwrap_or_default().to_string_lossy();
    let diff = out_dir.join(format!("{name}.png"));
    side_by_side(&ours, &reference).save(&diff).map_err(|e| e.to_string())?;
    Err(format!(
        "{}: {:.2}% of pixels within 1/255, {:.2}% within 8/255, max difference {}; see {}",
        c.verdict.name(),
        c.within_1 * 100.0,
        c.within_8 * 100.0,
        c.max_diff,
        diff.display()
    )
    .into())
}

fn main() {
    let args = Arguments::from_args();
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let mut scenes: Vec<PathBuf> = std::fs::read_dir(root.join("scenes"))
        .expect("pov-tests/scenes")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "pov"))
        .collect();
    scenes.sort();
    let trials = scenes
        .into_iter()
        .map(|scene| {
            let name = scene.file_stem().unwrap_or_default().to_string_lossy().into_owned();
            let reference = root.join("reference").join(format!("{name}.png"));
            let out = root.join("out");
            Trial::test(name, move || check(&scene, &reference, &out))
        })
        .collect();
    libtest_mimic::run(&args, trials).exit();
}
