//! What a checked cell shows: a verdict (drawn as an icon and a colour) and at most one
//! sentence.

use crate::i18n::{msg, Catalogue, Message};
use crate::symbolic::check::{Diagnosis, EntryCheck, EntryVerdict};

/// A checked cell's verdict, as the page marks it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    /// The entry is correct.
    Correct,
    /// The entry is a different function.
    Wrong,
    /// The text cannot be read.
    Unreadable,
    /// Neither right nor wrong could be established.
    Undecided,
}

impl Verdict {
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
}

/// What one checked cell shows.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CellFeedback {
    /// The verdict.
    pub verdict: Verdict,
    /// One sentence for a cell that is not correct (`None` for a correct one), in any
    /// language: [`CellFeedback::sentence`].
    pub message: Option<Message>,
}

impl CellFeedback {
    /// The feedback for a checked entry: a wrong entry's certain diagnoses in one
    /// sentence (or "this entry is not correct" when nothing is certain), an unreadable
    /// entry's parse message with its column.
    ///
    /// # Examples
    /// ```
    /// use chainlab::expr::ParseError;
    /// use chainlab::i18n::{english, msg};
    /// use chainlab::symbolic::check::{EntryCheck, EntryVerdict, Position};
    /// use chainlab::workbench::{CellFeedback, Verdict};
    /// let entry = EntryCheck {
    ///     position: Position::Matrix(0, 0),
    ///     text: "cos(q1".into(),
    ///     verdict: EntryVerdict::Unreadable { error: ParseError { column: 7, message: msg("check.expr.missing_close") } },
    /// };
    /// let f = CellFeedback::of(&entry);
    /// assert_eq!(f.verdict, Verdict::Unreadable);
    /// assert_eq!(f.sentence(english()).as_deref(), Some("Column 7: missing ')'."));
    /// ```
    #[must_use]
    pub fn of(entry: &EntryCheck) -> Self {
        match &entry.verdict {
            EntryVerdict::Correct { .. } => Self {
                verdict: Verdict::Correct,
                message: None,
            },
            EntryVerdict::Wrong { diagnoses, .. } => Self {
                verdict: Verdict::Wrong,
                message: Some(if diagnoses.is_empty() {
                    msg("workbench.feedback.not_correct")
                } else {
                    let all = diagnoses.iter().map(Diagnosis::message).collect();
                    msg("workbench.feedback.diagnoses").with_joined("diagnoses", all, "; ")
                }),
            },
            EntryVerdict::Unreadable { error } => Self {
                verdict: Verdict::Unreadable,
                message: Some(error.to_message()),
            },
            EntryVerdict::Undecided { .. } => Self {
                verdict: Verdict::Undecided,
                message: Some(msg("workbench.feedback.undecided")),
            },
        }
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
    use crate::i18n::english;
    use crate::symbolic::check::Position;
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
        assert_eq!(f.verdict, Verdict::Wrong);
        assert_eq!(
            f.sentence(english()).as_deref(),
            Some("The sign of this entry is reversed.")
        );
        let f = CellFeedback::of(&wrong(vec![
            Diagnosis::SignReversed,
            Diagnosis::SinCosSwapped,
        ]));
        assert_eq!(
            f.sentence(english()).as_deref(),
            Some("The sign of this entry is reversed; sin and cos are swapped in this entry.")
        );
        let f = CellFeedback::of(&wrong(vec![]));
        assert_eq!(
            f.sentence(english()).as_deref(),
            Some("This entry is not correct.")
        );
        assert_eq!(Verdict::Correct.icon(), "✓");
        assert_eq!(sentence(""), "");
        assert_eq!(sentence("done?"), "Done?");
    }
}
