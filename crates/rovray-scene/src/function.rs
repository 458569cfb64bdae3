//! User-defined functions (`function { … }`) compiled to an expression
//! tree the way POV-Ray's function compiler leaves them: constants folded
//! with its (sometimes surprising) rules, `x/c` turned into `x*(1/c)`,
//! small constant powers into multiplication chains. The renderer
//! evaluates them; the front end only builds them.

use crate::{Pattern, Pigment, Transform};
use std::sync::{Arc, OnceLock};

/// One-argument operations.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Op1 {
    /// `-a`.
    Neg,
    /// `sin`.
    Sin,
    /// `cos`.
    Cos,
    /// `tan`.
    Tan,
    /// `asin`.
    Asin,
    /// `acos`.
    Acos,
    /// `atan`.
    Atan,
    /// `sinh`.
    Sinh,
    /// `cosh`.
    Cosh,
    /// `tanh`.
    Tanh,
    /// `asinh`.
    Asinh,
    /// `acosh`.
    Acosh,
    /// `atanh`.
    Atanh,
    /// `exp`.
    Exp,
    /// `sqrt`.
    Sqrt,
    /// `floor`.
    Floor,
    /// `ceil`.
    Ceil,
    /// `ln` (natural logarithm).
    Ln,
    /// `log` (base 10).
    Log10,
    /// `abs`.
    Abs,
    /// `int`: truncation as C's `(int)`.
    Int,
    /// `radians`.
    Radians,
    /// `degrees`.
    Degrees,
}

/// Two-argument operations.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Op2 {
    /// `a + b`.
    Add,
    /// `a - b`.
    Sub,
    /// `a * b`.
    Mul,
    /// `a / b`.
    Div,
    /// `a < b` (exact; 0 when unordered).
    Lt,
    /// `a <= b`.
    Le,
    /// `a = b`.
    Eq,
    /// `a != b` (1 when unordered).
    Ne,
    /// `a >= b` (1 when unordered).
    Ge,
    /// `a > b` (1 when unordered).
    Gt,
    /// `a & b`.
    And,
    /// `a | b`.
    Or,
    /// `atan2(a, b)`.
    Atan2,
    /// `mod(a, b)`: C's `fmod`.
    Mod,
    /// `div(a, b)`: `(int)(a / b)`.
    IntDiv,
    /// `pow(a, b)`.
    Pow,
}

/// Members of vector-valued function results.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Member {
    /// Component 0..4.
    Index(u8),
    /// `0.297 r + 0.589 g + 0.114 b`.
    Gray,
    /// `(r + g/255)·0.996093`.
    Hf,
}

/// A compiled function body.
#[derive(Clone, Debug, PartialEq)]
pub enum Expr {
    /// A constant.
    Const(f64),
    /// Register x (0), y (1) or z (2).
    Reg(u8),
    /// A parameter by position.
    Param(u16),
    /// A `sum`/`prod` loop variable by slot.
    Local(u16),
    /// A one-argument operation.
    Un(Op1, Box<Expr>),
    /// A two-argument operation.
    Bin(Op2, Box<Expr>, Box<Expr>),
    /// `min(a, b, …)`.
    Min(Vec<Expr>),
    /// `max(a, b, …)`.
    Max(Vec<Expr>),
    /// `select(c, a, b)`: `c < 0 ? a : b`.
    Select3(Box<[Expr; 3]>),
    /// `select(c, a, b, d)`: `c < 0 ? a : c == 0 ? b : d`.
    Select4(Box<[Expr; 4]>),
    /// `sum(i, from, to, body)` or `prod(…)`.
    Loop {
        /// `prod` instead of `sum`.
        prod: bool,
        /// Slot of the loop variable.
        local: u16,
        /// First value.
        from: Box<Expr>,
        /// Last value (inclusive).
        to: Box<Expr>,
        /// The summand or factor.
        body: Box<Expr>,
    },
    /// A call of a float function.
    Call(Arc<Function>, Vec<Expr>),
    /// A member of a vector function's result.
    Member(Arc<Function>, Vec<Expr>, Member),
}

/// What a function computes.
#[derive(Clone, Debug, PartialEq)]
pub enum FunctionBody {
    /// An expression.
    Expr {
        /// The compiled body.
        expr: Expr,
        /// Loop variable slots the body needs.
        locals: u16,
    },
    /// One of POV-Ray's internal functions.
    Internal {
        /// Its number in POV-Ray's table.
        number: u32,
        /// Values some internal functions compute at their first call and
        /// keep (f_ridged_mf's exponents), shared by copies of the function.
        cache: Arc<OnceLock<Vec<f64>>>,
    },
    /// `function { pattern { … } }`: the pattern value at the point.
    Pattern(Box<Pattern>),
    /// `function { pigment { … } }`: the colour at the point (5 values).
    Pigment(Box<Pigment>),
    /// `function { transform { … } }`: the transformed point (3 values).
    Transform(Box<Transform>),
    /// `function { spline { … } }`: the spline at the first argument.
    Spline(Box<crate::Spline>),
}

/// A function value.
#[derive(Clone, Debug, PartialEq)]
pub struct Function {
    /// Number of parameters a call passes.
    pub arity: usize,
    /// For registers x, y, z: the parameter that loads it (None: 0).
    pub registers: [Option<u16>; 3],
    /// The body.
    pub body: FunctionBody,
}

impl Function {
    /// Number of values a call returns (1 for float functions).
    pub fn result_size(&self) -> usize {
        match &self.body {
            FunctionBody::Pigment(_) => 5,
            FunctionBody::Transform(_) => 3,
            FunctionBody::Spline(s) => s.terms as usize,
            _ => 1,
        }
    }
}
