//! The bench page, `index.html?bench`: times [`crate::bench::cases`] in the browser with
//! `performance.now()`, with the frame cases of "moving a slider" and of playing on
//! offscreen canvases (each run ends by reading a pixel of every canvas drawn, so that the
//! browser paints it), and shows the results, as a table and as JSON in
//! `<pre id="bench-json">` for `scripts/bench-browser.mjs` to read.

use std::hint::black_box;

use leptos::prelude::*;
use plotters::prelude::{DrawingBackend, IntoDrawingArea};
use plotters_canvas::CanvasBackend;
use wasm_bindgen::JsCast;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

use crate::bench::{cases, measure, Case, Stats};
use crate::kinematics::{Chain, TimeGrid, Trajectory};
use crate::model::load_builtin;
use crate::plot::{
    draw_axes, draw_figure_thinned, figure_ranges, forget_text_sizes, keep_collinear, FigureCanvas,
    FigureSet, HairlineCanvas, Instant, Shared, Thinning,
};
use crate::scene::{
    parameter_index, parameter_values, with_parameters, Bounds, Camera, Pose, StandardView,
};
use crate::ui::{draw_scene, trace_every_pixel, SCENE_SIZE};

/// The frame budget of one animation frame at 60 Hz, ms.
const FRAME_MS: f64 = 16.0;

/// How long the cases run, in turn, before any is timed, ms.
const WARM_UP_MS: f64 = 2000.0;

/// A canvas of `(width, height)`, not on the page (the same drawing code runs on it).
fn offscreen_canvas((width, height): (u32, u32)) -> Option<HtmlCanvasElement> {
    let canvas: HtmlCanvasElement = document().create_element("canvas").ok()?.dyn_into().ok()?;
    canvas.set_width(width);
    canvas.set_height(height);
    Some(canvas)
}

/// How a case redraws the figures.
#[derive(Clone, Copy, PartialEq)]
enum Redraw {
    /// Every chart whole (axes, curve, marker), as the SVG export: the page before the
    /// axes were kept.
    Whole(Thinning),
    /// As the page does ([`FigureCanvas`]): the axes kept as an image, curves and markers
    /// drawn over it.
    Layered,
}

/// The figures of a case on offscreen canvases of the page's sizes, with their layers.
struct Figures {
    canvases: Vec<(FigureSet, HtmlCanvasElement, FigureCanvas)>,
    /// What the figures compute alike, as the page's `Sampled` holds it: cleared when the
    /// revision (the samples) changes.
    shared: Shared,
    revision: Option<u64>,
}

impl Figures {
    fn new(sets: &[FigureSet]) -> Option<Self> {
        let canvases = sets
            .iter()
            .map(|&set| Some((set, offscreen_canvas(set.size())?, FigureCanvas::new(set))))
            .collect::<Option<_>>()?;
        Some(Self {
            canvases,
            shared: Shared::new(),
            revision: None,
        })
    }

    /// Paints the 3D view and every figure (see [`Flush`]).
    fn paint(&self, flush: &Flush, view: &View) {
        flush.paint(std::iter::once(&view.canvas).chain(self.canvases.iter().map(|c| &c.1)));
    }

    /// Redraws every figure of `trajectory` (whose samples are named by `revision`) with
    /// markers at `at`.
    fn draw(&mut self, how: Redraw, trajectory: &Trajectory, revision: u64, at: Option<&Instant>) {
        if self.revision != Some(revision) {
            self.shared.clear();
            self.revision = Some(revision);
        }
        for (set, canvas, layers) in &mut self.canvases {
            match how {
                // Thinned: the page's backend. Undecimated: plotters' own canvas backend,
                // every sample a vertex of one 2 px stroke (the naive drawing).
                Redraw::Whole(Thinning::PerPixel) => {
                    if let Some(backend) = HairlineCanvas::new(canvas) {
                        draw_whole(backend, *set, trajectory, at, Thinning::PerPixel);
                    }
                }
                Redraw::Whole(Thinning::None) => {
                    if let Some(backend) = CanvasBackend::with_canvas_object(canvas.clone()) {
                        draw_whole(backend, *set, trajectory, at, Thinning::None);
                    }
                }
                Redraw::Layered => {
                    let _ = black_box(layers.draw(
                        canvas,
                        (trajectory, &self.shared),
                        revision,
                        at,
                        Thinning::PerPixel,
                        crate::i18n::english(),
                    ));
                }
            }
        }
    }
}

/// Figure `set` drawn whole onto `backend` (no layers kept).
fn draw_whole<DB: DrawingBackend>(
    backend: DB,
    set: FigureSet,
    trajectory: &Trajectory,
    at: Option<&Instant>,
    thinning: Thinning,
) {
    let root = backend.into_drawing_area();
    let _ = black_box(draw_figure_thinned(
        &root,
        set,
        trajectory,
        at,
        thinning,
        crate::i18n::english(),
    ));
}

fn context_2d(canvas: &HtmlCanvasElement) -> Option<CanvasRenderingContext2d> {
    canvas
        .get_context("2d")
        .ok()
        .flatten()?
        .dyn_into::<CanvasRenderingContext2d>()
        .ok()
}

#[wasm_bindgen::prelude::wasm_bindgen]
extern "C" {
    /// A canvas's 2D context, for the one method bound here.
    type Pixels;

    /// `getImageData` (bound here: web-sys's needs its `ImageData` feature).
    #[wasm_bindgen(method, js_name = getImageData)]
    fn read_pixels(this: &Pixels, x: f64, y: f64, width: f64, height: f64)
        -> wasm_bindgen::JsValue;
}

/// Makes the browser paint what was drawn. Chromium records a canvas's drawing and
/// rasterises it only when it is shown or read (and may drop what a later opaque fill of
/// the whole canvas covers): a canvas that is never shown may never be painted. The page's
/// canvases are painted at every frame, so each run ends by reading a pixel of each
/// canvas it drew.
#[derive(Clone, Copy)]
struct Flush;

impl Flush {
    #[allow(clippy::unnecessary_wraps)] // ok: as the other parts of a case, made or not
    fn new() -> Option<Self> {
        Some(Self)
    }

    fn paint<'a>(&self, canvases: impl IntoIterator<Item = &'a HtmlCanvasElement>) {
        for c in canvases {
            if let Some(ctx) = context_2d(c) {
                let _ = black_box(
                    ctx.unchecked_ref::<Pixels>()
                        .read_pixels(0.0, 0.0, 1.0, 1.0),
                );
            }
        }
    }
}

/// The page's 3D view of `chain`: its camera, box and member names.
struct View {
    canvas: HtmlCanvasElement,
    ctx: CanvasRenderingContext2d,
    camera: Camera,
    bounds: Bounds,
    names: Vec<String>,
}

impl View {
    fn new(chain: &Chain, trajectory: &Trajectory) -> Option<Self> {
        let bounds = Bounds::of_motion(chain, trajectory, 64);
        let canvas = offscreen_canvas(SCENE_SIZE)?;
        Some(Self {
            ctx: context_2d(&canvas)?,
            canvas,
            camera: Camera::new(StandardView::Perspective, &bounds),
            bounds,
            names: (1..=chain.members()).map(|k| k.to_string()).collect(),
        })
    }

    /// Evaluates `chain` at `t`, draws the 3D view there, and gives the figures' instant.
    fn draw(&self, chain: &Chain, trajectory: &Trajectory, t: f64) -> Option<Instant> {
        let k = chain.evaluate(t).ok();
        let pose = k.as_ref().map(Pose::from_kinematics);
        draw_scene(
            &self.ctx,
            &self.camera,
            &self.bounds,
            trajectory,
            pose.as_ref(),
            t,
            &self.names,
        );
        k.map(|k| Instant {
            t: k.t,
            point: k.end,
        })
    }
}

/// "Moving a slider" on the paper's R-R: re-sample the 29,001-sample trajectory
/// (1:0.001:30, reused buffers), then redraw the 3D view and the figures shown, by the
/// page's own drawing code on canvases of the page's sizes; each run moves t by 0.37 s.
/// With Fig. 4 (shown by default) and with all six figures: drawn as the page draws them
/// (axes kept, curves thinned per pixel), every chart drawn whole (as before the axes were
/// kept, thinned per pixel and undecimated), and with axes whose ranges change at every
/// run (the R-R as written and the conventional one in turn, both re-sampled: what a
/// change of the chain's parameters costs). Then "playing": t moves by a 60 Hz frame, the
/// 3D view is redrawn and each figure's markers over its kept curves.
fn frame_cases() -> Vec<Case> {
    let mut out = Vec::new();
    let (Ok(chain), Ok(other), Ok(grid)) = (
        load_builtin("rr-paper"),
        load_builtin("rr-conventional"),
        TimeGrid::new(1.0, 0.001, 30.0),
    ) else {
        return out;
    };
    let all = FigureSet::ALL.to_vec();
    let one = vec![FigureSet::Fig4];
    for (sets, shown) in [(&one, "Fig. 4 (the default)"), (&all, "all six figures")] {
        for (how, what) in [
            (Redraw::Layered, "thinned, axes kept (the page)"),
            (
                Redraw::Whole(Thinning::PerPixel),
                "thinned, every chart drawn whole",
            ),
            (
                Redraw::Whole(Thinning::None),
                "undecimated (all 29,001 points), drawn whole",
            ),
        ] {
            let mut buffer = Trajectory::default();
            let _ = chain.sample_into(&grid, &mut buffer);
            let (Some(view), Some(mut figures), Some(flush)) =
                (View::new(&chain, &buffer), Figures::new(sets), Flush::new())
            else {
                continue;
            };
            let chain = chain.clone();
            let (mut t, mut revision) = (1.0, 0_u64);
            out.push(Case::new(
                format!("slider frame rr-paper: re-sample 29,001 + 3D view + {shown}, {what}"),
                (how != Redraw::Whole(Thinning::None)).then_some(FRAME_MS),
                Box::new(move || {
                    let _ = chain.sample_into(&grid, &mut buffer);
                    revision += 1;
                    t = if t > 29.0 { 1.0 } else { t + 0.37 };
                    let at = view.draw(&chain, &buffer, t);
                    figures.draw(how, &buffer, revision, at.as_ref());
                    figures.paint(&flush, &view);
                }),
            ));
        }
        // The axes' ranges change at every run: two chains in turn (and the same with the
        // labels' sizes measured anew each time, as before they were kept, and with the 3D
        // trace through every pixel, as before it was thinned).
        for (forget, every_pixel, collinear) in [
            (false, false, false),
            (true, false, false),
            (false, true, false),
            (false, false, true),
        ] {
            let mut buffer = Trajectory::default();
            let _ = chain.sample_into(&grid, &mut buffer);
            if let (Some(view), Some(mut figures), Some(flush)) =
                (View::new(&chain, &buffer), Figures::new(sets), Flush::new())
            {
                let chains = [chain.clone(), other.clone()];
                let (mut t, mut revision) = (1.0, 0_u64);
                let how = match (forget, every_pixel, collinear) {
                    (true, _, _) => ", every label measured by plotters (before)",
                    (_, true, _) => ", the trace through every pixel (before)",
                    (_, _, true) => ", level and upright runs' vertices kept (before)",
                    _ => "",
                };
                out.push(Case::new(
                format!(
                    "slider frame, new ranges: re-sample rr-paper or rr-conventional in turn + 3D view + {shown}, axes redrawn{how}"
                ),
                None,
                Box::new(move || {
                    if forget {
                        forget_text_sizes();
                    }
                    trace_every_pixel(every_pixel);
                    keep_collinear(collinear);
                    revision += 1;
                    let c = &chains[usize::from(revision % 2 == 1)];
                    let _ = c.sample_into(&grid, &mut buffer);
                    t = if t > 29.0 { 1.0 } else { t + 0.37 };
                    let at = view.draw(c, &buffer, t);
                    figures.draw(Redraw::Layered, &buffer, revision, at.as_ref());
                    figures.paint(&flush, &view);
                    trace_every_pixel(false);
                    keep_collinear(false);
                }),
            ));
            }
        }
        // A parameter slider: l2 moves a little at every run (the chain built anew with
        // it, as the page does), so every range of r_1M, v_1M, a_1M changes.
        let mut buffer = Trajectory::default();
        let _ = chain.sample_into(&grid, &mut buffer);
        let l2 = parameter_index(&chain, "l2");
        if let (Some(view), Some(mut figures), Some(flush), Some(l2)) = (
            View::new(&chain, &buffer),
            Figures::new(sets),
            Flush::new(),
            l2,
        ) {
            let chain = chain.clone();
            let mut values = parameter_values(&chain);
            let start = values[l2];
            let (mut t, mut revision) = (1.0, 0_u64);
            out.push(Case::new(
                format!(
                    "slider frame, l2 moves: rr-paper built with the new l2, re-sampled + 3D view + {shown}, axes redrawn"
                ),
                Some(FRAME_MS),
                Box::new(move || {
                    revision += 1;
                    #[allow(clippy::cast_precision_loss)] // ok: a run counter
                    let step = (revision % 200) as f64;
                    values[l2] = start * (0.5 + step / 200.0);
                    let Ok(c) = with_parameters(&chain, &values) else {
                        return;
                    };
                    let _ = c.sample_into(&grid, &mut buffer);
                    t = if t > 29.0 { 1.0 } else { t + 0.37 };
                    let at = view.draw(&c, &buffer, t);
                    figures.draw(Redraw::Layered, &buffer, revision, at.as_ref());
                    figures.paint(&flush, &view);
                }),
            ));
        }
        // The axes alone: every chart's axes drawn anew for the ranges of the two chains in
        // turn (what a frame whose ranges all change spends on them).
        let trajectories: Vec<Trajectory> = [&chain, &other]
            .iter()
            .filter_map(|c| c.sample(&grid).ok())
            .collect();
        if let Some(figures) = Figures::new(sets) {
            let ranges: Vec<Vec<Vec<_>>> = trajectories
                .iter()
                .map(|t| sets.iter().map(|&set| figure_ranges(set, t)).collect())
                .collect();
            let mut run = 0_usize;
            out.push(Case::new(
                format!("axes alone: {shown}, new ranges at every run"),
                None,
                Box::new(move || {
                    run += 1;
                    let Some(r) = ranges.get(run % ranges.len().max(1)) else {
                        return;
                    };
                    for ((set, canvas, _), ranges) in figures.canvases.iter().zip(r) {
                        if let Some(backend) = HairlineCanvas::new(canvas) {
                            let root = backend.into_drawing_area();
                            let _ = root.fill(&plotters::style::WHITE);
                            let _ =
                                black_box(draw_axes(&root, *set, ranges, crate::i18n::english()));
                            let _ = root.present();
                        }
                    }
                    Flush.paint(figures.canvases.iter().map(|c| &c.1));
                }),
            ));
        }
        // Playing: no re-sampling; t moves by a 60 Hz frame at speed 1.
        let mut buffer = Trajectory::default();
        let _ = chain.sample_into(&grid, &mut buffer);
        if let (Some(view), Some(mut figures), Some(flush)) =
            (View::new(&chain, &buffer), Figures::new(sets), Flush::new())
        {
            let chain = chain.clone();
            let mut t = 1.0;
            out.push(Case::new(
                format!(
                    "play frame rr-paper: t + 1/60 s, 3D view + {shown}' markers over the kept curves"
                ),
                Some(FRAME_MS),
                Box::new(move || {
                    t = if t > 29.9 { 1.0 } else { t + 1.0 / 60.0 };
                    let at = view.draw(&chain, &buffer, t);
                    figures.draw(Redraw::Layered, &buffer, 0, at.as_ref());
                    figures.paint(&flush, &view);
                }),
            ));
        }
    }
    out
}

/// The `only=` part of the page's address, decoded: the bench times the cases whose name
/// contains it (all without one); one that ends with `$` names the end of the name (the
/// case "…, axes redrawn$" without "…, axes redrawn, every label measured …").
fn only() -> Option<String> {
    let search = web_sys::window()?.location().search().ok()?;
    let value = search
        .trim_start_matches('?')
        .split('&')
        .find_map(|p| p.strip_prefix("only="))?;
    js_sys::decode_uri_component(&value.replace('+', " "))
        .ok()
        .and_then(|s| s.as_string())
        .filter(|s| !s.is_empty())
}

/// Whether the page's address has the part `part` (`go=event`, `in-turn`).
fn asks(part: &str) -> bool {
    web_sys::window()
        .and_then(|w| w.location().search().ok())
        .is_some_and(|s| s.trim_start_matches('?').split('&').any(|p| p == part))
}

/// Whether the page's address asks it to wait for a `bench-go` event (`go=event`).
fn waits_for_go() -> bool {
    asks("go=event")
}

/// How many rounds the cases are timed in turn (`in-turn` in the page's address).
const ROUNDS: usize = 31;

/// Times the cases in turn, one run of each per round (`in-turn`): a slow spell of a
/// machine shared with other work then falls on every case alike, so ways of drawing
/// compare within one page run even when the machine is busy.
fn in_turn(all: &mut [Case], now: &dyn Fn() -> f64) -> Vec<Stats> {
    let mut times = vec![Vec::with_capacity(ROUNDS); all.len()];
    for _ in 0..ROUNDS {
        for (case, times) in all.iter_mut().zip(&mut times) {
            let t0 = now();
            case.run();
            times.push(now() - t0);
        }
    }
    all.iter()
        .zip(times)
        .map(|(case, mut times)| {
            times.sort_by(f64::total_cmp);
            Stats {
                name: case.name.clone(),
                median_ms: times.get(times.len() / 2).copied().unwrap_or(f64::NAN),
                min_ms: times.first().copied().unwrap_or(f64::NAN),
                runs: times.len(),
                goal_ms: case.goal_ms,
            }
        })
        .collect()
}

crate::ui::lazy::lazy_part!(
    /// The bench page (its module with the `split` feature: no page but this one runs it).
    fn bench_part -> fn() = mount_bench;
);

fn mount_bench() {
    leptos::mount::mount_to_body(BenchPage);
}

/// Mounts the bench page once its part is there, then calls `then`; says so in the
/// document if the part cannot be fetched.
pub fn mount(then: fn()) {
    // Not leptos' spawn_local: its executor is set up by the mount, which comes after.
    wasm_bindgen_futures::spawn_local(async move {
        match bench_part().await {
            Ok(mount) => {
                mount();
                then();
            }
            Err(_) => {
                if let Some(body) = web_sys::window()
                    .and_then(|w| w.document())
                    .and_then(|d| d.body())
                {
                    body.set_text_content(Some("The bench page could not be fetched."));
                }
            }
        }
    });
}

/// Runs every case once the page is shown, then lists the medians against the goals.
#[component]
pub fn BenchPage() -> impl IntoView {
    let results = RwSignal::new(None::<Vec<Stats>>);
    let ready = RwSignal::new(false);
    // Let the "running" text paint before the (blocking) runs.
    set_timeout(
        move || {
            let mut all = cases();
            all.extend(frame_cases());
            if let Some(only) = only() {
                match only.strip_suffix('$') {
                    Some(end) => all.retain(|c| c.name.ends_with(end)),
                    None => all.retain(|c| c.name.contains(&only)),
                }
            }
            // Every case run in turn for a while first: V8 runs a new module's code
            // unoptimised until it finds it hot, so the first case timed would pay for it
            // (the same case took 2-4 times as long first as after four others).
            let performance = web_sys::window().and_then(|w| w.performance());
            let now = move || performance.as_ref().map_or(0.0, web_sys::Performance::now);
            let warm_until = now() + WARM_UP_MS;
            while !all.is_empty() && now() < warm_until {
                for case in &mut all {
                    case.run();
                }
            }
            let run = move || {
                let mut all = all;
                let performance = web_sys::window().and_then(|w| w.performance());
                let now = move || performance.as_ref().map_or(0.0, web_sys::Performance::now);
                let stats = if asks("in-turn") {
                    in_turn(&mut all, &now)
                } else {
                    all.iter_mut()
                        .map(|case| measure(case, &now, 15, 1000.0))
                        .collect()
                };
                results.set(Some(stats));
            };
            match web_sys::window().filter(|_| waits_for_go()) {
                // The cases made and warm, the page says "Ready." and times them at the `bench-go`
                // event (for `bench-browser.mjs --cpu`, which reads the CPU time around).
                Some(window) => {
                    let go = wasm_bindgen::closure::Closure::once_into_js(move || {
                        set_timeout(run, std::time::Duration::ZERO);
                    });
                    let _ = window.add_event_listener_with_callback("bench-go", go.unchecked_ref());
                    ready.set(true);
                }
                None => run(),
            }
        },
        std::time::Duration::from_millis(50),
    );
    let rows = move || {
        results.get().map(|all| {
            all.into_iter()
                .map(|s| {
                    let verdict = match s.goal_ms {
                        Some(g) if s.median_ms <= g => format!("≤ {g} ms ✓"),
                        Some(g) => format!("≤ {g} ms ✗"),
                        None => String::new(),
                    };
                    view! {
                        <tr>
                            <td>{s.name.clone()}</td>
                            <td>{format!("{:.3}", s.median_ms)}</td>
                            <td>{format!("{:.3}", s.min_ms)}</td>
                            <td>{s.runs}</td>
                            <td>{verdict}</td>
                        </tr>
                    }
                })
                .collect_view()
        })
    };
    let json = move || {
        results
            .get()
            .map(|all| serde_json::to_string_pretty(&all).unwrap_or_default())
    };
    view! {
        <main>
            <h1>"Chainlab bench"</h1>
            <p id="bench-state">
                {move || match (results.with(Option::is_some), ready.get()) {
                    (true, _) => "Done.",
                    (false, true) => "Ready.",
                    (false, false) => "Running…",
                }}
            </p>
            <table class="bench">
                <thead>
                    <tr><th>"case"</th><th>"median [ms]"</th><th>"min [ms]"</th><th>"runs"</th><th>"goal"</th></tr>
                </thead>
                <tbody>{rows}</tbody>
            </table>
            <pre id="bench-json">{json}</pre>
        </main>
    }
}
