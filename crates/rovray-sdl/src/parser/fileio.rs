//! `#fopen`, `#read`, `#write` and `#fclose`, under the file access rules
//! of [`crate::fileaccess`]. A file opened for reading is lexed with the
//! scene lexer and read item by item (numbers, vectors, strings separated
//! by commas); at its end the file identifier becomes undefined, which
//! ends the usual `#while (defined(F))` loop.

use super::stream::Tok;
use super::{PResult, Parser};
use crate::diagnostic::Diagnostic;
use crate::keywords::Keyword;
use crate::lexer::{lex, Lexed, Punct, TokenKind};
use crate::value::{Num, Value};
use std::cell::RefCell;
use std::io::Write;
use std::path::PathBuf;
use std::rc::Rc;

/// An open data file.
pub struct OpenFile {
    /// Where it is.
    pub path: PathBuf,
    mode: Mode,
}

enum Mode {
    Read { lexed: Lexed, pos: usize },
    Write(std::io::BufWriter<std::fs::File>),
}

impl std::fmt::Debug for OpenFile {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "OpenFile({})", self.path.display())
    }
}

impl PartialEq for OpenFile {
    /// Two handles are equal when they are the same open file.
    fn eq(&self, other: &Self) -> bool {
        std::ptr::eq(self, other)
    }
}

/// A shared file handle as identifiers hold it.
pub type FileHandle = Rc<RefCell<OpenFile>>;

/// One item read from a data file.
enum Item {
    Num(Num),
    Str(String),
}

/// C's `%g`: six significant digits, trailing zeros removed, exponent form
/// for very small or large magnitudes.
pub(super) fn format_g(x: f64) -> String {
    if x == 0.0 {
        return if x.is_sign_negative() { "-0".into() } else { "0".into() };
    }
    if !x.is_finite() {
        return if x.is_nan() {
            "nan".into()
        } else if x > 0.0 {
            "inf".into()
        } else {
            "-inf".into()
        };
    }
    let e = format!("{:.5e}", x);
    let (mantissa, exp) = e.split_once('e').expect("exponent form");
    let exp: i32 = exp.parse().expect("exponent");
    let trim = |s: &str| {
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s.to_string()
        }
    };
    if !(-4..6).contains(&exp) {
        let sign = if exp < 0 { '-' } else { '+' };
        format!("{}e{sign}{:02}", trim(mantissa), exp.abs())
    } else {
        let decimals = (5 - exp).max(0) as usize;
        trim(&format!("{:.*}", decimals, x))
    }
}

impl Parser {
    /// `#fopen IDENT "name" read|write|append`.
    pub(super) fn fopen_directive(&mut self, hash: Tok) -> PResult<()> {
        let name = self.next()?;
        let sym = match name.kind {
            TokenKind::Ident(s) if self.scopes.lookup(s).is_none() => s,
            _ => return self.expected("'undeclared identifier'", name),
        };
        let file_tok = self.peek()?;
        let file = self.parse_raw_string()?;
        let mode = self.next()?;
        let span = hash.span.to(mode.span);
        let opened = match mode.keyword() {
            Some(Keyword::Read) => {
                let path = self.locate_data_file(&file);
                self.access
                    .check_read(&path)
                    .map_err(|m| self.diag(Diagnostic::error(file_tok.span, m)))?;
                let text = std::fs::read(&path).map_err(|e| {
                    self.diag(Diagnostic::error(
                        file_tok.span,
                        format!("Cannot open file {file}: {e}"),
                    ))
                })?;
                let text = String::from_utf8_lossy(&text).into_owned();
                let lexed = lex(&text, &mut self.interner)
                    .map_err(|e| self.diag(Diagnostic::error(file_tok.span, format!("In {file}: {}", e.message))))?;
                OpenFile {
                    path,
                    mode: Mode::Read { lexed, pos: 0 },
                }
            }
            Some(k @ (Keyword::Write | Keyword::Append)) => {
                let path = self.options.working_dir.join(&file);
                self.access
                    .check_write(&path)
                    .map_err(|m| self.diag(Diagnostic::error(file_tok.span, m)))?;
                let f = std::fs::OpenOptions::new()
                    .create(true)
                    .write(true)
                    .append(k == Keyword::Append)
                    .truncate(k == Keyword::Write)
                    .open(&path)
                    .map_err(|e| {
                        self.diag(Diagnostic::error(
                            file_tok.span,
                            format!("Cannot open file {file}: {e}"),
                        ))
                    })?;
                OpenFile {
                    path,
                    mode: Mode::Write(std::io::BufWriter::new(f)),
                }
            }
            _ => return self.expected("'read', 'write' or 'append'", mode),
        };
        let _ = span;
        self.scopes.set_global(sym, Value::File(Rc::new(RefCell::new(opened))));
        Ok(())
    }

    /// A data file name for reading: the working folder, then the library paths.
    pub(super) fn locate_data_file(&self, name: &str) -> PathBuf {
        let p = PathBuf::from(name);
        if p.is_absolute() {
            return p;
        }
        let here = self.options.working_dir.join(&p);
        if here.is_file() {
            return here;
        }
        self.options
            .library_paths
            .iter()
            .map(|d| d.join(&p))
            .find(|q| q.is_file())
            .unwrap_or(here)
    }

    /// The file identifier argument of `#read`, `#write` and `#fclose`.
    fn file_arg(&mut self) -> PResult<(crate::intern::Sym, FileHandle)> {
        let t = self.next()?;
        if let TokenKind::Ident(sym) = t.kind {
            if let Some(Value::File(f)) = self.scopes.lookup(sym) {
                return Ok((sym, f.clone()));
            }
        }
        self.expected("'file identifier'", t)
    }

    /// `#fclose IDENT`.
    pub(super) fn fclose_directive(&mut self) -> PResult<()> {
        let (sym, f) = self.file_arg()?;
        if let Mode::Write(w) = &mut f.borrow_mut().mode {
            let _ = w.flush();
        }
        self.scopes.undef(sym);
        Ok(())
    }

    /// `#write (IDENT, item, …)`.
    pub(super) fn write_directive(&mut self, hash: Tok) -> PResult<()> {
        self.expect(Punct::LParen)?;
        let (_, f) = self.file_arg()?;
        let mut out = String::new();
        // Commas between the items are optional, as everywhere in POV-Ray.
        loop {
            self.accept(Punct::Comma)?;
            if self.peek()?.is(Punct::RParen) {
                break;
            }
            if self.starts_string()? {
                out.push_str(&self.parse_string()?);
            } else {
                let n = self.parse_full()?;
                if n.n == 1 {
                    out.push_str(&format_g(n.v[0]));
                } else {
                    let parts: Vec<String> = n.v[..n.n as usize].iter().map(|&x| format_g(x)).collect();
                    out.push_str(&format!("<{}> ", parts.join(",")));
                }
            }
        }
        self.expect(Punct::RParen)?;
        let mut file = f.borrow_mut();
        let path = file.path.display().to_string();
        match &mut file.mode {
            Mode::Write(w) => w
                .write_all(out.as_bytes())
                .map_err(|e| self.diag(Diagnostic::error(hash.span, format!("Cannot write to {path}: {e}")))),
            Mode::Read { .. } => self.err(hash.span, format!("File {path} is open for reading, not writing.")),
        }
    }

    /// `#read (IDENT, var, …)`.
    pub(super) fn read_directive(&mut self, hash: Tok) -> PResult<()> {
        self.expect(Punct::LParen)?;
        let (file_sym, f) = self.file_arg()?;
        let mut targets = Vec::new();
        loop {
            self.accept(Punct::Comma)?;
            if self.peek()?.is(Punct::RParen) {
                break;
            }
            let t = self.next()?;
            match t.kind {
                TokenKind::Ident(sym) => targets.push((sym, t)),
                _ => return self.expected("'identifier'", t),
            }
        }
        self.expect(Punct::RParen)?;
        for (sym, t) in targets {
            let item = self.read_item(&f, hash)?;
            let Some(item) = item else {
                // End of file: the file identifier is gone.
                self.scopes.undef(file_sym);
                return Ok(());
            };
            let v = match item {
                Item::Num(n) => Value::Num(n),
                Item::Str(s) => Value::Str(s.into()),
            };
            let place = self.scopes.declare_place(sym);
            self.scopes.set(&place, v).map_err(|_| {
                self.diag(Diagnostic::error(
                    t.span,
                    "Cannot assign the value read to this identifier.",
                ))
            })?;
        }
        Ok(())
    }

    /// The next item of a file open for reading (None at its end).
    fn read_item(&mut self, f: &FileHandle, hash: Tok) -> PResult<Option<Item>> {
        let mut file = f.borrow_mut();
        let path = file.path.display().to_string();
        let Mode::Read { lexed, pos } = &mut file.mode else {
            return self.err(hash.span, format!("File {path} is open for writing, not reading."));
        };
        let toks = &lexed.tokens;
        let bad = |p: &Parser| p.err(hash.span, format!("Cannot read a value from {path}."));
        let signed_number = |pos: &mut usize| -> Option<f64> {
            let mut sign = 1.0;
            while let TokenKind::Punct(p @ (Punct::Minus | Punct::Plus)) = toks[*pos].kind {
                if p == Punct::Minus {
                    sign = -sign;
                }
                *pos += 1;
            }
            match toks[*pos].kind {
                TokenKind::Number { at } => {
                    *pos += 1;
                    Some(sign * lexed.number(at))
                }
                _ => None,
            }
        };
        if toks[*pos].kind == TokenKind::Punct(Punct::Comma) {
            *pos += 1;
        }
        let item = match toks[*pos].kind {
            TokenKind::Eof => return Ok(None),
            TokenKind::Str(i) => {
                *pos += 1;
                let raw = &lexed.strings[i as usize];
                Item::Str(super::expr::decode_escapes(raw).map_err(|m| self.diag(Diagnostic::error(hash.span, m)))?)
            }
            TokenKind::Vector { at, n } => {
                *pos += 1;
                Item::Num(Num::vector(lexed.vector(at, n)))
            }
            TokenKind::Punct(Punct::Lt) => {
                *pos += 1;
                let mut v = Vec::new();
                loop {
                    let Some(x) = signed_number(pos) else { return bad(self) };
                    v.push(x);
                    match toks[*pos].kind {
                        TokenKind::Punct(Punct::Comma) => *pos += 1,
                        TokenKind::Punct(Punct::Gt) => {
                            *pos += 1;
                            break;
                        }
                        _ => return bad(self),
                    }
                }
                if !(2..=5).contains(&v.len()) {
                    return bad(self);
                }
                Item::Num(Num::vector(&v))
            }
            _ => match signed_number(pos) {
                Some(x) => Item::Num(Num::float(x)),
                None => return bad(self),
            },
        };
        if toks[*pos].kind == TokenKind::Punct(Punct::Comma) {
            *pos += 1;
        }
        Ok(Some(item))
    }
}

#[cfg(test)]
mod tests {
    use super::format_g;

    #[test]
    fn percent_g_like_c() {
        assert_eq!(format_g(1.0), "1");
        assert_eq!(format_g(0.5), "0.5");
        assert_eq!(format_g(123456.0), "123456");
        assert_eq!(format_g(1234567.0), "1.23457e+06");
        assert_eq!(format_g(0.0001), "0.0001");
        assert_eq!(format_g(0.00001234), "1.234e-05");
        assert_eq!(format_g(-2.5), "-2.5");
        assert_eq!(format_g(1.23456789), "1.23457");
    }
}
