//! The student's workbench: the steps of the matrix method for the current model, done
//! by hand in a grid of cells and checked step by step. A thin layer over
//! [`crate::workbench`]: the state is a [`Work`](crate::workbench::Work) (stored in
//! `localStorage` on every change) and the last
//! [`StepCheck`](crate::check::StepCheck) of each step.
//!
//! One file per component: [`Workbench`] (here), `StepList`
//! (`step_list.rs`: the steps and the progress), `CellGrid` (`cell_grid.rs`: the cells,
//! keyboard and paste), `StepReport` (`step_report.rs`: the step's findings), `StepResult`
//! (`step_result.rs`: its symbolic result once correct), `HandIn` (`hand_in.rs`: the
//! work saved as an answer file); `bench.rs` holds the state they share and the actions
//! (check, reveal, move on); `storage.rs` reads and writes `localStorage`.

mod bench;
mod cell_grid;
mod hand_in;
mod numeric_step;
mod step_list;
mod step_report;
mod step_result;
mod storage;

use std::collections::BTreeMap;
use std::sync::Arc;

use leptos::prelude::*;

use super::language::{tr, I18n};
use super::source::OpenExercise;
use super::symbolic_view::rendering_choice;
use crate::check::Position;
use crate::i18n::{msg, Message, UserMessage};
use crate::kinematics::{Chain, Kinematics};
use crate::steps::Shape;
use crate::symbolic::Rendering;
use crate::workbench::feedback::sentence;
use crate::workbench::{
    cell_count, Disclosure, Exercise, HostMessage, Progress, Reveal, StepStatus,
};
use bench::{Bench, CheckerState};
use cell_grid::CellGrid;
use step_list::StepList;
use step_report::StepReport;
use step_result::StepResult;
pub use storage::STORAGE_KEY;

/// The position of cell `index` (row by row) in an answer of `shape` (a matrix when not
/// known).
fn position(shape: Option<Shape>, index: usize) -> Position {
    match shape {
        Some(Shape::Vector) => Position::Vector(index),
        _ => Position::Matrix(index / 4, index % 4),
    }
}

/// The icon of a revealed solution: an eye, drawn (no emoji font needed).
fn eye_icon() -> impl IntoView {
    view! {
        <svg class="wb-eye" viewBox="0 0 24 16" width="16" height="11" aria-hidden="true" focusable="false">
            <path d="M1.5 8C4.5 3.2 8 1 12 1s7.5 2.2 10.5 7c-3 4.8-6.5 7-10.5 7S4.5 12.8 1.5 8z"
                fill="none" stroke="currentColor" stroke-width="2"/>
            <circle cx="12" cy="8" r="3.3" fill="currentColor"/>
        </svg>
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
    // An exercise's work can be saved as an answer file to hand in.
    let hand_in = exercise.as_ref().map(|ex| {
        (
            ex.student.as_ref().map(|s| s.id.clone()),
            ex.file.title().to_string(),
        )
    });
    // The student's own chain or an exercise not shipped may not multiply out (below).
    let may_fail = match &exercise {
        Some(ex) => !ex.is_shipped(),
        None => work_key.is_some(),
    };
    let (model, title) = match &exercise {
        Some(ex) => (ex.key.clone(), ex.file.title().to_string()),
        None => (
            work_key.unwrap_or_else(|| chain.spec().name.clone()),
            chain.spec().title.clone(),
        ),
    };
    // The chain is multiplied out by the checker's part (`super::checking`): at the first
    // check or solution, or, for the student's own chain or an exercise not shipped (when
    // it does not multiply out, that is said in place of the workbench), after the first
    // screen. Every shipped model multiplies out (`model::builtin_chains`' tests).
    let built = match &exercise {
        Some(ex) => Exercise::from_file_deferred(&ex.file),
        None => Ok(Exercise::deferred(chain)),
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
    let first = exercise.asked().first().cloned().unwrap_or_default();
    let mut loaded = storage::load(&key);
    if exercise.labels_by_default() && loaded.value.model(&model).is_none() {
        loaded.value.model_mut(&model).labels = true;
    }
    let current = loaded
        .value
        .model(&model)
        .and_then(|m| m.current.clone())
        .filter(|c| exercise.step(c).is_some() || exercise.numeric().get(c).is_some())
        .unwrap_or_else(|| first.clone());
    let bench = Bench {
        work: RwSignal::new(loaded.value),
        checks: RwSignal::new_local(BTreeMap::new()),
        current: RwSignal::new(current),
        focused: RwSignal::new(0),
        notice: RwSignal::new(None),
        exercise: StoredValue::new_local(exercise),
        model: StoredValue::new(model.clone()),
        on_event,
        now,
        numeric: RwSignal::new_local(BTreeMap::new()),
        checker: RwSignal::new(CheckerState::Ready),
    };
    bench.check_all();
    // A chain that cannot be multiplied out has nothing to check against: said in place
    // of the workbench once the step finds it.
    let failed = RwSignal::new(None::<crate::symbolic::SymbolicError>);
    if may_fail {
        let multiply_out = move || {
            bench.with_checker(false, move |checker| {
                if let Some(Err(e)) = bench.exercise.try_with_value(checker.ready) {
                    failed.try_set(Some(e));
                }
            });
        };
        match super::app::Start::get() {
            Some(start) => start.later(super::app::Step::Exercise, multiply_out),
            None => multiply_out(),
        }
    }
    if let Some(out) = disclosure {
        // Set before the rest of the page is drawn, then after every check.
        let sync = move || {
            let d = bench.exercise.with_value(|ex| {
                let d = bench.checks.with(|c| Disclosure::of(ex, c));
                bench.numeric.with(|n| d.with_numbers(ex, n))
            });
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

    let form = RwSignal::new(Rendering::Simplified);
    let start_over = move |_| {
        let question = i18n
            .cat()
            .fill("workbench.start_over_question", &[("title", &title)]);
        let yes = window().confirm_with_message(&question).unwrap_or(false);
        if yes {
            let model = bench.model.get_value();
            bench.work.update(|w| w.start_over(&model));
            bench.checks.set(BTreeMap::new());
            bench.numeric.set(BTreeMap::new());
            bench.notice.set(None);
            bench.current.set(first.clone());
        }
    };
    let current_step = move || {
        let name = bench.current.get();
        bench.exercise.with_value(|ex| ex.step(&name))
    };
    // The grid, then what the check found under it (never squeezed beside the cells).
    let body = move || {
        let name = bench.current.get();
        if bench
            .exercise
            .with_value(|ex| ex.numeric().get(&name).is_some())
        {
            return Some(
                view! { <numeric_step::NumericStepView bench=bench name=name/> }.into_any(),
            );
        }
        current_step().map(|step| {
            let titled = step.clone();
            let title = move || {
                bench
                    .exercise
                    .with_value(|ex| ex.step_title(&titled, bench.labels()))
                    .render(i18n.cat())
            };
            view! {
                <div class="wb-step" data-testid="wb-step">
                    <h3 data-testid="wb-step-title">{title}</h3>
                    <CellGrid bench=bench step=step.clone()/>
                    <StepReport bench=bench step=step.clone()/>
                </div>
            }
            .into_any()
        })
    };
    let result = move || {
        let name = bench.current.get();
        view! { <StepResult bench=bench step=name/> }
    };

    let reveal_buttons = bench.exercise.with_value(Exercise::reveal_allowed).then(|| {
        view! {
                        <button type="button" data-testid="wb-reveal-cell" on:click=move |_| bench.reveal(false, form.get_untracked(), i18n.cat())>
                            {move || {
                                let i = bench.focused.get();
                                let name = bench.current.get();
                                let numeric = bench.exercise.with_value(|ex| ex.numeric().get(&name).map(|a| a.shape()));
                                let shape = numeric.or_else(|| current_step().map(|s| s.shape()));
                                i18n.cat().fill("workbench.reveal_cell", &[("position", &position(shape, i).message().render(i18n.cat()))])
                            }}
                        </button>
                        <button type="button" data-testid="wb-reveal-step" on:click=move |_| bench.reveal(true, form.get_untracked(), i18n.cat())>
                            {tr("workbench.reveal_step")}
                        </button>
                        <span class="wb-form">
                            " " {tr("workbench.solutions_written")} " "
                            {rendering_choice(form, "wb-form", [
                                (Rendering::Simplified, "wb-form-simplified", tr("workbench.form_simplified")),
                                (Rendering::Expanded, "wb-form-paper", tr("workbench.form_paper")),
                            ])}
                        </span>
        }
    });
    // "Next" once the step is correct (Enter in a cell does the same).
    // Drawn again only when where "Next" leads changes (not at every keystroke).
    let next = Memo::new(move |_| {
        if bench.current_correct() {
            bench.next_step()
        } else {
            None
        }
    });
    let next_button = move || {
        next.get().map(|next| {
            let label = msg("steps.next").with("step", &next);
            view! {
                <button type="button" class="primary wb-next" data-testid="wb-next" on:click=move |_| bench.go_next()>
                    {move || label.render(i18n.cat())}
                </button>
            }
        })
    };
    // Hints opened so far, per step (one more at each press), kept with the work.
    let hint_count = move || {
        let name = bench.current.get();
        bench.exercise.with_value(|ex| ex.hints(&name).len())
    };
    let shown_count = move || {
        let name = bench.current.get();
        let model = bench.model.get_value();
        bench.work.with(|w| {
            w.model(&model)
                .and_then(|m| m.hints.get(&name))
                .copied()
                .unwrap_or(0)
        })
    };
    let shown_count = Memo::new(move |_| shown_count());
    // Drawn once per step, so that the focus stays on it from one hint to the next.
    let hint_button = move || {
        let total = hint_count();
        (total > 0).then(|| {
            let all_shown = move || shown_count.get() >= total;
            view! {
                <button
                    type="button"
                    data-testid="wb-hint"
                    disabled=all_shown
                    on:click=move |_| {
                        let name = bench.current.get_untracked();
                        bench.update(|m| {
                            let n = m.hints.entry(name).or_insert(0);
                            *n = (*n + 1).min(total);
                        });
                    }
                >
                    {move || {
                        let shown = shown_count.get();
                        if shown == 0 {
                        i18n.cat().text("workbench.hint").to_string()
                    } else {
                        i18n.cat().fill("workbench.another_hint", &[("shown", &shown.to_string()), ("total", &total.to_string())])
                    }}}
                </button>
            }
        })
    };
    let hints = move || {
        let name = bench.current.get();
        let n = shown_count.get();
        let texts: Vec<String> = bench.exercise.with_value(|ex| {
            ex.hints_in(&name, i18n.language())
                .into_iter()
                .take(n)
                .collect()
        });
        (!texts.is_empty()).then(|| {
            view! {
                <ol class="wb-hints" data-testid="wb-hints" aria-label=tr("workbench.hints")>
                    {texts.into_iter().map(|t| view! { <li>{t}</li> }).collect_view()}
                </ol>
            }
        })
    };
    let complete = move || {
        completion(bench).map(|m| {
        view! {
            <div class="wb-complete" data-testid="wb-complete">
                <p class="wb-complete-heading">{move || i18n.cat().text("steps.complete.heading")}</p>
                {m.into_iter().map(|line| view! { <p>{move || sentence(&line.render(i18n.cat()))}</p> }).collect_view()}
            </div>
        }
    })
    };

    view! {
        <section class="workbench" aria-labelledby="wb-heading">
            <h2 id="wb-heading">{tr("workbench.heading")}</h2>
            {move || failed.get().map(|e| view! {
                <p class="error" role="alert">
                    {move || i18n.cat().fill("workbench.no_exercise", &[("error", &e.message().render(i18n.cat()))])}
                </p>
            })}
            // One line of how to type; the keys, pasting and saving on request (the grid
            // stays on the first screen of a laptop).
            <details class="wb-help" data-testid="wb-help" style:display=move || failed.get().is_some().then_some("none")>
                <summary>{tr("workbench.help_summary")}</summary>
                <p>{tr("workbench.help")}</p>
            </details>
            {move || storage_notice.get().map(|n| view! {
                <p class="wb-notice" role="status" data-testid="wb-storage-notice">{n.render(i18n.cat())}</p>
            })}
            <div class="wb-options" style:display=move || failed.get().is_some().then_some("none")>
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
            <div class="wb-layout" style:display=move || failed.get().is_some().then_some("none")>
                <StepList bench=bench hand_in/>
                <div class="wb-main">
                    {body}
                    <div class="wb-actions">
                        <button type="button" class="primary" data-testid="wb-check" on:click=move |_| bench.check()>
                            {tr("workbench.check")}
                        </button>
                        {next_button}
                        {hint_button}
                        {reveal_buttons}
                    </div>
                    <div role="status" class="wb-complete-live">{complete}</div>
                    {hints}
                    {move || bench.notice.get().map(|n| view! {
                        <p class="wb-notice" role="alert" data-testid="wb-notice">{sentence(&n.render(i18n.cat()))}</p>
                    })}
                    {move || match bench.checker.get() {
                        CheckerState::Ready => None,
                        CheckerState::Fetching => Some(view! {
                            <p class="lazy-loading" role="status" data-testid="wb-checker-loading">{tr("split.checker_loading")}</p>
                        }.into_any()),
                        CheckerState::Failed => Some(view! {
                            <div class="lazy-failed" role="alert" data-testid="wb-checker-failed">
                                <p class="error">{tr("split.failed")}</p>
                                <button type="button" on:click=move |_| bench.check()>{tr("split.retry")}</button>
                            </div>
                        }.into_any()),
                    }}
                    {result}
                </div>
            </div>
        </section>
    }
    .into_any()
}

/// What to say when every step is done: the score and what was revealed (`None` while
/// a step is not done). Tracked.
fn completion(bench: Bench) -> Option<Vec<Message>> {
    let statuses = bench.statuses_tracked();
    if statuses.is_empty() || !statuses.iter().all(|(_, s)| s.is_done()) {
        return None;
    }
    let progress = Progress::of(statuses.iter().map(|(_, s)| *s));
    let percent = (100 * progress.correct + progress.total / 2) / progress.total.max(1);
    let score = msg("steps.complete.score")
        .counted(progress.total)
        .with("correct", progress.correct)
        .with("percent", percent);
    let model = bench.model.get_value();
    let revealed: Vec<Message> = bench.exercise.with_value(|ex| {
        bench.work.with(|w| {
            statuses
                .iter()
                .filter(|(_, s)| s.is_revealed())
                .map(|(name, status)| {
                    let work = w.model(&model).and_then(|m| m.step(name));
                    match (status, work.map(|s| s.reveal())) {
                        (StepStatus::CorrectWithReveal, Some(Reveal::Cells(cells))) => {
                            let shape = ex.step(name).map(|s| s.shape());
                            let positions = cells
                                .iter()
                                .map(|&i| position(shape, i).message())
                                .collect();
                            msg("steps.complete.cells")
                                .counted(cells.len())
                                .with("step", name)
                                .with_message_list("positions", positions)
                        }
                        _ => msg("steps.complete.whole").with("step", name),
                    }
                })
                .collect()
        })
    });
    let what = if revealed.is_empty() {
        msg("steps.complete.none_revealed")
    } else {
        msg("steps.complete.revealed").with_message_list("steps", revealed)
    };
    Some(vec![score, what])
}
