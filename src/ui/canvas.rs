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

/// A canvas of `size` pixels (width, height) that a screen reader reads as an image
/// labelled `label`, drawn on through `canvas`. An `id` or handlers are given after `{..}`.
#[component]
pub fn ImageCanvas<L>(
    /// The canvas, to draw on once it is mounted.
    canvas: NodeRef<Canvas>,
    /// Its `data-testid`.
    testid: &'static str,
    /// Its width and height in pixels.
    size: (u32, u32),
    /// What it shows, in words.
    label: L,
) -> impl IntoView
where
    L: Fn() -> &'static str + Send + Sync + 'static,
{
    view! {
        <canvas
            node_ref=canvas
            data-testid=testid
            width=size.0
            height=size.1
            role="img"
            aria-label=label
        ></canvas>
    }
}
