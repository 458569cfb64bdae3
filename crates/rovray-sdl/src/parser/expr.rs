//! Numeric and string expressions with POV-Ray's grammar: additive
//! expressions in value positions, full expressions (comparisons, `&`, `|`,
//! `?:`) inside parentheses and conditions; vectors promote by POV-Ray's
//! rules. Also right-hand sides of declarations and macro arguments.

use super::directives::EPSILON;
use super::expr_cache::Level;
use super::stream::{OperandEnd, Tok};
use super::{PResult, Parser};
use crate::diagnostic::Diagnostic;
use crate::keywords::Keyword;
use crate::lexer::{Punct, TokenKind};
use crate::symbols::Place;
use crate::value::{Array, Num, Value};
use rovray_scene::glam::DVec3;
use rovray_scene::Span;
use std::rc::Rc;

/// A macro argument: by reference (a lone identifier) or by value.
pub(super) enum MacroArg {
    Ref(Place),
    Value(Value),
}

/// Relational operators.
#[derive(Clone, Copy)]
pub(super) enum RelOp {
    Lt,
    Le,
    Eq,
    Ne,
    Ge,
    Gt,
}

impl RelOp {
    fn of(t: &Tok) -> Option<RelOp> {
        match t.kind {
            TokenKind::Punct(p) => RelOp::of_punct(Some(p)),
            _ => None,
        }
    }

    pub(super) fn of_punct(p: Option<Punct>) -> Option<RelOp> {
        Some(match p? {
            Punct::Lt => RelOp::Lt,
            Punct::Le => RelOp::Le,
            Punct::Eq => RelOp::Eq,
            Punct::Ne => RelOp::Ne,
            Punct::Ge => RelOp::Ge,
            Punct::Gt => RelOp::Gt,
            _ => return None,
        })
    }

    /// POV-Ray's fuzzy comparison.
    pub(super) fn apply(self, a: f64, b: f64) -> bool {
        match self {
            RelOp::Lt => a < b,
            RelOp::Le => a <= b + EPSILON,
            RelOp::Eq => (a - b).abs() <= EPSILON,
            RelOp::Ne => (a - b).abs() > EPSILON,
            RelOp::Ge => a >= b - EPSILON,
            RelOp::Gt => a > b,
        }
    }
}

pub(super) fn bool_num(b: bool) -> f64 {
    if b {
        1.0
    } else {
        0.0
    }
}

/// Applies `f` component-wise after promoting both operands to one size.
pub(super) fn zip(a: Num, b: Num, f: impl Fn(f64, f64) -> f64) -> Num {
    let n = a.n.max(b.n);
    let (a, b) = (a.promote(n), b.promote(n));
    let mut v = [0.0; 5];
    for (i, slot) in v.iter_mut().enumerate().take(n as usize) {
        *slot = f(a.v[i], b.v[i]);
    }
    Num { n, v }
}

/// Whether a keyword starts a string expression.
pub(super) fn is_string_function(k: Keyword) -> bool {
    use Keyword::*;
    matches!(k, Str | Concat | Chr | Substr | Strupr | Strlwr | Vstr | Datetime)
}

/// Whether a keyword is a colour keyword (starts a colour).
pub(super) fn is_colour_keyword(k: Keyword) -> bool {
    use Keyword::*;
    matches!(
        k,
        Color
            | Rgb
            | Rgbf
            | Rgbt
            | Rgbft
            | Srgb
            | Srgbf
            | Srgbt
            | Srgbft
            | Red
            | Green
            | Blue
            | Filter
            | Transmit
            | Alpha
    )
}

impl Parser {
    /// A float in a value position (additive expression).
    pub(super) fn parse_float(&mut self) -> PResult<f64> {
        if let Some((n, at)) = self.plain_operand(OperandEnd::Additive) {
            return self.expect_float(n, at);
        }
        let start = self.peek()?.span;
        let n = self.parse_additive()?;
        self.expect_float(n, start)
    }

    /// A float from a full expression (conditions, parenthesised contexts).
    pub(super) fn parse_float_full(&mut self) -> PResult<f64> {
        if let Some((n, at)) = self.plain_operand(OperandEnd::Full) {
            return self.expect_float(n, at);
        }
        let start = self.peek()?.span;
        let n = self.parse_full()?;
        self.expect_float(n, start)
    }

    fn expect_float(&self, n: Num, at: Span) -> PResult<f64> {
        if n.n != 1 {
            return self.err(at, "Float expected but vector or color expression found.");
        }
        Ok(n.v[0])
    }

    /// A 3-vector in a value position; floats promote to all components.
    pub(super) fn parse_vector(&mut self) -> PResult<DVec3> {
        if let Some(v) = self.plain_vector_literal() {
            return Ok(v);
        }
        let start = self.peek()?.span;
        let n = self.parse_additive()?;
        if n.n > 3 {
            return self.err(start, "Vector expected but color expression found.");
        }
        let n = n.promote(3);
        Ok(DVec3::new(n.v[0], n.v[1], n.v[2]))
    }

    /// `? :`, the whole expression grammar.
    pub(super) fn parse_full(&mut self) -> PResult<Num> {
        if let Some((n, _)) = self.plain_operand(OperandEnd::Full) {
            return Ok(n);
        }
        self.cached_or_read(Level::Full, Self::parse_full_levels)
    }

    /// An expression at `level` from the cache of loop expressions, or
    /// read by `read` (outermost expressions only; see `expr_cache.rs`).
    fn cached_or_read(&mut self, level: Level, read: fn(&mut Self) -> PResult<Num>) -> PResult<Num> {
        if self.expr_depth > 0 {
            return read(self);
        }
        let start = self.expression_start();
        if let Some(n) = start.and_then(|start| self.cached_expression(start, level)) {
            return n;
        }
        self.expr_depth += 1;
        let n = read(self);
        self.expr_depth -= 1;
        if let (Ok(_), Some(start)) = (&n, start) {
            self.remember_expression(start, level);
        }
        n
    }

    fn parse_full_levels(&mut self) -> PResult<Num> {
        let start = self.peek()?.span;
        let c = self.parse_logical()?;
        if self.accept(Punct::Question)? {
            if c.n != 1 {
                return self.err(start, "Conditional must evaluate to a float.");
            }
            let a = self.parse_full()?;
            self.expect(Punct::Colon)?;
            let b = self.parse_full()?;
            return Ok(if c.v[0].abs() > EPSILON { a } else { b });
        }
        Ok(c)
    }

    /// `&` and `|`, one precedence level, left to right.
    fn parse_logical(&mut self) -> PResult<Num> {
        let mut a = self.parse_relational()?;
        loop {
            let and = match self.peek_punct()? {
                Some(Punct::Amp) => true,
                Some(Punct::Pipe) => false,
                _ => return Ok(a),
            };
            self.next()?;
            let b = self.parse_relational()?;
            a = zip(a, b, |x, y| {
                let (x, y) = (x.abs() > EPSILON, y.abs() > EPSILON);
                bool_num(if and { x && y } else { x || y })
            });
        }
    }

    pub(super) fn starts_string(&mut self) -> PResult<bool> {
        Ok(match self.peek_kind()? {
            TokenKind::Str(_) => true,
            TokenKind::Keyword(k) => is_string_function(k),
            TokenKind::Ident(sym) => matches!(self.scopes.lookup(sym), Some(Value::Str(_))),
            _ => false,
        })
    }

    fn parse_relational(&mut self) -> PResult<Num> {
        if self.starts_string()? {
            let a = self.parse_string()?;
            let t = self.next()?;
            let Some(op) = RelOp::of(&t) else {
                return self.expected("'comparison operator'", t);
            };
            let b = self.parse_string()?;
            let d = string_difference(&a, &b) as f64;
            return Ok(Num::float(bool_num(op.apply(d, 0.0))));
        }
        let mut a = self.parse_additive()?;
        loop {
            let Some(op) = RelOp::of_punct(self.peek_punct()?) else {
                return Ok(a);
            };
            self.next()?;
            let b = self.parse_additive()?;
            a = zip(a, b, |x, y| bool_num(op.apply(x, y)));
        }
    }

    /// `+` and `-`: the grammar of value positions.
    pub(super) fn parse_additive(&mut self) -> PResult<Num> {
        if let Some((n, _)) = self.plain_operand(OperandEnd::Additive) {
            return Ok(n);
        }
        self.cached_or_read(Level::Additive, Self::parse_additive_levels)
    }

    fn parse_additive_levels(&mut self) -> PResult<Num> {
        let mut a = self.parse_term()?;
        loop {
            let plus = match self.peek_punct()? {
                Some(Punct::Plus) => true,
                Some(Punct::Minus) => false,
                _ => return Ok(a),
            };
            self.next()?;
            let b = self.parse_term()?;
            a = zip(a, b, |x, y| if plus { x + y } else { x - y });
        }
    }

    fn parse_term(&mut self) -> PResult<Num> {
        let mut a = self.parse_factor()?;
        loop {
            match self.peek_punct()? {
                Some(Punct::Star) => {
                    self.next()?;
                    let b = self.parse_factor()?;
                    a = zip(a, b, |x, y| x * y);
                }
                Some(Punct::Slash) => {
                    let t = self.next()?;
                    let b = self.parse_factor()?;
                    let n = a.n.max(b.n);
                    if b.promote(n).v[..n as usize].contains(&0.0) {
                        self.warn(t.span, "Divide by zero.");
                    }
                    a = zip(a, b, |x, y| if y == 0.0 { f64::INFINITY } else { x / y });
                }
                _ => return Ok(a),
            }
        }
    }

    fn parse_factor(&mut self) -> PResult<Num> {
        let t = self.next()?;
        // A number or a numeric identifier nests nothing: no depth to guard.
        match t.kind {
            TokenKind::Number { at } => return self.parse_member(Num::float(self.number_value(&t, at))),
            TokenKind::Ident(sym) => {
                if let Some(&Value::Num(n)) = self.scopes.lookup(sym) {
                    return self.parse_member(n);
                }
            }
            _ => {}
        }
        self.nested(t.span, |p| p.parse_factor_from(t))
    }

    /// A factor starting at token `t`.
    fn parse_factor_from(&mut self, t: Tok) -> PResult<Num> {
        match t.kind {
            TokenKind::Punct(Punct::Plus) => self.parse_factor(),
            TokenKind::Punct(Punct::Minus) => {
                let n = self.parse_factor()?;
                Ok(zip(n, Num::float(0.0), |x, _| -x))
            }
            TokenKind::Punct(Punct::Bang) => {
                let n = self.parse_factor()?;
                Ok(zip(n, Num::float(0.0), |x, _| bool_num(x.abs() <= EPSILON)))
            }
            _ => {
                let p = self.parse_primary_from(t)?;
                self.parse_member(p)
            }
        }
    }

    /// An optional `.member` after a primary.
    fn parse_member(&mut self, n: Num) -> PResult<Num> {
        if !self.accept(Punct::Dot)? {
            return Ok(n);
        }
        let m = self.next()?;
        use Keyword::*;
        let index = match m.kind {
            TokenKind::Keyword(X | U | Red) => 0,
            TokenKind::Keyword(Y | V | Green) => 1,
            TokenKind::Keyword(Z | Blue) => 2,
            TokenKind::Keyword(T | Filter) => 3,
            TokenKind::Keyword(Transmit) => 4,
            TokenKind::Keyword(Gray) => {
                let c = n.promote(3);
                return Ok(Num::float(0.297 * c.v[0] + 0.589 * c.v[1] + 0.114 * c.v[2]));
            }
            _ => return self.expected("'x, y, z or color component'", m),
        };
        if n.n == 1 {
            return Ok(n);
        }
        if index >= n.n as usize {
            return self.err(m.span, "Bad operands for period operator.");
        }
        Ok(Num::float(n.v[index]))
    }

    /// A primary starting at token `t`.
    fn parse_primary_from(&mut self, mut t: Tok) -> PResult<Num> {
        // A macro call held back where directives were blocked expands here.
        if let TokenKind::Ident(sym) = t.kind {
            if matches!(self.scopes.lookup(sym), Some(Value::Macro(_))) {
                self.unget(t);
                t = self.next_expanded()?;
            }
        }
        match t.kind {
            TokenKind::Number { at } => Ok(Num::float(self.number_value(&t, at))),
            TokenKind::Punct(Punct::LParen) => {
                let n = self.parse_full()?;
                self.expect(Punct::RParen)?;
                Ok(n)
            }
            TokenKind::Punct(Punct::Lt) => self.with_directives_enabled(|p| p.parse_vector_literal(t)),
            TokenKind::Vector { at, n } => Ok(Num::vector(self.sources.get(t.span.file).vector(at, n))),
            TokenKind::Ident(sym) => match self.scopes.lookup(sym).cloned() {
                Some(Value::Num(n)) => Ok(n),
                Some(Value::Function(f)) => self.function_call(&f, t),
                Some(Value::Spline(s)) => self.spline_call(&s, true),
                _ => self.expected("'numeric expression'", t),
            },
            TokenKind::Keyword(k) => self.keyword_primary(k, t),
            _ => self.expected("'numeric expression'", t),
        }
    }

    /// `F(a, b, …)` in a scene expression: evaluated at once by the renderer.
    fn function_call(&mut self, f: &std::sync::Arc<rovray_scene::Function>, t: Tok) -> PResult<Num> {
        if let rovray_scene::FunctionBody::Spline(s) = &f.body {
            return self.spline_call(s, false);
        }
        let Some(services) = self.options.services.clone() else {
            return Err(self.diag(crate::diagnostic::Diagnostic::unsupported(
                t.span,
                "function calls without a renderer",
            )));
        };
        self.expect(Punct::LParen)?;
        let mut args = Vec::with_capacity(f.arity);
        for i in 0..f.arity {
            if i > 0 {
                self.opt_comma()?;
            }
            args.push(self.parse_float()?);
        }
        self.expect(Punct::RParen)?;
        let r = services.0.call_function(f, &args, &self.settings_so_far());
        Ok(match f.result_size() {
            1 => Num::float(r[0]),
            3 => Num::vec3(r[0], r[1], r[2]),
            _ => Num::vector(&r),
        })
    }

    /// `< a, b, … >` with 2 to 5 components (commas optional).
    fn parse_vector_literal(&mut self, open: Tok) -> PResult<Num> {
        let mut comps = [0.0; 5];
        comps[0] = self.component(open.span)?;
        let mut len = 1;
        loop {
            let mut t = self.next()?;
            if t.is(Punct::Gt) {
                break;
            }
            if t.is(Punct::Comma) {
                // A trailing comma before '>' is accepted.
                t = self.peek()?;
                if t.is(Punct::Gt) {
                    self.next()?;
                    break;
                }
            } else {
                self.unget(t);
                if !self.starts_expression(t) {
                    return self.expected("'>'", t);
                }
            }
            if len == 5 {
                let t = self.next()?;
                return self.expected("'>'", t);
            }
            comps[len] = self.component(open.span)?;
            len += 1;
        }
        if len < 2 {
            return self.err(open.span, "A vector needs at least two components.");
        }
        Ok(Num::vector(&comps[..len]))
    }

    fn component(&mut self, at: Span) -> PResult<f64> {
        let n = self.parse_additive()?;
        if n.n != 1 {
            return self.err(at, "Float expected but vector or color expression found.");
        }
        Ok(n.v[0])
    }

    /// Whether `t` can begin a numeric expression.
    pub(super) fn starts_expression(&self, t: Tok) -> bool {
        match t.kind {
            TokenKind::Number { .. } | TokenKind::Vector { .. } => true,
            TokenKind::Punct(Punct::LParen | Punct::Plus | Punct::Minus | Punct::Bang | Punct::Lt) => true,
            TokenKind::Ident(sym) => matches!(self.scopes.lookup(sym), Some(Value::Num(_) | Value::Spline(_))),
            TokenKind::Keyword(k) => super::functions::is_numeric_keyword(k),
            _ => false,
        }
    }

    /// `[i][j]…` after an array identifier: one subscript per dimension.
    pub(super) fn subscripts(&mut self, sym: crate::intern::Sym, name: Tok) -> PResult<Vec<usize>> {
        let dims = match self.scopes.lookup(sym) {
            Some(Value::Array(a)) => a.dims.clone(),
            _ => Vec::new(),
        };
        let mut idx = Vec::new();
        loop {
            let t = self.next()?;
            if !t.is(Punct::LBracket) {
                self.unget(t);
                break;
            }
            let v = self.parse_float()?;
            let close = self.expect(Punct::RBracket)?;
            let i = (v + EPSILON) as i64;
            if v + EPSILON < 0.0 {
                return self.err(t.span.to(close.span), "Negative subscript");
            }
            if let Some(&d) = dims.get(idx.len()) {
                if i as usize >= d {
                    return self.err(t.span.to(close.span), "Array subscript out of range");
                }
            }
            idx.push(i as usize);
            if !dims.is_empty() && idx.len() == dims.len() {
                break;
            }
        }
        if !dims.is_empty() && idx.len() != dims.len() {
            return self.err(name.span, "Array needs one subscript per dimension.");
        }
        Ok(idx)
    }

    /// The right-hand side of `#declare`, a macro argument or an array item.
    /// Returns the value and whether it was numeric (for the `;` rule).
    pub(super) fn parse_rvalue(&mut self) -> PResult<(Value, bool)> {
        let t = self.next_expanded()?;
        match t.kind {
            TokenKind::Keyword(k) if is_colour_keyword(k) => {
                self.unget(t);
                let c = self.parse_colour_num()?;
                Ok((Value::Num(c.rounded_to_f32()), true))
            }
            TokenKind::Keyword(k) if is_string_function(k) => {
                self.unget(t);
                Ok((Value::Str(self.parse_string()?.into()), false))
            }
            TokenKind::Str(_) => {
                self.unget(t);
                Ok((Value::Str(self.parse_string()?.into()), false))
            }
            TokenKind::Keyword(Keyword::Array) => Ok((self.parse_array(t)?, false)),
            TokenKind::Keyword(k) if !super::functions::is_numeric_keyword(k) => {
                self.unget(t);
                Ok((self.parse_scene_value(t)?, false))
            }
            TokenKind::Ident(sym) => match self.scopes.lookup(sym).cloned() {
                Some(Value::Num(_)) | None => {
                    self.unget(t);
                    self.numeric_rvalue()
                }
                Some(Value::Str(_)) => {
                    self.unget(t);
                    Ok((Value::Str(self.parse_string()?.into()), false))
                }
                // `F(…)` is a call; `F` alone copies the function.
                Some(Value::Function(f)) => {
                    if self.with_directives_blocked(|p| p.peek())?.is(Punct::LParen) {
                        self.unget(t);
                        return self.numeric_rvalue();
                    }
                    Ok((Value::Function(f), false))
                }
                // `S(t)` is a call; `S` alone copies the spline.
                Some(Value::Spline(s)) => {
                    if self.with_directives_blocked(|p| p.peek())?.is(Punct::LParen) {
                        self.unget(t);
                        return self.numeric_rvalue();
                    }
                    Ok((Value::Spline(s), false))
                }
                Some(v) => Ok((v, false)),
            },
            _ => {
                self.unget(t);
                self.numeric_rvalue()
            }
        }
    }

    fn numeric_rvalue(&mut self) -> PResult<(Value, bool)> {
        let n = self.parse_additive()?;
        let n = if n.n == 5 { n.rounded_to_f32() } else { n };
        Ok((Value::Num(n), true))
    }

    /// One macro argument.
    pub(super) fn parse_macro_argument(&mut self) -> PResult<MacroArg> {
        let t = self.next()?;
        let TokenKind::Ident(sym) = t.kind else {
            self.unget(t);
            return Ok(MacroArg::Value(self.parse_rvalue()?.0));
        };
        if self.scopes.lookup(sym).is_none() {
            let next = self.peek()?;
            if next.is(Punct::Comma) || next.is(Punct::RParen) {
                return self.err(
                    t.span,
                    "Cannot pass uninitialized identifier as macro parameter. Initialize identifier first.",
                );
            }
            return self.expected("'numeric expression'", t);
        }
        let next = self.peek()?;
        if next.is(Punct::Comma) || next.is(Punct::RParen) {
            if let Some(element) = self.element_place(sym) {
                return Ok(MacroArg::Ref(element));
            }
            return match self.scopes.find(sym) {
                Some(place) => Ok(MacroArg::Ref(place)),
                None => self.expected("'numeric expression'", t),
            };
        }
        self.unget(t);
        Ok(MacroArg::Value(self.parse_rvalue()?.0))
    }

    /// `array[d1][d2]… [{ items }]`.
    fn parse_array(&mut self, kw: Tok) -> PResult<Value> {
        let mut dims = Vec::new();
        loop {
            let t = self.next()?;
            if !t.is(Punct::LBracket) {
                self.unget(t);
                break;
            }
            let v = self.parse_float()?;
            let close = self.expect(Punct::RBracket)?;
            let d = (v + EPSILON) as i64;
            if d < 1 {
                return self.err(t.span.to(close.span), "Invalid dimension size for an array");
            }
            dims.push(d as usize);
            if dims.len() > 5 {
                return self.err(t.span, "Too many array dimensions");
            }
        }
        if dims.is_empty() {
            let t = self.next()?;
            return self.expected("'['", t);
        }
        let total = dims.iter().try_fold(1usize, |acc, &d| acc.checked_mul(d));
        let total = match total {
            Some(t) if t <= self.options.limits.max_array_elements => t,
            _ => {
                return self.err(
                    kw.span,
                    format!(
                        "array of more than {} elements (limit --max-array-elements)",
                        self.options.limits.max_array_elements
                    ),
                )
            }
        };
        let mut array = Array {
            dims: dims.clone(),
            elems: vec![None; total],
        };
        if self.accept(Punct::LBrace)? {
            let mut items = Vec::with_capacity(total);
            self.array_initialiser(&dims, &mut items)?;
            let first = items.first().map(Value::type_name);
            for (i, v) in items.into_iter().enumerate() {
                if let Some(ft) = first {
                    if v.type_name() != ft && !(matches!(v, Value::Num(_))) {
                        return self.err(
                            kw.span,
                            format!("Attempted to redefine {ft} identifier as {} identifier.", v.type_name()),
                        );
                    }
                }
                array.elems[i] = Some(v);
            }
        }
        Ok(Value::Array(Rc::new(array)))
    }

    /// The items of one `{ … }` level of an array initialiser (its `{` read).
    fn array_initialiser(&mut self, dims: &[usize], out: &mut Vec<Value>) -> PResult<()> {
        for i in 0..dims[0] {
            if i > 0 {
                self.opt_comma()?;
            }
            if dims.len() > 1 {
                self.expect(Punct::LBrace)?;
                self.array_initialiser(&dims[1..], out)?;
            } else {
                let t = self.peek()?;
                if t.is(Punct::RBrace) {
                    return self.err(
                        t.span,
                        format!("Array initialiser has {i} items but the array holds {}.", dims[0]),
                    );
                }
                out.push(self.parse_rvalue()?.0);
            }
        }
        self.opt_comma()?;
        let close = self.next()?;
        if !close.is(Punct::RBrace) {
            return self.no_matching("{", close);
        }
        Ok(())
    }

    /// A string expression, with escape sequences decoded.
    pub(super) fn parse_string(&mut self) -> PResult<String> {
        let t = self.next_expanded()?;
        match t.kind {
            TokenKind::Str(i) => {
                let raw = self.sources.get(t.span.file).strings[i as usize].clone();
                decode_escapes(&raw).map_err(|m| self.diag(Diagnostic::error(t.span, m)))
            }
            TokenKind::Keyword(k) if is_string_function(k) => self.string_function(k, t),
            TokenKind::Ident(sym) => match self.scopes.lookup(sym).cloned() {
                Some(Value::Str(s)) => Ok(s.to_string()),
                _ => self.expected("'string expression'", t),
            },
            _ => self.expected("'string expression'", t),
        }
    }

    /// A string used as a file name: literals are taken raw (backslashes kept).
    pub(super) fn parse_raw_string(&mut self) -> PResult<String> {
        let t = self.next()?;
        if let TokenKind::Str(i) = t.kind {
            let raw = &self.sources.get(t.span.file).strings[i as usize];
            return Ok(raw.replace("\\\"", "\""));
        }
        self.unget(t);
        self.parse_string()
    }
}

/// `strcmp`: difference of the first differing characters, or of the lengths.
pub(super) fn string_difference(a: &str, b: &str) -> i64 {
    let (a, b): (Vec<u32>, Vec<u32>) = (a.chars().map(u32::from).collect(), b.chars().map(u32::from).collect());
    for i in 0..a.len().max(b.len()) {
        let x = a.get(i).copied().unwrap_or(0) as i64;
        let y = b.get(i).copied().unwrap_or(0) as i64;
        if x != y {
            return x - y;
        }
    }
    0
}

/// Decodes POV-Ray's escape sequences in a string literal.
pub(super) fn decode_escapes(raw: &str) -> Result<String, String> {
    let mut out = String::with_capacity(raw.len());
    let mut chars = raw.chars();
    while let Some(c) = chars.next() {
        if c != '\\' {
            out.push(c);
            continue;
        }
        let e = chars.next().ok_or("Illegal escape sequence in string.")?;
        out.push(match e {
            'a' => '\x07',
            'b' => '\x08',
            'f' => '\x0c',
            'n' => '\n',
            'r' => '\r',
            't' => '\t',
            'v' => '\x0b',
            '\'' => '\'',
            '"' => '"',
            '\\' => '\\',
            'u' => {
                let hex: String = chars.by_ref().take(4).collect();
                let code = u32::from_str_radix(&hex, 16).map_err(|_| "Illegal escape sequence in string.")?;
                char::from_u32(code).ok_or("Illegal escape sequence in string.")?
            }
            _ => return Err("Illegal escape sequence in string.".into()),
        });
    }
    Ok(out)
}
