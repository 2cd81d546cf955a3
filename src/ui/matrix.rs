//! A numeric 4×4 matrix as an HTML table.

use glam::DMat4;
use leptos::prelude::*;

use super::format::fixed_in;
use super::language::I18n;

/// A 4×4 homogeneous matrix as a table captioned with its label (e.g. `T_12`). Cell
/// (row, column), both 0-based, has `data-testid="<label>-<row>-<column>"`.
#[component]
pub fn Matrix(
    /// The name shown as the caption and used in the cells' test ids, e.g. `T_12`.
    label: String,
    /// The matrix, or `None` when it cannot be computed (cells show a dash).
    #[prop(into)]
    value: Signal<Option<DMat4>>,
) -> impl IntoView {
    let i18n = I18n::get();
    let rows = (0..4)
        .map(|r| {
            let cells = (0..4)
                .map(|c| {
                    let text = move || {
                        value.with(|m| {
                            m.map_or_else(
                                || "—".to_string(),
                                |m| fixed_in(m.col(c)[r], i18n.language()),
                            )
                        })
                    };
                    view! { <td data-testid=format!("{label}-{r}-{c}")>{text}</td> }
                })
                .collect_view();
            view! { <tr>{cells}</tr> }
        })
        .collect_view();
    view! {
        <table class="matrix" data-testid=label.clone()>
            <caption>{label.clone()}</caption>
            <tbody>{rows}</tbody>
        </table>
    }
}
