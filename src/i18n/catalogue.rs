//! A language's catalogue: every message of the page under a dotted key
//! (`workbench.check`), read from the TOML files of `src/i18n/<code>/`: compiled in as
//! build.rs writes them ([`super::records`]: no TOML parser at run time), or fetched by
//! the page as TOML ([`provide`], whose reader the page has in a part of its own).

use std::collections::BTreeMap;
use std::fmt;
use std::sync::OnceLock;

use super::language::{Language, Plural};
use super::records;

macro_rules! sections {
    ($($name:literal),* $(,)?) => {
        /// The catalogue's sections: one file per section and language,
        /// `src/i18n/<code>/<section>.toml`, its keys starting `<section>.`.
        pub const SECTIONS: &[&str] = &[$($name),*];

        /// The files compiled in, as build.rs writes their records: every language's
        /// natively; on the page only English, the others being fetched when chosen
        /// ([`provide`]).
        fn sources(language: Language) -> Option<&'static [(&'static str, &'static str)]> {
            match language {
                Language::English => Some(&[$(($name, include_str!(concat!(env!("OUT_DIR"), "/i18n/en/", $name, ".txt")))),*]),
                #[cfg(not(target_arch = "wasm32"))]
                Language::Slovak => Some(&[$(($name, include_str!(concat!(env!("OUT_DIR"), "/i18n/sk/", $name, ".txt")))),*]),
                #[cfg(not(target_arch = "wasm32"))]
                Language::Ukrainian => Some(&[$(($name, include_str!(concat!(env!("OUT_DIR"), "/i18n/uk/", $name, ".txt")))),*]),
                #[cfg(target_arch = "wasm32")]
                _ => None,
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
    "ux7",
    "split",
    "hand_in"
);

/// One message: a text, or one text per plural category for a counted message.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Entry {
    /// A text, with `{name}` placeholders.
    Text(String),
    /// A counted message: the text for each plural category given.
    Counted(BTreeMap<Plural, String>),
}

/// Why a catalogue file cannot be read (found by the tests for the files themselves; on
/// the page also a file that could not be fetched).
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
///
/// Each section's file is read when one of its keys is first asked for (the page's
/// first screen needs few of them; reading all of English took a tenth of its start):
/// the compiled-in files are known to read (tests/i18n.rs reads each), and
/// [`Catalogue::read`] and [`provide`] read every file at once, to report errors.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Catalogue {
    language: Language,
    /// One per section of [`SECTIONS`], in its order.
    sections: Vec<Section>,
    /// Every section's messages together, made when asked for ([`Self::entries`]).
    all: OnceLock<BTreeMap<String, Entry>>,
    /// Every section's same-as-English keys together ([`Self::same_as_english`]).
    all_same: OnceLock<Vec<String>>,
}

/// One section's file and what was read of it.
#[derive(Debug, Clone, PartialEq, Eq)]
struct Section {
    name: &'static str,
    source: Option<Source>,
    read: OnceLock<Read>,
}

/// A file's records ([`super::records`]).
#[derive(Debug, Clone, PartialEq, Eq)]
enum Source {
    /// Compiled in.
    Compiled(&'static str),
    /// Fetched by the page (its TOML read by [`provide`]).
    Fetched(String),
}

/// A section's messages, and what could not be read of its file.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
struct Read {
    entries: BTreeMap<String, Entry>,
    /// Keys whose text is rightly the same as the English one (`figures.svg`).
    same_as_english: Vec<String>,
    error: Option<String>,
}

impl Section {
    fn read(&self) -> &Read {
        self.read.get_or_init(|| {
            let mut read = Read::default();
            read.error = match &self.source {
                Some(Source::Compiled(text)) => read.add(text),
                Some(Source::Fetched(text)) => read.add(text),
                None => Some("the file is missing".to_string()),
            };
            read
        })
    }
}

static READ: [OnceLock<Catalogue>; 3] = [OnceLock::new(), OnceLock::new(), OnceLock::new()];

fn slot(language: Language) -> &'static OnceLock<Catalogue> {
    let index = Language::ALL
        .iter()
        .position(|l| *l == language)
        .unwrap_or(0);
    &READ[index]
}

/// The catalogue of `language`, made once; each of its files is read at the first use
/// of one of its keys.
///
/// A file that cannot be read leaves its keys to the English text (the tests make sure
/// every file can be read). On the page, a language whose files are not there yet
/// ([`is_available`], [`provide`]) reads English.
///
/// # Examples
/// ```
/// use chainlab::i18n::{catalogue, Language};
/// assert_eq!(catalogue(Language::Slovak).text("common.and"), "a");
/// ```
#[must_use]
pub fn catalogue(language: Language) -> &'static Catalogue {
    let slot = slot(language);
    if let Some(read) = slot.get() {
        return read;
    }
    match sources(language) {
        Some(files) => slot.get_or_init(|| {
            Catalogue::new(
                language,
                files.iter().map(|(s, t)| (*s, Some(Source::Compiled(t)))),
            )
        }),
        None => english(),
    }
}

/// Whether the messages of `language` are there: always natively, and on the page for
/// English and for a language whose files were [`provide`]d.
#[must_use]
pub fn is_available(language: Language) -> bool {
    slot(language).get().is_some() || sources(language).is_some()
}

/// [`provide`]'s type, as the page's parts hand it out.
pub type Provide = fn(Language, &[(&str, &str)]) -> Result<(), Vec<CatalogueError>>;

/// Gives the catalogue of `language` its files' texts, by section (`("workbench",
/// text)`), as the page fetches them from `i18n/<code>/<section>.toml` beside it. Once
/// given (or read), a catalogue stays: later calls change nothing. (The TOML reader: on
/// the page only in parts, `ui::language` and `ui::checking`.)
///
/// # Errors
/// Each file that is missing from `files` or cannot be read, as [`Catalogue::read`]
/// reports it; the catalogue then keeps what could be read, the rest reading English.
pub fn provide(language: Language, files: &[(&str, &str)]) -> Result<(), Vec<CatalogueError>> {
    let catalogue = Catalogue::new(
        language,
        SECTIONS.iter().map(|section| {
            let text = files.iter().find(|(s, _)| s == section);
            (
                *section,
                text.map(|(_, t)| Source::Fetched(records::records(section, t))),
            )
        }),
    );
    let errors = catalogue.errors();
    let _ = slot(language).set(catalogue);
    if errors.is_empty() {
        Ok(())
    } else {
        Err(errors)
    }
}

/// The English catalogue, in which every key is (what the core's `Display` texts use).
#[must_use]
pub fn english() -> &'static Catalogue {
    catalogue(Language::English)
}

impl Catalogue {
    /// Reads the compiled-in files of `language`, every one of them; on errors, what
    /// could be read and the errors.
    ///
    /// # Errors
    /// Each file that is not TOML, a key outside its file's section, a value that is
    /// neither a text nor a table of plural forms.
    pub fn read(language: Language) -> Result<Self, (Self, Vec<CatalogueError>)> {
        let files = sources(language).unwrap_or_default();
        let catalogue = Self::new(
            language,
            files.iter().map(|(s, t)| (*s, Some(Source::Compiled(t)))),
        );
        let errors = catalogue.errors();
        if errors.is_empty() {
            Ok(catalogue)
        } else {
            Err((catalogue, errors))
        }
    }

    /// A catalogue of the sections' files (`None`: missing), none read yet.
    fn new(
        language: Language,
        files: impl Iterator<Item = (&'static str, Option<Source>)>,
    ) -> Self {
        Self {
            language,
            sections: files
                .map(|(name, source)| Section {
                    name,
                    source,
                    read: OnceLock::new(),
                })
                .collect(),
            all: OnceLock::new(),
            all_same: OnceLock::new(),
        }
    }

    /// Reads every file: what could not be read of each.
    fn errors(&self) -> Vec<CatalogueError> {
        self.sections
            .iter()
            .filter_map(|section| {
                let message = section.read().error.clone()?;
                Some(CatalogueError {
                    file: format!("{}/{}.toml", self.language.code(), section.name),
                    message,
                })
            })
            .collect()
    }

    /// The section of `key` (`workbench` of `workbench.check`), read.
    fn section_of(&self, key: &str) -> Option<&Read> {
        let name = key.split_once('.').map_or(key, |(s, _)| s);
        self.sections
            .iter()
            .find(|s| s.name == name)
            .map(Section::read)
    }
}

impl Read {
    /// Reads a file's records; what could not be read of it.
    fn add(&mut self, records: &str) -> Option<String> {
        // The counted message whose forms are being read.
        let mut counted: Option<(String, BTreeMap<Plural, String>)> = None;
        for line in records.lines() {
            let fields: Vec<String> = line.split('\t').map(unescape).collect();
            let field = |i: usize| fields.get(i).cloned().unwrap_or_default();
            if let Some((key, forms)) =
                counted.take_if(|(key, _)| fields[0] != "c" || *key != field(1))
            {
                self.entries.insert(key, Entry::Counted(forms));
            }
            match fields[0].as_str() {
                "t" => {
                    self.entries.insert(field(1), Entry::Text(field(2)));
                }
                "c" => {
                    let form = field(2);
                    let Some(plural) = Plural::ALL.into_iter().find(|p| p.name() == form) else {
                        return Some(format!("{}: '{form}' is not a plural form", field(1)));
                    };
                    counted
                        .get_or_insert_with(|| (field(1), BTreeMap::new()))
                        .1
                        .insert(plural, field(3));
                }
                "s" => self.same_as_english.push(field(1)),
                "e" => return Some(field(1)),
                _ => return Some(format!("not a catalogue record: {line}")),
            }
        }
        if let Some((key, forms)) = counted {
            self.entries.insert(key, Entry::Counted(forms));
        }
        None
    }
}

/// A record's field as written: `\\`, `\t`, `\n` back to what they stand for.
fn unescape(field: &str) -> String {
    if !field.contains('\\') {
        return field.to_string();
    }
    let mut out = String::with_capacity(field.len());
    let mut chars = field.chars();
    while let Some(c) = chars.next() {
        match (c, c == '\\') {
            (_, true) => match chars.next() {
                Some('t') => out.push('\t'),
                Some('n') => out.push('\n'),
                Some(other) => out.push(other),
                None => out.push('\\'),
            },
            (c, false) => out.push(c),
        }
    }
    out
}

impl Catalogue {
    /// The language.
    #[must_use]
    pub fn language(&self) -> Language {
        self.language
    }

    /// Every key and its message (every file read).
    #[must_use]
    pub fn entries(&self) -> &BTreeMap<String, Entry> {
        self.all.get_or_init(|| {
            let sections = self.sections.iter().map(Section::read);
            sections.flat_map(|r| r.entries.clone()).collect()
        })
    }

    /// The keys marked as rightly the same text as in English (every file read).
    #[must_use]
    pub fn same_as_english(&self) -> &[String] {
        self.all_same.get_or_init(|| {
            let sections = self.sections.iter().map(Section::read);
            sections.flat_map(|r| r.same_as_english.clone()).collect()
        })
    }

    fn own_entry(&self, key: &str) -> Option<&Entry> {
        self.section_of(key)?.entries.get(key)
    }

    fn entry(&'static self, key: &str) -> Option<&'static Entry> {
        self.own_entry(key).or_else(|| {
            (self.language != Language::English)
                .then(|| english().own_entry(key))
                .flatten()
        })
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
    fn fetched_files_make_a_catalogue_and_a_missing_one_is_reported() {
        let common = Source::Fetched(records::records("common", include_str!("sk/common.toml")));
        let catalogue = Catalogue::new(
            Language::Slovak,
            [("common", Some(common)), ("workbench", None)].into_iter(),
        );
        assert_eq!(
            catalogue.own_entry("common.and"),
            Some(&Entry::Text("a".into()))
        );
        let errors = catalogue.errors();
        assert_eq!(errors.len(), 1);
        assert_eq!(errors[0].file, "sk/workbench.toml");
        assert!(errors[0].message.contains("missing"), "{}", errors[0]);
        let broken = Source::Fetched(records::records("common", "x = ["));
        let catalogue = Catalogue::new(Language::Slovak, [("common", Some(broken))].into_iter());
        assert_eq!(catalogue.errors().len(), 1, "not TOML");
    }

    #[test]
    fn records_keep_tabs_line_breaks_and_backslashes() {
        let source = "a = \"x\\ty\\nz \\\\ w\"\nn = { one = \"1\\t\", other = \"{n}\" }\nsame_as_english = [\"a\"]\n";
        let mut read = Read::default();
        assert_eq!(read.add(&records::records("s", source)), None);
        assert_eq!(read.entries["s.a"], Entry::Text("x\ty\nz \\ w".into()));
        let forms = BTreeMap::from([
            (Plural::One, "1\t".to_string()),
            (Plural::Other, "{n}".into()),
        ]);
        assert_eq!(read.entries["s.n"], Entry::Counted(forms));
        assert_eq!(read.same_as_english, ["s.a"]);
        let bad = records::records("s", "n = { one = \"1\", other = \"2\", lots = \"3\" }");
        let mut read = Read::default();
        let error = read.add(&bad).unwrap();
        assert!(error.contains("'lots' is not a plural form"), "{error}");
        assert!(
            read.entries.is_empty(),
            "a counted message is all there or not at all"
        );
    }

    #[test]
    fn records_name_the_plural_forms_as_the_catalogue() {
        assert_eq!(
            records::PLURAL_NAMES.to_vec(),
            Plural::ALL.map(Plural::name).to_vec()
        );
    }

    #[test]
    fn fetched_files_read_as_the_compiled_in_ones() {
        // The page's part reads TOML into records; build.rs wrote the compiled-in ones.
        let fetched = [
            ("common", include_str!("sk/common.toml")),
            ("steps", include_str!("sk/steps.toml")),
        ];
        for (section, toml) in fetched {
            let compiled = sources(Language::Slovak)
                .unwrap()
                .iter()
                .find(|(s, _)| *s == section)
                .unwrap()
                .1;
            assert_eq!(records::records(section, toml), compiled, "{section}");
        }
    }

    #[test]
    fn a_missing_key_shows_itself() {
        const MISSING: &str = "common.no-such-key";
        assert_eq!(english().text(MISSING), MISSING);
    }
}
