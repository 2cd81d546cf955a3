//! A canvas of the page and its 2D drawing context, fetched as every drawing part does.

use leptos::html::Canvas;
use leptos::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

/// The canvas behind `canvas` and its 2D context, once it is mounted (`None` before, or
/// when the browser gives no 2D context). Read inside an effect, it tracks the mount.
pub fn canvas_2d(canvas: NodeRef<Canvas>) -> Option<(HtmlCanvasElement, CanvasRenderingContext2d)> {
    let element = canvas.get()?;
    let context = element.get_context("2d").ok()??;
    Some((element, context.dyn_into().ok()?))
}
