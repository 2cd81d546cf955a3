//! The time control: a slider and a text field for t, kept in sync.

use leptos::prelude::*;

use super::format::{fixed, shortest};
use super::time_input::TimeError;

/// A range slider over the model's time grid and a field labelled "t [s]". Both write the
/// same text; the slider follows the field while the field holds a valid time. Text that
/// is not a valid time stays in the field, with a message beside it.
#[component]
pub fn TimeControl(
    /// The model's time grid as `(t0, dt, t1)`, in seconds.
    bounds: (f64, f64, f64),
    /// The text in the field: the one source of the time, written by both controls.
    text: RwSignal<String>,
    /// The text, read as a time in the grid, or why it is not one.
    #[prop(into)]
    status: Signal<Result<f64, TimeError>>,
    /// The time the results are shown for (the last valid one).
    #[prop(into)]
    t: Signal<f64>,
) -> impl IntoView {
    let (t0, dt, t1) = bounds;
    let message = move || {
        status.with(|s| {
            s.as_ref()
                .err()
                .map(ToString::to_string)
                .unwrap_or_default()
        })
    };
    let invalid = move || status.with(|s| if s.is_err() { "true" } else { "false" });
    view! {
        <section class="time-control">
            <h2>"Time"</h2>
            <p class="time-row">
                <label for="t-range" class="visually-hidden">"t [s], slider"</label>
                <input
                    id="t-range"
                    type="range"
                    min=shortest(t0)
                    max=shortest(t1)
                    step=shortest(dt)
                    prop:value=move || shortest(t.get())
                    on:input=move |ev| text.set(event_target_value(&ev))
                />
                " "
                <label for="t">"t [s]"</label>
                " "
                <input
                    id="t"
                    type="text"
                    inputmode="decimal"
                    autocomplete="off"
                    spellcheck="false"
                    size="10"
                    aria-describedby="t-message"
                    aria-invalid=invalid
                    prop:value=move || text.get()
                    on:input=move |ev| text.set(event_target_value(&ev))
                />
                " "
                <span id="t-message" class="message" role="status" data-testid="t-message">
                    {message}
                </span>
            </p>
            <p class="grid-note">
                {format!(
                    "The model's time grid: t = {} : {} : {} s. Results are shown for t = ",
                    shortest(t0),
                    shortest(dt),
                    shortest(t1),
                )}
                <output data-testid="t-shown">{move || fixed(t.get())}</output>
                " s."
            </p>
        </section>
    }
}
