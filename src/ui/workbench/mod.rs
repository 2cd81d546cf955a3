//! The student's workbench: the steps of the matrix method for the current model, done
//! by hand in a grid of cells and checked step by step. A thin layer over
//! [`crate::workbench`]: the state is a [`Work`] (stored in `localStorage` on every
//! change) and the last [`StepCheck`] of each step.
//!
//! One file per component: [`Workbench`] (here: the state and the actions), `StepList`
//! (`step_list.rs`: the steps and the progress), `CellGrid` (`cell_grid.rs`: the cells,
//! keyboard and paste), `StepReport` (`step_report.rs`: the step's findings), `StepResult`
//! (`step_result.rs`: its symbolic result once correct), `HandIn` (`hand_in.rs`: the
//! work saved as an answer file); `storage.rs` reads and writes `localStorage`.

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
use crate::check::{NumericCheck, Position, StepCheck};
use crate::i18n::{msg, Message, UserMessage};
use crate::kinematics::{Chain, Kinematics};
use crate::steps::Shape;
use crate::symbolic::Rendering;
use crate::workbench::feedback::sentence;
use crate::workbench::{
    cell_count, Disclosure, Exercise, HostMessage, Progress, Reveal, StepStatus, Work,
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
    /// The last check of each numeric step (`r_1M@t`) since its last change.
    numeric: RwSignal<BTreeMap<String, NumericCheck>, LocalStorage>,
    /// Whether the checker's part is there, coming, or could not be fetched.
    checker: RwSignal<CheckerState>,
}

/// The checker's part (`super::checking`) as the workbench shows it.
#[derive(Clone, Copy, PartialEq, Eq)]
enum CheckerState {
    /// There, or not asked for.
    Ready,
    /// Being fetched for a check.
    Fetching,
    /// Could not be fetched: said, with "Try again".
    Failed,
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

    /// The status of the step `name`, symbolic or numeric (tracked).
    fn status(self, name: &str) -> StepStatus {
        if let Some(s) = numeric_step::status(self, name) {
            return s;
        }
        let model = self.model.get_value();
        self.work.with(|w| {
            self.checks
                .with(|c| StepStatus::of(w.model(&model).and_then(|m| m.step(name)), c.get(name)))
        })
    }

    /// Forgets the check of `step` (its cells changed).
    fn stale(self, step: &str) {
        if self.numeric.with_untracked(|c| c.contains_key(step)) {
            self.numeric.update(|c| {
                c.remove(step);
            });
        }
        if self.checks.with_untracked(|c| c.contains_key(step)) {
            self.checks.update(|c| {
                c.remove(step);
            });
        }
    }

    /// Checks the current step (the student pressed Check or Enter: the host is told).
    fn check(self) {
        self.check_step(true);
    }

    /// Checks the current step; tells the host when `tell`. The checker is a part of the
    /// page's wasm (`super::checking`): the first check may wait for it, and the cells are
    /// read once it is there.
    fn check_step(self, tell: bool) {
        let name = self.current.get_untracked();
        self.with_checker(true, move |checker| {
            let numeric = self
                .exercise
                .with_value(|ex| ex.numeric().get(&name).is_some());
            if numeric {
                numeric_step::check(self, &name);
                if tell {
                    show_report();
                }
            } else {
                self.check_step_with(checker, &name, tell);
            }
        });
    }

    /// Runs `then` with the checker once it is there (`super::checking`) and the chain
    /// multiplied out by it (a numeric step's "calculator in degrees" needs that too),
    /// saying on the page while it is fetched (when `say`) or when it cannot be; not once
    /// the page is gone.
    fn with_checker(self, say: bool, then: impl FnOnce(super::checking::Checking) + 'static) {
        if say && super::checking::checker().is_none() {
            self.checker.set(CheckerState::Fetching);
        }
        super::checking::with_checker(move |checker| {
            let Ok(checker) = checker else {
                self.checker.try_set(CheckerState::Failed);
                return;
            };
            self.checker.try_set(CheckerState::Ready);
            // A chain that does not multiply out is said where it is asked (`failed`, or
            // the check's own error).
            let here = self.exercise.try_with_value(|ex| {
                let _ = (checker.ready)(ex);
            });
            if here.is_some() {
                then(checker);
            }
        });
    }

    fn check_step_with(self, checker: super::checking::Checking, name: &str, tell: bool) {
        let name = name.to_string();
        let model = self.model.get_value();
        let labels = untrack(|| self.labels());
        let result =
            self.exercise.with_value(|ex| {
                let step = ex.step(&name)?;
                let cells = self.work.with_untracked(|w| {
                    w.model(&model)
                        .and_then(|m| m.step(&name))
                        .map(|s| s.texts(cell_count(step.shape())))
                        .unwrap_or_default()
                });
                let at = self
                    .now
                    .and_then(|now| now.with_untracked(|k| k.as_ref().map(|k| k.t)));
                Some(self.work.with_untracked(|w| {
                    (checker.step)(ex, &step, &cells, labels, at, w.model(&model))
                }))
            });
        match result {
            Some(Ok(check)) => {
                self.notice.set(None);
                let correct = check.is_correct();
                self.checks.update(|c| {
                    c.insert(name.clone(), check);
                });
                if tell {
                    self.tell(&name, correct);
                    show_report();
                }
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
        untrack(|| self.statuses_tracked())
    }

    /// The status of every step, in the exercise's order (tracked).
    fn statuses_tracked(self) -> Vec<(String, StepStatus)> {
        let names: Vec<String> = self.exercise.with_value(|ex| ex.asked().to_vec());
        names
            .into_iter()
            .map(|n| {
                let s = self.status(&n);
                (n, s)
            })
            .collect()
    }

    /// Whether the current step's last check found every entry correct (tracked).
    fn current_correct(self) -> bool {
        let name = self.current.get();
        self.checks
            .with(|c| c.get(&name).is_some_and(StepCheck::is_correct))
    }

    /// The step to go on to from the current one: the next in order that is not done,
    /// else the first not done before it (`None`: every other step is done). Tracked.
    fn next_step(self) -> Option<String> {
        let name = self.current.get();
        let statuses = self.statuses_tracked();
        let here = statuses.iter().position(|(n, _)| *n == name)?;
        let (before, after) = statuses.split_at(here);
        after
            .iter()
            .skip(1)
            .chain(before)
            .find(|(_, s)| !s.is_done())
            .map(|(n, _)| n.clone())
    }

    /// Moves on to the next step not done, with the focus in its first cell.
    fn go_next(self) {
        if let Some(next) = untrack(|| self.next_step()) {
            self.current.set(next);
            // The new step's cells are drawn after this turn of the event loop.
            set_timeout(move || self.focus_cell(0), std::time::Duration::ZERO);
        }
    }

    /// Puts the focus in cell `index` of the step shown.
    fn focus_cell(self, index: usize) {
        use wasm_bindgen::JsCast;
        let selector = format!("section.workbench input[data-cell=\"{index}\"]");
        if let Ok(Some(el)) = document().query_selector(&selector) {
            if let Ok(input) = el.dyn_into::<web_sys::HtmlElement>() {
                let _ = input.focus();
            }
        }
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
            .filter(|(_, s)| s.is_revealed())
            .map(|(n, _)| n)
            .collect();
        if correct {
            if let Some(done) = HostMessage::completion(&exercise, progress, revealed_steps) {
                on_event.run(done);
            }
        }
    }

    /// Checks again every step whose cells are all filled (with nothing typed, nothing
    /// to check: the checker's part is not fetched for it).
    fn check_all(self) {
        let model = self.model.get_value();
        let typed = self.work.with_untracked(|w| {
            w.model(&model)
                .is_some_and(|m| m.steps.values().any(|s| !s.is_empty()))
        });
        if !typed && super::checking::checker().is_none() {
            self.checks.set(BTreeMap::new());
            self.numeric.set(BTreeMap::new());
            return;
        }
        // Not said while it comes: nothing was asked yet.
        self.with_checker(false, move |checker| {
            // Read now: what was typed while the checker came is checked too.
            let checks = self.exercise.with_value(|ex| {
                let labels = untrack(|| self.labels());
                self.work
                    .with_untracked(|w| (checker.filled)(ex, w.model(&model), labels))
            });
            numeric_step::check_all(self);
            self.checks.set(checks);
        });
    }

    /// Fills in the solution of the focused cell (or of every cell) of the current
    /// step, after asking, and records what was revealed. The other cells keep their
    /// text and, when the step was checked, their marks (the step is checked again).
    fn reveal(self, whole: bool, form: Rendering, cat: &'static crate::i18n::Catalogue) {
        let name = self.current.get_untracked();
        if !self.exercise.with_value(Exercise::reveal_allowed) {
            self.notice.set(Some(msg("workbench.no_reveal")));
            return;
        }
        let focused = self.focused.get_untracked();
        let model = self.model.get_value();
        let already = self.work.with_untracked(|w| {
            let s = w.model(&model).and_then(|m| m.step(&name));
            if whole {
                s.is_some_and(|s| s.reveal() == Reveal::Whole)
            } else {
                s.is_some_and(|s| s.is_revealed(focused))
            }
        });
        if !already {
            let question = if whole {
                msg("steps.reveal.step_question").with("step", &name)
            } else {
                let shape = self.exercise.with_value(|ex| {
                    ex.numeric()
                        .get(&name)
                        .map(|a| a.shape())
                        .or_else(|| ex.step(&name).map(|s| s.shape()))
                });
                msg("steps.reveal.cell_question")
                    .with_message("position", position(shape, focused).message())
            };
            let yes = window()
                .confirm_with_message(&question.render(cat))
                .unwrap_or(false);
            if !yes {
                return;
            }
        }
        self.with_checker(true, move |checker| {
            self.reveal_with(checker, &name, (whole, focused), form);
        });
    }

    /// [`reveal`](Self::reveal) of the cell or step asked, once the checker (which
    /// multiplies the chain out) is here.
    fn reveal_with(
        self,
        checker: super::checking::Checking,
        name: &str,
        (whole, focused): (bool, usize),
        form: Rendering,
    ) {
        let name = name.to_string();
        let labels = untrack(|| self.labels());
        let solution = self.exercise.with_value(|ex| {
            ex.step(&name)
                .and_then(|s| (checker.solution)(ex, &s, form, labels))
                .or_else(|| ex.numeric().solution(&name))
        });
        let Some(solution) = solution else {
            self.notice
                .set(Some(msg("workbench.no_solution").with("name", name)));
            return;
        };
        let was_checked = self.checks.with_untracked(|c| c.contains_key(&name));
        self.update(|m| {
            let s = m.step_mut(&name);
            if whole {
                s.reveal_whole();
            } else {
                s.reveal_cell(focused);
            }
            for (i, text) in solution.into_iter().enumerate() {
                if whole || i == focused {
                    s.set_cell(i, text);
                }
            }
        });
        if whole {
            self.check();
        } else if was_checked {
            self.check_step(false);
        }
    }
}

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

/// Brings what the check of the step says (its summary and its findings) into view once
/// drawn: the work column scrolls as little as it must (not at all when it is in view),
/// so that at 1280×800 the sentence under the grid is read without scrolling by hand.
fn show_report() {
    request_animation_frame(|| {
        let Some(report) = document()
            .query_selector("[data-testid=\"wb-report\"]")
            .ok()
            .flatten()
        else {
            return;
        };
        let options = web_sys::ScrollIntoViewOptions::new();
        options.set_block(web_sys::ScrollLogicalPosition::Nearest);
        options.set_inline(web_sys::ScrollLogicalPosition::Nearest);
        report.scroll_into_view_with_scroll_into_view_options(&options);
    });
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
