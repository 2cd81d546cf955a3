//! Offline use: the page registers the service worker that `scripts/postbuild.mjs` wrote
//! beside it (named by `<meta name="chainlab-offline" content="sw.js">`), which keeps this
//! build's files so that the page opens with no network. A page without that meta (the
//! `trunk serve` debug build) or a browser without service workers (a plain-HTTP host
//! other than localhost) works as before, online only.

use js_sys::{Function, Promise, Reflect};
use wasm_bindgen::closure::Closure;
use wasm_bindgen::{JsCast, JsValue};

/// Registers the build's service worker, if it has one (the page calls it once it is
/// built, `app::Start::when_built`). Never fails the page: a refused registration only
/// means no offline copy.
pub fn register_offline() {
    let Some(window) = web_sys::window() else {
        return;
    };
    let script = window
        .document()
        .and_then(|d| {
            d.query_selector("meta[name=chainlab-offline]")
                .ok()
                .flatten()
        })
        .and_then(|m| m.get_attribute("content"))
        .filter(|s| !s.is_empty());
    let Some(script) = script else {
        return;
    };
    let navigator = window.navigator();
    let Ok(container) = Reflect::get(navigator.as_ref(), &JsValue::from_str("serviceWorker"))
    else {
        return;
    };
    if container.is_undefined() || container.is_null() {
        return;
    }
    let register = Reflect::get(&container, &JsValue::from_str("register"))
        .ok()
        .and_then(|f| f.dyn_into::<Function>().ok());
    let Some(register) = register else {
        return;
    };
    if let Ok(promise) = register.call1(&container, &JsValue::from_str(&script)) {
        if let Ok(promise) = promise.dyn_into::<Promise>() {
            // Handled, so a refusal is no unhandled rejection on the console.
            let refused = Closure::<dyn FnMut(JsValue)>::new(|_: JsValue| {});
            let _ = promise.catch(&refused);
            refused.forget();
        }
    }
}
