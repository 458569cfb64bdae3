//! Expressions a loop reads again and again, compiled the first time: once
//! any loop has gone round, an expression that the evaluator has just read
//! at a token position (a file's or a macro body's) is compiled from those
//! tokens into a small tree, and the next time the reader stands at that
//! position the tree is evaluated instead and the tokens are skipped.
//!
//! Only a plain subset is compiled: numbers, vector literals, numeric
//! identifiers, `( )`, unary `+ - !`, `* / + -`, comparisons, `rand`, the
//! constant keywords (`x`, `pi`, `clock` …) and the float functions of
//! float arguments (`sin`, `sqrt`, `pow`, `max` …),
//! with nothing in between that runs anything (no directive, macro call,
//! array, function or string) and a plain token after the last one. The
//! tree is made by the same grammar from the same tokens, so it stops where
//! the evaluator stopped or is not kept; it holds the values of the number
//! literals and, for identifiers, only their names: before a tree is used
//! every identifier it reads must still be a numeric value (else the
//! evaluator reads the tokens as usual), which is all the grammar's choices
//! depend on. Evaluating it does what the evaluator does in the same order:
//! the same arithmetic, `rand` steps, warnings and errors.

use super::expr::{bool_num, zip, RelOp};
use super::functions::{floats_function_arity, is_one_float_function};
use super::stream::Tok;
use super::{directives::EPSILON, PResult, Parser};
use crate::intern::Sym;
use crate::keywords::Keyword;
use crate::lexer::{Punct, Token, TokenKind};
use crate::value::{Num, Value};
use rovray_scene::{FileId, Span};
use std::rc::Rc;

/// Most nodes a compiled expression has: a tree is evaluated (and dropped)
/// recursively, so its depth is kept well within the stack the
/// evaluator's own nesting guard leaves (longer expressions are read as
/// usual).
const MAX_NODES: usize = 128;

/// The two grammar levels whose entry points use the cache.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(super) enum Level {
    /// `parse_additive`: `+`, `-` and tighter.
    Additive,
    /// `parse_full`: the whole grammar (the compiled subset has no `?:`,
    /// `&` or `|`).
    Full,
}

/// What is known about a token position.
pub(super) enum Entry {
    /// The expression starting there, compiled.
    Compiled(Rc<Compiled>),
    /// The expression starting there is outside the subset.
    Plain,
}

/// A compiled expression.
pub(super) struct Compiled {
    node: Node,
    /// Tokens it spans.
    len: u32,
    /// The identifiers it reads, in the order `Node::Var` numbers them.
    vars: Vec<Sym>,
    /// How deep the evaluator's nesting guard goes while reading it (one
    /// level for each factor that is not a plain number or identifier):
    /// where that would pass the nesting limit, or memory is over its
    /// limit, the evaluator reads it and reports that.
    nesting: usize,
}

enum Node {
    Const(Num),
    Var(usize),
    Neg(Box<Node>),
    Not(Box<Node>),
    Add(Box<Node>, Box<Node>),
    Sub(Box<Node>, Box<Node>),
    Mul(Box<Node>, Box<Node>),
    /// With the `/` token's span, where a zero divisor is warned about.
    Div(Box<Node>, Box<Node>, Span),
    Rel(RelOp, Box<Node>, Box<Node>),
    /// `<a, b, …>` with its `<`'s span, where a non-float component is
    /// reported.
    Vector(Vec<Node>, Span),
    /// `rand(a)` with the `rand` token's span and the argument's first
    /// token's span.
    Rand(Box<Node>, Span, Span),
    /// A one-argument float function (`sin(a)` …), with its keyword's and
    /// its argument's first token's spans.
    OneFloat(Keyword, Box<Node>, Span, Span),
    /// A float function of several arguments (`pow(a, b)`, `max(a, …)` …):
    /// each argument with its first token's span, the fewest arguments,
    /// and the keyword's span.
    Floats(Keyword, Vec<(Node, Span)>, usize, Span),
}

/// The cache key of a token position and level.
pub(super) fn key(file: FileId, index: usize, level: Level) -> u64 {
    ((file.0 as u64) << 33) | ((index as u64) << 1) | (level == Level::Full) as u64
}

/// Compiles the expression at `level` spanning `toks[start..end]` of
/// `file`, if it is in the subset and the grammar stops at `end`.
pub(super) fn compile(p: &Parser, file: FileId, toks: &[Token], (start, end): (usize, usize), level: Level) -> Entry {
    // The evaluator looked at the token after the expression: it must be
    // one whose reading runs nothing.
    if !toks.get(end).is_some_and(|t| {
        !matches!(
            t.kind,
            TokenKind::Punct(Punct::Hash) | TokenKind::Ident(_) | TokenKind::Eof
        )
    }) {
        return Entry::Plain;
    }
    let mut c = Compiler {
        p,
        file,
        toks: &toks[..end],
        pos: start,
        vars: Vec::new(),
        nodes: 0,
        nesting: 0,
        deepest: 0,
    };
    let node = match level {
        Level::Additive => c.additive(),
        Level::Full => c.full(),
    };
    match node {
        Some(node) if c.pos == end && c.nodes <= MAX_NODES => Entry::Compiled(Rc::new(Compiled {
            node,
            len: (end - start) as u32,
            vars: c.vars,
            nesting: c.deepest,
        })),
        _ => Entry::Plain,
    }
}

/// The grammar of `expr.rs` over a token slice, for the subset.
struct Compiler<'a> {
    p: &'a Parser,
    file: FileId,
    /// The tokens up to the expression's end.
    toks: &'a [Token],
    pos: usize,
    vars: Vec<Sym>,
    /// Factors read so far (a bound on the tree's nodes and depth).
    nodes: usize,
    /// The evaluator's nesting-guard depth at the factor being read, and
    /// the deepest it went.
    nesting: usize,
    deepest: usize,
}

impl Compiler<'_> {
    fn peek(&self) -> Option<TokenKind> {
        self.toks.get(self.pos).map(|t| t.kind)
    }

    fn peek_punct(&self) -> Option<Punct> {
        match self.peek()? {
            TokenKind::Punct(p) => Some(p),
            _ => None,
        }
    }

    fn next(&mut self) -> Option<Token> {
        let t = *self.toks.get(self.pos)?;
        self.pos += 1;
        Some(t)
    }

    fn span(&self, t: Token) -> Span {
        Span::new(self.file, t.start, t.end)
    }

    fn expect(&mut self, p: Punct) -> Option<()> {
        (self.next()?.kind == TokenKind::Punct(p)).then_some(())
    }

    fn full(&mut self) -> Option<Node> {
        let a = self.relational()?;
        match self.peek_punct() {
            Some(Punct::Question | Punct::Amp | Punct::Pipe) => None,
            _ => Some(a),
        }
    }

    fn relational(&mut self) -> Option<Node> {
        let mut a = self.additive()?;
        while let Some(op) = RelOp::of_punct(self.peek_punct()) {
            self.pos += 1;
            let b = self.additive()?;
            a = Node::Rel(op, Box::new(a), Box::new(b));
        }
        Some(a)
    }

    fn additive(&mut self) -> Option<Node> {
        let mut a = self.term()?;
        loop {
            let plus = match self.peek_punct() {
                Some(Punct::Plus) => true,
                Some(Punct::Minus) => false,
                _ => return Some(a),
            };
            self.pos += 1;
            let b = self.term()?;
            a = if plus {
                Node::Add(Box::new(a), Box::new(b))
            } else {
                Node::Sub(Box::new(a), Box::new(b))
            };
        }
    }

    fn term(&mut self) -> Option<Node> {
        let mut a = self.factor()?;
        loop {
            match self.peek_punct() {
                Some(Punct::Star) => {
                    self.pos += 1;
                    let b = self.factor()?;
                    a = Node::Mul(Box::new(a), Box::new(b));
                }
                Some(Punct::Slash) => {
                    let t = self.next()?;
                    let b = self.factor()?;
                    a = Node::Div(Box::new(a), Box::new(b), self.span(t));
                }
                _ => return Some(a),
            }
        }
    }

    fn factor(&mut self) -> Option<Node> {
        self.nodes += 1;
        if self.nodes > MAX_NODES {
            return None;
        }
        let t = self.next()?;
        // The evaluator reads a factor that is not a plain number or
        // identifier one nesting level deeper.
        let guarded = !matches!(t.kind, TokenKind::Number { .. } | TokenKind::Ident(_));
        self.nesting += guarded as usize;
        self.deepest = self.deepest.max(self.nesting);
        let n = self.factor_from(t);
        self.nesting -= guarded as usize;
        n
    }

    fn factor_from(&mut self, t: Token) -> Option<Node> {
        let n = match t.kind {
            TokenKind::Punct(Punct::Plus) => return self.factor(),
            TokenKind::Punct(Punct::Minus) => return Some(Node::Neg(Box::new(self.factor()?))),
            TokenKind::Punct(Punct::Bang) => return Some(Node::Not(Box::new(self.factor()?))),
            _ => self.primary(t)?,
        };
        // A member (`.x`) is outside the subset.
        (self.peek_punct() != Some(Punct::Dot)).then_some(n)
    }

    fn primary(&mut self, t: Token) -> Option<Node> {
        Some(match t.kind {
            TokenKind::Number { at } => Node::Const(Num::float(self.p.sources.get(self.file).number(at))),
            TokenKind::Vector { at, n } => Node::Const(Num::vector(self.p.sources.get(self.file).vector(at, n))),
            TokenKind::Ident(sym) => {
                if !matches!(self.p.scopes.lookup(sym), Some(Value::Num(_))) {
                    return None;
                }
                let k = match self.vars.iter().position(|&v| v == sym) {
                    Some(k) => k,
                    None => {
                        self.vars.push(sym);
                        self.vars.len() - 1
                    }
                };
                Node::Var(k)
            }
            TokenKind::Punct(Punct::LParen) => {
                let n = self.full()?;
                self.expect(Punct::RParen)?;
                n
            }
            TokenKind::Punct(Punct::Lt) => self.vector_literal(t)?,
            TokenKind::Keyword(Keyword::Rand) => {
                self.expect(Punct::LParen)?;
                let first = *self.toks.get(self.pos)?;
                let n = self.full()?;
                self.expect(Punct::RParen)?;
                Node::Rand(Box::new(n), self.span(t), self.span(first))
            }
            TokenKind::Keyword(k) => {
                if let Some(n) = self.p.constant_keyword(k) {
                    Node::Const(n)
                } else if is_one_float_function(k) {
                    self.expect(Punct::LParen)?;
                    let first = *self.toks.get(self.pos)?;
                    let n = self.full()?;
                    self.expect(Punct::RParen)?;
                    Node::OneFloat(k, Box::new(n), self.span(t), self.span(first))
                } else {
                    let (min, max) = floats_function_arity(k)?;
                    self.floats_call(k, t, min, max)?
                }
            }
            _ => return None,
        })
    }

    /// `( a, b, … )`: additive arguments, at most `max`, as
    /// `Parser::floats` reads them.
    fn floats_call(&mut self, k: Keyword, kw: Token, min: usize, max: usize) -> Option<Node> {
        self.expect(Punct::LParen)?;
        let mut args = Vec::new();
        loop {
            let first = *self.toks.get(self.pos)?;
            args.push((self.additive()?, self.span(first)));
            if args.len() == max || self.peek_punct() != Some(Punct::Comma) {
                break;
            }
            self.pos += 1;
        }
        self.expect(Punct::RParen)?;
        Some(Node::Floats(k, args, min, self.span(kw)))
    }

    /// `<a, b, …>` with commas between (a literal without them is left to
    /// the evaluator), two to five additive components.
    fn vector_literal(&mut self, open: Token) -> Option<Node> {
        let mut comps = vec![self.additive()?];
        loop {
            match self.next()?.kind {
                TokenKind::Punct(Punct::Gt) => break,
                TokenKind::Punct(Punct::Comma) if self.peek() == Some(TokenKind::Punct(Punct::Gt)) => {
                    self.pos += 1;
                    break;
                }
                TokenKind::Punct(Punct::Comma) if comps.len() < 5 => comps.push(self.additive()?),
                _ => return None,
            }
        }
        (comps.len() >= 2).then(|| Node::Vector(comps, self.span(open)))
    }
}

impl Parser {
    /// The expression at `level` starting at `(file, start)`, where the
    /// reader stands ([`Parser::expression_start`]), from the cache: None
    /// when there is no usable entry (the caller reads the tokens and may
    /// then store one with [`Parser::remember_expression`]).
    pub(super) fn cached_expression(&mut self, (file, start): (FileId, usize), level: Level) -> Option<PResult<Num>> {
        let Some(Entry::Compiled(c)) = self.expr_cache.get(&key(file, start, level)) else {
            return None;
        };
        let c = Rc::clone(c);
        if c.nesting > 0
            && (self.nesting + c.nesting > self.options.limits.max_nesting
                || crate::memory::in_use() > self.options.limits.max_memory)
        {
            return None;
        }
        let mut vals = std::mem::take(&mut self.expr_vals);
        vals.clear();
        for &sym in &c.vars {
            match self.scopes.lookup(sym) {
                Some(Value::Num(n)) => vals.push(*n),
                _ => {
                    self.expr_vals = vals;
                    return None;
                }
            }
        }
        // Past the tokens (and the one given back, if that is where the
        // expression starts), as the evaluator leaves the reader.
        self.pushback.clear();
        let cursor = self.cursors.last_mut().expect("a cursor is open");
        cursor.pos = start + c.len as usize;
        let last = cursor.tokens[cursor.pos - 1];
        self.last_ident = match last.kind {
            TokenKind::Ident(_) => Some((
                Tok {
                    kind: last.kind,
                    span: Span::new(file, last.start, last.end),
                    index: (cursor.pos - 1) as u32,
                },
                false,
            )),
            _ => None,
        };
        let n = self.evaluate(&c.node, &vals);
        self.expr_vals = vals;
        Some(n)
    }

    /// Where an expression read now starts, when it may be cached: a loop
    /// has gone round, and nothing is given back but (at most) the token
    /// just before the cursor's position, taken from it unchanged.
    pub(super) fn expression_start(&self) -> Option<(FileId, usize)> {
        if self.loop_iterations == 0 {
            return None;
        }
        let c = self.cursors.last()?;
        match self.pushback.as_slice() {
            [] => (c.pos < c.end).then_some((c.file, c.pos)),
            // A token given back processed reads as it would from the
            // cursor (for an identifier: one that is a value).
            [p] if p.processed
                && c.pos > 0
                && p.tok.span.file == c.file
                && p.tok.index as usize == c.pos - 1
                && p.tok.kind == c.tokens[c.pos - 1].kind =>
            {
                Some((c.file, c.pos - 1))
            }
            _ => None,
        }
    }

    /// After the evaluator read an expression at `level` from `start`:
    /// compiles it when the reader is in the same cursor, past it, with
    /// nothing given back.
    pub(super) fn remember_expression(&mut self, (file, start): (FileId, usize), level: Level) {
        let k = key(file, start, level);
        if self.expr_cache.contains_key(&k) || !self.pushback.is_empty() {
            return;
        }
        let Some(c) = self.cursors.last() else { return };
        if c.file != file || c.pos <= start {
            return;
        }
        let toks = Rc::clone(&c.tokens);
        let entry = compile(self, file, &toks, (start, c.pos), level);
        self.expr_cache.insert(k, entry);
    }

    /// A float argument, reported at `arg` (its first token) when it is
    /// not one.
    fn evaluate_float(&mut self, node: &Node, vals: &[Num], arg: Span) -> PResult<f64> {
        let n = self.evaluate(node, vals)?;
        if n.n != 1 {
            return self.err(arg, "Float expected but vector or color expression found.");
        }
        Ok(n.v[0])
    }

    fn evaluate(&mut self, node: &Node, vals: &[Num]) -> PResult<Num> {
        Ok(match node {
            Node::Const(n) => *n,
            Node::Var(k) => vals[*k],
            Node::Neg(a) => zip(self.evaluate(a, vals)?, Num::float(0.0), |x, _| -x),
            Node::Not(a) => zip(self.evaluate(a, vals)?, Num::float(0.0), |x, _| {
                bool_num(x.abs() <= EPSILON)
            }),
            Node::Add(a, b) => {
                let a = self.evaluate(a, vals)?;
                zip(a, self.evaluate(b, vals)?, |x, y| x + y)
            }
            Node::Sub(a, b) => {
                let a = self.evaluate(a, vals)?;
                zip(a, self.evaluate(b, vals)?, |x, y| x - y)
            }
            Node::Mul(a, b) => {
                let a = self.evaluate(a, vals)?;
                zip(a, self.evaluate(b, vals)?, |x, y| x * y)
            }
            Node::Div(a, b, at) => {
                let a = self.evaluate(a, vals)?;
                let b = self.evaluate(b, vals)?;
                let n = a.n.max(b.n);
                if b.promote(n).v[..n as usize].contains(&0.0) {
                    self.warn(*at, "Divide by zero.");
                }
                zip(a, b, |x, y| if y == 0.0 { f64::INFINITY } else { x / y })
            }
            Node::Rel(op, a, b) => {
                let a = self.evaluate(a, vals)?;
                let b = self.evaluate(b, vals)?;
                zip(a, b, |x, y| bool_num(op.apply(x, y)))
            }
            Node::Vector(comps, open) => {
                let mut v = [0.0; 5];
                for (k, c) in comps.iter().enumerate() {
                    let n = self.evaluate(c, vals)?;
                    if n.n != 1 {
                        return self.err(*open, "Float expected but vector or color expression found.");
                    }
                    v[k] = n.v[0];
                }
                Num::vector(&v[..comps.len()])
            }
            Node::Rand(a, at, arg) => {
                let v = self.evaluate_float(a, vals, *arg)?;
                self.rand_step(v, *at)?
            }
            Node::OneFloat(k, a, at, arg) => {
                let v = self.evaluate_float(a, vals, *arg)?;
                self.apply_one_float(*k, v, *at)?
            }
            Node::Floats(k, args, min, at) => {
                let mut v = Vec::with_capacity(args.len());
                for (a, arg) in args {
                    v.push(self.evaluate_float(a, vals, *arg)?);
                }
                if v.len() < *min {
                    return self.err(*at, format!("{} needs at least {min} arguments", k.as_str()));
                }
                self.apply_floats(*k, &v, *at)?
            }
        })
    }
}
