//! POV-Ray's command line and INI options: `+W320 +H240 +Iscene.pov`
//! switches, `Key=Value` settings, INI files (with `[section]`s), and the
//! system INI POV-Ray itself reads first.

use rovray_render::{Curve, Format};
use std::path::{Path, PathBuf};

/// Where the image goes.
#[derive(Clone, Debug, PartialEq)]
pub enum Output {
    /// Input base name plus the format's extension, in the working folder.
    Default,
    /// This file.
    File(PathBuf),
    /// Standard output (`+O-`).
    Stdout,
}

/// Every option rovray understands, with POV-Ray's built-in defaults.
#[derive(Clone, Debug)]
pub struct Options {
    /// Scene file.
    pub input: Option<PathBuf>,
    /// Output target.
    pub output: Output,
    /// Whether to write a file at all (`-F` turns it off).
    pub output_to_file: bool,
    /// Image width.
    pub width: u32,
    /// Image height.
    pub height: u32,
    /// Anti-aliasing on.
    pub antialias: bool,
    /// Anti-aliasing threshold.
    pub aa_threshold: f64,
    /// Sampling method (1 or 2).
    pub aa_method: u32,
    /// Anti-aliasing depth.
    pub aa_depth: u32,
    /// Jitter on.
    pub jitter: bool,
    /// Jitter amount.
    pub jitter_amount: f64,
    /// Anti-aliasing gamma.
    pub aa_gamma: f64,
    /// File format.
    pub format: Format,
    /// Bits per colour channel.
    pub bits: u32,
    /// Alpha channel (`+UA`).
    pub alpha: bool,
    /// Include search folders, in order.
    pub library_paths: Vec<PathBuf>,
    /// `+K` clock value.
    pub clock: Option<f64>,
    /// Animation frame range.
    pub frames: (i64, i64),
    /// Animation clock range.
    pub clocks: (f64, f64),
    /// Initial language version (`+MV`).
    pub version: Option<f64>,
    /// `Declare=NAME=VALUE`.
    pub declares: Vec<(String, f64)>,
    /// Render threads (`+WT`).
    pub threads: Option<usize>,
    /// File gamma.
    pub file_gamma: Curve,
    /// Render quality.
    pub quality: i64,
    /// Print progress and statistics.
    pub verbose: bool,
    /// Options accepted but without effect in rovray, for a note.
    pub ignored: Vec<String>,
    /// File access: `--io-unrestricted` lifts POV-Ray's restrictions,
    /// `--io-read-only` forbids writing.
    pub io_policy: rovray_sdl::IoPolicy,
    /// Evaluator limits (`--max-nesting=N` and the others).
    pub limits: rovray_sdl::Limits,
    /// `+C`: continue an interrupted render from its state file.
    pub continue_trace: bool,
    /// Largest image, in pixels (`--max-pixels=N`).
    pub max_pixels: u64,
    /// Largest `max_trace_level` a scene may ask for (`--max-trace-level=N`).
    pub max_trace_level: u32,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            input: None,
            output: Output::Default,
            output_to_file: true,
            width: 160,
            height: 120,
            antialias: false,
            aa_threshold: 0.3,
            aa_method: 1,
            aa_depth: 3,
            jitter: true,
            jitter_amount: 1.0,
            aa_gamma: 2.5,
            format: Format::Png,
            bits: 8,
            alpha: false,
            library_paths: Vec::new(),
            clock: None,
            frames: (1, 1),
            clocks: (0.0, 1.0),
            version: None,
            declares: Vec::new(),
            threads: None,
            file_gamma: Curve::Srgb,
            quality: 9,
            verbose: true,
            ignored: Vec::new(),
            io_policy: rovray_sdl::IoPolicy::Restricted,
            limits: rovray_sdl::Limits::default(),
            continue_trace: false,
            max_pixels: 100_000_000,
            max_trace_level: 256,
        }
    }
}

/// INI files POV-Ray reads before the command line (the first that exists).
fn system_ini() -> Option<PathBuf> {
    let mut candidates = Vec::new();
    if let Some(p) = std::env::var_os("POVINI") {
        candidates.push(PathBuf::from(p));
    }
    candidates.push(PathBuf::from("povray.ini"));
    if let Some(home) = std::env::var_os("HOME") {
        candidates.push(Path::new(&home).join(".povray/3.7/povray.ini"));
    }
    candidates.push(PathBuf::from("/etc/povray/3.7/povray.ini"));
    candidates.into_iter().find(|p| p.is_file())
}

fn parse_bool(v: &str) -> bool {
    let v = v.trim().to_ascii_lowercase();
    v.is_empty()
        || ["on", "true", "yes", "1"]
            .iter()
            .any(|t| t.starts_with(&v) || v.starts_with(t))
}

/// The positive number of a `--max-…=N` option.
fn limit<T: std::str::FromStr + PartialOrd + Default>(v: &str, option: &str) -> Result<T, String> {
    match v.trim().parse::<T>() {
        Ok(n) if n > T::default() => Ok(n),
        _ => Err(format!(
            "--{option} needs a positive whole number, as in --{option}=1000"
        )),
    }
}

fn num<T: std::str::FromStr>(v: &str, what: &str) -> Result<T, String> {
    v.trim().parse().map_err(|_| format!("bad value '{v}' for {what}"))
}

impl Options {
    /// Options from the system INI and the arguments, processed left to right.
    pub fn from_args(args: &[String], read_system_ini: bool) -> Result<Options, String> {
        let mut o = Options::default();
        if read_system_ini {
            if let Some(ini) = system_ini() {
                o.read_ini(&ini, None)?;
            }
        }
        if let Some(inc) = std::env::var_os("POVINC") {
            o.add_library_path(PathBuf::from(inc));
        }
        for a in args {
            o.argument(a)?;
        }
        Ok(o)
    }

    fn add_library_path(&mut self, p: PathBuf) {
        if !self.library_paths.contains(&p) {
            self.library_paths.push(p);
        }
    }

    /// One command-line word.
    fn argument(&mut self, a: &str) -> Result<(), String> {
        if let Some(long) = a.strip_prefix("--") {
            return self.long_option(long);
        }
        if a.starts_with('+') || a.starts_with('-') {
            return self.switch(a);
        }
        if let Some((k, v)) = a.split_once('=') {
            return self.key(k, v);
        }
        if a.to_ascii_lowercase().ends_with(".pov") {
            self.input = Some(PathBuf::from(a));
            return Ok(());
        }
        if a.ends_with('/') {
            self.add_library_path(PathBuf::from(a));
            return Ok(());
        }
        let (file, section) = match a.find('[') {
            Some(i) if a.ends_with(']') => (&a[..i], Some(&a[i + 1..a.len() - 1])),
            _ => (a, None),
        };
        self.read_ini(Path::new(file), section)
    }

    /// A `--name` or `--name=value` option of rovray's own.
    fn long_option(&mut self, a: &str) -> Result<(), String> {
        let (name, value) = a.split_once('=').unwrap_or((a, ""));
        let l = &mut self.limits;
        match name {
            "io-unrestricted" => self.io_policy = rovray_sdl::IoPolicy::Unrestricted,
            "io-read-only" => self.io_policy = rovray_sdl::IoPolicy::ReadOnly,
            "max-macro-depth" => l.max_macro_depth = limit(value, name)?,
            "max-include-depth" => l.max_include_depth = limit(value, name)?,
            "max-loop-iterations" => l.max_loop_iterations = limit(value, name)?,
            "max-array-elements" => l.max_array_elements = limit(value, name)?,
            "max-string-length" => l.max_string_len = limit(value, name)?,
            "max-nesting" => l.max_nesting = limit(value, name)?,
            "max-object-depth" => l.max_object_depth = limit(value, name)?,
            "max-memory" => l.max_memory = limit::<usize>(value, name)?.saturating_mul(1 << 20),
            "max-pixels" => self.max_pixels = limit(value, name)?,
            "max-trace-level" => self.max_trace_level = limit(value, name)?,
            _ => return Err(format!("unknown option --{name}")),
        }
        Ok(())
    }

    /// Reads an INI file; options in `[sections]` apply only to the requested one.
    pub fn read_ini(&mut self, path: &Path, section: Option<&str>) -> Result<(), String> {
        let text =
            std::fs::read_to_string(path).map_err(|e| format!("cannot read INI file {}: {e}", path.display()))?;
        let mut active = true;
        for (n, raw) in text.lines().enumerate() {
            let line = raw.trim();
            if line.is_empty() || line.starts_with(';') || line.starts_with('#') {
                continue;
            }
            if line.starts_with('[') {
                let name = line.trim_start_matches('[').split(']').next().unwrap_or("");
                active = section.is_some_and(|s| s.eq_ignore_ascii_case(name));
                continue;
            }
            if !active {
                continue;
            }
            let res = if line.starts_with('+') || line.starts_with('-') {
                line.split_whitespace().try_for_each(|s| self.switch(s))
            } else if let Some((k, v)) = line.split_once('=') {
                self.key(k.trim(), &ini_value(v))
            } else {
                self.read_ini(&path.parent().unwrap_or(Path::new(".")).join(line), None)
            };
            res.map_err(|e| format!("{}:{}: {e}", path.display(), n + 1))?;
        }
        Ok(())
    }

    /// A `Key=Value` option.
    fn key(&mut self, k: &str, v: &str) -> Result<(), String> {
        let key = k.trim().to_ascii_lowercase();
        match key.as_str() {
            "input_file_name" => self.input = Some(PathBuf::from(v)),
            "output_file_name" => {
                self.output = if v == "-" {
                    Output::Stdout
                } else {
                    Output::File(PathBuf::from(v))
                }
            }
            "width" => self.width = num(v, k)?,
            "height" => self.height = num(v, k)?,
            "antialias" => self.antialias = parse_bool(v),
            "antialias_threshold" => self.aa_threshold = num(v, k)?,
            "sampling_method" => self.aa_method = num(v, k)?,
            "antialias_depth" => self.aa_depth = num(v, k)?,
            "jitter" => self.jitter = parse_bool(v),
            "jitter_amount" => self.jitter_amount = num(v, k)?,
            "antialias_gamma" => self.aa_gamma = num(v, k)?,
            "output_to_file" => self.output_to_file = parse_bool(v),
            "output_file_type" => self.file_type(v)?,
            "bits_per_color" | "bits_per_colour" => self.bits = num(v, k)?,
            "output_alpha" => self.alpha = parse_bool(v),
            "library_path" => self.add_library_path(PathBuf::from(v)),
            "clock" => self.clock = Some(num(v, k)?),
            "initial_frame" => self.frames.0 = num(v, k)?,
            "final_frame" => self.frames.1 = num(v, k)?,
            "initial_clock" => self.clocks.0 = num(v, k)?,
            "final_clock" => self.clocks.1 = num(v, k)?,
            "version" => self.version = Some(num(v, k)?),
            "declare" => {
                let (name, value) = v
                    .split_once('=')
                    .ok_or_else(|| format!("Declare needs NAME=VALUE, got '{v}'"))?;
                self.declares.push((name.trim().to_string(), num(value, "Declare")?));
            }
            "work_threads" => self.threads = Some(num(v, k)?),
            "quality" => self.quality = num(v, k)?,
            "verbose" => self.verbose = parse_bool(v),
            "continue_trace" => self.continue_trace = parse_bool(v),
            "file_gamma" => self.file_gamma = gamma(v)?,
            "include_ini" => self.read_ini(Path::new(v), None)?,
            "display"
            | "pause_when_done"
            | "display_gamma"
            | "bounding"
            | "bounding_threshold"
            | "remove_bounds"
            | "split_unions"
            | "render_block_size"
            | "bounding_method"
            | "render_pattern"
            | "render_block_step"
            | "warning_level"
            | "all_console"
            | "all_file"
            | "debug_console"
            | "debug_file"
            | "fatal_console"
            | "fatal_file"
            | "render_console"
            | "render_file"
            | "statistic_console"
            | "statistic_file"
            | "warning_console"
            | "warning_file"
            | "test_abort"
            | "test_abort_count"
            | "cyclic_animation"
            | "subset_start_frame"
            | "subset_end_frame"
            | "frame_step"
            | "create_ini"
            | "high_reproducibility"
            | "preview_start_size"
            | "preview_end_size"
            | "draw_vistas"
            | "light_buffer"
            | "vista_buffer"
            | "dither"
            | "dither_method" => self.ignored.push(k.trim().to_string()),
            _ => return Err(format!("Unknown key '{}' in INI file or option", k.trim())),
        }
        Ok(())
    }

    fn file_type(&mut self, v: &str) -> Result<(), String> {
        let mut chars = v.trim().chars();
        let t = chars.next().map(|c| c.to_ascii_uppercase());
        self.format = match t {
            Some('N') | None => Format::Png,
            Some('P') => Format::Ppm,
            Some('E') => Format::Exr,
            Some(other) => {
                return Err(format!(
                    "output file type '{other}' is not supported yet (use N, P or E)"
                ))
            }
        };
        let rest: String = chars.collect();
        let digits: String = rest.chars().take_while(|c| c.is_ascii_digit()).collect();
        if !digits.is_empty() {
            self.bits = num(&digits, "bits per colour")?;
        }
        Ok(())
    }

    /// A `+X…` / `-X…` switch.
    fn switch(&mut self, s: &str) -> Result<(), String> {
        let on = s.starts_with('+');
        let body = &s[1..];
        let upper = body.to_ascii_uppercase();
        let val = |n: usize| body[n..].trim_matches('"').to_string();
        let has_value = |n: usize| body.len() > n;
        macro_rules! is {
            ($p:literal) => {
                upper.starts_with($p)
            };
        }
        if is!("AM") && has_value(2) {
            self.aa_method = num(&val(2), "+AM")?;
        } else if is!("AG") && has_value(2) {
            self.aa_gamma = num(&val(2), "+AG")?;
        } else if is!("A") {
            self.antialias = on;
            if has_value(1) {
                let v = val(1);
                if !v.starts_with('0') && !v.starts_with('.') {
                    return Err(format!("Failed to parse command-line option {s}"));
                }
                self.aa_threshold = num(&v, "+A")?;
            }
        } else if is!("UA") {
            self.alpha = on;
        } else if is!("WT") && has_value(2) {
            self.threads = Some(num(&val(2), "+WT")?);
        } else if is!("WL") {
            self.ignored.push(s.to_string());
        } else if is!("W") && has_value(1) {
            self.width = num(&val(1), "+W")?;
        } else if is!("HI") || is!("HR") {
            self.ignored.push(s.to_string());
        } else if is!("H") && has_value(1) {
            self.height = num(&val(1), "+H")?;
        } else if is!("I") && has_value(1) {
            self.input = Some(PathBuf::from(val(1)));
        } else if is!("O") && has_value(1) {
            let v = val(1);
            self.output = if v == "-" {
                Output::Stdout
            } else {
                Output::File(PathBuf::from(v))
            };
        } else if is!("F") {
            self.output_to_file = on;
            if has_value(1) {
                self.file_type(&val(1))?;
            }
        } else if is!("L") && has_value(1) {
            self.add_library_path(PathBuf::from(val(1)));
        } else if is!("KFI") && has_value(3) {
            self.frames.0 = num(&val(3), "+KFI")?;
        } else if is!("KFF") && has_value(3) {
            self.frames.1 = num(&val(3), "+KFF")?;
        } else if is!("KI") && has_value(2) {
            self.clocks.0 = num(&val(2), "+KI")?;
        } else if is!("KF") && has_value(2) {
            self.clocks.1 = num(&val(2), "+KF")?;
        } else if is!("KC") || is!("KLA") {
            self.ignored.push(s.to_string());
        } else if is!("K") && has_value(1) {
            self.clock = Some(num(&val(1), "+K")?);
        } else if is!("MV") && has_value(2) {
            self.version = Some(num(&val(2), "+MV")?);
        } else if is!("R") && !is!("RF") && !is!("RP") && !is!("RS") && !is!("RVP") && has_value(1) {
            self.aa_depth = num(&val(1), "+R")?;
        } else if is!("J") {
            self.jitter = on;
            if has_value(1) {
                self.jitter_amount = num(&val(1), "+J")?;
            }
        } else if is!("Q") && has_value(1) {
            self.quality = num(&val(1), "+Q")?;
        } else if is!("V") {
            self.verbose = on;
        } else if s.len() == 2 && is!("C") {
            self.continue_trace = on;
        } else if is!("D")
            || is!("P")
            || is!("X")
            || is!("B")
            || is!("MB")
            || is!("UR")
            || is!("SU")
            || is!("G")
            || is!("TH")
            || is!("RF")
            || is!("RP")
            || is!("RS")
            || is!("RVP")
            || is!("SF")
            || is!("EF")
            || is!("STP")
        {
            self.ignored.push(s.to_string());
        } else if is!("SC") || is!("EC") || is!("SR") || is!("ER") {
            return Err(format!("partial renders ({s}) are not supported yet"));
        } else {
            return Err(format!("Unknown switch {s}"));
        }
        Ok(())
    }
}

fn gamma(v: &str) -> Result<Curve, String> {
    if v.trim().eq_ignore_ascii_case("srgb") {
        Ok(Curve::Srgb)
    } else {
        Ok(Curve::power(num(v, "File_Gamma")?))
    }
}

/// An INI value: quoted, or up to white space or a comment.
fn ini_value(v: &str) -> String {
    let v = v.trim();
    if let Some(rest) = v.strip_prefix('"').or_else(|| v.strip_prefix('\'')) {
        return rest.split(['"', '\'']).next().unwrap_or("").to_string();
    }
    v.split([';', '#'])
        .next()
        .unwrap_or("")
        .split_whitespace()
        .next()
        .unwrap_or("")
        .to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(args: &[&str]) -> Options {
        let a: Vec<String> = args.iter().map(|s| s.to_string()).collect();
        Options::from_args(&a, false).unwrap()
    }

    #[test]
    fn povray_switches() {
        let o = parse(&[
            "+Iscene.pov",
            "+Oout.png",
            "+W320",
            "+H240",
            "-A",
            "+FN16",
            "+L/tmp/inc",
        ]);
        assert_eq!(o.input, Some(PathBuf::from("scene.pov")));
        assert_eq!(o.output, Output::File(PathBuf::from("out.png")));
        assert_eq!((o.width, o.height), (320, 240));
        assert!(!o.antialias);
        assert_eq!((o.format, o.bits), (Format::Png, 16));
        assert_eq!(o.library_paths, vec![PathBuf::from("/tmp/inc")]);
        let o = parse(&["+A0.3", "+AM2", "+R4", "-J", "+FE", "+UA"]);
        assert!(o.antialias && o.aa_threshold == 0.3 && o.aa_method == 2 && o.aa_depth == 4 && !o.jitter);
        assert!(o.alpha && o.format == Format::Exr);
    }

    #[test]
    fn threshold_must_be_written_as_a_fraction() {
        let a = vec!["+A1".to_string()];
        assert!(Options::from_args(&a, false).is_err());
    }

    #[test]
    fn ini_keys_and_plain_words() {
        let o = parse(&["Width=64", "Height=48", "Antialias=on", "scene.pov", "Declare=K=2.5"]);
        assert_eq!((o.width, o.height), (64, 48));
        assert!(o.antialias);
        assert_eq!(o.input, Some(PathBuf::from("scene.pov")));
        assert_eq!(o.declares, vec![("K".to_string(), 2.5)]);
    }

    #[test]
    fn ini_files_with_sections() {
        let dir = std::env::temp_dir().join(format!("rovray-ini-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let ini = dir.join("t.ini");
        std::fs::write(&ini, "Width=10 ; comment\n+H20\n[big]\nWidth=1000\n").unwrap();
        let mut o = Options::default();
        o.read_ini(&ini, None).unwrap();
        assert_eq!((o.width, o.height), (10, 20));
        o.read_ini(&ini, Some("big")).unwrap();
        assert_eq!(o.width, 1000);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
