//! What a model is: its title, description, parameters and joints.

use leptos::prelude::*;

use super::format::shortest;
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
    view! {
        <section class="model-info">
            <h2 data-testid="model-title">{spec.title.clone()}</h2>
            <p class="description" data-testid="model-description">{spec.description.clone()}</p>
            <div class="tables">
                {has_parameters
                    .then(|| {
                        view! {
                            <table class="parameters">
                                <caption>"Parameters"</caption>
                                <tbody>{parameters}</tbody>
                            </table>
                        }
                    })}
                <table class="joints">
                    <caption>"Joints and motion laws (SI units, t in s)"</caption>
                    <thead>
                        <tr>
                            <th scope="col">"q"</th>
                            <th scope="col">"name"</th>
                            <th scope="col">"unit"</th>
                            <th scope="col">"motion law"</th>
                        </tr>
                    </thead>
                    <tbody>{joints}</tbody>
                </table>
            </div>
        </section>
    }
}
