//! Translations: the page's messages in English, Slovak and Ukrainian.
//!
//! Every text the page shows comes from a catalogue under a dotted key; the catalogues
//! are TOML files, one per section and language (`src/i18n/sk/workbench.toml`), compiled
//! in (on the page English only: the page fetches another language's files, copied beside
//! it as `i18n/<code>/<section>.toml`, when it is chosen). A counted message gives one text per plural category of its language
//! (`one`/`other` in English, `one`/`few`/`other` in Slovak, `one`/`few`/`many` in
//! Ukrainian). `tests/it/i18n.rs` checks that every language has every key with the same
//! placeholders, and that every key the code asks for exists. A [`Message`] keeps a key and its
//! arguments, for errors made before the language they are shown in is known.
//!
//! ```
//! use chainlab::i18n::{catalogue, Language};
//! let sk = catalogue(Language::Slovak);
//! assert_eq!(sk.list(&["x".into(), "y".into(), "z".into()]), "x, y a z");
//! ```

mod catalogue;
mod language;
mod message;
mod number;
mod records;

pub use catalogue::{
    catalogue, english, is_available, placeholders, provide, Catalogue, CatalogueError, Entry,
    Provide, SECTIONS,
};
pub use language::{Language, Plural};
pub use message::{msg, Arg, Message, UserMessage};
pub use number::{fixed, integer, shortest, with_decimal_separator};
