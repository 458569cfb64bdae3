//! Built-in constants and functions of scene expressions (float, vector and
//! string functions), with POV-Ray's argument conventions and edge cases.

use super::stream::Tok;
use super::{PResult, Parser};
use crate::diagnostic::Diagnostic;
use crate::keywords::Keyword;
use crate::lexer::{Punct, TokenKind};
use crate::value::{Num, Value};

/// Keywords that can start a numeric expression.
pub(super) fn is_numeric_keyword(k: Keyword) -> bool {
    use Keyword::*;
    matches!(
        k,
        Abs | Acos
            | Acosh
            | Asc
            | Asin
            | Asinh
            | Atan
            | Atan2
            | Atanh
            | BitwiseAnd
            | BitwiseOr
            | BitwiseXor
            | Ceil
            | Clock
            | ClockOn
            | Cos
            | Cosh
            | Defined
            | Degrees
            | DimensionSize
            | Dimensions
            | Div
            | Exp
            | False
            | FileExists
            | Floor
            | Int
            | Ln
            | Log
            | Max
            | Min
            | Mod
            | No
            | Now
            | Off
            | On
            | Pi
            | Pow
            | Radians
            | Rand
            | Seed
            | Select
            | Sin
            | Sinh
            | Sqrt
            | Strcmp
            | Strlen
            | Tan
            | Tanh
            | True
            | Val
            | Vdot
            | Version
            | Vlength
            | Yes
            | X
            | Y
            | Z
            | U
            | V
            | T
            | Vcross
            | Vnormalize
            | Vrotate
            | VaxisRotate
            | Vturbulence
            | Trace
            | Inside
            | MinExtent
            | MaxExtent
    )
}

impl Parser {
    fn args_open(&mut self) -> PResult<()> {
        self.expect(Punct::LParen).map(|_| ())
    }

    fn args_close(&mut self) -> PResult<()> {
        self.expect(Punct::RParen).map(|_| ())
    }

    /// `( F )`: one-argument functions take a full expression.
    fn one_float(&mut self) -> PResult<f64> {
        self.args_open()?;
        let v = self.parse_float_full()?;
        self.args_close()?;
        Ok(v)
    }

    /// `( F, F, … )` with at least `min` additive arguments.
    fn floats(&mut self, min: usize, max: usize, at: Tok) -> PResult<Vec<f64>> {
        self.args_open()?;
        let mut v = Vec::new();
        loop {
            v.push(self.parse_float()?);
            if v.len() == max || !self.accept(Punct::Comma)? {
                break;
            }
        }
        self.args_close()?;
        if v.len() < min {
            return self.err(
                at.span,
                format!(
                    "{} needs at least {min} arguments",
                    at.keyword().map_or("", |k| k.as_str())
                ),
            );
        }
        Ok(v)
    }

    fn vector_arg(&mut self) -> PResult<rovray_scene::glam::DVec3> {
        self.parse_vector()
    }

    /// The renderer's parse-time services, or an "unsupported" error for
    /// the function `t` when the parser runs without them.
    fn services(&mut self, t: Tok) -> PResult<super::Services> {
        match &self.options.services {
            Some(s) => Ok(s.clone()),
            None => {
                let what = format!("{}() without a renderer", t.keyword().map_or("", |k| k.as_str()));
                Err(self.diag(Diagnostic::unsupported(t.span, &what)))
            }
        }
    }

    /// An object identifier argument.
    fn object_arg(&mut self) -> PResult<std::rc::Rc<rovray_scene::Object>> {
        let t = self.next()?;
        if let TokenKind::Ident(sym) = t.kind {
            match self.scopes.lookup(sym) {
                Some(Value::Object(o)) => return Ok(o.clone()),
                Some(Value::Unsupported(d)) => {
                    let d = d.clone();
                    return Err(self.unsupported_use(sym, t, &d));
                }
                _ => {}
            }
        }
        self.expected("'object identifier'", t)
    }

    /// `trace(OBJECT, START, DIRECTION [, NORMAL])`.
    fn trace_call(&mut self, t: Tok) -> PResult<Num> {
        let services = self.services(t)?;
        self.args_open()?;
        let o = self.object_arg()?;
        self.expect(Punct::Comma)?;
        let start = self.vector_arg()?;
        self.expect(Punct::Comma)?;
        let dir = self.vector_arg()?;
        let normal_sym = if self.accept(Punct::Comma)? {
            let n = self.next()?;
            match n.kind {
                TokenKind::Ident(sym) => Some(sym),
                _ => return self.expected("'vector identifier'", n),
            }
        } else {
            None
        };
        self.args_close()?;
        let (point, normal) = services.0.trace(&o, start, dir.normalize()).unwrap_or_default();
        if let Some(sym) = normal_sym {
            let v = Value::Num(Num::vec3(normal.x, normal.y, normal.z));
            let r = match self.scopes.find(sym) {
                Some(place) => self.scopes.set(&place, v),
                None => self.scopes.declare(sym, v),
            };
            if r.is_err() {
                return self.err(t.span, "Cannot assign the surface normal to this identifier.");
            }
        }
        Ok(Num::vec3(point.x, point.y, point.z))
    }

    /// A numeric primary that starts with keyword `k`.
    /// The value of a keyword that stands for a value fixed for the whole
    /// parse (`x`, `pi`, `clock` …; not `version`, which `#version`
    /// changes, nor `now`).
    pub(super) fn constant_keyword(&self, k: Keyword) -> Option<Num> {
        use Keyword::*;
        let f = Num::float;
        Some(match k {
            X => Num::vec3(1.0, 0.0, 0.0),
            Y => Num::vec3(0.0, 1.0, 0.0),
            Z => Num::vec3(0.0, 0.0, 1.0),
            U => Num::vector(&[1.0, 0.0]),
            V => Num::vector(&[0.0, 1.0]),
            T => Num::vector(&[0.0, 0.0, 0.0, 1.0]),
            Pi => f(std::f64::consts::PI),
            True | Yes | On => f(1.0),
            False | No | Off => f(0.0),
            Clock => f(self.options.clock),
            ClockOn => f(if self.options.clock_on { 1.0 } else { 0.0 }),
            _ => return None,
        })
    }

    /// A one-argument float function `k` (see [`is_one_float_function`])
    /// of `v`, its keyword at `at`.
    pub(super) fn apply_one_float(&mut self, k: Keyword, v: f64, at: rovray_scene::Span) -> PResult<Num> {
        use Keyword::*;
        let deg = std::f64::consts::PI / 180.0;
        Ok(Num::float(match k {
            Abs => v.abs(),
            Acos | Asin => {
                let mut v = v;
                if !(-1.0..=1.0).contains(&v) {
                    self.warn(at, format!("Domain error in {}.", k.as_str()));
                    v = v.clamp(-1.0, 1.0);
                }
                if k == Acos {
                    v.acos()
                } else {
                    v.asin()
                }
            }
            Atan => v.atan(),
            Sin => v.sin(),
            Cos => v.cos(),
            Tan => v.tan(),
            Sinh => v.sinh(),
            Cosh => v.cosh(),
            Tanh => v.tanh(),
            Asinh => v.asinh(),
            Acosh => v.acosh(),
            Atanh => v.atanh(),
            Ceil => v.ceil(),
            Floor => v.floor(),
            Int => v.trunc(),
            Degrees => v / deg,
            Radians => v * deg,
            Exp => v.exp(),
            Ln | Log => {
                if v <= 0.0 {
                    return self.err(at, format!("ln of negative number {v:.6}"));
                }
                if k == Ln {
                    v.ln()
                } else {
                    v.log10()
                }
            }
            Sqrt => {
                if v < 0.0 {
                    return self.err(at, format!("sqrt of negative number {v:.6}"));
                }
                v.sqrt()
            }
            _ => unreachable!("not a one-argument float function"),
        }))
    }

    /// A float function `k` of several arguments (see
    /// [`floats_function_arity`]) of `a`, its keyword at `at`.
    pub(super) fn apply_floats(&mut self, k: Keyword, a: &[f64], at: rovray_scene::Span) -> PResult<Num> {
        use Keyword::*;
        Ok(Num::float(match k {
            Atan2 => {
                if a[0] == 0.0 && a[1] == 0.0 {
                    return self.err(at, "Domain error in atan2!");
                }
                a[0].atan2(a[1])
            }
            Div => {
                let q = a[0] / a[1];
                if q.is_finite() {
                    q.trunc()
                } else {
                    -2147483648.0
                }
            }
            Mod => a[0] % a[1],
            Pow => {
                if a[0] == 0.0 && a[1] == 0.0 {
                    return self.err(at, "Domain error.");
                }
                a[0].powf(a[1])
            }
            Min | Max => {
                let init = if k == Min { f64::INFINITY } else { f64::NEG_INFINITY };
                a.iter().fold(init, |m, &x| if k == Min { m.min(x) } else { m.max(x) })
            }
            Select => {
                if a.len() == 3 {
                    if a[0] < 0.0 {
                        a[1]
                    } else {
                        a[2]
                    }
                } else if a[0] < 0.0 {
                    a[1]
                } else if a[0] == 0.0 {
                    a[2]
                } else {
                    a[3]
                }
            }
            BitwiseAnd | BitwiseOr | BitwiseXor => {
                let ints = a.iter().map(|&x| x as i64 as i32);
                let r = match k {
                    BitwiseAnd => ints.fold(-1i32, |m, x| m & x),
                    BitwiseOr => ints.fold(0, |m, x| m | x),
                    _ => ints.fold(0, |m, x| m ^ x),
                };
                r as f64
            }
            _ => unreachable!("not a float function of several arguments"),
        }))
    }

    pub(super) fn keyword_primary(&mut self, k: Keyword, t: Tok) -> PResult<Num> {
        use Keyword::*;
        if let Some(n) = self.constant_keyword(k) {
            return Ok(n);
        }
        if is_one_float_function(k) {
            let v = self.one_float()?;
            return self.apply_one_float(k, v, t.span);
        }
        if let Some((min, max)) = floats_function_arity(k) {
            let a = self.floats(min, max, t)?;
            return self.apply_floats(k, &a, t.span);
        }
        let f = Num::float;
        Ok(match k {
            Version => f(self.version.number as f64 / 100.0),
            Now => {
                let secs = std::time::SystemTime::now()
                    .duration_since(std::time::UNIX_EPOCH)
                    .map_or(0.0, |d| d.as_secs_f64());
                f((secs - 946_684_800.0) / 86_400.0)
            }
            Vdot => {
                self.args_open()?;
                let a = self.vector_arg()?;
                self.expect(Punct::Comma)?;
                let b = self.vector_arg()?;
                self.args_close()?;
                f(a.dot(b))
            }
            Vlength => {
                self.args_open()?;
                let a = self.vector_arg()?;
                self.args_close()?;
                f(a.length())
            }
            Vcross => {
                self.args_open()?;
                let a = self.vector_arg()?;
                self.expect(Punct::Comma)?;
                let b = self.vector_arg()?;
                self.args_close()?;
                let c = a.cross(b);
                Num::vec3(c.x, c.y, c.z)
            }
            Vnormalize => {
                self.args_open()?;
                let a = self.vector_arg()?;
                self.args_close()?;
                let l = a.length();
                if l == 0.0 {
                    self.warn(t.span, "Normalizing zero-length vector.");
                    Num::vec3(0.0, 0.0, 0.0)
                } else {
                    let c = a / l;
                    Num::vec3(c.x, c.y, c.z)
                }
            }
            Trace => self.trace_call(t)?,
            Inside => {
                let services = self.services(t)?;
                self.args_open()?;
                let o = self.object_arg()?;
                self.expect(Punct::Comma)?;
                let p = self.vector_arg()?;
                self.args_close()?;
                f(if services.0.inside(&o, p) { 1.0 } else { 0.0 })
            }
            MinExtent | MaxExtent => {
                let services = self.services(t)?;
                self.args_open()?;
                let o = self.object_arg()?;
                self.args_close()?;
                let (lo, hi) = services.0.extent(&o);
                let c = if k == MinExtent { lo } else { hi };
                Num::vec3(c.x, c.y, c.z)
            }
            Vturbulence => {
                let services = self.services(t)?;
                self.args_open()?;
                let lambda = self.parse_float()?;
                self.expect(Punct::Comma)?;
                let omega = self.parse_float()?;
                self.expect(Punct::Comma)?;
                let octaves = self.parse_float()?;
                self.expect(Punct::Comma)?;
                let p = self.vector_arg()?;
                self.args_close()?;
                let c = services
                    .0
                    .vturbulence(lambda, omega, octaves.clamp(1.0, 10.0) as u32, p);
                Num::vec3(c.x, c.y, c.z)
            }
            Vrotate => {
                self.args_open()?;
                let a = self.vector_arg()?;
                self.expect(Punct::Comma)?;
                let r = self.vector_arg()?;
                self.args_close()?;
                let c = rovray_scene::Transform::rotation(r).point(a);
                Num::vec3(c.x, c.y, c.z)
            }
            VaxisRotate => {
                self.args_open()?;
                let a = self.vector_arg()?;
                self.expect(Punct::Comma)?;
                let axis = self.vector_arg()?;
                self.expect(Punct::Comma)?;
                let d = self.parse_float()?;
                self.args_close()?;
                let c = rovray_scene::Transform::axis_rotation(axis, d).point(a);
                Num::vec3(c.x, c.y, c.z)
            }
            Strlen => {
                self.args_open()?;
                let s = self.parse_string()?;
                self.args_close()?;
                f(s.chars().count() as f64)
            }
            Strcmp => {
                self.args_open()?;
                let a = self.parse_string()?;
                self.expect(Punct::Comma)?;
                let b = self.parse_string()?;
                self.args_close()?;
                f(super::expr::string_difference(&a, &b) as f64)
            }
            Asc => {
                self.args_open()?;
                let s = self.parse_string()?;
                self.args_close()?;
                f(s.chars().next().map_or(0.0, |c| c as u32 as f64))
            }
            Val => {
                self.args_open()?;
                let s = self.parse_string()?;
                self.args_close()?;
                f(c_atof(&s))
            }
            FileExists => {
                self.args_open()?;
                let s = self.parse_raw_string()?;
                self.args_close()?;
                let found = std::path::Path::new(&s).is_absolute() && std::path::Path::new(&s).is_file()
                    || self.options.working_dir.join(&s).is_file()
                    || self.options.library_paths.iter().any(|d| d.join(&s).is_file());
                f(if found { 1.0 } else { 0.0 })
            }
            Defined => {
                self.args_open()?;
                let d = self.defined_name()?;
                self.args_close()?;
                f(if d { 1.0 } else { 0.0 })
            }
            Dimensions | DimensionSize => {
                self.args_open()?;
                let a = self.next()?;
                let dims = match a.kind {
                    TokenKind::Ident(sym) => match self.scopes.lookup(sym) {
                        Some(Value::Array(arr)) => arr.dims.clone(),
                        _ => return self.expected("'array identifier'", a),
                    },
                    _ => return self.expected("'array identifier'", a),
                };
                let r = if k == Dimensions {
                    dims.len() as f64
                } else {
                    self.expect(Punct::Comma)?;
                    let n = self.parse_float()? as i64;
                    if n >= 1 && (n as usize) <= dims.len() {
                        dims[n as usize - 1] as f64
                    } else {
                        0.0
                    }
                };
                self.args_close()?;
                f(r)
            }
            Seed => {
                let s = self.one_float()?;
                self.random_streams.push(s as i64 as i32 as u32);
                f((self.random_streams.len() - 1) as f64)
            }
            Rand => {
                let i = self.one_float()?;
                self.rand_step(i, t.span)?
            }
            _ => return self.expected("'numeric expression'", t),
        })
    }

    /// `rand(i)`: the next number of random stream `i` (`rand` at `at`).
    pub(super) fn rand_step(&mut self, i: f64, at: rovray_scene::Span) -> PResult<Num> {
        let idx = i as i64;
        if idx < 0 || idx as usize >= self.random_streams.len() {
            return self.err(at, "Illegal random number generator.");
        }
        let s = &mut self.random_streams[idx as usize];
        *s = s.wrapping_mul(1_812_433_253).wrapping_add(12345);
        Ok(Num::float(*s as f64 / 4_294_967_295.0))
    }

    /// A string function whose keyword `k` was read.
    pub(super) fn string_function(&mut self, k: Keyword, t: Tok) -> PResult<String> {
        use Keyword::*;
        self.args_open()?;
        let s = (|p: &mut Self| -> PResult<String> {
            Ok(match k {
                Str => {
                    let v = p.parse_float()?;
                    p.expect(Punct::Comma)?;
                    let w = p.parse_float()? as i64;
                    p.expect(Punct::Comma)?;
                    let prec = p.parse_float()? as i64;
                    format_float(v, w, prec)
                }
                Vstr => {
                    let n = (p.parse_float()? as i64).clamp(2, 5) as usize;
                    p.expect(Punct::Comma)?;
                    let v = p.parse_additive()?.promote(5);
                    p.expect(Punct::Comma)?;
                    let sep = p.parse_string()?;
                    p.expect(Punct::Comma)?;
                    let w = p.parse_float()? as i64;
                    p.expect(Punct::Comma)?;
                    let prec = p.parse_float()? as i64;
                    let parts: Vec<String> = (0..n).map(|i| format_float(v.v[i], w, prec)).collect();
                    parts.join(&sep)
                }
                Concat => {
                    let mut out = p.parse_string()?;
                    while p.accept(Punct::Comma)? {
                        out.push_str(&p.parse_string()?);
                    }
                    out
                }
                Chr => {
                    let c = p.parse_float()? as i64;
                    match u32::try_from(c).ok().filter(|&c| c <= 65535).and_then(char::from_u32) {
                        Some(ch) => ch.to_string(),
                        None => return p.err(t.span, "Illegal parameters in chr."),
                    }
                }
                Substr => {
                    let s: Vec<char> = p.parse_string()?.chars().collect();
                    p.expect(Punct::Comma)?;
                    let start = p.parse_float()? as i64;
                    p.expect(Punct::Comma)?;
                    let len = p.parse_float()? as i64;
                    if start < 1 || len < 0 || (start - 1 + len) as usize > s.len() {
                        return p.err(t.span, "Illegal parameters in substr.");
                    }
                    s[(start - 1) as usize..(start - 1 + len) as usize].iter().collect()
                }
                Strupr => p.parse_string()?.to_uppercase(),
                Strlwr => p.parse_string()?.to_lowercase(),
                Datetime => {
                    let days = p.parse_float()?;
                    let fmt = if p.accept(Punct::Comma)? {
                        Some(p.parse_string()?)
                    } else {
                        None
                    };
                    format_datetime(days, fmt.as_deref())
                }
                _ => unreachable!("string function"),
            })
        })(self)?;
        self.args_close()?;
        if s.len() > self.options.limits.max_string_len {
            return Err(self.diag(Diagnostic::error(
                t.span,
                format!(
                    "String too long: more than {} characters (limit --max-string-length)",
                    self.options.limits.max_string_len
                ),
            )));
        }
        Ok(s)
    }
}

/// C's `atof`: leading spaces skipped, the longest numeric prefix read.
fn c_atof(s: &str) -> f64 {
    let s = s.trim_start();
    let bytes = s.as_bytes();
    let mut end = 0;
    let mut best = 0.0;
    while end < bytes.len() {
        end += 1;
        if let Ok(v) = s[..end].parse::<f64>() {
            best = v;
        } else if !matches!(bytes[end - 1], b'e' | b'E' | b'+' | b'-' | b'.') {
            break;
        }
    }
    best
}

/// printf's `%W.Pf`: `W < 0` pads with zeros to `|W|`, `P < 0` means 6.
/// Widths past 65,536 and precisions past 1024 are cut to those, so that a
/// stray `str(X, 1e18, 0)` cannot ask for an exabyte.
pub(super) fn format_float(v: f64, width: i64, precision: i64) -> String {
    let p = if precision < 0 {
        6
    } else {
        (precision as usize).min(1024)
    };
    let mut s = format!("{v:.p$}");
    if s.len() > 255 {
        s = format!("{v:e}");
    }
    let w = (width.unsigned_abs() as usize).min(1 << 16);
    if s.len() < w {
        if width < 0 {
            let (sign, digits) = if let Some(d) = s.strip_prefix('-') {
                ("-", d.to_string())
            } else {
                ("", s.clone())
            };
            s = format!("{sign}{}{digits}", "0".repeat(w - s.len()));
        } else {
            s = format!("{}{s}", " ".repeat(w - s.len()));
        }
    }
    s
}

/// `datetime(days [, format])`: days since 2000-01-01 UTC, strftime-like.
fn format_datetime(days: f64, fmt: Option<&str>) -> String {
    let secs = (days * 86_400.0).round() as i64 + 946_684_800;
    let (day_count, rem) = (secs.div_euclid(86_400), secs.rem_euclid(86_400));
    let (h, m, s) = (rem / 3600, rem % 3600 / 60, rem % 60);
    // Civil date from days since 1970-01-01 (Howard Hinnant's algorithm).
    let z = day_count + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let mo = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(mo <= 2);
    let fmt = fmt.unwrap_or("%Y-%m-%d %H:%M:%SZ");
    let mut out = String::new();
    let mut it = fmt.chars();
    while let Some(c) = it.next() {
        if c != '%' {
            out.push(c);
            continue;
        }
        match it.next() {
            Some('Y') => out.push_str(&format!("{y:04}")),
            Some('y') => out.push_str(&format!("{:02}", y % 100)),
            Some('m') => out.push_str(&format!("{mo:02}")),
            Some('d') => out.push_str(&format!("{d:02}")),
            Some('H') => out.push_str(&format!("{h:02}")),
            Some('M') => out.push_str(&format!("{m:02}")),
            Some('S') => out.push_str(&format!("{s:02}")),
            Some('%') => out.push('%'),
            Some(other) => {
                out.push('%');
                out.push(other);
            }
            None => out.push('%'),
        }
    }
    out
}

/// Keywords of float functions of one full-expression argument, valued
/// by [`Parser::apply_one_float`].
pub(super) fn is_one_float_function(k: Keyword) -> bool {
    use Keyword::*;
    matches!(
        k,
        Abs | Acos
            | Asin
            | Atan
            | Sin
            | Cos
            | Tan
            | Sinh
            | Cosh
            | Tanh
            | Asinh
            | Acosh
            | Atanh
            | Ceil
            | Floor
            | Int
            | Degrees
            | Radians
            | Exp
            | Ln
            | Log
            | Sqrt
    )
}

/// The fewest and most additive arguments of the float functions valued
/// by [`Parser::apply_floats`].
pub(super) fn floats_function_arity(k: Keyword) -> Option<(usize, usize)> {
    use Keyword::*;
    Some(match k {
        Atan2 | Div | Mod | Pow => (2, 2),
        Min | Max | BitwiseAnd | BitwiseOr | BitwiseXor => (1, usize::MAX),
        Select => (3, 4),
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn str_formats_like_printf() {
        assert_eq!(format_float(1.23456, 0, -1), "1.234560");
        assert_eq!(format_float(1.23456, 8, 2), "    1.23");
        assert_eq!(format_float(1.23456, -8, 2), "00001.23");
        assert_eq!(format_float(-2.5, 5, 0), "   -2");
    }

    #[test]
    fn val_reads_a_numeric_prefix() {
        assert_eq!(c_atof("abc"), 0.0);
        assert_eq!(c_atof(" -1.5e1x"), -15.0);
    }

    #[test]
    fn datetime_formats_days_since_2000() {
        assert_eq!(format_datetime(0.0, None), "2000-01-01 00:00:00Z");
        assert_eq!(format_datetime(366.5, Some("%Y/%m/%d %H")), "2001/01/01 12");
    }
}
