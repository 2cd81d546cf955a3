//! Decimals where an exact root was meant: `0.866` for `sqrt(3)/2`, `0.7071` for
//! `sqrt(2)/2`. Each decimal of two or more places within one unit of its last place of
//! such a value is replaced by it; if that is correct, the student rounded.

use super::diagnosis::Rounding;
use crate::expr::{parse, Expr};

/// The exact values a rounded decimal may stand for: the sines and cosines of multiples
/// of π/12 and the roots they are made of.
const EXACT: [&str; 11] = [
    "sqrt(2)/2",
    "sqrt(3)/2",
    "sqrt(3)/3",
    "(sqrt(6) + sqrt(2))/4",
    "(sqrt(6) - sqrt(2))/4",
    "sqrt(2)",
    "sqrt(3)",
    "sqrt(6)",
    "sqrt(6)/2",
    "sqrt(6)/3",
    "2*sqrt(3)/3",
];

/// The exact value `text` (a decimal as typed) rounds, if any.
fn exact_for(text: &str, value: f64) -> Option<&'static str> {
    let places = text
        .split(['e', 'E'])
        .next()?
        .split_once('.')
        .map_or(0, |(_, f)| f.len());
    if places < 2 || text.contains(['e', 'E']) {
        return None;
    }
    let unit = 10f64.powi(i32::try_from(places).ok()?);
    EXACT.into_iter().find(|candidate| {
        let exact = exact_value(candidate);
        (value - exact).abs() * unit <= 1.0 + 1e-9
    })
}

fn exact_value(text: &str) -> f64 {
    parse(text)
        .ok()
        .and_then(|e| crate::symbolic::evaluate(&e, &|_| None).ok())
        .unwrap_or(f64::NAN)
}

/// The expression with every rounded root replaced by its exact value, and the
/// replacements; `None` when there is none.
pub(crate) fn exact_roots(expr: &Expr) -> Option<(Expr, Vec<Rounding>)> {
    let mut out: Vec<Rounding> = Vec::new();
    let fixed = expr.map_leaves(&mut |leaf| {
        let Expr::Number { value, text, .. } = leaf else {
            return None;
        };
        let exact = exact_for(text, *value)?;
        let replacement = parse(exact).ok()?;
        let r = Rounding {
            decimal: text.clone(),
            exact: exact.to_string(),
        };
        if !out.contains(&r) {
            out.push(r);
        }
        Some(replacement)
    });
    (!out.is_empty()).then_some((fixed, out))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rounded_roots_are_recognised_and_others_are_not() {
        let (_, r) = exact_roots(&parse("0.866*l2 - 0.7071*q").unwrap()).unwrap();
        let exact: Vec<&str> = r.iter().map(|r| r.exact.as_str()).collect();
        assert_eq!(exact, ["sqrt(3)/2", "sqrt(2)/2"]);
        assert!(exact_roots(&parse("0.5*l2").unwrap()).is_none());
        assert!(exact_roots(&parse("0.9*l2").unwrap()).is_none());
        assert!(exact_roots(&parse("0.87*l2").unwrap()).is_some());
        assert!(
            exact_roots(&parse("0.8*l2").unwrap()).is_none(),
            "one place is no rounding"
        );
        assert!(exact_roots(&parse("0.4318*l2").unwrap()).is_none());
        assert_eq!(
            exact_roots(&parse("0.9659").unwrap()).unwrap().1[0].exact,
            "(sqrt(6) + sqrt(2))/4"
        );
    }
}
