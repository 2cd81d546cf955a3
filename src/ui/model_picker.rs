//! The "Model" select over the built-in models.

use leptos::prelude::*;

use crate::model::{load_builtin, BUILTIN};

/// A `<select>` labelled "Model" whose options are the built-in models, each shown with
/// its title.
#[component]
pub fn ModelPicker(
    /// The name of the model currently shown (e.g. `rr-paper`).
    #[prop(into)]
    selected: Signal<String>,
    /// Called with the name of the model the user picks.
    on_select: Callback<String>,
) -> impl IntoView {
    let options = BUILTIN
        .iter()
        .map(|b| {
            let name = b.name;
            let text = match load_builtin(name) {
                Ok(chain) => format!("{name}: {}", chain.spec().title),
                Err(_) => format!("{name} (cannot be loaded)"),
            };
            view! {
                <option value=name prop:selected=move || selected.with(|s| s == name)>
                    {text}
                </option>
            }
        })
        .collect_view();
    view! {
        <p class="model-picker">
            <label for="model">"Model"</label>
            " "
            <select
                id="model"
                name="model"
                on:change=move |ev| on_select.run(event_target_value(&ev))
            >
                {options}
            </select>
        </p>
    }
}
