//! Interned symbol names: copying, comparing for equality and hashing are cheap, and the
//! order is the order of the names, so canonical forms do not depend on which names were
//! seen first.

use std::cmp::Ordering;
use std::collections::HashSet;
use std::fmt;
use std::hash::{Hash, Hasher};
use std::sync::{Mutex, OnceLock};

/// A symbol: a parameter (`l2`), a joint coordinate (`phi12`), one of its derivatives
/// (`phi12_dot`) or time (`t`).
///
/// Names are interned for the life of the program (each distinct name is stored once),
/// so `Symbol` is `Copy` and equality is a pointer comparison. Symbols are ordered by
/// name.
///
/// # Examples
/// ```
/// use chainlab::symbolic::Symbol;
/// let a = Symbol::new("phi12");
/// assert_eq!(a, Symbol::new("phi12"));
/// assert!(Symbol::new("d4") < a);
/// assert_eq!(a.name(), "phi12");
/// ```
#[derive(Clone, Copy)]
pub struct Symbol(&'static str);

fn interner() -> &'static Mutex<HashSet<&'static str>> {
    static NAMES: OnceLock<Mutex<HashSet<&'static str>>> = OnceLock::new();
    NAMES.get_or_init(|| Mutex::new(HashSet::new()))
}

/// The name written for π when it appears inside an intermediate result.
pub(crate) const PI_NAME: &str = "π";

impl Symbol {
    /// The symbol called `name`.
    #[must_use]
    pub fn new(name: &str) -> Self {
        // A poisoned lock only means another thread panicked while inserting; the set
        // itself is still a valid set of names.
        let mut names = interner()
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        if let Some(existing) = names.get(name) {
            return Self(existing);
        }
        let leaked: &'static str = Box::leak(name.to_string().into_boxed_str());
        names.insert(leaked);
        Self(leaked)
    }

    /// π, used only inside the conversion from expressions (never in a finished form).
    #[must_use]
    pub(crate) fn pi() -> Self {
        Self::new(PI_NAME)
    }

    /// The name.
    #[must_use]
    pub fn name(self) -> &'static str {
        self.0
    }
}

impl PartialEq for Symbol {
    fn eq(&self, other: &Self) -> bool {
        // Interned: equal names are the same allocation.
        std::ptr::eq(self.0, other.0)
    }
}

impl Eq for Symbol {}

impl Hash for Symbol {
    fn hash<H: Hasher>(&self, state: &mut H) {
        self.0.hash(state);
    }
}

impl PartialOrd for Symbol {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Symbol {
    fn cmp(&self, other: &Self) -> Ordering {
        if self == other {
            Ordering::Equal
        } else {
            self.0.cmp(other.0)
        }
    }
}

impl fmt::Debug for Symbol {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.0)
    }
}

impl fmt::Display for Symbol {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.0)
    }
}
