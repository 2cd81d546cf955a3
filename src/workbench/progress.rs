//! How far the student is: each step's status, and the count over the steps.

use super::work::StepWork;
use crate::i18n::{msg, Message};
use crate::symbolic::check::{NumericCheck, StepCheck};

/// Where a step stands.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StepStatus {
    /// Nothing typed.
    NotStarted,
    /// Something typed, not checked since.
    Started,
    /// Checked, and not every entry is correct.
    Wrong,
    /// Checked, wrong, but the correct result of the student's own wrong earlier steps
    /// (error carried forward): neither correct nor simply wrong.
    Consistent,
    /// Checked, every entry correct, without revealing anything.
    Correct,
    /// A cell or the whole solution was revealed.
    Revealed,
}

impl StepStatus {
    /// The status of a step from its work and its last check (`None`: not checked since
    /// the last change).
    #[must_use]
    pub fn of(work: Option<&StepWork>, check: Option<&StepCheck>) -> Self {
        match (work, check) {
            (Some(w), _) if w.revealed => Self::Revealed,
            (_, Some(c)) if c.is_correct() => Self::Correct,
            (_, Some(c)) if c.carried_forward().is_some() => Self::Consistent,
            (_, Some(_)) => Self::Wrong,
            (Some(w), None) if !w.is_empty() => Self::Started,
            _ => Self::NotStarted,
        }
    }

    /// The status of a numeric step (`r_1M@t`) from its work and its last check.
    #[must_use]
    pub fn of_numeric(work: Option<&StepWork>, check: Option<&NumericCheck>) -> Self {
        match (work, check) {
            (Some(w), _) if w.revealed => Self::Revealed,
            (_, Some(c)) if c.is_correct() => Self::Correct,
            (_, Some(_)) => Self::Wrong,
            (Some(w), None) if !w.is_empty() => Self::Started,
            _ => Self::NotStarted,
        }
    }

    /// The status in words, for the list of steps.
    #[must_use]
    pub fn word(self) -> &'static str {
        match self {
            Self::NotStarted => "not started",
            Self::Started => "not checked",
            Self::Wrong => "not correct yet",
            Self::Consistent => "consistent",
            Self::Correct => "correct",
            Self::Revealed => "revealed",
        }
    }

    /// The icon beside the step's name (never colour alone).
    #[must_use]
    pub fn icon(self) -> &'static str {
        match self {
            Self::NotStarted => "○",
            Self::Started => "…",
            Self::Wrong => "✗",
            Self::Consistent => "≈",
            Self::Correct => "✓",
            Self::Revealed => "👁",
        }
    }
}

/// Steps done: correct by the student's own work, revealed, and all of them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Progress {
    /// Checked correct without a reveal.
    pub correct: usize,
    /// With a revealed solution.
    pub revealed: usize,
    /// All the steps.
    pub total: usize,
}

impl Progress {
    /// The count over `statuses`.
    ///
    /// # Examples
    /// ```
    /// use chainlab::workbench::{Progress, StepStatus};
    /// let p = Progress::of([StepStatus::Correct, StepStatus::Revealed, StepStatus::Wrong]);
    /// assert_eq!(p.to_string(), "1 of 3 steps correct, 1 revealed");
    /// ```
    #[must_use]
    pub fn of(statuses: impl IntoIterator<Item = StepStatus>) -> Self {
        let mut p = Self::default();
        for s in statuses {
            p.total += 1;
            match s {
                StepStatus::Correct => p.correct += 1,
                StepStatus::Revealed => p.revealed += 1,
                _ => {}
            }
        }
        p
    }
}

impl Progress {
    /// `3 of 8 steps correct, 1 revealed`, in any language.
    #[must_use]
    pub fn message(&self) -> Message {
        let correct = msg("workbench.progress.correct")
            .counted(self.total)
            .with("correct", self.correct);
        if self.revealed == 0 {
            return correct;
        }
        msg("workbench.progress.with_revealed")
            .with_message("progress", correct)
            .with_message(
                "revealed",
                msg("workbench.progress.revealed").counted(self.revealed),
            )
    }
}

/// `3 of 8 steps correct, 1 revealed`.
impl std::fmt::Display for Progress {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        self.message().fmt(f)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::load_builtin;
    use crate::workbench::Exercise;

    #[test]
    fn statuses_follow_the_work_and_the_checks() {
        let ex = Exercise::new(load_builtin("rr-paper").unwrap()).unwrap();
        let step = ex.step("r_1M").unwrap();
        assert_eq!(StepStatus::of(None, None), StepStatus::NotStarted);
        let mut w = StepWork::default();
        w.set_cell(0, "l3");
        assert_eq!(StepStatus::of(Some(&w), None), StepStatus::Started);
        let wrong = ex.check(&step, &w.cells, false).unwrap();
        assert_eq!(StepStatus::of(Some(&w), Some(&wrong)), StepStatus::Wrong);
        let solution = ex
            .solution(&step, crate::workbench::SolutionForm::Simplified, false)
            .unwrap();
        let right = ex.check(&step, &solution, false).unwrap();
        assert_eq!(StepStatus::of(Some(&w), Some(&right)), StepStatus::Correct);
        w.revealed = true;
        assert_eq!(StepStatus::of(Some(&w), Some(&right)), StepStatus::Revealed);
        let p = Progress::of([
            StepStatus::Correct,
            StepStatus::Started,
            StepStatus::NotStarted,
        ]);
        assert_eq!(
            p,
            Progress {
                correct: 1,
                revealed: 0,
                total: 3
            }
        );
        assert_eq!(p.to_string(), "1 of 3 steps correct");
    }
}
