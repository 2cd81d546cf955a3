//! "Share this chain": a link (`#c1.…`, [`crate::exercise::author`]) that opens the same
//! chain in the editor and on the page. Opening one keeps the draft that was in the
//! editor (under [`BEFORE_LINK_KEY`]) so that the student can go back to it.

use std::cell::RefCell;

use crate::exercise::author::{is_chain_link, read_chain_link};
use crate::exercise::ShareError;
use crate::i18n::{msg, Message, UserMessage};
use crate::model::draft::Draft;
use crate::model::Model;

use super::storage;

/// Where the draft that a chain link replaced is kept.
pub const BEFORE_LINK_KEY: &str = "chainlab.chain-editor.before-link";

thread_local! {
    /// What opening the address's chain link did, for the editor to say once.
    static OPENED: RefCell<Option<Opened>> = const { RefCell::new(None) };
}

/// What opening a chain link did.
#[derive(Clone, Debug, PartialEq)]
pub(super) enum Opened {
    /// The chain was opened; `kept` when the draft it replaced was kept.
    Chain {
        /// the chain's name
        name: String,
        /// whether an earlier draft was kept to go back to
        kept: bool,
    },
    /// The link cannot be read.
    Unreadable(ShareError),
    /// The link's chain is not valid, and why.
    Invalid(String),
}

/// What the editor says.
impl UserMessage for Opened {
    fn message(&self) -> Message {
        match self {
            Self::Chain { name, kept: true } => msg("author.link.opened_kept").with("name", name),
            Self::Chain { name, kept: false } => msg("author.link.opened").with("name", name),
            Self::Unreadable(e) => msg("author.link.unreadable").with_message("error", e.message()),
            Self::Invalid(e) => msg("author.link.invalid").with("error", e),
        }
    }
}

/// Opens the chain of the address's fragment `hash` if it is a chain link: the editor's
/// draft becomes it (the draft it replaces kept), the fragment is cleared (a reload does
/// not open it again over later edits) and the chain is returned for the page to show.
/// `None` for any other address, and for a link that cannot be read (the editor then says
/// why).
pub fn open_link(hash: &str) -> Option<Model> {
    if !is_chain_link(hash) {
        return None;
    }
    let _ = leptos::prelude::window().location().set_hash("");
    let text = match read_chain_link(hash) {
        Ok(text) => text,
        Err(e) => {
            OPENED.with(|o| *o.borrow_mut() = Some(Opened::Unreadable(e)));
            return None;
        }
    };
    let model = match crate::model::load_model(&text) {
        Ok(model) => model,
        Err(e) => {
            OPENED.with(|o| *o.borrow_mut() = Some(Opened::Invalid(e.to_string())));
            return None;
        }
    };
    let draft = Draft::from_model(&model);
    let previous = storage::load(storage::STORAGE_KEY);
    let kept = match previous.value {
        Some(p) if p != draft => storage::save(BEFORE_LINK_KEY, &p).is_ok(),
        _ => false,
    };
    // Not over a draft that could not be read (nor kept aside).
    if previous.can_save {
        let _ = storage::save(storage::STORAGE_KEY, &draft);
    }
    let name = model.chain().spec().name.clone();
    OPENED.with(|o| *o.borrow_mut() = Some(Opened::Chain { name, kept }));
    Some(model)
}

/// What opening the address's chain link did, said once.
pub(super) fn take_opened() -> Option<Opened> {
    OPENED.with(|o| o.borrow_mut().take())
}

/// The draft a chain link replaced, if one is kept.
pub(super) fn before_link() -> Option<Draft> {
    storage::load(BEFORE_LINK_KEY).value
}

/// Forgets the draft a chain link replaced.
pub(super) fn forget_before_link() {
    if let Ok(Some(store)) = leptos::prelude::window().local_storage() {
        let _ = store.remove_item(BEFORE_LINK_KEY);
    }
}

/// The page's address with `data` as its fragment.
pub(super) fn link_to(data: &str) -> String {
    let location = leptos::prelude::window().location();
    format!(
        "{}{}{}#{data}",
        location.origin().unwrap_or_default(),
        location.pathname().unwrap_or_default(),
        location.search().unwrap_or_default()
    )
}
