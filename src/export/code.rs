//! Expressions written as code: MATLAB's `syms` arithmetic, MATLAB's element-wise
//! arithmetic on the time grid, sympy and numpy. Parentheses are put wherever the
//! languages could read the tree differently (MATLAB's `^` is left-associative, ours
//! right-associative), numbers are exact rationals in the symbolic dialects.

use super::names::Identifiers;
use crate::expr::{BinaryOp, Expr, Function};
use crate::kinematics::Elementary;
use crate::symbolic::Rational;

/// The rows of Brát's elementary matrix `kind` with argument `a` (code), as the paper
/// writes them; `c`, `s` and `ms` are the language's cos(a), sin(a) and -sin(a).
pub(super) fn elementary_rows<'a>(
    kind: Elementary,
    a: &'a str,
    c: &'a str,
    s: &'a str,
    ms: &'a str,
) -> [[&'a str; 4]; 4] {
    kind.layout().cells("1", "0", || a, || (c, s, ms))
}

/// Which language and arithmetic.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Dialect {
    /// MATLAB/Octave symbolic (`syms`): `cos(q1)*l2`, `sym(pi)/2`, `(sym(7)/20)`.
    MatlabSym,
    /// MATLAB/Octave numbers on the grid: `cos(q1).*l2`, `t.^2`.
    MatlabNumeric,
    /// sympy: `sp.cos(q1)*l2`, `sp.pi/2`, `sp.Rational(7, 20)`.
    Sympy,
    /// numpy: `np.cos(q1)*l2`.
    Numpy,
}

/// Precedence of what an emitted piece is: 1 sum, 2 product, 3 negation, 4 power,
/// 5 atom (a name, a number, a call, anything in parentheses).
type Piece = (String, u8);

fn constant(e: &Expr) -> bool {
    match e {
        Expr::Number { .. } => true,
        Expr::Pi { .. } | Expr::Symbol { .. } => false,
        Expr::Neg { arg, .. } | Expr::Call { arg, .. } => constant(arg),
        Expr::Binary(_, a, b) => constant(a) && constant(b),
    }
}

/// The largest integer a double holds exactly.
const EXACT_INTEGER: u128 = 1 << 53;

impl Dialect {
    fn function(self, f: Function) -> String {
        match self {
            Self::MatlabSym | Self::MatlabNumeric => f.name().to_string(),
            Self::Sympy => format!("sp.{}", f.name()),
            Self::Numpy => format!("np.{}", f.name()),
        }
    }

    fn operator(self, op: BinaryOp) -> &'static str {
        let spaced = matches!(self, Self::Sympy | Self::Numpy);
        match (op, self, spaced) {
            (BinaryOp::Add, _, true) => " + ",
            (BinaryOp::Sub, _, true) => " - ",
            (BinaryOp::Add, _, false) => "+",
            (BinaryOp::Sub, _, false) => "-",
            (BinaryOp::Mul, Self::MatlabNumeric, _) => ".*",
            (BinaryOp::Div, Self::MatlabNumeric, _) => "./",
            (BinaryOp::Pow, Self::MatlabNumeric, _) => ".^",
            (BinaryOp::Mul, ..) => "*",
            (BinaryOp::Div, ..) => "/",
            (BinaryOp::Pow, Self::MatlabSym, _) => "^",
            (BinaryOp::Pow, ..) => "**",
        }
    }

    /// A number literal; `typed` when it must be a symbolic number itself (it is part
    /// of a constant subexpression, so the language would compute it in floating point).
    fn number(self, value: f64, text: &str, typed: bool) -> Piece {
        match self {
            Self::MatlabNumeric | Self::Numpy => (float(value), 5),
            Self::MatlabSym => match Rational::from_decimal(text) {
                Ok(r) if r.is_integer() && r.numerator().unsigned_abs() < EXACT_INTEGER => {
                    if typed {
                        (format!("sym({})", r.numerator()), 5)
                    } else {
                        (r.numerator().to_string(), 5)
                    }
                }
                Ok(r)
                    if r.numerator().unsigned_abs() < EXACT_INTEGER
                        && r.denominator().unsigned_abs() < EXACT_INTEGER =>
                {
                    (format!("(sym({})/{})", r.numerator(), r.denominator()), 5)
                }
                Ok(r) => (
                    format!("(sym('{}')/sym('{}'))", r.numerator(), r.denominator()),
                    5,
                ),
                Err(_) => (format!("sym({},'f')", float(value)), 5),
            },
            Self::Sympy => match Rational::from_decimal(text) {
                Ok(r) if r.is_integer() => {
                    if typed {
                        (format!("sp.Integer({})", r.numerator()), 5)
                    } else {
                        (r.numerator().to_string(), 5)
                    }
                }
                Ok(r) => (
                    format!("sp.Rational({}, {})", r.numerator(), r.denominator()),
                    5,
                ),
                Err(_) => (format!("sp.Float({})", float(value)), 5),
            },
        }
    }

    fn pi(self) -> &'static str {
        match self {
            Self::MatlabSym => "sym(pi)",
            Self::MatlabNumeric => "pi",
            Self::Sympy => "sp.pi",
            Self::Numpy => "np.pi",
        }
    }

    /// `e` as code, its symbols named by `names`.
    pub(super) fn expr(self, e: &Expr, names: &Identifiers) -> String {
        self.piece(e, names, false).0
    }

    fn piece(self, e: &Expr, names: &Identifiers, typed: bool) -> Piece {
        match e {
            Expr::Number { value, text, .. } => self.number(*value, text, typed),
            Expr::Pi { .. } => (self.pi().to_string(), 5),
            Expr::Symbol { name, .. } if name == "pi" || name == "π" => (self.pi().to_string(), 5),
            Expr::Symbol { name, .. } => (names.get(name), 5),
            Expr::Neg { arg, .. } => {
                let inner = self.piece(arg, names, typed);
                (format!("-{}", wrap(inner, 4)), 3)
            }
            Expr::Call { function, arg, .. } => {
                // `cos(2)` would be computed in floating point
                let inner = self.piece(arg, names, self.is_symbolic() && constant(arg));
                (format!("{}({})", self.function(*function), inner.0), 5)
            }
            Expr::Binary(op, a, b) => {
                let typed = typed || (self.is_symbolic() && constant(a) && constant(b));
                let left = self.piece(a, names, typed);
                let right = self.piece(b, names, typed);
                // the least precedence each side may have unparenthesised
                let (left_min, right_min, p) = match op {
                    BinaryOp::Add => (1, 1, 1),
                    BinaryOp::Sub => (1, 2, 1),
                    BinaryOp::Mul => (2, 2, 2),
                    BinaryOp::Div => (2, 4, 2),
                    BinaryOp::Pow => (5, 5, 4),
                };
                // A negation as an operand is parenthesised (`a*(-b)`, `(-a)^2`), except
                // at the front of a sum or product (`-a*b` is `-(a*b)` everywhere).
                let neg_left = *op == BinaryOp::Pow;
                let left_min = if left.1 == 3 && neg_left { 4 } else { left_min };
                let right_min = if right.1 == 3 { 4 } else { right_min };
                let l = wrap(left, left_min);
                let r = wrap(right, right_min);
                (format!("{l}{}{r}", self.operator(*op)), p)
            }
        }
    }

    fn is_symbolic(self) -> bool {
        matches!(self, Self::MatlabSym | Self::Sympy)
    }
}

/// The piece, parenthesised when its precedence is below `min`.
fn wrap((s, p): Piece, min: u8) -> String {
    if p < min {
        format!("({s})")
    } else {
        s
    }
}

/// A double as both MATLAB and Python read it back exactly (`0.35`, `30.0`, `1e-5`).
pub(super) fn float(x: f64) -> String {
    if x == 0.0 {
        // -0.0 too
        return "0".into();
    }
    if x.fract() == 0.0 && x.abs() < 1e15 {
        #[allow(clippy::cast_possible_truncation)] // ok: integral and below 10^15
        return format!("{}", x as i64);
    }
    format!("{x:?}")
}

/// A double that may be negative, parenthesised when it is, to stand as an operand.
pub(super) fn operand(x: f64) -> String {
    if x < 0.0 {
        format!("({})", float(x))
    } else {
        float(x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::parse;
    use crate::kinematics::Chain;

    fn names() -> Identifiers {
        let chain: Chain = crate::model::load_builtin("rr-paper").unwrap();
        Identifiers::new(&chain)
    }

    fn code(d: Dialect, text: &str) -> String {
        d.expr(&parse(text).unwrap(), &names())
    }

    #[test]
    fn each_dialect_writes_its_arithmetic() {
        let e = "l2*cos(phi2) - l3*sin(phi2 + phi3)^2/2";
        assert_eq!(code(Dialect::MatlabSym, e), "l2*cos(q1)-l3*sin(q1+q2)^2/2");
        assert_eq!(
            code(Dialect::MatlabNumeric, e),
            "l2.*cos(q1)-l3.*sin(q1+q2).^2./2"
        );
        assert_eq!(
            code(Dialect::Sympy, e),
            "l2*sp.cos(q1) - l3*sp.sin(q1 + q2)**2/2"
        );
        assert_eq!(
            code(Dialect::Numpy, e),
            "l2*np.cos(q1) - l3*np.sin(q1 + q2)**2/2"
        );
    }

    #[test]
    fn numbers_are_exact_in_the_symbolic_dialects() {
        assert_eq!(code(Dialect::MatlabSym, "0.4318*l2"), "(sym(2159)/5000)*l2");
        assert_eq!(code(Dialect::MatlabSym, "pi/2"), "sym(pi)/2");
        assert_eq!(code(Dialect::MatlabSym, "1/2*l2"), "sym(1)/sym(2)*l2");
        assert_eq!(
            code(Dialect::Sympy, "1/2*l2"),
            "sp.Integer(1)/sp.Integer(2)*l2"
        );
        assert_eq!(code(Dialect::Sympy, "0.35"), "sp.Rational(7, 20)");
        assert_eq!(code(Dialect::MatlabSym, "cos(2)"), "cos(sym(2))");
        assert_eq!(code(Dialect::MatlabNumeric, "cos(2)"), "cos(2)");
    }

    #[test]
    fn powers_and_negations_are_parenthesised() {
        assert_eq!(code(Dialect::MatlabSym, "l2^l3^2"), "l2^(l3^2)");
        assert_eq!(code(Dialect::MatlabSym, "-l2^2"), "-l2^2");
        assert_eq!(code(Dialect::MatlabSym, "(-l2)^2"), "(-l2)^2");
        assert_eq!(code(Dialect::MatlabSym, "l2*-l3"), "l2*(-l3)");
        assert_eq!(code(Dialect::MatlabSym, "l2 - (l3 - phi2)"), "l2-(l3-q1)");
        assert_eq!(code(Dialect::MatlabSym, "l2/(l3*phi2)"), "l2/(l3*q1)");
        assert_eq!(code(Dialect::Sympy, "-(l2 + l3)"), "-(l2 + l3)");
        assert_eq!(code(Dialect::Numpy, "-l2*l3"), "-l2*l3");
        assert_eq!(code(Dialect::Numpy, "l2/-l3"), "l2/(-l3)");
    }
}
