//! What the check found, under the grid: the step's summary and its own findings first
//! (announced), then one line per entry that is not correct or was revealed: where it
//! is (a button that goes to the cell), its most specific diagnosis, and the others
//! behind "more"; the entries the step's finding explains together, first, and the empty
//! entries together, last.

use leptos::prelude::*;

use super::super::language::I18n;
use super::{eye_icon, position, Bench};
use crate::check::StepDiagnosis;
use crate::i18n::UserMessage;
use crate::steps::{Shape, Step};
use crate::workbench::feedback::{sentence, step_findings};
use crate::workbench::{cell_count, CellFeedback, Reveal, StepWork};

/// The findings about step `step`, as a whole and entry by entry.
#[component]
pub(super) fn StepReport(
    /// The workbench's state.
    bench: Bench,
    /// The step.
    step: Step,
) -> impl IntoView {
    let i18n = I18n::get();
    let name = StoredValue::new(step.name.clone());
    let shape: Shape = step.shape();
    let summary = move || {
        name.with_value(|name| {
            bench.checks.with(|c| {
                c.get(name).map(|check| {
                    let counts = check.counts();
                    let cat = i18n.cat();
                    let total = counts.total() as u64;
                    let consistent = check.diagnoses.iter().find_map(StepDiagnosis::consistent);
                    let text = if check.is_correct() {
                        cat.count("workbench.report.all_correct", total, &[])
                    } else if let Some(consistent) = &consistent {
                        sentence(&consistent.render(cat))
                    } else {
                        let correct = counts.correct.to_string();
                        cat.count(
                            "workbench.report.some_correct",
                            total,
                            &[("correct", &correct)],
                        )
                    };
                    let findings: Vec<String> = step_findings(check)
                        .into_iter()
                        .map(|d| sentence(&d.message().render(cat)))
                        .collect();
                    let class = if check.is_correct() {
                        "wb-summary wb-correct"
                    } else if consistent.is_some() {
                        "wb-summary wb-consistent"
                    } else {
                        "wb-summary"
                    };
                    (class, text, findings)
                })
            })
        })
    };
    // One line per entry to say something about, row by row.
    let lines = move || {
        let model = bench.model.get_value();
        let feedback: Vec<Option<CellFeedback>> = name.with_value(|n| {
            bench.checks.with(|c| match c.get(n) {
                Some(check) => CellFeedback::of_step(check).into_iter().map(Some).collect(),
                None => vec![None; cell_count(shape)],
            })
        });
        // Cells revealed one by one are noted each; a step revealed whole once, below.
        let (revealed, whole): (Vec<bool>, bool) = name.with_value(|n| {
            bench.work.with(|w| {
                let s = w.model(&model).and_then(|m| m.step(n));
                match s.map(StepWork::reveal) {
                    Some(Reveal::Whole) => (vec![false; cell_count(shape)], true),
                    _ => (
                        (0..cell_count(shape))
                            .map(|i| s.is_some_and(|s| s.is_revealed(i)))
                            .collect(),
                        false,
                    ),
                }
            })
        });
        let whole = whole.then(|| {
            view! {
                <li class="wb-line" data-testid="wb-revealed-step">
                    <span class="wb-revealed-note">
                        {eye_icon()} " " {sentence(i18n.cat().text("steps.feedback.revealed_step"))}
                    </span>
                </li>
            }
        });
        // The entries not revealed whose feedback is `which`.
        let entries = |which: fn(&CellFeedback) -> bool| -> Vec<usize> {
            feedback
                .iter()
                .zip(&revealed)
                .enumerate()
                .filter(|(_, (f, revealed))| !**revealed && f.as_ref().is_some_and(which))
                .map(|(i, _)| i)
                .collect()
        };
        // Empty entries, when there are several, are one line: a grid of fourteen "write 0"
        // lines hides the one message that matters.
        let empty = entries(|f| f.empty);
        let grouped = empty.len() > 1;
        let empty_line = grouped.then(|| {
            let first = empty[0];
            let cat = i18n.cat();
            let at = position(Some(shape), first).message().render(cat);
            let others = (empty.len() - 1) as u64;
            let text = cat.count("workbench.report.empty_entries", others, &[]);
            view! {
                <li class="wb-line wb-unreadable wb-empty-line" data-testid="wb-empty">
                    <button type="button" class="wb-at" on:click=move |_| bench.focus_cell(first)>{at}</button>
                    " "
                    <span class="wb-text">{text}</span>
                </li>
            }
        });
        // Entries that the step's finding explains, when there are several, are one line
        // too: the finding is said once, above, and each entry's own diagnoses on request.
        let explained = entries(|f| f.explained);
        let explained_grouped = explained.len() > 1;
        let explained_line = explained_grouped.then(|| {
            let cat = i18n.cat();
            let own: Vec<String> = explained
                .iter()
                .flat_map(|&i| {
                    let at = position(Some(shape), i).message().render(cat);
                    feedback[i]
                        .iter()
                        .flat_map(|f| f.more.iter())
                        .map(move |m| format!("{at}: {}", sentence(&m.render(cat))))
                        .collect::<Vec<_>>()
                })
                .collect();
            let more = (!own.is_empty()).then(|| {
                view! {
                    <details class="wb-more" data-testid="wb-more-explained">
                        <summary>{cat.text("steps.feedback.more")}</summary>
                        <ul>{own.into_iter().map(|m| view! { <li>{m}</li> }).collect_view()}</ul>
                    </details>
                }
            });
            let said = sentence(cat.text("steps.feedback.explained_by_step"));
            let places = explained
                .iter()
                .enumerate()
                .map(|(k, &i)| {
                    let at = position(Some(shape), i).message().render(cat);
                    view! {
                        {(k > 0).then_some(", ")}
                        <button type="button" class="wb-at" data-testid=format!("wb-explained-at-{i}")
                            on:click=move |_| bench.focus_cell(i)>{at}</button>
                    }
                })
                .collect_view();
            // What each cell's description (aria-describedby) reads: hidden, as a referenced
            // description may be, so the line itself says the finding once.
            let descriptions = explained
                .iter()
                .map(|&i| view! { <span id=format!("wb-msg-{i}")>{said.clone()}</span> })
                .collect_view();
            view! {
                <li class="wb-line wb-wrong wb-explained-line" data-testid="wb-explained">
                    <span class="wb-text">{cat.text("steps.feedback.explained_entries").to_string()}</span>
                    " " {places} " " {more}
                </li>
                <li hidden>{descriptions}</li>
            }
        });
        let lines = feedback
            .into_iter()
            .zip(revealed)
            .enumerate()
            .filter(|(_, (f, revealed))| {
                *revealed
                    || f.as_ref().is_some_and(|f| {
                        f.message.is_some()
                            && !(grouped && f.empty)
                            && !(explained_grouped && f.explained)
                    })
            })
            .map(|(i, (f, revealed))| {
                let cat = i18n.cat();
                let at = position(Some(shape), i).message().render(cat);
                let verdict = f.as_ref().map(|f| f.mark);
                let class = match verdict {
                    Some(v) => format!("wb-line wb-{}", v.word()),
                    None => "wb-line".to_string(),
                };
                let text = f.as_ref().and_then(|f| f.sentence(cat));
                let more: Vec<String> = f
                    .as_ref()
                    .map(|f| f.more.iter().map(|m| sentence(&m.render(cat))).collect())
                    .unwrap_or_default();
                let more = (!more.is_empty()).then(|| {
                    view! {
                        <details class="wb-more" data-testid=format!("wb-more-{i}")>
                            <summary>{cat.text("steps.feedback.more")}</summary>
                            <ul>{more.into_iter().map(|m| view! { <li>{m}</li> }).collect_view()}</ul>
                        </details>
                    }
                });
                let revealed_note = revealed.then(|| {
                    view! {
                        <span class="wb-revealed-note" data-testid=format!("wb-revealed-{i}")>
                            {eye_icon()} " " {sentence(cat.text("steps.feedback.revealed_cell"))}
                        </span>
                    }
                });
                view! {
                    <li class=class id=format!("wb-msg-{i}") data-testid=format!("wb-message-{i}")>
                        <button type="button" class="wb-at" on:click=move |_| bench.focus_cell(i)>{at}</button>
                        " "
                        {text.map(|t| view! { <span class="wb-text">{t}</span> " " })}
                        {revealed_note}
                        {more}
                    </li>
                }
            })
            .collect_view();
        view! { {whole} {explained_line} {lines} {empty_line} }
    };
    view! {
        <div class="wb-feedback">
            <div class="wb-report" aria-live="polite" data-testid="wb-report">
                {move || summary().map(|(class, text, mut findings)| {
                    // The step's sentence first; what else is true of it on request.
                    let rest = if findings.len() > 1 { findings.split_off(1) } else { Vec::new() };
                    let more = (!rest.is_empty()).then(|| view! {
                        <details class="wb-more" data-testid="wb-step-more">
                            <summary>{i18n.cat().text("steps.feedback.more")}</summary>
                            <ul>{rest.into_iter().map(|f| view! { <li>{f}</li> }).collect_view()}</ul>
                        </details>
                    });
                    view! {
                        <p class=class data-testid="wb-summary">{text}</p>
                        <p class="wb-step-diagnoses" data-testid="wb-step-diagnoses">{findings}</p>
                        {more}
                    }
                })}
            </div>
            <ul class="wb-lines" data-testid="wb-lines" aria-label=move || i18n.cat().text("steps.feedback.entries")>
                {lines}
            </ul>
        </div>
    }
}
