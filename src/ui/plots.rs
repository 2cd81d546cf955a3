//! The paper's figures on canvases: the student picks which to show; each follows the
//! current time with its markers and can be saved as SVG or PNG; the trajectory can be
//! saved as CSV. An exercise that forbids revealing keeps back the figures and the CSV
//! that hold the numbers its unanswered numeric steps ask ([`Disclosure`]).

use leptos::html::Canvas;
use leptos::prelude::*;

use super::download::{download_text, download_url};
use super::language::{tr, I18n};
use crate::i18n::{msg, Catalogue};
use crate::kinematics::Chain;
use crate::plot::{
    svg_figure, FigureCanvas, FigureSet, Instant, PlotError, Sampled, StudentCurve, Thinning,
};
use crate::report::trajectory_csv;
use crate::workbench::Disclosure;

/// Why a figure cannot be shown or saved (kept typed, so that its message follows the
/// language switch).
#[derive(Debug, Clone, PartialEq)]
pub(super) enum FigureProblem {
    /// The figure cannot be drawn.
    Draw(PlotError),
    /// The SVG export cannot be made or saved.
    Svg(SaveProblem),
    /// The PNG export cannot be made or saved.
    Png(SaveProblem),
}

/// Why an export cannot be saved.
#[derive(Debug, Clone, PartialEq)]
pub(super) enum SaveProblem {
    /// The drawing fails.
    Plot(PlotError),
    /// The browser's reason, in its words.
    Browser(String),
    /// The canvas cannot be read.
    Unreadable,
    /// The canvas is not on the page.
    NotOnPage,
}

impl SaveProblem {
    fn message(&self, cat: &'static Catalogue) -> String {
        match self {
            Self::Plot(e) => e.message(cat),
            Self::Browser(e) => e.clone(),
            Self::Unreadable => cat.text("figures.error.unreadable").to_string(),
            Self::NotOnPage => cat.text("figures.error.not_on_page").to_string(),
        }
    }
}

impl FigureProblem {
    /// What is wrong, in the language of `cat`.
    pub(super) fn message(&self, cat: &'static Catalogue) -> String {
        match self {
            Self::Draw(e) => e.message(cat),
            Self::Svg(e) => cat.fill("figures.error.svg", &[("error", &e.message(cat))]),
            Self::Png(e) => cat.fill("figures.error.png", &[("error", &e.message(cat))]),
        }
    }
}

/// The PNG of `canvas` saved as `name`.
pub(super) fn save_png(
    canvas: Option<web_sys::HtmlCanvasElement>,
    name: &str,
) -> Result<(), SaveProblem> {
    match canvas {
        Some(c) => c
            .to_data_url()
            .map_err(|_| SaveProblem::Unreadable)
            .and_then(|url| download_url(name, &url).map_err(SaveProblem::Browser)),
        None => Err(SaveProblem::NotOnPage),
    }
}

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
    /// Whether the student may choose the figures and save the trajectory (a compact
    /// embed shows the chosen ones only).
    #[prop(default = true)]
    picker: bool,
    /// The student's answer for r_1M, v_1M or a_1M, drawn dashed over the figures.
    #[prop(optional, into)]
    student: Option<Signal<Option<StudentCurve>>>,
    /// What the page may show: an exercise that forbids revealing keeps back the
    /// figures (and the CSV) of the steps its unanswered numeric steps ask.
    #[prop(optional, into)]
    withheld: Option<Signal<Disclosure>>,
) -> impl IntoView {
    let student = student.unwrap_or_else(|| Signal::derive(|| None));
    let i18n = I18n::get();
    let withheld = withheld.unwrap_or_else(|| Signal::stored(Disclosure::everything()));
    let csv_withheld = Signal::derive(move || withheld.with(Disclosure::withholds_numbers));
    let model = chain.spec().name.clone();
    // The captions name the model shown, by its title in the reader's language.
    let spec = StoredValue::new(chain.spec().clone());
    let title = Signal::derive(move || {
        spec.with_value(|spec| {
            let (title, _, _) = spec.wording(i18n.language());
            if title.trim().is_empty() {
                spec.name.clone()
            } else {
                title.to_string()
            }
        })
    });
    let status = RwSignal::new(None::<String>);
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
                <label class="figure-choice" title=move || set.caption_in(i18n.cat(), &title.get())>
                    <input
                        type="checkbox"
                        id=id.clone()
                        data-testid=id
                        prop:checked=move || figures.with(|f| f.contains(&set))
                        on:change=toggle
                    />
                    " "
                    {move || set.name_in(i18n.cat())}
                </label>
            }
        })
        .collect_view();
    let csv_name = format!("{model}-trajectory.csv");
    let save_csv = move |_| {
        if csv_withheld.get_untracked() {
            return;
        }
        let result = sampled.with_untracked(|s| trajectory_csv(&chain, &s.trajectory));
        let outcome = match result {
            Ok(text) => download_text(&csv_name, "text/csv", &text),
            Err(e) => Err(e.to_string()),
        };
        status.set(outcome.err());
    };
    let summary = move || {
        sampled.with(|s| {
            let n = s.trajectory.len();
            match (s.trajectory.t.first(), s.trajectory.t.last()) {
                (Some(a), Some(b)) => {
                    let (a, b) = (a.to_string(), b.to_string());
                    i18n.cat()
                        .count("figures.samples", n as u64, &[("t0", &a), ("t1", &b)])
                }
                _ => i18n.cat().text("figures.no_samples").to_string(),
            }
        })
    };
    let sample_error = move || {
        sampled.with(|s| {
            s.error.clone().map(|e| {
                view! {
                    <p class="error" role="alert" data-testid="trajectory-error">
                        {move || i18n.cat().fill("figures.stops_early", &[("error", &e.message(i18n.cat()))])}
                    </p>
                }
            })
        })
    };
    let shown = FigureSet::ALL
        .into_iter()
        .map(|set| {
            let model = StoredValue::new(model.clone());
            let kept_back = move || withheld.with(|d| d.figure_withheld(set).map(<[String]>::to_vec));
            let note = move || {
                kept_back().map(|asked| {
                    let step = match set {
                        FigureSet::Velocity => "v_1M",
                        FigureSet::Acceleration => "a_1M",
                        _ => "r_1M",
                    };
                    msg("teach.figure.withheld")
                        .with("figure", set.name_in(i18n.cat()))
                        .with("step", step)
                        .with_list("asked", &asked)
                        .render(i18n.cat())
                })
            };
            view! {
                <Show when=move || figures.with(|f| f.contains(&set))>
                    <Show
                        when=move || kept_back().is_none()
                        fallback=move || view! {
                            <p class="hidden-note" data-testid=format!("figure-withheld-{}", set.id())>{note}</p>
                        }
                    >
                        <FigureView set=set model=model.get_value() title=title sampled=sampled at=at student=student/>
                    </Show>
                </Show>
            }
        })
        .collect_view();
    view! {
        <section class="plots">
            <h2>{tr("figures.heading")}</h2>
            <div class="figures">{shown}</div>
            {picker.then(|| view! {
            <fieldset class="figure-picker">
                <legend>{tr("figures.show")}</legend>
                {boxes}
            </fieldset>
            <p class="grid-note">
                <span data-testid="trajectory-summary">{summary}</span>
                " "
                <button
                    type="button"
                    data-testid="save-csv"
                    on:click=save_csv
                    disabled=move || csv_withheld.get()
                    aria-describedby=move || csv_withheld.get().then_some("csv-withheld")
                >
                    {tr("figures.save_csv")}
                </button>
                " "
                {move || csv_withheld.get().then(|| view! {
                    <span class="hidden-note" id="csv-withheld" data-testid="csv-withheld">{tr("teach.csv.withheld")}</span>
                    " "
                })}
                <span class="message" role="status">
                    {move || {
                        status
                            .get()
                            .map(|e| i18n.cat().fill("figures.csv_failed", &[("error", &e)]))
                    }}
                </span>
            </p>
            })}
            {sample_error}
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
    /// The model's title, for the caption.
    #[prop(into)]
    title: Signal<String>,
    /// The trajectory drawn.
    #[prop(into)]
    sampled: Signal<Sampled>,
    /// Where the markers go.
    #[prop(into)]
    at: Signal<Option<Instant>>,
    /// The student's answer drawn dashed over the curves.
    #[prop(optional, into)]
    student: Option<Signal<Option<StudentCurve>>>,
) -> impl IntoView {
    let student = student.unwrap_or_else(|| Signal::derive(|| None));
    let i18n = I18n::get();
    let canvas = NodeRef::<Canvas>::new();
    let problem = RwSignal::new(None::<FigureProblem>);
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
        student.with(|s| layers.update_value(|l| l.set_student(s.clone())));
        let cat = i18n.cat();
        let Some(element) = canvas.get() else {
            return;
        };
        let drawn = sampled.with(|s| {
            layers.try_update_value(|l| {
                l.draw(
                    &element,
                    (&s.trajectory, &s.shared),
                    revision,
                    at.as_ref(),
                    Thinning::PerPixel,
                    cat,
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
                problem.set(Some(FigureProblem::Draw(e)));
            }
        }
    });
    let svg_name = set.file_name(&model, "svg");
    let save_svg = move |_| {
        let at = at.get_untracked();
        let cat = untrack(|| i18n.cat());
        let outcome = sampled
            .with_untracked(|s| svg_figure(set, &s.trajectory, at.as_ref(), cat))
            .map_err(SaveProblem::Plot)
            .and_then(|svg| {
                download_text(&svg_name, "image/svg+xml", &svg).map_err(SaveProblem::Browser)
            });
        problem.set(outcome.err().map(FigureProblem::Svg));
    };
    let png_name = set.file_name(&model, "png");
    let save_png = move |_| {
        let outcome = save_png(canvas.get_untracked(), &png_name);
        problem.set(outcome.err().map(FigureProblem::Png));
    };
    let id = set.id();
    let label = move || {
        let cat = i18n.cat();
        format!(
            "{}: {}",
            set.name_in(cat),
            set.caption_in(cat, &title.get())
        )
    };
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
                <strong>{move || set.name_in(i18n.cat())}</strong>
                " "
                {move || set.caption_in(i18n.cat(), &title.get())}
                " "
                <button type="button" data-testid=format!("svg-{id}") on:click=save_svg>{tr("figures.svg")}</button>
                " "
                <button type="button" data-testid=format!("png-{id}") on:click=save_png>{tr("figures.png")}</button>
            </figcaption>
            {move || {
                problem
                    .get()
                    .map(|p| view! { <p class="error" role="alert">{p.message(i18n.cat())}</p> })
            }}
        </figure>
    }
}
