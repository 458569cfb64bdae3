//! Evaluating user-defined functions: the compiled expression tree with
//! POV-Ray's semantics (IEEE doubles, exact comparisons with its NaN
//! rules, C truncation for `int` and `div`, left-fold `min`/`max`), the
//! internal functions, and pattern, pigment and transformation functions.

mod internal;

use crate::pattern::PatternContext;
use glam::DVec3;
use rovray_scene::{Expr, Function, FunctionBody, Member, Op1, Op2};

/// Number of parameters of internal function `n`, if it exists.
pub fn internal_arity(n: u32) -> Option<usize> {
    internal::arity(n)
}

/// C's `(int)` of a double on x86: out of range (and NaN) gives i32::MIN.
fn c_int(x: f64) -> f64 {
    if !(-2147483648.0..2147483648.0).contains(&x) {
        -2147483648.0
    } else {
        x.trunc()
    }
}

fn truth(c: bool) -> f64 {
    if c {
        1.0
    } else {
        0.0
    }
}

/// Runs `f` on `n` zeroed floats: on the stack for the usual few (local
/// variables, call arguments), so that function calls do not allocate.
fn with_scratch<R>(n: usize, f: impl FnOnce(&mut [f64]) -> R) -> R {
    const ON_STACK: usize = 16;
    if n <= ON_STACK {
        let mut buf = [0.0; ON_STACK];
        f(&mut buf[..n])
    } else {
        f(&mut vec![0.0; n])
    }
}

/// Calls `f` with `args` (its arity); float functions return slot 0.
pub fn call(f: &Function, args: &[f64], ctx: &PatternContext) -> [f64; 5] {
    let mut regs = [0.0; 3];
    for (k, r) in f.registers.iter().enumerate() {
        if let Some(i) = r {
            regs[k] = args.get(*i as usize).copied().unwrap_or(0.0);
        }
    }
    let p = DVec3::new(regs[0], regs[1], regs[2]);
    match &f.body {
        FunctionBody::Expr { expr, locals } => {
            let env = Env {
                regs,
                params: args,
                ctx,
            };
            let v = with_scratch(*locals as usize, |slots| env.eval(expr, slots));
            [v, 0.0, 0.0, 0.0, 0.0]
        }
        FunctionBody::Internal { number, cache } => {
            let noise = |q: DVec3, g: u8| crate::noise::noise(q, g);
            let v = internal::call(*number, args, &noise, ctx.noise_generator, cache);
            [v, 0.0, 0.0, 0.0, 0.0]
        }
        FunctionBody::Pattern(pattern) => {
            let (v, _) = crate::pattern::value(ctx, pattern, p);
            [v as f64, 0.0, 0.0, 0.0, 0.0]
        }
        FunctionBody::Pigment(pigment) => {
            let c = crate::pigment::evaluate(ctx, pigment, p).to_array();
            [c[0] as f64, c[1] as f64, c[2] as f64, c[3] as f64, c[4] as f64]
        }
        FunctionBody::Transform(t) => {
            let q = t.point(p);
            [q.x, q.y, q.z, 0.0, 0.0]
        }
        FunctionBody::Spline(s) => s.eval(args.first().copied().unwrap_or(0.0)),
    }
}

/// What a body sees while it runs.
struct Env<'a> {
    regs: [f64; 3],
    params: &'a [f64],
    ctx: &'a PatternContext,
}

impl Env<'_> {
    fn eval(&self, e: &Expr, locals: &mut [f64]) -> f64 {
        match e {
            Expr::Const(c) => *c,
            Expr::Reg(r) => self.regs[*r as usize],
            Expr::Param(i) => self.params[*i as usize],
            Expr::Local(i) => locals[*i as usize],
            Expr::Un(op, a) => {
                let a = self.eval(a, locals);
                match op {
                    Op1::Neg => -a,
                    Op1::Sin => a.sin(),
                    Op1::Cos => a.cos(),
                    Op1::Tan => a.tan(),
                    Op1::Asin => a.asin(),
                    Op1::Acos => a.acos(),
                    Op1::Atan => a.atan(),
                    Op1::Sinh => a.sinh(),
                    Op1::Cosh => a.cosh(),
                    Op1::Tanh => a.tanh(),
                    Op1::Asinh => a.asinh(),
                    Op1::Acosh => a.acosh(),
                    Op1::Atanh => a.atanh(),
                    Op1::Exp => a.exp(),
                    Op1::Sqrt => a.sqrt(),
                    Op1::Floor => a.floor(),
                    Op1::Ceil => a.ceil(),
                    Op1::Ln => a.ln(),
                    Op1::Log10 => a.log10(),
                    Op1::Abs => a.abs(),
                    Op1::Int => c_int(a),
                    Op1::Radians => a * (std::f64::consts::PI / 180.0),
                    Op1::Degrees => a * (180.0 / std::f64::consts::PI),
                }
            }
            Expr::Bin(op, a, b) => {
                let a = self.eval(a, locals);
                let b = self.eval(b, locals);
                match op {
                    Op2::Add => a + b,
                    Op2::Sub => a - b,
                    Op2::Mul => a * b,
                    Op2::Div => a / b,
                    Op2::Lt => truth(a < b),
                    Op2::Le => truth(a <= b),
                    Op2::Eq => truth(a == b),
                    Op2::Ne => truth(a != b),
                    Op2::Ge => truth(a >= b || a.is_nan() || b.is_nan()),
                    Op2::Gt => truth(a > b || a.is_nan() || b.is_nan()),
                    Op2::And => truth(a != 0.0 && b != 0.0),
                    Op2::Or => truth(a != 0.0 || b != 0.0),
                    Op2::Atan2 => a.atan2(b),
                    Op2::Mod => a % b,
                    Op2::IntDiv => c_int(a / b),
                    Op2::Pow => a.powf(b),
                }
            }
            Expr::Min(args) => {
                let mut m = self.eval(&args[0], locals);
                for x in &args[1..] {
                    let c = self.eval(x, locals);
                    if c < m || c.is_nan() || m.is_nan() {
                        m = c;
                    }
                }
                m
            }
            Expr::Max(args) => {
                let mut m = self.eval(&args[0], locals);
                for x in &args[1..] {
                    let c = self.eval(x, locals);
                    if c > m {
                        m = c;
                    }
                }
                m
            }
            Expr::Select3(s) => {
                let c = self.eval(&s[0], locals);
                if c < 0.0 {
                    self.eval(&s[1], locals)
                } else {
                    self.eval(&s[2], locals)
                }
            }
            Expr::Select4(s) => {
                let c = self.eval(&s[0], locals);
                if c < 0.0 {
                    self.eval(&s[1], locals)
                } else if c == 0.0 {
                    self.eval(&s[2], locals)
                } else {
                    self.eval(&s[3], locals)
                }
            }
            Expr::Loop {
                prod,
                local,
                from,
                to,
                body,
            } => {
                let mut acc = if *prod { 1.0 } else { 0.0 };
                let mut i = self.eval(from, locals);
                let t = self.eval(to, locals);
                while i <= t {
                    locals[*local as usize] = i;
                    let v = self.eval(body, locals);
                    acc = if *prod { acc * v } else { acc + v };
                    i += 1.0;
                }
                acc
            }
            Expr::Call(f, args) => with_scratch(args.len(), |a| {
                for (slot, x) in a.iter_mut().zip(args) {
                    *slot = self.eval(x, locals);
                }
                call(f, a, self.ctx)[0]
            }),
            Expr::Member(f, args, m) => with_scratch(args.len(), |a| {
                for (slot, x) in a.iter_mut().zip(args) {
                    *slot = self.eval(x, locals);
                }
                let r = call(f, a, self.ctx);
                match m {
                    // Beyond the result POV-Ray reads the first argument.
                    Member::Index(i) if (*i as usize) < f.result_size() => r[*i as usize],
                    Member::Index(_) => a.first().copied().unwrap_or(0.0),
                    Member::Gray => 0.297 * r[0] + 0.589 * r[1] + 0.114 * r[2],
                    Member::Hf => (r[0] + r[1] / 255.0) * 0.996093,
                }
            }),
        }
    }
}
