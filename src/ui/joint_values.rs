//! The joint coordinates at the current time.

use leptos::prelude::*;

use super::format::fixed_in;
use super::language::{tr, I18n};
use crate::kinematics::{Jet, Joint, Unit};

/// A table of q, q̇ and q̈ for each joint, in SI units. Joint i (0-based) has cells
/// `data-testid="q-i"`, `"qd-i"` and `"qdd-i"`.
#[component]
pub fn JointValues(
    /// The joints (names and units), in the chain's order.
    joints: Vec<Joint>,
    /// q, q̇, q̈ of each joint, or `None` when they cannot be computed.
    #[prop(into)]
    values: Signal<Option<Vec<Jet>>>,
) -> impl IntoView {
    let i18n = I18n::get();
    let rows = joints
        .into_iter()
        .enumerate()
        .map(|(i, j)| {
            let si = if j.unit.is_angle() {
                Unit::Radian
            } else {
                Unit::Metre
            }
            .symbol();
            let units = format!("{si}, {si}/s, {si}/s²");
            let cell = move |pick: fn(&Jet) -> f64| {
                move || {
                    values.with(|v| {
                        v.as_ref()
                            .and_then(|v| v.get(i))
                            .map_or_else(|| "—".to_string(), |q| fixed_in(pick(q), i18n.language()))
                    })
                }
            };
            view! {
                <tr>
                    <th scope="row"><var>{j.name}</var></th>
                    <td data-testid=format!("q-{i}")>{cell(|q| q.value)}</td>
                    <td data-testid=format!("qd-{i}")>{cell(|q| q.d1)}</td>
                    <td data-testid=format!("qdd-{i}")>{cell(|q| q.d2)}</td>
                    <td class="units">{units}</td>
                </tr>
            }
        })
        .collect_view();
    view! {
        <table class="joint-values">
            <caption>{tr("results.joints.caption")}</caption>
            <thead>
                <tr>
                    <th scope="col">{tr("results.joints.joint")}</th>
                    <th scope="col">"q"</th>
                    <th scope="col">"q̇"</th>
                    <th scope="col">"q̈"</th>
                    <th scope="col">{tr("results.joints.units")}</th>
                </tr>
            </thead>
            <tbody>{rows}</tbody>
        </table>
    }
}
