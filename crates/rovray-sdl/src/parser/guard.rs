//! Where the parser enforces the limits that keep it and the renderer from
//! running out of stack or memory: nesting depth, object depth, memory.

use super::{PResult, Parser};
use rovray_scene::{Object, Shape, Span};

/// Stack left before a recursion step moves to a fresh segment, and that
/// segment's size: deep but legal nesting never overflows the thread's stack.
const RED_ZONE: usize = 128 * 1024;
const NEW_STACK: usize = 4 * 1024 * 1024;

impl Parser {
    /// Runs one level of a recursive construct (parenthesis, block, object)
    /// under the nesting limit, on a stack that grows as needed.
    pub(super) fn nested<T>(&mut self, at: Span, f: impl FnOnce(&mut Parser) -> PResult<T>) -> PResult<T> {
        if self.nesting >= self.options.limits.max_nesting {
            return self.err(
                at,
                format!(
                    "more than {} nested parentheses, blocks or objects (limit --max-nesting)",
                    self.options.limits.max_nesting
                ),
            );
        }
        self.check_memory(at)?;
        self.nesting += 1;
        let r = stacker::maybe_grow(RED_ZONE, NEW_STACK, || f(self));
        self.nesting -= 1;
        r
    }

    /// Fails when the program's counted allocations exceed the memory limit.
    pub(super) fn check_memory(&self, at: Span) -> PResult<()> {
        let used = crate::memory::in_use();
        let limit = self.options.limits.max_memory;
        if used > limit {
            return self.err(
                at,
                format!(
                    "the scene needs more than {} MiB while it is evaluated (limit --max-memory)",
                    limit >> 20
                ),
            );
        }
        Ok(())
    }

    /// Fails when objects are nested deeper than the renderer allows; loops
    /// that wrap a declared object again and again reach any depth.
    pub(super) fn check_object_depth(&self, o: &Object) -> PResult<()> {
        let limit = self.options.limits.max_object_depth;
        if object_depth(o, limit + 1) > limit {
            return self.err(
                o.span,
                format!("objects nested more than {limit} deep (limit --max-object-depth)"),
            );
        }
        Ok(())
    }
}

/// Depth of the object tree (1 for a leaf), counting no further than `cutoff`.
fn object_depth(o: &Object, cutoff: usize) -> usize {
    if cutoff <= 1 {
        return 1;
    }
    let children: &[Object] = match &o.shape {
        Shape::Csg(c) => &c.children,
        _ => &[],
    };
    let deepest = children
        .iter()
        .chain(&o.clip)
        .chain(&o.bound)
        .map(|c| object_depth(c, cutoff - 1))
        .max()
        .unwrap_or(0);
    1 + deepest
}

#[cfg(test)]
mod tests {
    use crate::{parse_text, Limits, ParseOptions};

    fn error_with(src: &str, limits: Limits) -> String {
        let out = parse_text(
            src,
            "t.pov",
            ParseOptions {
                limits,
                ..Default::default()
            },
        );
        match out.result {
            Err(d) => d.message,
            Ok(_) => String::from("no error"),
        }
    }

    #[test]
    fn deep_parentheses_end_in_an_error_at_the_limit() {
        let deep = |n: usize| format!("#declare A = {}1{};", "(".repeat(n), ")".repeat(n));
        let limits = Limits::default();
        assert_eq!(error_with(&deep(limits.max_nesting / 2), limits.clone()), "no error");
        let msg = error_with(&deep(200_000), limits);
        assert!(msg.contains("nested parentheses, blocks or objects"), "{msg}");
    }

    #[test]
    fn deep_signs_and_function_bodies_end_in_an_error() {
        let msg = error_with(&format!("#declare A = {}1;", "-".repeat(100_000)), Limits::default());
        assert!(msg.contains("--max-nesting"), "{msg}");
        let body = format!(
            "#declare F = function {{ {}x{} }}",
            "(".repeat(50_000),
            ")".repeat(50_000)
        );
        let msg = error_with(&body, Limits::default());
        assert!(msg.contains("--max-nesting"), "{msg}");
    }

    #[test]
    fn deeply_nested_objects_end_in_an_error() {
        let src = format!("{}sphere {{ 0, 1 }}{}", "union { ".repeat(50_000), "}".repeat(50_000));
        let msg = error_with(&src, Limits::default());
        assert!(msg.contains("--max-nesting"), "{msg}");
    }

    #[test]
    fn objects_deepened_in_a_loop_stop_at_the_object_depth_limit() {
        let src = "#declare A = sphere { 0, 1 }\n\
                   #for (I, 1, 500) #declare A = union { object { A } sphere { I, 1 } } #end\n\
                   object { A }";
        let msg = error_with(src, Limits::default());
        assert_eq!(msg, "objects nested more than 200 deep (limit --max-object-depth)");
        let small = Limits {
            max_object_depth: 1000,
            ..Default::default()
        };
        assert_eq!(error_with(src, small), "no error");
    }

    #[test]
    fn a_declaration_reentered_by_its_own_loop_ends_in_an_error() {
        // Found by fuzzing: the value's first token is `#end`, which jumps
        // back into the loop, which declares again, ever deeper.
        let msg = error_with("#declare I = 0;\n#while (I < 4) #declare T = #end", Limits::default());
        assert!(msg.contains("--max-nesting"), "{msg}");
    }

    #[test]
    fn sizes_written_in_the_scene_never_reserve_memory_unchecked() {
        // Found by fuzzing: `polygon { 5 * 333333333333333 …` reserved room
        // for 1.6e15 points and aborted.
        let msg = error_with("polygon { 5 * 333333333333333, <0, 0>, <1, 0> }", Limits::default());
        assert!(msg.starts_with("Expected"), "{msg}");
        let s = "#declare S = str(1, 1e18, 1e18);";
        assert_eq!(error_with(s, Limits::default()), "no error");
        let grid = "height_field { function 60000, 60000 { x } }";
        let msg = error_with(grid, Limits::default());
        assert!(msg.contains("--max-array-elements"), "{msg}");
    }

    #[test]
    fn the_nesting_limit_is_settable() {
        let tight = Limits {
            max_nesting: 10,
            ..Default::default()
        };
        let src = format!("#declare A = {}1{};", "(".repeat(20), ")".repeat(20));
        assert!(error_with(&src, tight).contains("more than 10 nested"));
    }
}
