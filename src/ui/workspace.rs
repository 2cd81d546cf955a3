//! The workspace figure (the paper's "effector handling space"): computed in chunks between
//! frames, with a progress bar and a Cancel button, drawn by [`crate::plot::draw_workspace`].

use leptos::html::Canvas;
use leptos::prelude::*;
use plotters::prelude::IntoDrawingArea;
use plotters_canvas::CanvasBackend;

use super::download::{download_text, download_url};
use crate::kinematics::Chain;
use crate::plot::{draw_workspace, svg_workspace, WORKSPACE_SIZE};
use crate::scene::{Progress, Workspace, MAX_POINTS};

/// Lattice points per call of [`Workspace::next_chunk`].
const CHUNK: usize = 2_000;
/// How long one slice of work may run before the page gets the thread back, ms.
const SLICE_MS: f64 = 12.0;
/// How often the figure is redrawn while the workspace grows, ms.
const REDRAW_MS: f64 = 300.0;

fn now_ms() -> f64 {
    window().performance().map_or(0.0, |p| p.now())
}

/// The signals one computation reads and writes (all `Copy`).
#[derive(Clone, Copy)]
struct Job {
    canvas: NodeRef<Canvas>,
    work: StoredValue<Option<Workspace>>,
    progress: RwSignal<Option<Progress>>,
    running: RwSignal<bool>,
    /// Bumped at each start and cancel, so that an old slice still waiting ends.
    run: StoredValue<u32>,
    problem: RwSignal<Option<String>>,
}

impl Job {
    fn bump(self) -> Option<u32> {
        self.run.try_update_value(|r| {
            *r = r.wrapping_add(1);
            *r
        })
    }

    fn draw(self) {
        let Some(element) = self.canvas.get_untracked() else {
            return;
        };
        let Some(backend) = CanvasBackend::with_canvas_object(element.clone()) else {
            self.problem
                .set(Some("this browser cannot draw on a canvas".into()));
            return;
        };
        let root = backend.into_drawing_area();
        let drawn = self
            .work
            .with_value(|w| w.as_ref().map(|w| draw_workspace(&root, w.points())));
        match drawn {
            Some(Ok(layout)) => {
                let json = serde_json::to_string(&layout).unwrap_or_default();
                let _ = element.set_attribute("data-layout", &json);
            }
            Some(Err(e)) => {
                let _ = element.remove_attribute("data-layout");
                self.problem.set(Some(e.to_string()));
            }
            None => {}
        }
    }

    /// One slice of run `id`: chunks until [`SLICE_MS`] have passed, then the next slice
    /// after the browser has had its turn (a zero `setTimeout`).
    fn slice(self, id: u32, last_draw: f64) {
        set_timeout(
            move || {
                if self.run.try_get_value() != Some(id) {
                    return;
                }
                let start = now_ms();
                let mut progress = None;
                while now_ms() - start < SLICE_MS {
                    progress = self
                        .work
                        .try_update_value(|w| w.as_mut().map(|w| w.next_chunk(CHUNK)))
                        .flatten();
                    if progress.is_none_or(|p| p.is_done()) {
                        break;
                    }
                }
                let Some(p) = progress else {
                    let _ = self.running.try_set(false);
                    return;
                };
                let _ = self.progress.try_set(Some(p));
                let now = now_ms();
                let redraw = p.is_done() || now - last_draw >= REDRAW_MS;
                if redraw {
                    self.draw();
                }
                if p.is_done() {
                    let _ = self.running.try_set(false);
                } else {
                    self.slice(id, if redraw { now } else { last_draw });
                }
            },
            std::time::Duration::ZERO,
        );
    }
}

fn thousands(n: usize) -> String {
    let s = n.to_string();
    let mut out = String::new();
    for (i, c) in s.chars().enumerate() {
        if i > 0 && (s.len() - i).is_multiple_of(3) {
            out.push(',');
        }
        out.push(c);
    }
    out
}

/// The workspace of the chain: "Compute" samples every joint over its range (at most
/// [`MAX_POINTS`] lattice points) in slices of about 12 ms between frames, redrawing the
/// figure as it grows; "Cancel" stops it and keeps what was computed. The canvas is
/// `#canvas-workspace`; after each drawing it carries `data-layout` like the other figures.
#[component]
pub fn WorkspaceView(
    /// The chain (its joints' ranges and its name, for the exported files).
    chain: Chain,
) -> impl IntoView {
    let model = chain.spec().name.clone();
    let lattice = Workspace::new(&chain, MAX_POINTS);
    let steps = lattice
        .lattice()
        .iter()
        .map(|l| l.steps.to_string())
        .collect::<Vec<_>>()
        .join(" × ");
    let ranges = chain
        .joints()
        .iter()
        .zip(lattice.lattice())
        .map(|(j, l)| {
            let unit = if j.unit.is_angle() { "rad" } else { "m" };
            format!(
                "{} {:.3}..{:.3} {unit}{}",
                j.name,
                l.min,
                l.max,
                if l.from_chain { "" } else { " (its motion)" }
            )
        })
        .collect::<Vec<_>>()
        .join(", ");
    let total = lattice.progress().total;
    let note = format!(
        "Every position of M as each joint runs over its range ({ranges}), on a lattice of \
         {steps} = {} points; a joint that does not move M gets one step.",
        thousands(total)
    );
    let job = Job {
        canvas: NodeRef::new(),
        work: StoredValue::new(None),
        progress: RwSignal::new(None),
        running: RwSignal::new(false),
        run: StoredValue::new(0),
        problem: RwSignal::new(None),
    };
    let compute = move |_| {
        let Some(id) = job.bump() else {
            return;
        };
        job.problem.set(None);
        job.work.set_value(Some(Workspace::new(&chain, MAX_POINTS)));
        job.progress.set(Some(Progress { done: 0, total }));
        job.running.set(true);
        job.slice(id, now_ms());
    };
    let cancel = move |_| {
        let _ = job.bump();
        job.running.set(false);
        job.draw();
    };
    let status = move || match (job.progress.get(), job.running.get()) {
        (None, _) => "Not computed yet.".to_string(),
        (Some(p), true) => format!(
            "Computing: {} of {} points ({:.0} %).",
            thousands(p.done),
            thousands(p.total),
            100.0 * p.fraction()
        ),
        (Some(p), false) if p.is_done() => format!("Done: {} points.", thousands(p.total)),
        (Some(p), false) => format!(
            "Cancelled at {} of {} points ({:.0} %).",
            thousands(p.done),
            thousands(p.total),
            100.0 * p.fraction()
        ),
    };
    let svg_name = format!("{model}-workspace.svg");
    let save_svg = move |_| {
        let outcome = job
            .work
            .with_value(|w| w.as_ref().map(|w| svg_workspace(w.points())))
            .unwrap_or(Err(crate::plot::PlotError::NoSamples))
            .map_err(|e| e.to_string())
            .and_then(|svg| download_text(&svg_name, "image/svg+xml", &svg));
        job.problem.set(
            outcome
                .err()
                .map(|e| format!("The SVG cannot be saved: {e}")),
        );
    };
    let png_name = format!("{model}-workspace.png");
    let save_png = move |_| {
        let outcome = match job.canvas.get_untracked() {
            Some(c) => c
                .to_data_url()
                .map_err(|_| "the canvas cannot be read".to_string())
                .and_then(|url| download_url(&png_name, &url)),
            None => Err("the figure is not on the page".to_string()),
        };
        job.problem.set(
            outcome
                .err()
                .map(|e| format!("The PNG cannot be saved: {e}")),
        );
    };
    let (width, height) = WORKSPACE_SIZE;
    view! {
        <section class="workspace">
            <h2>"Workspace"</h2>
            <p class="grid-note">
                "The effector handling space (the paper's conclusion): the reachable positions of M, "
                "in 3D and in the projections x-y, x-z, y-z. "
                {note}
            </p>
            <p>
                <button
                    type="button"
                    data-testid="workspace-compute"
                    prop:disabled=move || job.running.get()
                    on:click=compute
                >
                    "Compute the workspace"
                </button>
                " "
                <button
                    type="button"
                    data-testid="workspace-cancel"
                    prop:disabled=move || !job.running.get()
                    on:click=cancel
                >
                    "Cancel"
                </button>
                " "
                <progress
                    data-testid="workspace-progress"
                    max="1"
                    prop:value=move || job.progress.get().map_or(0.0, |p| p.fraction())
                ></progress>
                " "
                <span role="status" data-testid="workspace-status">{status}</span>
            </p>
            <figure class="figure" data-testid="figure-workspace">
                <canvas
                    node_ref=job.canvas
                    id="canvas-workspace"
                    data-testid="canvas-workspace"
                    width=width
                    height=height
                    role="img"
                    aria-label="The workspace of M: in 3D and its projections x-y, x-z, y-z"
                ></canvas>
                <figcaption>
                    <strong>"Workspace"</strong>
                    " The reachable positions of M, one dot per pixel. "
                    <button type="button" data-testid="svg-workspace" on:click=save_svg>"SVG"</button>
                    " "
                    <button type="button" data-testid="png-workspace" on:click=save_png>"PNG"</button>
                </figcaption>
                {move || {
                    job.problem
                        .get()
                        .map(|p| view! { <p class="error" role="alert">{p}</p> })
                }}
            </figure>
        </section>
    }
}
