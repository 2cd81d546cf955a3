//! The result of a step checked correct, beside its grid: multiplied out as the paper
//! does and simplified (MathML), and its numbers at the page's current time and joint
//! values.

use leptos::prelude::*;

use super::super::language::{tr, I18n};
use super::Bench;
use crate::steps::value;
use crate::ui::format::fixed_in;

/// Step `step` multiplied out (MathML) and in numbers, once its check is correct.
#[component]
pub(super) fn StepResult(
    /// The workbench's state.
    bench: Bench,
    /// The step's name.
    step: String,
) -> impl IntoView {
    let i18n = I18n::get();
    move || {
        let correct = bench
            .checks
            .with(|c| c.get(&step).is_some_and(|c| c.is_correct()));
        if !correct {
            return None;
        }
        let labels = bench.labels();
        // Correct: checked, so the checker (which multiplies out) is here.
        let show = crate::ui::checking::checker()?.show;
        let (paper, simplified, s) = bench.exercise.with_value(|ex| {
            let s = ex.step(&step)?;
            let (paper, simplified) = show(ex, &s, labels)?;
            Some((paper, simplified, s))
        })?;
        // The simplified form only where it reads differently.
        let simplified = simplified.filter(|x| x.matlab != paper.matlab).map(|x| {
            view! {
                <p class="wb-result-label">{tr("workbench.result.simplified")}</p>
                <div class="math" data-testid="wb-result-simplified" inner_html=x.mathml></div>
            }
        });
        let numbers = bench.now.map(|now| {
            let s = s.clone();
            let columns = if s.shape() == crate::steps::Shape::Matrix { 4 } else { 1 };
            move || {
                // A numeric step of this step not answered yet keeps its numbers back.
                if let Some(asked) = super::numeric_step::withheld(bench, &s.name) {
                    let text = crate::i18n::msg("variants.numeric.withheld")
                        .with("step", s.name.clone())
                        .with_list("asked", &asked)
                        .render(i18n.cat());
                    return Some(view! { <p class="wb-withheld" data-testid="wb-now-withheld">{text}</p> }.into_any());
                }
                now.with(|k| {
                    let k = k.as_ref()?;
                    let entries = value(&s, k)?.entries();
                    let caption = i18n.cat().fill("workbench.result.at", &[("step", &s.name), ("t", &fixed_in(k.t, i18n.language()))]);
                    let rows = entries
                        .chunks(columns)
                        .enumerate()
                        .map(|(r, row)| {
                            let cells = row
                                .iter()
                                .enumerate()
                                .map(|(c, x)| {
                                    view! { <td data-testid=format!("wb-now-{}", r * columns + c)>{fixed_in(*x, i18n.language())}</td> }
                                })
                                .collect_view();
                            view! { <tr>{cells}</tr> }
                        })
                        .collect_view();
                    Some(view! {
                        <table class="matrix wb-now" data-testid="wb-now">
                            <caption>{caption}</caption>
                            <tbody>{rows}</tbody>
                        </table>
                    }.into_any())
                })
            }
        });
        Some(view! {
            <figure class="wb-result">
                <figcaption>{i18n.cat().fill("workbench.result.multiplied_out", &[("step", &step)])}</figcaption>
                <div class="math" data-testid="wb-result" inner_html=paper.mathml></div>
                {simplified}
                {numbers}
            </figure>
        })
    }
}
