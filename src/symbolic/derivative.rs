//! Time derivatives of canonical forms: q ↦ q_dot ↦ q_ddot, t ↦ 1, parameters ↦ 0, the
//! chain rule through the trig factors.

use std::collections::{BTreeSet, HashMap};

use super::error::SymbolicError;
use super::form::{Form, Key, Trig};
use super::rational::Rational;
use super::symbol::Symbol;

/// Which symbols change with time, and how their derivatives are named.
///
/// A coordinate `q` has the derivatives `q_dot`, `q_ddot`, `q_dddot`, … (one more `d`
/// each time); the time symbol (`t`) has derivative 1; every other symbol is a constant.
///
/// # Examples
/// ```
/// use chainlab::symbolic::{Rate, Symbol, TimeDependence};
/// let time = TimeDependence::new(["phi12", "eta34"]);
/// assert_eq!(time.rate(Symbol::new("phi12")), Rate::Symbol(Symbol::new("phi12_dot")));
/// assert_eq!(time.rate(Symbol::new("eta34_dot")), Rate::Symbol(Symbol::new("eta34_ddot")));
/// assert_eq!(time.rate(Symbol::new("t")), Rate::One);
/// assert_eq!(time.rate(Symbol::new("d4")), Rate::Zero);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct TimeDependence {
    coordinates: BTreeSet<String>,
    time: Symbol,
}

/// The time derivative of a symbol.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rate {
    /// A constant.
    Zero,
    /// Time itself.
    One,
    /// A coordinate or one of its derivatives: the next derivative.
    Symbol(Symbol),
}

impl TimeDependence {
    /// The coordinates `coordinates` vary with time; time is `t`.
    #[must_use]
    pub fn new<S: AsRef<str>>(coordinates: impl IntoIterator<Item = S>) -> Self {
        Self {
            coordinates: coordinates
                .into_iter()
                .map(|s| s.as_ref().to_string())
                .collect(),
            time: Symbol::new("t"),
        }
    }

    /// The same, with time called `name`.
    #[must_use]
    pub fn with_time(mut self, name: &str) -> Self {
        self.time = Symbol::new(name);
        self
    }

    /// The time symbol.
    #[must_use]
    pub fn time(&self) -> Symbol {
        self.time
    }

    /// The coordinates, sorted by name.
    pub fn coordinates(&self) -> impl Iterator<Item = &str> + '_ {
        self.coordinates.iter().map(String::as_str)
    }

    /// The name of the `order`-th derivative of `base`: `q`, `q_dot`, `q_ddot`, …
    #[must_use]
    pub fn derivative_name(base: &str, order: usize) -> String {
        if order == 0 {
            base.to_string()
        } else {
            format!("{base}_{}ot", "d".repeat(order))
        }
    }

    /// Splits `q_ddot` into (`q`, 2); a name without such a suffix is (name, 0).
    #[must_use]
    pub fn split_derivative(name: &str) -> (&str, usize) {
        if let Some(stem) = name.strip_suffix("ot") {
            let ds = stem.len() - stem.trim_end_matches('d').len();
            let before = &stem[..stem.len() - ds];
            if ds > 0 {
                if let Some(base) = before.strip_suffix('_') {
                    if !base.is_empty() {
                        return (base, ds);
                    }
                }
            }
        }
        (name, 0)
    }

    /// Whether `name` is a coordinate or a derivative of one.
    #[must_use]
    pub fn varies(&self, name: &str) -> bool {
        self.coordinates.contains(name) || self.coordinates.contains(Self::split_derivative(name).0)
    }

    /// d/dt of the symbol `s`.
    #[must_use]
    pub fn rate(&self, s: Symbol) -> Rate {
        if s == self.time {
            return Rate::One;
        }
        let name = s.name();
        if self.coordinates.contains(name) {
            return Rate::Symbol(Symbol::new(&Self::derivative_name(name, 1)));
        }
        let (base, order) = Self::split_derivative(name);
        if order > 0 && self.coordinates.contains(base) {
            return Rate::Symbol(Symbol::new(&Self::derivative_name(base, order + 1)));
        }
        Rate::Zero
    }
}

/// d/dt of `form`: each factor differentiated by the product rule; for the trig factors
/// d/dt cos(k·θ) = −(Σ k_i θ̇_i)·sin(k·θ) and d/dt sin(k·θ) = (Σ k_i θ̇_i)·cos(k·θ).
///
/// # Errors
/// Overflow or a result above the size limit.
///
/// # Examples
/// Eq. (18) of the paper from eq. (17):
/// ```
/// use chainlab::expr::parse;
/// use chainlab::symbolic::{time_derivative, Form, TimeDependence};
/// let x = Form::from_expr(&parse("d4*cos(phi12) + eta34*cos(phi12)")?)?;
/// let v = time_derivative(&x, &TimeDependence::new(["phi12", "xi23", "eta34"]))?;
/// assert_eq!(v.to_string(), "eta34_dot*cos(phi12) - (d4 + eta34)*phi12_dot*sin(phi12)");
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn time_derivative(form: &Form, time: &TimeDependence) -> Result<Form, SymbolicError> {
    let mut rates: HashMap<Symbol, Rate> = HashMap::new();
    for s in form.symbols() {
        rates.insert(s, time.rate(s));
    }
    let rate = |s: Symbol| rates.get(&s).copied().unwrap_or(Rate::Zero);
    let mut raw = Vec::new();
    for (key, c) in form.raw_terms() {
        // The monomial: e·s^(e−1)·ṡ·(the rest).
        for &(s, e) in key.monomial.factors() {
            let (monomial, factor) = match rate(s) {
                Rate::Zero => continue,
                Rate::One => (
                    key.monomial.without_one(s),
                    Rational::from_i64(i64::from(e)),
                ),
                Rate::Symbol(ds) => (
                    key.monomial.without_one(s).times_symbol(ds)?,
                    Rational::from_i64(i64::from(e)),
                ),
            };
            raw.push((
                Key {
                    frequency: key.frequency.clone(),
                    trig: key.trig,
                    monomial,
                },
                c.checked_mul(factor)?,
            ));
        }
        // The trig factor.
        let (trig, sign) = match key.trig {
            Trig::Cos => (Trig::Sin, Rational::MINUS_ONE),
            Trig::Sin => (Trig::Cos, Rational::ONE),
        };
        for &(s, k) in key.frequency.components() {
            let monomial = match rate(s) {
                Rate::Zero => continue,
                Rate::One => key.monomial.clone(),
                Rate::Symbol(ds) => key.monomial.times_symbol(ds)?,
            };
            raw.push((
                Key {
                    frequency: key.frequency.clone(),
                    trig,
                    monomial,
                },
                c.checked_mul(k)?.checked_mul(sign)?,
            ));
        }
    }
    Form::from_raw(raw)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::symbolic::testing::form;

    #[test]
    fn names() {
        assert_eq!(TimeDependence::split_derivative("q_ddot"), ("q", 2));
        assert_eq!(TimeDependence::split_derivative("q_dot"), ("q", 1));
        assert_eq!(TimeDependence::split_derivative("dot"), ("dot", 0));
        assert_eq!(TimeDependence::split_derivative("_dot"), ("_dot", 0));
        assert_eq!(TimeDependence::split_derivative("q_ot"), ("q_ot", 0));
        assert_eq!(TimeDependence::split_derivative("qdot"), ("qdot", 0));
        assert_eq!(TimeDependence::derivative_name("q", 3), "q_dddot");
    }

    #[test]
    fn rules() {
        let time = TimeDependence::new(["q", "s"]);
        let d = |text: &str| time_derivative(&form(text), &time).unwrap();
        assert_eq!(d("l*q^3"), form("3*l*q^2*q_dot"));
        assert_eq!(d("cos(2*q - s)"), form("-(2*q_dot - s_dot)*sin(2*q - s)"));
        assert_eq!(d("t^2 + sin(t)"), form("2*t + cos(t)"));
        assert_eq!(d("q_dot"), form("q_ddot"));
        assert_eq!(d("l + cos(alpha)"), Form::zero());
        // product rule
        let (f, g) = (form("q*cos(q + s)"), form("s^2 - sin(q)"));
        let fg = f.checked_mul(&g).unwrap();
        let lhs = time_derivative(&fg, &time).unwrap();
        let rhs = time_derivative(&f, &time)
            .unwrap()
            .checked_mul(&g)
            .unwrap()
            .checked_add(&f.checked_mul(&time_derivative(&g, &time).unwrap()).unwrap())
            .unwrap();
        assert_eq!(lhs, rhs);
    }
}
