//! Where the page's chain comes from: a built-in model, a chain the student built in the
//! editor, or an exercise (built in, from a share link or from a file beside the page);
//! and reading the exercise the page address asks for.

use std::cell::RefCell;
use std::sync::Arc;

use leptos::prelude::*;
use wasm_bindgen::JsCast;
use wasm_bindgen_futures::JsFuture;

use super::reading::{load_reader, reader, start_loading_reader, Reader};
use crate::exercise::address::{work_fingerprint, AddressError, ExerciseRef};
use crate::exercise::ShippedExercise;
use crate::exercise::{encode, load, ExerciseError, ExerciseFile, ShareError, VariantError};
use crate::i18n::{msg, Message, UserMessage};
use crate::model::Model;

/// An exercise open on the page.
#[derive(Debug, Clone)]
pub struct OpenExercise {
    /// The file, read and checked: the student's variant once `student` is set.
    pub file: ExerciseFile,
    /// Its text (what a share link carries).
    pub text: String,
    /// The key of the student's work on it: `exercise:` and the text's fingerprint
    /// (without its `[[tests]]`: [`work_fingerprint`]), then `@` and the student's id
    /// for a student's variant (two students on one browser keep their work apart).
    pub key: String,
    /// Whose variant `file` is (an exercise with `[variants]`); `None`: as written.
    pub student: Option<Student>,
    /// The exercise as written, for another student's variant.
    written: Arc<ExerciseFile>,
}

/// The student whose variant the page shows.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Student {
    /// The id, as the LMS, the link or the student gives it.
    pub id: String,
    /// Where it comes from.
    pub from: StudentFrom,
}

/// Where the student's id comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StudentFrom {
    /// The LMS's learner id (SCORM).
    Lms,
    /// The page address's `?student=`.
    Link,
    /// Typed on the page (and remembered by the browser).
    Typed,
}

impl OpenExercise {
    /// Whether it is one of the shipped exercises as shipped (its text's fingerprint):
    /// every one of them multiplies out (`tests/it/exercise.rs`).
    #[must_use]
    pub fn is_shipped(&self) -> bool {
        let key = crate::exercise::address::fingerprint(&self.text);
        crate::exercise::SHIPPED
            .iter()
            .any(|s| s.fingerprint == key)
    }

    /// Reads `text` as an exercise file (the reader's part, `super::reading`, calls it).
    ///
    /// # Errors
    /// The file's error, with its field, line and column.
    pub fn read(text: String) -> Result<Self, ExerciseError> {
        let file = load(&text)?;
        Ok(Self {
            written: Arc::new(file.clone()),
            file,
            key: format!("exercise:{}", work_fingerprint(&text)),
            text,
            student: None,
        })
    }

    /// Whether the exercise gives each student their own numbers (`[variants]`).
    #[must_use]
    pub fn varies(&self) -> bool {
        !self.written.variants().is_empty()
    }

    /// Whether the page must know the student before the work starts.
    #[must_use]
    pub fn needs_student(&self) -> bool {
        self.varies() && self.student.is_none()
    }

    /// The exercise of `student`: their variant (the same numbers as `chainlab variant
    /// EXERCISE --student ID`), and their own work key. An exercise without
    /// `[variants]` is the same for everyone and keeps its key.
    ///
    /// # Errors
    /// An empty or overlong id, or values that make the chain invalid.
    pub fn for_student(&self, student: Student) -> Result<Self, VariantError> {
        if !self.varies() {
            return Ok(self.clone());
        }
        let variant = self.written.for_student(&student.id)?;
        let base = format!("exercise:{}", work_fingerprint(&self.text));
        Ok(Self {
            file: variant.exercise,
            text: self.text.clone(),
            key: format!("{base}@{}", student.id),
            student: Some(student),
            written: Arc::clone(&self.written),
        })
    }

    /// The exercise as written, for no student in particular.
    #[must_use]
    pub fn as_written(&self) -> Self {
        Self {
            file: (*self.written).clone(),
            key: format!("exercise:{}", work_fingerprint(&self.text)),
            text: self.text.clone(),
            student: None,
            written: Arc::clone(&self.written),
        }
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
    Own(Box<Model>),
    /// An exercise.
    Exercise(Arc<OpenExercise>),
}

/// Why an exercise cannot be fetched.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum FetchProblem {
    /// The request failed.
    Network,
    /// The browser gave no response.
    NoResponse,
    /// The server answered with an error status.
    Server {
        /// the status code
        status: u16,
        /// the status text
        text: String,
    },
    /// The response's text cannot be read.
    NoText,
}

/// Why the exercise asked for cannot be opened (said in the page's language).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum OpenError {
    /// The page address has parameters that cannot be followed.
    Address(Vec<AddressError>),
    /// The share link cannot be decoded.
    LinkUnreadable(ShareError),
    /// The share link's exercise is not valid.
    LinkInvalid(ExerciseError),
    /// The exercise file is not valid.
    FileInvalid {
        /// the file's URL
        url: String,
        /// what is wrong in it
        error: ExerciseError,
    },
    /// The exercise file cannot be fetched.
    FileNotLoaded {
        /// the file's URL
        url: String,
        /// why
        why: FetchProblem,
    },
    /// The exercise reader's part of the page cannot be fetched (`super::reading`).
    ReaderNotLoaded,
    /// A shipped exercise cannot be read (which the tests rule out).
    Shipped {
        /// the exercise's name
        name: String,
        /// what is wrong in it
        error: ExerciseError,
    },
}

impl OpenError {
    /// Whether opening again may work: something was not fetched (the network, the
    /// server), rather than found wrong.
    #[must_use]
    pub fn may_pass(&self) -> bool {
        matches!(self, Self::FileNotLoaded { .. } | Self::ReaderNotLoaded)
    }
}

/// What went wrong, naming the link or the file, the field, line and column.
impl UserMessage for OpenError {
    fn message(&self) -> Message {
        match self {
            Self::Address(errors) => msg("exercise.open.address").with_joined(
                "errors",
                errors.iter().map(UserMessage::message).collect(),
                "; ",
            ),
            Self::LinkUnreadable(e) => {
                msg("exercise.open.link_unreadable").with_message("error", e.message())
            }
            Self::LinkInvalid(e) => {
                msg("exercise.open.link_invalid").with_message("error", e.message())
            }
            Self::FileInvalid { url, error } => msg("exercise.open.file_invalid")
                .with("url", url)
                .with_message("error", error.message()),
            Self::FileNotLoaded { url, why } => {
                let why = match why {
                    FetchProblem::Network => msg("exercise.open.network"),
                    FetchProblem::NoResponse => msg("exercise.open.no_response"),
                    FetchProblem::Server { status, text } => msg("exercise.open.server")
                        .with("status", status)
                        .with("text", text),
                    FetchProblem::NoText => msg("exercise.open.no_text"),
                };
                msg("exercise.open.cannot_load")
                    .with("url", url)
                    .with_message("why", why)
            }
            Self::ReaderNotLoaded => msg("split.reader_failed"),
            Self::Shipped { name, error } => msg("exercise.open.shipped")
                .with("name", name)
                .with_message("error", error.message()),
        }
    }
}

/// Opens the exercise `reference` names: at once when the reader (`super::reading`) and
/// the text are at hand (a share link, or the file [`prefetch_exercise`] fetched), else
/// once both are fetched, in parallel. `open` gets the exercise, `failed` what went wrong
/// (naming the link or the file, the field, line and column).
pub fn open_reference(
    reference: ExerciseRef,
    open: impl Fn(OpenExercise) + 'static,
    failed: impl Fn(OpenError) + 'static,
) {
    let done = move |result: Result<OpenExercise, OpenError>| match result {
        Ok(ex) => open(ex),
        Err(e) => failed(e),
    };
    // The text at hand, or the file's URL to fetch it from.
    let text = match reference {
        ExerciseRef::Link(data) => Ok(Text::Link(data)),
        ExerciseRef::File(url) => match take_prefetched(&url) {
            Some(fetched) => Ok(Text::File(url, fetched)),
            None => Err(url),
        },
    };
    match (reader(), text) {
        (Some(reader), Ok(text)) => done(read_text(reader, text)),
        (_, text) => {
            start_loading_reader();
            leptos::task::spawn_local(async move {
                let text = match text {
                    Ok(text) => text,
                    Err(url) => {
                        let fetched = fetch_text(&url).await;
                        Text::File(url, fetched)
                    }
                };
                done(match load_reader().await {
                    Ok(reader) => read_text(reader, text),
                    Err(_) => Err(OpenError::ReaderNotLoaded),
                });
            });
        }
    }
}

/// An exercise's text as the address gives it.
enum Text {
    /// A share link's data.
    Link(String),
    /// A file's URL and its text, or why it could not be fetched.
    File(String, Result<String, FetchProblem>),
}

/// The exercise in `text`, read by `reader`.
fn read_text(reader: Reader, text: Text) -> Result<OpenExercise, OpenError> {
    match text {
        Text::Link(data) => (reader.decode)(&data)
            .map_err(OpenError::LinkUnreadable)
            .and_then(|text| (reader.read)(text).map_err(OpenError::LinkInvalid)),
        Text::File(url, Ok(text)) => {
            (reader.read)(text).map_err(|error| OpenError::FileInvalid { url, error })
        }
        Text::File(url, Err(why)) => Err(OpenError::FileNotLoaded { url, why }),
    }
}

/// Reads the shipped exercise `name`'s file, fetched from beside the page, with the
/// reader fetched in parallel.
///
/// # Errors
/// The file or the reader cannot be fetched, or (which the tests rule out) the file is
/// not valid.
pub async fn open_shipped(shipped: &ShippedExercise) -> Result<OpenExercise, OpenError> {
    start_loading_reader();
    let url = shipped.path();
    let text = fetch_text(&url)
        .await
        .map_err(|why| OpenError::FileNotLoaded {
            url: url.clone(),
            why,
        })?;
    let reader = load_reader()
        .await
        .map_err(|_| OpenError::ReaderNotLoaded)?;
    (reader.read)(text).map_err(|error| OpenError::Shipped {
        name: shipped.name.to_string(),
        error,
    })
}

thread_local! {
    /// The exercise file of the page's address, fetched before the page mounted.
    static PREFETCHED: RefCell<Option<(String, Result<String, FetchProblem>)>> =
        const { RefCell::new(None) };
}

/// Fetches what the exercise `reference` names needs before the page mounts (src/main.rs),
/// so that the page opens on the exercise at once instead of on a model it then leaves:
/// the reader's part and, for a file, the file (www/index.html has asked the browser for
/// it while the wasm loaded), in parallel. [`open_reference`] takes them.
pub async fn prefetch_exercise(reference: &ExerciseRef) {
    start_loading_reader();
    if let ExerciseRef::File(url) = reference {
        let fetched = fetch_text(url).await;
        PREFETCHED.with(|p| *p.borrow_mut() = Some((url.to_string(), fetched)));
    }
    // A failure is said when the exercise is opened (which fetches it again).
    let _ = load_reader().await;
}

fn take_prefetched(url: &str) -> Option<Result<String, FetchProblem>> {
    PREFETCHED.with(|p| {
        let mut p = p.borrow_mut();
        match p.take() {
            Some((fetched, result)) if fetched == url => Some(result),
            other => {
                *p = other;
                None
            }
        }
    })
}

/// The text of the file at `url` (relative to the page).
async fn fetch_text(url: &str) -> Result<String, FetchProblem> {
    let promise = window().fetch_with_str(url);
    let response = JsFuture::from(promise)
        .await
        .map_err(|_| FetchProblem::Network)?;
    let response: web_sys::Response = response.dyn_into().map_err(|_| FetchProblem::NoResponse)?;
    if !response.ok() {
        return Err(FetchProblem::Server {
            status: response.status(),
            text: response.status_text(),
        });
    }
    let text = response.text().map_err(|_| FetchProblem::NoText)?;
    JsFuture::from(text)
        .await
        .ok()
        .and_then(|t| t.as_string())
        .ok_or(FetchProblem::NoText)
}
