//! The embed mode's side of the host page API (`docs/embedding.md`): posting
//! [`HostMessage`]s to the page that frames this one, and its height whenever it changes.

use std::cell::Cell;
use std::rc::Rc;

use wasm_bindgen::closure::Closure;
use wasm_bindgen::JsCast;

use crate::workbench::HostMessage;

/// Posts `message` to the host page, when the page is framed (else does nothing).
///
/// The target origin is `*`: the messages carry only what the student did on this
/// exercise (what a course page records), and the host may be any course site.
pub fn post(message: &HostMessage) {
    let Some(window) = web_sys::window() else {
        return;
    };
    let Ok(Some(parent)) = window.parent() else {
        return;
    };
    if parent == window {
        return;
    }
    if let Ok(value) = js_sys::JSON::parse(&message.to_json()) {
        let _ = parent.post_message(&value, "*");
    }
}

/// Reports the page's height to the host now and whenever it changes.
pub fn report_height() {
    let Some(root) = web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.document_element())
    else {
        return;
    };
    let last = Rc::new(Cell::new(0_u32));
    let measure = {
        let root = root.clone();
        move || {
            let height = u32::try_from(root.scroll_height()).unwrap_or(0);
            if height != last.get() {
                last.set(height);
                post(&HostMessage::Height { height });
            }
        }
    };
    measure();
    let callback = Closure::<dyn FnMut()>::new(measure);
    if let Ok(observer) = web_sys::ResizeObserver::new(callback.as_ref().unchecked_ref()) {
        observer.observe(&root);
        if let Some(body) = web_sys::window()
            .and_then(|w| w.document())
            .and_then(|d| d.body())
        {
            observer.observe(&body);
        }
    }
    // The observer lives as long as the page.
    callback.forget();
}
