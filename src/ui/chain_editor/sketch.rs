//! A live sketch of the last valid chain: its frames as x/y/z triads, the links and M at
//! the grid's first instant, with M's path faint behind, drawn by the 3D view's
//! [`draw_scene`] on a small canvas.

use crate::ui::canvas::canvas_2d;
use leptos::html::Canvas;
use leptos::prelude::*;

use super::super::language::{tr, I18n};
use crate::kinematics::{Chain, TimeGrid, Trajectory};
use crate::scene::{Bounds, Camera, Pose, StandardView};
use crate::ui::{draw_scene, SCENE_SIZE};

/// How much closer than the 3D view's the sketch's camera is.
const ZOOM: f64 = 1.4;

/// How many instants of M's path the sketch draws.
const SAMPLES: usize = 240;

/// What the sketch shows, from the chain: M's path on a coarse grid, the pose at t0 and
/// the box the camera fits.
fn sketch_of(chain: &Chain) -> (Trajectory, Option<Pose>, Bounds, f64) {
    let (t0, _, t1) = chain.grid().bounds();
    let coarse = if t1 > t0 {
        TimeGrid::new(t0, (t1 - t0) / (SAMPLES - 1) as f64, t1).unwrap_or(TimeGrid::single(t0))
    } else {
        TimeGrid::single(t0)
    };
    let trajectory = chain.sample(&coarse).unwrap_or_default();
    let pose = chain.evaluate(t0).ok().map(|k| Pose::from_kinematics(&k));
    let bounds = Bounds::of_motion(chain, &trajectory, 16);
    (trajectory, pose, bounds, t0)
}

/// The sketch of `chain` (the last valid one; `stale` when the draft now has problems).
#[component]
pub(super) fn Sketch(
    /// The last chain the draft built, if any.
    #[prop(into)]
    chain: Signal<Option<Chain>>,
    /// Whether the draft has problems now (the sketch is then of an earlier version).
    #[prop(into)]
    stale: Signal<bool>,
) -> impl IntoView {
    let i18n = I18n::get();
    let canvas = NodeRef::<Canvas>::new();
    Effect::new(move |_| {
        let chain = chain.get();
        let Some((element, ctx)) = canvas_2d(canvas) else {
            return;
        };
        let Some(chain) = chain else {
            ctx.set_fill_style_str("#ffffff");
            let (w, h) = SCENE_SIZE;
            ctx.fill_rect(0.0, 0.0, f64::from(w), f64::from(h));
            let _ = element.set_attribute("data-frames", "0");
            let _ = element.remove_attribute("data-m");
            return;
        };
        let (trajectory, pose, bounds, t0) = sketch_of(&chain);
        // Closer than the 3D view: the sketch is small.
        let mut camera = Camera::new(StandardView::Perspective, &bounds);
        camera.zoom_by(ZOOM);
        let names: Vec<String> = (1..=chain.members()).map(|k| k.to_string()).collect();
        draw_scene(
            &ctx,
            &camera,
            &bounds,
            &trajectory,
            pose.as_ref(),
            t0,
            &names,
        );
        let frames = pose.as_ref().map_or(0, |p| p.frames.len());
        let _ = element.set_attribute("data-frames", &frames.to_string());
        match pose {
            Some(p) => {
                let m = format!("{:.6},{:.6},{:.6}", p.point.x, p.point.y, p.point.z);
                let _ = element.set_attribute("data-m", &m);
            }
            None => {
                let _ = element.remove_attribute("data-m");
            }
        }
    });
    let (w, h) = SCENE_SIZE;
    let caption = move || {
        let cat = i18n.cat();
        match (chain.with(Option::is_some), stale.get()) {
            (false, _) => cat.text("editor.sketch.none"),
            (true, true) => cat.text("editor.sketch.stale"),
            (true, false) => cat.text("editor.sketch.valid"),
        }
    };
    view! {
        <figure class="ce-sketch">
            <canvas
                node_ref=canvas
                data-testid="ce-sketch"
                width=w
                height=h
                role="img"
                aria-label=tr("editor.sketch.label")
            ></canvas>
            <figcaption data-testid="ce-sketch-caption">{caption}</figcaption>
        </figure>
    }
}
