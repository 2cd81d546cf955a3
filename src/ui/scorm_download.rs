//! "Download as SCORM package" for the exercise open (issue 12, item 4): the page
//! packages itself as `chainlab scorm` does ([`crate::export::package`]): it fetches its
//! own files from its site by the list `scripts/postbuild.mjs` writes beside it
//! ([`FILE_LIST`]), adds the exercise's text and the manifest, and saves the zip. A page
//! without that list (a development build) or whose site cannot be reached says why.

use std::sync::Arc;

use leptos::prelude::*;
use wasm_bindgen::JsCast;
use wasm_bindgen_futures::JsFuture;

use super::download::download_bytes;
use super::language::{tr, I18n};
use super::source::OpenExercise;
use crate::export::{package, package_name, read_file_list, ScormVersion, FILE_LIST};
use crate::i18n::{msg, Message};
use crate::workbench::feedback::sentence;

/// Why a file of the page cannot be fetched.
enum Fetch {
    /// No answer, or the network failed.
    Network,
    /// The server answered with an error status.
    Status(u16),
}

impl Fetch {
    fn words(&self) -> String {
        match self {
            Self::Network => "no answer".into(),
            Self::Status(s) => format!("HTTP {s}"),
        }
    }
}

/// The bytes of the page's file `path` (relative to the page).
async fn fetch_bytes(path: &str) -> Result<Vec<u8>, Fetch> {
    let response = JsFuture::from(window().fetch_with_str(path))
        .await
        .map_err(|_| Fetch::Network)?;
    let response: web_sys::Response = response.dyn_into().map_err(|_| Fetch::Network)?;
    if !response.ok() {
        return Err(Fetch::Status(response.status()));
    }
    let buffer = JsFuture::from(response.array_buffer().map_err(|_| Fetch::Network)?)
        .await
        .map_err(|_| Fetch::Network)?;
    Ok(web_sys::js_sys::Uint8Array::new(&buffer).to_vec())
}

/// The page's files, by the list beside it.
async fn site() -> Result<Vec<(String, Vec<u8>)>, Message> {
    let list = fetch_bytes(FILE_LIST)
        .await
        .map_err(|_| msg("variants.scorm.no_list"))?;
    let names = read_file_list(&String::from_utf8_lossy(&list))
        .map_err(|e| msg("variants.scorm.failed").with("error", e))?;
    let mut out = Vec::with_capacity(names.len());
    for name in names {
        let bytes = fetch_bytes(&name).await.map_err(|why| {
            msg("variants.scorm.fetch")
                .with("file", &name)
                .with("why", why.words())
        })?;
        out.push((name, bytes));
    }
    Ok(out)
}

/// What the button did last.
#[derive(Clone)]
enum State {
    Idle,
    Busy,
    Saved(Message),
    Failed(Message),
}

/// The package's edition select and its button.
#[component]
pub fn ScormDownload(
    /// The exercise open (its text goes into the package as written, for every student).
    exercise: Arc<OpenExercise>,
) -> impl IntoView {
    let i18n = I18n::get();
    let version = RwSignal::new(ScormVersion::Scorm12);
    let state = RwSignal::new(State::Idle);
    // Whether this copy of the page can package itself: it has its list of files.
    let listed = RwSignal::new(None::<bool>);
    leptos::task::spawn_local(async move {
        listed.set(Some(fetch_bytes(FILE_LIST).await.is_ok()));
    });
    let make = move |_| {
        if matches!(state.get_untracked(), State::Busy) {
            return;
        }
        state.set(State::Busy);
        let exercise = Arc::clone(&exercise);
        let edition = version.get_untracked();
        leptos::task::spawn_local(async move {
            let result = match site().await {
                Err(m) => Err(m),
                Ok(files) => package(&exercise.file, &exercise.text, edition, &files)
                    .map_err(|e| msg("variants.scorm.failed").with("error", e)),
            };
            state.set(match result {
                Err(m) => State::Failed(m),
                Ok(bytes) => {
                    let name = package_name(exercise.file.title(), edition);
                    match download_bytes(&name, "application/zip", &bytes) {
                        Ok(()) => State::Saved(
                            msg("variants.scorm.saved")
                                .with("name", &name)
                                .with("size", bytes.len().div_ceil(1024)),
                        ),
                        Err(e) => State::Failed(msg("variants.scorm.failed").with("error", e)),
                    }
                }
            });
        });
    };
    let unavailable = move || listed.get() == Some(false);
    let status = move || {
        let cat = i18n.cat();
        if unavailable() {
            return Some(("wb-notice", msg("variants.scorm.no_list").render(cat)));
        }
        match state.get() {
            State::Idle => None,
            State::Busy => Some(("", msg("variants.scorm.busy").render(cat))),
            State::Saved(m) => Some(("", m.render(cat))),
            State::Failed(m) => Some(("error", sentence(&m.render(cat)))),
        }
    };
    view! {
        <p class="ex-scorm">
            <label>
                {tr("variants.scorm.version")}
                " "
                <select
                    data-testid="ex-scorm-version"
                    on:change=move |ev| {
                        version.set(if event_target_value(&ev) == "2004" {
                            ScormVersion::Scorm2004
                        } else {
                            ScormVersion::Scorm12
                        });
                    }
                >
                    <option value="1.2" selected>"1.2"</option>
                    <option value="2004">"2004"</option>
                </select>
            </label>
            " "
            <button
                type="button"
                data-testid="ex-scorm"
                disabled=move || unavailable() || matches!(state.get(), State::Busy)
                on:click=make
            >
                {tr("variants.scorm.download")}
            </button>
            " "
            <span role="status" data-testid="ex-scorm-status">
                {move || status().map(|(class, text)| view! { <span class=class>{text}</span> })}
            </span>
        </p>
    }
}
