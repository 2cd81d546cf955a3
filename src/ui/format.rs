//! How numbers are printed on the page: for reading, in the reader's language
//! ([`crate::i18n::fixed`]: a decimal comma in Slovak and Ukrainian); in fields and
//! attributes, as they are typed, with a dot ([`shortest`]).

use crate::i18n::Language;

/// The number of decimals every computed number is printed with.
pub const DECIMALS: usize = 6;

/// `x` with [`DECIMALS`] decimals for a reader of `language`, never `-0.000000`
/// (`0.250000`, `0,250000`).
#[must_use]
pub fn fixed_in(x: f64, language: Language) -> String {
    crate::i18n::fixed(x, DECIMALS, language)
}

/// `x` with `decimals` decimals for a reader of `language`.
#[must_use]
pub fn decimals_in(x: f64, decimals: usize, language: Language) -> String {
    crate::i18n::fixed(x, decimals, language)
}

/// A number given by the user or a model file, as short as reads back the same, for a
/// reader of `language` (`2.5`, `2,5`).
#[must_use]
pub fn shortest_in(x: f64, language: Language) -> String {
    crate::i18n::shortest(x, language)
}

/// A count with its thousands grouped for a reader of `language` (`199,809`,
/// `199 809`).
#[must_use]
pub fn integer_in(n: usize, language: Language) -> String {
    crate::i18n::integer(n as u64, language)
}

/// A number given by the user or a model file (a time, a grid bound, a parameter) as a
/// student types it, whatever the language: the shortest decimal that reads back as the
/// same number, with a dot (`1`, `2.5`, `0.001`). For fields' values and attributes.
#[must_use]
pub fn shortest(x: f64) -> String {
    format!("{x}")
}
