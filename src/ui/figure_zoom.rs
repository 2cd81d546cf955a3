//! A figure opened large: the same picture as SVG in a modal dialog. The page's canvases
//! are scaled down to fit their column (Fig. 4 in the view column at 1280 px is about 60 %
//! of its drawn size, its labels about 6 px tall); the SVG is drawn by the same code as
//! the canvas and the SVG export, and scales to the dialog crisply. It follows the time
//! and the trajectory while open, so Play and the sliders work behind it, and draws the
//! student's answer dashed where the canvas does.

use leptos::html::Dialog;
use leptos::prelude::*;

use super::language::{tr, I18n};
use crate::i18n::UserMessage;
use crate::plot::{svg_figure_with_answer, FigureSet, Instant, PlotError, Sampled, StudentCurve};

/// The "Enlarge" button of figure `set`, and the dialog it opens.
#[component]
pub(super) fn FigureZoom(
    /// Which figure.
    set: FigureSet,
    /// The model's title, for the caption.
    title: Signal<String>,
    /// The trajectory drawn.
    sampled: Signal<Sampled>,
    /// Where the markers go.
    at: Signal<Option<Instant>>,
    /// The student's answer, dashed over the curves as on the canvas.
    student: Signal<Option<StudentCurve>>,
) -> impl IntoView {
    let i18n = I18n::get();
    let dialog = NodeRef::<Dialog>::new();
    let open = RwSignal::new(false);
    let picture = RwSignal::new(Ok::<String, PlotError>(String::new()));
    // Drawn only while open: an SVG of every chart is dearer than the canvas's layers.
    Effect::new(move |_| {
        if !open.get() {
            return;
        }
        let at = at.get();
        let cat = i18n.cat();
        student.with(|curve| {
            picture.set(sampled.with(|s| {
                svg_figure_with_answer(set, &s.trajectory, at.as_ref(), curve.as_ref(), cat)
            }));
        });
    });
    let show = move |_| {
        open.set(true);
        if let Some(d) = dialog.get_untracked() {
            let _ = d.show_modal();
        }
    };
    let close = move |_| {
        if let Some(d) = dialog.get_untracked() {
            d.close();
        }
    };
    let id = set.id();
    let name = move || set.name_in(i18n.cat());
    let caption = move || set.caption_in(i18n.cat(), &title.get());
    let label = move || format!("{}: {}", name(), caption());
    view! {
        <button
            type="button"
            data-testid=format!("enlarge-{id}")
            aria-haspopup="dialog"
            aria-label=move || i18n.cat().fill("figures.enlarge_label", &[("figure", name())])
            on:click=show
        >
            {tr("figures.enlarge")}
        </button>
        <dialog
            node_ref=dialog
            class="figure-zoom"
            data-testid=format!("zoom-{id}")
            aria-label=label
            // Escape closes it too; the browser gives the focus back to the button.
            on:close=move |_| open.set(false)
        >
            <div class="figure-zoom-bar">
                <p><strong>{name}</strong> " " {caption}</p>
                <button type="button" autofocus data-testid=format!("zoom-close-{id}") on:click=close>
                    {tr("figures.close")}
                </button>
            </div>
            {move || match picture.get() {
                Ok(svg) => view! {
                    <div class="figure-zoom-picture" role="img" aria-label=label inner_html=svg></div>
                }
                .into_any(),
                Err(e) => view! { <p class="error" role="alert">{e.message().render(i18n.cat())}</p> }
                    .into_any(),
            }}
        </dialog>
    }
}
