//! The JavaScript functions of the page's module (`docs/javascript.md`): thin
//! wasm-bindgen wrappers over [`crate::api`], each result a plain JavaScript object (the
//! JSON of the core's result), each error a JavaScript `Error` with the core's sentence.
//! The functions themselves are a part of the page's wasm (`crate::ui::checking`), fetched
//! by chainlab.js's `load()` through [`load_functions`].

use wasm_bindgen::prelude::*;

use crate::api;
use crate::ui::checking::{self, Api};

/// The functions, once `load()` has fetched them.
fn functions() -> Result<Api, JsError> {
    checking::api().ok_or_else(|| {
        JsError::new("Chainlab's functions are not loaded yet: await load() from chainlab.js first")
    })
}

fn to_js(json: Result<String, String>) -> Result<JsValue, JsError> {
    let json = json.map_err(|e| JsError::new(&e))?;
    js_sys::JSON::parse(&json).map_err(|_| JsError::new("the result cannot be given to JavaScript"))
}

/// `loadFunctions()`: fetches the module of the functions below (chainlab.js's `load()`
/// awaits it; once is enough).
///
/// # Errors
/// The module cannot be fetched (the network may be gone).
#[wasm_bindgen(js_name = loadFunctions)]
pub async fn load_functions() -> Result<(), JsError> {
    checking::load_api().await.map(|_| ()).map_err(|_| {
        JsError::new("Chainlab's functions could not be fetched (the network may be gone)")
    })
}

/// `models()`: every built-in model, `[{name, title}]`.
///
/// # Errors
/// Never in practice (a result that cannot be converted).
#[wasm_bindgen]
pub fn models() -> Result<JsValue, JsError> {
    to_js((functions()?.models)())
}

/// `evaluate(chain, t)`: every matrix of the chain at `t` and r_1M, v_1M, a_1M; `chain`
/// is a built-in model's name or a chain file's text.
///
/// # Errors
/// The chain's error (line, column, field), or a value not finite at `t`.
#[wasm_bindgen]
pub fn evaluate(chain: &str, t: f64) -> Result<JsValue, JsError> {
    to_js((functions()?.evaluate)(chain, t))
}

/// `trajectory(chain, t0, dt, t1)`: `{t, x, y, z, vx, vy, vz, ax, ay, az}` on the
/// inclusive grid t0:dt:t1.
///
/// # Errors
/// The chain's or the grid's error.
#[wasm_bindgen]
pub fn trajectory(chain: &str, t0: f64, dt: f64, t1: f64) -> Result<JsValue, JsError> {
    to_js((functions()?.trajectory)(chain, t0, dt, t1))
}

/// `symbolic(chain, labels)`: every step multiplied out, `[{name, paper, simplified,
/// latex, mathml}]`.
///
/// # Errors
/// The chain's error, or a chain outside the symbolic engine's class.
#[wasm_bindgen]
pub fn symbolic(chain: &str, labels: bool) -> Result<JsValue, JsError> {
    to_js((functions()?.symbolic)(chain, labels))
}

/// `check(chain, step, cells, labels, language)`: the student's entries of one step, row
/// by row, checked: `{correct, entries: [{verdict, message}], diagnoses}`, the messages in
/// `language` (`en`, `sk`, `uk`; English when left out).
///
/// # Errors
/// The chain's error, a step the chain does not have, or a language Chainlab does not
/// speak.
#[wasm_bindgen]
pub fn check(
    chain: &str,
    step: &str,
    cells: Vec<String>,
    labels: bool,
    language: Option<String>,
) -> Result<JsValue, JsError> {
    let language =
        api::language(language.as_deref().unwrap_or("en")).map_err(|e| JsError::new(&e))?;
    to_js((functions()?.check)(chain, step, &cells, labels, language))
}

/// `messages(language)`: every text of the page in `language` (`en`, `sk`, `uk`), by key.
///
/// # Errors
/// A language Chainlab does not speak.
#[wasm_bindgen]
pub fn messages(language: &str) -> Result<JsValue, JsError> {
    let language = api::language(language).map_err(|e| JsError::new(&e))?;
    to_js((functions()?.messages)(language))
}

/// `shareLink(exerciseText)`: the data of the exercise's share link (`e1.…`).
///
/// # Errors
/// The exercise's error (line, column, field).
#[wasm_bindgen(js_name = shareLink)]
pub fn share_link(exercise_text: &str) -> Result<String, JsError> {
    (functions()?.share_link)(exercise_text).map_err(|e| JsError::new(&e))
}

/// `provideMessages(language, files)`: the messages of `language` (`sk`, `uk`) from its
/// catalogue files' texts by section, `{workbench: "…", …}`. The module has English
/// only; chainlab.js's `load()` fetches the others from `i18n/` beside it and gives them
/// here, so that `messages()` and `check()` speak every language.
///
/// # Errors
/// A language Chainlab does not speak; a file missing or not readable (its messages then
/// read English).
#[wasm_bindgen(js_name = provideMessages)]
pub fn provide_messages(language: &str, files: &js_sys::Object) -> Result<(), JsError> {
    let language = api::language(language).map_err(|e| JsError::new(&e))?;
    let texts: Vec<(String, String)> = js_sys::Object::entries(files)
        .iter()
        .filter_map(|entry| {
            let entry = js_sys::Array::from(&entry);
            Some((entry.get(0).as_string()?, entry.get(1).as_string()?))
        })
        .collect();
    let files: Vec<(&str, &str)> = texts
        .iter()
        .map(|(s, t)| (s.as_str(), t.as_str()))
        .collect();
    (functions()?.provide_messages)(language, &files).map_err(|errors| {
        let errors: Vec<String> = errors.iter().map(ToString::to_string).collect();
        JsError::new(&errors.join("; "))
    })
}
