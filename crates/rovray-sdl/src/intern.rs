//! Identifier interning: identifiers become small integers so symbol lookups
//! hash a `u32` instead of a string.

use std::collections::HashMap;

/// An interned identifier.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Sym(pub u32);

/// The table of interned identifiers.
#[derive(Default)]
pub struct Interner {
    map: HashMap<Box<str>, Sym>,
    names: Vec<Box<str>>,
}

impl Interner {
    /// The symbol for `name`, creating it if needed.
    pub fn intern(&mut self, name: &str) -> Sym {
        if let Some(&s) = self.map.get(name) {
            return s;
        }
        let s = Sym(self.names.len() as u32);
        self.names.push(name.into());
        self.map.insert(name.into(), s);
        s
    }

    /// How many symbols there are (numbered from 0).
    pub fn len(&self) -> usize {
        self.names.len()
    }

    /// Whether no symbol is interned yet.
    pub fn is_empty(&self) -> bool {
        self.names.is_empty()
    }

    /// The text of a symbol.
    pub fn name(&self, s: Sym) -> &str {
        &self.names[s.0 as usize]
    }
}

/// A map keyed by interned identifiers.
pub type SymMap<V> = rovray_scene::CheapMap<Sym, V>;
