//! From a parsed [`Expr`] to its canonical [`Form`], or the reason it is outside the
//! exact class.
//!
//! The exact class: sums, differences and products of rational numbers, `sqrt` of
//! rational numbers in Q(√2, √3), symbols and `sin`/`cos` of affine arguments; integer
//! powers ≥ 0 (half-integer powers of rational constants); division by a nonzero
//! constant. An affine argument is a rational linear combination of symbols plus a
//! multiple of π/12 plus a rational constant (`q1 + pi/2`, `2*q1 - q2`, `pi/6`,
//! `q1 + 0.5`). Everything else is [`SymbolicError::Outside`], with the column of the
//! offending part.

use super::error::{OutsideReason, SymbolicError};
use super::form::{Form, Trig, MAX_TERMS};
use super::rational::Rational;
use super::symbol::{Symbol, PI_NAME};
use crate::expr::{BinaryOp, Expr, Function};

/// The largest exponent `x^n` is expanded for; above it the result is
/// [`SymbolicError::TooLarge`].
pub const MAX_EXPONENT: u32 = 1000;

/// Trees deeper than this are refused (the parser never makes one this deep).
const MAX_DEPTH: usize = 2000;

impl Form {
    /// The canonical form of `expr`.
    ///
    /// The exact class: sums, differences and products of rational numbers, symbols and
    /// `sin`/`cos` of affine arguments; integer powers ≥ 0 (and any integer power of a
    /// nonzero constant); division by a nonzero constant. An affine argument is a
    /// rational linear combination of symbols plus a multiple of π/12 plus a rational
    /// constant (`q1 + pi/2`, `2*q1 - q2`, `q1 + pi/6`, `q1 + 0.5`): a multiple of π/12
    /// has its exact value in Q(√2, √3) (`cos(pi/6)` is `sqrt(3)/2`, as is `3^(1/2)/2`),
    /// a rational constant stays inside the cosine. Decimal literals are read exactly
    /// from their text (`0.35` is 7/20).
    ///
    /// # Errors
    /// [`SymbolicError::Outside`] when `expr` is outside the exact class (with the reason
    /// and the column), [`SymbolicError::Overflow`] or
    /// [`SymbolicError::TooLarge`] when the exact result does not fit.
    ///
    /// # Examples
    /// ```
    /// use chainlab::expr::parse;
    /// use chainlab::symbolic::{Form, OutsideReason, SymbolicError};
    /// let f = Form::from_expr(&parse("cos(q1 + pi/2)")?)?;
    /// assert_eq!(f, Form::from_expr(&parse("-sin(q1)")?)?);
    /// let err = Form::from_expr(&parse("l2*sqrt(q1)")?).unwrap_err();
    /// assert_eq!(err, SymbolicError::Outside { reason: OutsideReason::Function(chainlab::expr::Function::Sqrt), column: 4 });
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn from_expr(expr: &Expr) -> Result<Self, SymbolicError> {
        let form = convert(expr, 0)?;
        let pi = Symbol::pi();
        if form.symbols().contains(&pi) {
            return Err(SymbolicError::Outside {
                reason: OutsideReason::PiOutsideTrig,
                column: pi_outside_trig(expr).unwrap_or_else(|| expr.column()),
            });
        }
        Ok(form)
    }
}

impl TryFrom<&Expr> for Form {
    type Error = SymbolicError;

    fn try_from(expr: &Expr) -> Result<Self, SymbolicError> {
        Self::from_expr(expr)
    }
}

/// `(cos(arg), sin(arg))` as canonical forms: the entries of a rotation matrix.
///
/// # Errors
/// As for [`Form::from_expr`] of `cos(arg)`.
pub fn cos_sin(arg: &Expr) -> Result<(Form, Form), SymbolicError> {
    let affine = affine_argument(arg, 0)?;
    let column = arg.column();
    let at = |reason| SymbolicError::Outside { reason, column };
    Ok((
        trig_of_affine(Trig::Cos, &affine).map_err(at)?,
        trig_of_affine(Trig::Sin, &affine).map_err(at)?,
    ))
}

fn outside(reason: OutsideReason, column: usize) -> SymbolicError {
    SymbolicError::Outside { reason, column }
}

fn is_pi_name(name: &str) -> bool {
    name == "pi" || name == PI_NAME
}

/// The column of the first `pi` that is not inside a sine or cosine.
fn pi_outside_trig(expr: &Expr) -> Option<usize> {
    match expr {
        Expr::Pi { column } => Some(*column),
        Expr::Symbol { name, column } if is_pi_name(name) => Some(*column),
        Expr::Number { .. } | Expr::Symbol { .. } => None,
        Expr::Neg { arg, .. } => pi_outside_trig(arg),
        Expr::Call {
            function: Function::Sin | Function::Cos,
            ..
        } => None,
        Expr::Call { arg, .. } => pi_outside_trig(arg),
        Expr::Binary(_, a, b) => pi_outside_trig(a).or_else(|| pi_outside_trig(b)),
    }
}

/// The form of `expr`, with π kept as a symbol (π is transcendental, so treating it as
/// an indeterminate is exact); [`Form::from_expr`] then refuses a π that is left over.
fn convert(expr: &Expr, depth: usize) -> Result<Form, SymbolicError> {
    if depth > MAX_DEPTH {
        return Err(SymbolicError::TooLarge {
            column: Some(expr.column()),
        });
    }
    let d = depth + 1;
    match expr {
        Expr::Number { text, column, .. } => match Rational::from_decimal(text) {
            Ok(r) => Ok(Form::constant(r)),
            Err(SymbolicError::Outside { reason, .. }) => Err(outside(reason, *column)),
            Err(e) => Err(e.at(*column)),
        },
        Expr::Pi { .. } => Ok(Form::symbol(Symbol::pi())),
        Expr::Symbol { name, .. } => Ok(Form::symbol(if is_pi_name(name) {
            Symbol::pi()
        } else {
            Symbol::new(name)
        })),
        Expr::Neg { arg, .. } => Ok(convert(arg, d)?.negated()),
        Expr::Binary(op, a, b) => {
            let column = expr.column();
            match op {
                BinaryOp::Add => convert(a, d)?.checked_add(&convert(b, d)?),
                BinaryOp::Sub => convert(a, d)?.checked_sub(&convert(b, d)?),
                BinaryOp::Mul => convert(a, d)?.checked_mul(&convert(b, d)?),
                BinaryOp::Div => {
                    let divisor = convert(b, d)?;
                    match divisor.as_constant() {
                        Some(c) if c.is_zero() => {
                            Err(outside(OutsideReason::DivisionByZero, b.column()))
                        }
                        Some(c) => convert(a, d)?.divided_by(c),
                        // 1/sqrt(2), x/(sqrt(3)/2): an exact constant of Q(√2, √3).
                        None => match divisor.constant_inverse() {
                            Some(inverse) => convert(a, d)?.checked_mul(&inverse?),
                            None => Err(outside(OutsideReason::DivisionByNonConstant, b.column())),
                        },
                    }
                }
                BinaryOp::Pow => power(a, b, d),
            }
            .map_err(|e| e.at(column))
        }
        Expr::Call {
            function,
            arg,
            column,
        } => {
            let trig = match function {
                Function::Cos => Trig::Cos,
                Function::Sin => Trig::Sin,
                Function::Sqrt => {
                    // sqrt(3), sqrt(0.75), sqrt(1/2): exact where the value is in Q(√2, √3).
                    let radicand = convert(arg, d)?;
                    return radicand
                        .as_constant()
                        .and_then(|r| square_root(r).transpose())
                        .unwrap_or_else(|| {
                            Err(outside(OutsideReason::Function(*function), *column))
                        });
                }
                Function::Tan => return Err(outside(OutsideReason::Function(*function), *column)),
            };
            let affine = affine_argument(arg, d)?;
            trig_of_affine(trig, &affine).map_err(|reason| outside(reason, arg.column()))
        }
    }
}

fn power(base: &Expr, exponent: &Expr, depth: usize) -> Result<Form, SymbolicError> {
    let e = convert(exponent, depth)?;
    let Some(n) = e.as_constant() else {
        return Err(outside(OutsideReason::NonIntegerPower, exponent.column()));
    };
    let mut b = convert(base, depth)?;
    let n = if n.is_integer() {
        n.numerator()
    } else {
        // 3^(1/2), 2^(3/2), 0.75^0.5: a half-integer power of a rational constant.
        let twice = n.checked_mul(Rational::from_i64(2))?;
        let root = b.as_constant().filter(|_| twice.is_integer());
        match root.map(square_root) {
            Some(Ok(Some(r))) => {
                b = r;
                twice.numerator()
            }
            Some(Err(e)) => return Err(e),
            _ => return Err(outside(OutsideReason::NonIntegerPower, exponent.column())),
        }
    };
    if n < 0 {
        return match b.as_constant() {
            Some(c) if c.is_zero() => Err(outside(OutsideReason::DivisionByZero, base.column())),
            Some(c) => {
                let n = i64::try_from(n).map_err(|_| SymbolicError::OVERFLOW)?;
                Ok(Form::constant(c.checked_pow(n)?))
            }
            None => match b.constant_inverse() {
                Some(inverse) => {
                    let n = u32::try_from(n.unsigned_abs())
                        .ok()
                        .filter(|&n| n <= MAX_EXPONENT)
                        .ok_or(SymbolicError::TooLarge {
                            column: Some(exponent.column()),
                        })?;
                    inverse?.checked_pow(n)
                }
                None => Err(outside(OutsideReason::NegativePower, exponent.column())),
            },
        };
    }
    if let Some(c) = b.as_constant() {
        if c.is_zero() || c.is_one() || c == Rational::MINUS_ONE {
            // 0^n, 1^n, (−1)^n for any n ≥ 0, however large.
            let odd = n % 2 == 1;
            return Ok(Form::constant(match (c.is_zero(), n == 0, odd) {
                (_, true, _) => Rational::ONE,
                (true, false, _) => Rational::ZERO,
                (false, false, true) => c,
                (false, false, false) => Rational::ONE,
            }));
        }
    }
    let n =
        u32::try_from(n)
            .ok()
            .filter(|&n| n <= MAX_EXPONENT)
            .ok_or(SymbolicError::TooLarge {
                column: Some(exponent.column()),
            })?;
    b.checked_pow(n)
}

/// √r for a rational r ≥ 0 when it lies in Q(√2, √3): `sqrt(3)`, `sqrt(1/2)` is
/// `sqrt(2)/2`, `sqrt(12)` is `2*sqrt(3)`; `None` otherwise (`sqrt(5)`, `sqrt(-1)`).
fn square_root(r: Rational) -> Result<Option<Form>, SymbolicError> {
    if r.is_negative() {
        return Ok(None);
    }
    if r.is_zero() {
        return Ok(Some(Form::zero()));
    }
    // √(p/q) = √(p·q)/q; p·q = 2^a·3^b·k² leaves √2, √3 or √6 and k.
    let Some(mut m) = r.numerator().checked_mul(r.denominator()) else {
        return Err(SymbolicError::OVERFLOW);
    };
    let mut outside_root: i128 = 1;
    let mut surd = 1u32;
    for p in [2i128, 3] {
        let mut e = 0u32;
        while m % p == 0 {
            m /= p;
            e += 1;
        }
        outside_root = p
            .checked_pow(e / 2)
            .and_then(|x| outside_root.checked_mul(x))
            .ok_or(SymbolicError::OVERFLOW)?;
        if e % 2 == 1 {
            surd *= u32::try_from(p).unwrap_or(1);
        }
    }
    let Some(k) = exact_isqrt(m) else {
        return Ok(None);
    };
    let outside_root = outside_root.checked_mul(k).ok_or(SymbolicError::OVERFLOW)?;
    let c = Rational::new(outside_root, r.denominator())?;
    let root = match surd {
        1 => Form::one(),
        n => Form::surd(n).ok_or(SymbolicError::OVERFLOW)?,
    };
    root.scaled(c).map(Some)
}

/// The integer square root of `m` when `m` is a perfect square.
fn exact_isqrt(m: i128) -> Option<i128> {
    if m < 0 {
        return None;
    }
    let m = m.unsigned_abs();
    // Newton's iteration from above, exact in integers.
    let mut x = m;
    let mut y = x.div_ceil(2).max(1);
    if m < 2 {
        return i128::try_from(m).ok();
    }
    while y < x {
        x = y;
        y = (x + m / x) / 2;
    }
    (x * x == m).then(|| i128::try_from(x).ok()).flatten()
}

/// An argument of sin/cos: Σ k_i·θ_i + π·pi + constant.
#[derive(Debug)]
struct Affine {
    linear: Vec<(Symbol, Rational)>,
    pi: Rational,
    constant: Rational,
}

fn affine_argument(arg: &Expr, depth: usize) -> Result<Affine, SymbolicError> {
    let form = convert(arg, depth)?;
    affine_of(&form).map_err(|reason| outside(reason, arg.column()))
}

fn affine_of(form: &Form) -> Result<Affine, OutsideReason> {
    let pi = Symbol::pi();
    let mut a = Affine {
        linear: Vec::new(),
        pi: Rational::ZERO,
        constant: Rational::ZERO,
    };
    if form.len() > MAX_TERMS {
        return Err(OutsideReason::NonAffineArgument);
    }
    for term in form.terms() {
        if !term.frequency.is_zero() {
            return Err(OutsideReason::NonAffineArgument);
        }
        match term.monomial.factors() {
            [] => a.constant = term.coefficient,
            [(s, 1)] if *s == pi => a.pi = term.coefficient,
            // cos(sqrt(2)): an algebraic angle, neither a multiple of π nor rational.
            [(s, 1)] if s.is_constant() => return Err(OutsideReason::IrrationalOffset),
            [(s, 1)] => a.linear.push((*s, term.coefficient)),
            _ => return Err(OutsideReason::NonAffineArgument),
        }
    }
    Ok(a)
}

/// A constant angle of a chain read as a multiple of π/2 because it is within
/// [`SNAP_TOLERANCE`] of one (URDF's `1.570796325` is π/2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SnappedAngle {
    /// The constant part of the angle as written, in radians.
    pub written: f64,
    /// The multiple of π/2 it is read as.
    pub quarter_turns: i64,
}

impl SnappedAngle {
    /// The angle it is read as, in the input syntax: `pi/2`, `-pi`, `0`, `3*pi/2`.
    #[must_use]
    pub fn read_as(&self) -> String {
        let k = self.quarter_turns;
        match (k, k % 2 == 0) {
            (0, _) => "0".into(),
            (_, true) if k / 2 == 1 => "pi".into(),
            (_, true) if k / 2 == -1 => "-pi".into(),
            (_, true) => format!("{}*pi", k / 2),
            (1, false) => "pi/2".into(),
            (-1, false) => "-pi/2".into(),
            (_, false) => format!("{k}*pi/2"),
        }
    }
}

/// How close to a multiple of π/2 a chain's constant angle is read as that multiple.
/// URDF files write π/2 as `1.570796325`, 1.8e-9 below it (a digit off at 9 decimals), so
/// the tolerance is 1e-8: every angle written to 8 or more correct decimals is caught,
/// and no angle a designer means (a thousandth of a degree is 1.7e-5) is.
pub const SNAP_TOLERANCE: f64 = 1e-8;

/// `(cos(arg), sin(arg))` for an angle of a chain, with a constant part within
/// [`SNAP_TOLERANCE`] of a multiple of π/2 read as that multiple (and said so).
///
/// # Errors
/// As for [`cos_sin`].
pub fn chain_cos_sin(arg: &Expr) -> Result<(Form, Form, Option<SnappedAngle>), SymbolicError> {
    let mut affine = affine_argument(arg, 0)?;
    let mut snapped = None;
    if !affine.constant.is_zero() {
        let written = affine.constant.to_f64() + affine.pi.to_f64() * std::f64::consts::PI;
        let quarter = written / std::f64::consts::FRAC_PI_2;
        let k = quarter.round();
        let gap = (written - k * std::f64::consts::FRAC_PI_2).abs();
        if gap < SNAP_TOLERANCE && k.abs() < 1e9 {
            // |k| < 1e9 was just checked, so the conversion is exact.
            #[allow(clippy::cast_possible_truncation)]
            let k = k as i64;
            affine.constant = Rational::ZERO;
            affine.pi = Rational::new(i128::from(k), 2)?;
            snapped = Some(SnappedAngle {
                written,
                quarter_turns: k,
            });
        }
    }
    let column = arg.column();
    let at = |reason| SymbolicError::Outside { reason, column };
    Ok((
        trig_of_affine(Trig::Cos, &affine).map_err(at)?,
        trig_of_affine(Trig::Sin, &affine).map_err(at)?,
        snapped,
    ))
}

/// cos or sin of an affine argument, reduced exactly: a multiple of π/12 to its value in
/// Q(√2, √3) by the angle-addition formulas, a rational constant as a multiple of the
/// radian inside the frequency (`cos(q1 + 0.5)`).
fn trig_of_affine(trig: Trig, a: &Affine) -> Result<Form, OutsideReason> {
    let mut linear = a.linear.clone();
    if !a.constant.is_zero() {
        linear.push((Symbol::radian(), a.constant));
    }
    let twelve =
        a.pi.checked_mul(Rational::from_i64(12))
            .map_err(|_| OutsideReason::IrrationalOffset)?;
    if !twelve.is_integer() {
        // cos(pi/5) and the like: algebraic, but outside Q(√2, √3).
        return Err(OutsideReason::IrrationalOffset);
    }
    let m = twelve.numerator().rem_euclid(24);
    let overflow = |_| OutsideReason::IrrationalOffset;
    let (cos_c, sin_c) = (
        constant_trig(Trig::Cos, m).map_err(overflow)?,
        constant_trig(Trig::Sin, m).map_err(overflow)?,
    );
    if linear.is_empty() {
        return Ok(match trig {
            Trig::Cos => cos_c,
            Trig::Sin => sin_c,
        });
    }
    let (cos_l, sin_l) = (
        Form::trig(Trig::Cos, linear.clone()).map_err(overflow)?,
        Form::trig(Trig::Sin, linear).map_err(overflow)?,
    );
    // cos(L + c) = cos c·cos L − sin c·sin L; sin(L + c) = cos c·sin L + sin c·cos L.
    let (first, second) = match trig {
        Trig::Cos => (
            cos_c.checked_mul(&cos_l),
            sin_c.checked_mul(&sin_l).map(|f| f.negated()),
        ),
        Trig::Sin => (cos_c.checked_mul(&sin_l), sin_c.checked_mul(&cos_l)),
    };
    first
        .and_then(|f| second.and_then(|g| f.checked_add(&g)))
        .map_err(overflow)
}

/// cos(mπ/12) or sin(mπ/12), in Q(√2, √3): 1, (√6 + √2)/4, √3/2, √2/2, 1/2,
/// (√6 − √2)/4, 0 for m = 0..6 and their reflections.
fn constant_trig(trig: Trig, m: i128) -> Result<Form, SymbolicError> {
    // cos(kπ/12)·4 for k = 0..6 on the basis 1, √2, √3, √6.
    const QUADRANT: [[i64; 4]; 7] = [
        [4, 0, 0, 0],
        [0, 1, 0, 1],
        [0, 0, 2, 0],
        [0, 2, 0, 0],
        [2, 0, 0, 0],
        [0, -1, 0, 1],
        [0, 0, 0, 0],
    ];
    // sin(mπ/12) = cos((6 − m)π/12)
    let k = match trig {
        Trig::Cos => m,
        Trig::Sin => 6 - m,
    }
    .rem_euclid(24);
    // cos is even and cos(π − x) = −cos x: fold k into 0..6 with a sign.
    let k = if k > 12 { 24 - k } else { k };
    let (k, negative) = if k > 6 { (12 - k, true) } else { (k, false) };
    let row = QUADRANT[usize::try_from(k).unwrap_or(0)];
    let mut out = Form::zero();
    for (c, surd) in row.iter().zip([1u32, 2, 3, 6]) {
        if *c == 0 {
            continue;
        }
        let c = Rational::new(i128::from(*c), 4)?;
        let base = match surd {
            1 => Form::one(),
            n => Form::surd(n).ok_or(SymbolicError::OVERFLOW)?,
        };
        out = out.checked_add(&base.scaled(c)?)?;
    }
    Ok(if negative { out.negated() } else { out })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::parse;

    fn form(text: &str) -> Result<Form, SymbolicError> {
        Form::from_expr(&parse(text).unwrap())
    }

    fn same(a: &str, b: &str) {
        assert_eq!(form(a).unwrap(), form(b).unwrap(), "{a} vs {b}");
    }

    fn reason(text: &str) -> (OutsideReason, usize) {
        match form(text) {
            Err(SymbolicError::Outside { reason, column }) => (reason, column),
            other => panic!("{text}: {other:?}"),
        }
    }

    #[test]
    fn quarter_turns_reduce_exactly() {
        same("cos(q + pi/2)", "-sin(q)");
        same("sin(q + pi/2)", "cos(q)");
        same("cos(q - pi/2)", "sin(q)");
        same("sin(q + pi)", "-sin(q)");
        same("cos(q + 3*pi/2)", "sin(q)");
        same("cos(q + 2*pi)", "cos(q)");
        same("sin(-q - 5*pi/2)", "-cos(q)");
        same("cos(-pi/2)", "0");
        same("sin(-pi/2)", "-1");
        same("cos(pi/3)", "1/2");
        same("sin(7*pi/6)", "-0.5");
        same("cos(0)", "1");
        same("sin(0*q)", "0");
    }

    #[test]
    fn twelfths_of_a_turn_are_exact_in_the_number_field() {
        same("cos(pi/6)", "sqrt(3)/2");
        same("sin(pi/6)", "1/2");
        same("cos(pi/4)", "sqrt(2)/2");
        same("sin(pi/4)", "1/sqrt(2)");
        same("cos(pi/12)", "(sqrt(6) + sqrt(2))/4");
        same("sin(pi/12)", "(sqrt(6) - sqrt(2))/4");
        same("cos(5*pi/12)", "sin(pi/12)");
        same("cos(-7*pi/12)", "-sin(pi/12)");
        same("sin(23*pi/12)", "-sin(pi/12)");
        same("cos(pi/6)", "3^(1/2)/2");
        same("cos(pi/6)", "sqrt(0.75)");
        same("cos(pi/6)", "3^0.5/2");
        same("sqrt(12)", "2*sqrt(3)");
        same("sqrt(2)*sqrt(3)", "sqrt(6)");
        same("sqrt(6)*sqrt(3)", "3*sqrt(2)");
        same("sqrt(2)^2", "2");
        same("2^(3/2)", "2*sqrt(2)");
        same("2^(-1/2)", "sqrt(2)/2");
        same("1/(1 + sqrt(3))", "(sqrt(3) - 1)/2");
        same("1/(sqrt(2) + sqrt(3))", "sqrt(3) - sqrt(2)");
        same("(sqrt(3)/2)^-2", "4/3");
        same("cos(pi/4)^2 + sin(pi/4)^2", "1");
        same("cos(q + pi/6)", "sqrt(3)*cos(q)/2 - sin(q)/2");
        same("sin(q - pi/4)", "sqrt(2)*(sin(q) - cos(q))/2");
        same("cos(q + pi/6)*cos(q - pi/6) ", "cos(q)^2 - 1/4");
        assert_ne!(form("0.866").unwrap(), form("sqrt(3)/2").unwrap());
    }

    #[test]
    fn other_constant_angles_stay_inside_the_cosine() {
        same("cos(q + 0.5)*cos(q - 0.5)", "(cos(2*q) + cos(1))/2");
        same("sin(0.25)^2 + cos(0.25)^2", "1");
        same("2*sin(0.5)*cos(0.5)", "sin(1)");
        same("cos(-1.5)", "cos(1.5)");
        same("sin(-1.5)", "-sin(1.5)");
        same("cos(q + 1/3 + pi/2)", "-sin(q + 1/3)");
        assert_ne!(form("cos(1.570796325)").unwrap(), form("0").unwrap());
        let f = form("l*cos(q + 1.528096327)").unwrap();
        assert_eq!(f.to_string(), "l*cos(q + 1.528096327)");
        assert_eq!(form(&f.to_string()).unwrap(), f);
        assert_eq!(
            f.symbols().len(),
            2,
            "the radian is a number, not a variable"
        );
        let v = f
            .evaluate(|s| match s.name() {
                "l" => Some(2.0),
                "q" => Some(0.25),
                _ => None,
            })
            .unwrap();
        assert!((v - 2.0 * (0.25f64 + 1.528096327).cos()).abs() < 1e-14);
        let g = form("cos(1/3)").unwrap();
        assert_eq!(g.to_string(), "cos(1/3)");
        let r = form("sqrt(3)*l/2 + sqrt(6)*cos(q)").unwrap();
        assert_eq!(form(&r.to_string()).unwrap(), r, "{r}");
    }

    #[test]
    fn chain_angles_near_a_quarter_turn_are_read_as_it() {
        let (c, s, snap) = chain_cos_sin(&parse("1.570796325").unwrap()).unwrap();
        assert_eq!((c, s), (Form::zero(), Form::one()));
        let snap = snap.unwrap();
        assert_eq!(snap.quarter_turns, 1);
        assert_eq!(snap.read_as(), "pi/2");
        let (c, _, snap) = chain_cos_sin(&parse("q - 3.14159265358979").unwrap()).unwrap();
        assert_eq!(c, form("-cos(q)").unwrap());
        assert_eq!(snap.unwrap().read_as(), "-pi");
        let (_, _, snap) = chain_cos_sin(&parse("1.528096327").unwrap()).unwrap();
        assert!(snap.is_none());
        let (_, _, snap) = chain_cos_sin(&parse("pi/2").unwrap()).unwrap();
        assert!(snap.is_none(), "an exact quarter turn is not a rounded one");
    }

    #[test]
    fn literals_are_exact() {
        same("0.1 + 0.2", "0.3");
        same("0.35*t", "7*t/20");
        same("1e-3", "0.001");
        same("2.5E2", "250");
        same("2^-2", "0.25");
        same("(q/2)^2*4", "q^2");
        same("0^0", "1");
        same("(-1)^100001", "-1");
    }

    #[test]
    fn outside_the_class() {
        use Function as F;
        use OutsideReason as R;
        // Each reason, with the texts that have it and the column it is found at.
        let cases: [(R, &[(&str, usize)]); 9] = [
            (R::Function(F::Tan), &[("l*tan(q)", 3)]),
            (
                R::Function(F::Sqrt),
                &[("sqrt(5)", 1), ("sqrt(-3)", 1), ("q/sqrt(q)", 3)],
            ),
            (R::DivisionByNonConstant, &[("q/l", 3), ("l/pi", 3)]),
            (R::DivisionByZero, &[("q/(l - l)", 4)]),
            (
                R::NonIntegerPower,
                &[("q^0.5", 3), ("q^l", 3), ("5^(1/2)", 4), ("2^(1/3)", 4)],
            ),
            (R::NegativePower, &[("q^-1", 3)]),
            (
                R::NonAffineArgument,
                &[
                    ("cos(q*l)", 5),
                    ("cos(q^2)", 5),
                    ("cos(cos(q))", 5),
                    ("cos(pi*q)", 5),
                ],
            ),
            (
                R::IrrationalOffset,
                &[("cos(q + pi/5)", 5), ("sin(pi/7)", 5), ("cos(sqrt(2))", 5)],
            ),
            (R::PiOutsideTrig, &[("2*pi*l", 3), ("q*pi/180", 3)]),
        ];
        for (expected, texts) in cases {
            for &(text, column) in texts {
                assert_eq!(reason(text), (expected.clone(), column), "{text}");
            }
        }
        // π that cancels is no π at all (π is transcendental: exact).
        same("(pi - pi)*q", "0");
    }

    #[test]
    fn huge_is_an_error_not_a_panic() {
        assert!(matches!(
            form("q^100000"),
            Err(SymbolicError::TooLarge { .. })
        ));
        assert!(matches!(
            form("(1 + q)^1000"),
            Err(SymbolicError::Overflow { .. })
        ));
        assert!(matches!(
            form("0.0000000001^5"),
            Err(SymbolicError::Overflow { column: Some(_) })
        ));
        assert_eq!(form("1^99999999999999999999").unwrap(), Form::one());
    }
}
