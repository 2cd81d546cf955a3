//! The reader's language: asked by the address (`?lang=sk`), else the one chosen last
//! (kept in `localStorage`), else the browser's, else English.

use crate::exercise::Language;

/// Where the chosen language is kept.
pub const LANGUAGE_KEY: &str = "chainlab.language";

fn storage() -> Option<web_sys::Storage> {
    web_sys::window().and_then(|w| w.local_storage().ok().flatten())
}

/// The language chosen last, else the browser's first one the page has, else English.
#[must_use]
pub fn remembered_language() -> Language {
    let stored = storage()
        .and_then(|s| s.get_item(LANGUAGE_KEY).ok().flatten())
        .and_then(|code| Language::from_code(&code));
    stored
        .or_else(|| {
            let browser = web_sys::window()?.navigator().language()?;
            let code = browser.split('-').next()?.to_ascii_lowercase();
            Language::from_code(&code)
        })
        .unwrap_or(Language::English)
}

/// Keeps `language` for the next visit (silently not, where storage is refused).
pub fn remember_language(language: Language) {
    if let Some(s) = storage() {
        let _ = s.set_item(LANGUAGE_KEY, language.code());
    }
}
