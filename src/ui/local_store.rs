//! Keeping what a student made in the browser's `localStorage` (the workbench's work, the
//! chain editor's draft): read once when the part opens, written on every change.
//! Unreadable stored text is copied aside under another key before anything new is
//! written, so nothing a student typed is ever lost.

use std::fmt::Display;

use crate::i18n::{msg, Message};

/// What is kept, to name it to the student.
#[derive(Clone, Copy)]
pub enum Kept {
    /// The workbench's work.
    Work,
    /// The chain editor's chain.
    Chain,
}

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
    pub notice: Option<Message>,
}

/// Reads what is stored under `key` with `restore` (the stored text, if any → the value
/// and why the text could not be read, if it could not). `what` names it for the student.
pub fn load<T: Default, E: Display>(
    key: &str,
    what: Kept,
    restore: impl FnOnce(Option<&str>) -> (T, Option<E>),
) -> Loaded<T> {
    let Some(store) = storage() else {
        return Loaded {
            value: T::default(),
            can_save: false,
            notice: Some(match what {
                Kept::Work => msg("common.storage.work.unavailable"),
                Kept::Chain => msg("common.storage.chain.unavailable"),
            }),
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
    let notice = match (kept, aside, what) {
        (true, Some(k), Kept::Work) => msg("common.storage.work.kept_aside").with("key", k),
        (true, Some(k), Kept::Chain) => msg("common.storage.chain.kept_aside").with("key", k),
        (_, _, Kept::Work) => msg("common.storage.work.lost"),
        (_, _, Kept::Chain) => msg("common.storage.chain.lost"),
    }
    .with("error", error);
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
pub fn save(key: &str, what: Kept, text: &str) -> Result<(), Message> {
    let refused = || match what {
        Kept::Work => msg("common.storage.work.refused"),
        Kept::Chain => msg("common.storage.chain.refused"),
    };
    let store = storage().ok_or_else(refused)?;
    store.set_item(key, text).map_err(|_| refused())
}
