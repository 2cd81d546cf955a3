//! The verdicts: on each entry of an answer, and on an answer as a whole.

use super::answer::Position;
use super::diagnosis::{Diagnosis, StepDiagnosis, Substitution};
use crate::expr::ParseError;
use crate::steps::Step;
use crate::symbolic::DecidedBy;

/// The verdict on one entry.
#[derive(Debug, Clone, PartialEq)]
pub enum EntryVerdict {
    /// The entry is the same function as the reference's.
    Correct {
        /// Exactly (certain) or numerically (overwhelming evidence).
        decided_by: DecidedBy,
    },
    /// The entry is a different function.
    Wrong {
        /// Exactly (certain) or numerically (a point where they differ).
        decided_by: DecidedBy,
        /// What is certainly wrong; empty when nothing is certain.
        diagnoses: Vec<Diagnosis>,
    },
    /// The text does not parse (or is empty).
    Unreadable {
        /// The column (in the entry's text) and the message.
        error: ParseError,
    },
    /// Outside the exact class and finite at too few points to decide.
    Undecided {
        /// At how many points both sides were finite.
        finite_points: usize,
    },
}

impl EntryVerdict {
    /// Whether the entry is correct.
    #[must_use]
    pub fn is_correct(&self) -> bool {
        matches!(self, Self::Correct { .. })
    }

    /// Whether the entry is wrong.
    #[must_use]
    pub fn is_wrong(&self) -> bool {
        matches!(self, Self::Wrong { .. })
    }

    /// The diagnoses of a wrong entry (empty otherwise).
    #[must_use]
    pub fn diagnoses(&self) -> &[Diagnosis] {
        match self {
            Self::Wrong { diagnoses, .. } => diagnoses,
            _ => &[],
        }
    }

    /// What to tell the student, in one line: `correct`, the diagnoses joined by `; `,
    /// `this entry is not correct` when none is certain, or why it cannot be read.
    #[must_use]
    pub fn summary(&self) -> String {
        match self {
            Self::Correct {
                decided_by: DecidedBy::Numeric { points },
            } => format!("correct (checked numerically at {points} points)"),
            Self::Correct { .. } => "correct".into(),
            Self::Wrong { diagnoses, .. } if diagnoses.is_empty() => {
                "this entry is not correct".into()
            }
            Self::Wrong { diagnoses, .. } => diagnoses
                .iter()
                .map(ToString::to_string)
                .collect::<Vec<_>>()
                .join("; "),
            Self::Unreadable { error } => format!("cannot read this entry: {error}"),
            Self::Undecided { finite_points } => format!(
                "this entry could not be checked: it has a finite value at only {finite_points} of the test points"
            ),
        }
    }
}

/// One checked entry.
#[derive(Debug, Clone, PartialEq)]
pub struct EntryCheck {
    /// Where it is.
    pub position: Position,
    /// The student's text, as typed.
    pub text: String,
    /// The verdict.
    pub verdict: EntryVerdict,
}

/// How many entries have each verdict.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Counts {
    /// Correct entries.
    pub correct: usize,
    /// Wrong entries.
    pub wrong: usize,
    /// Unreadable entries.
    pub unreadable: usize,
    /// Undecided entries.
    pub undecided: usize,
}

impl Counts {
    /// All entries.
    #[must_use]
    pub fn total(&self) -> usize {
        self.correct + self.wrong + self.unreadable + self.undecided
    }

    /// The sum of two counts.
    #[must_use]
    pub fn plus(self, other: Self) -> Self {
        Self {
            correct: self.correct + other.correct,
            wrong: self.wrong + other.wrong,
            unreadable: self.unreadable + other.unreadable,
            undecided: self.undecided + other.undecided,
        }
    }

    pub(crate) fn count(&mut self, v: &EntryVerdict) {
        match v {
            EntryVerdict::Correct { .. } => self.correct += 1,
            EntryVerdict::Wrong { .. } => self.wrong += 1,
            EntryVerdict::Unreadable { .. } => self.unreadable += 1,
            EntryVerdict::Undecided { .. } => self.undecided += 1,
        }
    }
}

/// The check of one answer to one step.
#[derive(Debug, Clone, PartialEq)]
pub struct StepCheck {
    /// The step.
    pub step: Step,
    /// Every entry of the answer, row by row.
    pub entries: Vec<EntryCheck>,
    /// Certain findings about the whole matrix or vector (none for a scalar answer).
    pub diagnoses: Vec<StepDiagnosis>,
    /// The entries counted correct with values substituted for symbols (when the
    /// exercise accepts that), and what was substituted.
    pub substituted: Vec<(Position, Substitution)>,
}

impl StepCheck {
    /// Whether every entry is correct.
    #[must_use]
    pub fn is_correct(&self) -> bool {
        self.entries.iter().all(|e| e.verdict.is_correct())
    }

    /// How many entries have each verdict.
    #[must_use]
    pub fn counts(&self) -> Counts {
        let mut c = Counts::default();
        for e in &self.entries {
            c.count(&e.verdict);
        }
        c
    }

    /// The wrong earlier steps this wrong answer follows from correctly, if it does
    /// ([`StepDiagnosis::CarriedForward`]).
    #[must_use]
    pub fn carried_forward(&self) -> Option<&[String]> {
        self.diagnoses.iter().find_map(|d| match d {
            StepDiagnosis::CarriedForward { steps } => Some(steps.as_slice()),
            _ => None,
        })
    }

    /// The entry at `position`.
    #[must_use]
    pub fn entry(&self, position: Position) -> Option<&EntryCheck> {
        self.entries.iter().find(|e| e.position == position)
    }
}
