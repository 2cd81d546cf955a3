//! The point M in the last member's frame: r_nM = [x, y, z], three expressions.

use leptos::prelude::*;

use super::super::language::tr;
use super::field::text_field;
use super::Editor;
use crate::model::draft::Field;

/// The three coordinates of M.
#[component]
pub(super) fn PointFields(
    /// The editor's state.
    ed: Editor,
) -> impl IntoView {
    let n = move || ed.draft.with(|d| d.members.len() + 1);
    let fields = (0..3)
        .map(|c| {
            view! {
                {(c > 0).then_some(", ")}
                {text_field(
                    ed,
                    Field::Point(c),
                    8,
                    move |d| d.point.get(c).cloned(),
                    move |d, v| {
                        if let Some(p) = d.point.get_mut(c) {
                            *p = v;
                        }
                    },
                )}
            }
        })
        .collect_view();
    view! {
        <fieldset class="ce-point">
            <legend>{tr("editor.point.legend")}</legend>
            <span data-testid="ce-point-label">{move || format!("r_{}M = [", n())}</span>
            {fields}
            "]"
        </fieldset>
    }
}
