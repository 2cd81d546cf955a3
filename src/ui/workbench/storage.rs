//! The work in the browser's `localStorage`: read once when the workbench opens, written
//! on every change. Unreadable stored text is copied aside under another key before
//! anything new is written, so nothing a student typed is ever lost.

use crate::workbench::Work;

/// The key the work is stored under.
pub const STORAGE_KEY: &str = "chainlab.workbench";

fn storage() -> Option<web_sys::Storage> {
    web_sys::window()?.local_storage().ok().flatten()
}

/// What was found in storage, and what the student should be told about it.
pub struct Loaded {
    /// The work to continue with.
    pub work: Work,
    /// Whether the work may be written back (not when unreadable text could not be
    /// kept aside, or there is no storage).
    pub can_save: bool,
    /// A sentence for the student, if something went wrong.
    pub notice: Option<String>,
}

/// Reads the work stored under `key`.
pub fn load(key: &str) -> Loaded {
    let Some(store) = storage() else {
        return Loaded {
            work: Work::default(),
            can_save: false,
            notice: Some(
                "This browser does not let the page store your work: it is lost when you leave."
                    .into(),
            ),
        };
    };
    let text = store.get_item(key).ok().flatten();
    let restored = Work::restore(text.as_deref());
    let (Some(error), Some(text)) = (restored.error, text) else {
        return Loaded {
            work: restored.work,
            can_save: true,
            notice: None,
        };
    };
    // Never overwrite an earlier copy: the first free `<key>.unreadable`, `.unreadable.2`, ….
    let aside = (1..100)
        .map(|n| match n {
            1 => format!("{key}.unreadable"),
            n => format!("{key}.unreadable.{n}"),
        })
        .find(|k| matches!(store.get_item(k), Ok(None)));
    let kept = aside
        .as_deref()
        .is_some_and(|k| store.set_item(k, &text).is_ok());
    let notice = match (kept, aside) {
        (true, Some(k)) => format!(
            "Your earlier work could not be read ({error}). It is kept in this browser's storage under \"{k}\"; you start afresh."
        ),
        _ => format!(
            "Your earlier work could not be read ({error}) and could not be kept aside, so nothing new is saved."
        ),
    };
    Loaded {
        work: restored.work,
        can_save: kept,
        notice: Some(notice),
    }
}

/// Writes `work` under `key`.
///
/// # Errors
/// A sentence for the student when the browser refuses (storage full, say).
pub fn save(key: &str, work: &Work) -> Result<(), String> {
    let store = storage().ok_or("there is no storage")?;
    store
        .set_item(key, &work.to_json())
        .map_err(|_| "This browser refused to store your work (is its storage full?).".to_string())
}
