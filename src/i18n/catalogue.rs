//! A language's catalogue: every message of the page under a dotted key
//! (`workbench.check`), read from the TOML files of `src/i18n/<code>/`.

use std::collections::BTreeMap;
use std::fmt;
use std::sync::OnceLock;

use super::language::{Language, Plural};

macro_rules! sections {
    ($($name:literal),* $(,)?) => {
        /// The catalogue's sections: one file per section and language,
        /// `src/i18n/<code>/<section>.toml`, its keys starting `<section>.`.
        pub const SECTIONS: &[&str] = &[$($name),*];

        fn sources(language: Language) -> &'static [(&'static str, &'static str)] {
            match language {
                Language::English => &[$(($name, include_str!(concat!("en/", $name, ".toml")))),*],
                Language::Slovak => &[$(($name, include_str!(concat!("sk/", $name, ".toml")))),*],
                Language::Ukrainian => &[$(($name, include_str!(concat!("uk/", $name, ".toml")))),*],
            }
        }
    };
}

sections!(
    "common",
    "page",
    "exercise",
    "time",
    "figures",
    "results",
    "workbench",
    "check",
    "editor",
    "teach",
    "lms",
    "layout",
    "depth",
    "variants",
    "steps",
    "urdf",
    "view",
    "author",
    "ux7"
);

/// One message: a text, or one text per plural category for a counted message.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Entry {
    /// A text, with `{name}` placeholders.
    Text(String),
    /// A counted message: the text for each plural category given.
    Counted(BTreeMap<Plural, String>),
}

/// Why a catalogue file cannot be read (found by the tests, never at run time: the files
/// are compiled in).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CatalogueError {
    /// The file, as `sk/workbench.toml`.
    pub file: String,
    /// What is wrong, with the key where there is one.
    pub message: String,
}

impl fmt::Display for CatalogueError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.file, self.message)
    }
}

impl std::error::Error for CatalogueError {}

/// Every message of one language.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Catalogue {
    language: Language,
    entries: BTreeMap<String, Entry>,
    /// Keys whose text is rightly the same as the English one (`figures.svg`).
    same_as_english: Vec<String>,
}

/// The catalogue of `language`, read once.
///
/// A file that cannot be read leaves its keys to the English text (the tests make sure
/// every file can be read).
///
/// # Examples
/// ```
/// use chainlab::i18n::{catalogue, Language};
/// assert_eq!(catalogue(Language::Slovak).text("common.and"), "a");
/// ```
#[must_use]
pub fn catalogue(language: Language) -> &'static Catalogue {
    static READ: [OnceLock<Catalogue>; 3] = [OnceLock::new(), OnceLock::new(), OnceLock::new()];
    let index = Language::ALL
        .iter()
        .position(|l| *l == language)
        .unwrap_or(0);
    READ[index].get_or_init(|| Catalogue::read(language).unwrap_or_else(|(partial, _)| partial))
}

/// The English catalogue, in which every key is (what the core's `Display` texts use).
#[must_use]
pub fn english() -> &'static Catalogue {
    catalogue(Language::English)
}

impl Catalogue {
    /// Reads the compiled-in files of `language`; on errors, what could be read and the
    /// errors.
    ///
    /// # Errors
    /// Each file that is not TOML, a key outside its file's section, a value that is
    /// neither a text nor a table of plural forms.
    pub fn read(language: Language) -> Result<Self, (Self, Vec<CatalogueError>)> {
        let mut catalogue = Self {
            language,
            entries: BTreeMap::new(),
            same_as_english: Vec::new(),
        };
        let mut errors = Vec::new();
        for (section, source) in sources(language) {
            let file = format!("{}/{section}.toml", language.code());
            if let Err(message) = catalogue.add(section, source) {
                errors.push(CatalogueError { file, message });
            }
        }
        if errors.is_empty() {
            Ok(catalogue)
        } else {
            Err((catalogue, errors))
        }
    }

    fn add(&mut self, section: &str, source: &str) -> Result<(), String> {
        let table: toml::Table = toml::from_str(source).map_err(|e| e.to_string())?;
        for (key, value) in table {
            if key == "same_as_english" {
                let keys = value
                    .as_array()
                    .ok_or("same_as_english: a list of keys is expected")?;
                for k in keys {
                    let k = k
                        .as_str()
                        .ok_or("same_as_english: a list of keys is expected")?;
                    self.same_as_english.push(format!("{section}.{k}"));
                }
                continue;
            }
            self.add_value(&format!("{section}.{key}"), value)?;
        }
        Ok(())
    }

    fn add_value(&mut self, key: &str, value: toml::Value) -> Result<(), String> {
        match value {
            toml::Value::String(text) => {
                self.entries.insert(key.to_string(), Entry::Text(text));
                Ok(())
            }
            toml::Value::Table(table) => {
                let is_counted = table.contains_key("other") || table.contains_key("many");
                if !is_counted {
                    for (k, v) in table {
                        self.add_value(&format!("{key}.{k}"), v)?;
                    }
                    return Ok(());
                }
                let mut forms = BTreeMap::new();
                for (k, v) in table {
                    let plural =
                        Plural::ALL
                            .into_iter()
                            .find(|p| p.name() == k)
                            .ok_or_else(|| {
                                format!("{key}: '{k}' is not a plural form (one, few, many, other)")
                            })?;
                    let text = v
                        .as_str()
                        .ok_or_else(|| format!("{key}.{k}: a text is expected"))?;
                    forms.insert(plural, text.to_string());
                }
                self.entries.insert(key.to_string(), Entry::Counted(forms));
                Ok(())
            }
            _ => Err(format!(
                "{key}: a text or a table of plural forms is expected"
            )),
        }
    }

    /// The language.
    #[must_use]
    pub fn language(&self) -> Language {
        self.language
    }

    /// Every key and its message.
    #[must_use]
    pub fn entries(&self) -> &BTreeMap<String, Entry> {
        &self.entries
    }

    /// The keys marked as rightly the same text as in English.
    #[must_use]
    pub fn same_as_english(&self) -> &[String] {
        &self.same_as_english
    }

    fn entry(&'static self, key: &str) -> Option<&'static Entry> {
        self.entries
            .get(key)
            .or_else(|| (self.language != Language::English).then(|| english().entries.get(key))?)
    }

    /// The text of `key`: this language's, else the English one, else the key itself (so
    /// that a missing message shows where it is missing instead of nothing).
    #[must_use]
    pub fn text(&'static self, key: &'static str) -> &'static str {
        match self.entry(key) {
            Some(Entry::Text(text)) => text,
            Some(Entry::Counted(forms)) => forms.values().next_back().map_or(key, String::as_str),
            None => key,
        }
    }

    /// The text of `key` with each `{name}` replaced by its value in `args`.
    ///
    /// # Examples
    /// ```
    /// use chainlab::i18n::english;
    /// assert_eq!(
    ///     english().fill("check.diagnosis.missing", &[("terms", "l2·cos(phi2)")]),
    ///     "missing: l2·cos(phi2)"
    /// );
    /// ```
    #[must_use]
    pub fn fill(&'static self, key: &'static str, args: &[(&str, &str)]) -> String {
        substitute(self.text(key), args)
    }

    /// The form of counted message `key` for `n` (as `{n}`), with `args` filled in.
    ///
    /// # Examples
    /// ```
    /// use chainlab::i18n::{catalogue, Language};
    /// let uk = catalogue(Language::Ukrainian);
    /// assert_eq!(uk.count("workbench.progress.correct", 7, &[("correct", "5")]), "5 з 7 кроків правильно");
    /// ```
    #[must_use]
    pub fn count(&'static self, key: &'static str, n: u64, args: &[(&str, &str)]) -> String {
        let category = self.language.plural(n);
        let text = match self.entry(key) {
            Some(Entry::Counted(forms)) => forms
                .get(&category)
                .or_else(|| forms.get(&Plural::Other))
                .or_else(|| forms.values().next_back())
                .map_or(key, String::as_str),
            Some(Entry::Text(text)) => text,
            None => key,
        };
        let n = n.to_string();
        let mut all = vec![("n", n.as_str())];
        all.extend_from_slice(args);
        substitute(text, &all)
    }

    /// `items` joined as a list in running text: "a, b and c".
    #[must_use]
    pub fn list(&'static self, items: &[String]) -> String {
        match items {
            [] => String::new(),
            [one] => one.clone(),
            [init @ .., last] => format!("{} {} {last}", init.join(", "), self.text("common.and")),
        }
    }
}

/// The `{name}` placeholders of `text`, in order.
#[must_use]
pub fn placeholders(text: &str) -> Vec<&str> {
    let mut names = Vec::new();
    let mut rest = text;
    while let Some(open) = rest.find('{') {
        let after = &rest[open + 1..];
        let Some(close) = after.find('}') else {
            break;
        };
        names.push(&after[..close]);
        rest = &after[close + 1..];
    }
    names
}

fn substitute(text: &str, args: &[(&str, &str)]) -> String {
    let mut out = String::with_capacity(text.len() + 16);
    let mut rest = text;
    while let Some(open) = rest.find('{') {
        out.push_str(&rest[..open]);
        let after = &rest[open + 1..];
        match after.find('}') {
            Some(close) => {
                let name = &after[..close];
                match args.iter().find(|(n, _)| *n == name) {
                    Some((_, value)) => out.push_str(value),
                    None => {
                        out.push('{');
                        out.push_str(name);
                        out.push('}');
                    }
                }
                rest = &after[close + 1..];
            }
            None => {
                out.push_str(&rest[open..]);
                rest = "";
            }
        }
    }
    out.push_str(rest);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn placeholders_are_filled_and_unknown_ones_kept() {
        assert_eq!(substitute("a {x} b {y}", &[("x", "1")]), "a 1 b {y}");
        assert_eq!(substitute("no close {x", &[("x", "1")]), "no close {x");
        assert_eq!(placeholders("{a} and {b}"), vec!["a", "b"]);
    }

    #[test]
    fn a_missing_key_shows_itself() {
        const MISSING: &str = "common.no-such-key";
        assert_eq!(english().text(MISSING), MISSING);
    }
}
