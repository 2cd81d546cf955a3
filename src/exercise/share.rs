//! Share links: an exercise's whole text in a URL fragment, `#e1.<data>`.
//!
//! `<data>` is the UTF-8 text, compressed with raw deflate (RFC 1951, no zlib header),
//! in base64url without padding. The `e1.` prefix is the link format's version. Nothing
//! is sent to a server: the fragment stays in the browser.

use super::base64url::{self, Base64Error};
use super::file::MAX_FILE_BYTES;
use crate::i18n::{msg, Message, UserMessage};

/// The prefix of a version-1 share link's data.
pub const SHARE_PREFIX: &str = "e1.";

/// The longest fragment [`decode`] reads, in characters: the base64url of an
/// incompressible file of [`MAX_FILE_BYTES`], with room for deflate's framing.
pub const MAX_FRAGMENT_CHARS: usize = (MAX_FILE_BYTES + MAX_FILE_BYTES / 64 + 64) / 3 * 4;

/// Why a share link cannot be read.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ShareError {
    /// The data does not start with a version this Chainlab reads (`e1.`).
    UnknownVersion {
        /// what it starts with (at most a few characters)
        found: String,
    },
    /// The data is longer than any exercise's link.
    TooLong {
        /// its length in characters
        length: usize,
    },
    /// The data is not base64url.
    BadBase64 {
        /// 1-based position of the problem in the fragment (the prefix counts)
        position: usize,
        /// what is wrong there
        error: Base64Error,
    },
    /// The data does not decompress: it was cut or changed.
    Corrupt,
    /// The data decompresses to more than an exercise file may hold.
    TooLarge,
    /// The text is not UTF-8.
    NotText,
}

/// What is wrong with the link.
impl UserMessage for ShareError {
    fn message(&self) -> Message {
        match self {
            Self::UnknownVersion { found } if found.is_empty() => {
                msg("exercise.share.empty").with("prefix", SHARE_PREFIX)
            }
            Self::UnknownVersion { found } => msg("exercise.share.unknown_version")
                .with("found", found.escape_debug())
                .with("prefix", SHARE_PREFIX),
            Self::TooLong { length } => msg("exercise.share.too_long")
                .with("length", length)
                .with("max", MAX_FRAGMENT_CHARS),
            Self::BadBase64 { position, error } => match error {
                Base64Error::Character { character, .. } => msg("exercise.share.bad_character")
                    .with("character", character.escape_debug())
                    .with("position", position),
                Base64Error::End { .. } => msg("exercise.share.bad_end").with("position", position),
            },
            Self::Corrupt => msg("exercise.share.corrupt"),
            Self::TooLarge => msg("exercise.share.too_large").with("max", MAX_FILE_BYTES),
            Self::NotText => msg("exercise.share.not_text"),
        }
    }
}

crate::display_in_english!(ShareError);

impl std::error::Error for ShareError {}

/// The share-link data of `exercise_text`: `e1.` and the base64url of its raw deflate.
///
/// Put it after the page's address and a `#`. The text is not checked: check it with
/// [`load`](super::load) first.
///
/// # Examples
/// ```
/// use chainlab::exercise::{decode, encode};
/// let link = encode("title = \"R-R\"\n");
/// assert!(link.starts_with("e1."));
/// assert_eq!(decode(&link)?, "title = \"R-R\"\n");
/// # Ok::<(), chainlab::exercise::ShareError>(())
/// ```
#[must_use]
pub fn encode(exercise_text: &str) -> String {
    let compressed = miniz_oxide::deflate::compress_to_vec(exercise_text.as_bytes(), 9);
    format!("{SHARE_PREFIX}{}", base64url::encode(&compressed))
}

/// The data after `prefix` in a link's fragment (a leading `#` and surrounding
/// whitespace ignored), or [`ShareError::UnknownVersion`] with its first characters.
pub(crate) fn link_data<'a>(fragment: &'a str, prefix: &str) -> Result<&'a str, ShareError> {
    let fragment = fragment.trim();
    let fragment = fragment.strip_prefix('#').unwrap_or(fragment);
    fragment
        .strip_prefix(prefix)
        .ok_or_else(|| ShareError::UnknownVersion {
            found: fragment.chars().take(8).collect(),
        })
}

/// The exercise text in share-link data made by [`encode`].
///
/// A leading `#` and surrounding whitespace are ignored, so the whole fragment of the
/// page's address can be passed. Decompression stops at [`MAX_FILE_BYTES`]: a small link
/// cannot make the page allocate more.
///
/// # Errors
/// A [`ShareError`]: an unknown version, bad base64 (with its position), corrupt data,
/// a text too large or not UTF-8. Never panics, whatever the input.
pub fn decode(fragment: &str) -> Result<String, ShareError> {
    let data = link_data(fragment, SHARE_PREFIX)?;
    let length = data.chars().count();
    if length > MAX_FRAGMENT_CHARS {
        return Err(ShareError::TooLong { length });
    }
    let compressed = base64url::decode(data).map_err(|error| {
        let index = match error {
            Base64Error::Character { index, .. } | Base64Error::End { index } => index,
        };
        ShareError::BadBase64 {
            position: SHARE_PREFIX.len() + index + 1,
            error,
        }
    })?;
    let bytes = miniz_oxide::inflate::decompress_to_vec_with_limit(&compressed, MAX_FILE_BYTES)
        .map_err(|e| match e.status {
            miniz_oxide::inflate::TINFLStatus::HasMoreOutput => ShareError::TooLarge,
            _ => ShareError::Corrupt,
        })?;
    String::from_utf8(bytes).map_err(|_| ShareError::NotText)
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn errors_say_what_is_wrong() {
        assert!(matches!(
            decode("e2.abc"),
            Err(ShareError::UnknownVersion { .. })
        ));
        assert!(decode("").unwrap_err().to_string().contains("no exercise"));
        let e = decode("#e1.ab!c").unwrap_err();
        assert!(
            matches!(e, ShareError::BadBase64 { position: 6, .. }),
            "{e:?}"
        );
        assert!(e.to_string().contains("position 6"), "{e}");
        assert_eq!(decode("e1.AAAA"), Err(ShareError::Corrupt));
        let bomb = miniz_oxide::deflate::compress_to_vec(&vec![b'a'; MAX_FILE_BYTES + 1], 9);
        let link = format!("{SHARE_PREFIX}{}", base64url::encode(&bomb));
        assert_eq!(decode(&link), Err(ShareError::TooLarge));
        let not_text = miniz_oxide::deflate::compress_to_vec(&[0xff, 0xfe], 9);
        let link = format!("{SHARE_PREFIX}{}", base64url::encode(&not_text));
        assert_eq!(decode(&link), Err(ShareError::NotText));
        let long = format!("{SHARE_PREFIX}{}", "A".repeat(MAX_FRAGMENT_CHARS + 1));
        assert!(matches!(decode(&long), Err(ShareError::TooLong { .. })));
    }

    #[test]
    fn exactly_the_largest_file_passes() {
        let text = "x".repeat(MAX_FILE_BYTES);
        assert_eq!(decode(&encode(&text)).unwrap(), text);
    }
}
