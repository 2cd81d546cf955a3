//! Term-level diagnoses of a wrong entry: a term missing or extra, a term's sign
//! reversed, a factor missing or extra. Each candidate is found on the canonical form or
//! on the form multiplied out as the paper writes it ([`Expanded`]), and every named
//! term is read back and compared exactly before it is said.

use std::collections::BTreeSet;

use super::checker::Checker;
use super::diagnosis::Diagnosis;
use super::expansion::Expanded;
use super::read::Read;
use crate::expr::parse;
use crate::symbolic::{Form, Rational, Symbol};

/// At most this many terms are named in a missing, extra or reversed-sign diagnosis.
const MAX_NAMED_TERMS: usize = 2;

/// For entries outside the exact class, single missing terms are tried only for
/// references with at most this many terms.
const MAX_NUMERIC_TERM_TRIALS: usize = 16;

/// Forms with more canonical terms than this are not multiplied out to look for a
/// missing term (a hand derivation has fewer; the search, not a claim, is bounded).
const MAX_EXPANDED_INPUT: usize = 32;

/// Whether every term of `part` is a term of `whole` with the same coefficient.
fn is_part(part: &Form, whole: &Form) -> bool {
    let w = whole.raw_terms();
    part.raw_terms().iter().all(|(k, c)| {
        w.binary_search_by(|(x, _)| x.cmp(k))
            .is_ok_and(|i| w[i].1 == *c)
    })
}

/// Whether `part` is a term of `whole` or, for a single term, a share of one: the same
/// trig factor and monomial, a coefficient of the same sign and no larger (eq. 19 has
/// η̇φ̇·cos φ twice, and a student may leave out one of them).
fn is_share(part: &Form, whole: &Form) -> bool {
    if is_part(part, whole) {
        return true;
    }
    let [(k, c)] = part.raw_terms() else {
        return false;
    };
    let w = whole.raw_terms();
    w.binary_search_by(|(x, _)| x.cmp(k)).is_ok_and(|i| {
        let d = w[i].1;
        d.is_negative() == c.is_negative() && c.abs() <= d.abs()
    })
}

/// The symbols of a form's monomials (not those only inside sines and cosines).
fn monomial_symbols(form: &Form) -> BTreeSet<Symbol> {
    form.terms()
        .flat_map(|t| t.monomial.factors().iter().map(|&(s, _)| s))
        .collect()
}

impl Checker<'_> {
    /// Missing, extra and reversed-sign terms, exactly: reference − entry against the
    /// terms of the reference and of the entry, canonical or multiplied out.
    pub(super) fn exact_terms(&self, s: &Form, r: &Form, out: &mut Vec<Diagnosis>) {
        let Ok(d) = r.checked_sub(s) else {
            return;
        };
        let e = d.negated();
        let t = d.divided_by(Rational::from_i64(2)).ok();
        // A number for a number: "missing: 1" would say nothing the verdict does not.
        if s.as_constant().is_some() && r.as_constant().is_some() {
            return;
        }
        let small = |f: &Form| !f.is_zero() && f.len() <= MAX_NAMED_TERMS;
        let mut missing = None;
        let mut extra = None;
        let mut sign = None;
        if small(&d) && is_share(&d, r) {
            missing = self
                .render_for_student(&d)
                .and_then(|x| self.verified(x, &d));
        }
        if small(&e) && is_share(&e, s) {
            extra = self
                .render_for_student(&e)
                .and_then(|x| self.verified(x, &e));
        }
        if let Some(t) = t.as_ref().filter(|t| small(t) && *t != r && is_part(t, r)) {
            sign = self.render_for_student(t).and_then(|x| self.verified(x, t));
        }
        // The difference is multiplied out first: only if it is one or two products is
        // it worth multiplying out the reference and the entry.
        let expandable = |f: &Form| f.len() <= MAX_EXPANDED_INPUT;
        let wanted = missing.is_none() || extra.is_none() || sign.is_none();
        let pd = if wanted && expandable(&d) {
            Expanded::of(&d).filter(|pd| pd.len() > 0 && pd.len() <= MAX_NAMED_TERMS)
        } else {
            None
        };
        if let Some(pd) = pd.filter(|_| expandable(r) && expandable(s)) {
            if let (Some(pr), Some(ps)) = (Expanded::of(r), Expanded::of(s)) {
                let small = |x: &Expanded| x.len() > 0 && x.len() <= MAX_NAMED_TERMS;
                if missing.is_none() && small(&pd) && pd.is_share_of(&pr) {
                    missing = self.verified(pd.render(&self.naming), &d);
                }
                if let Some(pe) = pd.scaled(Rational::MINUS_ONE) {
                    if extra.is_none() && small(&pe) && pe.is_share_of(&ps) {
                        extra = self.verified(pe.render(&self.naming), &e);
                    }
                }
                if let (Some(pt), Some(t)) = (pd.scaled(Rational::HALF), t.as_ref()) {
                    if sign.is_none() && small(&pt) && pt.len() < pr.len() && pt.is_part_of(&pr) {
                        sign = self.verified(pt.render(&self.naming), t);
                    }
                }
            }
        }
        if let Some(terms) = missing {
            out.push(Diagnosis::Missing { terms });
        }
        if let Some(terms) = extra {
            out.push(Diagnosis::Extra { terms });
        }
        if let Some(terms) = sign {
            out.push(Diagnosis::TermSignReversed { terms });
        }
    }

    /// For an entry outside the exact class: is it the reference less one of its terms,
    /// or with one term's sign reversed? Each trial is a numeric check.
    pub(super) fn numeric_terms(&self, read: &Read, r: &Form, out: &mut Vec<Diagnosis>) {
        let mut singles: Vec<(Form, String)> = Vec::new();
        if (2..=MAX_NUMERIC_TERM_TRIALS).contains(&r.len()) {
            for (k, c) in r.raw_terms() {
                if let Ok(t) = Form::from_raw(vec![(k.clone(), *c)]) {
                    if let Some(text) = self.render_for_student(&t) {
                        singles.push((t, text));
                    }
                }
            }
        }
        if let Some(pr) =
            Expanded::of(r).filter(|p| (2..=MAX_NUMERIC_TERM_TRIALS).contains(&p.len()))
        {
            for single in pr.single_terms() {
                let text = single.render(&self.naming);
                let form = parse(&text)
                    .ok()
                    .and_then(|e| Form::from_expr(&self.naming.to_chain(&e)).ok());
                if let Some(t) = form.filter(|t| !singles.iter().any(|(u, _)| u == t)) {
                    singles.push((t, text));
                }
            }
        }
        for (t, text) in &singles {
            if r.checked_sub(t).is_ok_and(|c| self.matches(read, &c)) {
                out.push(Diagnosis::Missing {
                    terms: text.clone(),
                });
                break;
            }
        }
        for (t, text) in &singles {
            let candidate = t
                .scaled(Rational::from_i64(2))
                .and_then(|t2| r.checked_sub(&t2));
            if candidate.is_ok_and(|c| self.matches(read, &c)) {
                out.push(Diagnosis::TermSignReversed {
                    terms: text.clone(),
                });
                break;
            }
        }
    }

    /// A missing or an extra factor: entry · x = reference, or entry = reference · x,
    /// for a single symbol x.
    pub(super) fn factors(&self, s: &Form, r: &Form, out: &mut Vec<Diagnosis>) {
        // Multiplying by a symbol keeps the number of terms.
        if s.len() != r.len() || s.is_zero() {
            return;
        }
        for x in monomial_symbols(r) {
            if s.checked_mul(&Form::symbol(x)).is_ok_and(|p| p == *r) {
                out.push(Diagnosis::MissingFactor {
                    factor: self.naming.display(x.name()).into_owned(),
                });
            }
        }
        for x in monomial_symbols(s) {
            if r.checked_mul(&Form::symbol(x)).is_ok_and(|p| p == *s) {
                out.push(Diagnosis::ExtraFactor {
                    factor: self.naming.display(x.name()).into_owned(),
                });
            }
        }
    }
}
