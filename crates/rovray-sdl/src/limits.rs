//! Resource limits that turn runaway scenes into clear errors instead of
//! stack overflows or out-of-memory kills. The defaults are far above what
//! any sample scene needs.

/// Limits on the evaluator.
#[derive(Clone, Debug, PartialEq)]
pub struct Limits {
    /// Nested macro calls and include files together.
    pub max_nesting: usize,
    /// Nested include files.
    pub max_include_depth: usize,
    /// Total `#while`/`#for` iterations in one parse.
    pub max_loop_iterations: u64,
    /// Elements in one array.
    pub max_array_elements: usize,
    /// Characters in one string value.
    pub max_string_len: usize,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            max_nesting: 1000,
            max_include_depth: 64,
            max_loop_iterations: 100_000_000,
            max_array_elements: 50_000_000,
            max_string_len: 1 << 24,
        }
    }
}
