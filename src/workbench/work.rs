//! What the student typed: per model, per step, the texts of the cells and whether the
//! solution was revealed. Stored as versioned JSON (`{"version": 1, "models": {...}}`).
//!
//! Fields added since version 1 was first written (the cells revealed one by one, the
//! hints opened) are optional: work stored before reads as it was, and an older page
//! reading newer work ignores them.

use std::collections::{BTreeMap, BTreeSet};

use serde::{Deserialize, Serialize};

use crate::model::stored::{read_versioned, Stored, StoredError};

/// The version of the stored JSON this code writes and reads.
pub const WORK_FORMAT_VERSION: u32 = 1;

/// One step's work: the texts of its cells, row by row (16 for a matrix, 4 for a vector),
/// and whether the student asked for the solution.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct StepWork {
    /// The cells' texts, exactly as typed, row by row.
    pub cells: Vec<String>,
    /// Whether the solution of a cell or of the whole step was revealed.
    pub revealed: bool,
    /// The cells (row by row) whose solutions were revealed one by one. Empty while
    /// `revealed` is set: the whole step was revealed (as work stored before cells were
    /// recorded reads too).
    #[serde(skip_serializing_if = "BTreeSet::is_empty")]
    pub revealed_cells: BTreeSet<usize>,
}

/// What of a step's solution was revealed: [`StepWork::reveal`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reveal<'a> {
    /// Nothing: every cell is the student's.
    Nothing,
    /// These cells (row by row); the others are the student's.
    Cells(&'a BTreeSet<usize>),
    /// The whole step.
    Whole,
}

impl StepWork {
    /// The text of cell `index` (empty when never typed).
    #[must_use]
    pub fn cell(&self, index: usize) -> &str {
        self.cells.get(index).map_or("", String::as_str)
    }

    /// Sets the text of cell `index`, growing the cells as needed.
    pub fn set_cell(&mut self, index: usize, text: impl Into<String>) {
        if self.cells.len() <= index {
            self.cells.resize(index + 1, String::new());
        }
        self.cells[index] = text.into();
    }

    /// What of the solution was revealed.
    #[must_use]
    pub fn reveal(&self) -> Reveal<'_> {
        match (self.revealed, self.revealed_cells.is_empty()) {
            (false, _) => Reveal::Nothing,
            (true, true) => Reveal::Whole,
            (true, false) => Reveal::Cells(&self.revealed_cells),
        }
    }

    /// Whether the solution of cell `index` was revealed (alone or with the whole step).
    #[must_use]
    pub fn is_revealed(&self, index: usize) -> bool {
        match self.reveal() {
            Reveal::Nothing => false,
            Reveal::Cells(cells) => cells.contains(&index),
            Reveal::Whole => true,
        }
    }

    /// Records that the solution of cell `index` was revealed (nothing changes when the
    /// whole step was).
    pub fn reveal_cell(&mut self, index: usize) {
        if self.reveal() != Reveal::Whole {
            self.revealed = true;
            self.revealed_cells.insert(index);
        }
    }

    /// Records that the whole step's solution was revealed.
    pub fn reveal_whole(&mut self) {
        self.revealed = true;
        self.revealed_cells.clear();
    }

    /// Whether nothing was typed and nothing revealed.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        !self.revealed && self.cells.iter().all(|c| c.trim().is_empty())
    }

    /// The first `count` cells (missing ones empty), as an answer's texts.
    #[must_use]
    pub fn texts(&self, count: usize) -> Vec<String> {
        (0..count).map(|i| self.cell(i).to_string()).collect()
    }
}

/// The work on one model.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct ModelWork {
    /// Per step name (`T_12`, `T_23[1]`, `r_1M`).
    pub steps: BTreeMap<String, StepWork>,
    /// The step the student was on.
    pub current: Option<String>,
    /// Whether the answers use the joints' labels (q1, q2, as in the paper's MATLAB).
    pub labels: bool,
    /// How many of its hints the student opened, per step name.
    #[serde(skip_serializing_if = "BTreeMap::is_empty")]
    pub hints: BTreeMap<String, usize>,
}

impl ModelWork {
    /// The work on step `name` (empty if none).
    #[must_use]
    pub fn step(&self, name: &str) -> Option<&StepWork> {
        self.steps.get(name)
    }

    /// The work on step `name`, created empty if needed.
    pub fn step_mut(&mut self, name: &str) -> &mut StepWork {
        self.steps.entry(name.to_string()).or_default()
    }
}

/// Everything the student typed on the page, per model name.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Work {
    /// The format version, [`WORK_FORMAT_VERSION`].
    pub version: u32,
    /// Per model name (`rr-paper`).
    #[serde(default)]
    pub models: BTreeMap<String, ModelWork>,
}

impl Default for Work {
    fn default() -> Self {
        Self {
            version: WORK_FORMAT_VERSION,
            models: BTreeMap::new(),
        }
    }
}

/// What [`Work::restore`] found in storage.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Restored {
    /// The work to continue with (empty when nothing readable was stored).
    pub work: Work,
    /// Why the stored text could not be read, if it could not: the caller keeps that
    /// text aside (under another key) rather than overwriting it.
    pub error: Option<StoredError>,
}

impl Work {
    /// The work on model `name`, if any.
    #[must_use]
    pub fn model(&self, name: &str) -> Option<&ModelWork> {
        self.models.get(name)
    }

    /// The work on model `name`, created empty if needed.
    pub fn model_mut(&mut self, name: &str) -> &mut ModelWork {
        self.models.entry(name.to_string()).or_default()
    }

    /// Forgets everything done on model `name` (the other models keep their work).
    pub fn start_over(&mut self, name: &str) {
        self.models.remove(name);
    }

    /// The work as JSON, to store.
    #[must_use]
    pub fn to_json(&self) -> String {
        // A struct of strings, bools and maps always serialises.
        serde_json::to_string(self).unwrap_or_default()
    }

    /// Reads stored JSON.
    ///
    /// # Errors
    /// A [`StoredError`] when the text is not JSON, has no version or another version, or
    /// its fields are not those of this version.
    ///
    /// # Examples
    /// ```
    /// use chainlab::workbench::{StoredError, StoredProblem, Work};
    /// let mut work = Work::default();
    /// work.model_mut("rr-paper").step_mut("T_12").set_cell(0, "cos(q1)");
    /// assert_eq!(Work::from_json(&work.to_json())?, work);
    /// let e = Work::from_json(r#"{"version": 99}"#).unwrap_err();
    /// assert_eq!(e.problem, StoredProblem::UnsupportedVersion { found: 99 });
    /// assert_eq!(e.to_string(), "the stored work has version 99, this page reads version 1");
    /// # Ok::<(), StoredError>(())
    /// ```
    pub fn from_json(text: &str) -> Result<Self, StoredError> {
        read_versioned(text, Stored::Work, WORK_FORMAT_VERSION)
    }

    /// The work to continue with, from what storage holds (`None`: nothing stored).
    /// Never fails: unreadable text gives empty work and the reason.
    #[must_use]
    pub fn restore(stored: Option<&str>) -> Restored {
        match stored {
            None => Restored {
                work: Self::default(),
                error: None,
            },
            Some(text) => match Self::from_json(text) {
                Ok(work) => Restored { work, error: None },
                Err(e) => Restored {
                    work: Self::default(),
                    error: Some(e),
                },
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn work_round_trips_through_json_with_its_version() {
        let mut work = Work::default();
        let m = work.model_mut("rr-paper");
        m.labels = true;
        m.current = Some("T_13".into());
        m.step_mut("T_12").set_cell(3, "0");
        m.step_mut("r_1M").revealed = true;
        let json = work.to_json();
        assert!(json.contains("\"version\":1"), "{json}");
        let back = Work::from_json(&json).unwrap();
        assert_eq!(back, work);
        assert_eq!(
            back.model("rr-paper").unwrap().step("T_12").unwrap().cells,
            ["", "", "", "0"]
        );
    }

    #[test]
    fn unreadable_storage_gives_empty_work_and_the_reason() {
        for (text, kind) in [
            ("{not json", "NotJson"),
            ("[1, 2]", "NoVersion"),
            (r#"{"models": {}}"#, "NoVersion"),
            (r#"{"version": 2, "models": {}}"#, "UnsupportedVersion"),
            (
                r#"{"version": 1, "models": {"rr-paper": {"steps": 3}}}"#,
                "Invalid",
            ),
        ] {
            let r = Work::restore(Some(text));
            assert_eq!(r.work, Work::default(), "{text}");
            let e = r.error.unwrap_or_else(|| panic!("{text} read"));
            assert!(
                format!("{:?}", e.problem).starts_with(kind),
                "{text}: {e:?}"
            );
            assert!(e.to_string().starts_with("the stored work"), "{e}");
        }
        assert_eq!(Work::restore(None).error, None);
        // Missing optional fields are defaults.
        let r = Work::restore(Some(
            r#"{"version": 1, "models": {"rr-paper": {"steps": {"T_12": {"cells": ["a"]}}}}}"#,
        ));
        assert_eq!(r.error, None);
        let step = r.work.model("rr-paper").unwrap().step("T_12").unwrap();
        assert_eq!(
            (step.cell(0), step.cell(7), step.revealed),
            ("a", "", false)
        );
    }

    #[test]
    fn starting_over_forgets_one_model_only() {
        let mut work = Work::default();
        work.model_mut("rr-paper").step_mut("T_12").set_cell(0, "x");
        work.model_mut("rtt-paper")
            .step_mut("T_12")
            .set_cell(0, "y");
        work.start_over("rr-paper");
        assert!(work.model("rr-paper").is_none());
        assert_eq!(
            work.model("rtt-paper")
                .unwrap()
                .step("T_12")
                .unwrap()
                .cell(0),
            "y"
        );
    }

    #[test]
    fn cells_revealed_one_by_one_are_recorded_and_a_whole_reveal_covers_them() {
        let mut s = StepWork::default();
        assert_eq!(s.reveal(), Reveal::Nothing);
        s.reveal_cell(4);
        s.reveal_cell(6);
        assert!(s.is_revealed(4) && s.is_revealed(6) && !s.is_revealed(5));
        assert_eq!(s.reveal(), Reveal::Cells(&BTreeSet::from([4, 6])));
        let json = serde_json::to_string(&s).unwrap();
        assert_eq!(serde_json::from_str::<StepWork>(&json).unwrap(), s);
        s.reveal_whole();
        assert_eq!(s.reveal(), Reveal::Whole);
        assert!(s.is_revealed(5));
        // A cell revealed after the whole step changes nothing.
        s.reveal_cell(1);
        assert_eq!(s.reveal(), Reveal::Whole);
        // Work stored before cells were recorded: `revealed` alone is the whole step.
        let old: StepWork = serde_json::from_str(r#"{"cells": ["1"], "revealed": true}"#).unwrap();
        assert_eq!(old.reveal(), Reveal::Whole);
        // Nothing new is written for work without reveals or hints.
        let plain = Work::default();
        let mut w = plain.clone();
        w.model_mut("rr-paper").step_mut("T_12").set_cell(0, "x");
        let json = w.to_json();
        assert!(
            !json.contains("revealed_cells") && !json.contains("hints"),
            "{json}"
        );
        w.model_mut("rr-paper").hints.insert("T_12".into(), 2);
        assert_eq!(Work::from_json(&w.to_json()).unwrap(), w);
    }

    #[test]
    fn a_step_is_empty_until_something_is_typed_or_revealed() {
        let mut s = StepWork::default();
        assert!(s.is_empty());
        s.set_cell(2, "  ");
        assert!(s.is_empty());
        assert_eq!(s.texts(4), ["", "", "  ", ""]);
        s.revealed = true;
        assert!(!s.is_empty());
    }
}
