//! Saving the chain as a MATLAB/Octave or Python script that does what the paper's
//! scripts do (the text is made by [`crate::export`]).

use leptos::prelude::*;

use super::download::download_text;
use crate::export::{file_name, script, Format};
use crate::kinematics::Chain;

/// Two buttons that save `chain` as `<model>.m` and `<model>.py`: part 1 the symbolic
/// product of Fig. 2a, part 2 the trajectory and plots of Fig. 2b / Fig. 6.
#[component]
pub fn ExportScripts(
    /// The chain to export (with an exercise's parameters and motion laws, if any).
    chain: Chain,
) -> impl IntoView {
    let (error, set_error) = signal(None::<String>);
    let save = move |chain: &Chain, format: Format| {
        let name = file_name(chain, format);
        let text = script(chain, format);
        set_error.set(download_text(&name, format.mime(), &text).err());
    };
    let matlab_chain = chain.clone();
    let python_chain = chain;
    view! {
        <div class="export-scripts" role="group" aria-label="Export as a script">
            <button
                type="button"
                data-testid="export-matlab"
                title="An m-file: the syms product of Fig. 2a and the trajectory plots of Fig. 2b / Fig. 6"
                on:click=move |_| save(&matlab_chain, Format::Matlab)
            >
                "MATLAB/Octave script"
            </button>
            <button
                type="button"
                data-testid="export-python"
                title="A Python script: sympy for the symbolic product, numpy for the trajectory"
                on:click=move |_| save(&python_chain, Format::Python)
            >
                "Python script"
            </button>
            {move || {
                error
                    .get()
                    .map(|e| view! { <p class="error" role="alert">{format!("Cannot save the script: {e}")}</p> })
            }}
        </div>
    }
}
