//! The symbol-table stack with POV-Ray's dynamic scoping: one global table,
//! one per open include file and one per active macro call; lookups search
//! from the newest table down, and by-reference macro parameters are aliases
//! of the caller's variable.

use crate::intern::Sym;
use crate::value::Value;
use std::rc::Rc;

/// Where a variable lives: a table, a name, and optionally an array element.
#[derive(Clone, Debug, PartialEq)]
pub struct Place {
    /// Index of the table.
    pub scope: usize,
    /// The variable's name in that table.
    pub sym: Sym,
    /// Subscripts when the place is an array element.
    pub index: Option<Vec<usize>>,
}

#[derive(Clone, Debug)]
enum Binding {
    Value(Value),
    Alias(Place),
}

/// Why an assignment failed.
#[derive(Debug, PartialEq)]
pub enum AssignError {
    /// Array elements keep the type of the first element stored.
    ElementType {
        /// The array's element type.
        existing: &'static str,
        /// The type being stored.
        new: &'static str,
    },
    /// The subscripts are out of range or the variable is not an array.
    BadElement,
}

/// The stack of symbol tables.
pub struct Scopes {
    tables: Vec<crate::intern::SymMap<Binding>>,
}

impl Default for Scopes {
    fn default() -> Self {
        Scopes {
            tables: vec![crate::intern::SymMap::default()],
        }
    }
}

impl Scopes {
    /// Opens a table (include file or macro call).
    pub fn push(&mut self) {
        self.tables.push(crate::intern::SymMap::default());
    }

    /// Closes the newest table.
    pub fn pop(&mut self) {
        if self.tables.len() > 1 {
            self.tables.pop();
        }
    }

    /// The place the innermost visible binding of `sym` refers to.
    pub fn find(&self, sym: Sym) -> Option<Place> {
        let scope = (0..self.tables.len())
            .rev()
            .find(|&i| self.tables[i].contains_key(&sym))?;
        Some(self.resolve(Place {
            scope,
            sym,
            index: None,
        }))
    }

    fn resolve(&self, mut place: Place) -> Place {
        // Follow alias chains (an alias of an alias of …).
        for _ in 0..self.tables.len() + 1 {
            match self.tables[place.scope].get(&place.sym) {
                Some(Binding::Alias(target)) if place.index.is_none() => place = target.clone(),
                _ => break,
            }
        }
        place
    }

    /// The value at a place, if it is set.
    pub fn get(&self, place: &Place) -> Option<&Value> {
        let Binding::Value(v) = self.tables.get(place.scope)?.get(&place.sym)? else {
            return None;
        };
        match &place.index {
            None => Some(v),
            Some(idx) => {
                let Value::Array(a) = v else { return None };
                a.elems.get(a.flat_index(idx)?)?.as_ref()
            }
        }
    }

    /// The value of the innermost visible `sym`.
    pub fn lookup(&self, sym: Sym) -> Option<&Value> {
        // The common case, a plain value, takes one hash lookup; aliases
        // go through `find`.
        for table in self.tables.iter().rev() {
            match table.get(&sym) {
                Some(Binding::Value(v)) => return Some(v),
                Some(_) => return self.get(&self.find(sym)?),
                None => {}
            }
        }
        None
    }

    /// Stores `value` at `place`.
    pub fn set(&mut self, place: &Place, value: Value) -> Result<(), AssignError> {
        let table = &mut self.tables[place.scope];
        match &place.index {
            None => {
                table.insert(place.sym, Binding::Value(value));
                Ok(())
            }
            Some(idx) => {
                let Some(Binding::Value(Value::Array(a))) = table.get_mut(&place.sym) else {
                    return Err(AssignError::BadElement);
                };
                let flat = a.flat_index(idx).ok_or(AssignError::BadElement)?;
                if let Some(existing) = a.element_type() {
                    let unsupported = matches!(value, Value::Unsupported(_)) || existing == "unsupported value";
                    if existing != value.type_name()
                        && !unsupported
                        && !(is_numeric(existing) && is_numeric(value.type_name()))
                    {
                        return Err(AssignError::ElementType {
                            existing,
                            new: value.type_name(),
                        });
                    }
                }
                Rc::make_mut(a).elems[flat] = Some(value);
                Ok(())
            }
        }
    }

    /// `#declare`: overwrites the innermost visible binding, else creates a global.
    pub fn declare(&mut self, sym: Sym, value: Value) -> Result<(), AssignError> {
        let place = self.declare_place(sym);
        self.set(&place, value)
    }

    /// Where `#declare sym` binds: the innermost visible binding, else a global.
    pub fn declare_place(&self, sym: Sym) -> Place {
        self.find(sym).unwrap_or(Place {
            scope: 0,
            sym,
            index: None,
        })
    }

    /// `#local`: overwrites in the newest table (through an alias), else creates there.
    pub fn local(&mut self, sym: Sym, value: Value) -> Result<(), AssignError> {
        let place = self.local_place(sym);
        self.set(&place, value)
    }

    /// Where `#local sym` binds: the newest table (through an alias).
    pub fn local_place(&self, sym: Sym) -> Place {
        let top = self.tables.len() - 1;
        let place = Place {
            scope: top,
            sym,
            index: None,
        };
        if self.tables[top].contains_key(&sym) {
            self.resolve(place)
        } else {
            place
        }
    }

    /// Whether the table a place refers to still exists.
    pub fn is_live(&self, place: &Place) -> bool {
        place.scope < self.tables.len()
    }

    /// Binds `sym` in the newest table as an alias of `target`.
    pub fn alias(&mut self, sym: Sym, target: Place) {
        let top = self.tables.len() - 1;
        self.tables[top].insert(sym, Binding::Alias(target));
    }

    /// Binds `sym` to `value` in the newest table (macro parameters by value).
    pub fn bind_local(&mut self, sym: Sym, value: Value) {
        let top = self.tables.len() - 1;
        self.tables[top].insert(sym, Binding::Value(value));
    }

    /// Creates a global binding (macro definitions live in the global table).
    pub fn set_global(&mut self, sym: Sym, value: Value) {
        self.tables[0].insert(sym, Binding::Value(value));
    }

    /// `#undef`: removes the innermost binding; returns whether there was one.
    pub fn undef(&mut self, sym: Sym) -> bool {
        for t in self.tables.iter_mut().rev() {
            if t.remove(&sym).is_some() {
                return true;
            }
        }
        false
    }

    /// Clears an array element (`#undef A[i]`).
    pub fn undef_element(&mut self, place: &Place) -> bool {
        let Some(idx) = &place.index else { return false };
        if let Some(Binding::Value(Value::Array(a))) = self.tables[place.scope].get_mut(&place.sym) {
            if let Some(flat) = a.flat_index(idx) {
                Rc::make_mut(a).elems[flat] = None;
                return true;
            }
        }
        false
    }
}

fn is_numeric(t: &str) -> bool {
    matches!(t, "float" | "uv vector" | "vector" | "4D vector" | "color")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::value::Num;

    fn f(x: f64) -> Value {
        Value::Num(Num::float(x))
    }

    #[test]
    fn declare_writes_the_innermost_visible_binding() {
        let mut s = Scopes::default();
        let x = Sym(1);
        s.declare(x, f(10.0)).unwrap();
        s.push();
        s.local(x, f(25.0)).unwrap();
        s.push();
        s.declare(x, f(30.0)).unwrap();
        assert_eq!(s.lookup(x), Some(&f(30.0)));
        s.pop();
        s.pop();
        assert_eq!(s.lookup(x), Some(&f(10.0)));
    }

    #[test]
    fn aliases_write_through_even_with_local() {
        let mut s = Scopes::default();
        let a = Sym(1);
        let p = Sym(2);
        s.declare(a, f(1.0)).unwrap();
        let target = s.find(a).unwrap();
        s.push();
        s.alias(p, target);
        s.local(p, f(2.0)).unwrap();
        s.pop();
        assert_eq!(s.lookup(a), Some(&f(2.0)));
    }

    #[test]
    fn undeclared_declare_creates_a_global() {
        let mut s = Scopes::default();
        s.push();
        s.declare(Sym(3), f(1.0)).unwrap();
        s.pop();
        assert_eq!(s.lookup(Sym(3)), Some(&f(1.0)));
    }
}
