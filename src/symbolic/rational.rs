//! Exact rational numbers with 128-bit numerator and denominator, every operation
//! checked: an overflow is an error ([`SymbolicError::Overflow`]), never a wrong number.

use std::cmp::Ordering;
use std::fmt;

use super::error::SymbolicError;

/// An exact rational number `numerator / denominator`, always in lowest terms with a
/// positive denominator, so two equal numbers have equal fields.
///
/// The numerator is never `i128::MIN`, so negation cannot overflow.
///
/// # Examples
/// ```
/// use chainlab::symbolic::Rational;
/// let x = Rational::from_decimal("0.35")?;
/// assert_eq!((x.numerator(), x.denominator()), (7, 20));
/// let y = x.checked_add(Rational::new(1, 4)?)?;
/// assert_eq!(y.to_string(), "3/5");
/// # Ok::<(), chainlab::symbolic::SymbolicError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Rational {
    num: i128,
    den: i128,
}

/// Stein's binary gcd of two nonzero unsigned integers, for any width.
macro_rules! binary_gcd {
    ($a:expr, $b:expr) => {{
        let (a, mut b) = ($a, $b);
        let shift = (a | b).trailing_zeros();
        let mut a = a >> a.trailing_zeros();
        while b != 0 {
            b >>= b.trailing_zeros();
            if a > b {
                std::mem::swap(&mut a, &mut b);
            }
            b -= a;
        }
        a << shift
    }};
}

/// Greatest common divisor (binary algorithm; 64-bit when both fit).
fn gcd(a: u128, b: u128) -> u128 {
    if a == 0 {
        return b;
    }
    if b == 0 {
        return a;
    }
    if let (Ok(a), Ok(b)) = (u64::try_from(a), u64::try_from(b)) {
        return u128::from(binary_gcd!(a, b));
    }
    binary_gcd!(a, b)
}

/// `gcd(|a|, b)` for `b > 0`, as an `i128` (it divides `b`, so it fits).
fn gcd_i(a: i128, b: i128) -> i128 {
    // Both gcd arguments are at most 2^127, and so is the result; b > 0 bounds it.
    i128::try_from(gcd(a.unsigned_abs(), b.unsigned_abs())).unwrap_or(1)
}

const OVERFLOW: SymbolicError = SymbolicError::OVERFLOW;

impl Rational {
    /// 0
    pub const ZERO: Self = Self { num: 0, den: 1 };
    /// 1
    pub const ONE: Self = Self { num: 1, den: 1 };
    /// −1
    pub const MINUS_ONE: Self = Self { num: -1, den: 1 };
    /// 1/2
    pub const HALF: Self = Self { num: 1, den: 2 };

    /// `num / den` in lowest terms.
    ///
    /// # Errors
    /// [`SymbolicError::Outside`] with [`DivisionByZero`](super::OutsideReason::DivisionByZero)
    /// (column 0) if `den` is zero; [`SymbolicError::Overflow`] if the result cannot be
    /// represented (a numerator of `i128::MIN`).
    pub fn new(num: i128, den: i128) -> Result<Self, SymbolicError> {
        if den == 0 {
            return Err(SymbolicError::Outside {
                reason: super::OutsideReason::DivisionByZero,
                column: 0,
            });
        }
        let g =
            i128::try_from(gcd(num.unsigned_abs(), den.unsigned_abs())).map_err(|_| OVERFLOW)?;
        let (mut num, mut den) = (num / g, den / g);
        if den < 0 {
            num = num.checked_neg().ok_or(OVERFLOW)?;
            den = den.checked_neg().ok_or(OVERFLOW)?;
        }
        if num == i128::MIN {
            return Err(OVERFLOW);
        }
        Ok(Self { num, den })
    }

    /// The integer `n`.
    ///
    /// # Errors
    /// [`SymbolicError::Overflow`] for `i128::MIN`, whose negation does not fit.
    pub fn integer(n: i128) -> Result<Self, SymbolicError> {
        if n == i128::MIN {
            Err(OVERFLOW)
        } else {
            Ok(Self { num: n, den: 1 })
        }
    }

    /// A small integer (always representable).
    #[must_use]
    pub fn from_i64(n: i64) -> Self {
        Self {
            num: i128::from(n),
            den: 1,
        }
    }

    /// The numerator (sign included).
    #[must_use]
    pub fn numerator(self) -> i128 {
        self.num
    }

    /// The denominator (positive).
    #[must_use]
    pub fn denominator(self) -> i128 {
        self.den
    }

    /// Whether this is 0.
    #[must_use]
    pub fn is_zero(self) -> bool {
        self.num == 0
    }

    /// Whether this is 1.
    #[must_use]
    pub fn is_one(self) -> bool {
        self.num == 1 && self.den == 1
    }

    /// Whether this is an integer.
    #[must_use]
    pub fn is_integer(self) -> bool {
        self.den == 1
    }

    /// Whether this is below zero.
    #[must_use]
    pub fn is_negative(self) -> bool {
        self.num < 0
    }

    /// The absolute value.
    #[must_use]
    pub fn abs(self) -> Self {
        Self {
            num: self.num.abs(),
            den: self.den,
        }
    }

    /// The nearest `f64`.
    #[must_use]
    pub fn to_f64(self) -> f64 {
        // Both conversions round; for the sizes met in kinematics the quotient is exact
        // to the last bit or one ulp off, which numeric checks tolerate.
        self.num as f64 / self.den as f64
    }

    /// `self + other`.
    ///
    /// # Errors
    /// [`SymbolicError::Overflow`] if the exact result does not fit in 128 bits.
    pub fn checked_add(self, other: Self) -> Result<Self, SymbolicError> {
        if self.den == 1 && other.den == 1 {
            let num = self.num.checked_add(other.num).ok_or(OVERFLOW)?;
            return Self::integer(num);
        }
        // Knuth 4.5.1: with g = gcd(b, d), a/b + c/d = t / (b/g · d/g2), t = a·d/g + c·b/g,
        // g2 = gcd(t, g). The result is already in lowest terms.
        let g = gcd_i(self.den, other.den);
        let (b1, d1) = (self.den / g, other.den / g);
        let t = self
            .num
            .checked_mul(d1)
            .and_then(|x| other.num.checked_mul(b1).and_then(|y| x.checked_add(y)))
            .ok_or(OVERFLOW)?;
        if t == 0 {
            return Ok(Self::ZERO);
        }
        let g2 = gcd_i(t, g);
        let den = b1.checked_mul(other.den / g2).ok_or(OVERFLOW)?;
        let num = t / g2;
        if num == i128::MIN {
            return Err(OVERFLOW);
        }
        Ok(Self { num, den })
    }

    /// `self − other`.
    ///
    /// # Errors
    /// [`SymbolicError::Overflow`] if the exact result does not fit in 128 bits.
    pub fn checked_sub(self, other: Self) -> Result<Self, SymbolicError> {
        self.checked_add(-other)
    }

    /// `self · other`.
    ///
    /// # Errors
    /// [`SymbolicError::Overflow`] if the exact result does not fit in 128 bits.
    pub fn checked_mul(self, other: Self) -> Result<Self, SymbolicError> {
        if self.num == 0 || other.num == 0 {
            return Ok(Self::ZERO);
        }
        if self.den == 1 && other.den == 1 {
            return Self::integer(self.num.checked_mul(other.num).ok_or(OVERFLOW)?);
        }
        let g1 = gcd_i(self.num, other.den);
        let g2 = gcd_i(other.num, self.den);
        let num = (self.num / g1)
            .checked_mul(other.num / g2)
            .ok_or(OVERFLOW)?;
        let den = (self.den / g2)
            .checked_mul(other.den / g1)
            .ok_or(OVERFLOW)?;
        if num == i128::MIN {
            return Err(OVERFLOW);
        }
        Ok(Self { num, den })
    }

    /// `1 / self`.
    ///
    /// # Errors
    /// [`SymbolicError::Outside`] (division by zero) if `self` is 0.
    pub fn checked_recip(self) -> Result<Self, SymbolicError> {
        if self.num == 0 {
            return Err(SymbolicError::Outside {
                reason: super::OutsideReason::DivisionByZero,
                column: 0,
            });
        }
        // The numerator is never i128::MIN, so its absolute value fits.
        let (num, den) = if self.num < 0 {
            (-self.den, -self.num)
        } else {
            (self.den, self.num)
        };
        Ok(Self { num, den })
    }

    /// `self / other`.
    ///
    /// # Errors
    /// Division by zero or overflow, as for [`checked_recip`](Self::checked_recip) and
    /// [`checked_mul`](Self::checked_mul).
    pub fn checked_div(self, other: Self) -> Result<Self, SymbolicError> {
        self.checked_mul(other.checked_recip()?)
    }

    /// `self ^ n` for an integer `n` (negative powers of a nonzero number included).
    ///
    /// # Errors
    /// Overflow, or division by zero for a negative power of 0.
    pub fn checked_pow(self, n: i64) -> Result<Self, SymbolicError> {
        let base = if n < 0 { self.checked_recip()? } else { self };
        let mut e = n.unsigned_abs();
        let mut result = Self::ONE;
        let mut square = base;
        while e > 0 {
            if e & 1 == 1 {
                result = result.checked_mul(square)?;
            }
            e >>= 1;
            if e > 0 {
                square = square.checked_mul(square)?;
            }
        }
        Ok(result)
    }

    /// The largest integer not above `self`.
    #[must_use]
    pub fn floor(self) -> i128 {
        self.num.div_euclid(self.den)
    }

    /// Reads a decimal literal exactly from its text: `"0.35"` is 7/20, `"1e-3"` is
    /// 1/1000, `"2.5E2"` is 250. An optional leading sign is accepted.
    ///
    /// # Errors
    /// [`SymbolicError::Outside`] with
    /// [`UnreadableNumber`](super::OutsideReason::UnreadableNumber) (column 0) if the text
    /// is not a decimal number; [`SymbolicError::Overflow`] if it needs more than 128 bits.
    pub fn from_decimal(text: &str) -> Result<Self, SymbolicError> {
        let unreadable = || SymbolicError::Outside {
            reason: super::OutsideReason::UnreadableNumber(text.to_string()),
            column: 0,
        };
        let (negative, rest) = match text.as_bytes().first() {
            Some(b'-') => (true, &text[1..]),
            Some(b'+') => (false, &text[1..]),
            _ => (false, text),
        };
        let (mantissa, exponent) = match rest.find(['e', 'E']) {
            Some(i) => (&rest[..i], Some(&rest[i + 1..])),
            None => (rest, None),
        };
        let (int_part, frac_part) = match mantissa.find('.') {
            Some(i) => (&mantissa[..i], &mantissa[i + 1..]),
            None => (mantissa, ""),
        };
        let all_digits = |s: &str| s.bytes().all(|b| b.is_ascii_digit());
        if (int_part.is_empty() && frac_part.is_empty())
            || !all_digits(int_part)
            || !all_digits(frac_part)
        {
            return Err(unreadable());
        }
        let mut exp10: i128 = match exponent {
            None => 0,
            Some(e) => {
                let (sign, digits) = match e.as_bytes().first() {
                    Some(b'-') => (-1, &e[1..]),
                    Some(b'+') => (1, &e[1..]),
                    _ => (1, e),
                };
                if digits.is_empty() || !all_digits(digits) {
                    return Err(unreadable());
                }
                // Saturate: an absurd exponent overflows below unless the mantissa is 0.
                let mut v: i128 = 0;
                for b in digits.bytes() {
                    v = v.saturating_mul(10).saturating_add(i128::from(b - b'0'));
                }
                sign * v.min(1 << 100)
            }
        };
        // All the digits, without leading zeros; trailing zeros move into the exponent.
        let digits: String = int_part.chars().chain(frac_part.chars()).collect();
        exp10 -= frac_part.len() as i128;
        let digits = digits.trim_start_matches('0');
        let trimmed = digits.trim_end_matches('0');
        exp10 += (digits.len() - trimmed.len()) as i128;
        if trimmed.is_empty() {
            return Ok(Self::ZERO);
        }
        let mut m: i128 = 0;
        for b in trimmed.bytes() {
            m = m
                .checked_mul(10)
                .and_then(|m| m.checked_add(i128::from(b - b'0')))
                .ok_or(OVERFLOW)?;
        }
        if negative {
            m = -m;
        }
        let ten_pow = |e: i128| -> Result<i128, SymbolicError> {
            let e = u32::try_from(e).map_err(|_| OVERFLOW)?;
            10i128.checked_pow(e).ok_or(OVERFLOW)
        };
        if exp10 >= 0 {
            let num = m.checked_mul(ten_pow(exp10)?).ok_or(OVERFLOW)?;
            Self::integer(num)
        } else {
            Self::new(m, ten_pow(-exp10)?)
        }
    }

    /// The exact decimal text (`"0.4318"`, `"-2.5"`, `"3"`) when the denominator is a
    /// product of powers of 2 and 5, else `None`.
    #[must_use]
    pub fn to_decimal(self) -> Option<String> {
        let mut d = self.den;
        let (mut twos, mut fives) = (0u32, 0u32);
        while d % 2 == 0 {
            d /= 2;
            twos += 1;
        }
        while d % 5 == 0 {
            d /= 5;
            fives += 1;
        }
        if d != 1 {
            return None;
        }
        let k = twos.max(fives);
        let scale = 10i128.checked_pow(k)?;
        let scaled = self.num.checked_mul(scale / self.den)?;
        let digits = scaled.unsigned_abs().to_string();
        let sign = if scaled < 0 { "-" } else { "" };
        let k = k as usize;
        if k == 0 {
            return Some(format!("{sign}{digits}"));
        }
        let padded = format!("{digits:0>width$}", width = k + 1);
        let (int, frac) = padded.split_at(padded.len() - k);
        Some(format!("{sign}{int}.{frac}"))
    }
}

impl std::ops::Neg for Rational {
    type Output = Self;

    /// Negation never overflows: the numerator is never `i128::MIN`.
    fn neg(self) -> Self {
        Self {
            num: -self.num,
            den: self.den,
        }
    }
}

impl PartialOrd for Rational {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

/// Numeric order, exact for every pair (never overflows: when the cross products do not
/// fit, the continued-fraction expansions are compared).
impl Ord for Rational {
    fn cmp(&self, other: &Self) -> Ordering {
        if self == other {
            return Ordering::Equal;
        }
        if let (Some(l), Some(r)) = (
            self.num.checked_mul(other.den),
            other.num.checked_mul(self.den),
        ) {
            return l.cmp(&r);
        }
        // a/b vs c/d with b, d > 0: compare integer parts, then the reciprocals of the
        // fractional parts in reverse.
        let (mut a, mut b, mut c, mut d) = (self.num, self.den, other.num, other.den);
        let mut flipped = false;
        loop {
            let (qa, qc) = (a.div_euclid(b), c.div_euclid(d));
            if qa != qc {
                let o = qa.cmp(&qc);
                return if flipped { o.reverse() } else { o };
            }
            let (ra, rc) = (a.rem_euclid(b), c.rem_euclid(d));
            match (ra == 0, rc == 0) {
                (true, true) => return Ordering::Equal,
                (true, false) => {
                    return if flipped {
                        Ordering::Greater
                    } else {
                        Ordering::Less
                    }
                }
                (false, true) => {
                    return if flipped {
                        Ordering::Less
                    } else {
                        Ordering::Greater
                    }
                }
                (false, false) => {
                    // ra/b vs rc/d  ⇔  d/rc vs b/ra
                    (a, b, c, d) = (b, ra, d, rc);
                    flipped = !flipped;
                }
            }
        }
    }
}

/// `3`, `-7/20`.
impl fmt::Display for Rational {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.den == 1 {
            write!(f, "{}", self.num)
        } else {
            write!(f, "{}/{}", self.num, self.den)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn r(n: i128, d: i128) -> Rational {
        Rational::new(n, d).unwrap()
    }

    #[test]
    fn normalised() {
        assert_eq!(r(6, -4), r(-3, 2));
        assert_eq!((r(6, -4).numerator(), r(6, -4).denominator()), (-3, 2));
        assert_eq!(r(0, -5), Rational::ZERO);
        assert!(Rational::new(1, 0).is_err());
        assert!(Rational::new(i128::MIN, 1).is_err());
        assert_eq!(r(i128::MIN, 2).numerator(), i128::MIN / 2);
    }

    #[test]
    fn decimals_are_exact() {
        for (text, n, d) in [
            ("0.35", 7, 20),
            ("1e-3", 1, 1000),
            ("2.5E2", 250, 1),
            ("0.4318", 2159, 5000),
            ("0.15005", 3001, 20000),
            (".5", 1, 2),
            ("5.", 5, 1),
            ("007", 7, 1),
            ("0.500000000000000000000000000000000000000000000000", 1, 2),
            ("1000000000000000000000000000000000000000000e-39", 1000, 1),
            ("0e99999999999999999999", 0, 1),
            ("-1.25", -5, 4),
        ] {
            assert_eq!(Rational::from_decimal(text).unwrap(), r(n, d), "{text}");
        }
        for bad in ["", ".", "e5", "1e", "1.2.3", "1x", "--1", "1e+"] {
            assert!(
                matches!(
                    Rational::from_decimal(bad),
                    Err(SymbolicError::Outside { .. })
                ),
                "{bad}"
            );
        }
        for big in [
            "1e39",
            "1e-39",
            "123456789012345678901234567890123456789012",
            "1e999999999999999999999999",
        ] {
            assert_eq!(
                Rational::from_decimal(big),
                Err(SymbolicError::OVERFLOW),
                "{big}"
            );
        }
    }

    #[test]
    fn decimal_text() {
        for (n, d, text) in [
            (2159, 5000, Some("0.4318")),
            (-5, 4, Some("-1.25")),
            (3, 1, Some("3")),
            (1, 20, Some("0.05")),
            (1, 3, None),
        ] {
            assert_eq!(r(n, d).to_decimal().as_deref(), text);
        }
    }

    #[test]
    fn arithmetic_is_checked() {
        let big = Rational::integer(i128::MAX).unwrap();
        assert_eq!(big.checked_add(Rational::ONE), Err(SymbolicError::OVERFLOW));
        assert_eq!(big.checked_mul(r(2, 1)), Err(SymbolicError::OVERFLOW));
        assert_eq!(
            r(1, i128::MAX).checked_mul(r(1, 2)),
            Err(SymbolicError::OVERFLOW)
        );
        assert_eq!(r(2, 1).checked_pow(200), Err(SymbolicError::OVERFLOW));
        assert_eq!(big.checked_add(-big).unwrap(), Rational::ZERO);
        assert_eq!(r(1, 6).checked_add(r(1, 3)).unwrap(), r(1, 2));
        assert_eq!(r(3, 4).checked_mul(r(2, 9)).unwrap(), r(1, 6));
        assert_eq!(r(-2, 3).checked_pow(-3).unwrap(), r(-27, 8));
        assert!(Rational::ZERO.checked_pow(-1).is_err());
        assert_eq!(r(7, 2).floor(), 3);
        assert_eq!(r(-7, 2).floor(), -4);
    }

    #[test]
    fn order_is_numeric_even_for_huge_numbers() {
        assert!(r(1, 3) < r(1, 2));
        assert!(r(-1, 2) < r(-1, 3));
        let a = r(i128::MAX, i128::MAX - 1);
        let b = r(i128::MAX - 1, i128::MAX - 2);
        // a = 1 + 1/(M−1) < b = 1 + 1/(M−2)
        assert!(a < b);
        assert!(b > a);
        assert_eq!(a.cmp(&a), Ordering::Equal);
    }
}
