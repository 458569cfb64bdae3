//! Execution of `#` directives: declarations, conditionals, loops, switch,
//! macro definitions, includes, version, messages and defaults.

use super::stream::{Cond, CondKind, CursorKind, Tok};
use super::{PResult, Parser};
use crate::diagnostic::Diagnostic;
use crate::intern::Sym;
use crate::keywords::Keyword;
use crate::lexer::{Punct, TokenKind};
use crate::symbols::{AssignError, Place};
use crate::value::{MacroDef, Value};
use rovray_scene::{LanguageVersion, Span};
use std::path::PathBuf;
use std::rc::Rc;

/// Where a skip over an untaken block stops.
#[derive(Clone, Copy, PartialEq, Eq)]
enum SkipTo {
    /// `#else`, `#elseif` or `#end` of an `#if`.
    Branch,
    /// The matching `#end`.
    End,
    /// The next `#case`, `#range`, `#else` or `#end` of a `#switch`.
    Clause,
}

/// Tolerance of POV-Ray's fuzzy comparisons.
pub(super) const EPSILON: f64 = 1e-10;

impl Parser {
    /// Executes the directive `k` whose `#` is `hash`. Directives nest when
    /// one reads a token that runs another (`#while (1) #declare A = #end`
    /// re-enters itself), so each runs under the nesting limit.
    pub(super) fn directive(&mut self, k: Keyword, hash: Tok) -> PResult<()> {
        self.nested(hash.span, |p| p.run_directive(k, hash))
    }

    fn run_directive(&mut self, k: Keyword, hash: Tok) -> PResult<()> {
        use Keyword::*;
        match k {
            Declare => self.declare_directive(false),
            Local => self.declare_directive(true),
            Undef => self.undef_directive(),
            Ifdef => self.ifdef_directive(hash, true),
            Ifndef => self.ifdef_directive(hash, false),
            If => {
                let c = self.condition()?;
                self.enter_if(hash, c)
            }
            Elseif | Else => self.else_directive(k, hash),
            End => self.end_directive(hash),
            While => self.while_directive(hash),
            For => self.for_directive(hash),
            Switch => self.switch_directive(hash),
            Case | Range => self.case_directive(k, hash),
            Break => self.break_directive(hash),
            Macro => self.macro_definition(hash),
            Include => self.include_directive(hash),
            Version => self.version_directive(),
            Default => self.default_directive(),
            Debug | Render | Statistics => {
                let s = self.parse_string()?;
                self.debug_text(&s);
                Ok(())
            }
            Warning => {
                let s = self.parse_string()?;
                self.warn(hash.span, s);
                Ok(())
            }
            Error => {
                let s = self.parse_string()?;
                self.err(hash.span, format!("Parse halted by #error directive: {s}"))
            }
            Fopen => self.fopen_directive(hash),
            Fclose => self.fclose_directive(),
            Read => self.read_directive(hash),
            Write => self.write_directive(hash),
            _ => unreachable!("not a directive"),
        }
    }

    /// Writes `#debug` text.
    pub(super) fn debug_text(&mut self, s: &str) {
        if self.echo_debug {
            eprint!("{s}");
        }
        self.debug_output.push_str(s);
    }

    /// `( expression )` of a directive, true when its value is not ~0.
    fn condition(&mut self) -> PResult<bool> {
        let open = self.next()?;
        if !open.is(Punct::LParen) {
            return self.expected("'('", open);
        }
        let v = self.parse_float_full()?;
        self.expect(Punct::RParen)?;
        Ok(v.abs() > EPSILON)
    }

    fn push_cond(&mut self, kind: CondKind, span: Span) {
        self.conds.push(Cond {
            kind,
            depth: self.cursors.len(),
            span,
        });
    }

    /// The innermost open block, if it belongs to the current cursor.
    fn current_cond(&self) -> Option<&Cond> {
        self.conds.last().filter(|c| c.depth == self.cursors.len())
    }

    fn enter_if(&mut self, hash: Tok, taken: bool) -> PResult<()> {
        if taken {
            self.push_cond(CondKind::If, hash.span);
            return Ok(());
        }
        loop {
            let (k, at) = self.skip(SkipTo::Branch, hash.span)?;
            match k {
                Keyword::Else => {
                    self.push_cond(CondKind::If, at.span);
                    return Ok(());
                }
                Keyword::Elseif => {
                    if self.condition()? {
                        self.push_cond(CondKind::If, at.span);
                        return Ok(());
                    }
                }
                _ => return Ok(()),
            }
        }
    }

    fn else_directive(&mut self, k: Keyword, hash: Tok) -> PResult<()> {
        let kind = self.current_cond().map(|c| c.kind.clone());
        match kind {
            Some(CondKind::If) => {
                // The taken branch ends here: skip the rest of the #if.
                self.conds.pop();
                self.skip(SkipTo::End, hash.span)?;
                Ok(())
            }
            Some(CondKind::Switch { executing: true, .. }) if k == Keyword::Else => Ok(()),
            _ => self.err(hash.span, format!("Mis-matched '#{}'.", k.as_str())),
        }
    }

    fn end_directive(&mut self, hash: Tok) -> PResult<()> {
        let Some(cond) = self.current_cond().cloned() else {
            return self.err(hash.span, "Mis-matched '#end'.");
        };
        match cond.kind {
            CondKind::If | CondKind::Switch { .. } => {
                self.conds.pop();
            }
            CondKind::While { pos } => {
                self.conds.pop();
                self.count_iteration(cond.span)?;
                self.cursors.last_mut().expect("cursor").pos = pos;
            }
            CondKind::For { var, end, step, body } => {
                let Some(Value::Num(n)) = self
                    .scopes
                    .lookup(var)
                    .cloned()
                    .filter(|v| matches!(v, Value::Num(n) if n.n == 1))
                else {
                    return self.err(
                        hash.span,
                        "#for loop variable must remain defined and numerical during loop.",
                    );
                };
                let next = n.v[0] + step;
                self.set_local(var, Value::Num(crate::value::Num::float(next)), hash.span)?;
                if for_continues(next, end, step) {
                    self.count_iteration(cond.span)?;
                    self.cursors.last_mut().expect("cursor").pos = body;
                } else {
                    self.conds.pop();
                }
            }
            CondKind::Macro => return self.err(hash.span, "Mis-matched '#end'."),
        }
        Ok(())
    }

    fn count_iteration(&mut self, at: Span) -> PResult<()> {
        self.loop_iterations += 1;
        if self.loop_iterations > self.options.limits.max_loop_iterations {
            return self.err(
                at,
                format!(
                    "more than {} loop iterations; is this loop endless? (limit --max-loop-iterations)",
                    self.options.limits.max_loop_iterations
                ),
            );
        }
        Ok(())
    }

    fn while_directive(&mut self, hash: Tok) -> PResult<()> {
        if self.condition()? {
            self.push_cond(
                CondKind::While {
                    pos: hash.index as usize,
                },
                hash.span,
            );
        } else {
            self.skip(SkipTo::End, hash.span)?;
        }
        Ok(())
    }

    fn for_directive(&mut self, hash: Tok) -> PResult<()> {
        self.expect(Punct::LParen)?;
        let name = self.next_raw()?;
        let TokenKind::Ident(var) = name.kind else {
            return self.expected("'identifier'", name);
        };
        self.expect(Punct::Comma)?;
        let start = self.parse_float()?;
        self.expect(Punct::Comma)?;
        let end = self.parse_float()?;
        let step = if self.accept(Punct::Comma)? {
            self.parse_float()?
        } else {
            1.0
        };
        self.expect(Punct::RParen)?;
        if step.abs() < EPSILON {
            return self.err(hash.span, "#for loop increment must be non-zero.");
        }
        self.set_local(var, Value::Num(crate::value::Num::float(start)), name.span)?;
        if for_continues(start, end, step) {
            let body = self.cursors.last().expect("cursor").pos;
            self.push_cond(CondKind::For { var, end, step, body }, hash.span);
        } else {
            self.skip(SkipTo::End, hash.span)?;
        }
        Ok(())
    }

    fn switch_directive(&mut self, hash: Tok) -> PResult<()> {
        self.expect(Punct::LParen)?;
        let value = self.parse_float_full()?;
        self.expect(Punct::RParen)?;
        self.push_cond(
            CondKind::Switch {
                value,
                executing: false,
            },
            hash.span,
        );
        self.search_clause(hash.span)
    }

    /// Skips to the next clause of the innermost switch that matches.
    fn search_clause(&mut self, from: Span) -> PResult<()> {
        loop {
            let (k, _) = self.skip(SkipTo::Clause, from)?;
            let Some(CondKind::Switch { value, .. }) = self.current_cond().map(|c| c.kind.clone()) else {
                return self.err(from, "#switch block is broken");
            };
            let matched = match k {
                Keyword::Case => {
                    let v = self.case_value()?;
                    (v - value).abs() < EPSILON
                }
                Keyword::Range => {
                    let (a, b) = self.range_values()?;
                    a <= value && value <= b
                }
                Keyword::Else => true,
                _ => {
                    self.conds.pop();
                    return Ok(());
                }
            };
            if matched {
                if let Some(Cond {
                    kind: CondKind::Switch { executing, .. },
                    ..
                }) = self.conds.last_mut()
                {
                    *executing = true;
                }
                return Ok(());
            }
        }
    }

    fn case_value(&mut self) -> PResult<f64> {
        self.expect(Punct::LParen)?;
        let v = self.parse_float_full()?;
        self.expect(Punct::RParen)?;
        Ok(v)
    }

    fn range_values(&mut self) -> PResult<(f64, f64)> {
        self.expect(Punct::LParen)?;
        let a = self.parse_float_full()?;
        self.expect(Punct::Comma)?;
        let b = self.parse_float_full()?;
        self.expect(Punct::RParen)?;
        Ok((a, b))
    }

    fn case_directive(&mut self, k: Keyword, hash: Tok) -> PResult<()> {
        match self.current_cond().map(|c| c.kind.clone()) {
            Some(CondKind::Switch { executing: true, .. }) => {
                // Falling through into the next clause.
                if k == Keyword::Case {
                    self.case_value()?;
                } else {
                    self.range_values()?;
                }
                Ok(())
            }
            _ => self.err(hash.span, format!("#{} outside of a #switch", k.as_str())),
        }
    }

    fn break_directive(&mut self, hash: Tok) -> PResult<()> {
        let mut ifs = 0;
        let mut target = None;
        for c in self.conds.iter().rev() {
            if c.depth != self.cursors.len() {
                break;
            }
            match c.kind {
                CondKind::If => ifs += 1,
                CondKind::Switch { executing: true, .. }
                | CondKind::While { .. }
                | CondKind::For { .. }
                | CondKind::Macro => {
                    target = Some(c.kind.clone());
                    break;
                }
                CondKind::Switch { .. } => break,
            }
        }
        let Some(target) = target else {
            return self.err(hash.span, "Invalid context for #break");
        };
        for _ in 0..ifs {
            self.conds.pop();
        }
        if matches!(target, CondKind::Macro) {
            return self.end_macro();
        }
        self.conds.pop();
        for _ in 0..=ifs {
            self.skip(SkipTo::End, hash.span)?;
        }
        Ok(())
    }

    /// Skips raw tokens of an untaken block until a directive of `to` at
    /// nesting depth 0; returns that directive and its `#` token.
    fn skip(&mut self, to: SkipTo, from: Span) -> PResult<(Keyword, Tok)> {
        use Keyword::*;
        let mut depth = 0usize;
        let cursor_depth = self.cursors.len();
        loop {
            let c = self.cursors.last().expect("cursor");
            if self.cursors.len() != cursor_depth || c.pos >= c.end || c.tokens[c.pos].kind == TokenKind::Eof {
                return self.err(from, "End of file reached but #end expected.");
            }
            let t = self.next_raw()?;
            if !t.is(Punct::Hash) {
                continue;
            }
            let c = self.cursors.last().expect("cursor");
            if c.pos >= c.end {
                continue;
            }
            let TokenKind::Keyword(k) = c.tokens[c.pos].kind else {
                continue;
            };
            match k {
                If | Ifdef | Ifndef | While | For | Switch | Macro => {
                    self.next_raw()?;
                    depth += 1;
                }
                End if depth > 0 => {
                    self.next_raw()?;
                    depth -= 1;
                }
                End | Else | Elseif | Case | Range if depth == 0 => {
                    let stop = match to {
                        SkipTo::Branch => matches!(k, End | Else | Elseif),
                        SkipTo::End => k == End,
                        SkipTo::Clause => matches!(k, End | Else | Case | Range),
                    };
                    if stop {
                        self.next_raw()?;
                        return Ok((k, t));
                    }
                }
                _ => {}
            }
        }
    }

    fn ifdef_directive(&mut self, hash: Tok, want_defined: bool) -> PResult<()> {
        self.expect(Punct::LParen)?;
        let defined = self.defined_name()?;
        self.expect(Punct::RParen)?;
        self.enter_if(hash, defined == want_defined)
    }

    /// Reads an identifier (optionally subscripted) without resolving it and
    /// says whether it is defined.
    pub(super) fn defined_name(&mut self) -> PResult<bool> {
        let t = self.next_raw()?;
        let TokenKind::Ident(sym) = t.kind else {
            // Keywords and anything else are simply "not defined".
            return Ok(false);
        };
        if self.accept(Punct::LBracket)? {
            self.unget(Tok {
                kind: TokenKind::Punct(Punct::LBracket),
                ..t
            });
            let idx = self.subscripts(sym, t)?;
            let Some(place) = self.scopes.find(sym) else {
                return Ok(false);
            };
            let place = Place {
                index: Some(idx),
                ..place
            };
            return Ok(self.scopes.get(&place).is_some());
        }
        Ok(self.scopes.lookup(sym).is_some())
    }

    fn declare_directive(&mut self, local: bool) -> PResult<()> {
        let mut name = self.next_raw()?;
        if name.is_kw(Keyword::Deprecated) {
            // `deprecated [once] ["message"]` is accepted; the marking is not kept.
            name = self.next_raw()?;
            if name.is_kw(Keyword::Once) {
                name = self.next_raw()?;
            }
            if matches!(name.kind, TokenKind::Str(_)) {
                name = self.next_raw()?;
            }
        }
        let sym = match name.kind {
            TokenKind::Ident(s) => s,
            _ => return self.expected("'undeclared identifier'", name),
        };
        if let Some(Value::Macro(_)) = self.scopes.lookup(sym) {
            return self.err(
                name.span,
                format!(
                    "Expected 'undeclared identifier', macro identifier '{}' found instead",
                    self.interner.name(sym)
                ),
            );
        }
        let mut index = None;
        if self.peek_kind()? == TokenKind::Punct(Punct::LBracket) {
            index = Some(self.subscripts(sym, name)?);
        }
        let eq = self.next()?;
        if !eq.is(Punct::Eq) {
            return self.expected("'='", eq);
        }
        // Where the value goes is decided now, as in POV-Ray: a macro called
        // by the value may bind the same name in its own scope.
        let target = if local {
            self.scopes.local_place(sym)
        } else {
            self.scopes.declare_place(sym)
        };
        let at = self.nesting();
        // The value's first token is read with directives running (a value may
        // start with `#if`); after that they wait until the value is bound.
        let first = self.next_expanded();
        let (value, numeric) = match first.and_then(|t| {
            self.unget(t);
            self.with_directives_blocked(|p| p.parse_rvalue())
        }) {
            Ok(v) => v,
            Err(d) if d.kind == crate::diagnostic::Kind::Unsupported => {
                // The identifier holds the problem; only a later use reports it.
                self.resync(at)?;
                self.skip_expression_rest(at)?;
                while self
                    .with_directives_blocked_at(at, |p| p.peek())?
                    .is_kw(Keyword::Texture)
                {
                    self.next()?;
                    self.expect_open("texture")?;
                    self.skip_balanced()?;
                }
                self.with_directives_blocked_at(at, |p| p.accept(Punct::Semicolon))?;
                (Value::Unsupported(Rc::new(*d)), false)
            }
            Err(d) => return Err(d),
        };
        if numeric {
            let semi = self.with_directives_blocked_at(at, |p| p.next())?;
            if !semi.is(Punct::Semicolon) {
                if self.version.has(rovray_scene::Behaviour::DeclareSemicolonRequired) {
                    return Err(self.diag(
                        Diagnostic::error(
                            semi.span,
                            "All #declares of float, vector, and color require semi-colon ';' at end if the \
                         language version is set to 3.5 or higher. Either add the semi-colon or set the \
                         language version to 3.1 or lower.",
                        )
                        .with_note(format!(
                        "found {} here; comparisons at the top of a #declare need parentheses: #declare B = (A < 2);",
                        self.describe(semi)
                    )),
                    ));
                }
                self.unget(semi);
            }
        } else {
            self.with_directives_blocked_at(at, |p| p.accept(Punct::Semicolon))?;
        }
        match index {
            Some(idx) => {
                let Some(place) = self.scopes.find(sym) else {
                    return self.err(name.span, "Cannot assign to an element of an undeclared array.");
                };
                let place = Place {
                    index: Some(idx),
                    ..place
                };
                self.scopes
                    .set(&place, value)
                    .map_err(|e| self.assign_error(e, name.span))
            }
            None if self.scopes.is_live(&target) => self
                .scopes
                .set(&target, value)
                .map_err(|e| self.assign_error(e, name.span)),
            None if local => self.set_local(sym, value, name.span),
            None => self
                .scopes
                .declare(sym, value)
                .map_err(|e| self.assign_error(e, name.span)),
        }
    }

    /// After an unsupported part of a numeric value: skips the rest of the
    /// expression (operators and their operands) so that the declaration
    /// ends where it would have.
    fn skip_expression_rest(&mut self, at: super::stream::Nesting) -> PResult<()> {
        use Punct::*;
        self.while_skipping(|p| {
            let mut operand = false;
            loop {
                let t = p.with_directives_blocked_at(at, |p| p.next())?;
                let take = match t.kind {
                    TokenKind::Punct(Plus | Minus | Star | Slash | Lt | Gt | Le | Ge | Ne | Eq | Bang | Question)
                    | TokenKind::Punct(Colon | Amp | Pipe | Dot) => {
                        operand = true;
                        true
                    }
                    TokenKind::Number { .. } | TokenKind::Ident(_) | TokenKind::Keyword(_) | TokenKind::Str(_)
                        if operand =>
                    {
                        operand = false;
                        true
                    }
                    TokenKind::Punct(LParen | LBracket) => {
                        p.unget(t);
                        p.next()?;
                        p.resync(at)?;
                        operand = false;
                        true
                    }
                    _ => false,
                };
                if !take {
                    p.unget(t);
                    return Ok(());
                }
            }
        })
    }

    /// `#local` semantics for `sym`.
    pub(super) fn set_local(&mut self, sym: Sym, value: Value, span: Span) -> PResult<()> {
        self.scopes.local(sym, value).map_err(|e| self.assign_error(e, span))
    }

    fn assign_error(&self, e: AssignError, span: Span) -> Box<Diagnostic> {
        let msg = match e {
            AssignError::ElementType { existing, new } => {
                format!("Attempted to redefine {existing} identifier as {new} identifier.")
            }
            AssignError::BadElement => "Array subscript out of range".to_string(),
        };
        self.diag(Diagnostic::error(span, msg))
    }

    fn undef_directive(&mut self) -> PResult<()> {
        let t = self.next_raw()?;
        let TokenKind::Ident(sym) = t.kind else {
            return self.expected("'identifier'", t);
        };
        let next = self.next()?;
        self.unget(next);
        if next.is(Punct::LBracket) {
            let idx = self.subscripts(sym, t)?;
            if let Some(place) = self.scopes.find(sym) {
                self.scopes.undef_element(&Place {
                    index: Some(idx),
                    ..place
                });
            }
            return Ok(());
        }
        if !self.scopes.undef(sym) {
            self.warn(t.span, "Attempt to undef unknown identifier");
        }
        Ok(())
    }

    fn macro_definition(&mut self, hash: Tok) -> PResult<()> {
        let name = self.next_raw()?;
        let TokenKind::Ident(sym) = name.kind else {
            return self.expected("'undeclared identifier'", name);
        };
        let open = self.next_raw()?;
        if !open.is(Punct::LParen) {
            return self.expected("'('", open);
        }
        let mut params = Vec::new();
        loop {
            let t = self.next_raw()?;
            match t.kind {
                TokenKind::Punct(Punct::RParen) => break,
                TokenKind::Punct(Punct::Comma) => {}
                TokenKind::Ident(p) => params.push(p),
                _ => return self.expected("'identifier'", t),
            }
        }
        let c = self.cursors.last().expect("cursor");
        let file = c.file;
        let body_start = c.pos;
        let (_, end) = self.skip(SkipTo::End, hash.span)?;
        let def = MacroDef {
            name: sym,
            params,
            file,
            body_start,
            body_end: end.index as usize,
            span: hash.span.to(name.span),
        };
        self.scopes.set_global(sym, Value::Macro(Rc::new(def)));
        Ok(())
    }

    fn include_directive(&mut self, hash: Tok) -> PResult<()> {
        let name_tok = self.peek()?;
        let name = self.parse_raw_string()?;
        let span = hash.span.to(name_tok.span);
        let includes = self
            .cursors
            .iter()
            .filter(|c| matches!(c.kind, CursorKind::Include { .. }))
            .count();
        if includes >= self.options.limits.max_include_depth
            || self.cursors.len() >= self.options.limits.max_macro_depth
        {
            return self.err(span, "Too many nested include files.");
        }
        let Some(path) = self.find_include(&name) else {
            return Err(self.diag(
                Diagnostic::error(name_tok.span, format!("Cannot open include file {name}.")).with_note(format!(
                    "searched the working folder and the library paths: {}",
                    self.options
                        .library_paths
                        .iter()
                        .map(|p| p.display().to_string())
                        .collect::<Vec<_>>()
                        .join(", ")
                )),
            ));
        };
        self.access
            .check_read(&path)
            .map_err(|m| self.diag(Diagnostic::error(name_tok.span, m)))?;
        let file = match self.file_cache.get(&path) {
            Some(&f) => f,
            None => {
                let bytes = crate::source::read_source(&path).map_err(|e| {
                    self.diag(Diagnostic::error(
                        name_tok.span,
                        format!("Cannot open include file {name}: {e}"),
                    ))
                })?;
                let text = String::from_utf8_lossy(&bytes).into_owned();
                let shown = path.display().to_string();
                let f = self.add_file(text, path.clone(), shown)?;
                self.file_cache.insert(path.clone(), f);
                f
            }
        };
        self.scopes.push();
        self.push_cursor(file, CursorKind::Include { name, at: span });
        Ok(())
    }

    /// Locates an include file the way POV-Ray does: each candidate name in
    /// the working folder, then in each library path.
    fn find_include(&self, name: &str) -> Option<PathBuf> {
        let lower = name.to_ascii_lowercase();
        let candidates: Vec<String> = if lower.ends_with(".inc") {
            vec![name.to_string(), format!("{name}.inc"), format!("{name}.INC")]
        } else {
            vec![format!("{name}.inc"), format!("{name}.INC"), name.to_string()]
        };
        for cand in &candidates {
            let p = PathBuf::from(cand);
            if p.is_absolute() {
                if p.is_file() {
                    return Some(p);
                }
                continue;
            }
            let here = self.options.working_dir.join(&p);
            if here.is_file() {
                return Some(here);
            }
            for dir in &self.options.library_paths {
                let q = dir.join(&p);
                if q.is_file() {
                    return Some(q);
                }
            }
        }
        None
    }

    fn version_directive(&mut self) -> PResult<()> {
        let t = self.peek()?;
        if let TokenKind::Ident(s) = t.kind {
            if self.interner.name(s) == "unofficial" {
                self.next()?;
            }
        }
        let v = self.with_directives_blocked(|p| {
            let v = p.parse_float()?;
            p.accept(Punct::Semicolon)?;
            Ok(v)
        })?;
        let number = (v * 100.0 + 0.5) as u32;
        if number > 371 {
            return self.err(t.span, "Your scene file requires POV-Ray version 3.8 or later!");
        }
        self.version = LanguageVersion { number, explicit: true };
        Ok(())
    }
}

fn for_continues(value: f64, end: f64, step: f64) -> bool {
    if step > 0.0 {
        value <= end + EPSILON
    } else {
        value >= end - EPSILON
    }
}
