//! The statement of an exercise: plain text, in one language or in several.

pub use crate::i18n::Language;

/// What the exercise asks, as plain text (never HTML: the page shows it as text).
///
/// Inline math is written as in the chain files and answers (`r_1M`, `T_Z6(phi2)`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Statement {
    /// One text, whatever the reader's language.
    Plain(String),
    /// One text per language, in the order the file gives them (never empty).
    Translated(Vec<(Language, String)>),
}

impl Statement {
    /// The text for a reader of `language`: that translation, else the English one, else
    /// the first one given.
    ///
    /// # Examples
    /// ```
    /// use chainlab::exercise::{Language, Statement};
    /// let s = Statement::Translated(vec![(Language::English, "Find r_1M.".into())]);
    /// assert_eq!(s.text(Language::Slovak), "Find r_1M.");
    /// ```
    #[must_use]
    pub fn text(&self, language: Language) -> &str {
        match self {
            Self::Plain(text) => text,
            Self::Translated(texts) => texts
                .iter()
                .find(|(l, _)| *l == language)
                .or_else(|| texts.iter().find(|(l, _)| *l == Language::English))
                .or_else(|| texts.first())
                .map_or("", |(_, t)| t.as_str()),
        }
    }

    /// The languages it is written in (empty for a [`Statement::Plain`] text).
    #[must_use]
    pub fn languages(&self) -> Vec<Language> {
        match self {
            Self::Plain(_) => Vec::new(),
            Self::Translated(texts) => texts.iter().map(|(l, _)| *l).collect(),
        }
    }
}

impl Statement {
    /// The statement with each `{name}` of `values` replaced by its value (`{d4}`,
    /// `{q1.omega}`, `{t}`: the field without `parameters.`, `motion.` or `times.`).
    /// Other braces stay as written.
    #[must_use]
    pub fn with_values(&self, values: &[(String, f64)]) -> Self {
        let fill = |text: &str| {
            let mut out = text.to_string();
            for (field, x) in values {
                let short = field
                    .split_once('.')
                    .map_or(field.as_str(), |(_, rest)| rest);
                out = out.replace(&format!("{{{short}}}"), &x.to_string());
            }
            out
        };
        match self {
            Self::Plain(t) => Self::Plain(fill(t)),
            Self::Translated(texts) => {
                Self::Translated(texts.iter().map(|(l, t)| (*l, fill(t))).collect())
            }
        }
    }
}
