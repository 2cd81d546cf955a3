//! What the student sees if Chainlab itself fails: a Rust panic stops the page's wasm
//! (the release build aborts), so the notice is plain DOM, written by the panic hook
//! before the abort. The work is safe: the workbench stores every change in
//! `localStorage` as it is typed.

use wasm_bindgen::JsCast;

use super::language::remembered_language;
use crate::i18n::catalogue;

/// The notice's element id.
pub const CRASH_NOTICE_ID: &str = "chainlab-crash";

/// Installs the panic hook: the panic goes to the console (with its stack) and the
/// notice to the top of the page.
pub fn install_panic_notice() {
    std::panic::set_hook(Box::new(|info| {
        console_error_panic_hook::hook(info);
        show_crash_notice(&info.to_string());
    }));
}

/// Shows, once, at the top of the page: that Chainlab stopped, that the work is saved,
/// what to do, and `detail` for a report.
pub fn show_crash_notice(detail: &str) {
    let Some(document) = web_sys::window().and_then(|w| w.document()) else {
        return;
    };
    if document.get_element_by_id(CRASH_NOTICE_ID).is_some() {
        return;
    }
    let Some(body) = document.body() else {
        return;
    };
    let Ok(notice) = document.create_element("div") else {
        return;
    };
    notice.set_id(CRASH_NOTICE_ID);
    notice.set_class_name("crash-notice");
    let _ = notice.set_attribute("role", "alert");
    let cat = catalogue(remembered_language());
    let text = |tag: &str, content: &str| {
        document
            .create_element(tag)
            .ok()
            .inspect(|e| e.set_text_content(Some(content)))
    };
    let parts = [
        text("strong", cat.text("page.crash.stopped")),
        text("p", cat.text("page.crash.saved")),
        text("p", &cat.fill("page.crash.report", &[("detail", detail)])),
    ];
    for part in parts.into_iter().flatten() {
        let _ = notice.append_child(&part);
    }
    let first = body.first_child();
    let _ = body.insert_before(notice.unchecked_ref(), first.as_ref());
}
