//! From a parsed [`Expr`] to its canonical [`Form`], or the reason it is outside the
//! exact class.
//!
//! The exact class: sums, differences and products of rational numbers, symbols and
//! `sin`/`cos` of affine arguments; integer powers ≥ 0; division by a nonzero rational
//! constant. An affine argument is a rational linear combination of symbols plus a
//! multiple of π/2 (`q1 + pi/2`, `2*q1 - q2`, `-pi/2`); a constant argument may also be a
//! multiple of π/6 or π/3 where the value is rational (`cos(pi/3)` is 1/2). Everything
//! else is [`SymbolicError::Outside`], with the column of the offending part.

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
    /// nonzero constant); division by a nonzero rational constant. An affine argument is
    /// a rational linear combination of symbols plus a multiple of π/2 (`q1 + pi/2`,
    /// `2*q1 - q2`); a constant argument may be any multiple of π/6 where the value is
    /// rational (`cos(pi/3)` is 1/2). Decimal literals are read exactly from their text
    /// (`0.35` is 7/20).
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
                        None => Err(outside(OutsideReason::DivisionByNonConstant, b.column())),
                        Some(c) if c.is_zero() => {
                            Err(outside(OutsideReason::DivisionByZero, b.column()))
                        }
                        Some(c) => convert(a, d)?.divided_by(c),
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
                Function::Tan | Function::Sqrt => {
                    return Err(outside(OutsideReason::Function(*function), *column))
                }
            };
            let affine = affine_argument(arg, d)?;
            trig_of_affine(trig, &affine).map_err(|reason| outside(reason, arg.column()))
        }
    }
}

fn power(base: &Expr, exponent: &Expr, depth: usize) -> Result<Form, SymbolicError> {
    let e = convert(exponent, depth)?;
    let Some(n) = e.as_constant().filter(|n| n.is_integer()) else {
        return Err(outside(OutsideReason::NonIntegerPower, exponent.column()));
    };
    let n = n.numerator();
    let b = convert(base, depth)?;
    if n < 0 {
        return match b.as_constant() {
            Some(c) if c.is_zero() => Err(outside(OutsideReason::DivisionByZero, base.column())),
            Some(c) => {
                let n = i64::try_from(n).map_err(|_| SymbolicError::OVERFLOW)?;
                Ok(Form::constant(c.checked_pow(n)?))
            }
            None => Err(outside(OutsideReason::NegativePower, exponent.column())),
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

/// An argument of sin/cos: Σ k_i·θ_i + π·pi + constant.
#[derive(Debug)]
struct Affine {
    linear: Vec<(Symbol, Rational)>,
    pi: Rational,
    constant: Rational,
}

fn affine_argument(arg: &Expr, depth: usize) -> Result<Affine, SymbolicError> {
    let form = convert(arg, depth)?;
    affine_of(&form).ok_or_else(|| outside(OutsideReason::NonAffineArgument, arg.column()))
}

fn affine_of(form: &Form) -> Option<Affine> {
    let pi = Symbol::pi();
    let mut a = Affine {
        linear: Vec::new(),
        pi: Rational::ZERO,
        constant: Rational::ZERO,
    };
    if form.len() > MAX_TERMS {
        return None;
    }
    for term in form.terms() {
        if !term.frequency.is_zero() {
            return None;
        }
        match term.monomial.factors() {
            [] => a.constant = term.coefficient,
            [(s, 1)] if *s == pi => a.pi = term.coefficient,
            [(s, 1)] => a.linear.push((*s, term.coefficient)),
            _ => return None,
        }
    }
    Some(a)
}

/// cos or sin of an affine argument, reduced exactly.
fn trig_of_affine(trig: Trig, a: &Affine) -> Result<Form, OutsideReason> {
    if !a.constant.is_zero() {
        // cos(x + c) with c a nonzero rational has no rational form (c + rπ is never an
        // angle with algebraic sine and cosine: Lindemann–Weierstrass).
        return Err(OutsideReason::IrrationalOffset);
    }
    if a.linear.is_empty() {
        return constant_trig(trig, a.pi).map(Form::constant);
    }
    let twice =
        a.pi.checked_mul(Rational::from_i64(2))
            .map_err(|_| OutsideReason::IrrationalOffset)?;
    if !twice.is_integer() {
        return Err(OutsideReason::IrrationalOffset);
    }
    // cos(L + nπ/2), sin(L + nπ/2) for n mod 4.
    let n = twice.numerator().rem_euclid(4);
    let (base, negative) = match (trig, n) {
        (Trig::Cos, 0) => (Trig::Cos, false),
        (Trig::Cos, 1) => (Trig::Sin, true),
        (Trig::Cos, 2) => (Trig::Cos, true),
        (Trig::Cos, _) => (Trig::Sin, false),
        (Trig::Sin, 0) => (Trig::Sin, false),
        (Trig::Sin, 1) => (Trig::Cos, false),
        (Trig::Sin, 2) => (Trig::Sin, true),
        (Trig::Sin, _) => (Trig::Cos, true),
    };
    // The linear part comes sorted and merged from a form, so this cannot overflow.
    let f = Form::trig(base, a.linear.clone()).map_err(|_| OutsideReason::IrrationalOffset)?;
    Ok(if negative { f.negated() } else { f })
}

/// cos(rπ) or sin(rπ) when it is rational (Niven: only at multiples of π/6, with values
/// 0, ±1/2, ±1).
fn constant_trig(trig: Trig, r: Rational) -> Result<Rational, OutsideReason> {
    let six = r
        .checked_mul(Rational::from_i64(6))
        .map_err(|_| OutsideReason::IrrationalOffset)?;
    if !six.is_integer() {
        return Err(OutsideReason::IrrationalOffset);
    }
    let m = six.numerator().rem_euclid(12);
    // cos(mπ/6) for m = 0..11; None where it is ±√3/2.
    const COS: [Option<(i64, i64)>; 12] = [
        Some((1, 1)),
        None,
        Some((1, 2)),
        Some((0, 1)),
        Some((-1, 2)),
        None,
        Some((-1, 1)),
        None,
        Some((-1, 2)),
        Some((0, 1)),
        Some((1, 2)),
        None,
    ];
    // sin(mπ/6) = cos((3 − m)π/6)
    let index = match trig {
        Trig::Cos => m,
        Trig::Sin => (3 - m).rem_euclid(12),
    };
    let i = usize::try_from(index).map_err(|_| OutsideReason::IrrationalOffset)?;
    match COS.get(i).copied().flatten() {
        Some((n, d)) => Ok(Rational::from_i64(n)
            .checked_div(Rational::from_i64(d))
            .unwrap_or(Rational::ZERO)),
        None => Err(OutsideReason::IrrationalOffset),
    }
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
        assert_eq!(
            reason("l*tan(q)"),
            (OutsideReason::Function(Function::Tan), 3)
        );
        assert_eq!(reason("q/l"), (OutsideReason::DivisionByNonConstant, 3));
        assert_eq!(reason("q/(l - l)"), (OutsideReason::DivisionByZero, 4));
        assert_eq!(reason("q^0.5"), (OutsideReason::NonIntegerPower, 3));
        assert_eq!(reason("q^l"), (OutsideReason::NonIntegerPower, 3));
        assert_eq!(reason("q^-1"), (OutsideReason::NegativePower, 3));
        assert_eq!(reason("cos(q*l)"), (OutsideReason::NonAffineArgument, 5));
        assert_eq!(reason("cos(q^2)"), (OutsideReason::NonAffineArgument, 5));
        assert_eq!(reason("cos(cos(q))"), (OutsideReason::NonAffineArgument, 5));
        assert_eq!(reason("cos(q + 0.3)"), (OutsideReason::IrrationalOffset, 5));
        assert_eq!(
            reason("cos(q + pi/4)"),
            (OutsideReason::IrrationalOffset, 5)
        );
        assert_eq!(reason("sin(pi/4)"), (OutsideReason::IrrationalOffset, 5));
        assert_eq!(reason("cos(1)"), (OutsideReason::IrrationalOffset, 5));
        assert_eq!(reason("cos(pi*q)"), (OutsideReason::NonAffineArgument, 5));
        assert_eq!(reason("2*pi*l"), (OutsideReason::PiOutsideTrig, 3));
        assert_eq!(reason("q*pi/180"), (OutsideReason::PiOutsideTrig, 3));
        assert_eq!(reason("l/pi"), (OutsideReason::DivisionByNonConstant, 3));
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
