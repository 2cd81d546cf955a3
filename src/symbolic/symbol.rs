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
/// name, except the constants: `sqrt(2)`, `sqrt(3)`, `sqrt(6)` come first, the radian of
/// constant angles last.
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

/// The names of the square roots that the sines and cosines of multiples of π/12 need:
/// every such value is a rational combination of 1, √2, √3 and √6 (a basis of the number
/// field Q(√2, √3)), so a form whose monomials carry at most one of them stays canonical.
/// The names are the input syntax, so a rendered form parses back to itself.
pub(crate) const SURD_NAMES: [(&str, u32); 3] = [("sqrt(2)", 2), ("sqrt(3)", 3), ("sqrt(6)", 6)];

/// The unit angle, one radian: a constant angle that is not a multiple of π/12
/// (`1.528096327`, `0.5236`) is a rational multiple of it inside a frequency. Treating it
/// as an indeterminate is exact: e^(i/N) is transcendental (Lindemann–Weierstrass), so a
/// trigonometric polynomial in it with algebraic coefficients vanishes only when it is 0.
pub(crate) const RADIAN_NAME: &str = "1 rad";

/// A special constant's place in the order of symbols: square roots first (they read as
/// part of the coefficient), then the ordinary names, the radian last (`q1 + 0.5`).
fn rank(name: &str) -> u8 {
    if name.starts_with("sqrt(") {
        0
    } else if name == RADIAN_NAME {
        2
    } else {
        1
    }
}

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

    /// √n for n = 2, 3 or 6 (a constant, never a variable).
    #[must_use]
    pub(crate) fn surd(n: u32) -> Option<Self> {
        SURD_NAMES
            .iter()
            .find(|(_, k)| *k == n)
            .map(|(name, _)| Self::new(name))
    }

    /// The radicand n when this is √n.
    #[must_use]
    pub(crate) fn radicand(self) -> Option<u32> {
        SURD_NAMES
            .iter()
            .find(|(name, _)| *name == self.0)
            .map(|&(_, k)| k)
    }

    /// The unit angle (one radian) of constant angles inside a frequency.
    #[must_use]
    pub(crate) fn radian() -> Self {
        Self::new(RADIAN_NAME)
    }

    /// Whether this is the unit angle.
    #[must_use]
    pub fn is_radian(self) -> bool {
        self.0 == RADIAN_NAME
    }

    /// Whether this stands for a number (√2, √3, √6, one radian), not a variable.
    #[must_use]
    pub fn is_constant(self) -> bool {
        rank(self.0) != 1
    }

    /// The value of a constant symbol ([`is_constant`](Self::is_constant)).
    #[must_use]
    pub fn constant_value(self) -> Option<f64> {
        if self.is_radian() {
            return Some(1.0);
        }
        self.radicand().map(|n| f64::from(n).sqrt())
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
            rank(self.0)
                .cmp(&rank(other.0))
                .then_with(|| self.0.cmp(other.0))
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
