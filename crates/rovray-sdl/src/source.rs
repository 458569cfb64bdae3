//! Source files and the table that owns them, so spans can be turned back
//! into file names, lines and columns.

use crate::lexer::{Lexed, Token};
use rovray_scene::{FileId, Span};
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
    /// Components of the vector literals, indexed by `TokenKind::Vector`.
    vectors: Vec<f64>,
    line_starts: Vec<u32>,
}

impl SourceFile {
    /// A file from its text and what lexing it gave.
    pub fn new(name: String, path: PathBuf, text: String, lexed: Lexed) -> Self {
        let mut line_starts = vec![0u32];
        line_starts.extend(memchr::memchr_iter(b'\n', text.as_bytes()).map(|i| i as u32 + 1));
        SourceFile {
            name,
            path,
            text,
            tokens: Rc::new(lexed.tokens),
            strings: Rc::new(lexed.strings),
            vectors: lexed.vectors,
            line_starts,
        }
    }

    /// The components of vector literal token `Vector { at, n }`.
    pub fn vector(&self, at: u32, n: u8) -> &[f64] {
        &self.vectors[at as usize..at as usize + n as usize]
    }

    /// Byte range of a 0-based line, including its line break.
    pub fn line_range(&self, line: usize) -> Option<std::ops::Range<usize>> {
        let start = *self.line_starts.get(line)? as usize;
        let end = self.line_starts.get(line + 1).map_or(self.text.len(), |&e| e as usize);
        Some(start..end)
    }

    /// 1-based line and column (in bytes) of a byte offset.
    pub fn line_col(&self, offset: u32) -> (usize, usize) {
        let line = match self.line_starts.binary_search(&offset) {
            Ok(i) => i,
            Err(i) => i - 1,
        };
        (line + 1, (offset - self.line_starts[line]) as usize + 1)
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
            f.vectors = Vec::new();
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
