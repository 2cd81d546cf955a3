//! The bench page, `index.html?bench`: times [`crate::bench::cases`] in the browser with
//! `performance.now()`, with the frame cases of "moving a slider" on offscreen canvases, and
//! shows the results, as a table and as JSON in
//! `<pre id="bench-json">` for `scripts/bench-browser.mjs` to read.

use std::hint::black_box;

use leptos::prelude::*;
use plotters::prelude::IntoDrawingArea;
use plotters_canvas::CanvasBackend;
use wasm_bindgen::JsCast;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

use crate::bench::{cases, measure, Case, Stats};
use crate::kinematics::{TimeGrid, Trajectory};
use crate::model::load_builtin;
use crate::plot::{draw_figure_thinned, FigureSet, Instant, Thinning};
use crate::scene::{Bounds, Camera, Pose, StandardView};
use crate::ui::{draw_scene, SCENE_SIZE};

/// The frame budget of one animation frame at 60 Hz, ms.
const FRAME_MS: f64 = 16.0;

/// A canvas of `(width, height)`, not on the page (the same drawing code runs on it).
fn offscreen_canvas((width, height): (u32, u32)) -> Option<HtmlCanvasElement> {
    let canvas: HtmlCanvasElement = document().create_element("canvas").ok()?.dyn_into().ok()?;
    canvas.set_width(width);
    canvas.set_height(height);
    Some(canvas)
}

/// "Moving a slider" on the paper's R-R: re-sample the 29,001-sample trajectory
/// (1:0.001:30, reused buffers), then redraw the 3D view and the figures shown, by the
/// page's own drawing code on canvases of the page's sizes; each run moves t by 0.37 s.
/// With Fig. 4 (shown by default) and with all six figures, each thinned per pixel (as
/// the page draws) and undecimated (all 29,001 points, to compare).
fn frame_cases() -> Vec<Case> {
    let mut out = Vec::new();
    let (Ok(chain), Ok(grid)) = (load_builtin("rr-paper"), TimeGrid::new(1.0, 0.001, 30.0)) else {
        return out;
    };
    for (figures, shown) in [
        (vec![FigureSet::Fig4], "Fig. 4 (the default)"),
        (FigureSet::ALL.to_vec(), "all six figures"),
    ] {
        for thinning in [Thinning::PerPixel, Thinning::None] {
            let Some(ctx) = offscreen_canvas(SCENE_SIZE)
                .and_then(|c| c.get_context("2d").ok().flatten())
                .and_then(|c| c.dyn_into::<CanvasRenderingContext2d>().ok())
            else {
                continue;
            };
            let canvases: Option<Vec<HtmlCanvasElement>> =
                figures.iter().map(|f| offscreen_canvas(f.size())).collect();
            let Some(canvases) = canvases else {
                continue;
            };
            let mut buffer = Trajectory::default();
            let _ = chain.sample_into(&grid, &mut buffer);
            let bounds = Bounds::of_motion(&chain, &buffer, 64);
            let camera = Camera::new(StandardView::Perspective, &bounds);
            let names: Vec<String> = (1..=chain.members()).map(|k| k.to_string()).collect();
            let chain = chain.clone();
            let figures = figures.clone();
            let mut t = 1.0;
            let how = match thinning {
                Thinning::PerPixel => "thinned per pixel",
                Thinning::None => "undecimated, all 29,001 points",
            };
            out.push(Case::new(
                format!("slider frame rr-paper: re-sample 29,001 + 3D view + {shown}, {how}"),
                (thinning == Thinning::PerPixel).then_some(FRAME_MS),
                Box::new(move || {
                    let _ = chain.sample_into(&grid, &mut buffer);
                    t = if t > 29.0 { 1.0 } else { t + 0.37 };
                    let k = chain.evaluate(t).ok();
                    let pose = k.as_ref().map(Pose::from_kinematics);
                    let at = k.as_ref().map(|k| Instant {
                        t: k.t,
                        point: k.end,
                    });
                    draw_scene(&ctx, &camera, &bounds, &buffer, pose.as_ref(), t, &names);
                    for (set, canvas) in figures.iter().zip(&canvases) {
                        if let Some(backend) = CanvasBackend::with_canvas_object(canvas.clone()) {
                            let root = backend.into_drawing_area();
                            let _ = black_box(draw_figure_thinned(
                                &root,
                                *set,
                                &buffer,
                                at.as_ref(),
                                thinning,
                            ));
                        }
                    }
                }),
            ));
        }
    }
    out
}

/// Runs every case once the page is shown, then lists the medians against the goals.
#[component]
pub fn BenchPage() -> impl IntoView {
    let results = RwSignal::new(None::<Vec<Stats>>);
    // Let the "running" text paint before the (blocking) runs.
    set_timeout(
        move || {
            let performance = web_sys::window().and_then(|w| w.performance());
            let now = move || performance.as_ref().map_or(0.0, web_sys::Performance::now);
            let mut all = cases();
            all.extend(frame_cases());
            let stats = all
                .iter_mut()
                .map(|case| measure(case, &now, 15, 1000.0))
                .collect();
            results.set(Some(stats));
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
            <p>{move || if results.with(Option::is_some) { "Done." } else { "Running…" }}</p>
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
