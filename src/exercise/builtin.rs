//! The exercises shipped with Chainlab, compiled in from `exercises/*.toml`.

use super::error::{ExerciseError, Problem};
use super::file::{load, ExerciseFile};

/// An exercise shipped with Chainlab.
#[derive(Debug, Clone, Copy)]
pub struct BuiltinExercise {
    /// Its name, also its file name (`rr-paper`); the same as its model's.
    pub name: &'static str,
    /// The file's text.
    pub source: &'static str,
}

macro_rules! exercises {
    ($($name:literal),* $(,)?) => {
        /// Every shipped exercise, in the order the page lists them.
        pub const EXERCISES: &[BuiltinExercise] = &[
            $(BuiltinExercise {
                name: $name,
                source: include_str!(concat!("../../exercises/", $name, ".toml")),
            },)*
        ];
    };
}

exercises!(
    "rr-paper",
    "rtt-paper",
    "planar-3r",
    "scara",
    "rrtr-basket",
    "puma560",
);

/// The shipped exercise called `name`.
#[must_use]
pub fn builtin_exercise(name: &str) -> Option<&'static BuiltinExercise> {
    EXERCISES.iter().find(|e| e.name == name)
}

/// Loads the shipped exercise called `name`.
///
/// # Errors
/// An [`ExerciseError`] if there is no such exercise (or, which the tests rule out, if
/// its file is invalid).
///
/// # Examples
/// ```
/// let exercise = chainlab::exercise::load_builtin_exercise("rtt-paper")?;
/// assert!(exercise.steps().iter().any(|s| s.name == "a_1M"));
/// # Ok::<(), chainlab::exercise::ExerciseError>(())
/// ```
pub fn load_builtin_exercise(name: &str) -> Result<ExerciseFile, ExerciseError> {
    match builtin_exercise(name) {
        Some(e) => load(e.source),
        None => Err(ExerciseError::problem_of_file(Problem::NoShippedExercise {
            name: name.to_string(),
            known: EXERCISES.iter().map(|e| e.name.to_string()).collect(),
        })),
    }
}
