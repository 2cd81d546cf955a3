//! The exercise file reader as a part (`super::lazy`): with the `split` feature the code
//! that reads and checks an exercise file ([`load`](crate::exercise::load), a share
//! link's inflate) is a wasm module fetched when an exercise is first opened: from the
//! page address (src/main.rs fetches it beside the exercise's file, before the page
//! mounts), a share link, a file, or "Work on". Free practice never fetches it. Without
//! the feature (the browser tests) it is at hand at once.

use std::cell::Cell;

use super::lazy::{lazy_part, LoadFailed};
use super::source::OpenExercise;
use crate::exercise::{ExerciseError, ShareError};

/// The reader's functions.
#[derive(Clone, Copy)]
pub struct Reader {
    /// [`OpenExercise::read`].
    pub read: fn(String) -> Result<OpenExercise, ExerciseError>,
    /// A share link's exercise text: [`decode`](crate::exercise::decode).
    pub decode: fn(&str) -> Result<String, ShareError>,
}

/// The reader's functions, as its part and the build without parts give them.
const READER: Reader = Reader {
    read: OpenExercise::read,
    decode: crate::exercise::decode,
};

lazy_part!(
    /// The exercise reader (its module with the `split` feature).
    fn reader_part -> Reader = READER;
);

thread_local! {
    static LOADED: Cell<Option<Reader>> = const { Cell::new(None) };
}

/// The reader if it is there (always without the `split` feature).
#[must_use]
pub fn reader() -> Option<Reader> {
    #[cfg(not(feature = "split"))]
    {
        Some(READER)
    }
    #[cfg(feature = "split")]
    {
        LOADED.get()
    }
}

/// The reader, fetched if it is not there yet (callers at once share one fetch; after a
/// failed one, the next call fetches again).
///
/// # Errors
/// Its module cannot be fetched.
pub async fn load_reader() -> Result<Reader, LoadFailed> {
    if let Some(reader) = reader() {
        return Ok(reader);
    }
    let reader = reader_part().await?;
    LOADED.set(Some(reader));
    Ok(reader)
}

/// Starts fetching the reader, for a caller that will await [`load_reader`] after
/// something else (the exercise's file): both come in parallel.
pub fn start_loading_reader() {
    if reader().is_none() {
        wasm_bindgen_futures::spawn_local(async {
            let _ = load_reader().await;
        });
    }
}
