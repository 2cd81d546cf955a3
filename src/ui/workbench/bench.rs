//! The workbench's state and what the student does with it: check a step, reveal a
//! cell or a step, move on. The components (`super`) read and call it.

use std::collections::BTreeMap;

use leptos::prelude::*;

use super::{numeric_step, position};
use crate::check::{NumericCheck, StepCheck};
use crate::i18n::{msg, Message, UserMessage};
use crate::kinematics::Kinematics;
use crate::symbolic::Rendering;
use crate::workbench::{cell_count, Exercise, HostMessage, Progress, Reveal, StepStatus, Work};

/// The workbench's state, shared by its parts (all handles: `Copy`).
#[derive(Clone, Copy)]
pub(super) struct Bench {
    /// Everything typed, for every model.
    pub(super) work: RwSignal<Work>,
    /// The last check of each step since its last change, by step name.
    pub(super) checks: RwSignal<BTreeMap<String, StepCheck>, LocalStorage>,
    /// The name of the step shown.
    pub(super) current: RwSignal<String>,
    /// The cell last focused in the current step (for "reveal this cell").
    pub(super) focused: RwSignal<usize>,
    /// A sentence about the last action that could not be done (a refused paste, say).
    pub(super) notice: RwSignal<Option<Message>>,
    /// The model's steps and their references.
    pub(super) exercise: StoredValue<Exercise, LocalStorage>,
    /// The key of the work: the model's name, or the exercise's key.
    pub(super) model: StoredValue<String>,
    /// Told of each check and of the exercise's completion (the embed mode's host).
    pub(super) on_event: Option<Callback<HostMessage>>,
    /// The chain at the page's current time and joint values, for the numbers beside a
    /// correct step.
    pub(super) now: Option<Signal<Option<Kinematics>>>,
    /// The last check of each numeric step (`r_1M@t`) since its last change.
    pub(super) numeric: RwSignal<BTreeMap<String, NumericCheck>, LocalStorage>,
    /// Whether the checker's part is there, coming, or could not be fetched.
    pub(super) checker: RwSignal<CheckerState>,
}

/// The checker's part (`super::super::checking`) as the workbench shows it.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(super) enum CheckerState {
    /// There, or not asked for.
    Ready,
    /// Being fetched for a check.
    Fetching,
    /// Could not be fetched: said, with "Try again".
    Failed,
}

impl Bench {
    /// Whether the answers use the joints' labels (tracked).
    pub(super) fn labels(self) -> bool {
        let model = self.model.get_value();
        self.work
            .with(|w| w.model(&model).is_some_and(|m| m.labels))
    }

    /// Updates this model's work.
    pub(super) fn update(self, f: impl FnOnce(&mut crate::workbench::ModelWork)) {
        let model = self.model.get_value();
        self.work.update(|w| f(w.model_mut(&model)));
    }

    /// The status of the step `name`, symbolic or numeric (tracked).
    pub(super) fn status(self, name: &str) -> StepStatus {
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
    pub(super) fn stale(self, step: &str) {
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
    pub(super) fn check(self) {
        self.check_step(true);
    }

    /// Checks the current step; tells the host when `tell`. The checker is a part of the
    /// page's wasm (`super::super::checking`): the first check may wait for it, and the cells are
    /// read once it is there.
    pub(super) fn check_step(self, tell: bool) {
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

    /// Runs `then` with the checker once it is there (`super::super::checking`) and the chain
    /// multiplied out by it (a numeric step's "calculator in degrees" needs that too),
    /// saying on the page while it is fetched (when `say`) or when it cannot be; not once
    /// the page is gone.
    pub(super) fn with_checker(
        self,
        say: bool,
        then: impl FnOnce(super::super::checking::Checking) + 'static,
    ) {
        if say && super::super::checking::checker().is_none() {
            self.checker.set(CheckerState::Fetching);
        }
        super::super::checking::with_checker(move |checker| {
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

    fn check_step_with(self, checker: super::super::checking::Checking, name: &str, tell: bool) {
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
    pub(super) fn statuses(self) -> Vec<(String, StepStatus)> {
        untrack(|| self.statuses_tracked())
    }

    /// The status of every step, in the exercise's order (tracked).
    pub(super) fn statuses_tracked(self) -> Vec<(String, StepStatus)> {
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
    pub(super) fn current_correct(self) -> bool {
        let name = self.current.get();
        self.checks
            .with(|c| c.get(&name).is_some_and(StepCheck::is_correct))
    }

    /// The step to go on to from the current one: the next in order that is not done,
    /// else the first not done before it (`None`: every other step is done). Tracked.
    pub(super) fn next_step(self) -> Option<String> {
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
    pub(super) fn go_next(self) {
        if let Some(next) = untrack(|| self.next_step()) {
            self.current.set(next);
            // The new step's cells are drawn after this turn of the event loop.
            set_timeout(move || self.focus_cell(0), std::time::Duration::ZERO);
        }
    }

    /// Puts the focus in cell `index` of the step shown.
    pub(super) fn focus_cell(self, index: usize) {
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
    pub(super) fn tell(self, step: &str, correct: bool) {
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
    pub(super) fn check_all(self) {
        let model = self.model.get_value();
        let typed = self.work.with_untracked(|w| {
            w.model(&model)
                .is_some_and(|m| m.steps.values().any(|s| !s.is_empty()))
        });
        if !typed && super::super::checking::checker().is_none() {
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
    pub(super) fn reveal(self, whole: bool, form: Rendering, cat: &'static crate::i18n::Catalogue) {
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
        checker: super::super::checking::Checking,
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
