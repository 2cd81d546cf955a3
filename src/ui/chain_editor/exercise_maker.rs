//! "Make an exercise from this chain": the steps to ask (ticked, in the paper's order), a
//! title, a statement and hints per step; the exercise file
//! ([`ExerciseDraft::to_toml`]) is read back through [`crate::exercise::load`] as it is
//! typed, and downloaded or given as an exercise link. What is typed is kept in
//! `localStorage`.

use leptos::prelude::*;

use super::super::download::download_text;
use super::super::language::{tr, I18n};
use super::share::link_to;
use super::Editor;
use crate::exercise::author::ExerciseDraft;
use crate::exercise::{encode, load, ExerciseError};
use crate::ui::local_store::{self, Kept};

/// Where the form is kept.
const KEY: &str = "chainlab.chain-editor.exercise";

/// What the last download or copy did.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Said {
    Downloaded,
    NotDownloaded,
    Copied,
    CopyRefused,
}

impl Said {
    fn message(self, cat: &'static crate::i18n::Catalogue) -> &'static str {
        match self {
            Self::Downloaded => cat.text("author.make.downloaded"),
            Self::NotDownloaded => cat.text("author.make.not_downloaded"),
            Self::Copied => cat.text("author.make.copied"),
            Self::CopyRefused => cat.text("author.make.copy_refused"),
        }
    }
}

/// The form as stored (what the teacher typed).
#[derive(Clone, Debug, PartialEq, Default, serde::Serialize, serde::Deserialize)]
#[serde(default)]
struct Form {
    title: String,
    statement: String,
    /// The steps asked; `None` until the teacher first ticks or unticks one (then every
    /// step of the chain is asked).
    steps: Option<Vec<String>>,
    /// Per step, its hints as typed, one a line.
    hints: Vec<(String, String)>,
    no_reveal: bool,
    labels: bool,
}

fn load_form() -> Form {
    let loaded = local_store::load(KEY, Kept::Chain, |text| match text {
        Some(text) => match serde_json::from_str::<Form>(text) {
            Ok(f) => (f, None),
            Err(e) => (Form::default(), Some(e.to_string())),
        },
        None => (Form::default(), None),
    });
    loaded.value
}

/// The exercise maker, under the editor's form.
#[component]
pub(super) fn ExerciseMaker(
    /// The editor's state.
    ed: Editor,
) -> impl IntoView {
    let i18n = I18n::get();
    let form = RwSignal::new(load_form());
    Effect::new(move |first_done: Option<()>| {
        form.with(|f| {
            if first_done.is_some() {
                if let Ok(text) = serde_json::to_string(f) {
                    let _ = local_store::save(KEY, Kept::Chain, &text);
                }
            }
        });
    });
    // Every step of the chain the draft builds (none while it has problems).
    let all_steps = Memo::new(move |_| {
        ed.built.with(|b| {
            b.as_ref()
                .map(|c| {
                    crate::steps::steps(c)
                        .into_iter()
                        .map(|s| s.name)
                        .collect::<Vec<_>>()
                })
                .unwrap_or_default()
        })
    });
    let has_labels = Memo::new(move |_| {
        ed.built.with(|b| {
            b.as_ref()
                .is_ok_and(|c| c.joints().iter().any(|j| j.label.is_some()))
        })
    });
    let asked = Memo::new(move |_| {
        let all = all_steps.get();
        form.with(|f| match &f.steps {
            None => all,
            Some(chosen) => all.into_iter().filter(|s| chosen.contains(s)).collect(),
        })
    });
    // The exercise file, and whether it reads.
    let made = Memo::new(move |_| {
        let chain_file = ed.draft.with(|d| d.to_toml()).ok()?;
        let steps = asked.get();
        let text = form.with(|f| {
            let title = if f.title.trim().is_empty() {
                ed.draft.with(|d| {
                    if d.title.trim().is_empty() {
                        d.name.trim().to_string()
                    } else {
                        d.title.trim().to_string()
                    }
                })
            } else {
                f.title.clone()
            };
            ExerciseDraft {
                title,
                statement: f.statement.clone(),
                hints: f
                    .hints
                    .iter()
                    .map(|(s, h)| (s.clone(), h.lines().map(str::to_string).collect()))
                    .collect(),
                steps,
                reveal: !f.no_reveal,
                labels: f.labels && has_labels.get(),
            }
            .to_toml(&chain_file)
        });
        let read: Result<(usize, usize), ExerciseError> = load(&text).map(|ex| {
            let hints = ex.all_hints().values().map(Vec::len).sum();
            (ex.asked().len(), hints)
        });
        Some((text, read))
    });
    let ok = move || made.with(|m| matches!(m, Some((_, Ok(_)))));
    let status = move || {
        let cat = i18n.cat();
        made.with(|m| match m {
            None => cat.text("author.make.chain_first").to_string(),
            Some((_, Ok((steps, hints)))) => {
                let steps = cat.count("author.make.steps", *steps as u64, &[]);
                let hints = cat.count("author.make.hints", *hints as u64, &[]);
                cat.fill("author.make.valid", &[("steps", &steps), ("hints", &hints)])
            }
            Some((_, Err(e))) => cat.fill("author.make.invalid", &[("error", &e.what(cat))]),
        })
    };
    let link = move || {
        made.with(|m| match m {
            Some((text, Ok(_))) => link_to(&encode(text)),
            _ => String::new(),
        })
    };
    let said = RwSignal::new(None::<Said>);
    let download = move |_| {
        let Some((text, Ok(_))) = made.get_untracked() else {
            return;
        };
        let name = ed.draft.with_untracked(|d| d.name.trim().to_string());
        let file = format!(
            "{}-exercise.toml",
            if name.is_empty() { "chain" } else { &name }
        );
        said.set(Some(
            match download_text(&file, "application/toml", &text) {
                Ok(()) => Said::Downloaded,
                Err(_) => Said::NotDownloaded,
            },
        ));
    };
    let copy = move |_| {
        let link = link();
        if link.is_empty() {
            return;
        }
        let promise = window().navigator().clipboard().write_text(&link);
        said.set(Some(Said::Copied));
        leptos::task::spawn_local(async move {
            if wasm_bindgen_futures::JsFuture::from(promise).await.is_err() {
                said.set(Some(Said::CopyRefused));
            }
        });
    };

    let toggle = move |name: String, on: bool| {
        let all = all_steps.get_untracked();
        let now = asked.get_untracked();
        let next = all
            .into_iter()
            .filter(|s| if *s == name { on } else { now.contains(s) })
            .collect();
        form.update(|f| f.steps = Some(next));
    };
    let hints_of = move |name: &str| {
        form.with(|f| {
            f.hints
                .iter()
                .find(|(s, _)| s == name)
                .map(|(_, h)| h.clone())
                .unwrap_or_default()
        })
    };
    let set_hints = move |name: String, text: String| {
        form.update(|f| match f.hints.iter_mut().find(|(s, _)| *s == name) {
            Some((_, h)) => *h = text,
            None => f.hints.push((name, text)),
        });
    };
    let steps_view = move || {
        all_steps
            .get()
            .into_iter()
            .map(|name| {
                let checked = {
                    let name = name.clone();
                    move || asked.with(|a| a.contains(&name))
                };
                let on_change = {
                    let name = name.clone();
                    move |ev| toggle(name.clone(), event_target_checked(&ev))
                };
                let hint_label = {
                    let name = name.clone();
                    move || {
                        i18n.cat()
                            .fill("author.make.hints_label", &[("step", &name)])
                    }
                };
                let value = {
                    let name = name.clone();
                    move || hints_of(&name)
                };
                let on_input = {
                    let name = name.clone();
                    move |ev| set_hints(name.clone(), event_target_value(&ev))
                };
                let shown = checked.clone();
                let box_id = format!("ce-make-step-{name}");
                let hints_id = format!("ce-make-hints-{name}");
                view! {
                    <li class="ce-make-step">
                        <label>
                            <input
                                type="checkbox"
                                data-testid=box_id
                                prop:checked=checked
                                on:change=on_change
                            />
                            " "
                            <code>{name}</code>
                        </label>
                        <Show when=shown>
                            <textarea
                                rows="2"
                                cols="40"
                                aria-label=hint_label.clone()
                                placeholder=tr("author.make.hints_placeholder")
                                data-testid=hints_id.clone()
                                prop:value=value.clone()
                                on:input=on_input.clone()
                            ></textarea>
                        </Show>
                    </li>
                }
            })
            .collect_view()
    };

    view! {
        <details class="ce-make" data-testid="ce-make">
            <summary>{tr("author.make.heading")}</summary>
            <p>
                <label>
                    {tr("author.make.title")}
                    " "
                    <input
                        type="text"
                        size="40"
                        data-testid="ce-make-title"
                        placeholder=move || ed.draft.with(|d| if d.title.trim().is_empty() { d.name.clone() } else { d.title.clone() })
                        prop:value=move || form.with(|f| f.title.clone())
                        on:input=move |ev| {
                            let v = event_target_value(&ev);
                            form.update(|f| f.title = v);
                        }
                    />
                </label>
            </p>
            <p>
                <label for="ce-make-statement">{tr("author.make.statement")}</label>
                <br/>
                <textarea
                    id="ce-make-statement"
                    rows="4"
                    cols="60"
                    data-testid="ce-make-statement"
                    placeholder=tr("author.make.statement_placeholder")
                    prop:value=move || form.with(|f| f.statement.clone())
                    on:input=move |ev| {
                        let v = event_target_value(&ev);
                        form.update(|f| f.statement = v);
                    }
                ></textarea>
            </p>
            <fieldset>
                <legend>{tr("author.make.steps_legend")}</legend>
                <ol class="ce-make-steps">{steps_view}</ol>
            </fieldset>
            <p>
                <label>
                    <input
                        type="checkbox"
                        data-testid="ce-make-reveal"
                        prop:checked=move || form.with(|f| !f.no_reveal)
                        on:change=move |ev| {
                            let on = event_target_checked(&ev);
                            form.update(|f| f.no_reveal = !on);
                        }
                    />
                    " "
                    {tr("author.make.reveal")}
                </label>
                " "
                <Show when=move || has_labels.get()>
                <label>
                    <input
                        type="checkbox"
                        data-testid="ce-make-labels"
                        prop:checked=move || form.with(|f| f.labels)
                        on:change=move |ev| {
                            let on = event_target_checked(&ev);
                            form.update(|f| f.labels = on);
                        }
                    />
                    " "
                    {tr("author.make.labels")}
                </label>
                </Show>
            </p>
            <p
                role="status"
                data-testid="ce-make-status"
                class=move || if ok() { "ce-good" } else { "ce-bad" }
            >
                {status}
            </p>
            <p class="ce-actions">
                <button
                    type="button"
                    data-testid="ce-make-download"
                    disabled=move || !ok()
                    on:click=download
                >
                    {tr("author.make.download")}
                </button>
                " "
                <button type="button" data-testid="ce-make-copy" disabled=move || !ok() on:click=copy>
                    {tr("author.make.copy")}
                </button>
                " "
                <span role="status" data-testid="ce-make-said">
                    {move || said.get().map(|k| k.message(i18n.cat()))}
                </span>
            </p>
            <p>
                <label>
                    {tr("author.make.link")}
                    " "
                    <input type="text" readonly size="40" data-testid="ce-make-link" prop:value=link/>
                </label>
            </p>
        </details>
    }
}
