//! The paper's figures on canvases: the student picks which to show; each follows the
//! current time with its markers and can be saved as SVG or PNG; the trajectory can be
//! saved as CSV.

use leptos::html::Canvas;
use leptos::prelude::*;

use super::download::{download_text, download_url};
use crate::kinematics::Chain;
use crate::plot::{svg_figure, FigureCanvas, FigureSet, Instant, Sampled, Thinning};
use crate::report::trajectory_csv;

/// The figure checkboxes, the CSV export of the trajectory, and each chosen figure.
#[component]
pub fn Plots(
    /// The chain shown (its name names the exported files; its joints are CSV columns).
    chain: Chain,
    /// Its trajectory on its default grid.
    #[prop(into)]
    sampled: Signal<Sampled>,
    /// The current instant, where the markers go (`None` when it cannot be computed).
    #[prop(into)]
    at: Signal<Option<Instant>>,
    /// Which figures are shown.
    figures: RwSignal<Vec<FigureSet>>,
) -> impl IntoView {
    let model = chain.spec().name.clone();
    let status = RwSignal::new(String::new());
    let boxes = FigureSet::ALL
        .into_iter()
        .map(|set| {
            let id = format!("show-{}", set.id());
            let toggle = move |ev: leptos::ev::Event| {
                let on = event_target_checked(&ev);
                figures.update(|f| {
                    f.retain(|s| *s != set);
                    if on {
                        f.push(set);
                        f.sort();
                    }
                });
            };
            view! {
                <label class="figure-choice" title=set.caption()>
                    <input
                        type="checkbox"
                        id=id.clone()
                        data-testid=id
                        prop:checked=move || figures.with(|f| f.contains(&set))
                        on:change=toggle
                    />
                    " "
                    {set.name()}
                </label>
            }
        })
        .collect_view();
    let csv_name = format!("{model}-trajectory.csv");
    let save_csv = move |_| {
        let result = sampled.with_untracked(|s| trajectory_csv(&chain, &s.trajectory));
        let outcome = match result {
            Ok(text) => download_text(&csv_name, "text/csv", &text),
            Err(e) => Err(e.to_string()),
        };
        status.set(match outcome {
            Ok(()) => String::new(),
            Err(e) => format!("The CSV cannot be saved: {e}"),
        });
    };
    let summary = move || {
        sampled.with(|s| {
            let n = s.trajectory.len();
            match (s.trajectory.t.first(), s.trajectory.t.last()) {
                (Some(a), Some(b)) => format!("{n} samples from t = {a} s to {b} s."),
                _ => "No samples.".to_string(),
            }
        })
    };
    let sample_error = move || {
        sampled.with(|s| {
            s.error.as_ref().map(|e| {
                view! {
                    <p class="error" role="alert" data-testid="trajectory-error">
                        {format!("The trajectory stops early: {e}")}
                    </p>
                }
            })
        })
    };
    let shown = FigureSet::ALL
        .into_iter()
        .map(|set| {
            let model = model.clone();
            view! {
                <Show when=move || figures.with(|f| f.contains(&set))>
                    <FigureView set=set model=model.clone() sampled=sampled at=at/>
                </Show>
            }
        })
        .collect_view();
    view! {
        <section class="plots">
            <h2>"Figures"</h2>
            <fieldset class="figure-picker">
                <legend>"Show"</legend>
                {boxes}
            </fieldset>
            <p class="grid-note">
                <span data-testid="trajectory-summary">{summary}</span>
                " "
                <button type="button" data-testid="save-csv" on:click=save_csv>
                    "Save the trajectory (CSV)"
                </button>
                " "
                <span class="message" role="status">{move || status.get()}</span>
            </p>
            {sample_error}
            <div class="figures">{shown}</div>
        </section>
    }
}

/// One figure on a canvas, redrawn when the trajectory or the current time changes, with
/// its caption and its SVG and PNG exports. After each drawing the canvas carries
/// `data-layout`: where each chart, curve and marker is, as JSON.
#[component]
pub fn FigureView(
    /// Which figure.
    set: FigureSet,
    /// The model's name, for the file names.
    model: String,
    /// The trajectory drawn.
    #[prop(into)]
    sampled: Signal<Sampled>,
    /// Where the markers go.
    #[prop(into)]
    at: Signal<Option<Instant>>,
) -> impl IntoView {
    let canvas = NodeRef::<Canvas>::new();
    let problem = RwSignal::new(None::<String>);
    let (width, height) = set.size();
    // A new number each time the trajectory is re-sampled: while it stays, only the
    // markers are redrawn (over the axes and curves the figure keeps as images).
    let revision = Memo::new(move |old: Option<&u64>| {
        sampled.track();
        old.map_or(0, |r| r.wrapping_add(1))
    });
    let layers = StoredValue::new_local(FigureCanvas::new(set));
    Effect::new(move |_| {
        let at = at.get();
        let revision = revision.get();
        let Some(element) = canvas.get() else {
            return;
        };
        let drawn = sampled.with(|s| {
            layers.try_update_value(|l| {
                l.draw(
                    &element,
                    &s.trajectory,
                    revision,
                    at.as_ref(),
                    Thinning::PerPixel,
                )
            })
        });
        let Some(drawn) = drawn else {
            return;
        };
        match drawn {
            Ok(layout) => {
                let json = serde_json::to_string(&layout).unwrap_or_default();
                let _ = element.set_attribute("data-layout", &json);
                if problem.with_untracked(Option::is_some) {
                    problem.set(None);
                }
            }
            Err(e) => {
                let _ = element.remove_attribute("data-layout");
                problem.set(Some(e.to_string()));
            }
        }
    });
    let svg_name = set.file_name(&model, "svg");
    let save_svg = move |_| {
        let at = at.get_untracked();
        let outcome = sampled
            .with_untracked(|s| svg_figure(set, &s.trajectory, at.as_ref()))
            .map_err(|e| e.to_string())
            .and_then(|svg| download_text(&svg_name, "image/svg+xml", &svg));
        problem.set(
            outcome
                .err()
                .map(|e| format!("The SVG cannot be saved: {e}")),
        );
    };
    let png_name = set.file_name(&model, "png");
    let save_png = move |_| {
        let outcome = match canvas.get_untracked() {
            Some(c) => c
                .to_data_url()
                .map_err(|_| "the canvas cannot be read".to_string())
                .and_then(|url| download_url(&png_name, &url)),
            None => Err("the figure is not on the page".to_string()),
        };
        problem.set(
            outcome
                .err()
                .map(|e| format!("The PNG cannot be saved: {e}")),
        );
    };
    let id = set.id();
    let label = format!("{}: {}", set.name(), set.caption());
    view! {
        <figure class="figure" data-testid=format!("figure-{id}")>
            <canvas
                node_ref=canvas
                id=format!("canvas-{id}")
                data-testid=format!("canvas-{id}")
                width=width
                height=height
                role="img"
                aria-label=label
            ></canvas>
            <figcaption>
                <strong>{set.name()}</strong>
                " "
                {set.caption()}
                " "
                <button type="button" data-testid=format!("svg-{id}") on:click=save_svg>"SVG"</button>
                " "
                <button type="button" data-testid=format!("png-{id}") on:click=save_png>"PNG"</button>
            </figcaption>
            {move || {
                problem
                    .get()
                    .map(|p| view! { <p class="error" role="alert">{p}</p> })
            }}
        </figure>
    }
}
