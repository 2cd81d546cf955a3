//! The chain as Brát's elementary matrices: each T_i,i+1 and the point M.

use leptos::prelude::*;

use super::language::tr;

use crate::kinematics::{transform_label, Chain};

/// Each transform T_12, T_23, ... written as its product of elementary matrices, the point
/// r_nM in the last member's frame, and r_1M as the product of them all.
#[component]
pub fn ChainOperations(
    /// The chain shown.
    chain: Chain,
) -> impl IntoView {
    let transforms = chain
        .transforms()
        .iter()
        .enumerate()
        .map(|(i, tr)| {
            let label = transform_label(i);
            let ops = tr
                .operations
                .iter()
                .map(|op| op.to_text())
                .collect::<Vec<_>>()
                .join(" · ");
            view! {
                <li data-testid=format!("ops-{label}")>
                    <strong>{label.clone()}</strong>
                    " = "
                    <code>{ops}</code>
                </li>
            }
        })
        .collect_view();
    let point_label = format!("r_{}M", chain.members());
    let [x, y, z] = chain.point();
    let point = format!("[{x}, {y}, {z}, 1]ᵀ");
    let product = (0..chain.transforms().len())
        .map(transform_label)
        .chain(std::iter::once(point_label.clone()))
        .collect::<Vec<_>>()
        .join(" · ");
    view! {
        <section class="chain-operations">
            <h2>{tr("results.chain.heading")}</h2>
            <p>{tr("results.chain.intro")}</p>
            <ul class="transforms">{transforms}</ul>
            <p data-testid="point">
                <strong>{point_label}</strong>
                " = "
                <code>{point}</code>
            </p>
            <p data-testid="product">
                <strong>"r_1M"</strong>
                " = "
                <code>{product}</code>
            </p>
        </section>
    }
}
