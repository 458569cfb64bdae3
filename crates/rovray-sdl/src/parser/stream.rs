//! The token stream the parser reads: a stack of cursors over lexed files
//! (the scene, include files, macro bodies), a push-back stack, and the
//! execution of directives and macro calls as tokens are pulled.

use super::{PResult, Parser};
use crate::diagnostic::{Diagnostic, Origin};
use crate::intern::Sym;
use crate::keywords::Keyword;
use crate::lexer::{lex, Lexed, Punct, Token, TokenKind};
use crate::source::SourceFile;
use crate::value::{MacroDef, Num, Value};
use rovray_scene::glam::DVec3;
use rovray_scene::{FileId, Span};
use std::path::PathBuf;
use std::rc::Rc;

/// A token handed to the parser, with its file span and index.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tok {
    /// What it is.
    pub kind: TokenKind,
    /// Where it is.
    pub span: Span,
    /// Its index in its file's token vector.
    pub index: u32,
}

impl Tok {
    /// Whether this is the punctuation `p`.
    pub fn is(&self, p: Punct) -> bool {
        self.kind == TokenKind::Punct(p)
    }

    /// Whether this is the keyword `k`.
    pub fn is_kw(&self, k: Keyword) -> bool {
        self.kind == TokenKind::Keyword(k)
    }

    /// The keyword, if it is one.
    pub fn keyword(&self) -> Option<Keyword> {
        match self.kind {
            TokenKind::Keyword(k) => Some(k),
            _ => None,
        }
    }
}

/// Why a cursor exists.
pub(super) enum CursorKind {
    Main,
    Include { name: String, at: Span },
    Macro { name: String, call: Span },
}

/// The expression level a [`Parser::plain_operand`] is read at, which
/// decides what may follow it.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(super) enum OperandEnd {
    /// `+`/`-` and tighter: comparisons, `&`, `|` and `?` end it too.
    Additive,
    /// The whole grammar, `? :` included.
    Full,
}

/// What must follow a list item [`Parser::plain_list_vectors`] takes.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(super) enum ItemEnd {
    /// `,` or `}`.
    CommaOrBrace,
    /// `}`, or `,` and then the next vector literal or `}`: no optional
    /// values (a face's texture indices) follow the item.
    NextItemOrBrace,
}

/// A read position in one file's tokens.
pub(super) struct Cursor {
    pub file: FileId,
    pub tokens: Rc<Vec<Token>>,
    pub pos: usize,
    /// Reading stops here (the `#` of a macro's `#end`, or the file's end).
    pub end: usize,
    pub kind: CursorKind,
}

impl Cursor {
    /// The token at the read position (which must be before `end`).
    #[inline]
    fn current(&self) -> Tok {
        let t = self.tokens[self.pos];
        Tok {
            kind: t.kind,
            span: Span::new(self.file, t.start, t.end),
            index: self.pos as u32,
        }
    }
}

/// An open directive block.
#[derive(Clone, Debug)]
pub(super) enum CondKind {
    /// Inside the taken branch of `#if`/`#ifdef`/`#ifndef`, or inside `#else`.
    If,
    /// Inside a `#while` body; `pos` is the index of the `#` of `#while`.
    While { pos: usize },
    /// Inside a `#for` body.
    For { var: Sym, end: f64, step: f64, body: usize },
    /// Inside a `#switch`; `executing` once a clause matched.
    Switch { value: f64, executing: bool },
    /// Inside a macro body.
    Macro,
}

/// An entry of the conditional stack.
#[derive(Clone, Debug)]
pub(super) struct Cond {
    pub kind: CondKind,
    /// Cursor depth when the block was opened.
    pub depth: usize,
    /// The opening directive.
    pub span: Span,
}

/// Where the reader is, structurally: cursor depth and bracket nesting.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct Nesting {
    pub cursors: usize,
    pub braces: i64,
    pub groups: i64,
}

/// A pushed-back token; unprocessed ones still go through directive handling.
pub(super) struct Pending {
    pub tok: Tok,
    pub processed: bool,
}

/// Directive keywords (after `#`).
pub(super) fn is_directive(k: Keyword) -> bool {
    use Keyword::*;
    matches!(
        k,
        Declare
            | Local
            | Undef
            | Ifdef
            | Ifndef
            | If
            | Elseif
            | Else
            | End
            | While
            | For
            | Switch
            | Case
            | Range
            | Break
            | Macro
            | Include
            | Version
            | Default
            | Debug
            | Warning
            | Error
            | Fopen
            | Fclose
            | Read
            | Write
            | Render
            | Statistics
    )
}

impl Parser {
    /// Lexes `text` as a new source file and makes it the main cursor.
    pub(super) fn open_text(&mut self, text: String, path: PathBuf, name: String) -> PResult<FileId> {
        let file = self.add_file(text, path, name)?;
        self.push_cursor(file, CursorKind::Main);
        Ok(file)
    }

    /// Lexes a file and registers it; lexical errors point into it.
    pub(super) fn add_file(&mut self, text: String, path: PathBuf, name: String) -> PResult<FileId> {
        match lex(&text, &mut self.interner) {
            Ok(lexed) => Ok(self.sources.add(SourceFile::new(name, path, text, lexed))),
            Err(e) => {
                let file = self.sources.add(SourceFile::new(name, path, text, Lexed::default()));
                Err(self.diag(Diagnostic::error(
                    Span::new(file, e.offset, e.offset + e.len),
                    e.message,
                )))
            }
        }
    }

    pub(super) fn push_cursor(&mut self, file: FileId, kind: CursorKind) {
        let tokens = self.sources.get(file).tokens.clone();
        let end = tokens.len();
        self.cursors.push(Cursor {
            file,
            tokens,
            pos: 0,
            end,
            kind,
        });
    }

    /// Pushes a cursor over a macro body.
    pub(super) fn push_macro_cursor(&mut self, def: &MacroDef, name: String, call: Span) {
        let tokens = self.sources.get(def.file).tokens.clone();
        self.cursors.push(Cursor {
            file: def.file,
            tokens,
            pos: def.body_start,
            end: def.body_end,
            kind: CursorKind::Macro { name, call },
        });
    }

    /// Attaches the macro/include chain of the current position to a diagnostic.
    pub(super) fn diag(&self, mut d: Diagnostic) -> Box<Diagnostic> {
        if d.origins.is_empty() {
            d.origins = self.origins();
        }
        Box::new(d)
    }

    /// The chain of macro calls and includes at the current position.
    pub(super) fn origins(&self) -> Vec<Origin> {
        self.cursors
            .iter()
            .rev()
            .filter_map(|c| match &c.kind {
                CursorKind::Main => None,
                CursorKind::Include { name, at } => Some(Origin::Include {
                    name: name.clone(),
                    at: *at,
                }),
                CursorKind::Macro { name, call } => Some(Origin::Macro {
                    name: name.clone(),
                    call: *call,
                }),
            })
            .collect()
    }

    /// An error at `span` with the current chain.
    pub(super) fn err<T>(&self, span: Span, message: impl Into<String>) -> PResult<T> {
        Err(self.diag(Diagnostic::error(span, message)))
    }

    /// Records a warning.
    pub(super) fn warn(&mut self, span: Span, message: impl Into<String>) {
        let d = self.diag(Diagnostic::warning(span, message));
        self.warnings.push(*d);
    }

    /// The next token of the current cursor, without directive handling.
    /// Macro bodies and include files that end are closed on the way.
    #[inline]
    pub(super) fn next_raw(&mut self) -> PResult<Tok> {
        // Mostly a token follows in the same cursor.
        if let Some(c) = self.cursors.last_mut() {
            if c.pos < c.end {
                let tok = c.current();
                if tok.kind != TokenKind::Eof {
                    c.pos += 1;
                    return Ok(tok);
                }
            }
        }
        self.next_raw_at_an_end()
    }

    /// [`Parser::next_raw`] where a cursor ends or its file's `Eof` is next.
    #[cold]
    #[inline(never)]
    fn next_raw_at_an_end(&mut self) -> PResult<Tok> {
        loop {
            let c = self.cursors.last_mut().expect("a cursor is open");
            if c.pos >= c.end {
                // Only macro cursors end before their file's Eof token.
                self.end_macro()?;
                continue;
            }
            let tok = c.current();
            if tok.kind == TokenKind::Eof {
                match c.kind {
                    CursorKind::Main => return Ok(tok),
                    CursorKind::Include { .. } => {
                        self.end_include(tok.span)?;
                        continue;
                    }
                    CursorKind::Macro { .. } => return self.err(tok.span, "End of file reached inside a macro body."),
                }
            }
            c.pos += 1;
            return Ok(tok);
        }
    }

    /// Whether the current cursor is a macro body with no token left.
    fn macro_body_ends_here(&self) -> bool {
        self.cursors
            .last()
            .is_some_and(|c| c.pos >= c.end && matches!(c.kind, CursorKind::Macro { .. }))
    }

    /// Checks that no directive block opened in the closing cursor is left open.
    fn check_blocks_closed(&self, at: Span) -> PResult<()> {
        let depth = self.cursors.len();
        if let Some(open) = self
            .conds
            .iter()
            .rev()
            .find(|c| c.depth == depth && !matches!(c.kind, CondKind::Macro))
        {
            let what = match open.kind {
                CondKind::While { .. } => "#while",
                CondKind::For { .. } => "#for",
                CondKind::Switch { .. } => "#switch",
                _ => "#if",
            };
            return Err(self.diag(
                Diagnostic::error(open.span, format!("{what} has no matching #end in this file or macro"))
                    .with_note(format!("reached the end at {}", self.sources.describe(at))),
            ));
        }
        Ok(())
    }

    fn end_include(&mut self, at: Span) -> PResult<()> {
        self.check_blocks_closed(at)?;
        self.cursors.pop();
        self.scopes.pop();
        Ok(())
    }

    /// Leaves the macro body the current cursor reads.
    pub(super) fn end_macro(&mut self) -> PResult<()> {
        let c = self.cursors.last().expect("cursor");
        let at = Span::new(
            c.file,
            c.tokens[c.end.min(c.tokens.len() - 1)].start,
            c.tokens[c.end.min(c.tokens.len() - 1)].end,
        );
        self.check_blocks_closed(at)?;
        let depth = self.cursors.len();
        while let Some(top) = self.conds.last() {
            if top.depth < depth {
                break;
            }
            self.conds.pop();
        }
        self.cursors.pop();
        self.scopes.pop();
        Ok(())
    }

    /// The current nesting.
    pub(super) fn nesting(&self) -> Nesting {
        Nesting {
            cursors: self.cursors.len(),
            braces: self.brace_depth,
            groups: self.group_depth,
        }
    }

    /// Whether `#` is executed as a directive at the current position.
    fn directives_blocked(&self) -> bool {
        self.lookahead_only || self.directive_block == Some(self.nesting())
    }

    /// Runs `f` with directives disabled at the current nesting (the top
    /// level of a declaration's value); inside brackets, blocks and macro
    /// bodies read by `f` they still run.
    pub(super) fn with_directives_blocked<T>(&mut self, f: impl FnOnce(&mut Self) -> PResult<T>) -> PResult<T> {
        let saved = self.directive_block.replace(self.nesting());
        let r = f(self);
        self.directive_block = saved;
        r
    }

    /// Runs `f` with directives disabled at nesting `at` (a declaration's own
    /// level, when reading may still be inside a macro body its value came from).
    pub(super) fn with_directives_blocked_at<T>(
        &mut self,
        at: Nesting,
        f: impl FnOnce(&mut Self) -> PResult<T>,
    ) -> PResult<T> {
        let saved = self.directive_block.replace(at);
        let r = f(self);
        self.directive_block = saved;
        r
    }

    /// Runs `f` with directives enabled again (inside `< >` vector literals).
    pub(super) fn with_directives_enabled<T>(&mut self, f: impl FnOnce(&mut Self) -> PResult<T>) -> PResult<T> {
        let saved = self.directive_block.take();
        let r = f(self);
        self.directive_block = saved;
        r
    }

    /// The next token for the parser: directives are executed and macro
    /// calls expanded before it is returned.
    #[inline]
    pub(super) fn next(&mut self) -> PResult<Tok> {
        // Mostly the token is one given back as it was read, or one whose
        // reading runs nothing but the bracket counts (no directive,
        // lookup or end of a cursor).
        match self.pushback.last() {
            Some(p) if p.processed => {
                let tok = p.tok;
                self.pushback.pop();
                return Ok(tok);
            }
            Some(_) => {}
            None => {
                if let Some(c) = self.cursors.last_mut() {
                    if c.pos < c.end {
                        let t = c.tokens[c.pos];
                        if !matches!(
                            t.kind,
                            TokenKind::Eof | TokenKind::Ident(_) | TokenKind::Punct(Punct::Hash)
                        ) {
                            if let TokenKind::Punct(p) = t.kind {
                                match p {
                                    Punct::LBrace => self.brace_depth += 1,
                                    Punct::RBrace => self.brace_depth -= 1,
                                    Punct::LParen | Punct::LBracket => self.group_depth += 1,
                                    Punct::RParen | Punct::RBracket => self.group_depth -= 1,
                                    _ => {}
                                }
                            }
                            let tok = c.current();
                            c.pos += 1;
                            self.last_ident = None;
                            return Ok(tok);
                        }
                    }
                }
            }
        }
        self.next_processed()
    }

    /// [`Parser::next`] for tokens that may run something: directives,
    /// identifiers (arrays, macro calls, unsupported values), the ends of
    /// cursors, and what is given back unprocessed.
    #[inline(never)]
    fn next_processed(&mut self) -> PResult<Tok> {
        loop {
            let (tok, processed) = match self.pushback.pop() {
                Some(p) => (p.tok, p.processed),
                None => (self.next_raw()?, false),
            };
            if processed {
                return Ok(tok);
            }
            // Only an identifier returned plainly (below) is recorded.
            self.last_ident = None;
            match tok.kind {
                TokenKind::Punct(Punct::LBrace) => {
                    self.brace_depth += 1;
                    return Ok(tok);
                }
                TokenKind::Punct(Punct::RBrace) => {
                    self.brace_depth -= 1;
                    return Ok(tok);
                }
                TokenKind::Punct(Punct::LParen | Punct::LBracket) => {
                    self.group_depth += 1;
                    return Ok(tok);
                }
                TokenKind::Punct(Punct::RParen | Punct::RBracket) => {
                    self.group_depth -= 1;
                    return Ok(tok);
                }
                TokenKind::Punct(Punct::Hash) => {
                    if self.directives_blocked() {
                        return Ok(tok);
                    }
                    let d = self.next_raw()?;
                    match d.kind {
                        TokenKind::Keyword(k) if is_directive(k) => self.directive(k, tok)?,
                        // A `#` before anything else is dropped.
                        _ => self.pushback.push(Pending {
                            tok: d,
                            processed: false,
                        }),
                    }
                }
                TokenKind::Ident(sym) => match self.scopes.lookup(sym) {
                    Some(Value::Array(_)) => {
                        // Looking for `[` must not run a directive that
                        // follows a whole-array value (`#declare B = A #declare …`).
                        // At the very end of a macro body the array is the
                        // macro's value: it must be taken before the macro's
                        // locals go (POV-Ray's `Arr` as the last token).
                        if self.pushback.is_empty() && self.macro_body_ends_here() {
                            return Ok(tok);
                        }
                        let saved = std::mem::replace(&mut self.lookahead_only, true);
                        let next = self.next();
                        self.lookahead_only = saved;
                        let next = next?;
                        self.unget(next);
                        if !next.is(Punct::LBracket) {
                            return Ok(tok);
                        }
                        return self.resolve_element(sym, tok);
                    }
                    // Where directives are held back (the top level of a
                    // declaration's value) macro calls are too; the
                    // expression parser expands them where a value starts.
                    Some(Value::Macro(m)) if !self.directives_blocked() => {
                        let m = m.clone();
                        self.invoke_macro(m, tok)?;
                    }
                    Some(Value::Unsupported(d)) if !self.skipping => {
                        let d = d.clone();
                        let err = self.unsupported_use(sym, tok, &d);
                        // Skip what belongs to the use: a call's arguments, subscripts, a member.
                        self.while_skipping(|p| p.skip_use_suffix())?;
                        return Err(err);
                    }
                    held => {
                        let held_macro = matches!(held, Some(Value::Macro(_)));
                        self.last_ident = Some((tok, held_macro));
                        return Ok(tok);
                    }
                },
                _ => return Ok(tok),
            }
        }
    }

    /// Runs `f` while skipping tokens that belong to an unsupported feature.
    pub(super) fn while_skipping<T>(&mut self, f: impl FnOnce(&mut Self) -> PResult<T>) -> PResult<T> {
        let saved = std::mem::replace(&mut self.skipping, true);
        let r = f(self);
        self.skipping = saved;
        r
    }

    /// Reads the subscripts after array identifier `tok` and returns one
    /// token standing for the element, as POV-Ray's tokenizer does.
    fn resolve_element(&mut self, sym: crate::intern::Sym, tok: Tok) -> PResult<Tok> {
        let idx = self.subscripts(sym, tok)?;
        let Some(place) = self.scopes.find(sym) else {
            return self.expected("'array identifier'", tok);
        };
        let place = crate::symbols::Place {
            index: Some(idx),
            ..place
        };
        let Some(value) = self.scopes.get(&place).cloned() else {
            return self.err(tok.span, "Attempt to access uninitialized array element.");
        };
        const SLOTS: usize = 64;
        let slot = self.next_element_slot % SLOTS;
        self.next_element_slot += 1;
        let hidden = if slot < self.element_slots.len() {
            self.element_slots[slot].0
        } else {
            let name = format!("{}[]#{slot}", self.interner.name(sym));
            let h = self.interner.intern(&name);
            self.element_slots.push((h, place.clone()));
            h
        };
        self.element_slots[slot].1 = place;
        self.scopes.set_global(hidden, value);
        Ok(Tok {
            kind: TokenKind::Ident(hidden),
            ..tok
        })
    }

    /// The array element a hidden element identifier stands for.
    pub(super) fn element_place(&self, sym: crate::intern::Sym) -> Option<crate::symbols::Place> {
        self.element_slots
            .iter()
            .find(|(h, _)| *h == sym)
            .map(|(_, p)| p.clone())
    }

    /// Skips `( … )`, `[ … ]` and `.member` directly after an identifier.
    fn skip_use_suffix(&mut self) -> PResult<()> {
        loop {
            let t = self.next()?;
            let (open, close) = match t.kind {
                TokenKind::Punct(Punct::LParen) => (Punct::LParen, Punct::RParen),
                TokenKind::Punct(Punct::LBracket) => (Punct::LBracket, Punct::RBracket),
                TokenKind::Punct(Punct::Dot) => {
                    self.next()?;
                    continue;
                }
                _ => {
                    self.unget(t);
                    return Ok(());
                }
            };
            let mut depth = 1;
            while depth > 0 {
                let x = self.next()?;
                if x.is(open) {
                    depth += 1;
                } else if x.is(close) {
                    depth -= 1;
                } else if x.kind == TokenKind::Eof {
                    self.unget(x);
                    return Ok(());
                }
            }
        }
    }

    /// The report for a use of identifier `sym` (token `tok`) that holds
    /// the unsupported feature `d`.
    pub(super) fn unsupported_use(&self, sym: Sym, tok: Tok, d: &Diagnostic) -> Box<Diagnostic> {
        let mut use_site = Diagnostic {
            span: tok.span,
            origins: Vec::new(),
            ..d.clone()
        };
        use_site.notes.push(format!(
            "'{}' was declared at {}",
            self.interner.name(sym),
            self.sources.describe(d.span)
        ));
        self.diag(use_site)
    }

    /// The next token, expanding a macro call even where directives are held back.
    pub(super) fn next_expanded(&mut self) -> PResult<Tok> {
        loop {
            let t = self.next()?;
            if let TokenKind::Ident(sym) = t.kind {
                if let Some(Value::Macro(m)) = self.scopes.lookup(sym) {
                    let m = m.clone();
                    self.invoke_macro(m, t)?;
                    continue;
                }
            }
            return Ok(t);
        }
    }

    /// Gives a token back; the next `next()` returns it again.
    pub(super) fn unget(&mut self, tok: Tok) {
        // Brackets are counted when read; giving one back uncounts it so the
        // nesting always describes the tokens actually consumed.
        let processed = match tok.kind {
            TokenKind::Punct(Punct::Hash) => false,
            TokenKind::Punct(Punct::LBrace) => {
                self.brace_depth -= 1;
                false
            }
            TokenKind::Punct(Punct::RBrace) => {
                self.brace_depth += 1;
                false
            }
            TokenKind::Punct(Punct::LParen | Punct::LBracket) => {
                self.group_depth -= 1;
                false
            }
            TokenKind::Punct(Punct::RParen | Punct::RBracket) => {
                self.group_depth += 1;
                false
            }
            // A macro call held back where directives were blocked is
            // expanded when it is read again where they are not.
            TokenKind::Ident(sym) => match self.last_ident {
                Some((last, held_macro)) if last == tok => !held_macro,
                _ => !matches!(self.scopes.lookup(sym), Some(Value::Macro(_))),
            },
            _ => true,
        };
        self.pushback.push(Pending { tok, processed });
    }

    /// The token given back last, when reading it again would just return
    /// it (and giving it back again restore the same state): then looking
    /// at it needs neither `next` nor `unget`.
    fn given_back(&self) -> Option<Tok> {
        self.pushback.last().filter(|p| p.processed).map(|p| p.tok)
    }

    /// The kind of the raw token `k` places ahead in the current file or
    /// macro body, when nothing is given back: lets big mesh lists see
    /// their plain literals without the directive-aware stream.
    pub(super) fn raw_ahead(&self, k: usize) -> Option<TokenKind> {
        if !self.pushback.is_empty() {
            return None;
        }
        let c = self.cursors.last()?;
        let at = c.pos + k;
        (at < c.end).then(|| c.tokens[at].kind)
    }

    /// A vector literal of at most three components that is all of an
    /// expression (the next raw token, followed by `,` or `}`), consumed:
    /// what the expression parser would read there, found without it.
    pub(super) fn plain_vector_literal(&mut self) -> Option<DVec3> {
        let Some(TokenKind::Vector { at, n }) = self.raw_ahead(0) else {
            return None;
        };
        if n > 3 || !matches!(self.raw_ahead(1), Some(TokenKind::Punct(Punct::Comma | Punct::RBrace))) {
            return None;
        }
        let c = self.cursors.last_mut()?;
        c.pos += 1;
        let v = Num::vector(self.sources.get(c.file).vector(at, n)).promote(3);
        self.last_ident = None;
        Some(DVec3::new(v.v[0], v.v[1], v.v[2]))
    }

    /// Consumes up to `max` list items `[,] <x, y, z>` straight from the raw
    /// tokens while each is a three-component vector literal followed by
    /// `,` or `}` (with [`ItemEnd::NextItemOrBrace`], a `,` followed by the
    /// next vector literal or `}`), handing each to `take`: what an optional
    /// comma and the item's expression would read there, without the
    /// directive-aware stream (commas and literals run no directive).
    pub(super) fn plain_list_vectors(&mut self, max: usize, end: ItemEnd, mut take: impl FnMut([f64; 3])) {
        if !self.pushback.is_empty() || max == 0 {
            return;
        }
        let Some(c) = self.cursors.last_mut() else {
            return;
        };
        let source = self.sources.get(c.file);
        let (tokens, stop) = (&c.tokens, c.end);
        let kind = |k: usize| (k < stop).then(|| tokens[k].kind);
        let (mut pos, mut taken) = (c.pos, 0);
        while taken < max {
            let at = if kind(pos) == Some(TokenKind::Punct(Punct::Comma)) {
                pos + 1
            } else {
                pos
            };
            let Some(TokenKind::Vector { at: first, n: 3 }) = kind(at) else {
                break;
            };
            let ends = match kind(at + 1) {
                Some(TokenKind::Punct(Punct::RBrace)) => true,
                Some(TokenKind::Punct(Punct::Comma)) => {
                    end == ItemEnd::CommaOrBrace
                        || matches!(
                            kind(at + 2),
                            Some(TokenKind::Vector { .. } | TokenKind::Punct(Punct::RBrace))
                        )
                }
                _ => false,
            };
            if !ends {
                break;
            }
            let v = source.vector(first, 3);
            take([v[0], v[1], v[2]]);
            pos = at + 1;
            taken += 1;
        }
        if taken > 0 {
            c.pos = pos;
            self.last_ident = None;
        }
    }

    /// The raw token at the read position when nothing is given back and
    /// reading it runs nothing (no directive, identifier lookup, or end of
    /// a file or macro body): then `next` returns it as it stands, and
    /// looking at it needs neither `next` nor `unget`.
    fn plain_ahead(&self) -> Option<Tok> {
        if !self.pushback.is_empty() {
            return None;
        }
        let c = self.cursors.last()?;
        if c.pos >= c.end {
            return None;
        }
        let tok = c.current();
        match tok.kind {
            TokenKind::Punct(Punct::Hash) | TokenKind::Ident(_) | TokenKind::Eof => None,
            _ => Some(tok),
        }
    }

    /// A float literal or a numeric identifier that is a whole expression
    /// (the next raw token, followed by punctuation that ends an
    /// expression read at level `end`, or by a keyword), consumed, with
    /// its value and span: what the expression levels would give there,
    /// found without them.
    pub(super) fn plain_operand(&mut self, end: OperandEnd) -> Option<(Num, Span)> {
        if !self.pushback.is_empty() {
            return None;
        }
        let c = self.cursors.last_mut()?;
        if c.pos + 1 >= c.end {
            return None;
        }
        let (t, after) = (c.tokens[c.pos], c.tokens[c.pos + 1].kind);
        let ends = match after {
            TokenKind::Keyword(_) => true,
            TokenKind::Punct(p) => match p {
                Punct::RParen | Punct::Comma | Punct::RBrace | Punct::RBracket | Punct::Colon | Punct::Semicolon => {
                    true
                }
                // Where only `+` and `-` bind (and `*`, `/` and `.` below them).
                Punct::Lt
                | Punct::Le
                | Punct::Eq
                | Punct::Ne
                | Punct::Ge
                | Punct::Gt
                | Punct::Amp
                | Punct::Pipe
                | Punct::Question => end == OperandEnd::Additive,
                _ => false,
            },
            _ => false,
        };
        if !ends {
            return None;
        }
        let tok = c.current();
        let (value, ident) = match t.kind {
            TokenKind::Number { at } => (Num::float(self.sources.get(c.file).number(at)), None),
            TokenKind::Ident(sym) => match self.scopes.lookup(sym) {
                Some(Value::Num(n)) => (*n, Some((tok, false))),
                _ => return None,
            },
            _ => return None,
        };
        c.pos += 1;
        self.last_ident = ident;
        Some((value, tok.span))
    }

    /// The kind of the next token: what `peek` shows, found without making
    /// a token where reading runs nothing (the expression levels look for
    /// their operators after every operand).
    #[inline]
    pub(super) fn peek_kind(&mut self) -> PResult<TokenKind> {
        Ok(match (self.pushback.last(), self.cursors.last()) {
            (Some(p), _) if p.processed => p.tok.kind,
            (None, Some(c)) if c.pos < c.end => match c.tokens[c.pos].kind {
                TokenKind::Punct(Punct::Hash) | TokenKind::Ident(_) | TokenKind::Eof => self.peek()?.kind,
                kind => kind,
            },
            _ => self.peek()?.kind,
        })
    }

    /// The punctuation the next token is, if it is one ([`Parser::peek_kind`]).
    #[inline]
    pub(super) fn peek_punct(&mut self) -> PResult<Option<Punct>> {
        Ok(match self.peek_kind()? {
            TokenKind::Punct(p) => Some(p),
            _ => None,
        })
    }

    /// The value of number token `t` (`Number { at }`), from its file.
    pub(super) fn number_value(&self, t: &Tok, at: u32) -> f64 {
        self.sources.get(t.span.file).number(at)
    }

    /// The next token, left in the stream.
    pub(super) fn peek(&mut self) -> PResult<Tok> {
        if let Some(t) = self.given_back().or_else(|| self.plain_ahead()) {
            return Ok(t);
        }
        let t = self.next()?;
        self.unget(t);
        Ok(t)
    }

    /// Consumes the next token if it is the punctuation `p`.
    pub(super) fn accept(&mut self, p: Punct) -> PResult<bool> {
        if self.peek_kind()? != TokenKind::Punct(p) {
            return Ok(false);
        }
        self.next()?;
        Ok(true)
    }

    /// Consumes the next token if it is the keyword `k`.
    pub(super) fn accept_kw(&mut self, k: Keyword) -> PResult<Option<Tok>> {
        if self.peek_kind()? != TokenKind::Keyword(k) {
            return Ok(None);
        }
        self.next().map(Some)
    }

    /// Consumes an optional comma.
    pub(super) fn opt_comma(&mut self) -> PResult<()> {
        self.accept(Punct::Comma).map(|_| ())
    }

    /// Requires the punctuation `p`.
    pub(super) fn expect(&mut self, p: Punct) -> PResult<Tok> {
        let t = self.next()?;
        if t.is(p) {
            Ok(t)
        } else {
            self.expected(&format!("'{}'", p.as_str()), t)
        }
    }

    /// `Expected 'what', <token> found instead`.
    pub(super) fn expected<T>(&self, what: &str, found: Tok) -> PResult<T> {
        self.unsupported_found(found)?;
        let mut d = Diagnostic::error(
            found.span,
            format!("Expected {what}, {} found instead", self.describe(found)),
        );
        if let Some(hint) = self.hint_for(found) {
            d = d.with_note(hint);
        }
        Err(self.diag(d))
    }

    /// A token that does not fit is an identifier holding an unsupported
    /// feature: that feature is the problem to report.
    fn unsupported_found(&self, found: Tok) -> PResult<()> {
        if found.is_kw(Keyword::Function) {
            return Err(self.diag(Diagnostic::unsupported(found.span, "function")));
        }
        if let TokenKind::Ident(sym) = found.kind {
            if let Some(Value::Unsupported(d)) = self.scopes.lookup(sym) {
                return Err(self.unsupported_use(sym, found, d));
            }
        }
        Ok(())
    }

    /// `No matching } in 'block', <token> found instead`.
    pub(super) fn no_matching<T>(&self, block: &str, found: Tok) -> PResult<T> {
        self.unsupported_found(found)?;
        let mut d = Diagnostic::error(
            found.span,
            format!("No matching }} in '{block}', {} found instead", self.describe(found)),
        );
        if let Some(hint) = self.hint_for(found) {
            d = d.with_note(hint);
        }
        Err(self.diag(d))
    }

    /// Requires `{` after a block keyword.
    pub(super) fn expect_open(&mut self, block: &str) -> PResult<Tok> {
        let t = self.next()?;
        if t.is(Punct::LBrace) {
            Ok(t)
        } else {
            let d = Diagnostic::error(
                t.span,
                format!("Missing {{ after '{block}', {} found instead", self.describe(t)),
            );
            Err(self.diag(d))
        }
    }

    /// How POV-Ray's messages describe a token.
    pub(super) fn describe(&self, t: Tok) -> String {
        match t.kind {
            TokenKind::Number { .. } => "float function 'float constant'".into(),
            TokenKind::Str(_) => "string literal".into(),
            // POV-Ray meets the literal's '<' first.
            TokenKind::Vector { .. } => "<".into(),
            TokenKind::Eof => "End of File".into(),
            TokenKind::Punct(Punct::Comma) => ", ".into(),
            TokenKind::Punct(p) => p.as_str().into(),
            TokenKind::Keyword(k) => describe_keyword(k),
            TokenKind::Ident(sym) => match self.scopes.lookup(sym) {
                None => format!("undeclared identifier '{}'", self.interner.name(sym)),
                Some(Value::Num(n)) => match n.n {
                    1 => "float function 'float identifier'".into(),
                    3 => "vector function 'vector identifier'".into(),
                    5 => "color function 'color identifier'".into(),
                    2 => "uv vector identifier".into(),
                    _ => "4d-vector identifier".into(),
                },
                Some(v) => format!("{} identifier", v.type_name()),
            },
        }
    }

    /// A hint for classic mistakes.
    fn hint_for(&self, t: Tok) -> Option<String> {
        let TokenKind::Ident(sym) = t.kind else { return None };
        if self.scopes.lookup(sym).is_some() {
            return None;
        }
        let name = self.interner.name(sym);
        let include = if name.starts_with("T_") || name.starts_with("M_") {
            "textures.inc, metals.inc or woods.inc"
        } else if name.starts_with(|c: char| c.is_ascii_uppercase()) {
            "colors.inc"
        } else {
            return Some(format!("'{name}' is not declared at this point"));
        };
        Some(format!(
            "'{name}' is not declared here; did you forget #include \"{include}\"?"
        ))
    }

    /// Reads a macro call's arguments and starts reading its body.
    fn invoke_macro(&mut self, def: Rc<MacroDef>, name_tok: Tok) -> PResult<()> {
        let name = self.interner.name(def.name).to_string();
        if self.cursors.len() >= self.options.limits.max_macro_depth {
            return self.err(
                name_tok.span,
                format!(
                    "Too many nested macro calls and include files (limit --max-macro-depth={}); is `{name}` recursing without end?",
                    self.options.limits.max_macro_depth
                ),
            );
        }
        self.expect(Punct::LParen)?;
        let mut args = Vec::with_capacity(def.params.len());
        for i in 0..def.params.len() {
            if i > 0 {
                self.opt_comma()?;
            }
            let t = self.peek()?;
            if t.is(Punct::RParen) {
                return self.err(
                    t.span,
                    format!("Expected {} parameters but only {} found.", def.params.len(), i),
                );
            }
            args.push(self.parse_macro_argument()?);
        }
        let close = self.next()?;
        if !close.is(Punct::RParen) {
            return self.expected("')'", close);
        }
        let call = name_tok.span.to(close.span);
        self.scopes.push();
        for (&param, arg) in def.params.iter().zip(args) {
            match arg {
                super::expr::MacroArg::Ref(place) => self.scopes.alias(param, place),
                super::expr::MacroArg::Value(v) => self.scopes.bind_local(param, v),
            }
        }
        self.push_macro_cursor(&def, name, call);
        self.conds.push(Cond {
            kind: CondKind::Macro,
            depth: self.cursors.len(),
            span: call,
        });
        Ok(())
    }
}

/// How POV-Ray's messages describe a keyword.
fn describe_keyword(k: Keyword) -> String {
    use Keyword::*;
    let word = k.as_str();
    match k {
        X | Y | Z | Vcross | Vnormalize | Vrotate | VaxisRotate | Vturbulence | Trace | MinExtent | MaxExtent => {
            format!("vector function '{word}'")
        }
        Rgb | Rgbf | Rgbt | Rgbft | Srgb | Srgbf | Srgbt | Srgbft | Red | Green | Blue | Filter | Transmit | Gray
        | Alpha => format!("color keyword '{word}'"),
        Abs | Acos | Acosh | Asc | Asin | Asinh | Atan | Atan2 | Atanh | BitwiseAnd | BitwiseOr | BitwiseXor | Ceil
        | Clock | ClockOn | Cos | Cosh | Defined | Degrees | DimensionSize | Dimensions | Div | Exp | False
        | FileExists | Floor | Inside | Int | Ln | Log | Max | Min | Mod | No | Now | Off | On | Pi | Pow | Prod
        | Radians | Rand | Seed | Select | Sin | Sinh | Sqrt | Strcmp | Strlen | Sum | Tan | Tanh | True | Val
        | Vdot | Version | Vlength | Yes => format!("float function '{word}'"),
        _ => word.to_string(),
    }
}
