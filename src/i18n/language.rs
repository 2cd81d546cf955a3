//! The languages the page speaks.

use std::fmt;

/// A language the page and a statement can be written in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Language {
    /// English (`en`).
    English,
    /// Slovak (`sk`), the language of the paper's university.
    Slovak,
    /// Ukrainian (`uk`), the language of the journal's abstracts.
    Ukrainian,
}

impl Language {
    /// Every language, in the order the page offers them.
    pub const ALL: [Self; 3] = [Self::English, Self::Slovak, Self::Ukrainian];

    /// The language's code as in an exercise file: `en`, `sk`, `uk`.
    #[must_use]
    pub fn code(self) -> &'static str {
        match self {
            Self::English => "en",
            Self::Slovak => "sk",
            Self::Ukrainian => "uk",
        }
    }

    /// The language with code `code` (`en`, `sk`, `uk`).
    #[must_use]
    pub fn from_code(code: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|l| l.code() == code)
    }
}

impl fmt::Display for Language {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.code())
    }
}

impl Language {
    /// The language's own name for itself, as the language switch shows it.
    #[must_use]
    pub fn endonym(self) -> &'static str {
        match self {
            Self::English => "English",
            Self::Slovak => "Slovenčina",
            Self::Ukrainian => "Українська",
        }
    }

    /// The CLDR plural category of the whole number `n` in this language.
    ///
    /// # Examples
    /// ```
    /// use chainlab::i18n::{Language, Plural};
    /// assert_eq!(Language::Slovak.plural(3), Plural::Few);
    /// assert_eq!(Language::Ukrainian.plural(11), Plural::Many);
    /// assert_eq!(Language::Ukrainian.plural(21), Plural::One);
    /// ```
    #[must_use]
    pub fn plural(self, n: u64) -> Plural {
        match self {
            Self::English => {
                if n == 1 {
                    Plural::One
                } else {
                    Plural::Other
                }
            }
            Self::Slovak => match n {
                1 => Plural::One,
                2..=4 => Plural::Few,
                _ => Plural::Other,
            },
            Self::Ukrainian => match (n % 10, n % 100) {
                (1, r) if r != 11 => Plural::One,
                (2..=4, r) if !(12..=14).contains(&r) => Plural::Few,
                _ => Plural::Many,
            },
        }
    }

    /// The ordinal of `n` as written in running text: "22nd", "22.", "№ 22".
    ///
    /// # Examples
    /// ```
    /// use chainlab::i18n::Language;
    /// assert_eq!(Language::English.ordinal(12), "12th");
    /// assert_eq!(Language::English.ordinal(22), "22nd");
    /// assert_eq!(Language::Slovak.ordinal(2), "2.");
    /// ```
    #[must_use]
    pub fn ordinal(self, n: usize) -> String {
        match self {
            Self::English => {
                let suffix = match (n % 10, n % 100) {
                    (1, 11) | (2, 12) | (3, 13) => "th",
                    (1, _) => "st",
                    (2, _) => "nd",
                    (3, _) => "rd",
                    _ => "th",
                };
                format!("{n}{suffix}")
            }
            Self::Slovak => format!("{n}."),
            Self::Ukrainian => format!("№ {n}"),
        }
    }

    /// The plural categories whole numbers take in this language: the forms a counted
    /// message must give.
    #[must_use]
    pub fn plural_forms(self) -> &'static [Plural] {
        match self {
            Self::English => &[Plural::One, Plural::Other],
            Self::Slovak => &[Plural::One, Plural::Few, Plural::Other],
            Self::Ukrainian => &[Plural::One, Plural::Few, Plural::Many],
        }
    }
}

/// A CLDR plural category (only those whole numbers take in the page's languages).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Plural {
    /// `one`: 1 (and 21, 31, … in Ukrainian).
    One,
    /// `few`: 2–4 (and 22–24, … in Ukrainian).
    Few,
    /// `many`: the other whole numbers in Ukrainian.
    Many,
    /// `other`: the rest.
    Other,
}

impl Plural {
    /// Every category, in the order of a catalogue entry.
    pub const ALL: [Self; 4] = [Self::One, Self::Few, Self::Many, Self::Other];

    /// The category's name in a catalogue file: `one`, `few`, `many`, `other`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::One => "one",
            Self::Few => "few",
            Self::Many => "many",
            Self::Other => "other",
        }
    }
}
