//! Wrong references for v_1M and a_1M: what a student gets by a typical slip in
//! differentiating r_1M, built exactly from the position, term by term, so that an entry
//! equal to one of them is a certain diagnosis.
//!
//! Each term of r_1M is `M·G(φ)`: a monomial `M` (a constant, or a prismatic joint's
//! coordinate `d4 + η34`) times `G` = cos or sin of an angle φ = Σ kᵢ·qᵢ. With the rate of
//! the angle w = Σ kᵢ·q̇ᵢ and α = Σ kᵢ·q̈ᵢ, the exact derivatives are
//!
//! - v = Ṁ·G + M·w·G′ (the product rule, and the chain rule's factor w),
//! - a = M̈·G + 2·Ṁ·w·G′ + M·α·G′ + M·w²·G″, where G″ = −G (the centripetal term M·w²·G″).
//!
//! The slips: w left out (for one angle or for all), one of the product rule's terms left
//! out, the derivative of cos or sin with the wrong sign, r_1M (or v_1M) not
//! differentiated, w² written w (not squared), (a + b)² written a² + b², and the q̈ terms
//! dropped (the rates treated as constant), alone or with one of the last two.

use std::collections::BTreeSet;

use super::diagnosis::Diagnosis;
use crate::steps::StepKind;
use crate::symbolic::{
    time_derivative, Form, Frequency, Rate, SymbolicChain, SymbolicError, TimeDependence, Trig,
};

/// The rules a (possibly slipping) first derivative follows.
#[derive(Debug, Clone, Default)]
struct Rules {
    /// The angles whose chain-rule factor is left out.
    no_chain: BTreeSet<Frequency>,
    /// d/dt cos x = +ẋ·sin x.
    cos_sign: bool,
    /// d/dt sin x = −ẋ·cos x.
    sin_sign: bool,
    /// The term of the product rule from the monomial's derivative is left out.
    no_monomial: bool,
    /// The term of the product rule from the trig factor's derivative is left out.
    no_trig: bool,
}

/// What one wrong reference stands for, before it is named.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) enum Slip {
    /// The chain rule's factor of these angles left out.
    ChainFactor(Vec<Frequency>),
    /// A term of the product rule left out (the monomial's derivative or the trig's).
    ProductTerm { monomial: bool },
    /// The derivative of cos or of sin with the wrong sign.
    Sign(Trig),
    /// The derivative of both with the wrong sign.
    Signs,
    /// r_1M itself.
    Position,
    /// v_1M itself, for a_1M.
    Velocity,
    /// w written for w² in the centripetal term.
    NotSquared,
    /// (Σ kᵢq̇ᵢ)² written Σ (kᵢq̇ᵢ)².
    SumOfSquares,
    /// The q̈ terms dropped.
    RatesConstant,
}

/// The wrong references of one entry of v_1M or a_1M: each slip (or pair of slips) with
/// its entry, none equal to the reference's, in the order of preference (the first
/// slip whose entry the student's equals is the one said).
#[derive(Debug, Clone, Default)]
pub(crate) struct Slips {
    pub(crate) entries: Vec<(Vec<Slip>, Form)>,
    /// The entry of r_1M.
    pub(crate) position: Form,
    /// The reference entry.
    pub(crate) reference: Form,
}

/// The terms kᵢ·q̇ᵢ of an angle's rate (t ↦ 1, parameters ↦ 0 and left out).
fn rate_terms(f: &Frequency, time: &TimeDependence) -> Result<Vec<Form>, SymbolicError> {
    let mut terms = Vec::new();
    for &(s, k) in f.components() {
        terms.push(match time.rate(s) {
            Rate::Zero => continue,
            Rate::One => Form::constant(k),
            Rate::Symbol(ds) => Form::symbol(ds).scaled(k)?,
        });
    }
    Ok(terms)
}

/// The rate of an angle: w = Σ kᵢ·q̇ᵢ.
fn rate_of(f: &Frequency, time: &TimeDependence) -> Result<Form, SymbolicError> {
    rate_terms(f, time)?
        .iter()
        .try_fold(Form::zero(), |w, r| w.checked_add(r))
}

/// Σ (kᵢ·q̇ᵢ)², for (a + b)² written a² + b².
fn sum_of_squares(f: &Frequency, time: &TimeDependence) -> Result<Form, SymbolicError> {
    rate_terms(f, time)?
        .iter()
        .try_fold(Form::zero(), |w, r| w.checked_add(&r.checked_mul(r)?))
}

/// How many components of the angle vary with time.
fn varying(f: &Frequency, time: &TimeDependence) -> usize {
    f.components()
        .iter()
        .filter(|&&(s, _)| time.rate(s) != Rate::Zero)
        .count()
}

fn trig_form(trig: Trig, f: &Frequency) -> Result<Form, SymbolicError> {
    Form::trig(trig, f.components().to_vec())
}

/// dG/dφ with the rules' signs: cos ↦ −sin, sin ↦ cos.
fn trig_derivative(trig: Trig, f: &Frequency, rules: &Rules) -> Result<Form, SymbolicError> {
    match trig {
        Trig::Cos => {
            let s = trig_form(Trig::Sin, f)?;
            Ok(if rules.cos_sign { s } else { s.negated() })
        }
        Trig::Sin => {
            let c = trig_form(Trig::Cos, f)?;
            Ok(if rules.sin_sign { c.negated() } else { c })
        }
    }
}

/// One time derivative of `form` by `rules`.
fn derive(form: &Form, time: &TimeDependence, rules: &Rules) -> Result<Form, SymbolicError> {
    let mut out = Form::zero();
    for t in form.terms() {
        let m = Form::monomial(t.monomial.clone(), t.coefficient);
        let g = trig_form(t.trig, t.frequency)?;
        if !rules.no_monomial {
            out = out.checked_add(&time_derivative(&m, time)?.checked_mul(&g)?)?;
        }
        if !rules.no_trig && !t.frequency.is_zero() {
            let w = if rules.no_chain.contains(t.frequency) {
                Form::one()
            } else {
                rate_of(t.frequency, time)?
            };
            if !w.is_zero() {
                let dg = trig_derivative(t.trig, t.frequency, rules)?;
                out = out.checked_add(&m.checked_mul(&w)?.checked_mul(&dg)?)?;
            }
        }
    }
    Ok(out)
}

/// The centripetal terms M·w²·G″ of r's second derivative with w² replaced by `square(w)`:
/// the reference `a` minus the exact centripetal terms plus the wrong ones.
fn centripetal(
    r: &Form,
    a: &Form,
    time: &TimeDependence,
    square: &dyn Fn(&Frequency) -> Result<Option<Form>, SymbolicError>,
) -> Result<Option<Form>, SymbolicError> {
    let mut out = a.clone();
    let mut changed = false;
    for t in r.terms() {
        if t.frequency.is_zero() {
            continue;
        }
        let Some(wrong) = square(t.frequency)? else {
            continue;
        };
        let w = rate_of(t.frequency, time)?;
        let m = Form::monomial(t.monomial.clone(), t.coefficient);
        let g = trig_form(t.trig, t.frequency)?;
        // M·w²·G″ = −M·w²·G; the slip writes −M·wrong·G.
        let delta = w.checked_mul(&w)?.checked_sub(&wrong)?;
        if delta.is_zero() {
            continue;
        }
        out = out.checked_add(&m.checked_mul(&delta)?.checked_mul(&g)?)?;
        changed = true;
    }
    Ok(changed.then_some(out))
}

/// The form without its terms that hold a second (or higher) derivative of a coordinate.
fn without_accelerations(form: &Form, time: &TimeDependence) -> Option<Form> {
    let mut out = Form::zero();
    let mut dropped = false;
    for t in form.terms() {
        let second = t.monomial.factors().iter().any(|&(s, _)| {
            let (base, order) = TimeDependence::split_derivative(s.name());
            order >= 2 && time.varies(base)
        });
        if second {
            dropped = true;
            continue;
        }
        let term = Form::monomial(t.monomial.clone(), t.coefficient)
            .checked_mul(&trig_form(t.trig, t.frequency).ok()?)
            .ok()?;
        out = out.checked_add(&term).ok()?;
    }
    dropped.then_some(out)
}

/// The first-derivative slips, each with its rules.
fn first_slips(r: &Form, time: &TimeDependence) -> Vec<(Slip, Rules)> {
    let mut angles: Vec<Frequency> = r
        .terms()
        .map(|t| t.frequency.clone())
        .filter(|f| !f.is_zero() && varying(f, time) > 0)
        .collect::<BTreeSet<_>>()
        .into_iter()
        .collect();
    angles.retain(|f| {
        rate_of(f, time)
            .ok()
            .is_some_and(|w| w.as_constant().is_none())
    });
    let mut out = Vec::new();
    if !angles.is_empty() {
        out.push((
            Slip::ChainFactor(angles.clone()),
            Rules {
                no_chain: angles.iter().cloned().collect(),
                ..Rules::default()
            },
        ));
        if angles.len() > 1 {
            for f in &angles {
                out.push((
                    Slip::ChainFactor(vec![f.clone()]),
                    Rules {
                        no_chain: BTreeSet::from([f.clone()]),
                        ..Rules::default()
                    },
                ));
            }
        }
    }
    for monomial in [true, false] {
        out.push((
            Slip::ProductTerm { monomial },
            Rules {
                no_monomial: monomial,
                no_trig: !monomial,
                ..Rules::default()
            },
        ));
    }
    out.push((
        Slip::Sign(Trig::Cos),
        Rules {
            cos_sign: true,
            ..Rules::default()
        },
    ));
    out.push((
        Slip::Sign(Trig::Sin),
        Rules {
            sin_sign: true,
            ..Rules::default()
        },
    ));
    out.push((
        Slip::Signs,
        Rules {
            cos_sign: true,
            sin_sign: true,
            ..Rules::default()
        },
    ));
    out
}

/// The wrong references of entry `row` of v_1M or a_1M (`kind`); empty for other steps.
pub(crate) fn slips(symbolic: &SymbolicChain, kind: StepKind, row: usize) -> Slips {
    let mut entries = Vec::new();
    let time = symbolic.time_dependence();
    let (Some(r), Some(v), Some(a)) = (
        symbolic.r_1m().entries().get(row),
        symbolic.v_1m().entries().get(row),
        symbolic.a_1m().entries().get(row),
    ) else {
        return Slips::default();
    };
    let reference = match kind {
        StepKind::Velocity => v.clone(),
        _ => a.clone(),
    };
    let mut push = |slips: Vec<Slip>, f: Result<Form, SymbolicError>, reference: &Form| {
        if let Ok(f) = f {
            if f != *reference && !entries.iter().any(|(_, g)| *g == f) {
                entries.push((slips, f));
            }
        }
    };
    match kind {
        StepKind::Velocity => {
            push(vec![Slip::Position], Ok(r.clone()), v);
            for (slip, rules) in first_slips(r, time) {
                push(vec![slip], derive(r, time, &rules), v);
            }
        }
        StepKind::Acceleration => {
            push(vec![Slip::Velocity], Ok(v.clone()), a);
            push(vec![Slip::Position], Ok(r.clone()), a);
            let not_squared = centripetal(r, a, time, &|f| {
                if varying(f, time) == 0 {
                    return Ok(None);
                }
                rate_of(f, time).map(Some)
            });
            let sum_squares = centripetal(r, a, time, &|f| {
                if varying(f, time) < 2 {
                    return Ok(None);
                }
                sum_of_squares(f, time).map(Some)
            });
            let constant = without_accelerations(a, time);
            for (slip, f) in [
                (Slip::NotSquared, not_squared),
                (Slip::SumOfSquares, sum_squares),
            ] {
                if let Ok(Some(f)) = f {
                    if let Some(g) = without_accelerations(&f, time) {
                        push(vec![Slip::RatesConstant, slip.clone()], Ok(g), a);
                    }
                    push(vec![slip], Ok(f), a);
                }
            }
            if let Some(c) = constant {
                push(vec![Slip::RatesConstant], Ok(c), a);
            }
            for (slip, rules) in first_slips(r, time) {
                // The slip made in both differentiations, then in the second alone.
                let twice = derive(r, time, &rules).and_then(|w| derive(&w, time, &rules));
                push(vec![slip.clone()], twice, a);
                push(vec![slip], derive(v, time, &rules), a);
            }
        }
        _ => {}
    }
    Slips {
        entries,
        position: r.clone(),
        reference,
    }
}

/// The slips of one wrong reference `wrong` as diagnoses; `name` writes a form in the
/// student's names (in parentheses when it is a sum and the flag asks), `display` a
/// symbol.
pub(crate) fn diagnoses(
    slips: &[Slip],
    wrong: &Form,
    of: &Slips,
    time: &TimeDependence,
    name: &dyn Fn(&Form, bool) -> Option<String>,
    display: &dyn Fn(&str) -> String,
) -> Option<Vec<Diagnosis>> {
    let angles: Vec<&Frequency> = of
        .position
        .terms()
        .map(|t| t.frequency)
        .filter(|f| varying(f, time) > 0)
        .collect::<BTreeSet<_>>()
        .into_iter()
        .collect();
    let mut out = Vec::new();
    for slip in slips {
        out.push(match slip {
            Slip::ChainFactor(angles) => Diagnosis::ChainFactorMissing {
                factors: angles
                    .iter()
                    .map(|f| rate_of(f, time).ok().and_then(|w| name(&w, true)))
                    .collect::<Option<Vec<_>>>()?,
            },
            Slip::ProductTerm { .. } => Diagnosis::ProductTermMissing {
                terms: name(&of.reference.checked_sub(wrong).ok()?, false)?,
            },
            Slip::Sign(Trig::Cos) => Diagnosis::DerivativeSign {
                functions: vec!["cos".into()],
            },
            Slip::Sign(Trig::Sin) => Diagnosis::DerivativeSign {
                functions: vec!["sin".into()],
            },
            Slip::Signs => Diagnosis::DerivativeSign {
                functions: vec!["cos".into(), "sin".into()],
            },
            Slip::Position => Diagnosis::NotDifferentiated {
                step: "r_1M".into(),
            },
            Slip::Velocity => Diagnosis::VelocityForAcceleration,
            Slip::NotSquared => Diagnosis::NotSquared {
                factors: angles
                    .iter()
                    .map(|f| rate_of(f, time).ok().and_then(|w| name(&w, true)))
                    .collect::<Option<Vec<_>>>()?,
            },
            Slip::SumOfSquares => {
                let f = angles.iter().find(|f| varying(f, time) >= 2)?;
                let w = name(&rate_of(f, time).ok()?, true)?;
                let written = name(&sum_of_squares(f, time).ok()?, false)?;
                Diagnosis::SumOfSquares {
                    square: format!("{w}^2"),
                    written,
                }
            }
            Slip::RatesConstant => {
                let accelerations: BTreeSet<String> = of
                    .reference
                    .symbols()
                    .into_iter()
                    .filter(|s| {
                        let (base, order) = TimeDependence::split_derivative(s.name());
                        order == 2 && time.varies(base)
                    })
                    .map(|s| display(s.name()))
                    .collect();
                Diagnosis::RatesConstant {
                    accelerations: accelerations.into_iter().collect(),
                }
            }
        });
    }
    Some(out)
}

/// The exact derivatives by the rules without a slip (a cross-check of [`derive`]).
#[cfg(test)]
pub(crate) fn exact(r: &Form, time: &TimeDependence) -> Result<(Form, Form), SymbolicError> {
    let v = derive(r, time, &Rules::default())?;
    let a = derive(&v, time, &Rules::default())?;
    Ok((v, a))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::symbolic::testing::form;

    #[test]
    fn the_rules_without_a_slip_are_the_exact_derivative() {
        let time = TimeDependence::new(["q1", "q2", "e"]);
        for text in [
            "(l2 + l3)*cos(q1 + q2)",
            "(d4 + e)*sin(q1) + l*cos(2*q1 - q2)",
            "e^2*cos(q2) + 3",
        ] {
            let r = form(text);
            let (v, a) = exact(&r, &time).unwrap();
            let v0 = time_derivative(&r, &time).unwrap();
            assert_eq!(v, v0, "{text}");
            assert_eq!(a, time_derivative(&v0, &time).unwrap(), "{text}");
        }
    }

    #[test]
    fn the_chain_factor_left_out() {
        let time = TimeDependence::new(["q1", "q2"]);
        let r = form("(l2 + l3)*cos(q1 + q2)");
        let rules = Rules {
            no_chain: r.terms().map(|t| t.frequency.clone()).collect(),
            ..Rules::default()
        };
        assert_eq!(
            derive(&r, &time, &rules).unwrap(),
            form("-(l2 + l3)*sin(q1 + q2)")
        );
    }
}
