//! Where the page's chain comes from: a built-in model, a chain the student built in the
//! editor, or an exercise (built in, from a share link or from a file beside the page);
//! and reading the exercise the page address asks for.

use std::sync::Arc;

use leptos::prelude::*;
use wasm_bindgen::JsCast;
use wasm_bindgen_futures::JsFuture;

use crate::exercise::address::{fingerprint, ExerciseRef};
use crate::exercise::{decode, encode, load, ExerciseFile};
use crate::kinematics::Chain;

/// An exercise open on the page.
#[derive(Debug, Clone)]
pub struct OpenExercise {
    /// The file, read and checked.
    pub file: ExerciseFile,
    /// Its text (what a share link carries).
    pub text: String,
    /// The key of the student's work on it: `exercise:` and the text's fingerprint.
    pub key: String,
}

impl OpenExercise {
    /// Reads `text` as an exercise file.
    ///
    /// # Errors
    /// The file's error, with its field, line and column, in words.
    pub fn read(text: String) -> Result<Self, String> {
        let file = load(&text).map_err(|e| e.to_string())?;
        Ok(Self {
            file,
            key: format!("exercise:{}", fingerprint(&text)),
            text,
        })
    }

    /// The share link's fragment data (`e1.…`) of this exercise.
    #[must_use]
    pub fn link_data(&self) -> String {
        encode(&self.text)
    }
}

impl PartialEq for OpenExercise {
    fn eq(&self, other: &Self) -> bool {
        self.key == other.key
    }
}

/// What the page shows.
#[derive(Debug, Clone, PartialEq)]
pub enum Source {
    /// A built-in model, by name.
    Model(String),
    /// The chain the student built in the editor.
    Own(Box<Chain>),
    /// An exercise.
    Exercise(Arc<OpenExercise>),
}

/// Opens the exercise `reference` names: a share link at once, a file once fetched.
/// `open` gets the exercise, `failed` what went wrong (in words, naming the link or the
/// file, the field, line and column).
pub fn open_reference(
    reference: ExerciseRef,
    open: impl Fn(OpenExercise) + 'static,
    failed: impl Fn(String) + 'static,
) {
    match reference {
        ExerciseRef::Link(data) => {
            match decode(&data)
                .map_err(|e| format!("The share link cannot be read: {e}."))
                .and_then(|text| {
                    OpenExercise::read(text)
                        .map_err(|e| format!("The exercise in the share link is not valid: {e}"))
                }) {
                Ok(ex) => open(ex),
                Err(e) => failed(e),
            }
        }
        ExerciseRef::File(url) => {
            leptos::task::spawn_local(async move {
                match fetch_text(&url).await.and_then(|text| {
                    OpenExercise::read(text)
                        .map_err(|e| format!("{url} is not a valid exercise: {e}"))
                }) {
                    Ok(ex) => open(ex),
                    Err(e) => failed(e),
                }
            });
        }
    }
}

/// The text of the file at `url` (relative to the page).
async fn fetch_text(url: &str) -> Result<String, String> {
    let cannot = |why: &str| format!("The exercise file {url} cannot be loaded: {why}.");
    let promise = window().fetch_with_str(url);
    let response = JsFuture::from(promise)
        .await
        .map_err(|_| cannot("the network request failed"))?;
    let response: web_sys::Response = response
        .dyn_into()
        .map_err(|_| cannot("the browser gave no response"))?;
    if !response.ok() {
        return Err(cannot(&format!(
            "the server answered {} {}",
            response.status(),
            response.status_text()
        )));
    }
    let text = response
        .text()
        .map_err(|_| cannot("its text cannot be read"))?;
    JsFuture::from(text)
        .await
        .ok()
        .and_then(|t| t.as_string())
        .ok_or_else(|| cannot("its text cannot be read"))
}
