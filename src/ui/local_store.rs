//! Keeping what a student made in the browser's `localStorage` (the workbench's work, the
//! chain editor's draft): read once when the part opens, written on every change.
//! Unreadable stored text is copied aside under another key before anything new is
//! written, so nothing a student typed is ever lost.

use std::fmt::Display;

fn storage() -> Option<web_sys::Storage> {
    web_sys::window()?.local_storage().ok().flatten()
}

/// What was found under a key, and what the student should be told about it.
pub struct Loaded<T> {
    /// What to continue with: the stored value, or the default when nothing readable was
    /// stored.
    pub value: T,
    /// Whether it may be written back (not when unreadable text could not be kept aside,
    /// or there is no storage).
    pub can_save: bool,
    /// A sentence for the student, if something went wrong.
    pub notice: Option<String>,
}

/// Reads what is stored under `key` with `restore` (the stored text, if any → the value
/// and why the text could not be read, if it could not). `what` names it for the student:
/// "work", "chain".
pub fn load<T: Default, E: Display>(
    key: &str,
    what: &str,
    restore: impl FnOnce(Option<&str>) -> (T, Option<E>),
) -> Loaded<T> {
    let Some(store) = storage() else {
        return Loaded {
            value: T::default(),
            can_save: false,
            notice: Some(format!(
                "This browser does not let the page store your {what}: it is lost when you leave."
            )),
        };
    };
    let text = store.get_item(key).ok().flatten();
    let (value, error) = restore(text.as_deref());
    let (Some(error), Some(text)) = (error, text) else {
        return Loaded {
            value,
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
            "Your earlier {what} could not be read ({error}). It is kept in this browser's storage under \"{k}\"; you start afresh."
        ),
        _ => format!(
            "Your earlier {what} could not be read ({error}) and could not be kept aside, so nothing new is saved."
        ),
    };
    Loaded {
        value,
        can_save: kept,
        notice: Some(notice),
    }
}

/// Writes `text` under `key`; `what` names it for the student.
///
/// # Errors
/// A sentence for the student when the browser refuses (storage full, say).
pub fn save(key: &str, what: &str, text: &str) -> Result<(), String> {
    let store = storage().ok_or("there is no storage")?;
    store
        .set_item(key, text)
        .map_err(|_| format!("This browser refused to store your {what} (is its storage full?)."))
}
