//! The draft in the browser's `localStorage` ([`crate::ui::local_store`]).

use crate::i18n::Message;
use crate::model::draft::Draft;
use crate::ui::local_store::{self, Kept, Loaded};

/// The key the draft is stored under.
pub const STORAGE_KEY: &str = "chainlab.chain-editor";

/// Reads the draft stored under `key` (`None` when none is stored or it is unreadable).
pub fn load(key: &str) -> Loaded<Option<Draft>> {
    local_store::load(key, Kept::Chain, |readers, text| {
        let restored = (readers.draft)(Some(text));
        (restored.draft, restored.error)
    })
}

/// Writes `draft` under `key`.
///
/// # Errors
/// A sentence for the student when the browser refuses (storage full, say).
pub fn save(key: &str, draft: &Draft) -> Result<(), Message> {
    local_store::save(key, Kept::Chain, &Some(draft.clone()), draft.to_json())
}
