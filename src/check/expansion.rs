//! Forms multiplied out the way the paper writes them (eq. 7, Fig. 3): products of sines
//! and cosines of single angles, `cos(q1)*cos(q2)*l2 - sin(q1)*sin(q2)*l2`, instead of
//! the canonical `l2*cos(q1 + q2)`. A student leaves out or adds a term of *this*
//! expansion, so that is where a missing term is looked for.
//!
//! The expansion uses cos(a ± b) = cos a cos b ∓ sin a sin b (and its sine), computed as
//! the real and imaginary parts of Π (cos θ + i sin θ)^k. It is linear, so the expansion
//! of a difference is the difference of the expansions; it is not reduced by
//! sin² + cos² = 1, so it is used only to *propose* a term, and every claim is then
//! verified on canonical forms.

use std::collections::BTreeMap;

use crate::symbolic::Naming;
use crate::symbolic::{render_monomial, Form, Monomial, Rational, Symbol, Trig};

/// Angles with more than this total multiplicity (`cos(3*q1 + 4*q2)` has 7) are not
/// expanded.
const MAX_MULTIPLICITY: u64 = 6;

/// Expansions with more terms than this are not made.
const MAX_EXPANDED_TERMS: usize = 512;

/// A product of sines and cosines of single symbols: (symbol, sin power, cos power),
/// sorted by symbol (so that cos θ comes before sin θ in the order of terms).
type TrigProduct = Vec<(Symbol, u32, u32)>;

/// One term's identity: its monomial and its trig product (terms are written in this
/// order: by monomial, then cosines before sines).
type Key = (Monomial, TrigProduct);

/// A form multiplied out into products of sines and cosines of single angles.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub(crate) struct Expanded {
    terms: BTreeMap<Key, Rational>,
}

/// Multiplies each product of `z` by cos θ + iσ sin θ.
fn times_unit(
    z: BTreeMap<TrigProduct, (Rational, Rational)>,
    theta: Symbol,
    sigma: Rational,
) -> Option<BTreeMap<TrigProduct, (Rational, Rational)>> {
    let mut out: BTreeMap<TrigProduct, (Rational, Rational)> = BTreeMap::new();
    let mut add = |p: TrigProduct, re: Rational, im: Rational| -> Option<()> {
        let e = out.entry(p).or_insert((Rational::ZERO, Rational::ZERO));
        e.0 = e.0.checked_add(re).ok()?;
        e.1 = e.1.checked_add(im).ok()?;
        Some(())
    };
    for (p, (re, im)) in z {
        // × cos θ
        add(bump(&p, theta, true)?, re, im)?;
        // × iσ sin θ: i(re + i·im) = −im + i·re
        add(
            bump(&p, theta, false)?,
            (-im).checked_mul(sigma).ok()?,
            re.checked_mul(sigma).ok()?,
        )?;
    }
    Some(out)
}

/// The product times cos θ (`cos = true`) or sin θ.
fn bump(p: &TrigProduct, theta: Symbol, cos: bool) -> Option<TrigProduct> {
    let mut q = p.clone();
    match q.binary_search_by(|x| x.0.cmp(&theta)) {
        Ok(i) => {
            let slot = if cos { &mut q[i].2 } else { &mut q[i].1 };
            *slot = slot.checked_add(1)?;
        }
        Err(i) => q.insert(i, (theta, u32::from(!cos), u32::from(cos))),
    }
    Some(q)
}

impl Expanded {
    /// The expansion of `form`, or `None` when an angle has a non-integer coefficient
    /// (`cos(q/2)`), a large multiplicity, or the expansion would be large.
    pub(crate) fn of(form: &Form) -> Option<Self> {
        let mut terms: BTreeMap<Key, Rational> = BTreeMap::new();
        for term in form.terms() {
            let mut z: BTreeMap<TrigProduct, (Rational, Rational)> = BTreeMap::new();
            z.insert(Vec::new(), (Rational::ONE, Rational::ZERO));
            let mut multiplicity = 0u64;
            for &(s, k) in term.frequency.components() {
                if !k.is_integer() {
                    return None;
                }
                let n = k.numerator().unsigned_abs();
                multiplicity = multiplicity.saturating_add(u64::try_from(n).ok()?);
                if multiplicity > MAX_MULTIPLICITY {
                    return None;
                }
                let sigma = if k.is_negative() {
                    Rational::MINUS_ONE
                } else {
                    Rational::ONE
                };
                for _ in 0..n {
                    z = times_unit(z, s, sigma)?;
                }
            }
            for (p, (re, im)) in z {
                let part = match term.trig {
                    Trig::Cos => re,
                    Trig::Sin => im,
                };
                if part.is_zero() {
                    continue;
                }
                let c = part.checked_mul(term.coefficient).ok()?;
                let slot = terms
                    .entry((term.monomial.clone(), p))
                    .or_insert(Rational::ZERO);
                *slot = slot.checked_add(c).ok()?;
            }
            terms.retain(|_, c| !c.is_zero());
            if terms.len() > MAX_EXPANDED_TERMS {
                return None;
            }
        }
        Some(Self { terms })
    }

    /// The number of terms.
    pub(crate) fn len(&self) -> usize {
        self.terms.len()
    }

    /// Whether every term of `self` is a term of `whole`, with the same coefficient.
    pub(crate) fn is_part_of(&self, whole: &Self) -> bool {
        self.terms
            .iter()
            .all(|(k, c)| whole.terms.get(k) == Some(c))
    }

    /// Whether `self` is part of `whole` or, for a single term, a share of one of its
    /// terms (same key, same sign, no larger coefficient).
    pub(crate) fn is_share_of(&self, whole: &Self) -> bool {
        if self.is_part_of(whole) {
            return true;
        }
        let mut it = self.terms.iter();
        let (Some((k, c)), None) = (it.next(), it.next()) else {
            return false;
        };
        whole
            .terms
            .get(k)
            .is_some_and(|d| d.is_negative() == c.is_negative() && c.abs() <= d.abs())
    }

    /// The terms with their coefficients, each as its own expansion.
    pub(crate) fn single_terms(&self) -> impl Iterator<Item = Self> + '_ {
        self.terms.iter().map(|(k, c)| {
            let mut terms = BTreeMap::new();
            terms.insert(k.clone(), *c);
            Self { terms }
        })
    }

    /// The expansion times a rational.
    pub(crate) fn scaled(&self, c: Rational) -> Option<Self> {
        let mut terms = BTreeMap::new();
        for (k, x) in &self.terms {
            let y = x.checked_mul(c).ok()?;
            if !y.is_zero() {
                terms.insert(k.clone(), y);
            }
        }
        Some(Self { terms })
    }

    /// As text in the input syntax, symbols in the student's names:
    /// `-l2*sin(q1)*sin(q2) + l3*cos(q1)`.
    pub(crate) fn render(&self, naming: &Naming) -> String {
        let mut out = String::new();
        for (i, ((monomial, trig), c)) in self.terms.iter().enumerate() {
            let mut factors = Vec::new();
            let m = render_monomial(monomial);
            if !m.is_empty() {
                factors.push(rename_text(&m, monomial, naming));
            }
            for &(s, sin, cos) in trig {
                let name = naming.display(s.name());
                for (f, e) in [("cos", cos), ("sin", sin)] {
                    match e {
                        0 => {}
                        1 => factors.push(format!("{f}({name})")),
                        _ => factors.push(format!("{f}({name})^{e}")),
                    }
                }
            }
            let negative = c.is_negative();
            match (i, negative) {
                (0, true) => out.push('-'),
                (0, false) => {}
                (_, true) => out.push_str(" - "),
                (_, false) => out.push_str(" + "),
            }
            let a = c.abs();
            let body = factors.join("*");
            match (a.is_one(), body.is_empty()) {
                (true, false) => out.push_str(&body),
                (_, true) => out.push_str(&a.to_string()),
                (false, false) => out.push_str(&format!("{a}*{body}")),
            }
        }
        if out.is_empty() {
            out.push('0');
        }
        out
    }
}

/// A rendered monomial with its symbols in the student's names.
fn rename_text(rendered: &str, monomial: &Monomial, naming: &Naming) -> String {
    if naming.is_identity() {
        return rendered.to_string();
    }
    let mut parts = Vec::new();
    for &(s, e) in monomial.factors() {
        let name = naming.display(s.name());
        parts.push(if e > 1 {
            format!("{name}^{e}")
        } else {
            name.into_owned()
        });
    }
    parts.join("*")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::symbolic::testing::form;

    #[test]
    fn the_paper_writes_products_of_single_angles() {
        let e = Expanded::of(&form("(l2 + l3)*cos(phi2 + phi3)")).unwrap();
        assert_eq!(e.len(), 4);
        assert_eq!(
            e.render(&Naming::names()),
            "l2*cos(phi2)*cos(phi3) - l2*sin(phi2)*sin(phi3) + l3*cos(phi2)*cos(phi3) - l3*sin(phi2)*sin(phi3)"
        );
        // The rendering reads back as the same function.
        assert_eq!(
            form(&e.render(&Naming::names())),
            form("(l2 + l3)*cos(phi2 + phi3)")
        );
        let d = Expanded::of(&form("sin(2*a - b)/2 + 3")).unwrap();
        assert_eq!(
            form(&d.render(&Naming::names())),
            form("sin(2*a - b)/2 + 3")
        );
        assert!(Expanded::of(&form("cos(a/2)")).is_none());
        assert!(Expanded::of(&form("cos(7*a)")).is_none());
    }
}
