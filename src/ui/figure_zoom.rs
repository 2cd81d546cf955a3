//! A figure opened large: the same picture as SVG in a modal dialog. The page's canvases
//! are scaled down to fit their column (Fig. 4 in the view column at 1280 px is about 60 %
//! of its drawn size, its labels about 6 px tall); the SVG is drawn by the same code as
//! the canvas and the SVG export, and scales to the dialog crisply. It follows the time
//! and the trajectory while open, so Play and the sliders work behind it, and draws the
//! student's answer dashed where the canvas does. Its code comes with the figures' files
//! (`super::plots::FigureFiles`), fetched at the first Enlarge.

use leptos::html::Dialog;
use leptos::prelude::*;

use super::language::{tr, I18n};
use super::plots::{with_figure_files, SaveProblem, SvgFigure};
use crate::i18n::UserMessage;
use crate::plot::{FigureSet, Instant, Sampled, StudentCurve};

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
    // What draws the SVG, once its part is there.
    let svg = RwSignal::new(None::<SvgFigure>);
    // `None` while the part is fetched.
    let picture = RwSignal::new(None::<Result<String, SaveProblem>>);
    // Drawn only while open: an SVG of every chart is dearer than the canvas's layers.
    Effect::new(move |_| {
        let (true, Some(svg)) = (open.get(), svg.get()) else {
            return;
        };
        let at = at.get();
        let cat = i18n.cat();
        let drawn = student.with(|curve| {
            sampled.with(|s| svg(set, &s.trajectory, at.as_ref(), curve.as_ref(), cat))
        });
        picture.set(Some(drawn.map_err(SaveProblem::Plot)));
    });
    let fetch = move || {
        picture.set(None);
        with_figure_files(move |files| match files {
            Ok(files) => {
                svg.try_set(Some(files.svg));
            }
            Err(_) => {
                picture.try_set(Some(Err(SaveProblem::NotLoaded)));
            }
        });
    };
    let show = move |_| {
        open.set(true);
        if svg.get_untracked().is_none() {
            fetch();
        }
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
                Some(Ok(svg)) => view! {
                    <div class="figure-zoom-picture" role="img" aria-label=label inner_html=svg></div>
                }
                .into_any(),
                Some(Err(SaveProblem::NotLoaded)) => view! {
                    <div class="lazy-failed" role="alert">
                        <p class="error">{tr("split.failed")}</p>
                        <button type="button" on:click=move |_| fetch()>{tr("split.retry")}</button>
                    </div>
                }
                .into_any(),
                Some(Err(e)) => view! { <p class="error" role="alert">{e.message().render(i18n.cat())}</p> }
                    .into_any(),
                None => view! {
                    <p class="lazy-loading" role="status" aria-live="polite">{tr("split.loading")}</p>
                }
                .into_any(),
            }}
        </dialog>
    }
}
