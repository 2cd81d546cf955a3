//! Diagnosing a wrong answer: everything certain about one wrong entry (each found by
//! a wrong reference it equals) and about the whole matrix or vector.

use super::accumulated;
use super::alternatives::{Mistake, Value};
use super::answer::Position;
use super::checker::{Checker, Context};
use super::degrees;
use super::diagnosis::{Diagnosis, StepDiagnosis};
use super::differentiation::{self, Slips};
use super::read::Read;
use super::rotation;
use super::rounded;
use super::verdict::EntryVerdict;
use crate::steps::Shape;
use crate::symbolic::Form;

impl Checker<'_> {
    /// Everything certain about a wrong entry `read` at `p`, whose reference is `r`.
    pub(super) fn diagnose(
        &self,
        p: Position,
        read: &Read,
        r: &Form,
        cx: &Context<'_>,
        alt_hits: &[bool],
    ) -> Vec<Diagnosis> {
        let mut out: Vec<Diagnosis> = Vec::new();
        let push = |out: &mut Vec<Diagnosis>, d: Diagnosis| {
            if !out.contains(&d) {
                out.push(d);
            }
        };

        if let Some((fixed, conversions)) = degrees::in_radians(&read.expr) {
            if self.matches(&Read::new(fixed), r) {
                push(&mut out, Diagnosis::Degrees { conversions });
            }
        }

        if let Some((fixed, factors)) = degrees::without_conversions(&read.expr) {
            if self.matches(&Read::new(fixed), r) {
                push(&mut out, Diagnosis::RadiansAlready { factors });
            }
        }

        if let Some((fixed, roundings)) = rounded::exact_roots(&read.expr) {
            if self.matches(&Read::new(fixed), r) {
                push(&mut out, Diagnosis::Rounded { roundings });
            }
        }

        if !r.is_zero() && self.matches(read, &r.negated()) {
            push(&mut out, Diagnosis::SignReversed);
        }

        self.swaps(p, read, r, cx, &mut out);

        // Said after the members' angles left unsummed, and only without one.
        let mut within = Vec::new();
        for (alt, _) in cx.alts.iter().zip(alt_hits).filter(|(_, &hit)| hit) {
            let d = match &alt.mistake {
                Mistake::ReversedOrder(product) => Diagnosis::ReversedOrder {
                    product: product.clone(),
                },
                Mistake::ReversedWithin(product) => {
                    within.push(Diagnosis::ReversedOrder {
                        product: product.clone(),
                    });
                    continue;
                }
                Mistake::AngleReversed(angles) => Diagnosis::AngleReversed {
                    angles: angles.clone(),
                },
                Mistake::FactorMissing(product, missing) => Diagnosis::FactorMissing {
                    product: product.clone(),
                    missing: missing.clone(),
                },
            };
            push(&mut out, d);
        }

        // Degrees or rounded roots explain the whole entry: its terms in those wrong
        // constants (`-sin(q1 - 90)/2`) would only confuse.
        let explained = out
            .iter()
            .any(|d| matches!(d, Diagnosis::Degrees { .. } | Diagnosis::Rounded { .. }));
        let mut terms = Vec::new();
        match &read.form {
            _ if explained => {}
            Ok(s) => {
                self.exact_terms(s, r, &mut terms);
                self.factors(s, r, &mut terms);
            }
            Err(_) => self.numeric_terms(read, r, &mut terms),
        }
        for d in terms {
            push(&mut out, d);
        }

        let row = match p {
            Position::Vector(row) => Some(row),
            Position::Matrix(..) => None,
        };
        // A wrong product explains more than one angle left unsummed.
        let product = out.iter().any(|d| {
            matches!(
                d,
                Diagnosis::ReversedOrder { .. } | Diagnosis::FactorMissing { .. }
            )
        });
        if r.as_constant().is_none() && !product {
            for u in accumulated::unsummed(self.chain, self.symbolic, cx.kind, r, row) {
                if self.matches(read, &u.wrong) {
                    let sum = u
                        .sum
                        .components()
                        .iter()
                        .map(|(s, _)| self.naming.display(s.name()))
                        .collect::<Vec<_>>()
                        .join(" + ");
                    push(
                        &mut out,
                        Diagnosis::NotAccumulated {
                            term: self.naming.display(u.term.name()).into_owned(),
                            member: u.member,
                            sum,
                        },
                    );
                    break;
                }
            }
        }

        if !out
            .iter()
            .any(|d| matches!(d, Diagnosis::NotAccumulated { .. }))
        {
            for d in within {
                push(&mut out, d);
            }
        }

        if let Some(swapped) = degrees::sin_cos_swapped(&read.expr) {
            if self.matches(&Read::new(swapped), r) {
                push(&mut out, Diagnosis::SinCosSwapped);
            }
        }
        out
    }

    /// A form in the student's names, read back exactly, in parentheses if it is a sum
    /// and `parenthesised`.
    pub(super) fn named(&self, form: &Form, parenthesised: bool) -> Option<String> {
        let text = self
            .render_for_student(form)
            .and_then(|t| self.verified(t, form))?;
        Some(if parenthesised && form.len() > 1 {
            format!("({text})")
        } else {
            text
        })
    }

    /// The slips in differentiating that give the wrong entry `read` of v_1M or a_1M
    /// (the first of equal wrong references); a named missing product-rule term replaces
    /// the plain "missing" that says the same.
    pub(super) fn slipped(&self, read: &Read, slips: &Slips, out: &mut Vec<Diagnosis>) {
        let time = self.symbolic.time_dependence();
        let mut found = false;
        for (slip, wrong) in &slips.entries {
            if wrong.as_constant().is_some() || !self.matches(read, wrong) {
                continue;
            }
            let named = differentiation::diagnoses(
                slip,
                wrong,
                slips,
                time,
                &|f, p| self.named(f, p),
                &|s| self.naming.display(s).into_owned(),
            );
            for d in named.into_iter().flatten() {
                if !out.contains(&d) {
                    out.push(d);
                    found = true;
                }
            }
            break;
        }
        if found
            && out
                .iter()
                .any(|d| matches!(d, Diagnosis::ProductTermMissing { .. }))
        {
            out.retain(|d| !matches!(d, Diagnosis::Missing { .. }));
        }
    }

    /// The entry is another position's reference entry (not a constant: a 0 or a 1
    /// would match everywhere), swapped with it when the student's entry there is this
    /// one's.
    pub(super) fn swaps(
        &self,
        p: Position,
        read: &Read,
        r: &Form,
        cx: &Context<'_>,
        out: &mut Vec<Diagnosis>,
    ) {
        let mut hits = Vec::new();
        for q in Position::all(p_shape(p)) {
            let Some(rq) = cx.reference.get(q) else {
                continue;
            };
            if q == p || rq == r || rq.as_constant().is_some() {
                continue;
            }
            if self.matches(read, rq) {
                hits.push(q);
            }
        }
        let mut mutual = false;
        for &q in &hits {
            if cx.read_at(q).is_some_and(|other| self.matches(other, r)) {
                out.push(Diagnosis::Swapped { other: q });
                mutual = true;
            }
        }
        if let ([q], false) = (hits.as_slice(), mutual) {
            out.push(Diagnosis::BelongsAt { other: *q });
        }
    }

    /// Findings about the whole answer.
    pub(super) fn whole(
        &self,
        cx: &Context<'_>,
        verdicts: &[EntryVerdict],
        supported: &[bool],
    ) -> Vec<StepDiagnosis> {
        let mut out = Vec::new();
        let shape = match cx.reference {
            Value::Matrix(_) => Shape::Matrix,
            Value::Vector(_) => Shape::Vector,
        };
        let mut within = Vec::new();
        for (alt, _) in cx.alts.iter().zip(supported).filter(|(_, &s)| s) {
            out.push(match &alt.mistake {
                Mistake::ReversedOrder(product) => StepDiagnosis::ReversedOrder {
                    product: product.clone(),
                },
                Mistake::ReversedWithin(product) => {
                    within.push(StepDiagnosis::ReversedOrder {
                        product: product.clone(),
                    });
                    continue;
                }
                Mistake::AngleReversed(angles) => StepDiagnosis::AngleReversed {
                    angles: angles.clone(),
                    shape,
                },
                Mistake::FactorMissing(product, missing) => StepDiagnosis::FactorMissing {
                    product: product.clone(),
                    missing: missing.clone(),
                },
            });
        }
        let verdict_at = |p: Position| {
            cx.given
                .iter()
                .position(|(q, _)| *q == p)
                .and_then(|i| verdicts.get(i))
        };
        out.extend(
            throughout(verdicts)
                .into_iter()
                .map(StepDiagnosis::Throughout),
        );
        // As for an entry: not beside a member's angle left unsummed throughout.
        if !out.iter().any(|d| {
            matches!(
                d,
                StepDiagnosis::Throughout(Diagnosis::NotAccumulated { .. })
            )
        }) {
            out.extend(within);
        }
        match cx.reference {
            Value::Matrix(m) => {
                let block: Vec<Position> = (0..9).map(|i| Position::Matrix(i / 3, i % 3)).collect();
                let block_wrong = block
                    .iter()
                    .any(|&p| verdict_at(p).is_some_and(EntryVerdict::is_wrong));
                if block_wrong {
                    let symmetric = block.iter().all(|&p| {
                        let (i, j) = (p.row(), p.column().unwrap_or(0));
                        m.get(i, j) == m.get(j, i)
                    });
                    let transposed = !symmetric
                        && block.iter().all(|&p| {
                            let (i, j) = (p.row(), p.column().unwrap_or(0));
                            let (Some(rij), Some(rji)) = (m.get(i, j), m.get(j, i)) else {
                                return false;
                            };
                            match (verdict_at(p), cx.read_at(p)) {
                                (Some(EntryVerdict::Correct { .. }), _) => rij == rji,
                                (Some(EntryVerdict::Wrong { .. }), Some(read)) => {
                                    self.matches(read, rji)
                                }
                                _ => false,
                            }
                        });
                    if transposed {
                        out.push(StepDiagnosis::RotationTransposed);
                    }
                    let forms: Option<Vec<&Form>> = block
                        .iter()
                        .map(|&p| cx.read_at(p).and_then(|r| r.form.as_ref().ok()))
                        .collect();
                    if let Some(f) = forms.filter(|f| f.len() == 9) {
                        let rows: [[&Form; 3]; 3] =
                            std::array::from_fn(|i| std::array::from_fn(|j| f[3 * i + j]));
                        if let Some(d) = rotation::problem(&rows) {
                            out.push(d);
                        }
                    }
                }
                let homogeneous = (0..4).all(|c| {
                    let expected = if c == 3 { Form::one() } else { Form::zero() };
                    m.get(3, c) == Some(&expected)
                });
                if homogeneous
                    && (0..4).any(|c| {
                        verdict_at(Position::Matrix(3, c)).is_some_and(EntryVerdict::is_wrong)
                    })
                {
                    out.push(StepDiagnosis::LastRow);
                }
            }
            Value::Vector(v) => {
                let w = v.entries()[3].as_constant();
                let expected = match w {
                    Some(c) if c.is_one() => Some(1),
                    Some(c) if c.is_zero() => Some(0),
                    _ => None,
                };
                if let (Some(expected), Some(true)) = (
                    expected,
                    verdict_at(Position::Vector(3)).map(EntryVerdict::is_wrong),
                ) {
                    out.push(StepDiagnosis::LastEntry { expected });
                }
            }
        }
        out
    }
}

/// The slips in differentiating that every wrong entry has, when two or more are wrong
/// and none is unreadable: a mistake made throughout the vector.
fn throughout(verdicts: &[EntryVerdict]) -> Vec<Diagnosis> {
    let is_slip = |d: &Diagnosis| {
        matches!(
            d,
            Diagnosis::ChainFactorMissing { .. }
                | Diagnosis::DerivativeSign { .. }
                | Diagnosis::NotDifferentiated { .. }
                | Diagnosis::VelocityForAcceleration
                | Diagnosis::NotSquared { .. }
                | Diagnosis::SumOfSquares { .. }
                | Diagnosis::RatesConstant { .. }
        )
    };
    let wrong: Vec<&[Diagnosis]> = verdicts
        .iter()
        .filter(|v| v.is_wrong())
        .map(EntryVerdict::diagnoses)
        .collect();
    if wrong.len() < 2
        || verdicts
            .iter()
            .any(|v| matches!(v, EntryVerdict::Unreadable { .. }))
    {
        return Vec::new();
    }
    wrong[0]
        .iter()
        .filter(|d| is_slip(d) && wrong[1..].iter().all(|w| w.contains(d)))
        .cloned()
        .collect()
}

fn p_shape(p: Position) -> Shape {
    match p {
        Position::Vector(_) => Shape::Vector,
        Position::Matrix(..) => Shape::Matrix,
    }
}
