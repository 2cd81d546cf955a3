//! The paper's figures on canvases: the student picks which to show; each follows the
//! current time with its markers and can be saved as SVG or PNG; the trajectory can be
//! saved as CSV. An exercise that forbids revealing keeps back the figures and the CSV
//! that hold the numbers its unanswered numeric steps ask ([`Disclosure`]).

use leptos::html::Canvas;
use leptos::prelude::*;

use super::download::{download_text, download_url};
use super::figure_zoom::FigureZoom;
use super::language::{tr, I18n};
use super::lazy::{lazy_part, LoadFailed};
use crate::i18n::{msg, Catalogue, Message, UserMessage};
use crate::kinematics::{Chain, Trajectory};
use crate::plot::{
    svg_figure_with_answer, FigureCanvas, FigureSet, Instant, PlotError, Sampled, StudentCurve,
    Thinning,
};
use crate::report::trajectory_csv;
use crate::workbench::Disclosure;

/// [`svg_figure_with_answer`]'s type.
pub(super) type SvgFigure = fn(
    FigureSet,
    &Trajectory,
    Option<&Instant>,
    Option<&StudentCurve>,
    &'static Catalogue,
) -> Result<String, PlotError>;

/// What the figures' files are made with: a figure as SVG (saved, or opened large) and
/// the trajectory as CSV. With the `split` feature their code (plotters' SVG backend and
/// the figures drawn through it, the CSV writer) is a part (`super::lazy`) fetched at the
/// first Enlarge or save: the canvases do not need it.
#[derive(Clone, Copy)]
pub(super) struct FigureFiles {
    /// [`svg_figure_with_answer`] (the saved SVG without the student's answer).
    pub svg: SvgFigure,
    /// [`trajectory_csv`], its error in words.
    pub csv: fn(&Chain, &Trajectory) -> Result<String, String>,
}

const FIGURE_FILES: FigureFiles = FigureFiles {
    svg: svg_figure_with_answer,
    csv: |chain, trajectory| trajectory_csv(chain, trajectory).map_err(|e| e.to_string()),
};

lazy_part!(
    /// The figures' files (their module with the `split` feature).
    fn figure_files_part -> FigureFiles = FIGURE_FILES;
);

/// Runs `then` with the figures' files once their part is there (soon after the first
/// time), or with `Err` when it cannot be fetched (a later call fetches again).
pub(super) fn with_figure_files(then: impl FnOnce(Result<FigureFiles, LoadFailed>) + 'static) {
    leptos::task::spawn_local(async move { then(figure_files_part().await) });
}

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
    /// The code that makes the file could not be fetched (`super::lazy`).
    NotLoaded,
}

/// What is wrong: the drawing's reason, or the browser's in its words.
impl UserMessage for SaveProblem {
    fn message(&self) -> Message {
        match self {
            Self::Plot(e) => e.message(),
            Self::Browser(e) => Message::plain(e.clone()),
            Self::Unreadable => msg("figures.error.unreadable"),
            Self::NotOnPage => msg("figures.error.not_on_page"),
            Self::NotLoaded => msg("split.failed"),
        }
    }
}

/// What is wrong, and with which export.
impl UserMessage for FigureProblem {
    fn message(&self) -> Message {
        match self {
            Self::Draw(e) => e.message(),
            Self::Svg(e) => msg("figures.error.svg").with_message("error", e.message()),
            Self::Png(e) => msg("figures.error.png").with_message("error", e.message()),
        }
    }
}

crate::display_in_english!(FigureProblem, SaveProblem);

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
    /// The model's title in the reader's language (else its name): the captions name it.
    #[prop(into)]
    title: Signal<String>,
) -> impl IntoView {
    let student = student.unwrap_or_else(|| Signal::derive(|| None));
    let i18n = I18n::get();
    let withheld = withheld.unwrap_or_else(|| Signal::stored(Disclosure::everything()));
    let csv_withheld = Signal::derive(move || withheld.with(Disclosure::withholds_numbers));
    let model = chain.spec().name.clone();
    let status = RwSignal::new(None::<SaveProblem>);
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
    let csv_name = StoredValue::new(format!("{model}-trajectory.csv"));
    let chain = StoredValue::new(chain);
    let save_csv = move |_| {
        if csv_withheld.get_untracked() {
            return;
        }
        with_figure_files(move |files| {
            let outcome = files.map_err(|_| SaveProblem::NotLoaded).and_then(|files| {
                // `try_`: the figures may be gone when the part comes (nothing to save).
                let made = chain.try_with_value(|c| {
                    sampled.try_with_untracked(|s| (files.csv)(c, &s.trajectory))
                });
                let (Some(Some(text)), Some(name)) = (made, csv_name.try_get_value()) else {
                    return Ok(());
                };
                download_text(&name, "text/csv", &text.map_err(SaveProblem::Browser)?)
                    .map_err(SaveProblem::Browser)
            });
            status.try_set(outcome.err());
        });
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
                        {move || i18n.cat().fill("figures.stops_early", &[("error", &e.message().render(i18n.cat()))])}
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
                        status.get().map(|e| {
                            let error = e.message().render(i18n.cat());
                            i18n.cat().fill("figures.csv_failed", &[("error", &error)])
                        })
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
///
/// A change redraws the figures in view first; a figure scrolled out of view (or in the
/// folded view) is redrawn after them in the same frame while the frame has time left
/// ([`FRAME_BUDGET_MS`]), else when the browser is idle: moving a slider with every
/// figure shown, the frame the student sees holds what is on the screen, and the others
/// follow when the slider rests (or at once when one scrolls into view).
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
    // Draws what the signals hold now (nothing once the figure is gone).
    let draw = move || {
        let (Some(at), Some(revision), Some(element)) = (
            at.try_get_untracked(),
            revision.try_get_untracked(),
            canvas.get_untracked(),
        ) else {
            return;
        };
        let cat = untrack(|| i18n.cat());
        let curve = student.try_with_untracked(Clone::clone).flatten();
        layers.try_update_value(|l| l.set_student(curve));
        let drawn = sampled.try_with_untracked(|s| {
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
        let Some(Some(drawn)) = drawn else {
            return;
        };
        match drawn {
            Ok(layout) => {
                let json = serde_json::to_string(&layout).unwrap_or_default();
                let _ = element.set_attribute("data-layout", &json);
                if problem.try_with_untracked(Option::is_some) == Some(true) {
                    let _ = problem.try_set(None);
                }
            }
            Err(e) => {
                let _ = element.remove_attribute("data-layout");
                let _ = problem.try_set(Some(FigureProblem::Draw(e)));
            }
        }
    };
    let in_view = RwSignal::new(true);
    let idle = StoredValue::new_local(false);
    observe_in_view(canvas, in_view);
    Effect::new(move |_| {
        at.track();
        revision.track();
        student.track();
        sampled.track();
        let _ = i18n.cat();
        let _ = canvas.get();
        frame_started();
        if in_view.get() {
            draw();
        } else if !idle.get_value() {
            // One drawing pending at a time: it draws whatever is current when it runs.
            idle.set_value(true);
            after_those_in_view(Box::new(move || {
                if idle.try_update_value(|p| *p = false).is_some() {
                    draw();
                }
            }));
        }
    });
    let svg_name = StoredValue::new(set.file_name(&model, "svg"));
    let save_svg = move |_| {
        with_figure_files(move |files| {
            let outcome = files.map_err(|_| SaveProblem::NotLoaded).and_then(|files| {
                // `try_`: the figure may be gone when the part comes (nothing to save).
                let (Some(at), Some(name)) = (at.try_get_untracked(), svg_name.try_get_value())
                else {
                    return Ok(());
                };
                let cat = untrack(|| i18n.cat());
                let made = sampled.try_with_untracked(|s| {
                    (files.svg)(set, &s.trajectory, at.as_ref(), None, cat)
                });
                let Some(svg) = made else {
                    return Ok(());
                };
                download_text(&name, "image/svg+xml", &svg.map_err(SaveProblem::Plot)?)
                    .map_err(SaveProblem::Browser)
            });
            problem.try_set(outcome.err().map(FigureProblem::Svg));
        });
    };
    let png_name = set.file_name(&model, "png");
    let save_png = move |_| {
        // A figure out of view may wait for an idle moment: the picture saved is current.
        draw();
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
                " "
                <FigureZoom set title sampled at student/>
            </figcaption>
            {move || {
                problem
                    .get()
                    .map(|p| view! { <p class="error" role="alert">{p.message().render(i18n.cat())}</p> })
            }}
        </figure>
    }
}

/// Keeps `in_view` telling whether the canvas is on the screen (not scrolled away, not in
/// a folded or hidden part), from the browser's `IntersectionObserver`; without one it
/// stays `true`.
fn observe_in_view(canvas: NodeRef<Canvas>, in_view: RwSignal<bool>) {
    use wasm_bindgen::closure::Closure;
    use wasm_bindgen::JsCast;
    let kept = StoredValue::new_local(None::<(Observer, Closure<dyn FnMut(js_sys::Array)>)>);
    Effect::new(move |_| {
        let Some(element) = canvas.get() else {
            return;
        };
        if kept.with_value(Option::is_some) {
            return;
        }
        let callback = Closure::<dyn FnMut(js_sys::Array)>::new(move |entries: js_sys::Array| {
            // The last entry is the newest state.
            if let Some(entry) = entries.iter().last() {
                let entry: ObserverEntry = entry.unchecked_into();
                let _ = in_view.try_set(entry.is_intersecting());
            }
        });
        if let Ok(observer) = Observer::new(callback.as_ref().unchecked_ref()) {
            observer.observe(&element);
            kept.set_value(Some((observer, callback)));
        }
    });
    on_cleanup(move || {
        if let Some(Some((observer, _))) = kept.try_update_value(Option::take) {
            observer.disconnect();
        }
    });
}

/// How long the drawings that one change starts may take before the figures out of view
/// wait for an idle moment, ms: the part of a 60 Hz frame left to them after
/// re-sampling, the 3D view and the figures in view.
pub const FRAME_BUDGET_MS: f64 = 6.0;

thread_local! {
    /// When the drawings of the current change started (until the next task).
    static FRAME_START: std::cell::Cell<Option<f64>> = const { std::cell::Cell::new(None) };
    /// The drawings of figures out of view, waiting for those in view.
    static WAITING: std::cell::RefCell<Vec<Box<dyn FnOnce()>>> = const { std::cell::RefCell::new(Vec::new()) };
}

fn now_ms() -> f64 {
    web_sys::window()
        .and_then(|w| w.performance())
        .map_or(0.0, |p| p.now())
}

/// Notes the start of a change's drawings (the first figure's), forgotten at the next task.
fn frame_started() {
    if FRAME_START.with(std::cell::Cell::get).is_some() {
        return;
    }
    FRAME_START.with(|f| f.set(Some(now_ms())));
    if let Some(window) = web_sys::window() {
        let reset = wasm_bindgen::closure::Closure::once_into_js(|| {
            FRAME_START.with(|f| f.set(None));
        });
        let _ = window.set_timeout_with_callback(wasm_bindgen::JsCast::unchecked_ref(&reset));
    }
}

/// Runs `draw` after the figures in view have drawn (the effects of this change run
/// first), in this frame if it has time left, else when the browser is idle.
fn after_those_in_view(draw: Box<dyn FnOnce()>) {
    let first = WAITING.with(|w| {
        let mut w = w.borrow_mut();
        w.push(draw);
        w.len() == 1
    });
    if !first {
        return;
    }
    let run = wasm_bindgen::closure::Closure::once_into_js(|| {
        let waiting = WAITING.with(|w| std::mem::take(&mut *w.borrow_mut()));
        for draw in waiting {
            let start = FRAME_START
                .with(std::cell::Cell::get)
                .unwrap_or_else(now_ms);
            if now_ms() - start < FRAME_BUDGET_MS {
                draw();
            } else {
                when_idle(draw);
            }
        }
    });
    // A microtask: after the effects already queued (every figure's, for this change).
    if let Some(window) = web_sys::window() {
        window.queue_microtask(wasm_bindgen::JsCast::unchecked_ref(&run));
    }
}

/// How long an idle moment must be for a figure to be drawn in it, ms (a figure takes
/// a few; idle moments between the frames of a drag are shorter).
const IDLE_NEEDED_MS: f64 = 12.0;

/// Runs `f` in the first idle moment of at least [`IDLE_NEEDED_MS`] (when the frames
/// being drawn leave one: after a drag, not between its frames), or soon if the browser
/// has no idle callbacks.
fn when_idle(f: impl FnOnce() + 'static) {
    let Some(window) = web_sys::window() else {
        return;
    };
    let f: Box<dyn FnOnce()> = Box::new(f);
    let callback =
        wasm_bindgen::closure::Closure::once_into_js(move |given: wasm_bindgen::JsValue| {
            let deadline: &IdleDeadline = wasm_bindgen::JsCast::unchecked_ref(&given);
            if given.is_undefined()
                || deadline.time_remaining() >= IDLE_NEEDED_MS
                || deadline.did_timeout()
            {
                f();
            } else {
                when_idle(f);
            }
        });
    let callback: &js_sys::Function = wasm_bindgen::JsCast::unchecked_ref(&callback);
    if window.request_idle_callback(callback).is_err() {
        let _ = window.set_timeout_with_callback(callback);
    }
}

#[wasm_bindgen::prelude::wasm_bindgen]
extern "C" {
    /// The browser's `IntersectionObserver` (bound here: web-sys's needs features this
    /// crate does not turn on).
    #[wasm_bindgen(js_name = IntersectionObserver)]
    type Observer;

    #[wasm_bindgen(constructor, js_class = "IntersectionObserver", catch)]
    fn new(callback: &js_sys::Function) -> Result<Observer, wasm_bindgen::JsValue>;

    #[wasm_bindgen(method, js_class = "IntersectionObserver")]
    fn observe(this: &Observer, target: &web_sys::Element);

    #[wasm_bindgen(method, js_class = "IntersectionObserver")]
    fn disconnect(this: &Observer);

    /// What an idle callback is given.
    type IdleDeadline;

    #[wasm_bindgen(method, js_name = timeRemaining)]
    fn time_remaining(this: &IdleDeadline) -> f64;

    #[wasm_bindgen(method, getter, js_name = didTimeout)]
    fn did_timeout(this: &IdleDeadline) -> bool;

    /// One change an `IntersectionObserver` reports.
    type ObserverEntry;

    #[wasm_bindgen(method, getter, js_name = isIntersecting)]
    fn is_intersecting(this: &ObserverEntry) -> bool;
}
