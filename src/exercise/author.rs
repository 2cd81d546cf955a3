//! What the chain editor makes for a teacher: a link that opens a chain (`#c1.<data>`,
//! packed as an exercise's share link) and an exercise file written around a chain
//! (the steps chosen, a title, a statement and hints, each in one or more of the page's
//! languages).
//!
//! Pure: the page passes the chain file the editor writes and what was typed.

use super::share::{decode, encode, ShareError, SHARE_PREFIX};
use crate::i18n::Language;
use crate::model::draft::toml_string;

/// The prefix of a version-1 chain link's data (after the `#`).
pub const CHAIN_LINK_PREFIX: &str = "c1.";

/// The chain-link data of `chain_file` (a chain file's text): `c1.` and the base64url of
/// its raw deflate, as [`encode`] packs an exercise.
///
/// # Examples
/// ```
/// use chainlab::exercise::author::{chain_link, read_chain_link};
/// let link = chain_link("chainlab = 1\nname = \"arm\"\n");
/// assert!(link.starts_with("c1."));
/// assert_eq!(read_chain_link(&link)?, "chainlab = 1\nname = \"arm\"\n");
/// # Ok::<(), chainlab::exercise::ShareError>(())
/// ```
#[must_use]
pub fn chain_link(chain_file: &str) -> String {
    let packed = encode(chain_file);
    let data = packed.strip_prefix(SHARE_PREFIX).unwrap_or(&packed);
    format!("{CHAIN_LINK_PREFIX}{data}")
}

/// The chain file in chain-link data made by [`chain_link`] (a leading `#` is ignored).
///
/// # Errors
/// A [`ShareError`], as for an exercise's link: not a chain link, bad base64 (with its
/// position), corrupt, too large, not text. Never panics.
pub fn read_chain_link(fragment: &str) -> Result<String, ShareError> {
    let data = super::share::link_data(fragment, CHAIN_LINK_PREFIX)?;
    // The same length of prefix: positions in errors stay right.
    decode(&format!("{SHARE_PREFIX}{data}"))
}

/// Whether an address's fragment (with or without `#`) holds a chain link.
#[must_use]
pub fn is_chain_link(fragment: &str) -> bool {
    fragment
        .trim_start_matches('#')
        .starts_with(CHAIN_LINK_PREFIX)
}

/// A text as typed in one or more of the page's languages: a title, a statement or a
/// hint. Blank ones are not given; a language given twice counts once (the first).
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Texts(pub Vec<(Language, String)>);

impl Texts {
    /// The texts given (trimmed, not blank), in the order of [`Language::ALL`].
    #[must_use]
    pub fn given(&self) -> Vec<(Language, &str)> {
        Language::ALL
            .into_iter()
            .filter_map(|l| {
                self.0
                    .iter()
                    .find(|(m, t)| *m == l && !t.trim().is_empty())
                    .map(|(_, t)| (l, t.trim()))
            })
            .collect()
    }

    /// Whether no language has a text.
    #[must_use]
    pub fn is_blank(&self) -> bool {
        self.given().is_empty()
    }

    /// As the exercise format writes it: a string when only English is given (or
    /// nothing: `""`), else a table of languages, `{ en = "…", sk = "…" }`.
    #[must_use]
    pub fn to_toml(&self) -> String {
        match self.given().as_slice() {
            [] => toml_string(""),
            [(Language::English, text)] => toml_string(text),
            given => {
                let parts: Vec<String> = given
                    .iter()
                    .map(|(l, t)| format!("{} = {}", l.code(), toml_string(t)))
                    .collect();
                format!("{{ {} }}", parts.join(", "))
            }
        }
    }
}

/// Hints typed one a line in each language: the n-th non-blank line of each language is
/// the n-th hint (a hint given in fewer languages where one has fewer lines).
///
/// # Examples
/// ```
/// use chainlab::exercise::author::{hints_by_line, Texts};
/// use chainlab::exercise::Language;
/// let typed = Texts(vec![
///     (Language::English, "A rotation.\n\nEq. (4).".into()),
///     (Language::Slovak, "Rotácia.".into()),
/// ]);
/// let hints = hints_by_line(&typed);
/// assert_eq!(hints[0].given(), [(Language::English, "A rotation."), (Language::Slovak, "Rotácia.")]);
/// assert_eq!(hints[1].given(), [(Language::English, "Eq. (4).")]);
/// ```
#[must_use]
pub fn hints_by_line(typed: &Texts) -> Vec<Texts> {
    let lines: Vec<(Language, Vec<&str>)> = typed
        .given()
        .into_iter()
        .map(|(l, text)| {
            let lines = text.lines().map(str::trim).filter(|h| !h.is_empty());
            (l, lines.collect())
        })
        .collect();
    let n = lines.iter().map(|(_, h)| h.len()).max().unwrap_or(0);
    (0..n)
        .map(|i| {
            Texts(
                lines
                    .iter()
                    .filter_map(|(l, h)| h.get(i).map(|t| (*l, (*t).to_string())))
                    .collect(),
            )
        })
        .collect()
}

impl From<&str> for Texts {
    /// An English text.
    fn from(text: &str) -> Self {
        Self(vec![(Language::English, text.to_string())])
    }
}

impl From<String> for Texts {
    /// An English text.
    fn from(text: String) -> Self {
        Self(vec![(Language::English, text)])
    }
}

/// An exercise as the editor's "Make an exercise" form holds it.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct ExerciseDraft {
    /// The title, in the languages it is given in.
    pub title: Texts,
    /// What is asked, in the languages it is given in.
    pub statement: Texts,
    /// The steps asked, in order.
    pub steps: Vec<String>,
    /// Hints per step (steps not asked are left out), each in order and in the languages
    /// it is given in.
    pub hints: Vec<(String, Vec<Texts>)>,
    /// Whether the student may reveal a step's solution.
    pub reveal: bool,
    /// Whether answers are written with the joints' labels (q1, q2).
    pub labels: bool,
}

impl ExerciseDraft {
    /// The exercise file (`chainlab-exercise = 1`) asking this of the chain in
    /// `chain_file`, given inline (`chain = """…"""`). Title, statement and hints are
    /// written as strings or as tables of languages ([`Texts::to_toml`]); blank hints
    /// are left out. Read it with [`load`](super::load) to know whether it is valid.
    ///
    /// # Examples
    /// ```
    /// use chainlab::exercise::author::{ExerciseDraft, Texts};
    /// use chainlab::exercise::Language;
    /// let chain = chainlab::model::draft::Draft::from_chain(&chainlab::model::load_builtin("rr-paper")?)
    ///     .to_toml()
    ///     .map_err(|_| "the R-R's draft is valid")?;
    /// let draft = ExerciseDraft {
    ///     title: Texts(vec![
    ///         (Language::English, "The R-R".into()),
    ///         (Language::Slovak, "Manipulátor R-R".into()),
    ///     ]),
    ///     statement: "Find T_12 and r_1M.".into(),
    ///     steps: vec!["T_12".into(), "r_1M".into()],
    ///     hints: vec![("T_12".into(), vec!["A rotation about z.".into()])],
    ///     reveal: true,
    ///     labels: false,
    /// };
    /// let exercise = chainlab::exercise::load(&draft.to_toml(&chain))?;
    /// assert_eq!(exercise.asked(), ["T_12", "r_1M"]);
    /// assert_eq!(exercise.title_in(Language::Slovak), "Manipulátor R-R");
    /// assert_eq!(exercise.hints("T_12"), ["A rotation about z."]);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    #[must_use]
    pub fn to_toml(&self, chain_file: &str) -> String {
        let mut out = String::new();
        out.push_str("# An exercise made in Chainlab's chain editor (docs/exercise-format.md).\n");
        out.push_str("chainlab-exercise = 1\n");
        out.push_str(&format!("title = {}\n", self.title.to_toml()));
        out.push_str(&format!("statement = {}\n", self.statement.to_toml()));
        let steps: Vec<String> = self.steps.iter().map(|s| toml_string(s)).collect();
        out.push_str(&format!("steps = [{}]\n", steps.join(", ")));
        out.push_str(&format!("reveal = {}\n", self.reveal));
        if self.labels {
            out.push_str("labels = true\n");
        }
        out.push_str(&format!(
            "chain = \"\"\"\n{}\"\"\"\n",
            multiline(chain_file)
        ));
        let hints: Vec<(&String, Vec<&Texts>)> = self
            .hints
            .iter()
            .filter(|(step, _)| self.steps.contains(step))
            .map(|(step, list)| (step, list.iter().filter(|h| !h.is_blank()).collect()))
            .filter(|(_, list): &(&String, Vec<&Texts>)| !list.is_empty())
            .collect();
        if !hints.is_empty() {
            out.push_str("\n[hints]\n");
            for (step, list) in hints {
                let list: Vec<String> = list.into_iter().map(Texts::to_toml).collect();
                out.push_str(&format!("{} = [{}]\n", toml_string(step), list.join(", ")));
            }
        }
        out
    }
}

/// The body of a TOML multi-line basic string holding `text` (ending in a newline).
fn multiline(text: &str) -> String {
    let mut out = String::with_capacity(text.len() + 16);
    for c in text.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' | '\t' => out.push(c),
            c if c.is_control() => out.push_str(&format!("\\u{:04X}", u32::from(c))),
            c => out.push(c),
        }
    }
    if !out.ends_with('\n') {
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use crate::exercise::{load, Language};
    use crate::model::draft::Draft;
    use crate::model::{builtin_names, load as load_chain, load_builtin};

    fn chain_file(name: &str) -> String {
        Draft::from_chain(&load_builtin(name).unwrap())
            .to_toml()
            .unwrap()
    }

    #[test]
    fn a_chain_link_opens_the_same_chain() {
        for name in builtin_names() {
            let file = chain_file(name);
            let link = chain_link(&file);
            let back = read_chain_link(&format!("#{link}")).unwrap();
            assert_eq!(back, file);
            let (a, b) = (load_chain(&file).unwrap(), load_chain(&back).unwrap());
            assert_eq!(a.spec(), b.spec(), "{name}");
            assert!(is_chain_link(&link) && !is_chain_link(&encode(&file)));
        }
    }

    #[test]
    fn a_broken_chain_link_says_what_is_wrong() {
        assert!(matches!(
            read_chain_link("e1.abc"),
            Err(ShareError::UnknownVersion { .. })
        ));
        assert!(matches!(
            read_chain_link("#c1.ab!c"),
            Err(ShareError::BadBase64 { position: 6, .. })
        ));
        assert_eq!(read_chain_link("c1.AAAA"), Err(ShareError::Corrupt));
    }

    #[test]
    fn a_made_exercise_loads_with_every_step_and_hint_of_every_model() {
        for name in builtin_names() {
            let file = chain_file(name);
            let chain = load_chain(&file).unwrap();
            let steps: Vec<String> = crate::steps::steps(&chain)
                .into_iter()
                .map(|s| s.name)
                .collect();
            let draft = ExerciseDraft {
                title: format!("The \"{name}\" chain \\ as built").into(),
                statement: "Find every step.\nThen compare with Fig. 1.".into(),
                steps: steps.clone(),
                hints: vec![
                    (
                        steps[0].clone(),
                        vec!["first".into(), "  ".into(), "second".into()],
                    ),
                    ("not-asked".into(), vec!["dropped".into()]),
                ],
                reveal: false,
                labels: true,
            };
            let text = draft.to_toml(&file);
            let exercise = load(&text).unwrap_or_else(|e| panic!("{name}: {e}\n{text}"));
            assert_eq!(exercise.asked(), steps.as_slice(), "{name}");
            assert_eq!(
                exercise.title(),
                format!("The \"{name}\" chain \\ as built")
            );
            assert_eq!(
                exercise.statement().text(Language::Slovak),
                "Find every step.\nThen compare with Fig. 1."
            );
            assert_eq!(exercise.hints(&steps[0]), ["first", "second"]);
            assert_eq!(exercise.all_hints().len(), 1);
            assert!(!exercise.reveal() && exercise.labels());
            assert_eq!(exercise.chain().spec(), chain.spec(), "{name}");
        }
    }

    #[test]
    fn a_made_exercise_with_no_statement_is_refused_by_the_reader() {
        let draft = ExerciseDraft {
            title: "R-R".into(),
            statement: "   ".into(),
            steps: vec!["T_12".into()],
            ..ExerciseDraft::default()
        };
        let e = load(&draft.to_toml(&chain_file("rr-paper"))).unwrap_err();
        assert!(e.to_string().contains("statement"), "{e}");
    }
}
