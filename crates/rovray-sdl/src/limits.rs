//! Resource limits that turn runaway scenes into clear errors instead of
//! stack overflows or out-of-memory kills. The defaults are far above what
//! any sample scene needs; the `rovray` command sets each one from an option.

/// Limits on the evaluator.
#[derive(Clone, Debug, PartialEq)]
pub struct Limits {
    /// Nested macro calls and include files together (`--max-macro-depth`).
    pub max_macro_depth: usize,
    /// Nested include files (`--max-include-depth`).
    pub max_include_depth: usize,
    /// Total `#while`/`#for` iterations in one parse (`--max-loop-iterations`).
    pub max_loop_iterations: u64,
    /// Elements in one array (`--max-array-elements`).
    pub max_array_elements: usize,
    /// Characters in one string value (`--max-string-length`).
    pub max_string_len: usize,
    /// Parentheses, blocks and objects written inside each other
    /// (`--max-nesting`): bounds the parser's recursion.
    pub max_nesting: usize,
    /// Objects inside objects (CSG children, clipped_by, bounded_by) in a
    /// finished object, however it was built (`--max-object-depth`):
    /// bounds the renderer's recursion.
    pub max_object_depth: usize,
    /// Bytes the process may have allocated while the scene is evaluated
    /// (`--max-memory`, in MiB). Checked only where the program counts its
    /// allocations with [`crate::memory::CountingAllocator`], as `rovray` does.
    pub max_memory: usize,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            max_macro_depth: 1000,
            max_include_depth: 64,
            max_loop_iterations: 100_000_000,
            max_array_elements: 50_000_000,
            max_string_len: 1 << 24,
            max_nesting: 1000,
            max_object_depth: 200,
            max_memory: 8 << 30,
        }
    }
}
