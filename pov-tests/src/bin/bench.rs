//! Renders a fixed set of scenes with rovray and with Debian POV-Ray in one
//! run, alternating on the same machine, and prints per-scene wall time,
//! peak memory, rovray's rays per second and the ratio rovray / POV-Ray,
//! with the median and geometric mean of the ratios.
//!
//! usage: bench [--rovray PATH] [--size WxH] [--aa THRESHOLD] [--filter TEXT]
//!              [--limit N] [--markdown FILE] [--no-corpus] [--no-generated]
//!        bench --parse [--rovray PATH] [--markdown FILE]
//!
//! `--parse` measures parsing alone (issue 3's measure): the generated
//! 500 000-triangle mesh2 and 100 000 spheres made in a `#while` loop, each
//! parsed three times by both renderers alternating (rendered at 16×12);
//! the best of each is compared: rovray's printed parse time against
//! POV-Ray's own "Parse Time".
//!
//! `--limit N` keeps N corpus scenes spread evenly over the list (the
//! generated scenes always run); `--filter` narrows the corpus scenes.
//!
//! The set: the Debian sample scenes `docs/conformance.md` lists as exact or
//! close, generated scenes of 100, 10 000 and 100 000 spheres, and a
//! generated 500 000-triangle mesh2 rendered at 640×480 (written to a
//! temporary folder). Both renderers get the same size and `+A`. rovray also
//! renders each scene with one thread (`+WT1`): the ratio of its render
//! phases, one thread to two, is the scaling column (best of three of each
//! when the render phase is under a second).

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

struct Config {
    rovray: PathBuf,
    size: (u32, u32),
    aa: String,
    filter: Option<String>,
    limit: usize,
    markdown: Option<PathBuf>,
    corpus: bool,
    generated: bool,
    parse: bool,
    /// Wall-time pairs per scene (rovray then POV-Ray, alternating); the
    /// fastest run of each renderer is kept.
    repeat: usize,
}

/// What one run of a renderer cost.
#[derive(Clone, Copy, Default)]
struct Cost {
    seconds: f64,
    peak_kib: i64,
    ok: bool,
}

/// One scene's measurements.
struct Row {
    name: String,
    rovray: Cost,
    povray: Cost,
    rays_per_second: Option<f64>,
    /// rovray's render phase with two threads and with one.
    render_phase: Option<(f64, f64)>,
}

fn usage() -> ! {
    eprintln!(
        "usage: bench [--rovray PATH] [--size WxH] [--aa T] [--filter TEXT] [--limit N] [--markdown FILE] [--repeat N] [--no-corpus] [--no-generated]\n       bench --parse [--rovray PATH] [--markdown FILE]"
    );
    std::process::exit(2)
}

fn config() -> Config {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut c = Config {
        rovray: root.join("target/release/rovray"),
        size: (1280, 960),
        aa: "0.3".into(),
        filter: None,
        limit: usize::MAX,
        markdown: None,
        corpus: true,
        generated: true,
        parse: false,
        repeat: 1,
    };
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut i = 0;
    while i < args.len() {
        match args[i].as_str() {
            "--no-corpus" => {
                c.corpus = false;
                i += 1;
                continue;
            }
            "--no-generated" => {
                c.generated = false;
                i += 1;
                continue;
            }
            "--parse" => {
                c.parse = true;
                i += 1;
                continue;
            }
            _ => {}
        }
        let val = args.get(i + 1).cloned().unwrap_or_else(|| usage());
        match args[i].as_str() {
            "--rovray" => c.rovray = PathBuf::from(val),
            "--size" => {
                let (w, h) = val.split_once('x').unwrap_or_else(|| usage());
                c.size = (
                    w.parse().unwrap_or_else(|_| usage()),
                    h.parse().unwrap_or_else(|_| usage()),
                );
            }
            "--aa" => c.aa = val,
            "--filter" => c.filter = Some(val),
            "--limit" => c.limit = val.parse().unwrap_or_else(|_| usage()),
            "--markdown" => c.markdown = Some(PathBuf::from(val)),
            "--repeat" => c.repeat = val.parse().ok().filter(|&n| n >= 1).unwrap_or_else(|| usage()),
            _ => usage(),
        }
        i += 2;
    }
    c
}

/// Runs a command to completion; wall time and the child's peak resident
/// memory (from `wait4`).
fn measure(cmd: &mut Command) -> (Cost, String) {
    let start = Instant::now();
    let child = cmd
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn();
    let Ok(mut child) = child else {
        return (Cost::default(), String::new());
    };
    let mut stderr = String::new();
    if let Some(mut e) = child.stderr.take() {
        use std::io::Read;
        let _ = e.read_to_string(&mut stderr);
    }
    let mut status = 0;
    // SAFETY: rusage is plain data filled in by the kernel; the pid is our child's.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    let pid = child.id() as libc::pid_t;
    let r = unsafe { libc::wait4(pid, &mut status, 0, &mut usage) };
    let seconds = start.elapsed().as_secs_f64();
    let ok = r == pid && libc::WIFEXITED(status) && libc::WEXITSTATUS(status) == 0;
    (
        Cost {
            seconds,
            peak_kib: usage.ru_maxrss,
            ok,
        },
        stderr,
    )
}

/// Rays per second from rovray's statistics line.
fn rays_per_second(stderr: &str) -> Option<f64> {
    let line = stderr.lines().find(|l| l.contains("rays/s"))?;
    let before = line.split(" M rays/s traced").next()?;
    let n: f64 = before.rsplit('(').next()?.trim().parse().ok()?;
    Some(n * 1e6)
}

/// The render phase's seconds from rovray's statistics line.
fn render_seconds(stderr: &str) -> Option<f64> {
    let line = stderr.lines().find(|l| l.contains("rays/s"))?;
    let after = line.split(", render ").nth(1)?;
    after.split(" s").next()?.trim().parse().ok()
}

/// Sample scenes marked exact or close in docs/conformance.md.
fn corpus_scenes(root: &Path) -> Vec<PathBuf> {
    let text = std::fs::read_to_string(root.join("docs/conformance.md")).unwrap_or_default();
    let base = Path::new("/usr/share/povray-3.7/scenes");
    let latest = text.rsplit("## Latest run").next().unwrap_or("");
    latest
        .lines()
        .filter_map(|l| {
            let cells: Vec<&str> = l.split('|').map(str::trim).collect();
            (cells.len() > 3 && (cells[2] == "exact" || cells[2] == "close")).then(|| base.join(cells[1]))
        })
        .collect()
}

/// Writes a scene of `n` spheres on a grid covering the same area for any `n`.
fn sphere_scene(dir: &Path, n: usize) -> PathBuf {
    let side = (n as f64).sqrt().ceil() as usize;
    let step = 20.0 / side as f64;
    let mut s = String::from(
        "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\ncamera { location <0, 14, -18> look_at <0, 0, 0> }\n\
         light_source { <10, 30, -20> rgb 1 }\nplane { y, 0 pigment { rgb 0.8 } }\n",
    );
    for i in 0..n {
        let x = -10.0 + step * ((i % side) as f64 + 0.5);
        let z = -10.0 + step * ((i / side) as f64 + 0.5);
        s.push_str(&format!(
            "sphere {{ <{x:.5}, {r:.5}, {z:.5}>, {r:.5} pigment {{ rgb <1, 0.5, 0.2> }} finish {{ phong 0.5 }} }}\n",
            r = step * 0.45
        ));
    }
    let p = dir.join(format!("spheres_{n}.pov"));
    std::fs::write(&p, s).expect("write generated scene");
    p
}

/// Writes 100 000 spheres made by a `#while` loop with `rand` positions and
/// colours: the evaluator's cost per object statement.
fn while_spheres_scene(dir: &Path) -> PathBuf {
    let s = "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\ncamera { location <0, 0, -300> look_at 0 }\n\
             light_source { <100, 300, -200> rgb 1 }\n#declare R = seed(42);\n#declare I = 0;\n\
             #while (I < 100000)\n  sphere { <rand(R) * 200 - 100, rand(R) * 200 - 100, rand(R) * 200 - 100>, 0.5\n\
             \x20   pigment { rgb <rand(R), rand(R), rand(R)> } }\n  #declare I = I + 1;\n#end\n";
    let p = dir.join("while_spheres_100k.pov");
    std::fs::write(&p, s).expect("write generated scene");
    p
}

/// Seconds from a line of `text` holding `key`, read by `value`.
fn seconds_after(text: &str, key: &str, value: impl Fn(&str) -> Option<f64>) -> Option<f64> {
    text.lines().find(|l| l.contains(key)).and_then(value)
}

/// rovray's parse seconds ("rovray: parse 0.340 s, render …").
fn rovray_parse_seconds(stderr: &str) -> Option<f64> {
    seconds_after(stderr, "rovray: parse", |l| {
        l.split("parse ").nth(1)?.split(" s").next()?.trim().parse().ok()
    })
}

/// POV-Ray's "Parse Time: … (1.456 seconds)".
fn povray_parse_seconds(stderr: &str) -> Option<f64> {
    seconds_after(stderr, "Parse Time", |l| {
        l.rsplit('(').next()?.split(" seconds").next()?.trim().parse().ok()
    })
}

/// `--parse`: the best of three alternating parses of each generated scene.
fn parse_bench(c: &Config, work: &Path) {
    let scenes = [
        ("mesh2, 500k triangles", mesh2_scene(work)),
        ("100k spheres in `#while`", while_spheres_scene(work)),
    ];
    let mut table = String::from(
        "| scene | text MB | rovray parse s | POV-Ray Parse Time s | ratio | rovray MB/s |\n|---|---|---|---|---|---|\n",
    );
    println!(
        "{:<28} {:>8} {:>14} {:>14} {:>7} {:>11}",
        "scene", "text MB", "rovray parse", "POV-Ray parse", "ratio", "rovray MB/s"
    );
    for (name, path) in &scenes {
        let dir = path.parent().unwrap_or(Path::new("."));
        let file = path.file_name().unwrap_or_default().to_string_lossy().to_string();
        let args = [format!("+I{file}"), "+W16".into(), "+H12".into(), "-A".into()];
        let (mut best_rov, mut best_pov) = (f64::INFINITY, f64::INFINITY);
        for _ in 0..3 {
            let (_, err) = measure(
                Command::new(&c.rovray)
                    .args(&args)
                    .arg(format!("+O{}", work.join("parse.png").display()))
                    .current_dir(dir),
            );
            best_rov = best_rov.min(rovray_parse_seconds(&err).unwrap_or(f64::NAN));
            let (_, err) = measure(
                Command::new("povray")
                    .args(&args)
                    .args(["-D", "+L/usr/share/povray-3.7/include"])
                    .arg(format!("+O{}", work.join("parse.png").display()))
                    .current_dir(dir),
            );
            best_pov = best_pov.min(povray_parse_seconds(&err).unwrap_or(f64::NAN));
        }
        let mb = std::fs::metadata(path).map_or(0.0, |m| m.len() as f64 / 1e6);
        // The text rate says something only where the text is big.
        let rate = if mb >= 1.0 {
            format!("{:.1}", mb / best_rov)
        } else {
            "-".into()
        };
        println!(
            "{name:<28} {mb:>8.1} {best_rov:>14.3} {best_pov:>14.3} {:>7.3} {rate:>11}",
            best_rov / best_pov
        );
        table.push_str(&format!(
            "| {name} | {mb:.1} | {best_rov:.3} | {best_pov:.3} | {:.3} | {rate} |\n",
            best_rov / best_pov
        ));
    }
    if let Some(md) = &c.markdown {
        std::fs::write(md, table).expect("write markdown");
    }
}

/// Writes a 500 000-triangle mesh2: a 501 × 501 vertex grid with random
/// heights, two triangles per cell (about 18 MB of text).
fn mesh2_scene(dir: &Path) -> PathBuf {
    const N: usize = 501;
    let mut seed: u32 = 12345;
    let mut random = || {
        seed = seed.wrapping_mul(1_103_515_245).wrapping_add(12_345);
        (seed >> 16) as f64 / 65536.0
    };
    let mut s = String::from(
        "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\ncamera { location <0, 6, -9> look_at <0, 0, 0> }\n\
         light_source { <10, 30, -20> rgb 1 }\nmesh2 {\n  vertex_vectors { ",
    );
    s += &format!("{}", N * N);
    for j in 0..N {
        for i in 0..N {
            let x = i as f64 / (N - 1) as f64 * 10.0 - 5.0;
            let z = j as f64 / (N - 1) as f64 * 10.0 - 5.0;
            s += &format!(",\n<{x:.4}, {:.4}, {z:.4}>", random() * 0.3);
        }
    }
    s += &format!("\n  }}\n  face_indices {{ {}", 2 * (N - 1) * (N - 1));
    for j in 0..N - 1 {
        for i in 0..N - 1 {
            let a = j * N + i;
            s += &format!(",\n<{a}, {}, {}>,\n<{a}, {}, {}>", a + 1, a + N + 1, a + N + 1, a + N);
        }
    }
    s += "\n  }\n  pigment { rgb <0.9, 0.7, 0.4> }\n}\n";
    let p = dir.join("mesh2_500k.pov");
    std::fs::write(&p, s).expect("write generated scene");
    p
}

fn run_scene(c: &Config, scene: &Path, work: &Path) -> Row {
    let dir = scene.parent().unwrap_or(Path::new("."));
    let name = scene.file_name().unwrap_or_default().to_string_lossy().to_string();
    // The mesh2 case is measured at the size its target names.
    let (w, h) = if name.starts_with("mesh2_") { (640, 480) } else { c.size };
    let common = [
        format!("+I{name}"),
        format!("+W{w}"),
        format!("+H{h}"),
        format!("+A{}", c.aa),
    ];
    let (rovray, err) = measure(
        Command::new(&c.rovray)
            .args(&common)
            .arg(format!("+O{}", work.join("rov.png").display()))
            .current_dir(dir),
    );
    let render_with = |threads: Option<&str>| {
        let mut cmd = Command::new(&c.rovray);
        cmd.args(&common);
        if let Some(t) = threads {
            cmd.arg(t);
        }
        let (_, e) = measure(
            cmd.arg(format!("+O{}", work.join("rov1.png").display()))
                .current_dir(dir),
        );
        render_seconds(&e)
    };
    let mut two = render_seconds(&err);
    let mut one = render_with(Some("+WT1"));
    // Render phases under a second vary by tens of percent from run to
    // run on a shared machine: the best of three of each is compared.
    if two.is_some_and(|t| t < SHORT_RENDER) {
        for _ in 0..2 {
            two = best(two, render_with(None));
            one = best(one, render_with(Some("+WT1")));
        }
    }
    let render_phase = two.zip(one);
    let povray_run = || {
        measure(
            Command::new("povray")
                .args(&common)
                .args(["-D", "+L/usr/share/povray-3.7/include"])
                .arg(format!("+O{}", work.join("pov.png").display()))
                .current_dir(dir),
        )
        .0
    };
    let mut povray = povray_run();
    let mut rovray = rovray;
    // Further pairs, alternating, on a machine whose other tenants slow
    // single runs by tens of percent: the fastest of each renderer counts.
    for _ in 1..c.repeat {
        let (again, _) = measure(
            Command::new(&c.rovray)
                .args(&common)
                .arg(format!("+O{}", work.join("rov.png").display()))
                .current_dir(dir),
        );
        rovray = faster(rovray, again);
        povray = faster(povray, povray_run());
    }
    let shown = scene
        .strip_prefix("/usr/share/povray-3.7/scenes")
        .unwrap_or(scene)
        .display()
        .to_string();
    Row {
        name: shown,
        rovray,
        povray,
        rays_per_second: rays_per_second(&err),
        render_phase,
    }
}

/// Render phases shorter than this (seconds) are measured three times.
const SHORT_RENDER: f64 = 1.0;

/// The faster of two runs (a failed run only when both failed).
fn faster(a: Cost, b: Cost) -> Cost {
    match (a.ok, b.ok) {
        (true, true) if b.seconds < a.seconds => Cost {
            peak_kib: a.peak_kib.max(b.peak_kib),
            ..b
        },
        (true, true) => Cost {
            peak_kib: a.peak_kib.max(b.peak_kib),
            ..a
        },
        (false, true) => b,
        _ => a,
    }
}

/// The smaller of two optional times.
fn best(a: Option<f64>, b: Option<f64>) -> Option<f64> {
    match (a, b) {
        (Some(x), Some(y)) => Some(x.min(y)),
        (x, None) => x,
        (None, y) => y,
    }
}

/// At most `limit` of `scenes`, spread evenly over the sorted list so that
/// a short run still samples every folder.
fn evenly_spaced(scenes: Vec<PathBuf>, limit: usize) -> Vec<PathBuf> {
    if scenes.len() <= limit {
        return scenes;
    }
    let n = scenes.len();
    (0..limit).map(|i| scenes[i * n / limit].clone()).collect()
}

/// rovray's render phase with one thread over that with two, as text.
fn scaling(r: &Row) -> String {
    r.render_phase
        .map_or("-".into(), |(two, one)| format!("{:.2}", one / two))
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    if v.is_empty() {
        return f64::NAN;
    }
    let m = v.len() / 2;
    if v.len() % 2 == 1 {
        v[m]
    } else {
        (v[m - 1] + v[m]) / 2.0
    }
}

fn main() {
    let c = config();
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    if !c.rovray.exists() {
        eprintln!(
            "bench: no rovray at {} (cargo build --release first)",
            c.rovray.display()
        );
        std::process::exit(1);
    }
    let work = std::env::temp_dir().join(format!("rovray-bench-{}", std::process::id()));
    std::fs::create_dir_all(&work).expect("work folder");
    if c.parse {
        parse_bench(&c, &work);
        let _ = std::fs::remove_dir_all(&work);
        return;
    }
    let mut scenes = Vec::new();
    if c.corpus {
        let mut corpus = corpus_scenes(&root);
        if let Some(f) = &c.filter {
            corpus.retain(|s| s.to_string_lossy().contains(f.as_str()));
        }
        scenes.extend(evenly_spaced(corpus, c.limit));
    }
    if c.generated {
        for n in [100, 10_000, 100_000] {
            scenes.push(sphere_scene(&work, n));
        }
        scenes.push(mesh2_scene(&work));
    }
    let mut rows = Vec::new();
    println!(
        "{:<48} {:>9} {:>9} {:>7} {:>10} {:>10} {:>8} {:>8}",
        "scene", "rovray s", "povray s", "ratio", "rov MiB", "pov MiB", "Mrays/s", "1T/2T"
    );
    for s in &scenes {
        let r = run_scene(&c, s, &work);
        let ratio = r.rovray.seconds / r.povray.seconds;
        println!(
            "{:<48} {:>9.3} {:>9.3} {:>7.3} {:>10.1} {:>10.1} {:>8} {:>8}{}",
            r.name,
            r.rovray.seconds,
            r.povray.seconds,
            ratio,
            r.rovray.peak_kib as f64 / 1024.0,
            r.povray.peak_kib as f64 / 1024.0,
            r.rays_per_second.map_or("-".into(), |x| format!("{:.2}", x / 1e6)),
            scaling(&r),
            if r.rovray.ok && r.povray.ok { "" } else { "  (failed)" }
        );
        rows.push(r);
    }
    let mut ratios: Vec<f64> = rows
        .iter()
        .filter(|r| r.rovray.ok && r.povray.ok)
        .map(|r| r.rovray.seconds / r.povray.seconds)
        .collect();
    let geomean = (ratios.iter().map(|r| r.ln()).sum::<f64>() / ratios.len().max(1) as f64).exp();
    let slower = ratios.iter().filter(|&&r| r > 1.0).count();
    let med = median(&mut ratios);
    let mut speedups: Vec<f64> = rows
        .iter()
        .filter_map(|r| r.render_phase)
        .map(|(two, one)| one / two)
        .collect();
    let least_speedup = speedups.iter().copied().fold(f64::INFINITY, f64::min);
    let median_speedup = median(&mut speedups);
    println!(
        "\n{} scenes; ratio rovray/POV-Ray: median {med:.3}, geometric mean {geomean:.3}, slower than POV-Ray: {slower}",
        ratios.len()
    );
    println!("render phase, 1 thread / 2 threads: median {median_speedup:.2}, least {least_speedup:.2}");
    if let Some(md) = &c.markdown {
        let mut s = format!(
            "Size {}x{}, `+A{}`, fastest of {} alternating runs each; {} scenes; ratio rovray/POV-Ray: median **{med:.3}**, geometric mean **{geomean:.3}**, \
             scenes slower than POV-Ray: **{slower}**. rovray's render phase, 1 thread / 2 threads: median \
             **{median_speedup:.2}**, least **{least_speedup:.2}**.\n\n| scene | rovray s | POV-Ray s | ratio | rovray MiB | POV-Ray MiB | rovray Mrays/s | render 1T/2T |\n|---|---|---|---|---|---|---|---|\n",
            c.size.0,
            c.size.1,
            c.aa,
            c.repeat,
            ratios.len()
        );
        for r in &rows {
            s.push_str(&format!(
                "| {} | {:.3} | {:.3} | {:.3} | {:.1} | {:.1} | {} | {} |\n",
                r.name,
                r.rovray.seconds,
                r.povray.seconds,
                r.rovray.seconds / r.povray.seconds,
                r.rovray.peak_kib as f64 / 1024.0,
                r.povray.peak_kib as f64 / 1024.0,
                r.rays_per_second.map_or("-".into(), |x| format!("{:.2}", x / 1e6)),
                scaling(r)
            ));
        }
        std::fs::write(md, s).expect("write markdown");
    }
    let _ = std::fs::remove_dir_all(&work);
}
