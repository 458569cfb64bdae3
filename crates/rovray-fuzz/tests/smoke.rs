//! The fuzz smoke run of the ordinary test suite (stable Rust, where
//! cargo-fuzz cannot run): every target on the seed scenes, on a fixed
//! stream of pseudo-random inputs, and on every input fuzzing ever found
//! to fail (`regressions/<target>/`), which must now pass.

use rovray_fuzz::{sdl_gen, TARGETS};
use std::path::{Path, PathBuf};

fn crate_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The pov-tests scenes: the seed corpus kept in this repository.
fn seeds() -> Vec<Vec<u8>> {
    let dir = crate_dir().join("../../pov-tests/scenes");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .expect("pov-tests/scenes")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "pov"))
        .collect();
    files.sort();
    assert!(files.len() > 50, "seed scenes missing");
    files.iter().map(|p| std::fs::read(p).expect("seed")).collect()
}

/// xorshift64*: a fixed, reproducible stream of inputs.
struct Inputs(u64);

impl Inputs {
    fn next_input(&mut self) -> Vec<u8> {
        let mut step = || {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
        };
        let len = (step() % 512) as usize;
        (0..len).map(|_| (step() >> 32) as u8).collect()
    }
}

#[test]
fn every_target_survives_the_seed_scenes() {
    for seed in seeds() {
        for (name, target) in TARGETS {
            if name == "parse" || name == "lex" || seed.len() < 4096 {
                target(&seed);
            }
        }
    }
}

#[test]
fn every_target_survives_pseudo_random_inputs() {
    for (name, target) in TARGETS {
        let mut inputs = Inputs(0x9e37_79b9_7f4a_7c15 ^ name.len() as u64);
        let count = if name == "lex" || name == "parse" { 3000 } else { 300 };
        for _ in 0..count {
            target(&inputs.next_input());
        }
    }
}

#[test]
fn generated_scenes_are_mostly_valid() {
    let mut inputs = Inputs(42);
    let (mut total, mut valid) = (0, 0);
    for _ in 0..300 {
        let data = inputs.next_input();
        let Ok(text) = sdl_gen::scene(&mut arbitrary::Unstructured::new(&data)) else {
            continue;
        };
        total += 1;
        let out = rovray_sdl::parse_text(&text, "g.pov", rovray_fuzz::fuzz_parse_options());
        if out.result.is_ok() {
            valid += 1;
        }
    }
    assert!(total > 250, "{total}");
    assert!(
        valid * 10 >= total * 8,
        "only {valid} of {total} generated scenes parse"
    );
}

#[test]
fn inputs_that_once_failed_pass_now() {
    let dir = crate_dir().join("regressions");
    let mut count = 0;
    for (name, target) in TARGETS {
        let sub = dir.join(name);
        let Ok(entries) = std::fs::read_dir(&sub) else {
            continue;
        };
        for e in entries {
            let path = e.expect("entry").path();
            if path.is_file() && !is_readme(&path) {
                target(&std::fs::read(&path).expect("regression input"));
                count += 1;
            }
        }
    }
    eprintln!("{count} regression inputs");
}

fn is_readme(p: &Path) -> bool {
    p.file_name().is_some_and(|n| n == "README.md")
}
