//! A draft kept in the browser: versioned JSON, and what to do with stored text that
//! cannot be read.

use super::*;

/// The version of the stored JSON this code writes and reads.
pub const DRAFT_FORMAT_VERSION: u32 = 1;

/// Why stored text is not a draft this version can read.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum StoredDraftError {
    /// Not JSON at all.
    NotJson {
        /// The JSON parser's message.
        message: String,
    },
    /// JSON without a numeric `version` field.
    NoVersion,
    /// A version this code does not know.
    UnsupportedVersion {
        /// The stored version.
        found: u64,
    },
    /// The right version, but the fields are not what it has.
    Invalid {
        /// The parser's message.
        message: String,
    },
}

impl StoredDraftError {
    /// Why the stored chain cannot be read, in the language of `cat` (the JSON parser's
    /// own words stay as they are).
    #[must_use]
    pub fn message(&self, cat: &'static Catalogue) -> String {
        match self {
            Self::NotJson { message } => {
                cat.fill("editor.stored.not_json", &[("message", message)])
            }
            Self::NoVersion => cat.text("editor.stored.no_version").to_string(),
            Self::UnsupportedVersion { found } => {
                let (found, version) = (found.to_string(), DRAFT_FORMAT_VERSION.to_string());
                let args = [("found", found.as_str()), ("version", version.as_str())];
                cat.fill("editor.stored.unsupported_version", &args)
            }
            Self::Invalid { message } => cat.fill("editor.stored.invalid", &[("message", message)]),
        }
    }
}

impl fmt::Display for StoredDraftError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message(english()))
    }
}

impl std::error::Error for StoredDraftError {}

impl Draft {
    /// The draft as JSON, to store.
    #[must_use]
    pub fn to_json(&self) -> String {
        // Strings, numbers and lists always serialise.
        serde_json::to_string(self).unwrap_or_default()
    }

    /// Reads stored JSON.
    ///
    /// # Errors
    /// A [`StoredDraftError`] when the text is not JSON, has no version or another
    /// version, or its fields are not those of this version.
    pub fn from_json(text: &str) -> Result<Self, StoredDraftError> {
        let value: serde_json::Value =
            serde_json::from_str(text).map_err(|e| StoredDraftError::NotJson {
                message: e.to_string(),
            })?;
        let version = value
            .get("version")
            .and_then(serde_json::Value::as_u64)
            .ok_or(StoredDraftError::NoVersion)?;
        if version != u64::from(DRAFT_FORMAT_VERSION) {
            return Err(StoredDraftError::UnsupportedVersion { found: version });
        }
        serde_json::from_value(value).map_err(|e| StoredDraftError::Invalid {
            message: e.to_string(),
        })
    }
}

/// What [`restore`] found in storage.
#[derive(Debug, Clone, PartialEq)]
pub struct RestoredDraft {
    /// The stored draft, if one could be read.
    pub draft: Option<Draft>,
    /// Why the stored text could not be read, if it could not: the caller keeps that text
    /// aside rather than overwriting it.
    pub error: Option<StoredDraftError>,
}

/// The draft to continue with, from what storage holds (`None`: nothing stored). Never
/// fails: unreadable text gives no draft and the reason.
#[must_use]
pub fn restore(stored: Option<&str>) -> RestoredDraft {
    match stored.map(Draft::from_json) {
        None => RestoredDraft {
            draft: None,
            error: None,
        },
        Some(Ok(d)) => RestoredDraft {
            draft: Some(d),
            error: None,
        },
        Some(Err(e)) => RestoredDraft {
            draft: None,
            error: Some(e),
        },
    }
}
