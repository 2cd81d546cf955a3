//! The reader's language: asked by the address (`?lang=sk`), else the one chosen last
//! (kept in `localStorage`), else the browser's, else English.

use leptos::prelude::*;

use crate::i18n::{catalogue, Catalogue, Language};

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

/// The page's language for the components: [`App`](super::App) provides it; a component
/// mounted alone (in the tests) reads English.
#[derive(Clone, Copy)]
pub struct I18n(Signal<Language>);

impl I18n {
    /// The page's language, from the component tree (call it in a component's body).
    #[must_use]
    pub fn get() -> Self {
        Self(use_context::<Signal<Language>>().unwrap_or_else(|| Signal::stored(Language::English)))
    }

    /// The language (reactive).
    #[must_use]
    pub fn language(self) -> Language {
        self.0.get()
    }

    /// The catalogue of the language (reactive: read in a closure, it follows the switch).
    #[must_use]
    pub fn cat(self) -> &'static Catalogue {
        catalogue(self.0.get())
    }

    /// The text of `key`, as a view or attribute value that follows the switch.
    pub fn tr(self, key: &'static str) -> impl Fn() -> &'static str + Copy + Send + Sync + 'static {
        move || catalogue(self.0.get()).text(key)
    }
}

/// The text of `key` in the page's language, following the switch (for `view!`).
pub fn tr(key: &'static str) -> impl Fn() -> &'static str + Copy + Send + Sync + 'static {
    I18n::get().tr(key)
}

/// Sets `<html lang>` (screen readers and hyphenation follow it).
pub fn set_document_language(language: Language) {
    if let Some(root) = document().document_element() {
        let _ = root.set_attribute("lang", language.code());
    }
}

/// The page-wide language select: every text of the page follows it, and it is
/// remembered for the next visit.
#[component]
pub fn LanguageSwitch(language: RwSignal<Language>) -> impl IntoView {
    let options = Language::ALL
        .into_iter()
        .map(|l| {
            view! {
                <option value=l.code() lang=l.code() prop:selected=move || language.get() == l>
                    {l.endonym()}
                </option>
            }
        })
        .collect_view();
    view! {
        <label class="language-switch">
            {tr("common.language")}
            " "
            <select
                data-testid="language"
                on:change=move |ev| {
                    if let Some(l) = Language::from_code(&event_target_value(&ev)) {
                        language.set(l);
                    }
                }
            >
                {options}
            </select>
        </label>
    }
}
