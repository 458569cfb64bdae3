//! Runs POV-Ray's sample scenes through Debian POV-Ray and rovray and prints
//! each scene's verdict and the totals.
//!
//! usage: corpus [--rovray PATH] [--scenes DIR] [--size WxH] [--jobs N]
//!               [--timeout SECONDS] [--filter TEXT] [--markdown FILE] [--cache DIR]
//!
//! Both renderers run from the scene's folder with the same size and `-A`.
//! POV-Ray's images are cached (by scene and size) so later runs only
//! render with rovray.

use pov_tests::{compare, Verdict};
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Instant;

struct Config {
    rovray: PathBuf,
    scenes: PathBuf,
    size: (u32, u32),
    jobs: usize,
    timeout: u32,
    filter: Option<String>,
    markdown: Option<PathBuf>,
    cache: PathBuf,
}

#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Outcome {
    Exact,
    Close,
    Different(String),
    Unsupported(String),
    Error(String),
    Crash(String),
    Timeout,
    PovrayFailed,
}

impl Outcome {
    fn label(&self) -> &'static str {
        match self {
            Outcome::Exact => "exact",
            Outcome::Close => "close",
            Outcome::Different(_) => "different",
            Outcome::Unsupported(_) => "unsupported",
            Outcome::Error(_) => "error",
            Outcome::Crash(_) => "crash",
            Outcome::Timeout => "timeout",
            Outcome::PovrayFailed => "povray-failed",
        }
    }

    fn detail(&self) -> &str {
        match self {
            Outcome::Different(s) | Outcome::Unsupported(s) | Outcome::Error(s) | Outcome::Crash(s) => s,
            _ => "",
        }
    }
}

fn usage() -> ! {
    eprintln!("usage: corpus [--rovray PATH] [--scenes DIR] [--size WxH] [--jobs N] [--timeout S] [--filter TEXT] [--markdown FILE] [--cache DIR]");
    std::process::exit(2)
}

fn config() -> Config {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut c = Config {
        rovray: root.join("target/release/rovray"),
        scenes: PathBuf::from("/usr/share/povray-3.7/scenes"),
        size: (160, 120),
        jobs: std::thread::available_parallelism().map_or(2, |n| n.get()),
        timeout: 60,
        filter: None,
        markdown: None,
        cache: root.join("target/corpus-cache"),
    };
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut i = 0;
    while i < args.len() {
        let val = args.get(i + 1).cloned().unwrap_or_else(|| usage());
        match args[i].as_str() {
            "--rovray" => c.rovray = PathBuf::from(val),
            "--scenes" => c.scenes = PathBuf::from(val),
            "--size" => {
                let (w, h) = val.split_once('x').unwrap_or_else(|| usage());
                c.size = (
                    w.parse().unwrap_or_else(|_| usage()),
                    h.parse().unwrap_or_else(|_| usage()),
                );
            }
            "--jobs" => c.jobs = val.parse().unwrap_or_else(|_| usage()),
            "--timeout" => c.timeout = val.parse().unwrap_or_else(|_| usage()),
            "--filter" => c.filter = Some(val),
            "--markdown" => c.markdown = Some(PathBuf::from(val)),
            "--cache" => c.cache = PathBuf::from(val),
            _ => usage(),
        }
        i += 2;
    }
    c
}

fn find_scenes(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else { return };
    for e in entries.flatten() {
        let p = e.path();
        if p.is_dir() {
            find_scenes(&p, out);
        } else if p.extension().is_some_and(|x| x == "pov") {
            out.push(p);
        }
    }
}

/// Runs a command with a time limit; returns (exit code, stderr).
fn run(cmd: &mut Command) -> (i32, String) {
    match cmd.stdout(Stdio::null()).stderr(Stdio::piped()).output() {
        Ok(o) => (
            o.status.code().unwrap_or(-1),
            String::from_utf8_lossy(&o.stderr).into_owned(),
        ),
        Err(e) => (-1, e.to_string()),
    }
}

fn first_line(text: &str, needle: &str) -> String {
    text.lines()
        .find(|l| l.contains(needle))
        .or_else(|| text.lines().find(|l| !l.trim().is_empty()))
        .unwrap_or("")
        .trim()
        .chars()
        .take(160)
        .collect()
}

fn judge(c: &Config, scene: &Path, work: &Path) -> Outcome {
    let rel = scene.strip_prefix(&c.scenes).unwrap_or(scene);
    let key = rel.to_string_lossy().replace('/', "__");
    let dir = scene.parent().unwrap_or(Path::new("."));
    let name = scene.file_name().unwrap_or_default();
    let (w, h) = c.size;
    let cached = c.cache.join(format!("{w}x{h}")).join(format!("{key}.png"));
    let failed_marker = cached.with_extension("failed");
    if failed_marker.exists() {
        return Outcome::PovrayFailed;
    }
    if !cached.exists() {
        let _ = std::fs::create_dir_all(cached.parent().unwrap_or(Path::new(".")));
        let out = work.join(format!("{key}-pov.png"));
        let (code, _) = run(Command::new("timeout")
            .arg(c.timeout.to_string())
            .arg("povray")
            .arg(Path::new("+I").as_os_str().to_string_lossy().to_string() + &name.to_string_lossy())
            .arg(format!("+O{}", out.display()))
            .args([
                format!("+W{w}"),
                format!("+H{h}"),
                "-A".into(),
                "-D".into(),
                "+FN8".into(),
                "-GA".into(),
                "+WT1".into(),
            ])
            .current_dir(dir));
        if code != 0 || !out.exists() {
            let _ = std::fs::write(&failed_marker, "");
            return Outcome::PovrayFailed;
        }
        let _ = std::fs::rename(&out, &cached);
    }
    let ours = work.join(format!("{key}-rov.png"));
    let (code, err) = run(Command::new("timeout")
        .arg(c.timeout.to_string())
        .arg(&c.rovray)
        .arg(format!("+I{}", name.to_string_lossy()))
        .arg(format!("+O{}", ours.display()))
        .args([
            format!("+W{w}"),
            format!("+H{h}"),
            "-A".into(),
            "+WT1".into(),
            "-V".into(),
        ])
        .current_dir(dir));
    match code {
        0 => {}
        3 => return Outcome::Unsupported(first_line(&err, "unsupported:")),
        1 => return Outcome::Error(first_line(&err, "error:")),
        124 => return Outcome::Timeout,
        _ => return Outcome::Crash(format!("exit {code}: {}", first_line(&err, "panicked"))),
    }
    let (Ok(a), Ok(b)) = (image::open(&ours), image::open(&cached)) else {
        return Outcome::Error("cannot read the images".into());
    };
    let _ = std::fs::remove_file(&ours);
    let cmp = compare(&a.to_rgb8(), &b.to_rgb8());
    match cmp.verdict {
        Verdict::Exact => Outcome::Exact,
        Verdict::Close => Outcome::Close,
        Verdict::Different => Outcome::Different(format!(
            "{:.1}% within 1/255, {:.1}% within 8/255, max {}",
            cmp.within_1 * 100.0,
            cmp.within_8 * 100.0,
            cmp.max_diff
        )),
    }
}

/// The feature named in "X is not supported yet".
fn feature_of(detail: &str) -> String {
    let msg = detail.split(": unsupported: ").nth(1).unwrap_or(detail);
    msg.strip_suffix(" is not supported yet").unwrap_or(msg).to_string()
}

fn main() {
    let c = config();
    if !c.rovray.is_file() {
        eprintln!(
            "corpus: no rovray binary at {} (cargo build --release first, or --rovray PATH)",
            c.rovray.display()
        );
        std::process::exit(2);
    }
    let mut scenes = Vec::new();
    find_scenes(&c.scenes, &mut scenes);
    scenes.sort();
    if let Some(f) = &c.filter {
        scenes.retain(|s| s.to_string_lossy().contains(f.as_str()));
    }
    let work = std::env::temp_dir().join(format!("rovray-corpus-{}", std::process::id()));
    std::fs::create_dir_all(&work).expect("work folder");
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(c.jobs.max(1))
        .build()
        .expect("thread pool");
    let started = Instant::now();
    let results: Vec<(PathBuf, Outcome)> = pool.install(|| {
        scenes
            .par_iter()
            .map(|s| {
                let o = judge(&c, s, &work);
                let rel = s.strip_prefix(&c.scenes).unwrap_or(s).display().to_string();
                println!("{:<13} {rel}  {}", o.label(), o.detail());
                (s.clone(), o)
            })
            .collect()
    });
    let _ = std::fs::remove_dir_all(&work);

    let mut counts: BTreeMap<&str, usize> = BTreeMap::new();
    let mut features: BTreeMap<String, usize> = BTreeMap::new();
    for (_, o) in &results {
        *counts.entry(o.label()).or_default() += 1;
        if let Outcome::Unsupported(d) = o {
            *features.entry(feature_of(d)).or_default() += 1;
        }
    }
    let rendered = results.len() - counts.get("povray-failed").copied().unwrap_or(0);
    println!(
        "\n{} scenes, {} that POV-Ray renders, {:.0} s",
        results.len(),
        rendered,
        started.elapsed().as_secs_f64()
    );
    for label in [
        "exact",
        "close",
        "different",
        "unsupported",
        "error",
        "crash",
        "timeout",
        "povray-failed",
    ] {
        println!("  {label:<13} {}", counts.get(label).copied().unwrap_or(0));
    }
    let mut top: Vec<_> = features.iter().collect();
    top.sort_by(|a, b| b.1.cmp(a.1).then(a.0.cmp(b.0)));
    println!("\nfirst unsupported feature per scene:");
    for (f, n) in top.iter().take(25) {
        println!("  {n:>4}  {f}");
    }

    if let Some(md) = &c.markdown {
        let mut s = String::new();
        s.push_str(&format!(
            "Size {}x{}, `-A`, timeout {} s; {} scenes, {} rendered by POV-Ray.\n\n| verdict | scenes |\n|---|---|\n",
            c.size.0,
            c.size.1,
            c.timeout,
            results.len(),
            rendered
        ));
        for label in [
            "exact",
            "close",
            "different",
            "unsupported",
            "error",
            "crash",
            "timeout",
            "povray-failed",
        ] {
            s.push_str(&format!("| {label} | {} |\n", counts.get(label).copied().unwrap_or(0)));
        }
        s.push_str("\nFirst unsupported feature met per scene:\n\n| feature | scenes |\n|---|---|\n");
        for (f, n) in &top {
            s.push_str(&format!("| {} | {n} |\n", f.replace('|', "\\|")));
        }
        s.push_str("\n<details><summary>Every scene</summary>\n\n| scene | verdict | detail |\n|---|---|---|\n");
        let mut sorted = results.clone();
        sorted.sort();
        for (p, o) in &sorted {
            let rel = p.strip_prefix(&c.scenes).unwrap_or(p).display().to_string();
            s.push_str(&format!(
                "| {rel} | {} | {} |\n",
                o.label(),
                o.detail().replace('|', "\\|")
            ));
        }
        s.push_str("\n</details>\n");
        std::fs::write(md, s).expect("write markdown");
    }
}
