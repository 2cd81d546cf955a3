//! Which of a check's findings to say first: the most specific diagnosis of an entry, the
//! step's finding that explains an entry, the step's findings in order. The page
//! ([`crate::workbench::feedback`]) and `chainlab grade`'s text say them in this order.

use super::{Diagnosis, Position, StepCheck, StepDiagnosis};

/// How specific a diagnosis of an entry is: the lower, the more it pins down (an exact
/// relation to the right entry before terms that differ; notation before either, since
/// nothing else can be trusted until the entry reads as meant).
#[must_use]
pub fn specificity(d: &Diagnosis) -> u8 {
    match d {
        Diagnosis::UnknownSymbol { .. } => 0,
        // Right but for how it is written: values for symbols, decimals for roots, a
        // conversion of units.
        Diagnosis::Substituted(_)
        | Diagnosis::Rounded { .. }
        | Diagnosis::RadiansAlready { .. }
        | Diagnosis::Degrees { .. } => 1,
        // Another quantity handed in.
        Diagnosis::NotDifferentiated { .. } | Diagnosis::VelocityForAcceleration => 2,
        Diagnosis::SignReversed => 3,
        Diagnosis::SinCosSwapped => 4,
        Diagnosis::Swapped { .. } => 5,
        Diagnosis::BelongsAt { .. } => 6,
        Diagnosis::AngleReversed { .. } => 7,
        Diagnosis::ReversedOrder { .. } => 8,
        Diagnosis::NotAccumulated { .. } => 9,
        // A slip of the differentiation, named.
        Diagnosis::ChainFactorMissing { .. }
        | Diagnosis::DerivativeSign { .. }
        | Diagnosis::NotSquared { .. }
        | Diagnosis::SumOfSquares { .. } => 10,
        Diagnosis::RatesConstant { .. } | Diagnosis::ProductTermMissing { .. } => 11,
        Diagnosis::FactorMissing { .. } => 12,
        Diagnosis::TermSignReversed { .. } => 13,
        Diagnosis::MissingFactor { .. } | Diagnosis::ExtraFactor { .. } => 14,
        Diagnosis::Missing { .. } | Diagnosis::Extra { .. } => 15,
    }
}

/// Whether the step's finding `d` explains what is wrong at `position`: a mistake of
/// method the whole answer shows (every entry is that of the wrong product), the
/// transposed rotation block for its entries, the last row or entry for those.
#[must_use]
pub fn explains(d: &StepDiagnosis, position: Position) -> bool {
    match d {
        StepDiagnosis::ReversedOrder { .. }
        | StepDiagnosis::FactorMissing { .. }
        | StepDiagnosis::AngleReversed { .. }
        | StepDiagnosis::Throughout(_)
        | StepDiagnosis::CarriedForward { .. } => true,
        StepDiagnosis::RotationTransposed => {
            matches!(position, Position::Matrix(r, c) if r < 3 && c < 3)
        }
        StepDiagnosis::LastRow => matches!(position, Position::Matrix(3, _)),
        StepDiagnosis::LastEntry { .. } => position == Position::Vector(3),
        StepDiagnosis::NotOrthonormal | StepDiagnosis::Reflection => false,
    }
}

/// The step's findings in the order to show them, the one to show first first: a
/// mistake of method the whole answer shows, then what explains a part of it (the
/// rotation block transposed, the last row), then what only describes it (not a
/// rotation, a reflection).
#[must_use]
pub fn step_findings(check: &StepCheck) -> Vec<&StepDiagnosis> {
    let rank = |d: &StepDiagnosis| match d {
        // Wrong only through the student's own earlier steps: that explains it all.
        StepDiagnosis::CarriedForward { .. } => 0,
        StepDiagnosis::ReversedOrder { .. } => 1,
        StepDiagnosis::Throughout(_) => 2,
        StepDiagnosis::FactorMissing { .. } => 3,
        StepDiagnosis::AngleReversed { .. } => 4,
        StepDiagnosis::RotationTransposed => 5,
        StepDiagnosis::LastRow | StepDiagnosis::LastEntry { .. } => 6,
        StepDiagnosis::NotOrthonormal | StepDiagnosis::Reflection => 7,
    };
    let mut out: Vec<&StepDiagnosis> = check.diagnoses.iter().collect();
    out.sort_by_key(|d| rank(d));
    out
}
