//! Every resource limit and file-access rule, through the `rovray` command:
//! a scene past a limit ends with exit status 1, a located error naming the
//! option that raises the limit, and no image.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// A fresh folder for one test's scene and image.
fn folder(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("rovray-limits-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp folder");
    dir
}

fn rovray(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_rovray"))
        .current_dir(dir)
        .args(args)
        .output()
        .expect("rovray runs")
}

/// Renders `scene` with `options` and checks that it stops with an error
/// mentioning `expected` at `line:column`, leaving no image behind.
fn stops(name: &str, scene: &str, options: &[&str], expected: &str, at: &str) {
    let dir = folder(name);
    std::fs::write(dir.join("s.pov"), scene).expect("scene written");
    let mut args = vec!["+Is.pov", "+Oout.png", "+W16", "+H12"];
    args.extend_from_slice(options);
    let out = rovray(&dir, &args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{name}: {err}");
    assert!(err.contains(expected), "{name}: {err}");
    assert!(
        err.contains(&format!("s.pov:{at}")),
        "{name}: no location {at} in {err}"
    );
    assert!(!dir.join("out.png").exists(), "{name}: an image was written");
    let leftovers: Vec<_> = std::fs::read_dir(&dir).expect("folder").collect();
    assert_eq!(leftovers.len(), 1, "{name}: files left behind");
}

const SCENE_END: &str =
    "camera { location -5*z look_at 0 } light_source { <5, 5, -5> 1 } sphere { 0, 1 pigment { rgb 1 } }";

#[test]
fn recursive_macros_stop_at_the_macro_depth() {
    stops(
        "macro",
        "#macro R(N) R(N + 1) #end\nR(0)",
        &["--max-macro-depth=50"],
        "--max-macro-depth",
        "1:13",
    );
}

#[test]
fn self_including_files_stop_at_the_include_depth() {
    stops(
        "include",
        "#include \"s.pov\"\n",
        &["--max-include-depth=5"],
        "Too many nested include files",
        "1:1",
    );
}

#[test]
fn endless_loops_stop_at_the_iteration_limit() {
    stops(
        "loop",
        "#declare I = 0;\n#while (1) #declare I = I + 1; #end",
        &["--max-loop-iterations=1000"],
        "--max-loop-iterations",
        "2:1",
    );
}

#[test]
fn huge_arrays_stop_at_the_element_limit() {
    stops(
        "array",
        "#declare A = array[1000][1000];",
        &["--max-array-elements=1000"],
        "--max-array-elements",
        "1:14",
    );
}

#[test]
fn growing_strings_stop_at_the_length_limit() {
    stops(
        "string",
        "#declare S = \"ab\";\n#while (1) #declare S = concat(S, S); #end",
        &["--max-string-length=4096"],
        "--max-string-length",
        "2:25",
    );
}

#[test]
fn deep_nesting_stops_at_the_nesting_limit() {
    let scene = format!("#declare A = {}1{};", "(".repeat(100), ")".repeat(100));
    stops("nesting", &scene, &["--max-nesting=50"], "--max-nesting", "1:");
}

#[test]
fn objects_wrapped_in_a_loop_stop_at_the_object_depth() {
    let scene = format!(
        "#declare A = sphere {{ 0, 1 }}\n#for (I, 1, 30) #declare A = union {{ object {{ A }} sphere {{ I*x, 1 }} }} #end\n\nobject {{ A }}\n{SCENE_END}"
    );
    stops(
        "objects",
        &scene,
        &["--max-object-depth=20"],
        "--max-object-depth",
        "4:1",
    );
}

#[test]
fn runaway_memory_stops_at_the_memory_limit() {
    stops(
        "memory",
        "#declare A = array[100000];\n#for (I, 0, 99999) #declare A[I] = array[1000]; #end",
        &["--max-memory=64"],
        "--max-memory",
        "2:",
    );
}

#[test]
fn reading_outside_the_permitted_folders_is_refused() {
    stops(
        "read",
        "#fopen F \"/etc/hostname\" read",
        &[],
        "may not be read here",
        "1:",
    );
}

#[test]
fn writing_outside_the_permitted_folders_is_refused() {
    stops(
        "write",
        "#fopen F \"/usr/rovray-test.txt\" write",
        &[],
        "may not be written here",
        "1:",
    );
}

#[test]
fn read_only_forbids_writing_even_beside_the_scene() {
    stops(
        "read-only",
        "#fopen F \"beside.txt\" write",
        &["--io-read-only"],
        "--io-read-only",
        "1:",
    );
}

#[test]
fn unrestricted_lifts_the_read_rule() {
    let dir = folder("unrestricted");
    let scene = format!("#fopen F \"/etc/hostname\" read #fclose F\n{SCENE_END}");
    std::fs::write(dir.join("s.pov"), scene).expect("scene written");
    let out = rovray(&dir, &["+Is.pov", "+Oout.png", "+W16", "+H12", "--io-unrestricted"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(dir.join("out.png").exists());
}

#[test]
fn images_above_the_pixel_limit_are_refused_before_parsing() {
    let dir = folder("pixels");
    std::fs::write(dir.join("s.pov"), SCENE_END).expect("scene written");
    let out = rovray(&dir, &["+Is.pov", "+Oout.png", "+W100", "+H100", "--max-pixels=9999"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--max-pixels"));
    assert!(!dir.join("out.png").exists());
}

#[test]
fn max_trace_level_above_the_limit_is_lowered_with_a_warning() {
    let dir = folder("trace-level");
    let scene = format!("global_settings {{ max_trace_level 200 }}\n{SCENE_END}");
    std::fs::write(dir.join("s.pov"), scene).expect("scene written");
    let out = rovray(&dir, &["+Is.pov", "+Oout.png", "+W16", "+H12", "--max-trace-level=10"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    assert!(
        err.contains("max_trace_level 200 is above the limit; using 10"),
        "{err}"
    );
}

#[test]
fn bad_limit_values_are_errors() {
    let dir = folder("bad-value");
    let out = rovray(&dir, &["check", "--max-nesting=lots", "s.pov"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--max-nesting needs a positive whole number"));
}

#[test]
fn a_failed_write_leaves_neither_image_nor_temporary_file() {
    let dir = folder("failed-write");
    std::fs::write(dir.join("s.pov"), SCENE_END).expect("scene written");
    std::fs::create_dir(dir.join("out.png")).expect("a folder where the image should go");
    let out = rovray(&dir, &["+Is.pov", "+Oout.png", "+W16", "+H12"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("cannot write"));
    let names: Vec<String> = std::fs::read_dir(&dir)
        .expect("folder")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names.len(), 2, "{names:?}");
}

#[test]
fn a_successful_write_leaves_only_the_image() {
    let dir = folder("good-write");
    std::fs::write(dir.join("s.pov"), SCENE_END).expect("scene written");
    let out = rovray(&dir, &["+Is.pov", "+Oout.png", "+W16", "+H12"]);
    assert!(out.status.success());
    let img = image::open(dir.join("out.png")).expect("a complete PNG");
    assert_eq!((img.width(), img.height()), (16, 12));
    assert_eq!(std::fs::read_dir(&dir).expect("folder").count(), 2);
}

/// A folder outside the scene's, the library paths and POV-Ray's.
fn outside_folder(name: &str) -> PathBuf {
    let dir = PathBuf::from(format!("/var/tmp/rovray-outside-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("outside folder");
    dir
}

#[test]
fn include_files_outside_the_permitted_folders_are_refused() {
    let outside = outside_folder("include");
    std::fs::write(outside.join("x.inc"), "#declare X = 1;").expect("include written");
    let scene = format!("#include \"{}\"\n", outside.join("x.inc").display());
    stops("include-outside", &scene, &[], "may not be read here", "1:");
    let _ = std::fs::remove_dir_all(outside);
}

#[test]
fn images_outside_the_permitted_folders_are_refused() {
    let outside = outside_folder("image");
    image::RgbImage::new(2, 2)
        .save(outside.join("x.png"))
        .expect("image written");
    let scene = format!(
        "plane {{ z, 1 pigment {{ image_map {{ png \"{}\" }} }} }}\n{SCENE_END}",
        outside.join("x.png").display()
    );
    stops("image-outside", &scene, &[], "may not be read here", "1:");
    let _ = std::fs::remove_dir_all(outside);
}

#[test]
fn a_scene_that_cannot_be_read_is_an_error_not_a_panic() {
    let dir = folder("missing");
    let out = rovray(&dir, &["+Inowhere.pov", "+Oout.png", "+W16", "+H12"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.contains("cannot read nowhere.pov"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    assert!(!dir.join("out.png").exists());
}
