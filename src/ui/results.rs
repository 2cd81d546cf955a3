//! Everything the core computes at the current time.

use leptos::prelude::*;

use super::format::fixed;
use super::{ColumnVector, JointValues, Matrix};
use crate::kinematics::{member_pair_label, transform_label, Chain, Kinematics, NotFiniteError};

/// The joint values, each T_i,i+1, the partial products T_13, ..., T_1n, and r_nM, r_1M,
/// v_1M, a_1M, all at the current time, or the error in words.
#[component]
pub fn Results(
    /// The chain shown (for the labels and the number of matrices).
    chain: Chain,
    /// The time the results are for.
    #[prop(into)]
    t: Signal<f64>,
    /// What [`Chain::evaluate`] returned at `t` (`None` while no chain is loaded).
    #[prop(into)]
    kinematics: Signal<Option<Result<Kinematics, NotFiniteError>>>,
) -> impl IntoView {
    let n = chain.transforms().len();
    let members = chain.members();
    let error = move || {
        kinematics.with(|k| match k {
            Some(Err(e)) => Some(view! { <p class="error" role="alert">{e.to_string()}</p> }),
            _ => None,
        })
    };
    let single = move |i: usize, partial: bool| {
        Signal::derive(move || {
            kinematics.with(|k| {
                let k = k.as_ref()?.as_ref().ok()?;
                let list = if partial { &k.partial } else { &k.transforms };
                list.get(i).map(|m| m.m)
            })
        })
    };
    let transforms = (0..n)
        .map(|i| view! { <Matrix label=transform_label(i) value=single(i, false)/> })
        .collect_view();
    let partials = (1..n)
        .map(|k| view! { <Matrix label=member_pair_label("T", 1, k + 2) value=single(k, true)/> })
        .collect_view();
    let t_1n = member_pair_label("T", 1, members);
    let products_note = if n < 2 {
        format!("With one transform, {t_1n} = T_12 is the whole chain.")
    } else {
        format!("The last, {t_1n}, is the whole chain (eq. 10).")
    };
    let vector = move |f: fn(&Kinematics) -> glam::DVec4| {
        Signal::derive(move || kinematics.with(|k| k.as_ref().and_then(|k| k.as_ref().ok()).map(f)))
    };
    view! {
        <section class="results">
            <h2>"At t = " <span data-testid="results-t">{move || fixed(t.get())}</span> " s"</h2>
            {error}
            <JointValues
                joints=chain.joints().to_vec()
                values=Signal::derive(move || {
                    kinematics.with(|k| k.as_ref().and_then(|k| k.as_ref().ok()).map(|k| k.joints.clone()))
                })
            />
            <h3>"Transforms T_i,i+1"</h3>
            <div class="matrices">{transforms}</div>
            <h3>"Partial products T_1k = T_12 · … · T_k-1,k"</h3>
            <p>{products_note}</p>
            <div class="matrices">{partials}</div>
            <h3>"Point M"</h3>
            <p>
                {format!("r_1M = {t_1n} · r_{members}M (position), v_1M = ṙ_1M (velocity), a_1M = r̈_1M (acceleration).")}
            </p>
            <div class="vectors">
                <ColumnVector label=format!("r_{members}M") note="M in the last member's frame" value=vector(Kinematics::r_nm)/>
                <ColumnVector label="r_1M".to_string() note="position of M in the base frame [m]" value=vector(Kinematics::r_1m)/>
                <ColumnVector label="v_1M".to_string() note="velocity of M [m/s]" value=vector(Kinematics::v_1m)/>
                <ColumnVector label="a_1M".to_string() note="acceleration of M [m/s²]" value=vector(Kinematics::a_1m)/>
            </div>
        </section>
    }
}
