//! What is wrong in a draft's field ([`Problem`]), and where ([`DraftError`]).

use super::*;

/// What is wrong in a field of a draft.
#[derive(Debug, Clone, PartialEq)]
pub enum Problem {
    /// The chain has no name.
    NoName,
    /// More members than a chain may have.
    TooManyMembers {
        /// How many there are.
        count: usize,
    },
    /// A number is needed and the field is empty.
    EnterNumber,
    /// A number that is not finite.
    NotFinite,
    /// Text that is not a number.
    NotANumber {
        /// The text, trimmed.
        text: String,
    },
    /// A range whose min is not below its max.
    RangeOrder {
        /// The min, as shown.
        min: String,
        /// The max, as shown.
        max: String,
    },
    /// The time grid cannot be made.
    Grid(GridError),
    /// A problem building the chain (a name, an expression), its names put in place of
    /// bad ones left out.
    Chain(ChainError),
}

impl Problem {
    /// The problem in words, in the language of `cat`.
    #[must_use]
    pub fn message(&self, cat: &'static Catalogue) -> String {
        match self {
            Self::NoName => cat.text("editor.problem.no_name").to_string(),
            Self::TooManyMembers { count } => {
                let (count, max) = (count.to_string(), MAX_TRANSFORMS.to_string());
                let args = [("count", count.as_str()), ("max", max.as_str())];
                cat.fill("editor.problem.too_many_members", &args)
            }
            Self::EnterNumber => cat.text("editor.problem.enter_number").to_string(),
            Self::NotFinite => cat.text("editor.problem.not_finite").to_string(),
            Self::NotANumber { text } => cat.fill("editor.problem.not_a_number", &[("text", text)]),
            Self::RangeOrder { min, max } => {
                cat.fill("editor.problem.range_order", &[("min", min), ("max", max)])
            }
            Self::Grid(e) => e.message(cat),
            Self::Chain(e) => e.message_in(cat),
        }
    }
}

/// A problem in a draft, at the field it is in.
#[derive(Debug, Clone, PartialEq)]
pub struct DraftError {
    /// The field.
    pub field: Field,
    /// The 1-based column in the field's text, when the problem is inside an expression.
    pub column: Option<usize>,
    /// What is wrong ([`DraftError::what`]).
    pub problem: Problem,
}

impl DraftError {
    /// The problem `problem` at `field` (and `column`).
    #[must_use]
    pub fn new(field: Field, column: Option<usize>, problem: Problem) -> Self {
        Self {
            field,
            column,
            problem,
        }
    }

    /// What is wrong, without the field, in the language of `cat`.
    #[must_use]
    pub fn what(&self, cat: &'static Catalogue) -> String {
        self.problem.message(cat)
    }

    /// The whole message, `members[0].ops[1], column 3: …`, in the language of `cat`.
    #[must_use]
    pub fn message(&self, cat: &'static Catalogue) -> String {
        let field = self.field.to_string();
        let what = self.what(cat);
        match self.column {
            Some(c) => {
                let column = c.to_string();
                let args = [
                    ("field", field.as_str()),
                    ("column", &column),
                    ("message", &what),
                ];
                cat.fill("editor.error.at_column", &args)
            }
            None => {
                let args = [("field", field.as_str()), ("message", &what)];
                cat.fill("editor.error.at_field", &args)
            }
        }
    }
}

impl fmt::Display for DraftError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message(english()))
    }
}

impl std::error::Error for DraftError {}
