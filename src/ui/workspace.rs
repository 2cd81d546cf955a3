//! The workspace figure (the paper's "effector handling space"): computed in chunks between
//! frames, with a progress bar and a Cancel button, drawn by [`crate::plot::draw_workspace`].

use leptos::html::Canvas;
use leptos::prelude::*;
use plotters::prelude::IntoDrawingArea;
use plotters_canvas::CanvasBackend;

use super::canvas::ImageCanvas;
use super::download::download_text;
use super::format::{decimals_in, integer_in};
use super::language::{tr, I18n};
use super::plots::{save_png, FigureProblem, SaveProblem};
use crate::i18n::{Language, UserMessage};
use crate::kinematics::Chain;
use crate::plot::{draw_workspace, svg_workspace, PlotError, WORKSPACE_SIZE};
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
    problem: RwSignal<Option<FigureProblem>>,
    /// The page's language (the figure's titles follow it).
    language: Signal<Language>,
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
                .set(Some(FigureProblem::Draw(PlotError::NoContext)));
            return;
        };
        let root = backend.into_drawing_area();
        let cat = crate::i18n::catalogue(self.language.get_untracked());
        let drawn = self
            .work
            .with_value(|w| w.as_ref().map(|w| draw_workspace(&root, w.points(), cat)));
        match drawn {
            Some(Ok(layout)) => {
                let json = serde_json::to_string(&layout).unwrap_or_default();
                let _ = element.set_attribute("data-layout", &json);
            }
            Some(Err(e)) => {
                let _ = element.remove_attribute("data-layout");
                self.problem.set(Some(FigureProblem::Draw(e)));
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

/// The workspace of the chain: "Compute" samples every joint over its range (at most
/// [`MAX_POINTS`] lattice points) in slices of about 12 ms between frames, redrawing the
/// figure as it grows; "Cancel" stops it and keeps what was computed. The canvas is
/// `#canvas-workspace`; after each drawing it carries `data-layout` like the other figures.
#[component]
pub fn WorkspaceView(
    /// The chain (its joints' ranges and its name, for the exported files).
    chain: Chain,
) -> impl IntoView {
    let i18n = I18n::get();
    let model = chain.spec().name.clone();
    let lattice = Workspace::new(&chain, MAX_POINTS);
    let steps = lattice
        .lattice()
        .iter()
        .map(|l| l.steps.to_string())
        .collect::<Vec<_>>()
        .join(" × ");
    let joints = chain
        .joints()
        .iter()
        .zip(lattice.lattice())
        .map(|(j, l)| {
            let unit = if j.unit.is_angle() { "rad" } else { "m" };
            (j.name.clone(), l.min, l.max, unit, l.from_chain)
        })
        .collect::<Vec<_>>();
    let total = lattice.progress().total;
    let note = move || {
        let cat = i18n.cat();
        let ranges = joints
            .iter()
            .map(|(name, min, max, unit, from_chain)| {
                let l = i18n.language();
                let (min, max) = (decimals_in(*min, 3, l), decimals_in(*max, 3, l));
                let range = &format!("{name} {min}..{max} {unit}");
                if *from_chain {
                    range.clone()
                } else {
                    cat.fill("figures.workspace.its_motion", &[("range", range)])
                }
            })
            .collect::<Vec<_>>()
            .join(&format!("{} ", i18n.language().list_separator()));
        let total = integer_in(total, i18n.language());
        let args = [
            ("ranges", ranges.as_str()),
            ("steps", &steps),
            ("total", &total),
        ];
        cat.fill("figures.workspace.note", &args)
    };
    let job = Job {
        canvas: NodeRef::new(),
        work: StoredValue::new(None),
        progress: RwSignal::new(None),
        running: RwSignal::new(false),
        run: StoredValue::new(0),
        problem: RwSignal::new(None),
        language: Signal::derive(move || i18n.language()),
    };
    // The figure's titles follow the language: what was computed is drawn again.
    Effect::new(move |old: Option<Language>| {
        let language = i18n.language();
        if old.is_some_and(|o| o != language) && !job.running.get_untracked() {
            job.draw();
        }
        language
    });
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
    let status = move || {
        let cat = i18n.cat();
        let Some(p) = job.progress.get() else {
            return cat.text("figures.workspace.not_computed").to_string();
        };
        let l = i18n.language();
        let (done, total) = (integer_in(p.done, l), integer_in(p.total, l));
        let percent = format!("{:.0}", 100.0 * p.fraction());
        let args = [
            ("done", done.as_str()),
            ("total", &total),
            ("percent", &percent),
        ];
        if job.running.get() {
            cat.fill("figures.workspace.computing", &args)
        } else if p.is_done() {
            cat.fill("figures.workspace.done", &args)
        } else {
            cat.fill("figures.workspace.cancelled", &args)
        }
    };
    let svg_name = format!("{model}-workspace.svg");
    let save_svg = move |_| {
        let cat = untrack(|| i18n.cat());
        let outcome = job
            .work
            .with_value(|w| w.as_ref().map(|w| svg_workspace(w.points(), cat)))
            .unwrap_or(Err(PlotError::NoSamples))
            .map_err(SaveProblem::Plot)
            .and_then(|svg| {
                download_text(&svg_name, "image/svg+xml", &svg).map_err(SaveProblem::Browser)
            });
        job.problem.set(outcome.err().map(FigureProblem::Svg));
    };
    let png_name = format!("{model}-workspace.png");
    let save_png = move |_| {
        let outcome = save_png(job.canvas.get_untracked(), &png_name);
        job.problem.set(outcome.err().map(FigureProblem::Png));
    };
    view! {
        <section class="workspace">
            <h2>{tr("figures.workspace.heading")}</h2>
            <p class="grid-note">
                {tr("figures.workspace.intro")}
                {note}
            </p>
            <p>
                <button
                    type="button"
                    data-testid="workspace-compute"
                    prop:disabled=move || job.running.get()
                    on:click=compute
                >
                    {tr("figures.workspace.compute")}
                </button>
                " "
                <button
                    type="button"
                    data-testid="workspace-cancel"
                    prop:disabled=move || !job.running.get()
                    on:click=cancel
                >
                    {tr("figures.workspace.cancel")}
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
                <ImageCanvas canvas=job.canvas testid="canvas-workspace" size=WORKSPACE_SIZE label=tr("figures.workspace.label") {..} id="canvas-workspace"/>
                <figcaption>
                    <strong>{tr("figures.workspace.heading")}</strong>
                    " "
                    {tr("figures.workspace.caption")}
                    " "
                    <button type="button" data-testid="svg-workspace" on:click=save_svg>{tr("figures.svg")}</button>
                    " "
                    <button type="button" data-testid="png-workspace" on:click=save_png>{tr("figures.png")}</button>
                </figcaption>
                {move || {
                    job.problem
                        .get()
                        .map(|p| view! { <p class="error" role="alert">{p.message().render(i18n.cat())}</p> })
                }}
            </figure>
        </section>
    }
}

/// The workspace panel (a part loaded when first shown, [`super::lazy`]): the view of the
/// page's chain, made again when the chain changes.
fn workspace_panel(chain: Signal<Option<Chain>>) -> AnyView {
    view! { {move || chain.get().map(|c| view! { <WorkspaceView chain=c/> })} }.into_any()
}

super::lazy::lazy_part!(
    /// Loads the workspace panel's code.
    pub fn workspace_part -> super::lazy::Make<Signal<Option<Chain>>> = workspace_panel;
);
