//! Substituting symbols in a canonical form by symbols or their negatives: renaming
//! (`phi2` → `q1`, for messages in the student's names) and reversing angles
//! (`phi2` → `−phi2`, for the wrong reference with an angle's direction reversed).

use crate::symbolic::Key;
use crate::symbolic::{Form, Frequency, Monomial, Symbol, SymbolicError, Trig};

/// The form with each symbol `s` replaced by `t` or `−t`, where `map(s) = (t, negate)`.
/// Exact: the result is the canonical form of the substituted function.
///
/// # Errors
/// Overflow when merging terms that the substitution makes alike.
pub(crate) fn substitute(
    form: &Form,
    map: &dyn Fn(Symbol) -> (Symbol, bool),
) -> Result<Form, SymbolicError> {
    let mut raw = Vec::with_capacity(form.len());
    for (key, c) in form.raw_terms() {
        let mut coefficient = *c;
        let mut factors: Vec<(Symbol, u32)> = Vec::with_capacity(key.monomial.factors().len());
        for &(s, e) in key.monomial.factors() {
            let (t, negate) = map(s);
            if negate && e % 2 == 1 {
                coefficient = -coefficient;
            }
            factors.push((t, e));
        }
        factors.sort_by_key(|f| f.0);
        let mut merged: Vec<(Symbol, u32)> = Vec::with_capacity(factors.len());
        for (s, e) in factors {
            match merged.last_mut() {
                Some(last) if last.0 == s => {
                    last.1 = last
                        .1
                        .checked_add(e)
                        .ok_or(SymbolicError::Overflow { column: None })?;
                }
                _ => merged.push((s, e)),
            }
        }
        let parts: Vec<(Symbol, _)> = key
            .frequency
            .components()
            .iter()
            .map(|&(s, k)| {
                let (t, negate) = map(s);
                (t, if negate { -k } else { k })
            })
            .collect();
        let (frequency, negated) = Frequency::normalised(parts)?;
        if frequency.is_zero() && key.trig == Trig::Sin {
            // sin(a − a) after a renaming that merged two angles.
            continue;
        }
        if negated && key.trig == Trig::Sin {
            coefficient = -coefficient;
        }
        raw.push((
            Key {
                frequency,
                trig: key.trig,
                monomial: Monomial::from_sorted(merged),
            },
            coefficient,
        ));
    }
    Form::from_raw(raw)
}

/// The form with each symbol `s` renamed to `rename(s)`.
///
/// # Errors
/// Overflow when two symbols renamed to one make terms alike whose coefficients do not
/// add up in 128 bits.
///
/// # Examples
/// ```
/// use chainlab::expr::parse;
/// use chainlab::symbolic::{Form, Symbol};
/// use chainlab::check::rename_form;
/// let f = Form::from_expr(&parse("l2*cos(phi2 - phi3)")?)?;
/// let g = rename_form(&f, &|s| match s.name() { "phi2" => Symbol::new("q1"), "phi3" => Symbol::new("q2"), _ => s })?;
/// assert_eq!(g.to_string(), "l2*cos(q1 - q2)");
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn rename_form(form: &Form, rename: &dyn Fn(Symbol) -> Symbol) -> Result<Form, SymbolicError> {
    substitute(form, &|s| (rename(s), false))
}

/// The form with the symbols `negate(s)` replaced by their negatives.
pub(crate) fn negate_symbols(
    form: &Form,
    negate: &dyn Fn(Symbol) -> bool,
) -> Result<Form, SymbolicError> {
    substitute(form, &|s| (s, negate(s)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::symbolic::testing::form;

    #[test]
    fn negation_is_exact_substitution() {
        let phi = Symbol::new("phi2");
        let f = form("l2*cos(phi2 + phi3) - sin(phi2)*phi2_dot + phi2^3");
        let g = negate_symbols(&f, &|s| s == phi).unwrap();
        assert_eq!(
            g,
            form("l2*cos(-phi2 + phi3) - sin(-phi2)*phi2_dot + (-phi2)^3")
        );
        // renaming that merges two angles
        let h = rename_form(&form("sin(a - b) + cos(a - b) + a*b"), &|s| {
            if s.name() == "b" {
                Symbol::new("a")
            } else {
                s
            }
        })
        .unwrap();
        assert_eq!(h, form("1 + a^2"));
    }
}
