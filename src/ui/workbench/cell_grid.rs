//! The cells of one step: a 4×4 grid (a column of 4 for r, v, a), each an expression
//! field labelled for screen readers, with its verdict (an icon and a colour) and its
//! one-sentence message after a check.
//!
//! The fields are created once per step: typing updates the stored text and never
//! re-renders a field (the value is bound with `prop:value`), so the caret never jumps.

use leptos::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{HtmlElement, HtmlInputElement};

use super::super::language::I18n;
use super::Bench;
use crate::steps::{Shape, Step};
use crate::symbolic::check::Position;
use crate::workbench::{arrow_move, cell_count, CellFeedback, Move, Paste, Verdict};

/// The cells of `step`.
#[component]
pub(super) fn CellGrid(
    /// The workbench's state.
    bench: Bench,
    /// The step.
    step: Step,
) -> impl IntoView {
    let i18n = I18n::get();
    let grid: NodeRef<leptos::html::Div> = NodeRef::new();
    let shape = step.shape();
    let count = cell_count(shape);
    let name = StoredValue::new(step.name.clone());
    let focus = move |index: usize, caret_at_end: bool| {
        let Some(grid) = grid.get_untracked() else {
            return;
        };
        let Ok(Some(el)) = grid.query_selector(&format!("[data-cell=\"{index}\"]")) else {
            return;
        };
        let Ok(input) = el.dyn_into::<HtmlInputElement>() else {
            return;
        };
        let _ = input.unchecked_ref::<HtmlElement>().focus();
        let at = if caret_at_end {
            input.value().encode_utf16().count() as u32
        } else {
            0
        };
        let _ = input.set_selection_range(at, at);
    };
    let cells = (0..count)
        .map(|i| {
            let position = match shape {
                Shape::Matrix => Position::Matrix(i / 4, i % 4),
                Shape::Vector => Position::Vector(i),
            };
            let step_name = step.name.clone();
            let label = move || {
                let cat = i18n.cat();
                match position {
                    Position::Matrix(r, c) => cat.fill(
                        "workbench.cell.matrix",
                        &[
                            ("step", &step_name),
                            ("row", &(r + 1).to_string()),
                            ("column", &(c + 1).to_string()),
                        ],
                    ),
                    Position::Vector(r) => cat.fill(
                        "workbench.cell.vector",
                        &[("step", &step_name), ("row", &(r + 1).to_string())],
                    ),
                }
            };
            let message_id = format!("wb-msg-{i}");
            let value = move || {
                let model = bench.model.get_value();
                name.with_value(|n| {
                    bench.work.with(|w| {
                        w.model(&model)
                            .and_then(|m| m.step(n))
                            .map(|s| s.cell(i).to_string())
                            .unwrap_or_default()
                    })
                })
            };
            let feedback = move || {
                name.with_value(|n| {
                    bench.checks.with(|c| {
                        c.get(n)
                            .and_then(|check| check.entries.get(i))
                            .map(CellFeedback::of)
                    })
                })
            };
            let verdict_class = move || {
                let base = "wb-cell";
                match feedback() {
                    Some(f) => format!("{base} wb-{}", f.verdict.word()),
                    None => base.to_string(),
                }
            };
            let on_input = move |ev: leptos::ev::Event| {
                let text = event_target_value(&ev);
                name.with_value(|n| {
                    bench.update(|m| m.step_mut(n).set_cell(i, text));
                    bench.stale(n);
                });
            };
            let on_keydown = move |ev: leptos::ev::KeyboardEvent| {
                let key = ev.key();
                if ev.is_composing() {
                    return;
                }
                if key == "Enter" {
                    ev.prevent_default();
                    bench.check();
                    return;
                }
                if ev.alt_key() || ev.ctrl_key() || ev.meta_key() || ev.shift_key() {
                    return;
                }
                let input: HtmlInputElement = event_target(&ev);
                let len = input.value().encode_utf16().count();
                let start = input.selection_start().ok().flatten().unwrap_or(0) as usize;
                let end = input.selection_end().ok().flatten().unwrap_or(0) as usize;
                if let Move::To(j) = arrow_move(&key, shape, i, (start, end), len) {
                    ev.prevent_default();
                    focus(j, key != "ArrowRight");
                }
            };
            let on_paste = move |ev: leptos::ev::ClipboardEvent| {
                let Some(text) = ev
                    .clipboard_data()
                    .and_then(|d| d.get_data("text/plain").ok())
                else {
                    return;
                };
                match Paste::of(&text, shape) {
                    Paste::Into => {}
                    Paste::Fill(cells) => {
                        ev.prevent_default();
                        name.with_value(|n| {
                            bench.update(|m| {
                                let s = m.step_mut(n);
                                for (j, t) in cells.into_iter().enumerate() {
                                    s.set_cell(j, t);
                                }
                            });
                            bench.stale(n);
                        });
                        bench.notice.set(None);
                    }
                    Paste::Reject(message) => {
                        ev.prevent_default();
                        bench.notice.set(Some(message));
                    }
                }
            };
            let icon = move || feedback().map(|f| f.verdict.icon());
            let spoken = move || {
                feedback().map(|f| {
                    let cat = i18n.cat();
                    let word = match f.verdict {
                        Verdict::Correct => cat.text("workbench.verdict.correct"),
                        Verdict::Wrong => cat.text("workbench.verdict.wrong"),
                        Verdict::Unreadable => cat.text("workbench.verdict.unreadable"),
                        Verdict::Undecided => cat.text("workbench.verdict.undecided"),
                    };
                    match f.message {
                        Some(_) => format!("{word}: "),
                        None => word.to_string(),
                    }
                })
            };
            let message = move || feedback().and_then(|f| f.sentence(i18n.cat()));
            let invalid = move || {
                feedback().map(|f| {
                    if f.verdict == Verdict::Correct {
                        "false"
                    } else {
                        "true"
                    }
                })
            };
            view! {
                <div class=verdict_class data-testid=format!("wb-cell-{i}")>
                    <div class="wb-field">
                        <input
                            type="text"
                            data-cell=i
                            aria-label=label
                            aria-describedby=message_id.clone()
                            aria-invalid=invalid
                            autocomplete="off"
                            autocapitalize="off"
                            spellcheck="false"
                            prop:value=value
                            title=value
                            on:input=on_input
                            on:keydown=on_keydown
                            on:paste=on_paste
                            on:focus=move |_| bench.focused.set(i)
                        />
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
        Shape::Matrix => "wb-grid wb-matrix",
        Shape::Vector => "wb-grid wb-vector",
    };
    let what = move || match shape {
        Shape::Matrix => i18n
            .cat()
            .fill("workbench.grid.matrix", &[("step", &step.name)]),
        Shape::Vector => i18n
            .cat()
            .fill("workbench.grid.vector", &[("step", &step.name)]),
    };
    view! {
        <div class=columns node_ref=grid role="group" aria-label=what data-testid="wb-grid">
            {cells}
        </div>
    }
}
