//! The error of an exercise file: what is wrong, in which field, on which line.

use std::fmt;

use crate::i18n::{english, Catalogue};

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
    /// What is wrong, to be said in any language ([`ExerciseError::what`]).
    pub problem: Problem,
}

/// A text of an exercise file that is checked as plain text.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum TextField {
    /// `title`.
    Title,
    /// `statement`, given as one text.
    Statement,
    /// `statement.<code>`: the statement in one language.
    StatementIn(String),
    /// A hint.
    Hint,
}

/// What is wrong in an exercise file.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum Problem {
    /// A text made elsewhere (the TOML reader's, a chain file's), the same in every language.
    Text(String),
    /// A text longer than allowed.
    TextTooLong {
        /// which text
        what: TextField,
        /// its length in characters
        length: usize,
        /// the most allowed
        max: usize,
    },
    /// A text with nothing in it.
    TextEmpty {
        /// which text
        what: TextField,
    },
    /// A text with a control character.
    ControlCharacter {
        /// which text
        what: TextField,
        /// the character's code point
        code: u32,
    },
    /// The file is larger than allowed.
    FileTooLarge {
        /// its size in bytes
        bytes: usize,
        /// the most allowed
        max: usize,
    },
    /// `chainlab-exercise` is another version.
    Version {
        /// the version given
        found: i64,
        /// the version read
        reads: i64,
    },
    /// The chain is too large for an exercise.
    ChainTooLarge {
        /// its transforms
        transforms: usize,
        /// its elementary matrices
        operations: usize,
        /// the most transforms
        max_transforms: usize,
        /// the most matrices
        max_operations: usize,
    },
    /// The statement is an empty table.
    NoStatementText,
    /// A statement in a language the page does not have.
    UnknownLanguage {
        /// the code given
        code: String,
    },
    /// A statement's translation is not a string.
    StatementNotString {
        /// the language's code
        code: String,
        /// what it is (a TOML type)
        found: String,
    },
    /// The statement is neither a string nor a table.
    StatementShape {
        /// what it is (a TOML type)
        found: String,
    },
    /// A title or a hint is neither a string nor a table of languages.
    TranslatedShape {
        /// the field (`title`, `hints.T_12[0]`)
        field: String,
        /// what it is (a TOML type)
        found: String,
    },
    /// A title's or hint's translation is not a string.
    TranslationNotString {
        /// the field (`title.sk`)
        field: String,
        /// what it is (a TOML type)
        found: String,
    },
    /// A title or a hint given as an empty table of languages.
    NoTranslatedText {
        /// the field
        field: String,
    },
    /// `model` names no built-in model.
    NoModel {
        /// the name given
        name: String,
        /// the built-in models
        known: Vec<String>,
    },
    /// The built-in model does not load.
    ModelDoesNotLoad {
        /// the model's name
        name: String,
        /// why (the chain file's error)
        error: String,
    },
    /// Both `model` and `chain`.
    ModelAndChain,
    /// Neither `model` nor `chain`.
    NoChain,
    /// An override names no parameter of the chain.
    NoParameter {
        /// the name given
        name: String,
        /// the chain's parameters
        known: Vec<String>,
    },
    /// A unit that is not m, mm, rad or deg.
    UnknownUnit {
        /// the unit given
        unit: String,
    },
    /// A value that is not a finite number.
    NotFinite,
    /// An override names no joint of the chain.
    NoJoint {
        /// the name given
        name: String,
        /// the chain's joints
        known: Vec<String>,
    },
    /// A motion law with values that are not finite numbers.
    LawNotFinite,
    /// More steps than allowed.
    TooManySteps {
        /// the steps asked
        count: usize,
        /// the most allowed
        max: usize,
    },
    /// `steps = []`.
    NoSteps,
    /// A step asked twice.
    AskedTwice {
        /// the step
        step: String,
        /// the index where it is first asked
        first: usize,
    },
    /// `steps` names a step the chain does not have.
    NotAStep {
        /// the step
        step: String,
        /// the chain's steps
        known: Vec<String>,
    },
    /// More hints than allowed.
    TooManyHints {
        /// the hints given
        count: usize,
        /// the most allowed
        max: usize,
    },
    /// Hints for a step of the chain that the exercise does not ask.
    HintNotAsked {
        /// the step
        step: String,
    },
    /// Hints for a step the chain does not have.
    HintNotAStep {
        /// the step
        step: String,
    },
    /// A numeric step's time is outside the chain's time grid.
    TimeOutsideGrid {
        /// the time, in seconds, as written
        time: String,
        /// the grid, `t0:dt:t1`
        grid: String,
    },
    /// The text after `@` in a step is neither seconds nor a name.
    NotATime {
        /// the text
        text: String,
    },
    /// A step names a time (`@t`) the exercise does not give.
    UnknownTime {
        /// the name
        name: String,
        /// the exercise's times
        known: Vec<String>,
    },
    /// A tolerance that is not a finite number ≥ 0 (relative below 1).
    BadTolerance {
        /// `relative` or `absolute`
        which: String,
    },
    /// A malformed variant: what is wrong (one of the `teach.variant.*` reasons).
    BadVariant {
        /// why
        reason: VariantProblem,
    },
    /// There is no shipped exercise of that name.
    NoShippedExercise {
        /// the name asked
        name: String,
        /// the shipped exercises
        known: Vec<String>,
    },
}

/// What is wrong with a variant of an exercise's `[variants]`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum VariantProblem {
    /// `step` is 0 or negative, or `to` below `from`, or a value not finite.
    Range,
    /// More values than allowed in one range.
    TooManyValues {
        /// how many
        count: usize,
        /// the most allowed
        max: usize,
    },
    /// Neither `from`/`to`/`step` nor `choices`, or both, or an empty `choices`.
    Shape,
    /// A `version` this build does not have.
    Version {
        /// the version given
        found: String,
    },
    /// A motion-law value the joint's law does not have.
    NoLawValue {
        /// the value's name
        name: String,
        /// the law's values
        known: Vec<String>,
    },
    /// A value outside what it may be (a time outside the grid): the reason in words.
    Outside(String),
}

/// `list` joined by commas, or "none".
fn names(cat: &'static Catalogue, list: &[String]) -> String {
    if list.is_empty() {
        cat.text("exercise.file.none").to_string()
    } else {
        list.join(", ")
    }
}

impl Problem {
    /// What is wrong, in the language of `cat` (without the place).
    #[must_use]
    #[allow(clippy::too_many_lines)]
    pub fn message(&self, cat: &'static Catalogue) -> String {
        match self {
            Self::Text(text) => text.clone(),
            Self::TextTooLong { what, length, max } => {
                let length = length.to_string();
                let max = max.to_string();
                let args = [("length", length.as_str()), ("max", max.as_str())];
                match what {
                    TextField::Title => cat.fill("exercise.file.title.too_long", &args),
                    TextField::Statement => cat.fill("exercise.file.statement.too_long", &args),
                    TextField::StatementIn(code) => {
                        let args = [args[0], args[1], ("code", code.as_str())];
                        cat.fill("exercise.file.statement_in.too_long", &args)
                    }
                    TextField::Hint => cat.fill("exercise.file.hint.too_long", &args),
                }
            }
            Self::TextEmpty { what } => match what {
                TextField::Title => cat.text("exercise.file.title.empty").to_string(),
                TextField::Statement => cat.text("exercise.file.statement.empty").to_string(),
                TextField::StatementIn(code) => {
                    cat.fill("exercise.file.statement_in.empty", &[("code", code)])
                }
                TextField::Hint => cat.text("exercise.file.hint.empty").to_string(),
            },
            Self::ControlCharacter { what, code } => {
                let character = format!("U+{code:04X}");
                let args = [("character", character.as_str())];
                match what {
                    TextField::Title => cat.fill("exercise.file.title.control", &args),
                    TextField::Statement => cat.fill("exercise.file.statement.control", &args),
                    TextField::StatementIn(code) => {
                        let args = [args[0], ("code", code.as_str())];
                        cat.fill("exercise.file.statement_in.control", &args)
                    }
                    TextField::Hint => cat.fill("exercise.file.hint.control", &args),
                }
            }
            Self::FileTooLarge { bytes, max } => {
                let args: [(&str, &str); 2] =
                    [("bytes", &bytes.to_string()), ("max", &max.to_string())];
                cat.fill("exercise.file.too_large", &args)
            }
            Self::Version { found, reads } => {
                let args: [(&str, &str); 2] =
                    [("found", &found.to_string()), ("reads", &reads.to_string())];
                cat.fill("exercise.file.version", &args)
            }
            Self::ChainTooLarge {
                transforms,
                operations,
                max_transforms,
                max_operations,
            } => {
                let args: [(&str, &str); 4] = [
                    ("transforms", &transforms.to_string()),
                    ("operations", &operations.to_string()),
                    ("max_transforms", &max_transforms.to_string()),
                    ("max_operations", &max_operations.to_string()),
                ];
                cat.fill("exercise.file.chain_too_large", &args)
            }
            Self::NoStatementText => cat.text("exercise.file.no_statement_text").to_string(),
            Self::UnknownLanguage { code } => {
                cat.fill("exercise.file.unknown_language", &[("code", code)])
            }
            Self::StatementNotString { code, found } => {
                let args: [(&str, &str); 2] = [("code", code), ("found", found)];
                cat.fill("exercise.file.statement_not_string", &args)
            }
            Self::StatementShape { found } => {
                cat.fill("exercise.file.statement_shape", &[("found", found)])
            }
            Self::TranslatedShape { field, found } => {
                let args: [(&str, &str); 2] = [("field", field), ("found", found)];
                cat.fill("author.file.shape", &args)
            }
            Self::TranslationNotString { field, found } => {
                let args: [(&str, &str); 2] = [("field", field), ("found", found)];
                cat.fill("author.file.not_string", &args)
            }
            Self::NoTranslatedText { field } => {
                cat.fill("author.file.no_text", &[("field", field)])
            }
            Self::NoModel { name, known } => {
                let args: [(&str, &str); 2] = [("name", name), ("known", &known.join(", "))];
                cat.fill("exercise.file.no_model", &args)
            }
            Self::ModelDoesNotLoad { name, error } => {
                let args: [(&str, &str); 2] = [("name", name), ("error", error)];
                cat.fill("exercise.file.model_does_not_load", &args)
            }
            Self::ModelAndChain => cat.text("exercise.file.model_and_chain").to_string(),
            Self::NoChain => cat.text("exercise.file.no_chain").to_string(),
            Self::NoParameter { name, known } => {
                let args: [(&str, &str); 2] = [("name", name), ("known", &names(cat, known))];
                cat.fill("exercise.file.no_parameter", &args)
            }
            Self::UnknownUnit { unit } => cat.fill("exercise.file.unknown_unit", &[("unit", unit)]),
            Self::NotFinite => cat.text("exercise.file.not_finite").to_string(),
            Self::NoJoint { name, known } => {
                let args: [(&str, &str); 2] = [("name", name), ("known", &names(cat, known))];
                cat.fill("exercise.file.no_joint", &args)
            }
            Self::LawNotFinite => cat.text("exercise.file.law_not_finite").to_string(),
            Self::TooManySteps { count, max } => {
                let args: [(&str, &str); 2] =
                    [("count", &count.to_string()), ("max", &max.to_string())];
                cat.fill("exercise.file.too_many_steps", &args)
            }
            Self::NoSteps => cat.text("exercise.file.no_steps").to_string(),
            Self::AskedTwice { step, first } => {
                let args: [(&str, &str); 2] = [("step", step), ("first", &first.to_string())];
                cat.fill("exercise.file.asked_twice", &args)
            }
            Self::NotAStep { step, known } => {
                let args: [(&str, &str); 2] = [("step", step), ("known", &known.join(", "))];
                cat.fill("exercise.file.not_a_step", &args)
            }
            Self::TooManyHints { count, max } => {
                let args: [(&str, &str); 2] =
                    [("count", &count.to_string()), ("max", &max.to_string())];
                cat.fill("exercise.file.too_many_hints", &args)
            }
            Self::HintNotAsked { step } => {
                cat.fill("exercise.file.hint_not_asked", &[("step", step)])
            }
            Self::HintNotAStep { step } => {
                cat.fill("exercise.file.hint_not_a_step", &[("step", step)])
            }
            Self::TimeOutsideGrid { time, grid } => {
                let args: [(&str, &str); 2] = [("time", time), ("grid", grid)];
                cat.fill("teach.file.time_outside_grid", &args)
            }
            Self::NotATime { text } => cat.fill("teach.file.not_a_time", &[("text", text)]),
            Self::UnknownTime { name, known } => {
                let args: [(&str, &str); 2] = [("name", name), ("known", &names(cat, known))];
                cat.fill("teach.file.unknown_time", &args)
            }
            Self::BadTolerance { which } => {
                cat.fill("teach.file.bad_tolerance", &[("which", which)])
            }
            Self::BadVariant { reason } => match reason {
                VariantProblem::Range => cat.text("teach.variant.range").to_string(),
                VariantProblem::TooManyValues { count, max } => {
                    let args: [(&str, &str); 2] =
                        [("count", &count.to_string()), ("max", &max.to_string())];
                    cat.fill("teach.variant.too_many", &args)
                }
                VariantProblem::Shape => cat.text("teach.variant.shape").to_string(),
                VariantProblem::Version { found } => {
                    cat.fill("teach.variant.version", &[("found", found)])
                }
                VariantProblem::NoLawValue { name, known } => {
                    let args: [(&str, &str); 2] = [("name", name), ("known", &names(cat, known))];
                    cat.fill("teach.variant.no_law_value", &args)
                }
                VariantProblem::Outside(why) => why.clone(),
            },
            Self::NoShippedExercise { name, known } => {
                let args: [(&str, &str); 2] = [("name", name), ("known", &known.join(", "))];
                cat.fill("exercise.file.no_shipped_exercise", &args)
            }
        }
    }
}

impl ExerciseError {
    /// An error at `line`, `column`, in `field`.
    #[must_use]
    pub fn at(line: usize, column: usize, field: impl Into<String>, problem: Problem) -> Self {
        Self {
            line,
            column,
            field: field.into(),
            problem,
        }
    }

    /// What is wrong, without the place, in the language of `cat`.
    #[must_use]
    pub fn what(&self, cat: &'static Catalogue) -> String {
        self.problem.message(cat)
    }

    /// An error about the file as a whole (its size, say), not at a position.
    #[must_use]
    pub fn whole_file(message: impl Into<String>) -> Self {
        Self::problem_of_file(Problem::Text(message.into()))
    }

    /// An error about the file as a whole, not at a position.
    #[must_use]
    pub fn problem_of_file(problem: Problem) -> Self {
        Self::at(0, 0, String::new(), problem)
    }

    /// The error in the language of `cat`: the line, the column and the field (as written
    /// in the file), and what is wrong.
    #[must_use]
    pub fn message(&self, cat: &'static Catalogue) -> String {
        let problem = self.problem.message(cat);
        let line = self.line.to_string();
        let column = self.column.to_string();
        match (self.line, self.field.is_empty()) {
            (0, true) => problem,
            (0, false) => {
                let args: [(&str, &str); 2] = [("field", &self.field), ("message", &problem)];
                cat.fill("exercise.error.in_field", &args)
            }
            (_, true) => {
                let args: [(&str, &str); 3] =
                    [("line", &line), ("column", &column), ("message", &problem)];
                cat.fill("exercise.error.at", &args)
            }
            (_, false) => {
                let args: [(&str, &str); 4] = [
                    ("line", &line),
                    ("column", &column),
                    ("field", &self.field),
                    ("message", &problem),
                ];
                cat.fill("exercise.error.at_field", &args)
            }
        }
    }
}

impl fmt::Display for ExerciseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message(english()))
    }
}

impl std::error::Error for ExerciseError {}
