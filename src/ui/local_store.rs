//! Keeping what a student made in the browser's `localStorage` (the workbench's work, the
//! chain editor's draft): read once when the part opens, written on every change.
//! Unreadable stored text is copied aside under another key before anything new is
//! written, so nothing a student typed is ever lost.
//!
//! The readers of stored text (serde_json's and the versioned formats') are a part of
//! the wasm ([`super::lazy`]): fetched before the page is mounted only when storage holds
//! work or a draft ([`load_readers`]), so a first visit does not carry them. Writing needs
//! no part. What this page wrote under a key is kept in memory too, so that reading it
//! back (the workbench made again for another model) needs no reader either.

use std::any::Any;
use std::cell::{Cell, RefCell};
use std::fmt::Display;
use std::rc::Rc;

use super::lazy::{lazy_part, LoadFailed};
use crate::i18n::{msg, Message};
use crate::model::draft::{restore as restore_draft, RestoredDraft};
use crate::workbench::{Restored, Work};

/// The readers of stored text, in their part.
#[derive(Clone, Copy)]
pub struct Readers {
    /// [`Work::restore`].
    pub work: fn(Option<&str>) -> Restored,
    /// [`crate::model::draft::restore`].
    pub draft: fn(Option<&str>) -> RestoredDraft,
}

const READERS: Readers = Readers {
    work: Work::restore,
    draft: restore_draft,
};

lazy_part!(
    /// The readers of stored text (their module with the `split` feature).
    fn readers_part -> Readers = READERS;
);

/// The keys (and the keys starting with them) whose text the [`Readers`] read.
const READ_KEYS: [&str; 2] = ["chainlab.workbench", "chainlab.chain-editor"];

/// What this page wrote under a key: the key, the text and the value it is the text of.
type Written = (String, String, Rc<dyn Any>);

thread_local! {
    static READERS_LOADED: Cell<Option<Readers>> = const { Cell::new(None) };
    static WRITTEN: RefCell<Vec<Written>> = const { RefCell::new(Vec::new()) };
}

/// The readers, if they are there (always without the `split` feature).
#[must_use]
pub fn readers() -> Option<Readers> {
    #[cfg(not(feature = "split"))]
    {
        Some(READERS)
    }
    #[cfg(feature = "split")]
    {
        READERS_LOADED.get()
    }
}

/// Whether storage holds text the [`Readers`] read (work, a draft).
#[must_use]
pub fn holds_stored_text() -> bool {
    let Some(store) = storage() else {
        return false;
    };
    let count = store.length().unwrap_or(0);
    (0..count).any(|i| {
        store
            .key(i)
            .ok()
            .flatten()
            .is_some_and(|k| READ_KEYS.iter().any(|r| k.starts_with(r)))
    })
}

/// Fetches the readers when storage holds work or a draft, or `always` (inside an LMS,
/// whose glue writes the work it keeps): the page awaits it before it is mounted;
/// nothing otherwise. When they cannot be fetched, what is stored is not read and not
/// written over ([`load`] says so).
///
/// # Errors
/// The readers' module cannot be fetched.
pub async fn load_readers(always: bool) -> Result<(), LoadFailed> {
    if readers().is_some() || !(always || holds_stored_text()) {
        return Ok(());
    }
    let readers = readers_part().await?;
    READERS_LOADED.set(Some(readers));
    Ok(())
}

/// What this page last wrote under `key`, if storage still holds exactly its text.
fn written<T: Clone + 'static>(key: &str, stored: &str) -> Option<T> {
    WRITTEN.with_borrow(|w| {
        let (_, text, value) = w.iter().find(|(k, _, _)| k == key)?;
        (text == stored)
            .then(|| value.downcast_ref::<T>().cloned())
            .flatten()
    })
}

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

/// Reads what is stored under `key` with `restore` (the readers and the stored text →
/// the value and why the text could not be read, if it could not). `what` names it for
/// the student.
pub fn load<T: Default + Clone + 'static, E: Display>(
    key: &str,
    what: Kept,
    restore: impl FnOnce(Readers, &str) -> (T, Option<E>),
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
    let (value, error) = match (text.as_deref(), readers()) {
        (None, _) => (T::default(), None),
        (Some(text), readers) => match (written(key, text), readers) {
            (Some(value), _) => (value, None),
            (None, Some(readers)) => restore(readers, text),
            (None, None) => return not_read(what),
        },
    };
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

/// Stored text there is no reader for (its part could not be fetched, or another tab
/// wrote it since the page opened): not read, and not written over; the readers are
/// fetched again for the next time.
fn not_read<T: Default>(what: Kept) -> Loaded<T> {
    leptos::task::spawn_local(async {
        let _ = load_readers(false).await;
    });
    Loaded {
        value: T::default(),
        can_save: false,
        notice: Some(match what {
            Kept::Work => msg("common.storage.work.not_read"),
            Kept::Chain => msg("common.storage.chain.not_read"),
        }),
    }
}

/// Writes `value` as `text` under `key`; `what` names it for the student.
///
/// # Errors
/// A sentence for the student when the browser refuses (storage full, say).
pub fn save<T: Clone + 'static>(
    key: &str,
    what: Kept,
    value: &T,
    text: String,
) -> Result<(), Message> {
    let refused = || match what {
        Kept::Work => msg("common.storage.work.refused"),
        Kept::Chain => msg("common.storage.chain.refused"),
    };
    let store = storage().ok_or_else(refused)?;
    store.set_item(key, &text).map_err(|_| refused())?;
    let value: Rc<dyn Any> = Rc::new(value.clone());
    WRITTEN.with_borrow_mut(|w| match w.iter_mut().find(|(k, _, _)| k == key) {
        Some(entry) => *entry = (key.to_string(), text, value),
        None => w.push((key.to_string(), text, value)),
    });
    Ok(())
}
