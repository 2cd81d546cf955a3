//! Angles not accumulated: the angle of member k from x1 is the sum of the joint angles
//! up to it (the SCARA's `a2*cos(q1 + q2)`), and a student who writes one of its terms
//! alone (`a2*cos(q2)`) measures the member's angle from the member before. The wrong
//! reference replaces one sum of angles by one of its terms wherever it occurs (in r_1M,
//! then differentiated, for v_1M and a_1M).

use std::collections::BTreeSet;

use crate::kinematics::Chain;
use crate::steps::StepKind;
use crate::symbolic::Key;
use crate::symbolic::{time_derivative, Form, Frequency, Symbol, SymbolicChain, SymbolicError};

/// One wrong reference: the sum `sum` replaced by its term `term`.
#[derive(Debug, Clone)]
pub(crate) struct Unsummed {
    /// The sum of angles, as in the reference.
    pub sum: Frequency,
    /// The term used alone.
    pub term: Symbol,
    /// The member whose angle the sum is (2 for the first joint's, …).
    pub member: usize,
    /// The wrong entry.
    pub wrong: Form,
}

/// The form with every trig factor of angle `from` given the angle `to`.
fn replaced(form: &Form, from: &Frequency, to: &Frequency) -> Result<Form, SymbolicError> {
    let raw = form
        .raw_terms()
        .iter()
        .map(|(k, c)| {
            let frequency = if k.frequency == *from {
                to.clone()
            } else {
                k.frequency.clone()
            };
            (
                Key {
                    frequency,
                    trig: k.trig,
                    monomial: k.monomial.clone(),
                },
                *c,
            )
        })
        .collect();
    Form::from_raw(raw)
}

/// The member a joint moves: member i + 2 for a joint in T_i+1,i+2 (0-based transform i).
fn member_of(chain: &Chain, joint: Symbol) -> Option<usize> {
    chain
        .transforms()
        .iter()
        .position(|t| {
            t.operations
                .iter()
                .any(|op| op.arg.symbols().iter().any(|(n, _)| *n == joint.name()))
        })
        .map(|i| i + 2)
}

/// The wrong references of the entry `reference` of a step of `kind` (for v_1M and
/// a_1M, built from r_1M's entry `row`).
pub(crate) fn unsummed(
    chain: &Chain,
    symbolic: &SymbolicChain,
    kind: StepKind,
    reference: &Form,
    row: Option<usize>,
) -> Vec<Unsummed> {
    let order = match kind {
        StepKind::Velocity => 1,
        StepKind::Acceleration => 2,
        _ => 0,
    };
    let base = match (order, row) {
        (0, _) => Some(reference),
        (_, Some(row)) => symbolic.r_1m().entries().get(row),
        _ => None,
    };
    let Some(base) = base else {
        return Vec::new();
    };
    let joints: BTreeSet<&str> = chain.joints().iter().map(|j| j.name.as_str()).collect();
    let sums: BTreeSet<Frequency> = base
        .terms()
        .map(|t| t.frequency.clone())
        .filter(|f| {
            f.components().len() >= 2
                && f.components()
                    .iter()
                    .all(|(s, k)| k.is_one() && joints.contains(s.name()))
        })
        .collect();
    let mut out = Vec::new();
    for sum in sums {
        let Some(member) = sum
            .components()
            .iter()
            .map(|&(s, _)| member_of(chain, s))
            .collect::<Option<Vec<_>>>()
            .and_then(|m| m.into_iter().max())
        else {
            continue;
        };
        for &(term, _) in sum.components() {
            let to = Frequency::symbol(term);
            let time = symbolic.time_dependence();
            let wrong = replaced(base, &sum, &to)
                .and_then(|f| (0..order).try_fold(f, |f, _| time_derivative(&f, time)));
            if let Some(wrong) = wrong.ok().filter(|w| w != reference) {
                out.push(Unsummed {
                    sum: sum.clone(),
                    term,
                    member,
                    wrong,
                });
            }
        }
    }
    out
}
