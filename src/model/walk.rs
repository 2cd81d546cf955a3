//! A TOML document read by hand: toml's parsed tables (every key and value with its
//! span) walked once, with typed getters whose errors say what was expected, at the key
//! or value that is wrong. The chain, exercise and catalogue readers share this one
//! copy; a serde derive per file type compiled a deserializer per field type (the
//! page's wasm was 15 % TOML and serde, BENCHMARKS.md 2026-12-17).
//!
//! The messages are serde's where serde's say it plainly (`missing field `name``,
//! `unknown field `foo`, expected `ops` or `dh``, `invalid type: integer `3`, expected
//! a string`), with the kinds of value in words instead of Rust's type names.

use std::ops::Range;

use crate::text::comma_separated;
use indexmap::IndexMap;
use toml::de::{DeTable, DeValue};
use toml::Spanned;

/// A value of the document, with its span.
pub(crate) type Value<'i> = Spanned<DeValue<'i>>;

/// What is wrong, and the bytes of the file where.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct Bad {
    /// The bytes of the key or value that is wrong.
    pub(crate) span: Range<usize>,
    /// What is wrong.
    pub(crate) message: String,
}

impl Bad {
    pub(crate) fn new(span: Range<usize>, message: impl Into<String>) -> Self {
        Self {
            span,
            message: message.into(),
        }
    }
}

/// Parses a TOML document; a syntax error at its place, with toml's message.
pub(crate) fn parse(text: &str) -> Result<Spanned<DeTable<'_>>, Bad> {
    DeTable::parse(text).map_err(|e| Bad {
        span: e.span().unwrap_or(0..0),
        message: e.message().trim().to_string(),
    })
}

/// The value as serde names what it found: `integer `3``, `string "x"`, `a table`.
fn found(value: &DeValue<'_>) -> String {
    match value {
        DeValue::String(s) => format!("string {s:?}"),
        DeValue::Integer(i) => format!("integer `{i}`"),
        DeValue::Float(x) => format!("floating point `{x}`"),
        DeValue::Boolean(b) => format!("boolean `{b}`"),
        DeValue::Datetime(d) => format!("date `{d}`"),
        DeValue::Array(_) => "an array".to_string(),
        DeValue::Table(_) => "a table".to_string(),
    }
}

/// `invalid type: integer `3`, expected a string`, at the value.
pub(crate) fn invalid(value: &Value<'_>, expected: &str) -> Bad {
    Bad::new(
        value.span(),
        format!(
            "invalid type: {}, expected {expected}",
            found(value.get_ref())
        ),
    )
}

/// A string.
pub(crate) fn string<'a>(value: &'a Value<'_>) -> Result<&'a str, Bad> {
    match value.get_ref() {
        DeValue::String(s) => Ok(s),
        _ => Err(invalid(value, "a string")),
    }
}

/// A whole number of 64 bits (`FORMAT_VERSION`s, seeds' versions).
pub(crate) fn integer(value: &Value<'_>) -> Result<i64, Bad> {
    match value.get_ref() {
        DeValue::Integer(i) => i64::from_str_radix(i.as_str(), i.radix())
            .map_err(|_| Bad::new(value.span(), format!("the integer {i} is too large"))),
        _ => Err(invalid(value, "an integer")),
    }
}

/// A number, written as an integer or a float; `None` for another kind of value.
pub(crate) fn as_number(value: &Value<'_>) -> Option<Result<f64, Bad>> {
    match value.get_ref() {
        DeValue::Float(x) => Some(match x.as_str().parse::<f64>() {
            // As toml: `1e999` overflows, `inf` is written so (and `nan` is a number).
            Ok(v) if !v.is_infinite() || x.as_str().contains("inf") => Ok(v),
            _ => Err(Bad::new(value.span(), "floating-point number overflowed")),
        }),
        #[allow(clippy::cast_precision_loss)]
        DeValue::Integer(i) => Some(
            i128::from_str_radix(i.as_str(), i.radix())
                .map(|n| n as f64)
                .map_err(|_| Bad::new(value.span(), "integer number overflowed")),
        ),
        _ => None,
    }
}

/// A number, written as an integer or a float.
pub(crate) fn number(value: &Value<'_>) -> Result<f64, Bad> {
    as_number(value).unwrap_or_else(|| Err(invalid(value, "a number")))
}

/// `true` or `false`.
pub(crate) fn boolean(value: &Value<'_>) -> Result<bool, Bad> {
    match value.get_ref() {
        DeValue::Boolean(b) => Ok(*b),
        _ => Err(invalid(value, "a boolean")),
    }
}

/// An array's items.
pub(crate) fn array<'a, 'i>(value: &'a Value<'i>) -> Result<&'a [Value<'i>], Bad> {
    match value.get_ref() {
        DeValue::Array(items) => Ok(items),
        _ => Err(invalid(value, "an array")),
    }
}

/// An array whose every item is read by `item`.
pub(crate) fn array_of<'a, 'i, T>(
    value: &'a Value<'i>,
    item: impl Fn(&'a Value<'i>) -> Result<T, Bad>,
) -> Result<Vec<T>, Bad> {
    array(value)?.iter().map(item).collect()
}

/// A table's entries by key, in the file's order, each value read by `read`.
pub(crate) fn by_key<'a, 'i, T>(
    value: &'a Value<'i>,
    read: impl Fn(&'a Value<'i>) -> Result<T, Bad>,
) -> Result<IndexMap<String, T>, Bad> {
    Table::of(value)?
        .entries()
        .map(|(k, _, v)| Ok((k.to_string(), read(v)?)))
        .collect()
}

/// `read`'s value with the span it was read from.
pub(crate) fn spanned<'a, 'i, T>(
    value: &'a Value<'i>,
    read: impl FnOnce(&'a Value<'i>) -> Result<T, Bad>,
) -> Result<Spanned<T>, Bad> {
    Ok(Spanned::new(value.span(), read(value)?))
}

/// A table of the document, with its span.
#[derive(Clone, Copy)]
pub(crate) struct Table<'a, 'i> {
    span: (usize, usize),
    entries: &'a DeTable<'i>,
}

impl<'a, 'i> Table<'a, 'i> {
    /// The whole document.
    pub(crate) fn root(document: &'a Spanned<DeTable<'i>>) -> Self {
        let span = document.span();
        Self {
            span: (span.start, span.end),
            entries: document.get_ref(),
        }
    }

    /// A table value; any other value is the wrong kind.
    pub(crate) fn of(value: &'a Value<'i>) -> Result<Self, Bad> {
        match value.get_ref() {
            DeValue::Table(entries) => {
                let span = value.span();
                Ok(Self {
                    span: (span.start, span.end),
                    entries,
                })
            }
            _ => Err(invalid(value, "a table")),
        }
    }

    /// Where the table is written.
    pub(crate) fn span(&self) -> Range<usize> {
        self.span.0..self.span.1
    }

    /// The first key that is not one of `fields`, as an error at that key.
    pub(crate) fn only(&self, fields: &[&str]) -> Result<(), Bad> {
        self.keys_among(None, fields)
    }

    /// As [`only`](Self::only), for a table whose key `tag` says which `fields` it has
    /// (`law = "linear"`): the message lists `fields`.
    pub(crate) fn only_beside(&self, tag: &str, fields: &[&str]) -> Result<(), Bad> {
        self.keys_among(Some(tag), fields)
    }

    fn keys_among(&self, tag: Option<&str>, fields: &[&str]) -> Result<(), Bad> {
        let Some(key) = self.entries.keys().find(|k| {
            let k: &str = k.get_ref();
            tag != Some(k) && !fields.contains(&k)
        }) else {
            return Ok(());
        };
        let expected = match fields {
            [] => "there are no fields".to_string(),
            [one] => format!("expected `{one}`"),
            [a, b] => format!("expected `{a}` or `{b}`"),
            more => format!(
                "expected one of {}",
                comma_separated(more.iter().map(|f| format!("`{f}`")))
            ),
        };
        Err(Bad::new(
            key.span(),
            format!("unknown field `{}`, {expected}", key.get_ref()),
        ))
    }

    /// The value at `key`, if written.
    pub(crate) fn get(&self, key: &str) -> Option<&'a Value<'i>> {
        self.entries.get(key)
    }

    /// The value at `key`; a missing key is an error at the table.
    pub(crate) fn required(&self, key: &str) -> Result<&'a Value<'i>, Bad> {
        self.get(key)
            .ok_or_else(|| Bad::new(self.span(), format!("missing field `{key}`")))
    }

    /// `read`'s value at `key`, if written.
    pub(crate) fn optional<T>(
        &self,
        key: &str,
        read: impl FnOnce(&'a Value<'i>) -> Result<T, Bad>,
    ) -> Result<Option<T>, Bad> {
        self.get(key).map(read).transpose()
    }

    /// The keys and values in the file's order, each key with its span.
    pub(crate) fn entries(&self) -> impl Iterator<Item = (&'a str, Range<usize>, &'a Value<'i>)> {
        self.entries
            .iter()
            .map(|(k, v)| (k.get_ref().as_ref(), k.span(), v))
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    fn root(text: &str) -> Spanned<DeTable<'_>> {
        parse(text).unwrap()
    }

    #[test]
    fn kinds_are_read_or_named_at_their_value() {
        let doc = root(
            "a = \"x\"\nb = 3\nc = 2.5\nd = true\ne = [1, 2]\nf = 0x10\ng = 1e999\nh = nan\ni = -inf\n",
        );
        let t = Table::root(&doc);
        assert_eq!(string(t.get("a").unwrap()), Ok("x"));
        assert_eq!(integer(t.get("b").unwrap()), Ok(3));
        assert_eq!(number(t.get("b").unwrap()), Ok(3.0));
        assert_eq!(number(t.get("c").unwrap()), Ok(2.5));
        assert_eq!(number(t.get("f").unwrap()), Ok(16.0));
        assert_eq!(boolean(t.get("d").unwrap()), Ok(true));
        assert_eq!(array_of(t.get("e").unwrap(), number), Ok(vec![1.0, 2.0]));
        let e = string(t.get("b").unwrap()).unwrap_err();
        assert_eq!(e.message, "invalid type: integer `3`, expected a string");
        assert_eq!(e.span, 12..13);
        let e = integer(t.get("c").unwrap()).unwrap_err();
        assert_eq!(
            e.message,
            "invalid type: floating point `2.5`, expected an integer"
        );
        assert_eq!(
            number(t.get("g").unwrap()).unwrap_err().message,
            "floating-point number overflowed"
        );
        assert!(number(t.get("h").unwrap()).unwrap().is_nan());
        assert_eq!(number(t.get("i").unwrap()), Ok(f64::NEG_INFINITY));
        let e = Table::of(t.get("e").unwrap()).err().unwrap();
        assert_eq!(e.message, "invalid type: an array, expected a table");
    }

    #[test]
    fn unknown_and_missing_keys_are_placed() {
        let text = "[t]\nops = 1\nfoo = 2\n";
        let doc = root(text);
        let t = Table::of(Table::root(&doc).get("t").unwrap()).unwrap();
        let e = t.only(&["ops", "dh"]).unwrap_err();
        assert_eq!(e.message, "unknown field `foo`, expected `ops` or `dh`");
        assert_eq!(&text[e.span], "foo");
        assert_eq!(
            t.only(&["ops", "dh", "x"]).unwrap_err().message,
            "unknown field `foo`, expected one of `ops`, `dh`, `x`"
        );
        assert!(t.only(&["ops", "foo"]).is_ok());
        let e = t.required("dh").unwrap_err();
        assert_eq!(e.message, "missing field `dh`");
        assert_eq!(e.span, t.span());
    }

    #[test]
    fn syntax_errors_keep_tomls_message_and_place() {
        let e = parse("a = = 1\n").unwrap_err();
        assert!(e.span.start >= 4, "{e:?}");
        assert!(!e.message.is_empty());
    }
}
