//! The stack of interiors a ray is travelling through (for refraction
//! indices and fading), small and `Copy` so rays carry it without allocating.

/// Most interiors a ray tracks at once.
const CAPACITY: usize = 16;

/// Interiors a ray is inside, innermost last.
#[derive(Clone, Copy, Debug, Default)]
pub struct InteriorStack {
    ids: [u32; CAPACITY],
    len: u8,
}

impl InteriorStack {
    /// The innermost interior.
    pub fn top(&self) -> Option<usize> {
        (self.len > 0).then(|| self.ids[self.len as usize - 1] as usize)
    }

    /// Number of interiors on the stack.
    pub fn depth(&self) -> usize {
        self.len as usize
    }

    /// Enters an interior (ignored when full).
    pub fn push(&mut self, id: usize) {
        if (self.len as usize) < CAPACITY {
            self.ids[self.len as usize] = id as u32;
            self.len += 1;
        }
    }

    /// Leaves the innermost interior.
    pub fn pop(&mut self) {
        self.len = self.len.saturating_sub(1);
    }

    /// The interiors on the stack, outermost first.
    pub fn ids(&self) -> &[u32] {
        &self.ids[..self.len as usize]
    }

    /// Whether `id` is anywhere on the stack.
    pub fn contains(&self, id: usize) -> bool {
        self.ids[..self.len as usize].contains(&(id as u32))
    }

    /// Whether every interior on the stack is hollow (so atmosphere
    /// applies), given each interior's flag.
    pub fn is_hollow(&self, hollow: &[bool]) -> bool {
        self.ids[..self.len as usize].iter().all(|&i| hollow[i as usize])
    }

    /// Removes `id` from wherever it is.
    pub fn remove(&mut self, id: usize) {
        let n = self.len as usize;
        if let Some(i) = self.ids[..n].iter().position(|&x| x == id as u32) {
            self.ids.copy_within(i + 1..n, i);
            self.len -= 1;
        }
    }
}
