//! A draft kept in the browser: versioned JSON, and what to do with stored text that
//! cannot be read.

use super::*;
use crate::model::stored::{read_versioned, Stored, StoredError};

/// The version of the stored JSON this code writes and reads.
pub const DRAFT_FORMAT_VERSION: u32 = 1;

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
    /// A [`StoredError`] when the text is not JSON, has no version or another
    /// version, or its fields are not those of this version.
    pub fn from_json(text: &str) -> Result<Self, StoredError> {
        read_versioned(text, Stored::Chain, DRAFT_FORMAT_VERSION)
    }
}

/// What [`restore`] found in storage.
#[derive(Debug, Clone, PartialEq)]
pub struct RestoredDraft {
    /// The stored draft, if one could be read.
    pub draft: Option<Draft>,
    /// Why the stored text could not be read, if it could not: the caller keeps that text
    /// aside rather than overwriting it.
    pub error: Option<StoredError>,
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
