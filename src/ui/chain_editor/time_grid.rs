//! The chain's default time grid t0 : dt : t1 (inclusive, as MATLAB's colon).

use leptos::prelude::*;

use super::super::language::tr;
use super::field::text_field;
use super::Editor;
use crate::model::draft::Field;

/// t0, dt and t1.
#[component]
pub(super) fn TimeGridFields(
    /// The editor's state.
    ed: Editor,
) -> impl IntoView {
    let fields = (0..3)
        .map(|k| {
            view! {
                {(k > 0).then_some(" : ")}
                {text_field(
                    ed,
                    Field::Time(k),
                    6,
                    move |d| d.time.get(k).cloned(),
                    move |d, v| {
                        if let Some(t) = d.time.get_mut(k) {
                            *t = v;
                        }
                    },
                )}
            }
        })
        .collect_view();
    view! {
        <fieldset class="ce-time">
            <legend>{tr("editor.time.legend")}</legend>
            {fields}
        </fieldset>
    }
}
