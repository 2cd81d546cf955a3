//! What the check found about the whole step, above its grid.

use leptos::prelude::*;

use super::Bench;

/// The findings about step `step` as a whole.
#[component]
pub(super) fn StepReport(
    /// The workbench's state.
    bench: Bench,
    /// The step's name.
    step: String,
) -> impl IntoView {
    let name = step.clone();
    let summary = move || {
        bench.checks.with(|c| {
            c.get(&name).map(|check| {
                let counts = check.counts();
                let text = if check.is_correct() {
                    format!("✓ Correct: all {} entries.", counts.total())
                } else {
                    format!("{} of {} entries correct.", counts.correct, counts.total())
                };
                let findings: Vec<String> = check
                    .diagnoses
                    .iter()
                    .map(|d| crate::workbench::feedback::sentence(&d.to_string()))
                    .collect();
                (check.is_correct(), text, findings)
            })
        })
    };
    view! {
        <div class="wb-report" aria-live="polite" data-testid="wb-report">
            {move || summary().map(|(correct, text, findings)| view! {
                <p class=if correct { "wb-summary wb-correct" } else { "wb-summary" } data-testid="wb-summary">{text}</p>
                <ul class="wb-step-diagnoses" data-testid="wb-step-diagnoses">
                    {findings.into_iter().map(|f| view! { <li>{f}</li> }).collect_view()}
                </ul>
            })}
        </div>
    }
}
