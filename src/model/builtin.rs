//! The models shipped with Chainlab, compiled into the binary from `models/*.toml`.

use std::sync::OnceLock;

use super::file::{load_model, ModelError};
use super::walk::{self, Table};
use super::wording::Model;
use crate::i18n::{msg, Language, Message};
use crate::kinematics::Chain;

/// A model shipped with Chainlab.
#[derive(Debug, Clone, Copy)]
pub struct Builtin {
    /// The name to ask for it by (`rr-paper`), also its file name.
    pub name: &'static str,
    /// The file's text.
    pub source: &'static str,
}

/// Every built-in model, in the order the page lists them.
pub const BUILTIN: &[Builtin] = shipped_files!(
    Builtin,
    "models",
    "rr-paper",
    "rr-conventional",
    "rtt-paper",
    "rrtr-basket",
    "planar-3r",
    "scara",
    "puma560",
);

impl Builtin {
    /// The model's title for a reader of `language` and the language it is written in
    /// (`None`: one text for every language), as
    /// [`Model::wording`] gives them, read from
    /// the file's first lines alone: the page's "Model" select names every model, and
    /// reading each whole file for its title was a sixth of the page's start. `None`
    /// where those lines do not say it plainly (then read the file).
    ///
    /// # Examples
    /// ```
    /// use chainlab::i18n::Language;
    /// let scara = chainlab::model::builtin("scara").unwrap();
    /// assert_eq!(scara.title(Language::Slovak), Some(("SCARA (R-R-T-R)".into(), Some(Language::Slovak))));
    /// ```
    #[must_use]
    pub fn title(&self, language: Language) -> Option<(String, Option<Language>)> {
        with_head(self.source, &["title", "description"], |head| {
            // As the model file's reader: one text, or one per language with English given.
            let worded = |field: &str| -> Option<(String, Vec<(Language, String)>)> {
                let Some(value) = head.get(field) else {
                    return Some((String::new(), Vec::new()));
                };
                if let Ok(text) = walk::string(value) {
                    return Some((text.to_string(), Vec::new()));
                }
                let mut english = None;
                let mut others = Vec::new();
                for (code, _, text) in Table::of(value).ok()?.entries() {
                    let text = walk::string(text).ok()?.to_string();
                    match Language::from_code(code)? {
                        Language::English => english = Some(text),
                        l => others.push((l, text)),
                    }
                }
                Some((english?, others))
            };
            let (english, titles) = worded("title")?;
            let (_, descriptions) = worded("description")?;
            let translated = |l: Language| titles.iter().chain(&descriptions).any(|(t, _)| *t == l);
            if translated(language) {
                let title = titles.iter().find(|(l, _)| *l == language);
                Some((title.map_or(english, |(_, t)| t.clone()), Some(language)))
            } else {
                let any = Language::ALL.into_iter().any(translated);
                Some((english, any.then_some(Language::English)))
            }
        })
    }
}

/// The top-level `fields` of a TOML file, read from its lines before the first table
/// header that start with one of them (`title.en = "…"`, `title = { … }`), without
/// reading the rest of the file, given to `read`. `None` when those lines are not TOML by
/// themselves (a text over several lines, say) or `read` finds nothing plain.
pub(crate) fn with_head<R>(
    source: &str,
    fields: &[&str],
    read: impl FnOnce(&Table<'_, '_>) -> Option<R>,
) -> Option<R> {
    let head: Vec<&str> = source
        .lines()
        .take_while(|l| !l.trim_start().starts_with('['))
        .filter(|l| {
            let l = l.trim_start();
            fields.iter().any(|f| {
                l.strip_prefix(f)
                    .is_some_and(|rest| rest.starts_with([' ', '.', '=']))
            })
        })
        .collect();
    let head = head.join("\n");
    let document = walk::parse(&head).ok()?;
    read(&Table::root(&document))
}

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
    read_builtin(name).map(|m| m.chain().clone())
}

/// Every built-in model with its chain, for the tests that run over all of them.
#[cfg(test)]
#[allow(clippy::unwrap_used)]
pub(crate) fn builtin_chains() -> impl Iterator<Item = (&'static Builtin, Chain)> {
    BUILTIN.iter().map(|b| (b, load_builtin(b.name).unwrap()))
}

/// Loads the built-in model called `name`, with its title and description in every
/// language its file gives.
///
/// # Errors
/// As [`load_builtin`].
pub fn load_builtin_model(name: &str) -> Result<Model, ModelError> {
    read_builtin(name).cloned()
}

fn read_builtin(name: &str) -> Result<&'static Model, ModelError> {
    // Each file is read once: the page asks for every model at its start (the picker's
    // titles, the editor's "Start from"), which read them all again each time before.
    static READ: [OnceLock<Result<Model, ModelError>>; BUILTIN.len()] =
        [const { OnceLock::new() }; BUILTIN.len()];
    match BUILTIN.iter().position(|b| b.name == name) {
        Some(i) => READ[i]
            .get_or_init(|| load_model(BUILTIN[i].source))
            .as_ref()
            .map_err(Clone::clone),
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_title_read_from_the_first_lines_is_the_files_own() {
        for b in BUILTIN {
            let model = load_builtin_model(b.name).unwrap();
            for language in Language::ALL {
                let (title, _, written_in) = model.wording(language);
                assert_eq!(
                    b.title(language),
                    Some((title.to_string(), written_in)),
                    "{} in {language}",
                    b.name
                );
            }
        }
    }

    #[test]
    fn a_title_the_first_lines_do_not_say_plainly_is_left_to_the_file() {
        let b = |source| Builtin { name: "x", source };
        assert_eq!(
            b("name = \"x\"\n").title(Language::Slovak),
            Some((String::new(), None))
        );
        assert_eq!(
            b("title = \"\"\"\nArm\n\"\"\"\n").title(Language::English),
            None
        );
        assert_eq!(
            b("title.sk = \"Rameno\"\n").title(Language::Slovak),
            None,
            "no English"
        );
        assert_eq!(
            b("title.de = \"Arm\"\ntitle.en = \"Arm\"\n").title(Language::English),
            None
        );
        assert_eq!(
            b("title = \"Arm\"\n[time]\ntitle = \"not this\"\n").title(Language::Slovak),
            Some(("Arm".into(), None))
        );
    }
}
