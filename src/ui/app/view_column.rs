//! The page's second column: the player and time, the 3D view, the figures, and the
//! joint and parameter sliders; on a narrow screen it folds away.

use leptos::prelude::*;

use super::super::language::tr;
use super::super::page::{sliders_allowed, EmbedParts};
use super::super::{JointSliders, ParameterSliders, Plots, Scene, TimeControl};
use super::model::Page;

/// The view, with its heading that folds it.
#[component]
pub fn ViewColumn(
    /// The page's model.
    page: Page,
    /// The parts shown (the embed's host may leave out the joints and the figure picker).
    parts: EmbedParts,
) -> impl IntoView {
    let view_open = page.view_open;
    view! {
        <section class="app-view" aria-labelledby="view-heading">
            <h2 class="view-heading">
                <button
                    type="button"
                    id="view-heading"
                    class="view-toggle"
                    data-testid="view-toggle"
                    aria-expanded=move || view_open.get().to_string()
                    aria-controls="view-body"
                    on:click=move |_| view_open.update(|o| *o = !*o)
                >
                    {tr("layout.view.heading")}
                </button>
            </h2>
            <div id="view-body" class="view-body" class:collapsed=move || !view_open.get()>
                <ViewParts page=page parts=parts/>
            </div>
        </section>
    }
}

/// The view's parts for the chain shown, made again when it changes.
#[component]
fn ViewParts(
    /// The page's model.
    page: Page,
    /// The parts shown.
    parts: EmbedParts,
) -> impl IntoView {
    let motion = page.motion;
    let shown = page.shown;
    let answer = page.reported.drawn_answer;
    move || {
        shown.loaded().map(|chain| {
            let sliders = shown
                .exercise
                .with_untracked(|ex| sliders_allowed(ex.as_deref().map(|ex| &ex.file)));
            view! {
                <TimeControl bounds=motion.bounds_or_model() text=motion.t_text status=motion.t_input t=motion.t playing=motion.playing/>
                <Scene chain=chain.clone() sampled=motion.sampled pose=motion.pose() t=motion.t answer=answer/>
                <Plots chain=chain.clone() sampled=motion.sampled at=motion.instant() figures=motion.figures picker=parts.figures student=answer.curve withheld=Signal::from(page.reported.disclosure)/>
                {parts.joints.then(|| view! { <JointSliders chain=chain.clone() t=motion.t manual=motion.manual playing=motion.playing/> })}
                {(parts.joints && sliders).then(|| view! { <ParameterSliders chain=chain values=motion.parameters/> })}
            }
        })
    }
}
