//! Exercise files and their share links (issue 6).
//!
//! A teacher writes an exercise as a small TOML file (`docs/exercise-format.md`): a
//! title, a statement in one or more languages, the chain (a built-in model or a
//! complete chain file inline), overrides of its parameters and motion laws, the steps
//! asked in order, hints per step, and what the checker accepts. [`load`] reads and
//! checks it; every error names the field, the line and the column.
//!
//! A share link carries the whole file in the page address's fragment: [`encode`] and
//! [`decode`] (`e1.` + base64url of the raw-deflated text; bounded, so a small link
//! cannot make the page allocate much).
//!
//! - [`file`](mod@file), the format: [`ExerciseFile`], [`load`] and the size limits;
//! - [`statement`], the statement: [`Statement`] and [`Language`];
//! - [`error`], the error of a file: [`ExerciseError`];
//! - [`share`], the links: [`encode`], [`decode`], [`ShareError`];
//! - [`address`], what a page address asks for (a link, a file, embed, language);
//! - [`base64url`], the URL-safe base64 codec the links use;
//! - [`builtin`], the exercises shipped under `exercises/`;
//! - [`variant`], each student's own numbers: [`ExerciseFile::for_student`];
//! - [`grade`], a class graded at once: [`grade_class`](grade::grade_class).
//!
//! # Examples
//! ```
//! use chainlab::exercise::{decode, encode, load, Language};
//! let text = "chainlab-exercise = 1\ntitle = \"R-R\"\nmodel = \"rr-paper\"\nsteps = [\"T_12\", \"r_1M\"]\n\n[statement]\nen = \"Find r_1M.\"\nsk = \"Určte r_1M.\"\n";
//! let exercise = load(&decode(&encode(text))?)?;
//! assert_eq!(exercise.statement().text(Language::Slovak), "Určte r_1M.");
//! assert_eq!(exercise.steps()[1].name, "r_1M");
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod address;
pub mod author;
pub mod base64url;
pub mod builtin;
pub mod error;
pub mod file;
pub mod grade;
pub mod share;
pub mod statement;
pub mod variant;

#[cfg(any(test, not(target_arch = "wasm32")))]
pub use builtin::{builtin_exercise, load_builtin_exercise, BuiltinExercise, EXERCISES};
pub use builtin::{ShippedExercise, SHIPPED};
pub use error::ExerciseError;
pub use file::{
    load, ChainSource, ExerciseFile, ExerciseTest, Variant, EXERCISE_FORMAT_VERSION,
    MAX_CHAIN_TRANSFORMS, MAX_FILE_BYTES, MAX_HINTS, MAX_HINT_CHARS, MAX_OPERATIONS,
    MAX_STATEMENT_CHARS, MAX_STEPS, MAX_TITLE_CHARS,
};
pub use share::{decode, encode, ShareError, MAX_FRAGMENT_CHARS, SHARE_PREFIX};
pub use statement::{Language, Statement};
pub use variant::{VariantError, Variants, VARIANTS_VERSION};
