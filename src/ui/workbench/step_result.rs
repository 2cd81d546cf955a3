//! The symbolic result of a step checked correct, typeset beside its grid.

use leptos::prelude::*;

use super::Bench;

/// Step `step` multiplied out (MathML), once its check is correct.
#[component]
pub(super) fn StepResult(
    /// The workbench's state.
    bench: Bench,
    /// The step's name.
    step: String,
) -> impl IntoView {
    move || {
        let correct = bench
            .checks
            .with(|c| c.get(&step).is_some_and(|c| c.is_correct()));
        if !correct {
            return None;
        }
        let labels = bench.labels();
        let shown = bench
            .exercise
            .with_value(|ex| ex.step(&step).and_then(|s| ex.show(&s, labels)))?;
        Some(view! {
            <figure class="wb-result">
                <figcaption>{format!("{step}, multiplied out")}</figcaption>
                <div class="math" data-testid="wb-result" inner_html=shown.mathml></div>
            </figure>
        })
    }
}
