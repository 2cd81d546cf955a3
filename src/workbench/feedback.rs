//! What a checked cell shows: a verdict (drawn as an icon and a colour), at most one
//! sentence (the most specific diagnosis), and the other diagnoses on request.
//!
//! The step's own findings come first: where one explains a cell (the whole answer is
//! the product in the reversed order, the rotation block is transposed, …), that cell
//! refers to it instead of repeating what follows from it ([`CellFeedback::of_step`]).

pub use crate::check::{explains, specificity, step_findings};
use crate::check::{Diagnosis, EntryCheck, EntryVerdict, StepCheck};
use crate::i18n::{msg, Catalogue, Message, UserMessage};

/// How the page marks a checked cell: its verdict, drawn as an icon and a colour.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mark {
    /// The entry is correct.
    Correct,
    /// The entry is a different function.
    Wrong,
    /// The text cannot be read.
    Unreadable,
    /// Neither right nor wrong could be established.
    Undecided,
}

impl Mark {
    /// The icon shown beside the cell (never colour alone).
    #[must_use]
    pub fn icon(self) -> &'static str {
        match self {
            Self::Correct => "✓",
            Self::Wrong => "✗",
            Self::Unreadable => "!",
            Self::Undecided => "?",
        }
    }

    /// The verdict in a word, for screen readers and CSS classes.
    #[must_use]
    pub fn word(self) -> &'static str {
        match self {
            Self::Correct => "correct",
            Self::Wrong => "wrong",
            Self::Unreadable => "unreadable",
            Self::Undecided => "undecided",
        }
    }

    /// The verdict in a word, in any language, for screen readers.
    #[must_use]
    pub fn spoken(self) -> Message {
        match self {
            Self::Correct => msg("workbench.verdict.correct"),
            Self::Wrong => msg("workbench.verdict.wrong"),
            Self::Unreadable => msg("workbench.verdict.unreadable"),
            Self::Undecided => msg("workbench.verdict.undecided"),
        }
    }
}

/// What one checked cell shows.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CellFeedback {
    /// How the cell is marked.
    pub mark: Mark,
    /// One sentence for a cell that is not correct (`None` for a correct one), in any
    /// language: [`CellFeedback::sentence`].
    pub message: Option<Message>,
    /// The other certain findings about the entry, for the student who asks for more.
    pub more: Vec<Message>,
    /// Whether a finding about the whole step explains this entry (then `message` refers
    /// to it and the entry's own findings are in `more`).
    pub explained: bool,
    /// The entry was left empty (its message has no column: there is nothing to point at).
    pub empty: bool,
}

impl CellFeedback {
    /// The feedback for a checked entry: a wrong entry's most specific diagnosis (the
    /// others in `more`; "this entry is not correct" when nothing is certain), an
    /// unreadable entry's parse message with its column.
    ///
    /// # Examples
    /// ```
    /// use chainlab::expr::ParseError;
    /// use chainlab::i18n::{english, msg};
    /// use chainlab::check::{EntryCheck, EntryVerdict, Position};
    /// use chainlab::workbench::{CellFeedback, Mark};
    /// let entry = EntryCheck {
    ///     position: Position::Matrix(0, 0),
    ///     text: "cos(q1".into(),
    ///     verdict: EntryVerdict::Unreadable { error: ParseError { column: 7, message: msg("check.expr.missing_close") } },
    /// };
    /// let f = CellFeedback::of(&entry);
    /// assert_eq!(f.mark, Mark::Unreadable);
    /// assert_eq!(f.sentence(english()).as_deref(), Some("Column 7: missing ')'."));
    /// ```
    #[must_use]
    pub fn of(entry: &EntryCheck) -> Self {
        let plain = |mark, message| Self {
            mark,
            message,
            more: Vec::new(),
            explained: false,
            empty: false,
        };
        match &entry.verdict {
            EntryVerdict::Correct { .. } => plain(Mark::Correct, None),
            EntryVerdict::Wrong { diagnoses, .. } => {
                let mut ranked: Vec<&Diagnosis> = diagnoses.iter().collect();
                ranked.sort_by_key(|d| specificity(d));
                let mut messages = ranked.into_iter().map(Diagnosis::message);
                let best = messages
                    .next()
                    .unwrap_or_else(|| msg("workbench.feedback.not_correct"));
                Self {
                    more: messages.collect(),
                    ..plain(Mark::Wrong, Some(best))
                }
            }
            EntryVerdict::Unreadable { .. } if entry.text.trim().is_empty() => Self {
                empty: true,
                ..plain(Mark::Unreadable, Some(msg("check.entry_empty")))
            },
            EntryVerdict::Unreadable { error } => plain(Mark::Unreadable, Some(error.message())),
            EntryVerdict::Undecided { .. } => {
                plain(Mark::Undecided, Some(msg("workbench.feedback.undecided")))
            }
        }
    }

    /// The feedback for every entry of `check`, row by row: as [`CellFeedback::of`], but
    /// a wrong entry that one of the step's findings explains refers to that finding,
    /// with its own diagnoses in `more`.
    ///
    /// # Examples
    /// T_23·T_12 typed for the R-R arm's T_13: one finding for the step, and the wrong
    /// entries refer to it.
    /// ```
    /// use chainlab::i18n::english;
    /// use chainlab::workbench::{CellFeedback, Exercise, Mark};
    /// let exercise = Exercise::new(chainlab::model::load_builtin("rr-paper")?)?;
    /// let t13 = exercise.step("T_13").ok_or("no T_13")?;
    /// let typed: Vec<String> = ["cos(q1+q2)", "-sin(q1+q2)", "0", "l2*cos(q2)",
    ///     "sin(q1+q2)", "cos(q1+q2)", "0", "l2*sin(q2)", "0", "0", "1", "0", "0", "0", "0", "1"]
    ///     .map(String::from).to_vec();
    /// let check = exercise.check(&t13, &typed, true)?;
    /// let cells = CellFeedback::of_step(&check);
    /// assert_eq!(cells[3].mark, Mark::Wrong);
    /// assert!(cells[3].explained);
    /// assert_eq!(cells[3].sentence(english()).as_deref(), Some("Explained by the finding about the whole step."));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    #[must_use]
    pub fn of_step(check: &StepCheck) -> Vec<Self> {
        check
            .entries
            .iter()
            .map(|entry| {
                let mut f = Self::of(entry);
                let explained = f.mark == Mark::Wrong
                    && check.diagnoses.iter().any(|d| explains(d, entry.position));
                if explained {
                    if !entry.verdict.diagnoses().is_empty() {
                        if let Some(own) = f.message.take() {
                            f.more.insert(0, own);
                        }
                    }
                    // What the step's findings already say is not said again as the
                    // entry's own (a reversed product is that in every entry).
                    let said: Vec<Message> = check.diagnoses.iter().map(|d| d.message()).collect();
                    f.more.retain(|m| !said.contains(m));
                    f.message = Some(msg("steps.feedback.explained_by_step"));
                    f.explained = true;
                }
                f
            })
            .collect()
    }

    /// The message as a sentence in the language of `cat`.
    #[must_use]
    pub fn sentence(&self, cat: &'static Catalogue) -> Option<String> {
        self.message.as_ref().map(|m| sentence(&m.render(cat)))
    }
}

/// A lowercase message as a sentence: capital first letter, a full stop.
#[must_use]
pub fn sentence(text: &str) -> String {
    let mut chars = text.trim().chars();
    let mut out: String = match chars.next() {
        Some(c) => c.to_uppercase().chain(chars).collect(),
        None => return String::new(),
    };
    if !out.ends_with(['.', '!', '?']) {
        out.push('.');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::check::Position;
    use crate::i18n::english;
    use crate::symbolic::DecidedBy;

    fn wrong(diagnoses: Vec<Diagnosis>) -> EntryCheck {
        EntryCheck {
            position: Position::Vector(0),
            text: "x".into(),
            verdict: EntryVerdict::Wrong {
                decided_by: DecidedBy::Exact,
                diagnoses,
            },
        }
    }

    #[test]
    fn a_wrong_cell_says_what_is_certain_in_one_sentence() {
        let f = CellFeedback::of(&wrong(vec![Diagnosis::SignReversed]));
        assert_eq!(f.mark, Mark::Wrong);
        assert_eq!(
            f.sentence(english()).as_deref(),
            Some("The sign of this entry is reversed.")
        );
        // The most specific first, whatever order the checker found them in; the rest
        // on request.
        let f = CellFeedback::of(&wrong(vec![
            Diagnosis::Missing {
                terms: "l2*cos(q1)".into(),
            },
            Diagnosis::Swapped {
                other: Position::Matrix(1, 0),
            },
            Diagnosis::SignReversed,
        ]));
        assert_eq!(
            f.sentence(english()).as_deref(),
            Some("The sign of this entry is reversed.")
        );
        let more: Vec<String> = f.more.iter().map(|m| m.render(english())).collect();
        assert_eq!(
            more,
            [
                "this entry and the entry in row 2, column 1 are swapped",
                "missing: l2*cos(q1)"
            ]
        );
        assert!(!f.explained);
        let f = CellFeedback::of(&wrong(vec![]));
        assert_eq!(
            f.sentence(english()).as_deref(),
            Some("This entry is not correct.")
        );
        assert_eq!(Mark::Correct.icon(), "✓");
        assert_eq!(sentence(""), "");
        assert_eq!(sentence("done?"), "Done?");
    }

    #[test]
    fn a_transposed_rotation_gives_one_finding_for_the_step_not_one_per_cell() {
        let ex = crate::workbench::Exercise::new(crate::model::load_builtin("rr-paper").unwrap())
            .unwrap();
        let t12 = ex.step("T_12").unwrap();
        let typed: Vec<String> = [
            "cos(q1)", "sin(q1)", "0", "0", "-sin(q1)", "cos(q1)", "0", "0", "0", "0", "1", "0",
            "0", "0", "0", "1",
        ]
        .map(String::from)
        .to_vec();
        let check = ex.check(&t12, &typed, true).unwrap();
        // For one rotation the transpose is the angle reversed: both are true, the more
        // concrete one is said first (the page shows the others on request).
        let findings: Vec<&str> = step_findings(&check).iter().map(|d| d.kind()).collect();
        assert_eq!(findings, ["angle-reversed", "rotation-transposed"]);
        let cells = CellFeedback::of_step(&check);
        for (i, f) in cells.iter().enumerate() {
            if i == 1 || i == 4 {
                assert_eq!(f.mark, Mark::Wrong, "cell {i}");
                assert!(f.explained, "cell {i}");
                // The cell's own diagnoses are still there, on request.
                assert!(!f.more.is_empty(), "cell {i}");
            } else {
                assert_eq!(
                    (f.mark, f.message.is_none()),
                    (Mark::Correct, true),
                    "cell {i}"
                );
            }
        }
        // A wrong entry outside the rotation block keeps its own sentence.
        let mut also = typed.clone();
        also[3] = "l2".into();
        let check = ex.check(&t12, &also, true).unwrap();
        let cells = CellFeedback::of_step(&check);
        assert!(cells[1].explained && !cells[3].explained);
        assert_eq!(cells[3].mark, Mark::Wrong);
    }
}
