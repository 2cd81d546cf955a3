//! A numeric step (`r_1M@t`, `T_13@2.5`): the step's numbers at one time typed in a
//! grid (each a number or a numeric expression), checked by the numeric checker
//! ([`crate::workbench::NumericSteps`]); each number marked ✓ or ✗ with its diagnosis,
//! and what the whole answer is (a calculator in degrees, another time) above the grid.
//!
//! The hooks into the workbench: [`check`] (the Check button and Enter), [`status`]
//! (the list of steps and the progress), [`check_all`] (on opening and on switching
//! labels), [`withheld`] (the numbers beside a correct symbolic step) and
//! [`NumericStepView`] (the step shown).

use std::collections::BTreeMap;

use leptos::prelude::*;

use super::super::format::shortest;
use super::super::language::{tr, I18n};
use super::cell_grid::{cell_input, cell_key, focus_cell};
use super::Bench;
use crate::check::{NumericVerdict, Position};
use crate::i18n::{msg, UserMessage};
use crate::steps::Shape;
use crate::workbench::feedback::sentence;
use crate::workbench::numeric::entry_message;
use crate::workbench::{cell_count, StepStatus};

/// The texts typed for the numeric step `name` (untracked).
fn cells(bench: Bench, name: &str, count: usize) -> Vec<String> {
    let model = bench.model.get_value();
    bench.work.with_untracked(|w| {
        w.model(&model)
            .and_then(|m| m.step(name))
            .map(|s| s.texts(count))
            .unwrap_or_default()
    })
}

/// Checks the numeric step `name` if it is one (then true: the check is done).
pub(super) fn check(bench: Bench, name: &str) -> bool {
    let result = bench.exercise.with_value(|ex| {
        let asked = ex.numeric().get(name)?;
        let texts = cells(bench, name, cell_count(asked.shape()));
        ex.numeric().check(name, &texts)
    });
    match result {
        None => false,
        Some(Ok(check)) => {
            bench.notice.set(None);
            let correct = check.is_correct();
            bench.numeric.update(|c| {
                c.insert(name.to_string(), check);
            });
            bench.tell(name, correct);
            true
        }
        Some(Err(e)) => {
            bench.notice.set(Some(
                msg("variants.numeric.cannot")
                    .with("step", name)
                    .with("error", e),
            ));
            true
        }
    }
}

/// Checks again every numeric step whose cells are all filled.
pub(super) fn check_all(bench: Bench) {
    let model = bench.model.get_value();
    let checks = bench.exercise.with_value(|ex| {
        let typed: BTreeMap<String, Vec<String>> = bench.work.with_untracked(|w| {
            ex.numeric()
                .all()
                .iter()
                .filter_map(|a| {
                    let step = w.model(&model)?.step(&a.name)?;
                    Some((a.name.clone(), step.texts(cell_count(a.shape()))))
                })
                .collect()
        });
        ex.numeric().check_filled(&typed)
    });
    bench.numeric.set(checks);
}

/// The status of the numeric step `name` (tracked); `None` if it is not one.
pub(super) fn status(bench: Bench, name: &str) -> Option<StepStatus> {
    if !bench
        .exercise
        .with_value(|ex| ex.numeric().get(name).is_some())
    {
        return None;
    }
    let model = bench.model.get_value();
    Some(bench.work.with(|w| {
        bench.numeric.with(|c| {
            StepStatus::of_numeric(w.model(&model).and_then(|m| m.step(name)), c.get(name))
        })
    }))
}

/// The numeric steps that keep the numbers of `step` (`r_1M`) back, in an exercise
/// that forbids revealing, while they are not answered (tracked): as
/// [`crate::workbench::Disclosure::with_numbers`] says, for the numbers panel too.
pub(super) fn withheld(bench: Bench, step: &str) -> Option<Vec<String>> {
    bench.exercise.with_value(|ex| {
        let shown = bench
            .numeric
            .with(|c| crate::workbench::Disclosure::everything().with_numbers(ex, c));
        shown.numbers_withheld(step).map(<[String]>::to_vec)
    })
}

/// The numeric step `name`: its title, what the check found, its grid of numbers.
#[component]
pub(super) fn NumericStepView(
    /// The workbench's state.
    bench: Bench,
    /// The step's name as asked (`r_1M@t`).
    name: String,
) -> impl IntoView {
    let i18n = I18n::get();
    let Some((step, t, shape)) = bench.exercise.with_value(|ex| {
        ex.numeric()
            .get(&name)
            .map(|a| (a.step.step.name.clone(), a.step.time, a.shape()))
    }) else {
        return ().into_any();
    };
    let t_text = shortest(t);
    let title = {
        let (step, t_text) = (step.clone(), t_text.clone());
        move || {
            msg("variants.numeric.title")
                .with("step", step.clone())
                .with("t", t_text.clone())
                .render(i18n.cat())
        }
    };
    let key = StoredValue::new(name.clone());
    let check = move || key.with_value(|n| bench.numeric.with(|c| c.get(n).cloned()));
    let report = move || {
        check().map(|c| {
            let cat = i18n.cat();
            let total = c.entries.len() as u64;
            let correct = c
                .entries
                .iter()
                .filter(|e| e.verdict == NumericVerdict::Correct)
                .count();
            let text = if c.is_correct() {
                cat.count("workbench.report.all_correct", total, &[])
            } else {
                cat.count(
                    "workbench.report.some_correct",
                    total,
                    &[("correct", &correct.to_string())],
                )
            };
            let findings = c
                .diagnoses
                .iter()
                .map(|d| view! { <li>{sentence(&d.message().render(cat))}</li> })
                .collect_view();
            view! {
                <p class=if c.is_correct() { "wb-summary wb-correct" } else { "wb-summary" } data-testid="wb-summary">{text}</p>
                <ul class="wb-step-diagnoses" data-testid="wb-step-diagnoses">{findings}</ul>
            }
        })
    };
    let grid: NodeRef<leptos::html::Div> = NodeRef::new();
    let focus = move |index: usize, caret_at_end: bool| focus_cell(grid, index, caret_at_end);
    let count = cell_count(shape);
    let fields = (0..count)
        .map(|i| {
            let position = match shape {
                Shape::Matrix => Position::Matrix(i / 4, i % 4),
                Shape::Vector => Position::Vector(i),
            };
            let step_name = step.clone();
            let label = move || {
                let (r, c) = (position.row() + 1, position.column().map(|c| c + 1));
                let cat = i18n.cat();
                match c {
                    Some(c) => cat.fill(
                        "workbench.cell.matrix",
                        &[
                            ("step", &step_name),
                            ("row", &r.to_string()),
                            ("column", &c.to_string()),
                        ],
                    ),
                    None => cat.fill(
                        "workbench.cell.vector",
                        &[("step", &step_name), ("row", &r.to_string())],
                    ),
                }
            };
            let entry = move || {
                check().and_then(|c| c.entries.get(i).cloned().map(|e| (e, c.diagnoses.clone())))
            };
            let word = move || {
                entry().map(|(e, _)| match e.verdict {
                    NumericVerdict::Correct => "correct",
                    NumericVerdict::Wrong(_) => "wrong",
                    NumericVerdict::Unreadable { .. } => "unreadable",
                })
            };
            let class = move || match word() {
                Some(w) => format!("wb-cell wb-{w}"),
                None => "wb-cell".to_string(),
            };
            let icon = move || {
                word().map(|w| match w {
                    "correct" => "✓",
                    "wrong" => "✗",
                    _ => "!",
                })
            };
            let spoken = move || {
                word().map(|w| {
                    let cat = i18n.cat();
                    match w {
                        "correct" => cat.text("workbench.verdict.correct").to_string(),
                        "wrong" => format!("{}: ", cat.text("workbench.verdict.wrong")),
                        _ => format!("{}: ", cat.text("workbench.verdict.unreadable")),
                    }
                })
            };
            let message = move || {
                entry()
                    .and_then(|(e, whole)| entry_message(&e, &whole))
                    .map(|m| sentence(&m.render(i18n.cat())))
            };
            let invalid = move || word().map(|w| if w == "correct" { "false" } else { "true" });
            let on_keydown = move |ev: leptos::ev::KeyboardEvent| {
                cell_key(&ev, shape, i, focus, || bench.check());
            };
            let message_id = format!("wb-msg-{i}");
            view! {
                <div class=class data-testid=format!("wb-cell-{i}")>
                    <div class="wb-field">
                        {cell_input(bench, key, shape, i)
                            .attr("inputmode", "decimal")
                            .attr("aria-label", label)
                            .attr("aria-describedby", message_id.clone())
                            .attr("aria-invalid", invalid)
                            .on(leptos::ev::keydown, on_keydown)}
                        <span class="wb-mark" data-testid=format!("wb-mark-{i}")>
                            <span aria-hidden="true">{icon}</span>
                        </span>
                    </div>
                    <span class="wb-message" id=message_id data-testid=format!("wb-message-{i}")>
                        <span class="visually-hidden">{spoken}</span>
                        {message}
                    </span>
                </div>
            }
        })
        .collect_view();
    let columns = match shape {
        Shape::Matrix => "wb-grid wb-matrix wb-numbers",
        Shape::Vector => "wb-grid wb-vector wb-numbers",
    };
    let what = {
        let step = step.clone();
        move || {
            msg("variants.numeric.grid")
                .with("step", step.clone())
                .with("t", t_text.clone())
                .render(i18n.cat())
        }
    };
    view! {
        <div class="wb-step wb-numeric" data-testid="wb-step" data-numeric=name.clone()>
            <h3 data-testid="wb-step-title">{title}</h3>
            <p class="wb-help">{tr("variants.numeric.help")}</p>
            <div class="wb-report" aria-live="polite" data-testid="wb-report">{report}</div>
            <div class="wb-work">
                <div class=columns node_ref=grid role="group" aria-label=what data-testid="wb-grid">
                    {fields}
                </div>
            </div>
        </div>
    }
    .into_any()
}
