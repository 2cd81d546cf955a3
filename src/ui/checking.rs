//! The answer checker and the JavaScript functions as parts (`super::lazy`): with the
//! `split` feature the checker's code (the symbolic product and its typesetting, the
//! deeper diagnoses, the carried-forward search) is a wasm module fetched at the first
//! Check or Reveal (when the page opens on work already typed, and after the first
//! screen of an exercise or the student's own chain, which may not multiply out), and
//! the course sites' functions (`docs/javascript.md`) one fetched by chainlab.js's
//! `load()`. Neither runs on a first visit's first screen. Without the feature (the
//! browser tests) the same functions are at hand at once.
//!
//! [`with_checker`] runs its continuation at once when the checker is there, else after
//! it is fetched (one fetch for any number of waiting checks); the workbench reads the
//! student's cells only then, so nothing typed meanwhile is lost or checked stale.

use std::cell::{Cell, RefCell};
use std::collections::BTreeMap;

use super::lazy::{lazy_part, LoadFailed};
use crate::check::{CheckError, StepCheck};
use crate::i18n::Language;
use crate::steps::Step;
use crate::symbolic::{Rendering, Shown, SymbolicError};
use crate::workbench::{Exercise, ModelWork};

/// [`Exercise::check_in`]'s type.
pub type CheckStep = fn(
    &Exercise,
    &Step,
    &[String],
    bool,
    Option<f64>,
    Option<&ModelWork>,
) -> Result<StepCheck, CheckError>;

/// A step typeset as the paper multiplies it out, and simplified where that differs
/// ([`Exercise::show`], [`Exercise::show_simplified`]).
pub type ShowStep = fn(&Exercise, &Step, bool) -> Option<(Shown, Option<Shown>)>;

/// The API's `check`: the chain, the step, the cells, labels, the language.
pub type ApiCheck = fn(&str, &str, &[String], bool, Language) -> Result<String, String>;

/// The checker's functions.
#[derive(Clone, Copy)]
pub struct Checking {
    /// [`Exercise::check_in`].
    pub step: CheckStep,
    /// [`Exercise::check_filled`].
    pub filled: fn(&Exercise, Option<&ModelWork>, bool) -> BTreeMap<String, StepCheck>,
    /// [`Exercise::ready`].
    pub ready: fn(&Exercise) -> Result<(), SymbolicError>,
    /// [`Exercise::solution`].
    pub solution: fn(&Exercise, &Step, Rendering, bool) -> Option<Vec<String>>,
    /// [`Exercise::show`] and [`Exercise::show_simplified`].
    pub show: ShowStep,
}

/// The checker's functions, as its part and the build without parts give them.
const CHECKING: Checking = Checking {
    step: Exercise::check_in,
    filled: Exercise::check_filled,
    ready: Exercise::ready,
    solution: Exercise::solution,
    show: |ex, step, labels| Some((ex.show(step, labels)?, ex.show_simplified(step, labels))),
};

lazy_part!(
    /// The checker (its module with the `split` feature).
    fn checker_part -> Checking = CHECKING;
);

thread_local! {
    static CHECKER: Cell<Option<Checking>> = const { Cell::new(None) };
    /// The continuations waiting for the checker's module (`Some` while it is fetched).
    static WAITING: RefCell<Option<Vec<Waiting>>> = const { RefCell::new(None) };
    static API: Cell<Option<Api>> = const { Cell::new(None) };
}

type Waiting = Box<dyn FnOnce(Result<Checking, LoadFailed>)>;

/// The checker if it is there (always without the `split` feature).
#[must_use]
pub fn checker() -> Option<Checking> {
    #[cfg(not(feature = "split"))]
    {
        Some(CHECKING)
    }
    #[cfg(feature = "split")]
    {
        CHECKER.get()
    }
}

/// Runs `then` with the checker: at once when it is there, else once its module is
/// fetched, or with `Err` when it cannot be (a later call fetches again).
pub fn with_checker(then: impl FnOnce(Result<Checking, LoadFailed>) + 'static) {
    if let Some(c) = checker() {
        then(Ok(c));
        return;
    }
    let first = WAITING.with_borrow_mut(|w| {
        let first = w.is_none();
        w.get_or_insert_with(Vec::new).push(Box::new(then));
        first
    });
    if !first {
        return;
    }
    leptos::task::spawn_local(async {
        let loaded = checker_part().await;
        if let Ok(c) = loaded {
            CHECKER.set(Some(c));
        }
        for then in WAITING.take().unwrap_or_default() {
            then(loaded);
        }
    });
}

/// The course sites' functions (src/js_api.rs), each result as JSON.
#[derive(Clone, Copy)]
pub struct Api {
    /// `evaluate(chain, t)`.
    pub evaluate: fn(&str, f64) -> Result<String, String>,
    /// `trajectory(chain, t0, dt, t1)`.
    pub trajectory: fn(&str, f64, f64, f64) -> Result<String, String>,
    /// `symbolic(chain, labels)`.
    pub symbolic: fn(&str, bool) -> Result<String, String>,
    /// `check(chain, step, cells, labels, language)`.
    pub check: ApiCheck,
    /// `messages(language)`.
    pub messages: fn(Language) -> Result<String, String>,
    /// `models()`.
    pub models: fn() -> Result<String, String>,
    /// `shareLink(exerciseText)`: the link's data itself, not JSON.
    pub share_link: fn(&str) -> Result<String, String>,
    /// `provideMessages(language, files)`: [`crate::i18n::provide`], its TOML reader.
    pub provide_messages: crate::i18n::Provide,
}

fn json<T: serde::Serialize>(value: Result<T, String>) -> Result<String, String> {
    serde_json::to_string(&value?).map_err(|e| e.to_string())
}

fn api_functions() -> Api {
    use crate::api;
    Api {
        evaluate: |chain, t| json(api::evaluate(chain, t)),
        trajectory: |chain, t0, dt, t1| json(api::trajectory(chain, t0, dt, t1)),
        symbolic: |chain, labels| json(api::symbolic(chain, labels)),
        check: |chain, step, cells, labels, language| {
            json(api::check_in(chain, step, cells, labels, language))
        },
        messages: |language| json(Ok(api::messages(language))),
        models: || json(Ok(api::models())),
        share_link: api::share_link,
        provide_messages: crate::i18n::provide,
    }
}

lazy_part!(
    /// The course sites' functions (their module with the `split` feature).
    fn api_part -> Api = api_functions();
);

/// The course sites' functions, once [`load_api`] has fetched them (at once without the
/// `split` feature).
#[must_use]
pub fn api() -> Option<Api> {
    #[cfg(not(feature = "split"))]
    {
        Some(api_functions())
    }
    #[cfg(feature = "split")]
    {
        API.get()
    }
}

/// Fetches the course sites' functions (chainlab.js's `load()` awaits it).
///
/// # Errors
/// Their module cannot be fetched.
pub async fn load_api() -> Result<Api, LoadFailed> {
    if let Some(api) = API.get() {
        return Ok(api);
    }
    let api = api_part().await?;
    API.set(Some(api));
    Ok(api)
}
