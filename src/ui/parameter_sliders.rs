//! The chain's parameters (l2, l3, d4, b, …) set by hand: one slider a parameter, in its
//! own unit, with the value typed beside it. The page redraws the chain, its trajectory,
//! every figure and the numbers for the values set; an exercise's answers stay the file's.

use leptos::prelude::*;

use super::language::{tr, I18n};
use crate::kinematics::{Chain, Unit};
use crate::scene::{parameter_ranges, parameter_values, read_value, tidy};

/// The first two cells of a row of sliders: the name `name [symbol]` labelling a slider
/// `id` (also its `data-testid`) from `min` to `max` by `step` (in the unit shown) that
/// shows `value`, is disabled while `disabled` says so and calls `on_input`.
pub(super) fn slider_cells(
    (id, name, symbol): (String, String, &'static str),
    [min, max, step]: [f64; 3],
    value: impl Fn() -> String + Send + Sync + 'static,
    disabled: impl Fn() -> bool + Send + Sync + 'static,
    on_input: impl FnMut(leptos::ev::Event) + 'static,
) -> impl IntoView {
    view! {
        <th scope="row"><label for=id.clone()><var>{name}</var>" ["{symbol}"]"</label></th>
        <td class="slider">
            <input
                type="range"
                id=id.clone()
                data-testid=id
                min=tidy(min)
                max=tidy(max)
                step=tidy(step)
                prop:value=value
                prop:disabled=disabled
                on:input=on_input
            />
        </td>
    }
}

/// For each parameter of `chain`, a slider over its range ([`parameter_ranges`]) and a
/// field with its value, both in the parameter's unit; `values` holds what is set (SI
/// units, in the chain's order). "Reset" gives back the chain's own values. Parameter i's
/// slider has `data-testid="parameter-i"`, its field `parameter-value-i`.
#[component]
pub fn ParameterSliders(
    /// The chain as its file gives it (its parameters' names, units and values).
    chain: Chain,
    /// The values set, SI units.
    values: RwSignal<Vec<f64>>,
) -> impl IntoView {
    let i18n = I18n::get();
    let own = parameter_values(&chain);
    if own.is_empty() {
        return None;
    }
    let rows = chain
        .spec()
        .parameters
        .iter()
        .zip(parameter_ranges(&chain))
        .enumerate()
        .map(|(i, (p, r))| {
            let unit = p.unit;
            let shown = move |si: f64| unit.from_si(si);
            let value = move || values.with(|v| v.get(i).copied());
            let text = RwSignal::new(value().map(shown).map(tidy).unwrap_or_default());
            let wrong = RwSignal::new(false);
            // The field follows the slider and Reset, not the student's own typing.
            Effect::new(move |_| {
                if let Some(v) = value() {
                    let typed = text.with_untracked(|t| read_value(t));
                    let same = typed.is_some_and(|t| (unit.to_si(t) - v).abs() <= 1e-12 * v.abs().max(1.0));
                    if !same {
                        text.set(tidy(shown(v)));
                        wrong.set(false);
                    }
                }
            });
            let set = move |si: f64| {
                values.update(|v| {
                    if let Some(x) = v.get_mut(i) {
                        *x = si;
                    }
                });
            };
            let on_slide = move |ev| {
                if let Some(v) = read_value(&event_target_value(&ev)) {
                    set(unit.to_si(v));
                }
            };
            let on_type = move |ev| {
                let typed = event_target_value(&ev);
                match read_value(&typed) {
                    Some(v) => {
                        wrong.set(false);
                        text.set(typed);
                        set(unit.to_si(v));
                    }
                    None => {
                        wrong.set(true);
                        text.set(typed);
                    }
                }
            };
            let id = format!("parameter-{i}");
            let field = format!("parameter-value-{i}");
            let message = format!("parameter-message-{i}");
            let symbol = unit.symbol();
            let step = if matches!(unit, Unit::Degree) {
                0.5
            } else {
                let span = shown(r.max) - shown(r.min);
                10_f64.powf((span / 500.0).log10().floor())
            };
            let name = p.name.clone();
            view! {
                <tr>
                    {slider_cells(
                        (id, p.name.clone(), symbol),
                        [shown(r.min), shown(r.max), step],
                        move || value().map(|v| tidy(shown(v))).unwrap_or_default(),
                        || false,
                        on_slide,
                    )}
                    <td>
                        <input
                            type="text"
                            inputmode="decimal"
                            class="parameter-value"
                            data-testid=field
                            aria-label=move || i18n.cat().fill("view.parameters.value", &[("name", &name), ("unit", symbol)])
                            aria-invalid=move || wrong.get().to_string()
                            aria-describedby=message.clone()
                            prop:value=move || text.get()
                            on:input=on_type
                        />
                        <span id=message.clone() data-testid=message class="message" role="status">
                            {move || wrong.get().then(|| i18n.cat().text("view.parameters.not_a_number").to_string())}
                        </span>
                    </td>
                </tr>
            }
        })
        .collect_view();
    let changed = {
        let own = own.clone();
        move || values.with(|v| *v != own)
    };
    Some(view! {
        <section class="parameter-sliders" data-testid="parameter-sliders">
            <h2>{tr("view.parameters.heading")}</h2>
            <p class="grid-note">{tr("view.parameters.note")}</p>
            <table class="joint-slider-table">
                <tbody>{rows}</tbody>
            </table>
            <p>
                <button
                    type="button"
                    data-testid="parameters-reset"
                    prop:disabled=move || !changed()
                    on:click=move |_| values.set(own.clone())
                >
                    {tr("view.parameters.reset")}
                </button>
            </p>
        </section>
    })
}
