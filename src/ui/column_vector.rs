//! A numeric column vector as an HTML table.

use glam::DVec4;
use leptos::prelude::*;

use super::format::fixed_in;
use super::language::I18n;
use crate::i18n::Catalogue;

/// A homogeneous column vector [x, y, z, w]ᵀ as a one-column table captioned with its
/// label (e.g. `r_1M`). Component i (0-based) has `data-testid="<label>-<i>"`.
#[component]
pub fn ColumnVector(
    /// The name shown as the caption and used in the cells' test ids, e.g. `r_1M`.
    label: String,
    /// A word or two on what the vector is, shown as its title, in the language of the
    /// catalogue given.
    #[prop(optional)]
    note: Option<fn(&'static Catalogue) -> &'static str>,
    /// The vector, or `None` when it cannot be computed (cells show a dash).
    #[prop(into)]
    value: Signal<Option<DVec4>>,
) -> impl IntoView {
    let i18n = I18n::get();
    let note = move || note.map_or("", |f| f(i18n.cat()));
    let rows = (0..4)
        .map(|i| {
            let text = move || {
                value.with(|v| {
                    v.map_or_else(|| "—".to_string(), |v| fixed_in(v[i], i18n.language()))
                })
            };
            view! {
                <tr>
                    <td data-testid=format!("{label}-{i}")>{text}</td>
                </tr>
            }
        })
        .collect_view();
    view! {
        <table class="vector" data-testid=label.clone() title=note>
            <caption>{label.clone()}</caption>
            <tbody>{rows}</tbody>
        </table>
    }
}
