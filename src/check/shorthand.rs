//! The textbook shorthand for cosines and sines of joint angles: `c1` for cos(q1),
//! `s2` for sin(q2), `c12` for cos(q1 + q2), `s123` for sin(q1 + q2 + q3). The digits
//! are joint numbers, 1-based, in the order of the chain's joints (so with the paper's
//! R-R, whose joints are phi2 = q1 and phi3 = q2, `c12` is cos(phi2 + phi3)).

use crate::expr::{BinaryOp, Expr, Function};

/// `expr` with every shorthand symbol replaced by the cosine or sine it stands for.
/// A symbol is shorthand when it is `c` or `s` followed by joint numbers (1 to 9, at most
/// the number of joints) and `is_defined` says the chain has no symbol of that name
/// (a parameter called `c1` stays a parameter).
///
/// # Examples
/// ```
/// use chainlab::check::expand_shorthand;
/// let joints = ["phi2".to_string(), "phi3".to_string()];
/// let e = chainlab::expr::parse("l2*c1 + l3*c12")?;
/// assert_eq!(expand_shorthand(&e, &joints, &|_| false).to_string(), "l2*cos(phi2) + l3*cos(phi2 + phi3)");
/// # Ok::<(), chainlab::expr::ParseError>(())
/// ```
#[must_use]
pub fn expand_shorthand(expr: &Expr, joints: &[String], is_defined: &dyn Fn(&str) -> bool) -> Expr {
    match expr {
        Expr::Symbol { name, column } => {
            shorthand(name, *column, joints, is_defined).unwrap_or_else(|| expr.clone())
        }
        _ => expr.map_operands(|e, _| expand_shorthand(e, joints, is_defined)),
    }
}

fn shorthand(
    name: &str,
    column: usize,
    joints: &[String],
    is_defined: &dyn Fn(&str) -> bool,
) -> Option<Expr> {
    if is_defined(name) {
        return None;
    }
    let mut chars = name.chars();
    let function = match chars.next()? {
        'c' => Function::Cos,
        's' => Function::Sin,
        _ => return None,
    };
    let digits: Vec<usize> = chars
        .map(|c| c.to_digit(10).map(|d| d as usize))
        .collect::<Option<_>>()?;
    if digits.is_empty() || digits.iter().any(|&d| d == 0 || d > joints.len()) {
        return None;
    }
    let symbol = |d: usize| Expr::Symbol {
        name: joints[d - 1].clone(),
        column,
    };
    let mut arg = symbol(digits[0]);
    for &d in &digits[1..] {
        arg = Expr::Binary(BinaryOp::Add, Box::new(arg), Box::new(symbol(d)));
    }
    Some(Expr::Call {
        function,
        arg: Box::new(arg),
        column,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::parse;

    fn expand(text: &str, defined: &[&str]) -> String {
        let joints: Vec<String> = ["q1", "q2", "q3"].map(String::from).to_vec();
        expand_shorthand(&parse(text).unwrap(), &joints, &|n| defined.contains(&n)).to_string()
    }

    #[test]
    fn digits_are_joint_numbers() {
        assert_eq!(
            expand("c1*s23 - s123", &[]),
            "cos(q1)*sin(q2 + q3) - sin(q1 + q2 + q3)"
        );
        // beyond the joints, a zero, other letters, or a defined name: left alone
        assert_eq!(expand("c4 + s0 + d1 + c", &[]), "c4 + s0 + d1 + c");
        assert_eq!(expand("c1 + s1", &["c1"]), "c1 + sin(q1)");
    }
}
