//! "Make an exercise from this chain": the steps to ask (ticked, in the paper's order), a
//! title, a statement and hints per step, each in any of the page's languages (a
//! language is chosen and its texts typed; the file has tables of languages); the
//! exercise file
//! ([`ExerciseDraft::to_toml`]) is read back through [`crate::exercise::load`] as it is
//! typed, and downloaded or given as an exercise link. What is typed is kept in
//! `localStorage`.

use leptos::prelude::*;

use super::super::download::download_text;
use super::super::language::{tr, I18n};
use super::share::link_to;
use super::Editor;
use crate::exercise::author::{hints_by_line, ExerciseDraft, Texts};
use crate::exercise::{encode, load, ExerciseError, Language};
use crate::i18n::{msg, Message, UserMessage};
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

impl UserMessage for Said {
    fn message(&self) -> Message {
        match self {
            Self::Downloaded => msg("author.make.downloaded"),
            Self::NotDownloaded => msg("author.make.not_downloaded"),
            Self::Copied => msg("author.make.copied"),
            Self::CopyRefused => msg("author.make.copy_refused"),
        }
    }
}

/// A text as typed, per language code (`en`); what a form stored before there were
/// languages (a plain text) is English.
#[derive(Clone, Debug, PartialEq, Default, serde::Serialize, serde::Deserialize)]
#[serde(from = "TypedAsStored")]
struct Typed(std::collections::BTreeMap<String, String>);

#[derive(serde::Deserialize)]
#[serde(untagged)]
enum TypedAsStored {
    Languages(std::collections::BTreeMap<String, String>),
    English(String),
}

impl From<TypedAsStored> for Typed {
    fn from(stored: TypedAsStored) -> Self {
        match stored {
            TypedAsStored::Languages(map) => Self(map),
            TypedAsStored::English(text) => Self([("en".to_string(), text)].into()),
        }
    }
}

impl Typed {
    fn get(&self, language: Language) -> String {
        self.0.get(language.code()).cloned().unwrap_or_default()
    }

    fn set(&mut self, language: Language, text: String) {
        self.0.insert(language.code().to_string(), text);
    }

    fn texts(&self) -> Texts {
        Texts(
            Language::ALL
                .into_iter()
                .map(|l| (l, self.get(l)))
                .collect(),
        )
    }

    /// One hint per line in each language ([`hints_by_line`]).
    fn hints(&self) -> Vec<Texts> {
        hints_by_line(&self.texts())
    }
}

/// The form as stored (what the teacher typed).
#[derive(Clone, Debug, PartialEq, Default, serde::Serialize, serde::Deserialize)]
#[serde(default)]
struct Form {
    title: Typed,
    statement: Typed,
    /// The steps asked; `None` until the teacher first ticks or unticks one (then every
    /// step of the chain is asked).
    steps: Option<Vec<String>>,
    /// Per step, its hints as typed per language, one a line.
    hints: Vec<(String, Typed)>,
    no_reveal: bool,
    labels: bool,
}

impl Form {
    /// The languages with some text typed.
    fn languages(&self) -> Vec<Language> {
        Language::ALL
            .into_iter()
            .filter(|&l| {
                !self.title.get(l).trim().is_empty()
                    || !self.statement.get(l).trim().is_empty()
                    || self.hints.iter().any(|(_, h)| !h.get(l).trim().is_empty())
            })
            .collect()
    }
}

fn load_form() -> Form {
    let loaded = local_store::load(KEY, Kept::Chain, |_, text| {
        match serde_json::from_str::<Form>(text) {
            Ok(f) => (f, None),
            Err(e) => (Form::default(), Some(e.to_string())),
        }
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
    // The language whose texts the fields show: the page's, to begin with.
    let writing = RwSignal::new(i18n.language());
    Effect::new(move |first_done: Option<()>| {
        form.with(|f| {
            if first_done.is_some() {
                if let Ok(text) = serde_json::to_string(f) {
                    let _ = local_store::save(KEY, Kept::Chain, f, text);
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
            let title = f.title.texts();
            let title = if title.is_blank() {
                ed.draft
                    .with(|d| {
                        if d.title.trim().is_empty() {
                            d.name.trim().to_string()
                        } else {
                            d.title.trim().to_string()
                        }
                    })
                    .into()
            } else {
                title
            };
            ExerciseDraft {
                title,
                statement: f.statement.texts(),
                hints: f
                    .hints
                    .iter()
                    .map(|(s, h)| (s.clone(), h.hints()))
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
                let mut text =
                    cat.fill("author.make.valid", &[("steps", &steps), ("hints", &hints)]);
                let languages: Vec<String> = form
                    .with(Form::languages)
                    .into_iter()
                    .map(|l| l.endonym().to_string())
                    .collect();
                if !languages.is_empty() {
                    text.push(' ');
                    text.push_str(&cat.fill(
                        "ux7.make.written_in",
                        &[("languages", &cat.list(&languages))],
                    ));
                }
                text
            }
            Some((_, Err(e))) => msg("author.make.invalid")
                .with_message("error", e.what())
                .render(cat),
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
        let language = writing.get();
        form.with(|f| {
            f.hints
                .iter()
                .find(|(s, _)| s == name)
                .map(|(_, h)| h.get(language))
                .unwrap_or_default()
        })
    };
    let set_hints = move |name: String, text: String| {
        let language = writing.get_untracked();
        form.update(|f| match f.hints.iter_mut().find(|(s, _)| *s == name) {
            Some((_, h)) => h.set(language, text),
            None => {
                let mut h = Typed::default();
                h.set(language, text);
                f.hints.push((name, h));
            }
        });
    };
    // One radio button per language of the page, marked when it has text.
    let languages = Language::ALL
        .into_iter()
        .map(|l| {
            let has_text = move || form.with(|f| f.languages().contains(&l));
            view! {
                <label class="ce-make-lang">
                    <input
                        type="radio"
                        name="ce-make-lang"
                        data-testid=format!("ce-make-lang-{}", l.code())
                        prop:checked=move || writing.get() == l
                        on:change=move |_| writing.set(l)
                    />
                    " "
                    <span lang=l.code()>{l.endonym()}</span>
                    {move || has_text().then_some(" ✓")}
                </label>
            }
        })
        .collect_view();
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
                                lang=move || writing.get().code()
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
            <fieldset class="ce-make-langs">
                <legend>{tr("ux7.make.language")}</legend>
                {languages}
            </fieldset>
            <p>
                <label>
                    {tr("author.make.title")}
                    " "
                    <input
                        type="text"
                        size="40"
                        data-testid="ce-make-title"
                        placeholder=move || ed.draft.with(|d| if d.title.trim().is_empty() { d.name.clone() } else { d.title.clone() })
                        lang=move || writing.get().code()
                        prop:value=move || form.with(|f| f.title.get(writing.get()))
                        on:input=move |ev| {
                            let v = event_target_value(&ev);
                            form.update(|f| f.title.set(writing.get_untracked(), v));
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
                    lang=move || writing.get().code()
                    prop:value=move || form.with(|f| f.statement.get(writing.get()))
                    on:input=move |ev| {
                        let v = event_target_value(&ev);
                        form.update(|f| f.statement.set(writing.get_untracked(), v));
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
                    {move || said.get().map(|k| k.message().render(i18n.cat()))}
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
