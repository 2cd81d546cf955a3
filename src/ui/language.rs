//! The reader's language: asked by the address (`?lang=sk`), else the one chosen last
//! (kept in `localStorage`), else the browser's, else English.

use leptos::prelude::*;

use wasm_bindgen::JsCast;
use wasm_bindgen_futures::JsFuture;

use crate::i18n::{catalogue, is_available, Catalogue, Language, SECTIONS};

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

/// The language the page opens in: the address's (`?lang=sk`), else
/// [`remembered_language`].
#[must_use]
pub fn asked_language() -> Language {
    let location = window().location();
    crate::exercise::address::read(
        &location.search().unwrap_or_default(),
        &location.hash().unwrap_or_default(),
    )
    .0
    .language
    .unwrap_or_else(remembered_language)
}

/// Keeps `language` for the next visit (silently not, where storage is refused).
pub fn remember_language(language: Language) {
    if let Some(s) = storage() {
        let _ = s.set_item(LANGUAGE_KEY, language.code());
    }
}

super::lazy::lazy_part!(
    /// The reader of fetched catalogue files, TOML (its module with the `split` feature,
    /// fetched with the first language that is not English).
    fn catalogue_reader -> crate::i18n::Provide = crate::i18n::provide;
);

/// Fetches the messages of `language` from beside the page, `i18n/<code>/<section>.toml`
/// (www/index.html copies them there), unless they are there already (English is
/// compiled in). All files are asked for at once. False when a file could not be had
/// (offline before the service worker kept them): the language is then not shown.
pub async fn load_language(language: Language) -> bool {
    if is_available(language) {
        return true;
    }
    let requests: Vec<_> = SECTIONS
        .iter()
        .map(|section| {
            let url = format!("i18n/{}/{section}.toml", language.code());
            (*section, JsFuture::from(window().fetch_with_str(&url)))
        })
        .collect();
    // Its reader comes while the files do.
    let Ok(provide) = catalogue_reader().await else {
        return false;
    };
    let mut texts = Vec::with_capacity(requests.len());
    for (section, request) in requests {
        let Some(response) = request
            .await
            .ok()
            .and_then(|r| r.dyn_into::<web_sys::Response>().ok())
            .filter(web_sys::Response::ok)
        else {
            return false;
        };
        let Some(text) = response.text().ok().map(JsFuture::from) else {
            return false;
        };
        let Some(text) = text.await.ok().and_then(|t| t.as_string()) else {
            return false;
        };
        texts.push((section, text));
    }
    let files: Vec<(&str, &str)> = texts.iter().map(|(s, t)| (*s, t.as_str())).collect();
    if let Err(errors) = provide(language, &files) {
        for e in errors {
            leptos::logging::warn!("{e}");
        }
    }
    true
}

/// The language the page shows for the one `chosen`: the chosen one once its messages
/// are there ([`load_language`], started when it is chosen), until then the one shown
/// before (when they cannot be fetched, it stays so).
pub fn shown_language(chosen: RwSignal<Language>) -> Signal<Language> {
    let first = chosen.get_untracked();
    let shown = RwSignal::new(if is_available(first) {
        first
    } else {
        Language::English
    });
    Effect::new(move |_| {
        let language = chosen.get();
        if is_available(language) {
            shown.set(language);
            return;
        }
        leptos::task::spawn_local(async move {
            // Not loaded (offline before the service worker kept the files, or the page
            // left while fetching): the choice stays, to be fetched at the next visit.
            if load_language(language).await && chosen.get_untracked() == language {
                shown.set(language);
            }
        });
    });
    shown.into()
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
