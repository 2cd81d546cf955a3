//! Setting the joint coordinates by hand: one slider per joint, while the player is not
//! playing.

use leptos::prelude::*;

use super::format::fixed_in;
use super::language::tr;
use super::parameter_sliders::slider_cells;
use crate::kinematics::Chain;
use crate::scene::{joint_ranges, tidy, JointRange};

/// How many instants of the grid the sliders' ranges are read from (for the joints whose
/// chain gives no range).
const RANGE_SAMPLES: usize = 400;

/// The range of each joint's slider: the joint's own `range` when the chain gives one
/// (`joints[].range` of the chain file, SI units), else the range its motion covers on the
/// chain's grid, widened ([`joint_ranges`]).
#[must_use]
pub fn slider_ranges(chain: &Chain) -> Vec<JointRange> {
    chain
        .joints()
        .iter()
        .zip(joint_ranges(chain, RANGE_SAMPLES))
        .map(|(joint, covered)| match joint.range {
            Some((min, max)) if min.is_finite() && max.is_finite() && min < max => {
                JointRange { min, max }
            }
            _ => covered,
        })
        .collect()
}

/// A checkbox "Set the joints by hand" and, for each joint, a slider over its range
/// ([`slider_ranges`]: the chain's, or the one its motion covers). While it is checked,
/// `manual` holds the slider values (SI units) and the page shows the chain held still in
/// that pose; unchecked, `manual` is `None` and the joints follow their motion laws.
/// Playing unchecks it; the sliders are disabled while playing. Each slider runs in its
/// joint's own unit (a SCARA's θ1 in degrees, d3 in millimetres). Joint i's slider has
/// `id="joint-i"`.
#[component]
pub fn JointSliders(
    /// The chain (its joints, names and motion laws).
    chain: Chain,
    /// The current time (the sliders start from the joints' values there).
    #[prop(into)]
    t: Signal<f64>,
    /// The joint values set by hand, or `None` to follow the motion laws.
    manual: RwSignal<Option<Vec<f64>>>,
    /// Whether the player is playing.
    #[prop(into)]
    playing: Signal<bool>,
) -> impl IntoView {
    let i18n = super::language::I18n::get();
    let ranges = slider_ranges(&chain);
    let at_time = {
        let chain = chain.clone();
        move || {
            chain
                .joint_positions(t.get_untracked())
                .iter()
                .zip(&ranges)
                .map(|(q, r)| r.clamp(q.value))
                .collect::<Vec<f64>>()
        }
    };
    let on_mode = move |ev| {
        manual.set(event_target_checked(&ev).then(&at_time));
    };
    let ranges = slider_ranges(&chain);
    let rows = chain
        .joints()
        .iter()
        .zip(ranges)
        .enumerate()
        .map(|(i, (j, r))| {
            let id = format!("joint-{i}");
            let unit = j.unit;
            let symbol = unit.symbol();
            let value = move || manual.with(|m| m.as_ref().and_then(|m| m.get(i).copied()));
            let on_input = move |ev| {
                if let Ok(q) = event_target_value(&ev).parse::<f64>() {
                    manual.update(|m| {
                        if let Some(v) = m.as_mut().and_then(|m| m.get_mut(i)) {
                            *v = r.clamp(unit.to_si(q));
                        }
                    });
                }
            };
            let (min, max) = (unit.from_si(r.min), unit.from_si(r.max));
            view! {
                <tr>
                    {slider_cells(
                        (id, j.name.clone(), symbol),
                        [min, max, (max - min) / 1000.0],
                        move || value().map(|v| tidy(unit.from_si(v))).unwrap_or_default(),
                        move || playing.get() || value().is_none(),
                        on_input,
                    )}
                    <td>
                        <output data-testid=format!("joint-value-{i}")>
                            {move || value().map_or_else(|| "—".to_string(), |v| fixed_in(unit.from_si(v), i18n.language()))}
                        </output>
                    </td>
                </tr>
            }
        })
        .collect_view();
    view! {
        <section class="joint-sliders">
            <h2>{tr("time.by_hand.heading")}</h2>
            <p>
                <label class="by-hand">
                    <input
                        type="checkbox"
                        data-testid="by-hand"
                        prop:checked=move || manual.with(Option::is_some)
                        prop:disabled=move || playing.get()
                        on:change=on_mode
                    />
                    " "
                    {tr("time.by_hand.label")}
                </label>
            </p>
            <table class="joint-slider-table">
                <tbody>{rows}</tbody>
            </table>
        </section>
    }
}
