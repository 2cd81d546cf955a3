//! The exercise: pick a shipped one, or see the one a link or a file opened: its title
//! and statement (as text, never HTML), its share link, and leaving it.

use std::sync::Arc;

use leptos::prelude::*;

use super::source::OpenExercise;
use crate::exercise::{Language, EXERCISES};

/// The value of the "Exercise" select when none is open.
const NONE: &str = "";
/// The value of the option that stands for an exercise not shipped (a link, a file).
const OPENED: &str = "(opened)";

/// The exercise section.
#[component]
pub fn ExercisePanel(
    /// The exercise open, if any.
    #[prop(into)]
    open: Signal<Option<Arc<OpenExercise>>>,
    /// Why the exercise asked for could not be opened, if it could not.
    #[prop(into)]
    error: Signal<Option<String>>,
    /// The language statements are read in.
    language: RwSignal<Language>,
    /// Called with the exercise picked (`None`: leave the exercise, practise freely).
    on_open: Callback<Option<Arc<OpenExercise>>>,
    /// Called with an error of a shipped exercise (which the tests rule out).
    on_error: Callback<String>,
) -> impl IntoView {
    // Which shipped exercise is open, by its text.
    let shipped = move || {
        open.with(|o| {
            o.as_ref().map(|ex| {
                EXERCISES
                    .iter()
                    .find(|b| b.source == ex.text)
                    .map_or(OPENED, |b| b.name)
            })
        })
    };
    let options = EXERCISES
        .iter()
        .map(|b| {
            let name = b.name;
            let title = OpenExercise::read(b.source.to_string()).map_or_else(
                |_| format!("{name} (cannot be read)"),
                |ex| ex.file.title().to_string(),
            );
            view! {
                <option value=name prop:selected=move || shipped() == Some(name)>{title}</option>
            }
        })
        .collect_view();
    let pick = move |ev| {
        let value = event_target_value(&ev);
        if value == NONE {
            on_open.run(None);
            return;
        }
        if let Some(b) = EXERCISES.iter().find(|b| b.name == value) {
            match OpenExercise::read(b.source.to_string()) {
                Ok(ex) => on_open.run(Some(Arc::new(ex))),
                Err(e) => on_error.run(format!("The exercise {value} cannot be read: {e}")),
            }
        }
    };

    let copied = RwSignal::new(None::<String>);
    let link = move || {
        open.with(|o| {
            o.as_ref().map(|ex| {
                let location = window().location();
                let base = format!(
                    "{}{}",
                    location.origin().unwrap_or_default(),
                    location.pathname().unwrap_or_default()
                );
                format!("{base}#{}", ex.link_data())
            })
        })
    };
    let copy = move |_| {
        let Some(link) = link() else { return };
        let clipboard = window().navigator().clipboard();
        let promise = clipboard.write_text(&link);
        copied.set(Some("Copied.".into()));
        leptos::task::spawn_local(async move {
            if wasm_bindgen_futures::JsFuture::from(promise).await.is_err() {
                copied.set(Some(
                    "The browser did not allow copying: select the link and copy it.".into(),
                ));
            }
        });
    };

    let details = move || {
        open.get().map(|ex| {
            let languages = ex.file.statement().languages();
            let statement = {
                let ex = ex.clone();
                move || ex.file.statement().text(language.get()).to_string()
            };
            let choose = (languages.len() > 1).then(|| {
                let buttons = languages
                    .into_iter()
                    .map(|l| {
                        view! {
                            <option value=l.code() prop:selected=move || language.get() == l>
                                {l.code()}
                            </option>
                        }
                    })
                    .collect_view();
                view! {
                    <label class="ex-language">
                        "Statement in "
                        <select
                            data-testid="ex-language"
                            on:change=move |ev| {
                                if let Some(l) = Language::from_code(&event_target_value(&ev)) {
                                    language.set(l);
                                }
                            }
                        >
                            {buttons}
                        </select>
                    </label>
                }
            });
            view! {
                <div class="ex-open">
                    <h3 data-testid="ex-title">{ex.file.title().to_string()}</h3>
                    {choose}
                    <p class="ex-statement" data-testid="ex-statement">{statement}</p>
                    <p class="ex-share">
                        <label>
                            "Share link "
                            <input
                                type="text"
                                readonly
                                data-testid="ex-link"
                                prop:value=link
                                on:focus=move |ev| {
                                    use wasm_bindgen::JsCast;
                                    if let Some(input) = ev
                                        .target()
                                        .and_then(|t| t.dyn_into::<web_sys::HtmlInputElement>().ok())
                                    {
                                        input.select();
                                    }
                                }
                            />
                        </label>
                        " "
                        <button type="button" data-testid="ex-copy" on:click=copy>"Copy"</button>
                        " "
                        <span role="status">{move || copied.get()}</span>
                    </p>
                    <button type="button" data-testid="ex-leave" on:click=move |_| on_open.run(None)>
                        "Leave the exercise"
                    </button>
                </div>
            }
        })
    };

    view! {
        <section class="exercise" aria-labelledby="ex-heading">
            <h2 id="ex-heading">"Exercise"</h2>
            {move || error.get().map(|e| view! {
                <p class="error" role="alert" data-testid="ex-error">{e}</p>
            })}
            <p>
                <label for="exercise">"Work on"</label>
                " "
                <select id="exercise" data-testid="ex-pick" on:change=pick>
                        <option value=NONE prop:selected=move || shipped().is_none()>
                            "none: free practice"
                        </option>
                        {options}
                        <option value=OPENED disabled prop:selected=move || shipped() == Some(OPENED)>
                            "opened from a link or a file"
                        </option>
                </select>
            </p>
            {details}
        </section>
    }
}
