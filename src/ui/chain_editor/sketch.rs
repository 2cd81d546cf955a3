//! A live sketch of the last valid chain: its frames as x/y/z triads, the links and M at
//! the grid's first instant, with M's path faint behind ([`crate::scene::Sketch`]), drawn
//! as the exercise's figure is, by the 3D view's drawing, on a small canvas.

use crate::ui::canvas::{canvas_2d, ImageCanvas};
use leptos::html::Canvas;
use leptos::prelude::*;

use super::super::language::{tr, I18n};
use crate::kinematics::Chain;
use crate::scene::{Camera, Sketch, StandardView};
use crate::ui::exercise_figure::draw_sketch;
use crate::ui::SCENE_SIZE;

/// How much closer than the 3D view's the sketch's camera is.
const ZOOM: f64 = 1.4;

/// How many instants of M's path the sketch draws.
const SAMPLES: usize = 240;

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
        let sketch = Sketch::of(&chain, SAMPLES);
        // Closer than the 3D view: the sketch is small.
        let mut camera = Camera::new(StandardView::Perspective, &sketch.bounds);
        camera.zoom_by(ZOOM);
        draw_sketch(&ctx, &camera, &sketch, chain.members());
        let frames = sketch.pose.as_ref().map_or(0, |p| p.frames.len());
        let _ = element.set_attribute("data-frames", &frames.to_string());
        match sketch.pose {
            Some(p) => {
                let m = format!("{:.6},{:.6},{:.6}", p.point.x, p.point.y, p.point.z);
                let _ = element.set_attribute("data-m", &m);
            }
            None => {
                let _ = element.remove_attribute("data-m");
            }
        }
    });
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
            <ImageCanvas canvas=canvas testid="ce-sketch" size=SCENE_SIZE label=tr("editor.sketch.label")/>
            <figcaption data-testid="ce-sketch-caption">{caption}</figcaption>
        </figure>
    }
}
