//! The state file of an interrupted render (`image.png.rovray-state`): the
//! blocks finished so far, keyed to the scene's sources and the options, so
//! that `+C` continues exactly that render and a changed scene starts over.

use rovray_render::Pixel;
use rovray_scene::Rgb;
use std::collections::HashMap;
use std::hash::{Hash, Hasher};
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

const MAGIC: &[u8; 16] = b"rovray-state-01\n";

/// Where the state of a render into `image` is kept.
pub fn state_path(image: &Path) -> PathBuf {
    let mut name = image.file_name().unwrap_or_default().to_os_string();
    name.push(".rovray-state");
    image.with_file_name(name)
}

/// The identity of a render: rovray's version, every source file read and
/// the options that change pixels (given as text).
pub fn render_key<'a>(sources: impl Iterator<Item = &'a str>, options: &str) -> u64 {
    let mut h = std::collections::hash_map::DefaultHasher::new();
    env!("CARGO_PKG_VERSION").hash(&mut h);
    for s in sources {
        s.hash(&mut h);
    }
    options.hash(&mut h);
    h.finish()
}

/// Saves the finished blocks (atomically: a temporary file, then a rename).
pub fn save(path: &Path, key: u64, finished: &HashMap<u32, Vec<Pixel>>) -> Result<(), String> {
    let mut bytes = Vec::with_capacity(32 + finished.values().map(|b| 8 + b.len() * 16).sum::<usize>());
    bytes.extend_from_slice(MAGIC);
    bytes.extend_from_slice(&key.to_le_bytes());
    bytes.extend_from_slice(&(finished.len() as u64).to_le_bytes());
    let mut indices: Vec<&u32> = finished.keys().collect();
    indices.sort();
    for k in indices {
        let px = &finished[k];
        bytes.extend_from_slice(&k.to_le_bytes());
        bytes.extend_from_slice(&(px.len() as u32).to_le_bytes());
        for p in px {
            for v in [p.rgb.r, p.rgb.g, p.rgb.b, p.t] {
                bytes.extend_from_slice(&v.to_le_bytes());
            }
        }
    }
    let tmp = path.with_extension("rovray-state-tmp");
    let written = std::fs::File::create(&tmp)
        .and_then(|mut f| f.write_all(&bytes).and_then(|_| f.sync_all()))
        .and_then(|_| std::fs::rename(&tmp, path));
    if written.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    written.map_err(|e| format!("cannot save the render state to {}: {e}", path.display()))
}

/// The finished blocks saved for the render `key`; empty when there is no
/// state file, it belongs to another render, or it is damaged.
pub fn load(path: &Path, key: u64) -> HashMap<u32, Vec<Pixel>> {
    let mut bytes = Vec::new();
    if std::fs::File::open(path)
        .and_then(|mut f| f.read_to_end(&mut bytes))
        .is_err()
    {
        return HashMap::new();
    }
    parse(&bytes, key).unwrap_or_default()
}

fn parse(bytes: &[u8], key: u64) -> Option<HashMap<u32, Vec<Pixel>>> {
    let mut r = bytes.strip_prefix(MAGIC.as_slice())?;
    let mut take = |n: usize| -> Option<&[u8]> {
        let (a, b) = r.split_at_checked(n)?;
        r = b;
        Some(a)
    };
    let u32_of = |b: &[u8]| u32::from_le_bytes(b.try_into().expect("4 bytes"));
    if u64::from_le_bytes(take(8)?.try_into().ok()?) != key {
        return None;
    }
    let count = u64::from_le_bytes(take(8)?.try_into().ok()?);
    let mut finished = HashMap::new();
    for _ in 0..count {
        let k = u32_of(take(4)?);
        let n = u32_of(take(4)?) as usize;
        let data = take(n.checked_mul(16)?)?;
        let px = data
            .chunks_exact(16)
            .map(|c| {
                let f = |i: usize| f32::from_le_bytes(c[i * 4..i * 4 + 4].try_into().expect("4 bytes"));
                Pixel {
                    rgb: Rgb::new(f(0), f(1), f(2)),
                    t: f(3),
                }
            })
            .collect();
        finished.insert(k, px);
    }
    Some(finished)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn blocks() -> HashMap<u32, Vec<Pixel>> {
        let p = |v: f32| Pixel {
            rgb: Rgb::new(v, v * 2.0, -v),
            t: 0.25,
        };
        HashMap::from([(0, vec![p(1.0), p(0.5)]), (7, vec![p(f32::MAX)])])
    }

    #[test]
    fn saved_blocks_load_back_bit_for_bit_for_the_same_key_only() {
        let path = std::env::temp_dir().join(format!("rovray-state-test-{}", std::process::id()));
        save(&path, 42, &blocks()).expect("saved");
        assert_eq!(load(&path, 42), blocks());
        assert!(load(&path, 43).is_empty());
        let mut bytes = std::fs::read(&path).expect("state");
        bytes.truncate(bytes.len() - 3);
        std::fs::write(&path, bytes).expect("damaged");
        assert!(load(&path, 42).is_empty(), "a damaged state is ignored");
        let _ = std::fs::remove_file(&path);
    }

    #[test]
    fn the_key_changes_with_sources_and_options() {
        let a = render_key(["scene"].into_iter(), "+W10");
        assert_eq!(a, render_key(["scene"].into_iter(), "+W10"));
        assert_ne!(a, render_key(["scene2"].into_iter(), "+W10"));
        assert_ne!(a, render_key(["scene"].into_iter(), "+W11"));
    }
}
