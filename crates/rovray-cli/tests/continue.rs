//! Ctrl-C stops a render cleanly (exit 130, no image, the finished blocks
//! saved), and `+C` continues it into the image an uninterrupted render
//! writes, byte for byte.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

const SCENE: &str = "camera { location <0, 2, -8> look_at 0 }
light_source { <5, 8, -5> 1 }
plane { y, -1 pigment { checker rgb 1 rgb 0.2 } finish { reflection 0.3 } }
#for (I, 0, 59)
  sphere { <mod(I, 10) - 4.5, 0, div(I, 10) - 2>, 0.45
    pigment { rgbf <1, 0.8, 0.6, 0.6> } finish { reflection 0.4 phong 1 }
    interior { ior 1.5 } }
#end
";

fn folder() -> PathBuf {
    let dir = std::env::temp_dir().join(format!("rovray-continue-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp folder");
    std::fs::write(dir.join("s.pov"), SCENE).expect("scene");
    dir
}

fn rovray(dir: &Path, extra: &[&str]) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_rovray"));
    c.current_dir(dir)
        .args(["+Is.pov", "+W960", "+H720", "+A0.05", "+R4", "-J"])
        .args(extra);
    c
}

#[test]
fn an_interrupted_render_continues_into_the_same_image() {
    let dir = folder();
    let full = rovray(&dir, &["+Ofull.png"]).output().expect("full render");
    assert!(full.status.success(), "{}", String::from_utf8_lossy(&full.stderr));

    let child = rovray(&dir, &["+Oout.png"]).spawn().expect("render starts");
    std::thread::sleep(Duration::from_millis(1500));
    let killed = Command::new("kill").args(["-INT", &child.id().to_string()]).status();
    assert!(killed.expect("kill runs").success());
    let stopped = child.wait_with_output().expect("render ends");
    assert_eq!(
        stopped.status.code(),
        Some(130),
        "the render finished before the interrupt"
    );
    assert!(!dir.join("out.png").exists(), "an interrupted render wrote an image");
    let state = dir.join("out.png.rovray-state");
    assert!(state.exists(), "no state saved");

    let resumed = rovray(&dir, &["+Oout.png", "+C"]).output().expect("continued render");
    let err = String::from_utf8_lossy(&resumed.stderr);
    assert!(resumed.status.success(), "{err}");
    assert!(err.contains("blocks already rendered"), "{err}");
    assert!(!state.exists(), "the state outlived the finished image");
    let a = std::fs::read(dir.join("full.png")).expect("full image");
    let b = std::fs::read(dir.join("out.png")).expect("continued image");
    assert!(a == b, "the continued image differs from the uninterrupted one");
}
