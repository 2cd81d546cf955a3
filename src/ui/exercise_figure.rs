//! The exercise's figure ("Fig. 1" of its statement): the exercise's chain at the first
//! instant of its time grid, drawn as the 3D view draws it, with its frames labelled as
//! the paper's figures (x1, y1, z1, x2, …), M and its path; seen from above when the chain
//! moves in the x-y plane, as the paper draws the R-R.

use crate::ui::canvas::{canvas_2d, ImageCanvas};
use leptos::html::Canvas;
use leptos::prelude::*;

use super::format::shortest_in;
use super::language::I18n;
use super::{draw_scene, SCENE_SIZE};
use crate::kinematics::Chain;
use crate::scene::{Camera, Pose, Sketch, StandardView};

/// How many instants of M's path the figure draws.
const SAMPLES: usize = 240;

/// Whether the pose lies in a plane z = const with every z axis along ±z.
fn in_xy_plane(pose: &Pose) -> bool {
    let z0 = pose.point.z;
    pose.frames.iter().all(|f| {
        (f.origin.z - z0).abs() < 1e-9 && f.axes[2].x.abs() < 1e-9 && f.axes[2].y.abs() < 1e-9
    })
}

/// Draws `sketch` of a chain of `members` members onto `ctx` as the 3D view draws it,
/// seen by `camera`, its frames numbered 1, 2, … (the exercise's figure, the chain
/// editor's sketch).
pub(crate) fn draw_sketch(
    ctx: &web_sys::CanvasRenderingContext2d,
    camera: &Camera,
    sketch: &Sketch,
    members: usize,
) {
    let names: Vec<String> = (1..=members).map(|k| k.to_string()).collect();
    draw_scene(
        ctx,
        camera,
        &sketch.bounds,
        &sketch.trajectory,
        sketch.pose.as_ref(),
        sketch.t0,
        &names,
    );
}

/// The figure of `chain`, numbered `Fig. 1`.
#[component]
pub fn ExerciseFigure(
    /// The exercise's chain (its parameters and motion as the exercise gives them).
    chain: Chain,
) -> impl IntoView {
    let i18n = I18n::get();
    let canvas = NodeRef::<Canvas>::new();
    let (t0, _, _) = chain.grid().bounds();
    let pose = chain.evaluate(t0).ok().map(|k| Pose::from_kinematics(&k));
    let planar = pose.as_ref().is_some_and(in_xy_plane);
    let frames = pose.as_ref().map_or(0, |p| p.frames.len());
    let drawn = StoredValue::new(chain.clone());
    // Behind its name: drawn after the page's first screen, or when opened before then.
    let wanted = RwSignal::new(false);
    match super::app::Start::get() {
        Some(start) => start.later(super::app::Step::Panel, move || {
            wanted.try_set(true);
        }),
        None => wanted.set(true),
    }
    Effect::new(move |_| {
        if !wanted.get() {
            return;
        }
        let Some((element, ctx)) = canvas_2d(canvas) else {
            return;
        };
        drawn.with_value(|chain| {
            let sketch = Sketch::of(chain, SAMPLES);
            let view = if planar {
                StandardView::Top
            } else {
                StandardView::Perspective
            };
            let camera = Camera::new(view, &sketch.bounds);
            draw_sketch(&ctx, &camera, &sketch, chain.members());
        });
        let _ = element.set_attribute("data-frames", &frames.to_string());
        let _ = element.set_attribute("data-view", if planar { "top" } else { "perspective" });
    });
    let title = chain.spec().name.clone();
    let caption = move || {
        let cat = i18n.cat();
        let t = shortest_in(t0, i18n.language());
        let args = [("name", title.as_str()), ("t", &t)];
        if planar {
            cat.fill("author.figure.caption_top", &args)
        } else {
            cat.fill("author.figure.caption", &args)
        }
    };
    // Behind its name, so that the statement's reader opens it and the workbench's grid
    // stays on a laptop's first screen beside the view (which shows the same chain moving).
    view! {
        <details class="ex-figure-box" data-testid="ex-figure-box" on:toggle=move |_| {
            if !wanted.get_untracked() {
                wanted.set(true);
            }
        }>
        <summary>{move || i18n.cat().text("author.figure.label")}</summary>
        <figure class="ex-figure" data-testid="ex-figure" id="fig-1">
            <ImageCanvas canvas=canvas testid="ex-figure-canvas" size=SCENE_SIZE label=move || i18n.cat().text("author.figure.label")/>
            <figcaption data-testid="ex-figure-caption">{caption}</figcaption>
        </figure>
        </details>
    }
}
