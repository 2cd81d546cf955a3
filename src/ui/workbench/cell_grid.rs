//! The cells of one step: a 4×4 grid (a column of 4 for r, v, a), each an expression
//! field labelled for screen readers, with its verdict (an icon inside the field and a
//! colour) after a check, and an eye when its solution was revealed. What the check says
//! about each cell is under the grid (`step_report.rs`), tied to the field by
//! `aria-describedby`.
//!
//! The fields are created once per step: typing updates the stored text and never
//! re-renders a field (the value is bound with `prop:value`), so the caret never jumps.
//! The focused field shows its whole text: it is told its length (`--wb-chars`), and
//! the style sheet widens it over its neighbours, its mark and eye on its right edge
//! still (on a box over it of the same font and width, `wb-edge`).

use leptos::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{HtmlElement, HtmlInputElement};

use super::super::language::I18n;
use super::{eye_icon, Bench};
use crate::check::{Position, StepCheck};
use crate::i18n::UserMessage;
use crate::steps::{Shape, Step};
use crate::workbench::{arrow_move, cell_count, CellFeedback, Mark, Move, Paste};

/// Tells the field how long its text is, for the style sheet to widen it, and the box of
/// its mark with it, when focused.
fn tell_length(input: &HtmlInputElement) {
    let chars = input.value().chars().count() + 1;
    if let Some(field) = input.parent_element() {
        let _ = field
            .unchecked_ref::<HtmlElement>()
            .style()
            .set_property("--wb-chars", &chars.to_string());
    }
}

/// Stores `text` as cell `i` of step `name`, whose check is stale now.
pub(super) fn store_cell(bench: Bench, name: StoredValue<String>, i: usize, text: String) {
    name.with_value(|n| {
        bench.update(|m| m.step_mut(n).set_cell(i, text));
        bench.stale(n);
    });
}

/// The text field of cell `i` of step `name` (`data-cell`): what is typed in it, also its
/// title (a long entry is cut off in the field), stored as it is typed or pasted; the
/// cell [`Bench::focused`] while it has the focus. Its label, description, validity and
/// keys are the caller's (`.attr`, `.on`).
pub(super) fn cell_input(
    bench: Bench,
    name: StoredValue<String>,
    shape: Shape,
    i: usize,
) -> leptos::html::HtmlElement<leptos::html::Input, impl leptos::attr::Attribute, ()> {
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
    view! {
        <input
            type="text"
            data-cell=i
            autocomplete="off"
            autocapitalize="off"
            spellcheck="false"
            prop:value=value
            title=value
            on:input=move |ev| store_cell(bench, name, i, event_target_value(&ev))
            on:paste=move |ev| paste(&ev, bench, name, shape)
            on:focus=move |_| bench.focused.set(i)
        />
    }
    .into_inner()
}

/// Focuses cell `index` of `grid`, the caret at the end of its text or at the start.
pub(super) fn focus_cell(grid: NodeRef<leptos::html::Div>, index: usize, caret_at_end: bool) {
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
}

/// A key pressed in cell `i`: Enter does `enter` (not while a text is being composed),
/// an arrow key may move the focus ([`move_by_arrow`]).
pub(super) fn cell_key(
    ev: &leptos::ev::KeyboardEvent,
    shape: Shape,
    i: usize,
    focus: impl Fn(usize, bool),
    enter: impl FnOnce(),
) {
    if ev.is_composing() {
        return;
    }
    if ev.key() == "Enter" {
        ev.prevent_default();
        enter();
        return;
    }
    move_by_arrow(ev, shape, i, focus);
}

/// Moves the focus from cell `i` as an arrow key without modifiers asks (out of the
/// field only when the caret is at its edge), calling `focus(cell, caret_at_end)`.
fn move_by_arrow(
    ev: &leptos::ev::KeyboardEvent,
    shape: Shape,
    i: usize,
    focus: impl Fn(usize, bool),
) {
    if ev.alt_key() || ev.ctrl_key() || ev.meta_key() || ev.shift_key() {
        return;
    }
    let key = ev.key();
    let input: HtmlInputElement = event_target(ev);
    let len = input.value().encode_utf16().count();
    let start = input.selection_start().ok().flatten().unwrap_or(0) as usize;
    let end = input.selection_end().ok().flatten().unwrap_or(0) as usize;
    if let Move::To(j) = arrow_move(&key, shape, i, (start, end), len) {
        ev.prevent_default();
        focus(j, key != "ArrowRight");
    }
}

/// A paste into a cell of step `name`: a whole matrix or vector fills every cell, one
/// entry goes into the field as usual, what cannot be read is refused with a notice.
pub(super) fn paste(
    ev: &leptos::ev::ClipboardEvent,
    bench: Bench,
    name: StoredValue<String>,
    shape: Shape,
) {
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
}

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
    let focus = move |index: usize, caret_at_end: bool| focus_cell(grid, index, caret_at_end);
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
            let describedby = format!("wb-v-{i} wb-msg-{i}");
            let column = match position {
                Position::Matrix(_, c) => c,
                Position::Vector(_) => 0,
            };
            let feedback = Memo::new(move |_| {
                name.with_value(|n| {
                    bench.checks.with(|c| {
                        c.get(n).and_then(|check: &StepCheck| {
                            CellFeedback::of_step(check).into_iter().nth(i)
                        })
                    })
                })
            });
            let feedback = move || feedback.get();
            let revealed = Memo::new(move |_| {
                let model = bench.model.get_value();
                name.with_value(|n| {
                    bench.work.with(|w| {
                        w.model(&model)
                            .and_then(|m| m.step(n))
                            .is_some_and(|s| s.is_revealed(i))
                    })
                })
            });
            let revealed = move || revealed.get();
            let verdict_class = move || {
                let mut class = format!("wb-cell wb-col-{column}");
                if let Some(f) = feedback() {
                    class.push_str(" wb-");
                    class.push_str(f.mark.word());
                }
                if revealed() {
                    class.push_str(" wb-revealed");
                }
                class
            };
            let tell = |ev: &web_sys::Event| tell_length(&event_target(ev));
            let on_keydown = move |ev: leptos::ev::KeyboardEvent| {
                cell_key(&ev, shape, i, focus, || {
                    // On a step already checked correct, Enter moves on.
                    if untrack(|| bench.current_correct() && bench.next_step().is_some()) {
                        bench.go_next();
                    } else {
                        bench.check();
                    }
                });
            };
            let icon = move || feedback().map(|f| f.mark.icon());
            let spoken = move || {
                let cat = i18n.cat();
                let mut words = Vec::new();
                if let Some(f) = feedback() {
                    words.push(f.mark.spoken().render(cat));
                }
                if revealed() {
                    words.push(cat.text("workbench.status.revealed").to_string());
                }
                words.join(", ")
            };
            let short_position = move || position.message().render(i18n.cat());
            let invalid = move || {
                feedback().map(|f| {
                    if f.mark == Mark::Correct {
                        "false"
                    } else {
                        "true"
                    }
                })
            };
            view! {
                <div class=verdict_class data-testid=format!("wb-cell-{i}")>
                    <span class="wb-pos" aria-hidden="true">{short_position}</span>
                    <div class="wb-field">
                        {cell_input(bench, name, shape, i)
                            .attr("aria-label", label)
                            .attr("aria-describedby", describedby)
                            .attr("aria-invalid", invalid)
                            .on(leptos::ev::input, move |ev| tell(&ev))
                            .on(leptos::ev::focus, move |ev| tell(&ev))
                            .on(leptos::ev::keydown, on_keydown)}
                        <span class="wb-edge" aria-hidden="true">
                            <span class="wb-mark" data-testid=format!("wb-mark-{i}")>{icon}</span>
                            {move || revealed().then(|| view! { <span class="wb-cell-eye" data-testid=format!("wb-eye-{i}")>{eye_icon()}</span> })}
                        </span>
                    </div>
                    <span class="visually-hidden" id=format!("wb-v-{i}") data-testid=format!("wb-verdict-{i}")>{spoken}</span>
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
