//! The models shipped with Chainlab, compiled into the binary from `models/*.toml`.

use std::sync::OnceLock;

use super::file::{load, ModelError};
use crate::i18n::{msg, Message};
use crate::kinematics::Chain;

/// A model shipped with Chainlab.
#[derive(Debug, Clone, Copy)]
pub struct Builtin {
    /// The name to ask for it by (`rr-paper`), also its file name.
    pub name: &'static str,
    /// The file's text.
    pub source: &'static str,
}

macro_rules! models {
    ($($name:literal),* $(,)?) => {
        /// Every built-in model, in the order the page lists them.
        pub const BUILTIN: &[Builtin] = &[
            $(Builtin { name: $name, source: include_str!(concat!("../../models/", $name, ".toml")) },)*
        ];
    };
}

models!(
    "rr-paper",
    "rr-conventional",
    "rtt-paper",
    "rrtr-basket",
    "planar-3r",
    "scara",
    "puma560",
);

/// The built-in model called `name`.
#[must_use]
pub fn builtin(name: &str) -> Option<&'static Builtin> {
    BUILTIN.iter().find(|b| b.name == name)
}

/// The names of the built-in models.
#[must_use]
pub fn builtin_names() -> Vec<&'static str> {
    BUILTIN.iter().map(|b| b.name).collect()
}

/// Loads the built-in model called `name`.
///
/// # Errors
/// A [`ModelError`] if there is no such model (or, which the tests rule out, if its file
/// is invalid).
///
/// # Examples
/// ```
/// let chain = chainlab::model::load_builtin("rtt-paper")?;
/// assert_eq!(chain.members(), 4);
/// # Ok::<(), chainlab::model::ModelError>(())
/// ```
pub fn load_builtin(name: &str) -> Result<Chain, ModelError> {
    // Each file is read once: the page asks for every model at its start (the picker's
    // titles, the editor's "Start from"), which read them all again each time before.
    static READ: [OnceLock<Result<Chain, ModelError>>; BUILTIN.len()] =
        [const { OnceLock::new() }; BUILTIN.len()];
    match BUILTIN.iter().position(|b| b.name == name) {
        Some(i) => READ[i].get_or_init(|| load(BUILTIN[i].source)).clone(),
        None => Err(ModelError {
            line: 0,
            column: 0,
            field: String::new(),
            message: format!(
                "there is no built-in model '{name}' (there are: {})",
                builtin_names().join(", ")
            ),
        }),
    }
}

/// A built-in model that teaches by comparison with another one.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Companion {
    /// The model to compare with.
    pub other: &'static str,
    /// What the comparison shows, in one paragraph.
    pub lesson: Message,
}

/// The model `name` is best compared with, and why: the paper's R-R as written and the
/// conventional R-R differ only in the order of the two matrices of T_23.
///
/// # Examples
/// ```
/// let c = chainlab::model::companion("rr-paper").unwrap();
/// assert_eq!(c.other, "rr-conventional");
/// ```
#[must_use]
pub fn companion(name: &str) -> Option<Companion> {
    match name {
        "rr-paper" => Some(Companion {
            other: "rr-conventional",
            lesson: msg("page.companion.lesson_rr_paper"),
        }),
        "rr-conventional" => Some(Companion {
            other: "rr-paper",
            lesson: msg("page.companion.lesson_rr_conventional"),
        }),
        _ => None,
    }
}
