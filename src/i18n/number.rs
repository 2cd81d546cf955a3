//! Numbers as a reader of each language reads them: English `1,234.5`, Slovak and
//! Ukrainian `1 234,5` (a decimal comma, a no-break space between thousands, as CLDR
//! gives them). Only for reading: entries, fields and files are typed and written with a
//! dot whatever the language.

use super::language::Language;

/// The no-break space between groups of thousands in Slovak and Ukrainian.
const NO_BREAK_SPACE: char = '\u{a0}';

impl Language {
    /// The decimal separator: `.` in English, `,` in Slovak and Ukrainian.
    #[must_use]
    pub fn decimal_separator(self) -> char {
        match self {
            Self::English => '.',
            Self::Slovak | Self::Ukrainian => ',',
        }
    }

    /// What separates numbers in a list: `,` in English, `;` where the decimal
    /// separator is a comma (`[0,5; 1,25]`).
    #[must_use]
    pub fn list_separator(self) -> char {
        match self.decimal_separator() {
            ',' => ';',
            _ => ',',
        }
    }

    /// The separator between groups of three digits: `,` in English, a no-break space
    /// in Slovak and Ukrainian.
    #[must_use]
    pub fn group_separator(self) -> char {
        match self {
            Self::English => ',',
            Self::Slovak | Self::Ukrainian => NO_BREAK_SPACE,
        }
    }
}

/// The whole number `n` with its thousands grouped: `199,809` (English), `199 809`
/// (Slovak, Ukrainian; a no-break space).
///
/// # Examples
/// ```
/// use chainlab::i18n::{integer, Language};
/// assert_eq!(integer(199_809, Language::English), "199,809");
/// assert_eq!(integer(199_809, Language::Slovak), "199\u{a0}809");
/// assert_eq!(integer(999, Language::Ukrainian), "999");
/// ```
#[must_use]
pub fn integer(n: u64, language: Language) -> String {
    group(&n.to_string(), language.group_separator())
}

/// `x` with `decimals` decimals in the reader's language, never `-0.00`: a value that
/// rounds to zero has no sign. The thousands are not grouped (a matrix's entries line up
/// as they are). NaN and the infinities are `NaN`, `inf`, `-inf`.
///
/// # Examples
/// ```
/// use chainlab::i18n::{fixed, Language};
/// assert_eq!(fixed(0.25, 6, Language::English), "0.250000");
/// assert_eq!(fixed(-0.25, 3, Language::Slovak), "-0,250");
/// assert_eq!(fixed(-1e-12, 2, Language::Ukrainian), "0,00");
/// ```
#[must_use]
pub fn fixed(x: f64, decimals: usize, language: Language) -> String {
    if !x.is_finite() {
        return x.to_string();
    }
    let s = format!("{x:.decimals$}");
    let s = match s.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        _ => s,
    };
    with_decimal_separator(&s, language)
}

/// A number given by the user or a file (a time, a parameter) in the reader's language,
/// as short as it reads back the same: `2.5` (English), `2,5` (Slovak, Ukrainian).
///
/// # Examples
/// ```
/// use chainlab::i18n::{shortest, Language};
/// assert_eq!(shortest(2.5, Language::English), "2.5");
/// assert_eq!(shortest(2.5, Language::Slovak), "2,5");
/// assert_eq!(shortest(10.0, Language::Ukrainian), "10");
/// ```
#[must_use]
pub fn shortest(x: f64, language: Language) -> String {
    with_decimal_separator(&format!("{x}"), language)
}

/// Every `.` of a number printed by Rust as the language's decimal separator.
#[must_use]
pub fn with_decimal_separator(number: &str, language: Language) -> String {
    let separator = language.decimal_separator();
    if separator == '.' {
        number.to_string()
    } else {
        number.replace('.', &separator.to_string())
    }
}

fn group(digits: &str, separator: char) -> String {
    let mut out = String::with_capacity(digits.len() + digits.len() / 3 * 2);
    let n = digits.chars().count();
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (n - i).is_multiple_of(3) {
            out.push(separator);
        }
        out.push(c);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thousands_are_grouped_in_threes_from_the_right() {
        let cases = [
            (0, "0"),
            (7, "7"),
            (999, "999"),
            (1_000, "1,000"),
            (12_345, "12,345"),
            (199_809, "199,809"),
            (1_000_000, "1,000,000"),
        ];
        for (n, english) in cases {
            assert_eq!(integer(n, Language::English), english);
            let spaced = english.replace(',', "\u{a0}");
            assert_eq!(integer(n, Language::Slovak), spaced);
            assert_eq!(integer(n, Language::Ukrainian), spaced);
        }
    }

    #[test]
    fn decimals_use_the_languages_separator_and_read_back() {
        for x in [0.0, 1.5, -0.123_456_7, 1234.5, -987.654_321, 1e-7, 3.0] {
            let en = fixed(x, 6, Language::English);
            let sk = fixed(x, 6, Language::Slovak);
            assert!(!sk.contains('.'), "{sk}");
            assert_eq!(sk.replace(',', "."), en);
            let read: f64 = en.parse().unwrap_or(f64::NAN);
            assert!((read - x).abs() <= 5e-7, "{en} for {x}");
            assert_eq!(
                shortest(x, Language::Ukrainian).replace(',', "."),
                format!("{x}")
            );
        }
    }

    #[test]
    fn nothing_rounds_to_minus_zero() {
        for language in Language::ALL {
            assert_eq!(fixed(-4e-7, 6, language), fixed(0.0, 6, language));
            assert_eq!(fixed(-0.0, 3, language), fixed(0.0, 3, language));
            assert!(fixed(-6e-7, 6, language).starts_with('-'));
        }
        assert_eq!(fixed(f64::NAN, 6, Language::Slovak), "NaN");
        assert_eq!(fixed(f64::NEG_INFINITY, 6, Language::Slovak), "-inf");
    }
}
