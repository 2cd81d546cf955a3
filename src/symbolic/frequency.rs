//! Frequencies: the rational linear combinations of angle symbols inside a sine or a
//! cosine, `phi2 + phi3`, `2*q1 - q2/2`.

use std::cmp::Ordering;

use super::error::SymbolicError;
use super::rational::Rational;
use super::symbol::Symbol;

/// A rational linear combination `k_1·θ_1 + … + k_n·θ_n` of angle symbols, sorted by
/// symbol with no zero coefficient, normalised so the first coefficient is positive
/// (using cos(−x) = cos x and sin(−x) = −sin x). The empty combination is the angle 0.
///
/// # Examples
/// ```
/// use chainlab::symbolic::{Frequency, Rational, Symbol};
/// let (a, b) = (Symbol::new("a"), Symbol::new("b"));
/// let (f, negated) = Frequency::normalised(vec![(b, Rational::ONE), (a, Rational::MINUS_ONE)])?;
/// assert!(negated); // −a + b became a − b
/// assert_eq!(f.components(), &[(a, Rational::ONE), (b, Rational::MINUS_ONE)]);
/// # Ok::<(), chainlab::symbolic::SymbolicError>(())
/// ```
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
pub struct Frequency(Vec<(Symbol, Rational)>);

impl Frequency {
    /// The empty combination (angle 0).
    #[must_use]
    pub fn zero() -> Self {
        Self(Vec::new())
    }

    /// `1·s`.
    #[must_use]
    pub fn symbol(s: Symbol) -> Self {
        Self(vec![(s, Rational::ONE)])
    }

    /// Normalises any combination: sorts, adds up repeated symbols, drops zeros and, if
    /// the first coefficient is negative, negates all of them. Returns the combination and
    /// whether it was negated.
    ///
    /// # Errors
    /// [`SymbolicError::Overflow`] if adding up a repeated symbol overflows.
    pub fn normalised(mut parts: Vec<(Symbol, Rational)>) -> Result<(Self, bool), SymbolicError> {
        parts.sort_by_key(|x| x.0);
        let mut merged: Vec<(Symbol, Rational)> = Vec::with_capacity(parts.len());
        for (s, k) in parts {
            match merged.last_mut() {
                Some(last) if last.0 == s => last.1 = last.1.checked_add(k)?,
                _ => merged.push((s, k)),
            }
        }
        merged.retain(|(_, k)| !k.is_zero());
        Ok(Self::from_sorted(merged))
    }

    /// From sorted, merged, nonzero parts: negates if needed.
    pub(crate) fn from_sorted(mut parts: Vec<(Symbol, Rational)>) -> (Self, bool) {
        let negate = parts.first().is_some_and(|(_, k)| k.is_negative());
        if negate {
            for (_, k) in &mut parts {
                *k = -*k;
            }
        }
        (Self(parts), negate)
    }

    /// The components `(symbol, coefficient)`, sorted by symbol, none zero, the first
    /// positive.
    #[must_use]
    pub fn components(&self) -> &[(Symbol, Rational)] {
        &self.0
    }

    /// Whether this is the angle 0.
    #[must_use]
    pub fn is_zero(&self) -> bool {
        self.0.is_empty()
    }

    /// The coefficient of `s` (0 when absent).
    #[must_use]
    pub fn coefficient(&self, s: Symbol) -> Rational {
        self.0
            .binary_search_by(|(x, _)| x.cmp(&s))
            .map_or(Rational::ZERO, |i| self.0[i].1)
    }

    /// `self + sign·other`, sorted and merged with zeros dropped, not yet normalised.
    pub(crate) fn combine(
        &self,
        other: &Self,
        subtract: bool,
    ) -> Result<Vec<(Symbol, Rational)>, SymbolicError> {
        let (a, b) = (&self.0, &other.0);
        let mut out = Vec::with_capacity(a.len() + b.len());
        let (mut i, mut j) = (0, 0);
        let sign = |k: Rational| if subtract { -k } else { k };
        while i < a.len() && j < b.len() {
            match a[i].0.cmp(&b[j].0) {
                Ordering::Less => {
                    out.push(a[i]);
                    i += 1;
                }
                Ordering::Greater => {
                    out.push((b[j].0, sign(b[j].1)));
                    j += 1;
                }
                Ordering::Equal => {
                    let k = a[i].1.checked_add(sign(b[j].1))?;
                    if !k.is_zero() {
                        out.push((a[i].0, k));
                    }
                    i += 1;
                    j += 1;
                }
            }
        }
        out.extend_from_slice(&a[i..]);
        out.extend(b[j..].iter().map(|&(s, k)| (s, sign(k))));
        Ok(out)
    }
}
