//! Source files and the table that owns them, so spans can be turned back
//! into file names, lines and columns.

use crate::lexer::{Lexed, Token};
use rovray_scene::{FileId, Span};
use std::cell::OnceCell;
use std::path::PathBuf;
use std::rc::Rc;

/// One source file with its tokens.
pub struct SourceFile {
    /// Name as shown in messages (as typed, or the path found by the search).
    pub name: String,
    /// Path it was read from.
    pub path: PathBuf,
    /// The text.
    pub text: String,
    /// The file's tokens, lexed once.
    pub tokens: Rc<Vec<Token>>,
    /// String literal contents (raw, escapes not decoded), indexed by `TokenKind::Str`.
    pub strings: Rc<Vec<String>>,
    /// Components of the vector literals and values of the number
    /// literals, indexed by `TokenKind::Vector` and `TokenKind::Number`.
    values: Vec<f64>,
    /// Where each line starts, found when a span is first shown (most
    /// scenes never need it, and a big mesh has millions of lines).
    line_starts: OnceCell<Vec<u32>>,
}

impl SourceFile {
    /// A file from its text and what lexing it gave.
    pub fn new(name: String, path: PathBuf, text: String, lexed: Lexed) -> Self {
        SourceFile {
            name,
            path,
            text,
            tokens: Rc::new(lexed.tokens),
            strings: Rc::new(lexed.strings),
            values: lexed.values,
            line_starts: OnceCell::new(),
        }
    }

    fn line_starts(&self) -> &[u32] {
        self.line_starts.get_or_init(|| {
            let mut starts = vec![0u32];
            starts.extend(memchr::memchr_iter(b'\n', self.text.as_bytes()).map(|i| i as u32 + 1));
            starts
        })
    }

    /// The components of vector literal token `Vector { at, n }`.
    pub fn vector(&self, at: u32, n: u8) -> &[f64] {
        &self.values[at as usize..at as usize + n as usize]
    }

    /// The value of number token `Number { at }`.
    pub fn number(&self, at: u32) -> f64 {
        self.values[at as usize]
    }

    /// Byte range of a 0-based line, including its line break.
    pub fn line_range(&self, line: usize) -> Option<std::ops::Range<usize>> {
        let starts = self.line_starts();
        let start = *starts.get(line)? as usize;
        let end = starts.get(line + 1).map_or(self.text.len(), |&e| e as usize);
        Some(start..end)
    }

    /// 1-based line and column (in bytes) of a byte offset.
    pub fn line_col(&self, offset: u32) -> (usize, usize) {
        let starts = self.line_starts();
        let line = match starts.binary_search(&offset) {
            Ok(i) => i,
            Err(i) => i - 1,
        };
        (line + 1, (offset - starts[line]) as usize + 1)
    }
}

/// Every file read while parsing a scene.
#[derive(Default)]
pub struct SourceMap {
    files: Vec<SourceFile>,
}

impl SourceMap {
    /// Adds a file and returns its id.
    pub fn add(&mut self, file: SourceFile) -> FileId {
        self.files.push(file);
        FileId(self.files.len() as u32 - 1)
    }

    /// The file with this id.
    pub fn get(&self, id: FileId) -> &SourceFile {
        &self.files[id.0 as usize]
    }

    /// Frees what only parsing needs (tokens, literals), keeping the text
    /// for messages: a big mesh's tokens would otherwise outlive the parse.
    pub fn drop_tokens(&mut self) {
        for f in &mut self.files {
            f.tokens = Rc::new(Vec::new());
            f.strings = Rc::new(Vec::new());
            f.values = Vec::new();
        }
    }

    /// All files in the order they were read.
    pub fn files(&self) -> &[SourceFile] {
        &self.files
    }

    /// `name:line:column` of the start of a span.
    pub fn describe(&self, span: Span) -> String {
        let f = self.get(span.file);
        let (l, c) = f.line_col(span.start);
        format!("{}:{}:{}", f.name, l, c)
    }
}

/// Files at least this big are read on all threads at once.
const PARALLEL_READ_BYTES: usize = 4 << 20;

/// Reads a whole source file. A big one (a mesh of millions of lines) is
/// read in one piece per thread, so that filling its fresh memory is
/// shared out; a file that grew since its size was taken is read again
/// the plain way.
pub fn read_source(path: &std::path::Path) -> std::io::Result<Vec<u8>> {
    #[cfg(unix)]
    {
        use rayon::prelude::*;
        use std::os::unix::fs::FileExt;
        let file = std::fs::File::open(path)?;
        let len = file.metadata()?.len() as usize;
        let threads = rayon::current_num_threads();
        if len >= PARALLEL_READ_BYTES && threads > 1 {
            let mut bytes = vec![0u8; len];
            let piece = len.div_ceil(threads);
            bytes
                .par_chunks_mut(piece)
                .enumerate()
                .try_for_each(|(k, chunk)| file.read_exact_at(chunk, (k * piece) as u64))?;
            if file.read_at(&mut [0u8], len as u64)? == 0 {
                return Ok(bytes);
            }
        }
    }
    std::fs::read(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_big_file_read_in_pieces_is_the_file() {
        let dir = std::env::temp_dir().join(format!("rovray-read-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        for len in [0, 10, PARALLEL_READ_BYTES + 12_345] {
            let path = dir.join(format!("f{len}.pov"));
            let bytes: Vec<u8> = (0..len).map(|i| (i * 7 + i / 4099) as u8).collect();
            std::fs::write(&path, &bytes).unwrap();
            assert!(read_source(&path).unwrap() == bytes, "{len} bytes");
        }
        assert!(read_source(&dir.join("missing.pov")).is_err());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
