//! What the check found about the whole step, above its grid.

use leptos::prelude::*;

use super::super::language::I18n;
use super::Bench;
use crate::symbolic::check::StepDiagnosis;
use crate::workbench::feedback::sentence;

/// The findings about step `step` as a whole.
#[component]
pub(super) fn StepReport(
    /// The workbench's state.
    bench: Bench,
    /// The step's name.
    step: String,
) -> impl IntoView {
    let i18n = I18n::get();
    let name = step.clone();
    let summary = move || {
        bench.checks.with(|c| {
            c.get(&name).map(|check| {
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
                let findings: Vec<String> = check
                    .diagnoses
                    .iter()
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
    };
    view! {
        <div class="wb-report" aria-live="polite" data-testid="wb-report">
            {move || summary().map(|(class, text, findings)| view! {
                <p class=class data-testid="wb-summary">{text}</p>
                <ul class="wb-step-diagnoses" data-testid="wb-step-diagnoses">
                    {findings.into_iter().map(|f| view! { <li>{f}</li> }).collect_view()}
                </ul>
            })}
        </div>
    }
}
