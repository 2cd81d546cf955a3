//! The error of an exercise file: what is wrong, in which field, on which line.

use std::fmt;

/// A problem in an exercise file, and where it is.
///
/// Shown like a chain file's [`ModelError`](crate::model::ModelError):
/// `line 12, column 9 (steps[2]): 'T_99' is not a step of this chain (…)`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ExerciseError {
    /// 1-based line in the exercise file (0 when the problem is the file as a whole).
    pub line: usize,
    /// 1-based column in that line (0 when `line` is 0).
    pub column: usize,
    /// The field, as a path: `steps[2]`, `parameters.l2`, `chain.transforms[1].ops[0]`.
    pub field: String,
    /// What is wrong.
    pub message: String,
}

impl ExerciseError {
    /// An error about the file as a whole (its size, say), not at a position.
    #[must_use]
    pub fn whole_file(message: impl Into<String>) -> Self {
        Self {
            line: 0,
            column: 0,
            field: String::new(),
            message: message.into(),
        }
    }
}

impl fmt::Display for ExerciseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (self.line, self.field.is_empty()) {
            (0, true) => f.write_str(&self.message),
            (0, false) => write!(f, "{}: {}", self.field, self.message),
            (_, true) => write!(
                f,
                "line {}, column {}: {}",
                self.line, self.column, self.message
            ),
            (_, false) => write!(
                f,
                "line {}, column {} ({}): {}",
                self.line, self.column, self.field, self.message
            ),
        }
    }
}

impl std::error::Error for ExerciseError {}
