//! A checkbox bound to a switch of the page, its label after it.

use leptos::prelude::*;

/// A `<label>` holding a checkbox that shows and sets `checked`, then its label. A class
/// or a title for the label is given after `{..}`.
#[component]
pub fn Checkbox(
    /// The switch it shows and sets.
    checked: RwSignal<bool>,
    /// Its `data-testid`.
    testid: &'static str,
    /// Its label.
    children: Children,
) -> impl IntoView {
    view! {
        <label>
            <input
                type="checkbox"
                data-testid=testid
                prop:checked=move || checked.get()
                on:change=move |ev| checked.set(event_target_checked(&ev))
            />
            " "
            {children()}
        </label>
    }
}
