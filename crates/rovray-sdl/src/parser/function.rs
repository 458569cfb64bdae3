//! `function { … }`: the function language (its own operators and
//! precedence, exact comparisons, registers x y z), compiled with POV-Ray's
//! constant folding (including its quirks: the operator in front of a
//! folded run is ignored) and rewrites (`x/c` → `x*(1/c)`, small constant
//! powers → products). Declared functions may also be internal ones,
//! patterns, pigments or transformations.

use super::stream::Tok;
use super::{PResult, Parser};
use crate::diagnostic::Diagnostic;
use crate::intern::Sym;
use crate::keywords::Keyword;
use crate::lexer::{Punct, TokenKind};
use crate::value::Value;
use rovray_scene::{Expr, Function, FunctionBody, Member, Op1, Op2, Pattern};
use std::sync::{Arc, OnceLock};

/// Most parameters a function may have.
const MAX_PARAMETERS: usize = 56;

/// The parse tree of a body, before folding.
#[derive(Clone, Debug)]
enum Node {
    /// A literal or constant identifier.
    Const(f64),
    /// A register, parameter or loop variable.
    Var(Expr),
    /// `( … )`: never folded into a constant.
    Paren(Box<Node>),
    /// `-operand` (a leading `+` is dropped).
    Neg(Box<Node>),
    /// A call of a built-in or user function.
    Call(Callee, Vec<Node>),
    /// `e0 op e1 op e2 …` of one precedence stage.
    List(Box<Node>, Vec<(Op2, Node)>),
}

/// What a call node calls.
#[derive(Clone, Debug)]
enum Callee {
    Un(Op1),
    Bin(Op2),
    Min,
    Max,
    Select,
    Loop { prod: bool, local: u16 },
    User(Arc<Function>),
    Member(Arc<Function>, Member),
}

/// Names visible in a body: parameters and loop variables.
struct Names {
    params: Vec<Sym>,
    locals: Vec<Sym>,
    max_locals: u16,
}

/// Whether a node contains a register, parameter or loop variable.
fn has_var(n: &Node) -> bool {
    match n {
        Node::Const(_) => false,
        Node::Var(_) => true,
        Node::Paren(a) | Node::Neg(a) => has_var(a),
        Node::Call(c, args) => matches!(c, Callee::Loop { .. }) || args.iter().any(has_var),
        Node::List(first, rest) => has_var(first) || rest.iter().any(|(_, e)| has_var(e)),
    }
}

/// A binary operation on constants, as the folder evaluates it.
fn apply(op: Op2, a: f64, b: f64) -> f64 {
    let t = |c: bool| if c { 1.0 } else { 0.0 };
    match op {
        Op2::Add => a + b,
        Op2::Sub => a - b,
        Op2::Mul => a * b,
        Op2::Div => a / b,
        Op2::Lt => t(a < b),
        Op2::Le => t(a <= b),
        Op2::Eq => t(a == b),
        Op2::Ne => t(a != b),
        Op2::Ge => t(a >= b || a.is_nan() || b.is_nan()),
        Op2::Gt => t(a > b || a.is_nan() || b.is_nan()),
        Op2::And => t(a != 0.0 && b != 0.0),
        Op2::Or => t(a != 0.0 || b != 0.0),
        Op2::Atan2 | Op2::Mod | Op2::IntDiv | Op2::Pow => unreachable!("not an infix operator"),
    }
}

/// POV-Ray's folding of one node.
fn optimise(n: Node) -> Node {
    match n {
        Node::List(first, rest) => {
            let mut out: Vec<(Option<Op2>, Node)> = vec![(None, optimise(*first))];
            let mut seen_var = has_var(&out[0].1);
            for (op, e) in rest {
                let (mut op, mut e) = (op, e);
                if let (Node::Const(c), Op2::Sub) = (&e, op) {
                    op = Op2::Add;
                    e = Node::Const(-c);
                }
                let e = optimise(e);
                seen_var |= has_var(&e);
                let prev = &out.last().expect("list has its first element").1;
                if let (Node::Const(a), Node::Const(b)) = (prev, &e) {
                    if !matches!(op, Op2::Mul | Op2::Div) || !seen_var {
                        let v = apply(op, *a, *b);
                        out.last_mut().expect("checked").1 = Node::Const(v);
                        continue;
                    }
                }
                out.push((Some(op), e));
            }
            if out.len() == 1 {
                return out.pop().expect("one element").1;
            }
            let mut it = out.into_iter();
            let first = it.next().expect("first").1;
            Node::List(Box::new(first), it.map(|(op, e)| (op.expect("operator"), e)).collect())
        }
        Node::Neg(a) => match optimise(*a) {
            Node::Const(c) => Node::Const(-c),
            a => Node::Neg(Box::new(a)),
        },
        Node::Paren(a) => Node::Paren(Box::new(optimise(*a))),
        Node::Call(c, args) => Node::Call(c, args.into_iter().map(optimise).collect()),
        other => other,
    }
}

/// Products for `pow(e, c)` with a small integer constant exponent.
fn power_chain(e: Expr, c: f64) -> Option<Expr> {
    let mul = |a: Expr, b: Expr| Expr::Bin(Op2::Mul, Box::new(a), Box::new(b));
    let sq = |a: &Expr| mul(a.clone(), a.clone());
    Some(match c {
        2.0 => sq(&e),
        3.0 => mul(sq(&e), e),
        4.0 => sq(&sq(&e)),
        5.0 => mul(sq(&sq(&e)), e),
        6.0 => {
            let e2 = sq(&e);
            mul(sq(&e2), e2)
        }
        7.0 => {
            let e2 = sq(&e);
            mul(mul(sq(&e2), e), e2)
        }
        8.0 => sq(&sq(&sq(&e))),
        _ => return None,
    })
}

impl Parser {
    /// `function [ (params) ] { body }` after the keyword; `declared`: in a
    /// `#declare`, where parameter lists and special bodies are allowed.
    pub(super) fn parse_function(&mut self, kw: Tok, declared: bool) -> PResult<Function> {
        let mut params: Vec<Sym> = Vec::new();
        let mut explicit = false;
        if declared && self.accept(Punct::LParen)? {
            explicit = true;
            loop {
                let t = self.next()?;
                match t.kind {
                    TokenKind::Punct(Punct::RParen) if !params.is_empty() => break,
                    TokenKind::Punct(Punct::Comma) if !params.is_empty() => continue,
                    TokenKind::Ident(s) if self.scopes.lookup(s).is_none() => params.push(s),
                    TokenKind::Keyword(k @ (Keyword::X | Keyword::Y | Keyword::Z | Keyword::U | Keyword::V)) => {
                        params.push(self.interner.intern(k.as_str()))
                    }
                    _ => return self.expected("'parameter identifier'", t),
                }
                if params.len() > MAX_PARAMETERS {
                    return self.err(t.span, "Too many function parameters.");
                }
            }
        }
        if !self.accept(Punct::LBrace)? {
            let t = self.next()?;
            return self.expected("'{'", t).map_err(|mut d| {
                d.message = "Missing { after 'function'".into();
                d
            });
        }
        if declared {
            if let Some(f) = self.special_function_body(kw, &params)? {
                return Ok(f);
            }
        }
        if !explicit {
            params = ["x", "y", "z"].iter().map(|n| self.interner.intern(n)).collect();
        }
        let mut names = Names {
            params,
            locals: Vec::new(),
            max_locals: 0,
        };
        let tree = self.stage(5, &mut names)?;
        let close = self.next()?;
        if !close.is(Punct::RBrace) {
            return self.expected("'operator'", close);
        }
        let expr = self.compile(optimise(tree), close)?;
        let registers = self.registers(&names.params);
        Ok(Function {
            arity: names.params.len(),
            registers,
            body: FunctionBody::Expr {
                expr,
                locals: names.max_locals,
            },
        })
    }

    /// Which parameter loads each register (the last one with its name).
    fn registers(&mut self, params: &[Sym]) -> [Option<u16>; 3] {
        let mut r = [None; 3];
        for (i, p) in params.iter().enumerate() {
            let slot = match self.interner.name(*p) {
                "x" | "u" => 0,
                "y" | "v" => 1,
                "z" => 2,
                _ => continue,
            };
            r[slot] = Some(i as u16);
        }
        r
    }

    /// `internal(N)`, `pattern { }`, `pigment { }`, `transform { }` bodies.
    fn special_function_body(&mut self, kw: Tok, params: &[Sym]) -> PResult<Option<Function>> {
        let t = self.peek()?;
        let xyz = [Some(0), Some(1), Some(2)];
        let body = match t.keyword() {
            Some(Keyword::Internal) => {
                self.next()?;
                self.expect(Punct::LParen)?;
                let n = self.next()?;
                let TokenKind::Number { at } = n.kind else {
                    return self.expected("'internal function identifier'", n);
                };
                let v = self.number_value(&n, at);
                self.expect(Punct::RParen)?;
                let number = v as u32;
                let Some(arity) = self.options.services.as_ref().and_then(|s| s.0.internal_arity(number)) else {
                    if self.options.services.is_none() {
                        return Err(self.diag(Diagnostic::unsupported(
                            kw.span,
                            "internal functions without a renderer",
                        )));
                    }
                    return self.err(n.span, format!("Function 'internal({number})' does not exist."));
                };
                self.expect(Punct::RBrace)?;
                return Ok(Some(Function {
                    arity,
                    registers: xyz,
                    body: FunctionBody::Internal {
                        number,
                        cache: Arc::new(OnceLock::new()),
                    },
                }));
            }
            Some(Keyword::Pattern) => {
                if !params.is_empty() {
                    return self.err(t.span, "Function parameters for pattern functions are not allowed.");
                }
                self.next()?;
                self.expect_open("pattern")?;
                let p = self.pattern_function_body()?;
                FunctionBody::Pattern(Box::new(p))
            }
            Some(Keyword::Pigment) => {
                self.next()?;
                self.expect_open("pigment")?;
                let base = self.defaults.pigment.clone();
                FunctionBody::Pigment(Box::new(self.parse_pigment_body(base)?))
            }
            Some(Keyword::Transform) => {
                self.next()?;
                FunctionBody::Transform(Box::new(self.parse_transform_value()?))
            }
            Some(Keyword::Spline) => {
                if !params.is_empty() {
                    return self.err(t.span, "Function parameters for spline functions are not allowed.");
                }
                self.next()?;
                let spline = self.parse_spline()?;
                self.expect(Punct::RBrace)?;
                return Ok(Some(Function {
                    arity: 1,
                    registers: [Some(0), None, None],
                    body: FunctionBody::Spline(Box::new(spline)),
                }));
            }
            _ => return Ok(None),
        };
        self.expect(Punct::RBrace)?;
        Ok(Some(Function {
            arity: 3,
            registers: xyz,
            body,
        }))
    }

    /// The body of `function { pattern { … } }`: a pattern and its modifiers.
    fn pattern_function_body(&mut self) -> PResult<Pattern> {
        let t = self.next()?;
        let kind = match t.keyword() {
            Some(k) if super::pattern::is_pattern_keyword(k) => self.pattern_head(t)?,
            _ => return self.expected("'pattern'", t),
        };
        self.only_in_normals(&kind, t)?;
        self.end_pattern_head(&kind)?;
        let mut p = Pattern::new(kind);
        loop {
            let t = self.next()?;
            match t.keyword() {
                _ if t.is(Punct::RBrace) => return Ok(p),
                Some(k) if super::transform::is_transform_keyword(k) => {
                    let (_, tr) = self.parse_transform_statement(t)?;
                    p.transform(&tr);
                }
                Some(k) if super::pattern::is_pattern_modifier(k) => self.pattern_modifier(k, t, &mut p)?,
                _ => return self.no_matching("pattern", t),
            }
        }
    }

    /// One precedence stage (5 `|`, 10 `&`, 15 comparisons, 20 `+ -`, 25 `* /`).
    fn stage(&mut self, level: u8, names: &mut Names) -> PResult<Node> {
        if level > 25 {
            return self.unary(names);
        }
        let next = match level {
            5 => 10,
            10 => 15,
            15 => 20,
            20 => 25,
            _ => 40,
        };
        let first = self.stage(next, names)?;
        let mut rest = Vec::new();
        loop {
            let t = self.peek()?;
            let op = match (level, t.kind) {
                (5, TokenKind::Punct(Punct::Pipe)) => Op2::Or,
                (10, TokenKind::Punct(Punct::Amp)) => Op2::And,
                (15, TokenKind::Punct(Punct::Eq)) => Op2::Eq,
                (15, TokenKind::Punct(Punct::Ne)) => Op2::Ne,
                (15, TokenKind::Punct(Punct::Lt)) => Op2::Lt,
                (15, TokenKind::Punct(Punct::Le)) => Op2::Le,
                (15, TokenKind::Punct(Punct::Gt)) => Op2::Gt,
                (15, TokenKind::Punct(Punct::Ge)) => Op2::Ge,
                (20, TokenKind::Punct(Punct::Plus)) => Op2::Add,
                (20, TokenKind::Punct(Punct::Minus)) => Op2::Sub,
                (25, TokenKind::Punct(Punct::Star)) => Op2::Mul,
                (25, TokenKind::Punct(Punct::Slash)) => Op2::Div,
                _ => break,
            };
            self.next()?;
            rest.push((op, self.stage(next, names)?));
        }
        Ok(if rest.is_empty() {
            first
        } else {
            Node::List(Box::new(first), rest)
        })
    }

    /// An operand with at most one sign in front.
    fn unary(&mut self, names: &mut Names) -> PResult<Node> {
        let t = self.peek()?;
        self.nested(t.span, |p| p.unary_from(t, names))
    }

    /// An operand with at most one sign in front, starting at token `t`.
    fn unary_from(&mut self, t: Tok, names: &mut Names) -> PResult<Node> {
        if t.is(Punct::Minus) {
            self.next()?;
            return Ok(Node::Neg(Box::new(self.operand(names)?)));
        }
        if t.is(Punct::Plus) {
            self.next()?;
        }
        self.operand(names)
    }

    /// `( a, b, … )` of a call inside a body: commas required.
    fn body_args(&mut self, names: &mut Names) -> PResult<Vec<Node>> {
        self.expect(Punct::LParen)?;
        let mut args = Vec::new();
        loop {
            args.push(self.stage(5, names)?);
            let t = self.next()?;
            match t.kind {
                TokenKind::Punct(Punct::Comma) => continue,
                TokenKind::Punct(Punct::RParen) => return Ok(args),
                _ => return self.expected("')'", t),
            }
        }
    }

    fn arity_error<T>(&mut self, t: Tok, what: &str) -> PResult<T> {
        let name = t.keyword().map_or("function", |k| k.as_str());
        self.err(t.span, format!("Invalid number of parameters for '{name}': {what}"))
    }

    /// A member name after `.` of a vector function call.
    fn member(&mut self) -> PResult<Member> {
        let t = self.next()?;
        let name = match t.kind {
            TokenKind::Keyword(k) => k.as_str().to_string(),
            TokenKind::Ident(s) => self.interner.name(s).to_string(),
            _ => return self.expected("'member'", t),
        };
        Ok(match name.as_str() {
            "x" | "u" | "red" => Member::Index(0),
            "y" | "v" | "green" => Member::Index(1),
            "z" | "blue" => Member::Index(2),
            "t" | "filter" => Member::Index(3),
            "transmit" => Member::Index(4),
            "gray" | "grey" => Member::Gray,
            "hf" => Member::Hf,
            _ => return self.err(t.span, format!("Invalid member access: {name}")),
        })
    }

    /// An operand: literal, constant, variable, call or parenthesised expression.
    fn operand(&mut self, names: &mut Names) -> PResult<Node> {
        use Keyword::*;
        let t = self.next()?;
        match t.kind {
            TokenKind::Number { at } => Ok(Node::Const(self.number_value(&t, at))),
            TokenKind::Punct(Punct::LParen) => {
                let e = self.stage(5, names)?;
                self.expect(Punct::RParen)?;
                Ok(Node::Paren(std::boxed::Box::new(e)))
            }
            TokenKind::Keyword(X | U) => Ok(Node::Var(Expr::Reg(0))),
            TokenKind::Keyword(Y | V) => Ok(Node::Var(Expr::Reg(1))),
            TokenKind::Keyword(Z) => Ok(Node::Var(Expr::Reg(2))),
            TokenKind::Keyword(Pi) => Ok(Node::Const(std::f64::consts::PI)),
            TokenKind::Keyword(Clock) => Ok(Node::Const(self.options.clock)),
            TokenKind::Keyword(k) => {
                let op1 = match k {
                    Sin => Some(Op1::Sin),
                    Cos => Some(Op1::Cos),
                    Tan => Some(Op1::Tan),
                    Asin => Some(Op1::Asin),
                    Acos => Some(Op1::Acos),
                    Atan => Some(Op1::Atan),
                    Sinh => Some(Op1::Sinh),
                    Cosh => Some(Op1::Cosh),
                    Tanh => Some(Op1::Tanh),
                    Asinh => Some(Op1::Asinh),
                    Acosh => Some(Op1::Acosh),
                    Atanh => Some(Op1::Atanh),
                    Exp => Some(Op1::Exp),
                    Sqrt => Some(Op1::Sqrt),
                    Floor => Some(Op1::Floor),
                    Ceil => Some(Op1::Ceil),
                    Ln => Some(Op1::Ln),
                    Log => Some(Op1::Log10),
                    Abs => Some(Op1::Abs),
                    Int => Some(Op1::Int),
                    Radians => Some(Op1::Radians),
                    Degrees => Some(Op1::Degrees),
                    _ => None,
                };
                if let Some(op) = op1 {
                    let args = self.body_args(names)?;
                    if args.len() != 1 {
                        return self.arity_error(t, "Only one parameter expected!");
                    }
                    return Ok(Node::Call(Callee::Un(op), args));
                }
                let op2 = match k {
                    Atan2 => Some(Op2::Atan2),
                    Mod => Some(Op2::Mod),
                    Div => Some(Op2::IntDiv),
                    Pow => Some(Op2::Pow),
                    _ => None,
                };
                if let Some(op) = op2 {
                    let args = self.body_args(names)?;
                    if args.len() != 2 {
                        return self.arity_error(t, "Two parameters expected!");
                    }
                    return Ok(Node::Call(Callee::Bin(op), args));
                }
                match k {
                    Min | Max => {
                        let args = self.body_args(names)?;
                        if args.len() < 2 {
                            return self.arity_error(t, "At least two parameters expected!");
                        }
                        Ok(Node::Call(if k == Min { Callee::Min } else { Callee::Max }, args))
                    }
                    Select => {
                        let args = self.body_args(names)?;
                        if !(3..=4).contains(&args.len()) {
                            return self.arity_error(t, "Three or four parameters expected!");
                        }
                        Ok(Node::Call(Callee::Select, args))
                    }
                    Sum | Prod => {
                        self.expect(Punct::LParen)?;
                        let v = self.next()?;
                        let sym = match v.kind {
                            TokenKind::Ident(s) if self.scopes.lookup(s).is_none() => s,
                            _ => return self.err(v.span, "Local variable name expected!"),
                        };
                        names.locals.push(sym);
                        let local = names.locals.len() as u16 - 1;
                        names.max_locals = names.max_locals.max(local + 1);
                        let mut args = Vec::new();
                        for i in 0..3 {
                            self.expect(Punct::Comma)?;
                            args.push(self.stage(5, names)?);
                            if i == 2 {
                                self.expect(Punct::RParen)?;
                            }
                        }
                        names.locals.pop();
                        Ok(Node::Call(Callee::Loop { prod: k == Prod, local }, args))
                    }
                    _ => self.expected("'operand'", t),
                }
            }
            TokenKind::Ident(sym) => {
                if let Some(i) = names.locals.iter().rposition(|&s| s == sym) {
                    return Ok(Node::Var(Expr::Local(i as u16)));
                }
                if let Some(i) = names.params.iter().rposition(|&s| s == sym) {
                    let name = self.interner.name(sym);
                    return Ok(Node::Var(match name {
                        "x" | "u" => Expr::Reg(0),
                        "y" | "v" => Expr::Reg(1),
                        "z" => Expr::Reg(2),
                        _ => Expr::Param(names.params.iter().position(|&s| s == sym).unwrap_or(i) as u16),
                    }));
                }
                match self.scopes.lookup(sym).cloned() {
                    Some(Value::Num(n)) if n.n == 1 => Ok(Node::Const(n.v[0])),
                    Some(Value::Function(f)) => {
                        let args = self.body_args(names)?;
                        if args.len() != f.arity {
                            return self.err(
                                t.span,
                                format!(
                                    "Invalid number of parameters: {} supplied, {} required!",
                                    args.len(),
                                    f.arity
                                ),
                            );
                        }
                        if f.result_size() > 1 {
                            self.expect(Punct::Dot)?;
                            let m = self.member()?;
                            return Ok(Node::Call(Callee::Member(f, m), args));
                        }
                        Ok(Node::Call(Callee::User(f), args))
                    }
                    _ => self.expected("'parameter identifier or floating-point constant identifier'", t),
                }
            }
            _ => self.expected("'operand'", t),
        }
    }

    /// Code for a folded tree, with POV-Ray's rewrites of constant operands.
    fn compile(&mut self, n: Node, at: Tok) -> PResult<Expr> {
        Ok(match n {
            Node::Const(c) => Expr::Const(c),
            Node::Var(e) => e,
            Node::Paren(a) => self.compile(*a, at)?,
            Node::Neg(a) => Expr::Un(Op1::Neg, Box::new(self.compile(*a, at)?)),
            Node::List(first, rest) => {
                let mut acc = self.compile(*first, at)?;
                for (op, e) in rest {
                    if let Node::Const(c) = e {
                        acc = match op {
                            Op2::Add | Op2::Sub if c == 0.0 => acc,
                            Op2::Mul if c == 1.0 => acc,
                            Op2::Div if c == 0.0 => return self.err(at.span, "Division by zero."),
                            Op2::Div if c == 1.0 => acc,
                            Op2::Div => Expr::Bin(Op2::Mul, Box::new(acc), Box::new(Expr::Const(1.0 / c))),
                            _ => Expr::Bin(op, Box::new(acc), Box::new(Expr::Const(c))),
                        };
                        continue;
                    }
                    acc = Expr::Bin(op, Box::new(acc), Box::new(self.compile(e, at)?));
                }
                acc
            }
            Node::Call(callee, args) => {
                if let (Callee::Bin(Op2::Pow), Some(Node::Const(c))) = (&callee, args.get(1)) {
                    let c = *c;
                    if c == 0.0 {
                        return Ok(Expr::Const(1.0));
                    }
                    let base = self.compile(args[0].clone(), at)?;
                    if let Some(e) = power_chain(base.clone(), c) {
                        return Ok(e);
                    }
                    return Ok(Expr::Bin(Op2::Pow, Box::new(base), Box::new(Expr::Const(c))));
                }
                let mut a = Vec::with_capacity(args.len());
                for x in args {
                    a.push(self.compile(x, at)?);
                }
                match callee {
                    Callee::Un(op) => Expr::Un(op, Box::new(a.remove(0))),
                    Callee::Bin(op) => {
                        let b = a.pop().expect("two arguments");
                        Expr::Bin(op, Box::new(a.pop().expect("two arguments")), Box::new(b))
                    }
                    Callee::Min => Expr::Min(a),
                    Callee::Max => Expr::Max(a),
                    Callee::Select => match a.len() {
                        3 => {
                            let [c, x, y]: [Expr; 3] = a.try_into().expect("three arguments");
                            Expr::Select3(Box::new([c, x, y]))
                        }
                        _ => {
                            let [c, x, y, z]: [Expr; 4] = a.try_into().expect("four arguments");
                            Expr::Select4(Box::new([c, x, y, z]))
                        }
                    },
                    Callee::Loop { prod, local } => {
                        let [from, to, body]: [Expr; 3] = a.try_into().expect("three parts");
                        Expr::Loop {
                            prod,
                            local,
                            from: Box::new(from),
                            to: Box::new(to),
                            body: Box::new(body),
                        }
                    }
                    Callee::User(f) => Expr::Call(f, a),
                    Callee::Member(f, m) => Expr::Member(f, a, m),
                }
            }
        })
    }
}
