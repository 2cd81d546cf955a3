//! The parameters: name, value and unit (m, mm, rad, deg). The value is shown as typed
//! and stored in SI units and radians.

use leptos::prelude::*;

use super::super::language::{tr, I18n};
use super::field::text_field;
use super::{row_list, Editor};
use crate::kinematics::Unit;
use crate::model::draft::{Draft, Field};

/// The units a value may be written in.
pub(super) const UNITS: [Unit; 4] = [Unit::Metre, Unit::Millimetre, Unit::Radian, Unit::Degree];

/// Where row `i` of the draft keeps its unit.
type UnitOf = fn(&mut Draft, usize) -> Option<&mut Unit>;

/// A unit `<select>` labelled `label`, showing `get` and setting the unit that `unit_of`
/// finds for row `i` of the draft.
pub(super) fn unit_select(
    label: impl Fn() -> String + Send + Sync + 'static,
    testid: String,
    get: impl Fn() -> Unit + Send + Sync + Copy + 'static,
    (ed, i, unit_of): (Editor, usize, UnitOf),
) -> impl IntoView {
    let set = move |u| {
        ed.draft.update(|d| {
            if let Some(unit) = unit_of(d, i) {
                *unit = u;
            }
        });
    };
    let options = UNITS
        .into_iter()
        .map(|u| {
            view! {
                <option value=u.symbol() prop:selected=move || get() == u>
                    {u.symbol()}
                </option>
            }
        })
        .collect_view();
    view! {
        <select
            aria-label=label
            data-testid=testid
            on:change=move |ev| {
                if let Some(u) = Unit::from_symbol(&event_target_value(&ev)) {
                    set(u);
                }
            }
        >
            {options}
        </select>
    }
}

/// Parameter `i`: name, value, unit, remove.
#[component]
fn ParameterRow(
    /// The editor's state.
    ed: Editor,
    /// The parameter.
    i: usize,
) -> impl IntoView {
    let i18n = I18n::get();
    let number = (i + 1).to_string();
    let unit_label = {
        let number = number.clone();
        move || {
            i18n.cat()
                .fill("editor.parameters.unit_label", &[("i", &number)])
        }
    };
    let unit = Memo::new(move |_| {
        ed.draft
            .with(|d| d.parameters.get(i).map_or(Unit::Metre, |p| p.unit))
    });
    view! {
        <tr data-testid=format!("ce-parameter-{i}")>
            <td>
                {text_field(ed, Field::ParameterName(i), 8)}
            </td>
            <td>
                {text_field(ed, Field::ParameterValue(i), 8)}
            </td>
            <td>
                {unit_select(
                    unit_label,
                    format!("ce-parameters[{i}].unit"),
                    move || unit.get(),
                    (ed, i, |d, i| d.parameters.get_mut(i).map(|p| &mut p.unit)),
                )}
            </td>
            <td>
                <button
                    type="button"
                    aria-label=move || i18n.cat().fill("editor.parameters.remove_label", &[("i", &number)])
                    data-testid=format!("ce-parameter-{i}-remove")
                    on:click=move |_| ed.draft.update(|d| d.remove_parameter(i))
                >
                    "✕"
                </button>
            </td>
        </tr>
    }
}

/// The table of parameters and its "+ parameter" button.
#[component]
pub(super) fn Parameters(
    /// The editor's state.
    ed: Editor,
) -> impl IntoView {
    let (count, add) = row_list(
        ed,
        |d| d.parameters.len(),
        Draft::add_parameter,
        Field::ParameterName,
    );
    view! {
        <fieldset class="ce-parameters">
            <legend>{tr("editor.parameters.legend")}</legend>
            <table>
                <thead>
                    <tr>
                        <th scope="col">{tr("editor.parameters.name")}</th>
                        <th scope="col">{tr("editor.parameters.value")}</th>
                        <th scope="col">{tr("editor.parameters.unit")}</th>
                        <th scope="col">
                            <span class="visually-hidden">{tr("editor.parameters.remove")}</span>
                        </th>
                    </tr>
                </thead>
                <tbody>
                    <For each=move || 0..count() key=|i| *i let:i>
                        <ParameterRow ed=ed i=i/>
                    </For>
                </tbody>
            </table>
            <button type="button" data-testid="ce-add-parameter" on:click=add>
                {tr("editor.parameters.add")}
            </button>
        </fieldset>
    }
}
