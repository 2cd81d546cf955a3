//! Monomials: products of symbols to positive integer powers, `l2·phi12_dot^2`.

use super::error::SymbolicError;
use super::rational::Rational;
use super::symbol::Symbol;

/// A product of symbols to positive integer powers, sorted by symbol; the empty product
/// is 1.
///
/// # Examples
/// ```
/// use chainlab::symbolic::{Monomial, Symbol};
/// let (l, w) = (Symbol::new("l2"), Symbol::new("w"));
/// let m = Monomial::symbol(w).checked_mul(&Monomial::symbol(l))?.checked_mul(&Monomial::symbol(w))?;
/// assert_eq!(m.factors(), &[(l, 1), (w, 2)]);
/// assert_eq!(m.degree(), 3);
/// # Ok::<(), chainlab::symbolic::SymbolicError>(())
/// ```
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
pub struct Monomial(Vec<(Symbol, u32)>);

impl Monomial {
    /// The empty product, 1.
    #[must_use]
    pub fn one() -> Self {
        Self(Vec::new())
    }

    /// A single symbol to the first power.
    #[must_use]
    pub fn symbol(s: Symbol) -> Self {
        Self(vec![(s, 1)])
    }

    /// From factors already sorted by symbol, each symbol once, exponents at least 1.
    pub(crate) fn from_sorted(factors: Vec<(Symbol, u32)>) -> Self {
        Self(factors)
    }

    /// The factors `(symbol, exponent)`, sorted by symbol, every exponent at least 1.
    #[must_use]
    pub fn factors(&self) -> &[(Symbol, u32)] {
        &self.0
    }

    /// Whether this is the empty product 1.
    #[must_use]
    pub fn is_one(&self) -> bool {
        self.0.is_empty()
    }

    /// The total degree (sum of the exponents).
    #[must_use]
    pub fn degree(&self) -> u64 {
        self.0.iter().map(|&(_, e)| u64::from(e)).sum()
    }

    /// The exponent of `s` (0 when absent).
    #[must_use]
    pub fn exponent(&self, s: Symbol) -> u32 {
        self.0
            .binary_search_by(|(x, _)| x.cmp(&s))
            .map_or(0, |i| self.0[i].1)
    }

    /// The product of two monomials.
    ///
    /// # Errors
    /// [`SymbolicError::Overflow`] if an exponent exceeds `u32::MAX`.
    pub fn checked_mul(&self, other: &Self) -> Result<Self, SymbolicError> {
        if other.0.is_empty() {
            return Ok(self.clone());
        }
        if self.0.is_empty() {
            return Ok(other.clone());
        }
        let mut out = Vec::with_capacity(self.0.len() + other.0.len());
        let (mut i, mut j) = (0, 0);
        let (a, b) = (&self.0, &other.0);
        while i < a.len() && j < b.len() {
            match a[i].0.cmp(&b[j].0) {
                std::cmp::Ordering::Less => {
                    out.push(a[i]);
                    i += 1;
                }
                std::cmp::Ordering::Greater => {
                    out.push(b[j]);
                    j += 1;
                }
                std::cmp::Ordering::Equal => {
                    let e = a[i].1.checked_add(b[j].1).ok_or(SymbolicError::OVERFLOW)?;
                    out.push((a[i].0, e));
                    i += 1;
                    j += 1;
                }
            }
        }
        out.extend_from_slice(&a[i..]);
        out.extend_from_slice(&b[j..]);
        Ok(Self(out))
    }

    /// This monomial times `s`.
    ///
    /// # Errors
    /// [`SymbolicError::Overflow`] if the exponent of `s` exceeds `u32::MAX`.
    pub fn times_symbol(&self, s: Symbol) -> Result<Self, SymbolicError> {
        let mut v = self.0.clone();
        match v.binary_search_by(|(x, _)| x.cmp(&s)) {
            Ok(i) => v[i].1 = v[i].1.checked_add(1).ok_or(SymbolicError::OVERFLOW)?,
            Err(i) => v.insert(i, (s, 1)),
        }
        Ok(Self(v))
    }

    /// This monomial with one factor `s` taken out (unchanged if `s` is absent).
    #[must_use]
    pub fn without_one(&self, s: Symbol) -> Self {
        let mut v = self.0.clone();
        if let Ok(i) = v.binary_search_by(|(x, _)| x.cmp(&s)) {
            if v[i].1 > 1 {
                v[i].1 -= 1;
            } else {
                v.remove(i);
            }
        }
        Self(v)
    }

    /// The same value with at most one square root: √2·√2 = 2, √2·√3 = √6, √6·√6 = 6, …
    /// Returns the reduced monomial and the rational factor that came out.
    ///
    /// # Errors
    /// [`SymbolicError::Overflow`] if the factor does not fit.
    pub(crate) fn reduce_surds(self) -> Result<(Self, Rational), SymbolicError> {
        // Square roots sort first: a monomial without one at the front has none.
        let count = self
            .0
            .iter()
            .take_while(|(s, _)| s.radicand().is_some())
            .count();
        if count == 0 || (count == 1 && self.0[0].1 == 1) {
            return Ok((self, Rational::ONE));
        }
        // The value is 2^(a/2)·3^(b/2) with a, b the exponents of √2 and √3 in it.
        let (mut a, mut b) = (0u64, 0u64);
        for &(s, e) in &self.0[..count] {
            let e = u64::from(e);
            match s.radicand() {
                Some(2) => a += e,
                Some(3) => b += e,
                _ => {
                    a += e;
                    b += e;
                }
            }
        }
        let power = |base: i64, e: u64| -> Result<Rational, SymbolicError> {
            let e = i64::try_from(e).map_err(|_| SymbolicError::OVERFLOW)?;
            Rational::from_i64(base).checked_pow(e)
        };
        let factor = power(2, a / 2)?.checked_mul(power(3, b / 2)?)?;
        let left = match (a % 2, b % 2) {
            (1, 1) => Symbol::surd(6),
            (1, _) => Symbol::surd(2),
            (_, 1) => Symbol::surd(3),
            _ => None,
        };
        let mut factors: Vec<(Symbol, u32)> = left.map(|s| (s, 1)).into_iter().collect();
        factors.extend_from_slice(&self.0[count..]);
        Ok((Self(factors), factor))
    }

    /// The greatest common divisor: each symbol to the smaller of its two exponents.
    #[must_use]
    pub fn gcd(&self, other: &Self) -> Self {
        let mut out = Vec::new();
        let (mut i, mut j) = (0, 0);
        let (a, b) = (&self.0, &other.0);
        while i < a.len() && j < b.len() {
            match a[i].0.cmp(&b[j].0) {
                std::cmp::Ordering::Less => i += 1,
                std::cmp::Ordering::Greater => j += 1,
                std::cmp::Ordering::Equal => {
                    out.push((a[i].0, a[i].1.min(b[j].1)));
                    i += 1;
                    j += 1;
                }
            }
        }
        Self(out)
    }

    /// `self / divisor` when `divisor` divides `self`, else `None`.
    #[must_use]
    pub fn exact_div(&self, divisor: &Self) -> Option<Self> {
        let mut out = Vec::with_capacity(self.0.len());
        let mut j = 0;
        let b = &divisor.0;
        for &(s, e) in &self.0 {
            if j < b.len() && b[j].0 < s {
                return None;
            }
            if j < b.len() && b[j].0 == s {
                let d = b[j].1;
                j += 1;
                match e.checked_sub(d) {
                    None => return None,
                    Some(0) => {}
                    Some(r) => out.push((s, r)),
                }
            } else {
                out.push((s, e));
            }
        }
        (j == b.len()).then_some(Self(out))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gcd_and_division() {
        let (a, b, c) = (Symbol::new("a"), Symbol::new("b"), Symbol::new("c"));
        let m = Monomial(vec![(a, 2), (b, 1)]);
        let n = Monomial(vec![(a, 1), (c, 3)]);
        assert_eq!(m.gcd(&n), Monomial(vec![(a, 1)]));
        assert_eq!(
            m.exact_div(&Monomial(vec![(a, 1)])),
            Some(Monomial(vec![(a, 1), (b, 1)]))
        );
        assert_eq!(m.exact_div(&n), None);
        assert_eq!(m.exact_div(&m), Some(Monomial::one()));
        assert_eq!(m.without_one(b), Monomial(vec![(a, 2)]));
        assert_eq!(m.times_symbol(c).unwrap().exponent(c), 1);
        let huge = Monomial(vec![(a, u32::MAX)]);
        assert!(huge.checked_mul(&m).is_err());
    }
}
