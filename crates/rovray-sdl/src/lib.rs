//! rovray's front end for POV-Ray's scene description language.
//!
//! A nom lexer turns each file into spanned tokens once; the parser pulls
//! tokens through a stream that executes directives (`#declare`, `#if`,
//! `#while`, `#macro`, `#include`, …) and expands macro calls as it goes, so
//! they may stand anywhere a token may, as in POV-Ray. The parser evaluates
//! while it parses and builds the scene IR of `rovray-scene` directly.
//! Problems are `Diagnostic` values rendered in one place.

pub mod diagnostic;
pub mod fileaccess;
pub mod fonts;
pub mod images;
pub mod intern;
pub mod keywords;
pub mod lexer;
pub mod limits;
mod lower;
pub mod memory;
mod parser;
pub mod source;
mod symbols;
mod value;

pub use diagnostic::{Diagnostic, Kind};
pub use fileaccess::IoPolicy;
pub use limits::Limits;
pub use parser::{FileHandle, ParseOptions, ParseOutcome, Parser, Services};

use std::path::Path;

/// Parses a scene file.
pub fn parse_file(path: &Path, options: ParseOptions) -> ParseOutcome {
    let name = path.display().to_string();
    Parser::new(options)
        .echo_debug(true)
        .parse_file(path.to_path_buf(), name)
}

/// Parses scene text (for tests and tools); `#debug` output is only collected.
pub fn parse_text(text: &str, name: &str, options: ParseOptions) -> ParseOutcome {
    Parser::new(options).parse_text(text, name)
}
