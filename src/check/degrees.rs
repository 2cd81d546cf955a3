//! Degrees where radians were meant: a sine or cosine whose argument adds a number such
//! as 90, 180, 45, 30, 60, 270 or −90 (`cos(q1 + 90)`). The fix replaces each by its
//! radian value (`cos(q1 + 90*pi/180)`); if that is correct, the student used degrees.

use super::diagnosis::DegreeConversion;
use crate::expr::{BinaryOp, Expr, Function, Operand};

/// Whether `function` is a sine, cosine or tangent, whose argument is an angle.
fn is_trig(function: Function) -> bool {
    matches!(function, Function::Sin | Function::Cos | Function::Tan)
}

/// Whether `value` looks like an angle in degrees: a multiple of 15 from 15 to 360.
fn degree_like(value: f64) -> bool {
    let a = value.abs();
    a.fract() == 0.0 && (15.0..=360.0).contains(&a) && a % 15.0 == 0.0
}

/// `n` degrees in radians, in the input syntax: `pi/2`, `pi`, `3*pi/2`.
fn radians(n: i64) -> String {
    let (mut p, mut q) = (n.abs(), 180i64);
    let (mut a, mut b) = (p, q);
    while b != 0 {
        (a, b) = (b, a % b);
    }
    if a > 1 {
        p /= a;
        q /= a;
    }
    let sign = if n < 0 { "-" } else { "" };
    match (p, q) {
        (1, 1) => format!("{sign}pi"),
        (p, 1) => format!("{sign}{p}*pi"),
        (1, q) => format!("{sign}pi/{q}"),
        (p, q) => format!("{sign}{p}*pi/{q}"),
    }
}

/// The expression with every degree-like number that is added inside a sine, cosine or
/// tangent replaced by its radian value, and the conversions made; `None` when there is
/// none.
pub(crate) fn in_radians(expr: &Expr) -> Option<(Expr, Vec<DegreeConversion>)> {
    rewritten(expr, walk)
}

/// `expr` rewritten by `rewrite` from the top (outside any trig call), with what it
/// found, each once; `None` when it found nothing.
fn rewritten<T>(
    expr: &Expr,
    rewrite: fn(&Expr, bool, &mut Vec<T>) -> Expr,
) -> Option<(Expr, Vec<T>)> {
    let mut found = Vec::new();
    let fixed = rewrite(expr, false, &mut found);
    (!found.is_empty()).then_some((fixed, found))
}

/// Adds `x` to `found` unless it is there.
fn note<T: PartialEq>(found: &mut Vec<T>, x: T) {
    if !found.contains(&x) {
        found.push(x);
    }
}

/// `additive`: whether `e` is a summand of a trig argument (so a number there is an
/// angle offset, not a factor).
fn walk(e: &Expr, additive: bool, out: &mut Vec<DegreeConversion>) -> Expr {
    match e {
        Expr::Number {
            value,
            text,
            column,
        } if additive && degree_like(*value) => {
            // |value| ≤ 360, an integer: the conversion is exact.
            #[allow(clippy::cast_possible_truncation)]
            let n = *value as i64;
            note(
                out,
                DegreeConversion {
                    degrees: text.clone(),
                    radians: radians(n),
                },
            );
            let number = |value: f64, text: String| Expr::Number {
                value,
                text,
                column: *column,
            };
            Expr::Binary(
                BinaryOp::Div,
                Box::new(Expr::Binary(
                    BinaryOp::Mul,
                    Box::new(e.clone()),
                    Box::new(Expr::Pi { column: *column }),
                )),
                Box::new(number(180.0, "180".into())),
            )
        }
        _ => e.map_operands(|operand, at| {
            let additive = match at {
                Operand::Negated => additive,
                Operand::Argument(function) => is_trig(function),
                Operand::Side(op) => additive && matches!(op, BinaryOp::Add | BinaryOp::Sub),
            };
            walk(operand, additive, out)
        }),
    }
}

/// A degree–radian conversion factor found inside a sine or cosine, as the input syntax
/// writes it (`*pi/180`, `*180/pi`, `57.29578*`).
fn conversion(value: f64) -> Option<&'static str> {
    let close = |x: f64, y: f64| ((x - y) / y).abs() < 2e-4;
    if close(value, std::f64::consts::PI / 180.0) {
        Some("*pi/180")
    } else if close(value, 180.0 / std::f64::consts::PI) {
        Some("*180/pi")
    } else {
        None
    }
}

/// A product's factors: (factor, exponent ±1), through `*` and `/`.
fn factors<'e>(e: &'e Expr, up: bool, out: &mut Vec<(&'e Expr, bool)>) {
    match e {
        Expr::Binary(BinaryOp::Mul, a, b) => {
            factors(a, up, out);
            factors(b, up, out);
        }
        Expr::Binary(BinaryOp::Div, a, b) => {
            factors(a, up, out);
            factors(b, !up, out);
        }
        _ => out.push((e, up)),
    }
}

/// The value of a factor made of numbers and `pi` only.
fn constant(e: &Expr) -> Option<f64> {
    match e {
        Expr::Number { value, .. } => Some(*value),
        Expr::Pi { .. } => Some(std::f64::consts::PI),
        _ => None,
    }
}

/// The expression with every degree–radian conversion factor inside a sine or cosine
/// taken out (`cos(q1*pi/180 + q2*pi/180)` → `cos(q1 + q2)`), and the factors as written;
/// `None` when there is none.
pub(crate) fn without_conversions(expr: &Expr) -> Option<(Expr, Vec<String>)> {
    rewritten(expr, strip)
}

fn strip(e: &Expr, inside: bool, found: &mut Vec<String>) -> Expr {
    match e {
        Expr::Binary(BinaryOp::Mul | BinaryOp::Div, ..) if inside => {
            let mut fs = Vec::new();
            factors(e, true, &mut fs);
            let value = fs.iter().try_fold(1.0, |acc, (f, up)| {
                Some(match constant(f) {
                    Some(c) if *up => acc * c,
                    Some(c) => acc / c,
                    None => acc,
                })
            });
            let rest: Vec<&Expr> = fs
                .iter()
                .filter(|(f, up)| *up && constant(f).is_none())
                .map(|(f, _)| *f)
                .collect();
            let divides = fs.iter().any(|(f, up)| !*up && constant(f).is_none());
            if let (Some(name), false, Some(first)) =
                (value.and_then(conversion), divides, rest.first())
            {
                note(found, name.to_string());
                let first = strip(first, inside, found);
                return rest[1..].iter().fold(first, |acc, f| {
                    Expr::Binary(
                        BinaryOp::Mul,
                        Box::new(acc),
                        Box::new(strip(f, inside, found)),
                    )
                });
            }
            e.map_operands(|operand, _| strip(operand, inside, found))
        }
        _ => e.map_operands(|operand, at| {
            let inside = inside || matches!(at, Operand::Argument(f) if is_trig(f));
            strip(operand, inside, found)
        }),
    }
}

/// The expression with every `sin` made `cos` and every `cos` made `sin`; `None` when it
/// has neither.
pub(crate) fn sin_cos_swapped(expr: &Expr) -> Option<Expr> {
    let mut any = false;
    let out = swap(expr, &mut any);
    any.then_some(out)
}

fn swap(e: &Expr, any: &mut bool) -> Expr {
    match e {
        Expr::Number { .. } | Expr::Pi { .. } | Expr::Symbol { .. } => e.clone(),
        Expr::Neg { arg, column } => Expr::Neg {
            arg: Box::new(swap(arg, any)),
            column: *column,
        },
        Expr::Call {
            function,
            arg,
            column,
        } => {
            let function = match function {
                Function::Sin => {
                    *any = true;
                    Function::Cos
                }
                Function::Cos => {
                    *any = true;
                    Function::Sin
                }
                other => *other,
            };
            Expr::Call {
                function,
                arg: Box::new(swap(arg, any)),
                column: *column,
            }
        }
        Expr::Binary(op, a, b) => Expr::Binary(*op, Box::new(swap(a, any)), Box::new(swap(b, any))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::parse;

    #[test]
    fn only_offsets_inside_trig_are_degrees() {
        let (e, c) = in_radians(&parse("cos(q1 + 90) - 2*sin(-90 - q2)").unwrap()).unwrap();
        assert_eq!(
            e.to_string(),
            "cos(q1 + 90*pi/180) - 2*sin(-(90*pi/180) - q2)"
        );
        assert_eq!(
            c,
            [DegreeConversion {
                degrees: "90".into(),
                radians: "pi/2".into()
            }]
        );
        assert!(in_radians(&parse("90*cos(q1) + cos(90*q1)").unwrap()).is_none());
        assert!(in_radians(&parse("cos(q1 + 7)").unwrap()).is_none());
        assert_eq!(radians(270), "3*pi/2");
        assert_eq!(radians(-180), "-pi");
        assert_eq!(radians(45), "pi/4");
        assert_eq!(radians(360), "2*pi");
        assert_eq!(
            sin_cos_swapped(&parse("-sin(q1)*cos(q2)").unwrap())
                .unwrap()
                .to_string(),
            "-cos(q1)*sin(q2)"
        );
        assert!(sin_cos_swapped(&parse("l2").unwrap()).is_none());
    }

    #[test]
    fn conversion_factors_inside_trig_are_found() {
        let strip = |t: &str| {
            without_conversions(&parse(t).unwrap()).map(|(e, f)| (e.to_string(), f.join(" ")))
        };
        for (text, fixed, factor) in [
            ("cos(q1*pi/180 + q2*pi/180)", "cos(q1 + q2)", "*pi/180"),
            ("l2*sin(57.29578*q1)", "l2*sin(q1)", "*180/pi"),
            ("cos(pi/180*(q1 + q2))", "cos(q1 + q2)", "*pi/180"),
            ("cos(q1*180/pi)", "cos(q1)", "*180/pi"),
        ] {
            assert_eq!(strip(text), Some((fixed.into(), factor.into())), "{text}");
        }
        assert_eq!(strip("cos(2*q1) + pi/180*l2"), None);
        assert_eq!(strip("cos(q1/180) + cos(q1*pi/90)"), None);
    }
}
