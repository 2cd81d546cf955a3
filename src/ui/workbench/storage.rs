//! The work in the browser's `localStorage` ([`crate::ui::local_store`]).

use crate::i18n::Message;
use crate::ui::local_store::{self, Kept, Loaded};
use crate::workbench::Work;

/// The key the work is stored under.
pub const STORAGE_KEY: &str = "chainlab.workbench";

/// Reads the work stored under `key`.
pub fn load(key: &str) -> Loaded<Work> {
    local_store::load(key, Kept::Work, |readers, text| {
        let restored = (readers.work)(Some(text));
        (restored.work, restored.error)
    })
}

/// Writes `work` under `key`.
///
/// # Errors
/// A sentence for the student when the browser refuses (storage full, say).
pub fn save(key: &str, work: &Work) -> Result<(), Message> {
    local_store::save(key, Kept::Work, work, work.to_json())
}
