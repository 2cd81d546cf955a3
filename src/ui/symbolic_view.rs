//! The symbolic result of every step: the paper's expanded product (Fig. 3) or the
//! simplified form, typeset, with LaTeX and MATLAB text to copy. A part of the page
//! (`super::lazy`): with the symbolic product, its code is fetched when the panel is
//! first shown (or with the checker, which multiplies out too).

use leptos::prelude::*;

use super::checkbox::Checkbox;
use super::language::{tr, I18n};

use crate::i18n::UserMessage;
use crate::kinematics::Chain;
use crate::steps::steps;
use crate::symbolic::Naming;
use crate::symbolic::{Rendering, SymbolicSteps};
use crate::workbench::Disclosure;

super::lazy::lazy_part!(
    /// Loads the Symbolic panel's code.
    pub fn symbolic_part -> super::lazy::Make<(Signal<Option<Chain>>, Signal<Disclosure>)> = symbolic_panel;
);

/// The Symbolic panel: [`SymbolicView`] of the page's chain, made again when it changes.
fn symbolic_panel((chain, shown): (Signal<Option<Chain>>, Signal<Disclosure>)) -> AnyView {
    (move || {
        chain
            .get()
            .map(|c| view! { <SymbolicView chain=c shown=shown/> })
    })
    .into_any()
}

/// Every step of `chain` multiplied out symbolically. The rendering and the names (the
/// joints' own, or their labels q1, q2 as in Fig. 3) are the student's choice.
#[component]
pub fn SymbolicView(
    /// The chain to multiply out.
    chain: Chain,
    /// Which steps may be shown (an exercise that forbids revealing hides its steps).
    #[prop(into, default = Signal::stored(Disclosure::everything()))]
    shown: Signal<Disclosure>,
) -> impl IntoView {
    let i18n = I18n::get();
    let rendering = RwSignal::new(Rendering::Expanded);
    let labels = RwSignal::new(false);
    let computed = SymbolicSteps::new(&chain);
    let body = match computed {
        Err(e) => view! {
            <p class="error" role="alert">
                {move || {
                    let cat = i18n.cat();
                    cat.fill("results.symbolic.none", &[("error", &e.message().render(cat))])
                }}
            </p>
        }
        .into_any(),
        Ok(sym) => {
            let all = steps(&chain);
            let names = Naming::names();
            let labelled = Naming::labels(&chain);
            let items = move || {
                let naming = if labels.get() { &labelled } else { &names };
                all.iter()
                    .filter(|step| shown.with(|d| d.may_show(&step.name)))
                    .filter_map(|step| {
                        let shown = sym.show(step, rendering.get(), naming)?;
                        let note = (rendering.get() == Rendering::Expanded
                            && shown.rendering == Rendering::Simplified)
                            .then(|| i18n.cat().text("results.symbolic.no_expanded"));
                        let id = format!("sym-{}", step.name);
                        let matlab_id = format!("matlab-{}", step.name);
                        Some(view! {
                            <details class="symbolic-step" open=step.name == "T_13" || step.name == "r_1M">
                                <summary>{step.title.render(i18n.cat())} {note}</summary>
                                <div class="math" data-testid=id inner_html=shown.mathml></div>
                                <details class="copy">
                                    <summary>{tr("results.symbolic.copy")}</summary>
                                    <pre>{shown.latex}</pre>
                                    <pre data-testid=matlab_id>{shown.matlab}</pre>
                                </details>
                            </details>
                        })
                    })
                    .collect_view()
            };
            let hidden_note = move || {
                shown.with(|d| {
                    // The steps hidden here (not the numbers a numeric step keeps back).
                    d.hidden().next().is_some().then(|| {
                        let steps = d.hidden().collect::<Vec<_>>().join(", ");
                        view! {
                            <p class="hidden-note" data-testid="symbolic-hidden">
                                {i18n.cat().fill("layout.hidden.symbolic", &[("steps", &steps)])}
                            </p>
                        }
                    })
                })
            };
            view! { {hidden_note} <div class="symbolic-steps">{items}</div> }.into_any()
        }
    };
    view! {
        <section class="symbolic">
            <h2>{tr("results.symbolic.heading")}</h2>
            <p class="controls">
                {rendering_choice(rendering, "rendering", [
                    (Rendering::Expanded, "rendering-expanded", tr("results.symbolic.expanded")),
                    (Rendering::Simplified, "rendering-simplified", tr("results.symbolic.simplified")),
                ])}
                " "
                <Checkbox checked=labels testid="use-labels">
                    {tr("results.symbolic.labels")}
                </Checkbox>
            </p>
            {body}
        </section>
    }
}

/// A choice between the expanded and the simplified form: a radio button in the group
/// `name` for each of `forms` (the form it chooses, its `data-testid`, its label after it),
/// in that order.
pub fn rendering_choice<L>(
    choice: RwSignal<Rendering>,
    name: &'static str,
    forms: [(Rendering, &'static str, L); 2],
) -> impl IntoView
where
    L: Fn() -> &'static str + Send + Sync + 'static,
{
    let [first, second] = forms.map(|(value, testid, label)| {
        view! {
            <label>
                <input
                    type="radio"
                    name=name
                    data-testid=testid
                    prop:checked=move || choice.get() == value
                    on:change=move |_| choice.set(value)
                />
                " "
                {label}
            </label>
        }
    });
    view! { {first} " " {second} }
}
