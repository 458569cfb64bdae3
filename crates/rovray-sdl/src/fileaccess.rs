//! Which files a scene may read and write, like POV-Ray's I/O
//! restrictions: reading (`#include`, `#fopen … read`, image and font
//! files) only below the scene's folder, the working folder, the library
//! paths and the system POV-Ray folders; writing (`#fopen … write`) only in
//! the scene's folder, the working folder or the temporary folder.

use std::path::{Component, Path, PathBuf};

/// System folders POV-Ray's own files live in (readable).
const SYSTEM_READ_DIRS: [&str; 4] = [
    "/usr/share/povray-3.7",
    "/etc/povray",
    "/usr/share/povray",
    "/usr/share/fonts/truetype/povray",
];

/// How strictly file access is checked.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub enum IoPolicy {
    /// Reads and writes only in the permitted folders (the default).
    #[default]
    Restricted,
    /// No checks (the user lifted the restrictions).
    Unrestricted,
    /// Reads as `Restricted`, and no writing at all (the user tightened them).
    ReadOnly,
}

/// The folders a parse may read from and write to.
#[derive(Clone, Debug)]
pub struct FileAccess {
    policy: IoPolicy,
    read_roots: Vec<PathBuf>,
    write_roots: Vec<PathBuf>,
}

/// Makes a path absolute and removes `.` and `..` without touching the
/// file system (the file may not exist yet), then resolves symbolic links
/// of the longest existing prefix.
fn normalise(p: &Path) -> PathBuf {
    let abs = if p.is_absolute() {
        p.to_path_buf()
    } else {
        std::env::current_dir().unwrap_or_default().join(p)
    };
    let mut out = PathBuf::new();
    for c in abs.components() {
        match c {
            Component::ParentDir => {
                out.pop();
            }
            Component::CurDir => {}
            other => out.push(other.as_os_str()),
        }
    }
    // Resolve links in the part that exists, so a link cannot point out.
    let mut existing = out.clone();
    let mut rest = Vec::new();
    while !existing.exists() {
        match existing.file_name() {
            Some(n) => rest.push(n.to_os_string()),
            None => break,
        }
        existing.pop();
    }
    let mut resolved = existing.canonicalize().unwrap_or(existing);
    for n in rest.into_iter().rev() {
        resolved.push(n);
    }
    resolved
}

impl FileAccess {
    /// The access rules for a scene in `scene_dir`, parsed in `working_dir`
    /// with `library_paths`.
    pub fn new(policy: IoPolicy, scene_dir: &Path, working_dir: &Path, library_paths: &[PathBuf]) -> Self {
        let mut read_roots: Vec<PathBuf> = vec![normalise(scene_dir), normalise(working_dir)];
        read_roots.extend(library_paths.iter().map(|p| normalise(p)));
        read_roots.extend(SYSTEM_READ_DIRS.iter().map(|p| normalise(Path::new(p))));
        let write_roots = vec![
            normalise(scene_dir),
            normalise(working_dir),
            normalise(&std::env::temp_dir()),
        ];
        FileAccess {
            policy,
            read_roots,
            write_roots,
        }
    }

    /// Everything allowed.
    pub fn unrestricted() -> Self {
        FileAccess {
            policy: IoPolicy::Unrestricted,
            read_roots: Vec::new(),
            write_roots: Vec::new(),
        }
    }

    /// Why reading `path` is not allowed, if it is not.
    pub fn check_read(&self, path: &Path) -> Result<(), String> {
        self.check(path, &self.read_roots, "read")
    }

    /// Why writing `path` is not allowed, if it is not.
    pub fn check_write(&self, path: &Path) -> Result<(), String> {
        if self.policy == IoPolicy::ReadOnly {
            return Err(format!(
                "{} may not be written: writing files is turned off (--io-read-only)",
                path.display()
            ));
        }
        self.check(path, &self.write_roots, "written")
    }

    fn check(&self, path: &Path, roots: &[PathBuf], verb: &str) -> Result<(), String> {
        if self.policy == IoPolicy::Unrestricted {
            return Ok(());
        }
        let p = normalise(path);
        if roots.iter().any(|r| p.starts_with(r)) {
            return Ok(());
        }
        Err(format!(
            "{} may not be {verb} here: only files below {} are permitted (lift the restriction with --io-unrestricted)",
            path.display(),
            roots.iter().map(|r| r.display().to_string()).collect::<Vec<_>>().join(", ")
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn access() -> (FileAccess, PathBuf) {
        let dir = std::env::temp_dir().join(format!("rovray-access-{}", std::process::id()));
        let scene = dir.join("scene");
        std::fs::create_dir_all(&scene).unwrap();
        (FileAccess::new(IoPolicy::Restricted, &scene, &scene, &[]), scene)
    }

    #[test]
    fn reads_below_the_scene_folder_and_system_folders_only() {
        let (a, scene) = access();
        assert!(a.check_read(&scene.join("data.txt")).is_ok());
        assert!(a.check_read(&scene.join("sub/../data.txt")).is_ok());
        assert!(a
            .check_read(Path::new("/usr/share/povray-3.7/include/colors.inc"))
            .is_ok());
        assert!(a.check_read(Path::new("/etc/passwd")).is_err());
        assert!(a.check_read(&scene.join("../../../../etc/passwd")).is_err());
    }

    #[test]
    fn writes_in_the_scene_and_temporary_folders_only() {
        let (a, scene) = access();
        assert!(a.check_write(&scene.join("out.txt")).is_ok());
        assert!(a.check_write(&std::env::temp_dir().join("x.txt")).is_ok());
        assert!(a.check_write(Path::new("/usr/lib/evil.so")).is_err());
    }

    #[test]
    fn read_only_allows_reads_and_refuses_every_write() {
        let dir = std::env::temp_dir().join(format!("rovray-read-only-{}", std::process::id()));
        let a = FileAccess::new(IoPolicy::ReadOnly, &dir, &dir, &[]);
        assert!(a.check_read(&dir.join("scene.inc")).is_ok());
        assert!(a.check_read(Path::new("/etc/passwd")).is_err());
        let e = a.check_write(&dir.join("out.txt")).unwrap_err();
        assert!(e.contains("--io-read-only"), "{e}");
    }

    #[test]
    fn unrestricted_allows_everything() {
        assert!(FileAccess::unrestricted().check_write(Path::new("/usr/lib/x")).is_ok());
    }
}
