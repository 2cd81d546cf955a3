//! The lesson of a model that is best seen beside another: the paper's R-R as written and
//! the conventional R-R.

use leptos::prelude::*;

use super::format::fixed;
use crate::model::{companion, load_builtin};

/// A note comparing the shown model with its companion at the current time: the lesson,
/// r_1M of both, and a button that switches to the other.
#[component]
pub fn CompanionNote(
    /// The name of the model shown.
    model: String,
    /// The time the comparison is made at.
    #[prop(into)]
    t: Signal<f64>,
    /// Called with the companion's name when the student switches to it.
    on_select: Callback<String>,
) -> impl IntoView {
    let Some(c) = companion(&model) else {
        return ().into_any();
    };
    let (Ok(this), Ok(other)) = (load_builtin(&model), load_builtin(c.other)) else {
        return ().into_any();
    };
    let r = move |chain: &crate::kinematics::Chain| {
        chain.evaluate(t.get()).map_or_else(
            |e| e.to_string(),
            |k| {
                let r = k.r_1m();
                format!("[{}, {}, {}]", fixed(r.x), fixed(r.y), fixed(r.z))
            },
        )
    };
    let name = model.clone();
    let other_name = c.other;
    view! {
        <aside class="companion" aria-label="Comparison of two arms">
            <h2>"Compare: " {name.clone()} " and " {other_name}</h2>
            <p>{c.lesson}</p>
            <p>
                "At t = " {move || fixed(t.get())} " s: r_1M of " <b>{name.clone()}</b> " = "
                <output data-testid="companion-this">{move || r(&this)}</output>
                "; of " <b>{other_name}</b> " = "
                <output data-testid="companion-other">{move || r(&other)}</output>
                "."
            </p>
            <button type="button" data-testid="companion-switch" on:click=move |_| on_select.run(other_name.to_string())>
                {format!("Show {other_name}")}
            </button>
        </aside>
    }
    .into_any()
}
