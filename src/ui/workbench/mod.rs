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

use leptos::prelude::*;

use crate::kinematics::Chain;
use crate::symbolic::check::StepCheck;
use crate::workbench::{cell_count, Exercise, SolutionForm, Work};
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
    notice: RwSignal<Option<String>>,
    /// The model's steps and their references.
    exercise: StoredValue<Exercise, LocalStorage>,
    /// The model's name, the key of its work.
    model: StoredValue<String>,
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
                self.checks.update(|c| {
                    c.insert(name, check);
                });
            }
            Some(Err(e)) => self
                .notice
                .set(Some(format!("This step cannot be checked: {e}."))),
            None => self.notice.set(Some(format!("There is no step {name}."))),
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
        let labels = untrack(|| self.labels());
        let solution = self
            .exercise
            .with_value(|ex| ex.step(&name).and_then(|s| ex.solution(&s, form, labels)));
        let Some(solution) = solution else {
            self.notice
                .set(Some(format!("There is no solution to show for {name}.")));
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

/// The workbench for `chain`: its steps, one at a time, typed, checked, revealed; the
/// work kept in `localStorage` under `storage_key`.
#[component]
pub fn Workbench(
    /// The model to work on.
    chain: Chain,
    /// Where the work is stored (default [`STORAGE_KEY`]; tests use their own).
    #[prop(optional, into)]
    storage_key: Option<String>,
) -> impl IntoView {
    let key = storage_key.unwrap_or_else(|| STORAGE_KEY.to_string());
    let model = chain.spec().name.clone();
    let title = chain.spec().title.clone();
    let exercise =
        match Exercise::new(chain) {
            Ok(ex) => ex,
            Err(e) => return view! {
                <section class="workbench">
                    <h2>"Workbench"</h2>
                    <p class="error" role="alert">{format!("No exercise for this chain: {e}")}</p>
                </section>
            }
            .into_any(),
        };
    let first = exercise
        .steps()
        .first()
        .map(|s| s.name.clone())
        .unwrap_or_default();
    let loaded = storage::load(&key);
    let start = loaded
        .work
        .model(&model)
        .and_then(|m| m.current.clone())
        .filter(|c| exercise.step(c).is_some())
        .unwrap_or_else(|| first.clone());
    let bench = Bench {
        work: RwSignal::new(loaded.work),
        checks: RwSignal::new_local(BTreeMap::new()),
        current: RwSignal::new(start),
        focused: RwSignal::new(0),
        notice: RwSignal::new(None),
        exercise: StoredValue::new_local(exercise),
        model: StoredValue::new(model.clone()),
    };
    bench.check_all();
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
        let question = format!(
            "Start over on {title}? Everything you typed for it is cleared (other arms keep theirs)."
        );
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
                    <h3 data-testid="wb-step-title">{step.title.clone()}</h3>
                    <StepReport bench=bench step=step.name.clone()/>
                    <div class="wb-work">
                        <CellGrid bench=bench step=step.clone()/>
                        <StepResult bench=bench step=step.name.clone()/>
                    </div>
                </div>
            }
        })
    };

    view! {
        <section class="workbench" aria-labelledby="wb-heading">
            <h2 id="wb-heading">"Workbench"</h2>
            <p class="wb-help">
                "Work through the steps by hand: type each entry (as in MATLAB: cos(q1)*l2), "
                "Tab and Shift-Tab go from cell to cell, ↑ ↓ always move between rows, ← → move "
                "to the next cell when the caret is at the start or end of the text, Enter checks "
                "the step. Paste a whole matrix ([a b; c d] or MATLAB's display) into any cell "
                "to fill the grid. Your work is saved in this browser."
            </p>
            {move || storage_notice.get().map(|n| view! {
                <p class="wb-notice" role="status" data-testid="wb-storage-notice">{n}</p>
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
                    " use the joints' labels (q1, q2, as in the paper's MATLAB)"
                </label>
                <button type="button" data-testid="wb-start-over" on:click=start_over>
                    "Start over"
                </button>
            </div>
            <div class="wb-layout">
                <StepList bench=bench/>
                <div class="wb-main">
                    {body}
                    <div class="wb-actions">
                        <button type="button" class="primary" data-testid="wb-check" on:click=move |_| bench.check()>
                            "Check the step"
                        </button>
                        <button type="button" data-testid="wb-reveal-cell" on:click=move |_| bench.reveal(false, form.get_untracked())>
                            {move || {
                                let i = bench.focused.get();
                                let vector = current_step().is_some_and(|s| s.shape() == crate::steps::Shape::Vector);
                                if vector {
                                    format!("Reveal row {}", i + 1)
                                } else {
                                    format!("Reveal row {}, column {}", i / 4 + 1, i % 4 + 1)
                                }
                            }}
                        </button>
                        <button type="button" data-testid="wb-reveal-step" on:click=move |_| bench.reveal(true, form.get_untracked())>
                            "Reveal the whole step"
                        </button>
                        <span class="wb-form">
                            " solutions written "
                            <label>
                                <input type="radio" name="wb-form" data-testid="wb-form-simplified"
                                    prop:checked=move || form.get() == SolutionForm::Simplified
                                    on:change=move |_| form.set(SolutionForm::Simplified)/>
                                " simplified"
                            </label>
                            " "
                            <label>
                                <input type="radio" name="wb-form" data-testid="wb-form-paper"
                                    prop:checked=move || form.get() == SolutionForm::Paper
                                    on:change=move |_| form.set(SolutionForm::Paper)/>
                                " as the paper multiplies out"
                            </label>
                        </span>
                    </div>
                    {move || bench.notice.get().map(|n| view! {
                        <p class="wb-notice" role="alert" data-testid="wb-notice">{n}</p>
                    })}
                </div>
            </div>
        </section>
    }
    .into_any()
}
