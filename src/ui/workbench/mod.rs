//! The student's workbench: the steps of the matrix method for the current model, done
//! by hand in a grid of cells and checked step by step. A thin layer over
//! [`crate::workbench`]: the state is a [`Work`] (stored in `localStorage` on every
//! change) and the last [`StepCheck`] of each step.
//!
//! One file per component: [`Workbench`] (here: the state and the actions), `StepList`
//! (`step_list.rs`: the steps and the progress), `CellGrid` (`cell_grid.rs`: the cells,
//! keyboard and paste), `StepReport` (`step_report.rs`: the step's findings), `StepResult`
//! (`step_result.rs`: its symbolic result once correct); `storage.rs` reads and writes
//! `localStorage`.

mod cell_grid;
mod step_list;
mod step_report;
mod step_result;
mod storage;

use std::collections::BTreeMap;
use std::sync::Arc;

use leptos::prelude::*;

use super::language::{tr, I18n};
use super::source::OpenExercise;
use crate::i18n::{msg, Message};
use crate::kinematics::{Chain, Kinematics};
use crate::symbolic::check::StepCheck;
use crate::workbench::feedback::sentence;
use crate::workbench::{
    cell_count, Disclosure, Exercise, HostMessage, Progress, SolutionForm, StepStatus, Work,
};
use cell_grid::CellGrid;
use step_list::StepList;
use step_report::StepReport;
use step_result::StepResult;
pub use storage::STORAGE_KEY;

/// The workbench's state, shared by its parts (all handles: `Copy`).
#[derive(Clone, Copy)]
struct Bench {
    /// Everything typed, for every model.
    work: RwSignal<Work>,
    /// The last check of each step since its last change, by step name.
    checks: RwSignal<BTreeMap<String, StepCheck>, LocalStorage>,
    /// The name of the step shown.
    current: RwSignal<String>,
    /// The cell last focused in the current step (for "reveal this cell").
    focused: RwSignal<usize>,
    /// A sentence about the last action that could not be done (a refused paste, say).
    notice: RwSignal<Option<Message>>,
    /// The model's steps and their references.
    exercise: StoredValue<Exercise, LocalStorage>,
    /// The key of the work: the model's name, or the exercise's key.
    model: StoredValue<String>,
    /// Told of each check and of the exercise's completion (the embed mode's host).
    on_event: Option<Callback<HostMessage>>,
    /// The chain at the page's current time and joint values, for the numbers beside a
    /// correct step.
    now: Option<Signal<Option<Kinematics>>>,
}

impl Bench {
    /// Whether the answers use the joints' labels (tracked).
    fn labels(self) -> bool {
        let model = self.model.get_value();
        self.work
            .with(|w| w.model(&model).is_some_and(|m| m.labels))
    }

    /// Updates this model's work.
    fn update(self, f: impl FnOnce(&mut crate::workbench::ModelWork)) {
        let model = self.model.get_value();
        self.work.update(|w| f(w.model_mut(&model)));
    }

    /// Forgets the check of `step` (its cells changed).
    fn stale(self, step: &str) {
        if self.checks.with_untracked(|c| c.contains_key(step)) {
            self.checks.update(|c| {
                c.remove(step);
            });
        }
    }

    /// Checks the current step.
    fn check(self) {
        let name = self.current.get_untracked();
        let model = self.model.get_value();
        let labels = untrack(|| self.labels());
        let result = self.exercise.with_value(|ex| {
            let step = ex.step(&name)?;
            let cells = self.work.with_untracked(|w| {
                w.model(&model)
                    .and_then(|m| m.step(&name))
                    .map(|s| s.texts(cell_count(step.shape())))
                    .unwrap_or_default()
            });
            Some(ex.check(&step, &cells, labels))
        });
        match result {
            Some(Ok(check)) => {
                self.notice.set(None);
                let correct = check.is_correct();
                self.checks.update(|c| {
                    c.insert(name.clone(), check);
                });
                self.tell(&name, correct);
            }
            Some(Err(e)) => self.notice.set(Some(
                msg("workbench.cannot_check").with_message("error", e.message()),
            )),
            None => self
                .notice
                .set(Some(msg("workbench.no_step").with("name", name))),
        }
    }

    /// The status of every step, in the exercise's order (untracked).
    fn statuses(self) -> Vec<(String, StepStatus)> {
        let model = self.model.get_value();
        self.exercise.with_value(|ex| {
            self.work.with_untracked(|w| {
                self.checks.with_untracked(|c| {
                    ex.steps()
                        .iter()
                        .map(|s| {
                            let work = w.model(&model).and_then(|m| m.step(&s.name));
                            (s.name.clone(), StepStatus::of(work, c.get(&s.name)))
                        })
                        .collect()
                })
            })
        })
    }

    /// Tells the host that `step` was checked, and that the exercise is complete when
    /// it is.
    fn tell(self, step: &str, correct: bool) {
        let Some(on_event) = self.on_event else {
            return;
        };
        let exercise = self.model.get_value();
        let statuses = self.statuses();
        let progress = Progress::of(statuses.iter().map(|(_, s)| *s));
        let revealed = self.work.with_untracked(|w| {
            w.model(&exercise)
                .and_then(|m| m.step(step))
                .is_some_and(|s| s.revealed)
        });
        on_event.run(HostMessage::StepChecked {
            exercise: exercise.clone(),
            step: step.to_string(),
            correct,
            revealed,
            progress: progress.into(),
        });
        let revealed_steps = statuses
            .into_iter()
            .filter(|(_, s)| *s == StepStatus::Revealed)
            .map(|(n, _)| n)
            .collect();
        if correct {
            if let Some(done) = HostMessage::completion(&exercise, progress, revealed_steps) {
                on_event.run(done);
            }
        }
    }

    /// Checks again every step whose cells are all filled.
    fn check_all(self) {
        let model = self.model.get_value();
        let labels = untrack(|| self.labels());
        let checks = self.exercise.with_value(|ex| {
            self.work
                .with_untracked(|w| ex.check_filled(w.model(&model), labels))
        });
        self.checks.set(checks);
    }

    /// Fills in the solution of the focused cell (or of every cell) of the current
    /// step, and marks the step revealed.
    fn reveal(self, whole: bool, form: SolutionForm) {
        let name = self.current.get_untracked();
        if !self.exercise.with_value(Exercise::reveal_allowed) {
            self.notice.set(Some(msg("workbench.no_reveal")));
            return;
        }
        let labels = untrack(|| self.labels());
        let solution = self
            .exercise
            .with_value(|ex| ex.step(&name).and_then(|s| ex.solution(&s, form, labels)));
        let Some(solution) = solution else {
            self.notice
                .set(Some(msg("workbench.no_solution").with("name", name)));
            return;
        };
        let focused = self.focused.get_untracked();
        self.update(|m| {
            let s = m.step_mut(&name);
            s.revealed = true;
            for (i, text) in solution.into_iter().enumerate() {
                if whole || i == focused {
                    s.set_cell(i, text);
                }
            }
        });
        if whole {
            self.check();
        } else {
            self.stale(&name);
        }
    }
}

/// The workbench for `chain`, or for an exercise's steps: one at a time, typed, checked,
/// revealed; the work kept in `localStorage` under `storage_key`.
#[component]
pub fn Workbench(
    /// The model to work on (an exercise's chain when `exercise` is given).
    chain: Chain,
    /// The exercise open: its steps, hints and reveal rule, and its own work.
    #[prop(default = None)]
    exercise: Option<Arc<OpenExercise>>,
    /// The key of the work when it is not the chain's name or the exercise's key (the
    /// student's own chain: `own:<name>`).
    #[prop(default = None)]
    work_key: Option<String>,
    /// Told of each check and of the exercise's completion.
    #[prop(default = None)]
    on_event: Option<Callback<HostMessage>>,
    /// The chain at the page's current time and joint values (numbers beside a correct
    /// step).
    #[prop(default = None)]
    now: Option<Signal<Option<Kinematics>>>,
    /// Kept up to date with what the page may show of the steps' solutions (an exercise
    /// that forbids revealing hides its steps until each is answered correctly).
    #[prop(default = None)]
    disclosure: Option<RwSignal<Disclosure>>,
    /// Kept up to date with the step shown and what is typed in it (the view draws the
    /// student's answer from it).
    #[prop(default = None)]
    typed: Option<RwSignal<Option<crate::workbench::TypedStep>>>,
    /// Where the work is stored (default [`STORAGE_KEY`]; tests use their own).
    #[prop(optional, into)]
    storage_key: Option<String>,
) -> impl IntoView {
    let i18n = I18n::get();
    let key = storage_key.unwrap_or_else(|| STORAGE_KEY.to_string());
    let (model, title) = match &exercise {
        Some(ex) => (ex.key.clone(), ex.file.title().to_string()),
        None => (
            work_key.unwrap_or_else(|| chain.spec().name.clone()),
            chain.spec().title.clone(),
        ),
    };
    let built = match &exercise {
        Some(ex) => Exercise::from_file(&ex.file),
        None => Exercise::new(chain),
    };
    let exercise =
        match built {
            Ok(ex) => ex,
            Err(e) => return view! {
                <section class="workbench">
                    <h2>{tr("workbench.heading")}</h2>
                    <p class="error" role="alert">
                        {move || i18n.cat().fill("workbench.no_exercise", &[("error", &e.message().render(i18n.cat()))])}
                    </p>
                </section>
            }
            .into_any(),
        };
    let first = exercise
        .steps()
        .first()
        .map(|s| s.name.clone())
        .unwrap_or_default();
    let mut loaded = storage::load(&key);
    if exercise.labels_by_default() && loaded.value.model(&model).is_none() {
        loaded.value.model_mut(&model).labels = true;
    }
    let start = loaded
        .value
        .model(&model)
        .and_then(|m| m.current.clone())
        .filter(|c| exercise.step(c).is_some())
        .unwrap_or_else(|| first.clone());
    let bench = Bench {
        work: RwSignal::new(loaded.value),
        checks: RwSignal::new_local(BTreeMap::new()),
        current: RwSignal::new(start),
        focused: RwSignal::new(0),
        notice: RwSignal::new(None),
        exercise: StoredValue::new_local(exercise),
        model: StoredValue::new(model.clone()),
        on_event,
        now,
    };
    bench.check_all();
    if let Some(out) = disclosure {
        // Set before the rest of the page is drawn, then after every check.
        let sync = move || {
            let d = bench
                .exercise
                .with_value(|ex| bench.checks.with(|c| Disclosure::of(ex, c)));
            if out.with_untracked(|o| *o != d) {
                out.set(d);
            }
        };
        untrack(sync);
        Effect::new(move |_| sync());
    }
    if let Some(out) = typed {
        Effect::new(move |_| {
            let name = bench.current.get();
            let labels = bench.labels();
            let model = bench.model.get_value();
            let now = bench.exercise.with_value(|ex| ex.step(&name)).map(|step| {
                let texts = bench.work.with(|w| {
                    w.model(&model)
                        .and_then(|m| m.step(&name))
                        .map(|s| s.texts(cell_count(step.shape())))
                        .unwrap_or_default()
                });
                crate::workbench::TypedStep {
                    step,
                    texts,
                    labels,
                }
            });
            if out.with_untracked(|o| *o != now) {
                out.set(now);
            }
        });
    }
    let storage_notice = RwSignal::new(loaded.notice);
    // Saved on every change (and once at the start, which writes nothing new).
    if loaded.can_save {
        Effect::new(move |_| {
            bench.work.with(|w| {
                if let Err(e) = storage::save(&key, w) {
                    storage_notice.set(Some(e));
                }
            });
        });
    }
    // The current step is part of the work.
    Effect::new(move |_| {
        let name = bench.current.get();
        bench.focused.set(0);
        let stored = bench.work.with_untracked(|w| {
            w.model(&bench.model.get_value())
                .and_then(|m| m.current.clone())
        });
        if stored.as_deref() != Some(name.as_str()) {
            bench.update(|m| m.current = Some(name));
        }
    });

    let form = RwSignal::new(SolutionForm::Simplified);
    let start_over = move |_| {
        let question = i18n
            .cat()
            .fill("workbench.start_over_question", &[("title", &title)]);
        let yes = window().confirm_with_message(&question).unwrap_or(false);
        if yes {
            let model = bench.model.get_value();
            bench.work.update(|w| w.start_over(&model));
            bench.checks.set(BTreeMap::new());
            bench.notice.set(None);
            bench.current.set(first.clone());
        }
    };
    let current_step = move || {
        let name = bench.current.get();
        bench.exercise.with_value(|ex| ex.step(&name))
    };
    let body = move || {
        current_step().map(|step| {
            view! {
                <div class="wb-step" data-testid="wb-step">
                    <h3 data-testid="wb-step-title">{step.title.render(i18n.cat())}</h3>
                    <StepReport bench=bench step=step.name.clone()/>
                    <div class="wb-work">
                        <CellGrid bench=bench step=step.clone()/>
                        <StepResult bench=bench step=step.name.clone()/>
                    </div>
                </div>
            }
        })
    };

    let reveal_buttons = bench.exercise.with_value(Exercise::reveal_allowed).then(|| {
        view! {
                        <button type="button" data-testid="wb-reveal-cell" on:click=move |_| bench.reveal(false, form.get_untracked())>
                            {move || {
                                let i = bench.focused.get();
                                let vector = current_step().is_some_and(|s| s.shape() == crate::steps::Shape::Vector);
                                let position = if vector {
                                    crate::symbolic::check::Position::Vector(i)
                                } else {
                                    crate::symbolic::check::Position::Matrix(i / 4, i % 4)
                                };
                                i18n.cat().fill("workbench.reveal_cell", &[("position", &position.message().render(i18n.cat()))])
                            }}
                        </button>
                        <button type="button" data-testid="wb-reveal-step" on:click=move |_| bench.reveal(true, form.get_untracked())>
                            {tr("workbench.reveal_step")}
                        </button>
                        <span class="wb-form">
                            " " {tr("workbench.solutions_written")} " "
                            <label>
                                <input type="radio" name="wb-form" data-testid="wb-form-simplified"
                                    prop:checked=move || form.get() == SolutionForm::Simplified
                                    on:change=move |_| form.set(SolutionForm::Simplified)/>
                                " " {tr("workbench.form_simplified")}
                            </label>
                            " "
                            <label>
                                <input type="radio" name="wb-form" data-testid="wb-form-paper"
                                    prop:checked=move || form.get() == SolutionForm::Paper
                                    on:change=move |_| form.set(SolutionForm::Paper)/>
                                " " {tr("workbench.form_paper")}
                            </label>
                        </span>
        }
    });
    // Hints shown so far, per step (one more at each press).
    let hints_shown = RwSignal::new(BTreeMap::<String, usize>::new());
    let hint_count = move || {
        let name = bench.current.get();
        bench.exercise.with_value(|ex| ex.hints(&name).len())
    };
    let shown_count = move || {
        let name = bench.current.get();
        hints_shown.with(|h| h.get(&name).copied().unwrap_or(0))
    };
    let hint_button = move || {
        let total = hint_count();
        (total > 0).then(|| {
            let shown = shown_count();
            view! {
                <button
                    type="button"
                    data-testid="wb-hint"
                    disabled={shown >= total}
                    on:click=move |_| {
                        let name = bench.current.get_untracked();
                        hints_shown.update(|h| {
                            let n = h.entry(name).or_insert(0);
                            *n = (*n + 1).min(total);
                        });
                    }
                >
                    {move || if shown == 0 {
                        i18n.cat().text("workbench.hint").to_string()
                    } else {
                        i18n.cat().fill("workbench.another_hint", &[("shown", &shown.to_string()), ("total", &total.to_string())])
                    }}
                </button>
            }
        })
    };
    let hints = move || {
        let name = bench.current.get();
        let n = shown_count();
        let texts: Vec<String> = bench
            .exercise
            .with_value(|ex| ex.hints(&name).iter().take(n).cloned().collect());
        (!texts.is_empty()).then(|| {
            view! {
                <ol class="wb-hints" data-testid="wb-hints" aria-label=tr("workbench.hints")>
                    {texts.into_iter().map(|t| view! { <li>{t}</li> }).collect_view()}
                </ol>
            }
        })
    };

    view! {
        <section class="workbench" aria-labelledby="wb-heading">
            <h2 id="wb-heading">{tr("workbench.heading")}</h2>
            <p class="wb-help">{tr("workbench.help")}</p>
            {move || storage_notice.get().map(|n| view! {
                <p class="wb-notice" role="status" data-testid="wb-storage-notice">{n.render(i18n.cat())}</p>
            })}
            <div class="wb-options">
                <label>
                    <input
                        type="checkbox"
                        data-testid="wb-labels"
                        prop:checked=move || bench.labels()
                        on:change=move |ev| {
                            let on = event_target_checked(&ev);
                            bench.update(|m| m.labels = on);
                            bench.check_all();
                        }
                    />
                    " " {tr("workbench.use_labels")}
                </label>
                <button type="button" data-testid="wb-start-over" on:click=start_over>
                    {tr("workbench.start_over")}
                </button>
            </div>
            <div class="wb-layout">
                <StepList bench=bench/>
                <div class="wb-main">
                    {body}
                    <div class="wb-actions">
                        <button type="button" class="primary" data-testid="wb-check" on:click=move |_| bench.check()>
                            {tr("workbench.check")}
                        </button>
                        {hint_button}
                        {reveal_buttons}
                    </div>
                    {hints}
                    {move || bench.notice.get().map(|n| view! {
                        <p class="wb-notice" role="alert" data-testid="wb-notice">{sentence(&n.render(i18n.cat()))}</p>
                    })}
                </div>
            </div>
        </section>
    }
    .into_any()
}
