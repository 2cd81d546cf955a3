//! The whole page: which model, which time, and what the core computes there.

use leptos::prelude::*;

use super::format::shortest;
use super::time_input::{clamp_text, parse_time, TimeError};
use super::{ChainOperations, ModelInfo, ModelPicker, Results, TimeControl};
use crate::kinematics::{Kinematics, NotFiniteError};
use crate::model::load_builtin;

/// The model shown when the page opens: the paper's R-R manipulator.
pub const DEFAULT_MODEL: &str = "rr-paper";

/// The page. Its state is the name of the model and the text typed for the time; every
/// number on it comes from [`Chain::evaluate`](crate::kinematics::Chain::evaluate).
#[component]
pub fn App() -> impl IntoView {
    let model = RwSignal::new(DEFAULT_MODEL.to_string());
    let chain = Memo::new(move |_| load_builtin(&model.get()));
    let bounds = Memo::new(move |_| chain.with(|c| c.as_ref().ok().map(|c| c.grid().bounds())));

    let start = bounds.get_untracked().map_or(0.0, |(t0, _, _)| t0);
    let t_text = RwSignal::new(shortest(start));
    let t_input: Memo<Result<f64, TimeError>> = Memo::new(move |_| {
        let text = t_text.get();
        match bounds.get() {
            Some(b) => parse_time(&text, b),
            None => Err(TimeError::Empty),
        }
    });
    // The time shown: the typed one when it is valid, otherwise the last valid one (kept
    // inside the grid), so the results never disappear while the student types.
    let t = Memo::new(move |previous: Option<&f64>| {
        let b = bounds.get();
        match t_input.get() {
            Ok(t) => t,
            Err(_) => {
                let fallback = previous.copied().unwrap_or(start);
                b.map_or(fallback, |(t0, _, t1)| fallback.clamp(t0, t1))
            }
        }
    });
    let kinematics: Memo<Option<Result<Kinematics, NotFiniteError>>> = Memo::new(move |_| {
        let t = t.get();
        chain.with(|c| c.as_ref().ok().map(|c| c.evaluate(t)))
    });

    let on_select = Callback::new(move |name: String| {
        model.set(name);
        if let Some(b) = bounds.get_untracked() {
            if let Some(text) = clamp_text(&t_text.get_untracked(), b) {
                t_text.set(text);
            }
        }
    });

    let body = move || match chain.get() {
        Ok(chain) => {
            let grid = chain.grid().bounds();
            view! {
                <ModelInfo spec=chain.spec().clone()/>
                <ChainOperations chain=chain.clone()/>
                <TimeControl bounds=grid text=t_text status=t_input t=t/>
                <Results chain=chain t=t kinematics=kinematics/>
            }
            .into_any()
        }
        Err(e) => view! {
            <p class="error" role="alert">{format!("The model cannot be loaded: {e}")}</p>
        }
        .into_any(),
    };

    view! {
        <header>
            <h1>"Chainlab"</h1>
            <p class="subtitle">
                "Kinematics of open kinematic chains by Brát's matrix method "
                "(after Hroncová, 2018). Lengths in metres, angles in radians, time in seconds; "
                "vectors are columns in homogeneous coordinates."
            </p>
        </header>
        <main>
            <ModelPicker selected=model on_select=on_select/>
            {body}
        </main>
    }
}
