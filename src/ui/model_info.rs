//! What a model is: its title, description, parameters and joints.

use leptos::prelude::*;

use super::format::shortest;
use super::language::tr;
use crate::kinematics::{ChainSpec, Unit};

/// The SI unit a value of `unit` is computed in (`m` or `rad`).
fn si_symbol(unit: Unit) -> &'static str {
    if unit.is_angle() {
        Unit::Radian.symbol()
    } else {
        Unit::Metre.symbol()
    }
}

/// The model's title and description, a table of its parameters and a table of its
/// joints with their motion laws.
#[component]
pub fn ModelInfo(
    /// The definition of the chain shown.
    spec: ChainSpec,
) -> impl IntoView {
    let parameters = spec
        .parameters
        .iter()
        .map(|p| {
            let shown = format!("{} {}", shortest(p.unit.from_si(p.value)), p.unit.symbol());
            view! {
                <tr>
                    <th scope="row"><var>{p.name.clone()}</var></th>
                    <td data-testid=format!("param-{}", p.name)>{shown}</td>
                </tr>
            }
        })
        .collect_view();
    let joints = spec
        .joints
        .iter()
        .enumerate()
        .map(|(i, j)| {
            view! {
                <tr>
                    <td>{j.label.clone().unwrap_or_else(|| format!("q{}", i + 1))}</td>
                    <th scope="row"><var>{j.name.clone()}</var></th>
                    <td>{si_symbol(j.unit)}</td>
                    <td data-testid=format!("law-{i}")>
                        <var>{j.name.clone()}</var>"(t) = "{j.motion.formula()}
                    </td>
                </tr>
            }
        })
        .collect_view();
    let has_parameters = !spec.parameters.is_empty();
    // The built-in models are written in English (a chain of one's own, in any language).
    let written_in = crate::model::load_builtin(&spec.name)
        .is_ok_and(|c| c.spec().title == spec.title && c.spec().description == spec.description)
        .then_some("en");
    view! {
        <section class="model-info">
            <h2 data-testid="model-title" lang=written_in>{spec.title.clone()}</h2>
            <p class="description" data-testid="model-description" lang=written_in>{spec.description.clone()}</p>
            <div class="tables">
                {has_parameters
                    .then(|| {
                        view! {
                            <table class="parameters">
                                <caption>{tr("page.info.parameters")}</caption>
                                <tbody>{parameters}</tbody>
                            </table>
                        }
                    })}
                <table class="joints">
                    <caption>{tr("page.info.joints")}</caption>
                    <thead>
                        <tr>
                            <th scope="col">"q"</th>
                            <th scope="col">{tr("page.info.name")}</th>
                            <th scope="col">{tr("page.info.unit")}</th>
                            <th scope="col">{tr("page.info.motion_law")}</th>
                        </tr>
                    </thead>
                    <tbody>{joints}</tbody>
                </table>
            </div>
        </section>
    }
}
