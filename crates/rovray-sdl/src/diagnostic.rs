//! Diagnostics as data (a message, the span it is about, and the chain of
//! macro calls and includes that led there), rendered in one place.

use crate::source::SourceMap;
use codespan_reporting::diagnostic::{Diagnostic as CsDiagnostic, Label, Severity};
use codespan_reporting::files::{Error as FilesError, Files};
use codespan_reporting::term::{self, Config};
use rovray_scene::Span;
use std::ops::Range;

/// What kind of problem a diagnostic reports.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// The scene is wrong.
    Error,
    /// The scene is valid POV-Ray but uses something rovray cannot render yet.
    Unsupported,
    /// Worth telling, not fatal.
    Warning,
}

/// One step of the path that led to a diagnostic's location.
#[derive(Clone, Debug, PartialEq)]
pub enum Origin {
    /// The location is in the body of a macro called at `call`.
    Macro {
        /// Macro name.
        name: String,
        /// The call.
        call: Span,
    },
    /// The location is in a file included at `at`.
    Include {
        /// The included file's display name.
        name: String,
        /// The `#include` directive.
        at: Span,
    },
}

/// A message about a place in the scene.
#[derive(Clone, Debug, PartialEq)]
pub struct Diagnostic {
    /// Error, unsupported feature or warning.
    pub kind: Kind,
    /// The message.
    pub message: String,
    /// Where.
    pub span: Span,
    /// Macro calls and includes, innermost first.
    pub origins: Vec<Origin>,
    /// Extra lines of explanation.
    pub notes: Vec<String>,
}

impl Diagnostic {
    /// An error at `span`.
    pub fn error(span: Span, message: impl Into<String>) -> Self {
        Diagnostic {
            kind: Kind::Error,
            message: message.into(),
            span,
            origins: Vec::new(),
            notes: Vec::new(),
        }
    }

    /// A feature rovray does not render yet, named `feature`.
    pub fn unsupported(span: Span, feature: &str) -> Self {
        Diagnostic {
            kind: Kind::Unsupported,
            message: format!("{feature} is not supported yet"),
            ..Diagnostic::error(span, "")
        }
    }

    /// A warning at `span`.
    pub fn warning(span: Span, message: impl Into<String>) -> Self {
        Diagnostic {
            kind: Kind::Warning,
            ..Diagnostic::error(span, message)
        }
    }

    /// Adds a note.
    pub fn with_note(mut self, note: impl Into<String>) -> Self {
        self.notes.push(note.into());
        self
    }

    /// The word messages use for the kind.
    fn kind_name(&self) -> &'static str {
        match self.kind {
            Kind::Error => "error",
            Kind::Unsupported => "unsupported",
            Kind::Warning => "warning",
        }
    }

    /// Renders the diagnostic as text: `file:line:column: severity: message`,
    /// then the source line with a caret under the span, then where the
    /// location was reached from.
    pub fn render(&self, sources: &SourceMap) -> String {
        if sources.files().get(self.span.file.0 as usize).is_none() {
            // Before any file is read (the scene itself cannot be): no
            // place to point at.
            return format!("rovray: {}: {}\n", self.kind_name(), self.message);
        }
        let severity = match self.kind {
            Kind::Error => Severity::Error,
            Kind::Unsupported => Severity::Error,
            Kind::Warning => Severity::Warning,
        };
        let name = self.kind_name();
        let mut labels = vec![Label::primary(self.span.file.0 as usize, range(self.span))];
        let mut notes = self.notes.clone();
        for (k, (origin, repeats)) in chain(&self.origins).into_iter().enumerate() {
            if k == SHOWN_ORIGINS / 2 && self.origins.len() > SHOWN_ORIGINS {
                notes.push(String::from("…"));
            }
            let times = if repeats > 1 {
                format!(" ({repeats} times in a row)")
            } else {
                String::new()
            };
            match origin {
                Origin::Macro { name, call } => {
                    labels.push(
                        Label::secondary(call.file.0 as usize, range(*call))
                            .with_message(format!("in this call of macro `{name}`{times}")),
                    );
                    notes.push(format!(
                        "in macro `{name}` called at {}{times}",
                        sources.describe(*call)
                    ));
                }
                Origin::Include { name, at } => {
                    labels.push(
                        Label::secondary(at.file.0 as usize, range(*at))
                            .with_message(format!("`{name}` included here")),
                    );
                    notes.push(format!("in `{name}` included at {}", sources.describe(*at)));
                }
            }
        }
        let cs = CsDiagnostic::new(severity)
            .with_message(self.message.clone())
            .with_labels(labels)
            .with_notes(notes);
        let files = FileTable(sources);
        let rich = term::emit_into_string(&Config::default(), &files, &cs).unwrap_or_default();
        // The rich form starts with "error: message"; replace that header by
        // the one-line form scripts and editors understand.
        let body = rich.split_once('\n').map_or("", |(_, rest)| rest);
        format!("{}: {name}: {}\n{body}", sources.describe(self.span), self.message)
    }
}

/// Origins shown at most: the innermost and outermost halves.
const SHOWN_ORIGINS: usize = 12;

/// The origins with runs of the same one (a recursing macro) counted once,
/// cut to the innermost and outermost when there are many.
fn chain(origins: &[Origin]) -> Vec<(&Origin, usize)> {
    let mut runs: Vec<(&Origin, usize)> = Vec::new();
    for o in origins {
        match runs.last_mut() {
            Some((last, n)) if *last == o => *n += 1,
            _ => runs.push((o, 1)),
        }
    }
    if runs.len() > SHOWN_ORIGINS {
        runs.drain(SHOWN_ORIGINS / 2..runs.len() - SHOWN_ORIGINS / 2);
    }
    runs
}

fn range(span: Span) -> Range<usize> {
    span.start as usize..span.end.max(span.start) as usize
}

/// Adapter presenting rovray's source map to codespan-reporting.
struct FileTable<'a>(&'a SourceMap);

impl<'a> Files<'a> for FileTable<'a> {
    type FileId = usize;
    type Name = &'a str;
    type Source = &'a str;

    fn name(&'a self, id: usize) -> Result<&'a str, FilesError> {
        self.0
            .files()
            .get(id)
            .map(|f| f.name.as_str())
            .ok_or(FilesError::FileMissing)
    }

    fn source(&'a self, id: usize) -> Result<&'a str, FilesError> {
        self.0
            .files()
            .get(id)
            .map(|f| f.text.as_str())
            .ok_or(FilesError::FileMissing)
    }

    fn line_index(&'a self, id: usize, byte_index: usize) -> Result<usize, FilesError> {
        let f = self.0.files().get(id).ok_or(FilesError::FileMissing)?;
        Ok(f.line_col(byte_index as u32).0 - 1)
    }

    fn line_range(&'a self, id: usize, line_index: usize) -> Result<Range<usize>, FilesError> {
        let f = self.0.files().get(id).ok_or(FilesError::FileMissing)?;
        f.line_range(line_index).ok_or(FilesError::LineTooLarge {
            given: line_index,
            max: usize::MAX,
        })
    }
}
