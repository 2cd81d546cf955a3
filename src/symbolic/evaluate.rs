//! Numeric evaluation (f64) of expressions and forms, with a bound on the rounding error
//! for the tolerance of numeric checks.

use super::error::SymbolicError;
use super::form::{Form, Trig};
use super::symbol::Symbol;
use crate::expr::{BinaryOp, Expr, Function};

/// Trees deeper than this are refused (the parser never makes one this deep).
const MAX_DEPTH: usize = 2000;

/// A value with the scale of its rounding error: the computed value is within about
/// `f64::EPSILON · scale` of the exact one (a running bound, not a proof).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Scaled {
    pub value: f64,
    pub scale: f64,
}

/// The numeric value of `expr`, each symbol given by `value` (`pi` is π; `^` is
/// `f64::powf`, so a negative base with a fractional exponent gives NaN).
///
/// # Errors
/// [`SymbolicError::Unbound`] for a symbol without a value; [`SymbolicError::TooLarge`]
/// for a tree deeper than any the parser makes.
///
/// # Examples
/// ```
/// use chainlab::expr::parse;
/// use chainlab::symbolic::evaluate;
/// let e = parse("l2*cos(q1) + pi")?;
/// let v = evaluate(&e, &|name| match name { "l2" => Some(2.0), "q1" => Some(0.0), _ => None })?;
/// assert!((v - (2.0 + std::f64::consts::PI)).abs() < 1e-15);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn evaluate(expr: &Expr, value: &dyn Fn(&str) -> Option<f64>) -> Result<f64, SymbolicError> {
    Ok(evaluate_scaled(expr, value, 0)?.value)
}

pub(crate) fn evaluate_scaled(
    expr: &Expr,
    value: &dyn Fn(&str) -> Option<f64>,
    depth: usize,
) -> Result<Scaled, SymbolicError> {
    if depth > MAX_DEPTH {
        return Err(SymbolicError::TooLarge {
            column: Some(expr.column()),
        });
    }
    let exact = |v: f64| Scaled {
        value: v,
        scale: v.abs(),
    };
    let d = depth + 1;
    Ok(match expr {
        Expr::Number { value: v, .. } => exact(*v),
        Expr::Pi { .. } => exact(std::f64::consts::PI),
        Expr::Symbol { name, .. } if name == "pi" || name == "π" => exact(std::f64::consts::PI),
        Expr::Symbol { name, .. } => {
            exact(value(name).ok_or_else(|| SymbolicError::Unbound { name: name.clone() })?)
        }
        Expr::Neg { arg, .. } => {
            let a = evaluate_scaled(arg, value, d)?;
            Scaled {
                value: -a.value,
                scale: a.scale,
            }
        }
        Expr::Binary(op, a, b) => {
            let (a, b) = (evaluate_scaled(a, value, d)?, evaluate_scaled(b, value, d)?);
            binary(*op, a, b)
        }
        Expr::Call { function, arg, .. } => {
            let x = evaluate_scaled(arg, value, d)?;
            match function {
                Function::Sin | Function::Cos => {
                    let v = if *function == Function::Sin {
                        x.value.sin()
                    } else {
                        x.value.cos()
                    };
                    Scaled {
                        value: v,
                        scale: x.scale + 1.0,
                    }
                }
                Function::Tan => {
                    let t = x.value.tan();
                    Scaled {
                        value: t,
                        scale: x.scale * (1.0 + t * t) + t.abs(),
                    }
                }
                Function::Sqrt => {
                    let s = x.value.sqrt();
                    Scaled {
                        value: s,
                        scale: x.scale / (2.0 * s) + s,
                    }
                }
            }
        }
    })
}

fn binary(op: BinaryOp, a: Scaled, b: Scaled) -> Scaled {
    let v = match op {
        BinaryOp::Add => a.value + b.value,
        BinaryOp::Sub => a.value - b.value,
        BinaryOp::Mul => a.value * b.value,
        BinaryOp::Div => a.value / b.value,
        BinaryOp::Pow => a.value.powf(b.value),
    };
    let scale = match op {
        BinaryOp::Add | BinaryOp::Sub => a.scale + b.scale + v.abs(),
        BinaryOp::Mul => a.scale * b.value.abs() + a.value.abs() * b.scale + v.abs(),
        BinaryOp::Div => {
            a.scale / b.value.abs() + a.value.abs() * b.scale / (b.value * b.value) + v.abs()
        }
        BinaryOp::Pow => {
            if a.value == 0.0 {
                a.scale.powf(b.value) + v.abs()
            } else {
                (b.value * v / a.value).abs() * a.scale
                    + (v * a.value.abs().ln()).abs() * b.scale
                    + v.abs()
            }
        }
    };
    Scaled { value: v, scale }
}

/// The value of a form with its rounding-error scale.
pub(crate) fn form_scaled(
    form: &Form,
    value: &dyn Fn(Symbol) -> Option<f64>,
) -> Result<Scaled, SymbolicError> {
    let get = |s: Symbol| {
        s.constant_value()
            .or_else(|| value(s))
            .ok_or_else(|| SymbolicError::Unbound {
                name: s.name().to_string(),
            })
    };
    let (mut sum, mut scale) = (0.0, 0.0);
    for term in form.terms() {
        let mut x = term.coefficient.to_f64();
        for &(s, e) in term.monomial.factors() {
            x *= super::form::power(get(s)?, e);
        }
        let mut angle_scale = 0.0;
        if !term.frequency.is_zero() {
            let mut angle = 0.0;
            for &(s, k) in term.frequency.components() {
                let a = k.to_f64() * get(s)?;
                angle += a;
                angle_scale += a.abs();
            }
            let t = match term.trig {
                Trig::Cos => angle.cos(),
                Trig::Sin => angle.sin(),
            };
            scale += x.abs() * (1.0 + angle_scale);
            x *= t;
        } else {
            scale += x.abs();
        }
        sum += x;
    }
    Ok(Scaled {
        value: sum,
        scale: scale + sum.abs(),
    })
}
