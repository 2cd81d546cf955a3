//! The page's side effects, each an `Effect` over the model: what the browser keeps, the
//! rules the state keeps when a component changes one field, and the messages to an
//! embedding host or an LMS.

use leptos::prelude::*;

use super::super::page::ready_message;
use super::super::source::Source;
use super::model::Page;
use super::storage::{remember_own_chain, remember_panel};
use crate::workbench::HostMessage;

/// What the browser keeps of the page (not in the embed: the host fixes what it shows):
/// the student's own chain while the page is on it, the model chosen, and (`panels`:
/// the page reopens where it was left, no exercise in its address) the panel chosen.
pub fn remember(page: Page, panels: bool) {
    let source = page.shown.source;
    Effect::new(move |_| {
        source.with(|s| match s {
            Source::Own(chain) => remember_own_chain(Some(chain)),
            Source::Model(name) => {
                remember_own_chain(None);
                super::super::model_picker::remember_model(name);
            }
            Source::Exercise(_) => remember_own_chain(None),
        });
    });
    if panels {
        let panel = page.panel;
        Effect::new(move |_| remember_panel(panel.get()));
    }
}

/// The rules of [`PageState`](super::super::page::PageState) for changes a component
/// makes to one field: playing follows the motion laws again; a time outside a newly
/// typed grid moves to its nearest end.
pub fn keep_state(page: Page) {
    let motion = page.motion;
    Effect::new(move |_| {
        if motion.playing.get() && motion.manual.with_untracked(Option::is_some) {
            motion.update(|s| s.set_playing(true));
        }
    });
    Effect::new(move |_| {
        if let Some(bounds) = motion.bounds.get() {
            motion.update(|s| {
                s.keep_time_in(bounds);
            });
        }
    });
}

/// Tells the host (`on_event`: an embedding page, an LMS) that a chain or an exercise is
/// shown, once it is there: not while the address's exercise is fetched, nor while the
/// page asks for the student's id.
pub fn announce(page: Page, on_event: Callback<HostMessage>) {
    let shown = page.shown;
    Effect::new(move |_| {
        if shown.pending.get() {
            return;
        }
        let message = shown.chain.with(|chain| {
            shown.exercise.with(|exercise| match (chain, exercise) {
                (Ok(_), Some(ex)) if ex.needs_student() => None,
                (Ok(chain), exercise) => Some(ready_message(
                    chain,
                    exercise.as_deref().map(|ex| (&ex.file, ex.key.as_str())),
                )),
                (Err(_), _) => None,
            })
        });
        if let Some(message) = message {
            on_event.run(message);
        }
    });
}
