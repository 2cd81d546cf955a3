//! Canonical forms as readable text in the input syntax, so the parser reads it back.
//!
//! The order is deterministic and documented:
//! 1. terms are grouped by trig factor, in canonical order (the purely polynomial group
//!    first, then by frequency, symbols sorted by name, cos before sin of the same angle);
//! 2. in each group, the common monomial factor, the rational content and the sign of the
//!    first term are pulled out, and the group is written as: rational factor, the
//!    common lengths and coordinates, the polynomial in parentheses, the common rates,
//!    the trig factor: `-l2*(phi1_dot + phi2_dot)*sin(phi1 + phi2)`,
//!    `-(d4 + eta34)*phi12_dot*sin(phi12)`;
//! 3. inside the parentheses, rates (`q_dot`, `q_ddot`: names with a derivative suffix)
//!    are kept apart from the other symbols: the terms are grouped by their rate part,
//!    by total degree then names, each with the polynomial multiplying it
//!    (`eta34_ddot - (d4 + eta34)*phi12_dot^2`); when every rate has the same polynomial
//!    the whole is written as one product (`(l2 + l3)*(phi2_dot + phi3_dot)`). Without
//!    rates, terms go by total degree, then by their symbols' names.
//!
//! Rational factors are written as decimals when they are exact decimals with a factor 5
//! in the denominator (`0.4318*`), else as integer fractions (`l2*cos(q1 - q2)/2`).

use std::fmt;

use super::derivative::TimeDependence;
use super::form::{Form, Term, Trig};
use super::frequency::Frequency;
use super::monomial::Monomial;
use super::rational::Rational;
use super::symbol::Symbol;

/// The terms of a form that share one trig factor.
#[derive(Debug, Clone, PartialEq)]
pub struct TrigGroup<'a> {
    /// Cosine or sine (cosine for the polynomial group).
    pub trig: Trig,
    /// The angle; zero for the polynomial group.
    pub frequency: &'a Frequency,
    /// The polynomial multiplying the trig factor: (coefficient, monomial) pairs in
    /// canonical order.
    pub terms: Vec<(Rational, &'a Monomial)>,
}

impl Form {
    /// The terms grouped by trig factor, in canonical order: the purely polynomial group
    /// first, then by frequency, cos before sin of the same angle (the order
    /// [`render`] writes them in).
    #[must_use]
    pub fn trig_groups(&self) -> Vec<TrigGroup<'_>> {
        let mut groups: Vec<TrigGroup<'_>> = Vec::new();
        for Term {
            coefficient,
            monomial,
            trig,
            frequency,
        } in self.terms()
        {
            match groups.last_mut() {
                Some(g) if g.trig == trig && g.frequency == frequency => {
                    g.terms.push((coefficient, monomial));
                }
                _ => groups.push(TrigGroup {
                    trig,
                    frequency,
                    terms: vec![(coefficient, monomial)],
                }),
            }
        }
        groups
    }
}

fn gcd(a: i128, b: i128) -> i128 {
    let (mut a, mut b) = (a.unsigned_abs(), b.unsigned_abs());
    while b != 0 {
        (a, b) = (b, a % b);
    }
    i128::try_from(a).unwrap_or(1)
}

/// The positive rational content gcd(numerators)/lcm(denominators), if it fits.
fn content(coefficients: &[Rational]) -> Option<Rational> {
    let (mut n, mut d) = (0i128, 1i128);
    for c in coefficients {
        n = gcd(n, c.numerator());
        let g = gcd(d, c.denominator());
        d = (d / g).checked_mul(c.denominator())?;
    }
    Rational::new(n, d).ok()
}

/// A monomial as `l2*phi12_dot^2` (empty string for 1).
#[must_use]
pub fn render_monomial(m: &Monomial) -> String {
    let mut out = String::new();
    for (i, (s, e)) in m.factors().iter().enumerate() {
        if i > 0 {
            out.push('*');
        }
        out.push_str(s.name());
        if *e > 1 {
            out.push('^');
            out.push_str(&e.to_string());
        }
    }
    out
}

/// A frequency as `phi2 + phi3`, `2*q1 - q2/2` (`0` for the zero angle).
#[must_use]
pub fn render_frequency(f: &Frequency) -> String {
    if f.is_zero() {
        return "0".into();
    }
    let mut out = String::new();
    for (i, (s, k)) in f.components().iter().enumerate() {
        if i > 0 {
            out.push_str(if k.is_negative() { " - " } else { " + " });
        } else if k.is_negative() {
            out.push('-');
        }
        let k = k.abs();
        if s.is_radian() {
            // A constant angle: the number itself (`q1 + 1.528096327`).
            out.push_str(&constant_text_exact(k));
            continue;
        }
        if k.numerator() != 1 {
            out.push_str(&format!("{}*", k.numerator()));
        }
        out.push_str(s.name());
        if k.denominator() != 1 {
            out.push_str(&format!("/{}", k.denominator()));
        }
    }
    out
}

/// A positive rational factor as (prefix, suffix): `("0.4318*", "")`, `("3*", "/2")`.
fn factor_parts(c: Rational) -> (String, String) {
    if c.is_integer() {
        return if c.is_one() {
            (String::new(), String::new())
        } else {
            (format!("{}*", c.numerator()), String::new())
        };
    }
    if c.denominator() % 5 == 0 {
        if let Some(text) = c.to_decimal() {
            return (format!("{text}*"), String::new());
        }
    }
    let prefix = if c.numerator() == 1 {
        String::new()
    } else {
        format!("{}*", c.numerator())
    };
    (prefix, format!("/{}", c.denominator()))
}

/// A standalone positive constant: `3`, `0.35`, `1/2`.
fn constant_text(c: Rational) -> String {
    if c.is_integer() {
        return c.numerator().to_string();
    }
    if c.denominator() % 5 == 0 {
        if let Some(text) = c.to_decimal() {
            return text;
        }
    }
    format!("{}/{}", c.numerator(), c.denominator())
}

/// A positive constant angle as written: a decimal where exact (`1.528096327`), else a
/// fraction (`1/3`).
fn constant_text_exact(c: Rational) -> String {
    c.to_decimal()
        .unwrap_or_else(|| format!("{}/{}", c.numerator(), c.denominator()))
}

/// `|c|·m` inside a polynomial, without its sign.
fn poly_term(c: Rational, m: &Monomial) -> String {
    let c = c.abs();
    if m.is_one() {
        return constant_text(c);
    }
    let (prefix, suffix) = factor_parts(c);
    format!("{prefix}{}{suffix}", render_monomial(m))
}

/// The content worth pulling out of a polynomial's coefficients: integers and plain
/// fractions are pulled (`(a + 3*b)/2`), a decimal only when every coefficient has the
/// same size (`0.2159*(q1_dot - q2_dot)`), never `0.0001*(203*a + 4318*b)`.
fn pulled_content(coefficients: &[Rational]) -> Rational {
    let Some(c) = content(coefficients) else {
        return Rational::ONE;
    };
    let same_size = coefficients.windows(2).all(|w| w[0].abs() == w[1].abs());
    if c.is_integer() || c.denominator() % 5 != 0 || same_size {
        c
    } else {
        Rational::ONE
    }
}

/// Whether a symbol is a rate (`q_dot`, `q_ddot`): rates are kept apart from lengths
/// and coordinates when a polynomial is laid out.
fn is_rate(s: Symbol) -> bool {
    TimeDependence::split_derivative(s.name()).1 > 0
}

/// The rate part and the rest of a monomial.
fn split_rates(m: &Monomial) -> (Monomial, Monomial) {
    let (mut rates, mut rest) = (Monomial::one(), Monomial::one());
    for &(s, e) in m.factors() {
        let single = Monomial::from_sorted(vec![(s, e)]);
        let target = if is_rate(s) { &mut rates } else { &mut rest };
        // Disjoint symbols: the product only appends.
        if let Ok(p) = target.checked_mul(&single) {
            *target = p;
        }
    }
    (rates, rest)
}

/// Graded lexicographic order: lower degree first; then, at the first symbol (by name)
/// whose exponents differ, the higher exponent first (`a^2 + 2*a*b + b^2`).
fn by_degree(a: &Monomial, b: &Monomial) -> std::cmp::Ordering {
    use std::cmp::Ordering;
    a.degree().cmp(&b.degree()).then_with(|| {
        let (x, y) = (a.factors(), b.factors());
        let (mut i, mut j) = (0, 0);
        while i < x.len() && j < y.len() {
            match x[i].0.cmp(&y[j].0) {
                Ordering::Less => return Ordering::Less,
                Ordering::Greater => return Ordering::Greater,
                Ordering::Equal => match y[j].1.cmp(&x[i].1) {
                    Ordering::Equal => {
                        i += 1;
                        j += 1;
                    }
                    other => return other,
                },
            }
        }
        // Same degree and one is a prefix of the other: they are equal.
        (x.len() - i).cmp(&(y.len() - j)).reverse()
    })
}

/// A polynomial laid out as a signed sum.
struct Sum {
    /// The terms' texts with their signs; the first term's sign is `negative`.
    terms: Vec<(bool, String)>,
}

impl Sum {
    fn is_negative(&self) -> bool {
        self.terms.first().is_some_and(|(n, _)| *n)
    }

    /// The text with the first term's sign flipped when `pull` (and it is negative).
    fn text(&self, pull: bool) -> String {
        let flip = pull && self.is_negative();
        let mut out = String::new();
        for (i, (negative, text)) in self.terms.iter().enumerate() {
            let negative = *negative != flip;
            match (i, negative) {
                (0, true) => out.push('-'),
                (0, false) => {}
                (_, true) => out.push_str(" - "),
                (_, false) => out.push_str(" + "),
            }
            out.push_str(text);
        }
        out
    }
}

/// Lays out Σ c·m: by rate part (degree, then names), each rate monomial with the
/// polynomial that multiplies it (`eta34_ddot - (d4 + eta34)*phi12_dot^2`); when every
/// rate monomial has the same polynomial, as one product
/// (`(l2 + l3)*(phi2_dot + phi3_dot)`).
fn layout(poly: &[(Rational, Monomial)]) -> Sum {
    let mut classes: Vec<(Monomial, Vec<(Rational, Monomial)>)> = Vec::new();
    for (c, m) in poly {
        let (rates, rest) = split_rates(m);
        match classes.iter_mut().find(|(r, _)| *r == rates) {
            Some((_, q)) => q.push((*c, rest)),
            None => classes.push((rates, vec![(*c, rest)])),
        }
    }
    classes.sort_by(|a, b| by_degree(&a.0, &b.0));
    for (_, q) in &mut classes {
        q.sort_by(|a, b| by_degree(&a.1, &b.1));
    }
    if classes.len() == 1 {
        let mut terms: Vec<(Rational, Monomial)> = poly.to_vec();
        terms.sort_by(|a, b| by_degree(&a.1, &b.1));
        return Sum {
            terms: terms
                .iter()
                .map(|(c, m)| (c.is_negative(), poly_term(*c, m)))
                .collect(),
        };
    }
    if let Some(sum) = proportional(&classes) {
        return sum;
    }
    let mut terms = Vec::with_capacity(classes.len());
    for (rates, q) in &classes {
        if let [(c, rest)] = q.as_slice() {
            let m = rest.checked_mul(rates).unwrap_or_else(|_| rest.clone());
            terms.push((c.is_negative(), poly_term(*c, &m)));
            continue;
        }
        let (inner, (prefix, suffix)) = with_content_pulled(q.iter().map(|(c, m)| (*c, m)));
        let rate_text = if rates.is_one() {
            String::new()
        } else {
            format!("*{}", render_monomial(rates))
        };
        terms.push((
            inner.is_negative(),
            format!("{prefix}({}){rate_text}{suffix}", inner.text(true)),
        ));
    }
    Sum { terms }
}

/// Σ c·m with the content k of the coefficients pulled out: the sum of (c/k)·m, and
/// k's text before and after it (`2*(…)`, `(…)/3`).
fn with_content_pulled<'m>(
    terms: impl Iterator<Item = (Rational, &'m Monomial)> + Clone,
) -> (Sum, (String, String)) {
    let coefficients: Vec<Rational> = terms.clone().map(|(c, _)| c).collect();
    let k = pulled_content(&coefficients);
    let sum = Sum {
        terms: terms
            .map(|(c, m)| {
                let c = c.checked_div(k).unwrap_or(c);
                (c.is_negative(), poly_term(c, m))
            })
            .collect(),
    };
    (sum, factor_parts(k))
}

/// `(Q)*(Σ k_T·T)` when every rate class has a multiple of the same polynomial Q of two
/// or more terms.
fn proportional(classes: &[(Monomial, Vec<(Rational, Monomial)>)]) -> Option<Sum> {
    let (_, first) = classes.first()?;
    if first.len() < 2 {
        return None;
    }
    let lead = first[0].0;
    let shape: Vec<(Rational, &Monomial)> = first
        .iter()
        .map(|(c, m)| Some((c.checked_div(lead).ok()?, m)))
        .collect::<Option<_>>()?;
    let mut factors = Vec::with_capacity(classes.len());
    for (rates, q) in classes {
        // This class is k·(Σ s·m) with k its leading coefficient.
        let k = q.first()?.0;
        if q.len() != shape.len() {
            return None;
        }
        for ((c, m), (s, sm)) in q.iter().zip(&shape) {
            if m != *sm || c.checked_div(k).ok()? != *s {
                return None;
            }
        }
        factors.push((k, rates));
    }
    // Σ c·m = (Σ s·m)·(Σ k·rates), with the first s equal to 1.
    let q_sum = Sum {
        terms: shape
            .iter()
            .map(|(c, m)| (c.is_negative(), poly_term(*c, m)))
            .collect(),
    };
    let (r_sum, (prefix, suffix)) = with_content_pulled(factors.iter().map(|(c, m)| (*c, *m)));
    Some(Sum {
        terms: vec![(
            r_sum.is_negative(),
            format!(
                "{prefix}({})*({}){suffix}",
                q_sum.text(false),
                r_sum.text(true)
            ),
        )],
    })
}

/// One group as (negative, text without the sign).
fn render_group(g: &TrigGroup<'_>) -> (bool, String) {
    let common = g
        .terms
        .iter()
        .skip(1)
        .fold(g.terms[0].1.clone(), |acc, (_, m)| acc.gcd(m));
    let coefficients: Vec<Rational> = g.terms.iter().map(|(c, _)| *c).collect();
    let content = pulled_content(&coefficients);
    let poly: Vec<(Rational, Monomial)> = g
        .terms
        .iter()
        .map(|(c, m)| {
            let reduced = c.checked_div(content).unwrap_or(*c);
            (
                reduced,
                m.exact_div(&common).unwrap_or_else(|| (*m).clone()),
            )
        })
        .collect();
    let (prefix, suffix) = factor_parts(content);
    let sum = layout(&poly);
    let plain = g.frequency.is_zero() && common.is_one() && prefix.is_empty() && suffix.is_empty();
    if plain {
        // A bare polynomial (always the first group): no parentheses, no sign pulled.
        return (false, sum.text(false));
    }
    let negative = sum.is_negative();
    // Lengths and coordinates of the common factor first, then the polynomial, then the
    // rates: `l2*(phi1_dot + phi2_dot)*sin(...)`, `(d4 + eta34)*phi12_dot*sin(...)`.
    let (common_rates, common_rest) = split_rates(&common);
    let mut factors: Vec<String> = Vec::new();
    if !common_rest.is_one() {
        factors.push(render_monomial(&common_rest));
    }
    let polynomial_is_one = poly.len() == 1 && poly[0].0.abs().is_one() && poly[0].1.is_one();
    if sum.terms.len() > 1 {
        factors.push(format!("({})", sum.text(true)));
    } else if !polynomial_is_one {
        factors.push(sum.text(true));
    }
    if !common_rates.is_one() {
        factors.push(render_monomial(&common_rates));
    }
    if !g.frequency.is_zero() {
        factors.push(format!(
            "{}({})",
            g.trig.name(),
            render_frequency(g.frequency)
        ));
    }
    let text = if factors.is_empty() {
        // A constant: the content is its absolute value.
        constant_text(content)
    } else {
        format!("{prefix}{}{suffix}", factors.join("*"))
    };
    (negative, text)
}

/// The form as text in the input syntax; `parse` and [`Form::from_expr`] give the same
/// form back.
///
/// The layout is deterministic: groups by trig factor in canonical order
/// ([`Form::trig_groups`]); in each group the common monomial, the rational content and
/// the sign are pulled out, written as rational factor, common lengths and coordinates,
/// polynomial, common rates, trig factor (`-(d4 + eta34)*phi12_dot*sin(phi12)`);
/// inside the parentheses the terms are grouped by their rates (`q_dot`, `q_ddot`), by
/// degree then names (`eta34_ddot - (d4 + eta34)*phi12_dot^2`), or written as one
/// product when every rate has the same polynomial (`(l2 + l3)*(phi2_dot + phi3_dot)`).
/// Rational factors are decimals when exact with a factor 5 in the denominator
/// (`0.4318*`), else integer fractions (`l2*cos(q1 - q2)/2`).
///
/// # Examples
/// ```
/// use chainlab::expr::parse;
/// use chainlab::symbolic::{render, Form};
/// let f = Form::from_expr(&parse("(cos(q1)*cos(q2) - sin(q1)*sin(q2))*l3 + cos(q1)*cos(q2)*l2 - sin(q1)*sin(q2)*l2")?)?;
/// assert_eq!(render(&f), "(l2 + l3)*cos(q1 + q2)");
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[must_use]
pub fn render(form: &Form) -> String {
    let mut out = String::new();
    for (i, g) in form.trig_groups().iter().enumerate() {
        let (negative, text) = render_group(g);
        match (i, negative) {
            (0, true) => out.push('-'),
            (0, false) => {}
            (_, true) => out.push_str(" - "),
            (_, false) => out.push_str(" + "),
        }
        out.push_str(&text);
    }
    if out.is_empty() {
        out.push('0');
    }
    out
}

/// [`render`].
impl fmt::Display for Form {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&render(self))
    }
}
