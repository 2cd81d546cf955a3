//! The exercise: pick a shipped one, or see the one a link or a file opened: its title
//! and statement (as text, never HTML), and behind "Share / hand in" (closed on every
//! opening) its share link, its SCORM package and leaving it.

use std::sync::Arc;

use leptos::prelude::*;

use super::language::{tr, I18n};
use super::source::{open_shipped, OpenError, OpenExercise};
use crate::exercise::address::fingerprint;
use crate::exercise::{Language, ShippedExercise, SHIPPED};
use crate::i18n::UserMessage;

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
    error: Signal<Option<OpenError>>,
    /// The page's language, which statements are read in.
    #[prop(into)]
    language: Signal<Language>,
    /// Called with the exercise picked (`None`: leave the exercise, practise freely).
    on_open: Callback<Option<Arc<OpenExercise>>>,
    /// Called with an error of a shipped exercise (which the tests rule out).
    on_error: Callback<OpenError>,
    /// "Try again" when the exercise the address asks for, or the page's reader, could
    /// not be fetched.
    #[prop(default = None)]
    retry: Option<Callback<()>>,
    /// Whether the exercise is fixed by the page's host (the embed): then only its title
    /// and statement are shown, without the "Work on" select, the share link, the SCORM
    /// package and leaving it.
    #[prop(optional)]
    fixed: bool,
) -> impl IntoView {
    let i18n = I18n::get();
    // Which shipped exercise is open, by its text's fingerprint.
    let shipped = Memo::new(move |_| {
        open.with(|o| {
            o.as_ref().map(|ex| {
                let key = fingerprint(&ex.text);
                SHIPPED
                    .iter()
                    .find(|b| b.fingerprint == key)
                    .map_or(OPENED, |b| b.name)
            })
        })
    });
    let options = SHIPPED
        .iter()
        .map(|b| {
            let name = b.name;
            let title = b.title();
            let title = move || title.text(language.get()).to_string();
            view! {
                <option value=name prop:selected=move || shipped.get() == Some(name)>{title}</option>
            }
        })
        .collect_view();
    // The shipped exercise being fetched (its file and the reader), or why it could not
    // be: the page stays as it is meanwhile, the student's work with it.
    let picking = RwSignal::new(None::<Picking>);
    let fetch = move |b: &'static ShippedExercise| {
        picking.set(Some(Picking {
            name: b.name,
            failed: None,
        }));
        leptos::task::spawn_local(async move {
            let opened = open_shipped(b).await;
            // Only the last pick counts (the student may have picked another meanwhile).
            if picking.with_untracked(|p| p.as_ref().map(|p| p.name)) != Some(b.name) {
                return;
            }
            match opened {
                Ok(ex) => {
                    picking.set(None);
                    on_open.run(Some(Arc::new(ex)));
                }
                Err(error @ OpenError::Shipped { .. }) => {
                    picking.set(None);
                    on_error.run(error);
                }
                Err(error) => picking.set(Some(Picking {
                    name: b.name,
                    failed: Some(error),
                })),
            }
        });
    };
    let pick = move |ev| {
        let value = event_target_value(&ev);
        picking.set(None);
        if value == NONE {
            on_open.run(None);
            return;
        }
        if let Some(b) = SHIPPED.iter().find(|b| b.name == value) {
            fetch(b);
        }
    };
    let picking_view = move || {
        picking.with(|p| {
            p.as_ref().map(|p| match &p.failed {
                None => view! {
                    <p class="lazy-loading" role="status" aria-live="polite" data-testid="ex-loading">
                        {tr("split.exercise_loading")}
                    </p>
                }
                .into_any(),
                Some(error) => {
                    let (error, name) = (error.clone(), p.name);
                    let retry = move |_| {
                        if let Some(b) = SHIPPED.iter().find(|b| b.name == name) {
                            fetch(b);
                        }
                    };
                    view! {
                        <div class="lazy-failed" role="alert" data-testid="ex-load-failed">
                            <p class="error">{move || error.message().render(i18n.cat())}</p>
                            <button type="button" on:click=retry>{tr("split.retry")}</button>
                        </div>
                    }
                    .into_any()
                }
            })
        })
    };

    // The teacher's controls (the share link, the SCORM package) are a part of the
    // page's wasm (super::lazy), fetched when "Share / hand in" is first opened.
    let hand_in_open = RwSignal::new(false);

    let details = move || {
        open.get().map(|ex| {
            let statement = {
                let ex = ex.clone();
                move || ex.file.statement().text(language.get()).to_string()
            };
            let title = view! {
                <h3 data-testid="ex-title">{{
                    let ex = ex.clone();
                    move || ex.file.title_in(language.get()).to_string()
                }}</h3>
                <p class="ex-statement" data-testid="ex-statement">{statement}</p>
            };
            if fixed {
                return view! { <div class="ex-open">{title}</div> }.into_any();
            }
            view! {
                <div class="ex-open">
                    {title}
                    <super::exercise_figure::ExerciseFigure chain=ex.file.chain().clone()/>
                    // The teacher's controls after the workbench's way in: closed, so that
                    // on a phone the grid is not below a screen of links and buttons.
                    <details class="ex-hand-in" data-testid="ex-hand-in" on:toggle=move |ev| {
                        use wasm_bindgen::JsCast;
                        let open = ev
                            .target()
                            .and_then(|t| t.dyn_into::<web_sys::HtmlDetailsElement>().ok())
                            .is_some_and(|d| d.open());
                        if open && !hand_in_open.get_untracked() {
                            hand_in_open.set(true);
                        }
                    }>
                        <summary data-testid="ex-hand-in-summary">{i18n.tr("ux7.hand_in")}</summary>
                        <super::lazy::LazyPart load=|| Box::pin(hand_in_part()) inputs=ex.clone() wanted=hand_in_open later=true/>
                        <button type="button" data-testid="ex-leave" on:click=move |_| on_open.run(None)>
                            {i18n.tr("exercise.panel.leave")}
                        </button>
                    </details>
                </div>
            }
            .into_any()
        })
    };
    let pick_exercise = (!fixed).then(|| {
        view! {
            <p>
                <label for="exercise">{tr("exercise.panel.work_on")}</label>
                " "
                <select id="exercise" data-testid="ex-pick" on:change=pick>
                        <option value=NONE prop:selected=move || shipped.get().is_none()>
                            {tr("exercise.panel.none")}
                        </option>
                        {options}
                        <option value=OPENED disabled prop:selected=move || shipped.get() == Some(OPENED)>
                            {tr("exercise.panel.opened")}
                        </option>
                </select>
            </p>
            {picking_view}
        }
    });

    view! {
        <section class="exercise" aria-labelledby="ex-heading">
            <h2 id="ex-heading">{tr("exercise.panel.heading")}</h2>
            {move || error.get().map(|e| {
                let again = retry.filter(|_| e.may_pass()).map(|retry| view! {
                    " "
                    <button type="button" data-testid="ex-retry" on:click=move |_| retry.run(())>
                        {tr("split.retry")}
                    </button>
                });
                view! {
                    <p class="error" role="alert" data-testid="ex-error">
                        {move || e.message().render(i18n.cat())}
                        {again}
                    </p>
                }
            })}
            {pick_exercise}
            {details}
        </section>
    }
}

/// A shipped exercise picked in "Work on", being fetched.
#[derive(Clone)]
struct Picking {
    /// Its name.
    name: &'static str,
    /// Why it could not be fetched (then "Try again").
    failed: Option<OpenError>,
}

super::lazy::lazy_part!(
    /// "Share / hand in"'s share link and SCORM package (their module with the `split`
    /// feature).
    fn hand_in_part -> super::lazy::Make<Arc<OpenExercise>> = hand_in_view;
);

/// The share link with its copy button, and the SCORM package, for `ex`.
fn hand_in_view(ex: Arc<OpenExercise>) -> AnyView {
    let i18n = I18n::get();
    // What copying the link did: `Some(true)` copied, `Some(false)` refused.
    let copied = RwSignal::new(None::<bool>);
    let location = window().location();
    let link = format!(
        "{}{}#{}",
        location.origin().unwrap_or_default(),
        location.pathname().unwrap_or_default(),
        ex.link_data()
    );
    let copy = {
        let link = link.clone();
        move |_| {
            let clipboard = window().navigator().clipboard();
            let promise = clipboard.write_text(&link);
            copied.set(Some(true));
            leptos::task::spawn_local(async move {
                if wasm_bindgen_futures::JsFuture::from(promise).await.is_err() {
                    copied.set(Some(false));
                }
            });
        }
    };
    view! {
        <p class="ex-share">
            <label>
                {i18n.tr("exercise.panel.share_link")}
                " "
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
            <button type="button" data-testid="ex-copy" on:click=copy>{i18n.tr("exercise.panel.copy")}</button>
            " "
            <span role="status">
                {move || {
                    copied.get().map(|ok| {
                        if ok {
                            i18n.cat().text("exercise.panel.copied")
                        } else {
                            i18n.cat().text("exercise.panel.copy_refused")
                        }
                    })
                }}
            </span>
        </p>
        <super::scorm_download::ScormDownload exercise=ex/>
    }
    .into_any()
}
