//! Saving a file the page made: a text (SVG, CSV) or bytes (a zip) as a Blob, or a data
//! URL (PNG), through a temporary `<a download>`.

use std::time::Duration;

use leptos::prelude::*;
use wasm_bindgen::{JsCast, JsValue};
use web_sys::js_sys::Array;
use web_sys::{Blob, BlobPropertyBag, HtmlAnchorElement, Url};

use super::language::remembered_language;
use crate::i18n::catalogue;

/// Why a file cannot be saved, in words.
fn describe(e: &JsValue) -> String {
    e.as_string()
        .or_else(|| {
            e.dyn_ref::<web_sys::js_sys::Error>()
                .map(|e| String::from(e.message()))
        })
        .unwrap_or_else(|| {
            catalogue(remembered_language())
                .text("page.download.refused")
                .to_string()
        })
}

/// Starts the download of `url` as `name`.
///
/// # Errors
/// The browser's reason, in words.
pub fn download_url(name: &str, url: &str) -> Result<(), String> {
    let anchor: HtmlAnchorElement = document()
        .create_element("a")
        .map_err(|e| describe(&e))?
        .unchecked_into();
    anchor.set_href(url);
    anchor.set_download(name);
    anchor.click();
    Ok(())
}

/// Starts the download of `blob` as a file `name`.
fn download_blob(name: &str, blob: Result<Blob, JsValue>) -> Result<(), String> {
    let blob = blob.map_err(|e| describe(&e))?;
    let url = Url::create_object_url_with_blob(&blob).map_err(|e| describe(&e))?;
    let result = download_url(name, &url);
    // Revoked later, not at once: the download reads the URL after the click.
    set_timeout(
        move || {
            let _ = Url::revoke_object_url(&url);
        },
        Duration::from_secs(30),
    );
    result
}

/// Starts the download of `text` as a file `name` of type `mime`.
///
/// # Errors
/// The browser's reason, in words.
pub fn download_text(name: &str, mime: &str, text: &str) -> Result<(), String> {
    let parts = Array::of1(&JsValue::from_str(text));
    let options = BlobPropertyBag::new();
    options.set_type(mime);
    download_blob(
        name,
        Blob::new_with_str_sequence_and_options(&parts, &options),
    )
}

/// Starts the download of `bytes` as a file `name` of type `mime` (a zip, say).
///
/// # Errors
/// The browser's reason, in words.
pub fn download_bytes(name: &str, mime: &str, bytes: &[u8]) -> Result<(), String> {
    let parts = Array::of1(&web_sys::js_sys::Uint8Array::from(bytes));
    let options = BlobPropertyBag::new();
    options.set_type(mime);
    download_blob(
        name,
        Blob::new_with_u8_array_sequence_and_options(&parts, &options),
    )
}
