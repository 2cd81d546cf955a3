//! A figure on the page's canvas, redrawn in layers (wasm32 only): the axes of every chart
//! (titles, frames, grids, ticks, labels: most of the drawing, and the same while the
//! trajectory keeps its ranges) are kept as an image on an offscreen canvas, and while
//! only the time moves the curves are kept too. A redraw copies the image kept
//! (`drawImage`) and draws over it only what changed, through the same plotters code
//! ([`draw_axes`], [`draw_curves`], [`draw_markers`]) as [`draw_figure_thinned`] and the
//! SVG export: the picture is the same, pixel for pixel.

use plotters::coord::Shift;
use plotters::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

use super::draw::{
    draw_axes, draw_curves, draw_figure_thinned, draw_markers, failed, figure_ranges_with,
    redraw_axes, ChartRanges, FigureAxes, FigureLayout, Instant, PlotError, Thinning,
};
use super::figure::FigureSet;
use super::hairline_canvas::HairlineCanvas;
use super::shared::Shared;
use super::student::{draw_student, StudentCurve};
use crate::i18n::{Catalogue, Language};
use crate::kinematics::Trajectory;

/// The axes drawn for some ranges, on a canvas of some size.
struct AxesLayer {
    canvas: HtmlCanvasElement,
    /// The language of the titles drawn.
    language: Language,
    ranges: Vec<ChartRanges>,
    axes: FigureAxes,
    /// Whether `canvas` holds these axes: when every chart's ranges changed they are drawn
    /// straight onto the figure's canvas instead, and onto this one only when the same
    /// ranges come again (a slider moving changes them at every frame; the copy of the
    /// whole image it saves is a tenth of such a frame).
    drawn: bool,
}

/// What the last drawing drew: for which trajectory, how, and its curves' vertex counts.
#[derive(Clone, PartialEq)]
struct Curves {
    revision: u64,
    /// Which student's curve was drawn over the curves (counted by `set_student`).
    student: u64,
    language: Language,
    thinning: Thinning,
    size: (u32, u32),
    points: Vec<usize>,
}

/// One figure drawn onto a canvas, with the layers it keeps between drawings.
pub struct FigureCanvas {
    set: FigureSet,
    axes: Option<AxesLayer>,
    /// The curves of the last drawing (over the axes of `axes`).
    last: Option<Curves>,
    /// The axes and the curves of `last`, as an image (made at the second drawing of the
    /// same trajectory, when only the time moved).
    curves: Option<(HtmlCanvasElement, Curves)>,
    /// The student's answer drawn dashed over the curves, and a number that changes with it.
    student: Option<StudentCurve>,
    student_revision: u64,
}

impl FigureCanvas {
    /// A figure with nothing kept yet.
    #[must_use]
    pub fn new(set: FigureSet) -> Self {
        Self {
            set,
            axes: None,
            last: None,
            curves: None,
            student: None,
            student_revision: 0,
        }
    }

    /// The student's answer to draw dashed over the curves from the next drawing on
    /// (`None`: none).
    pub fn set_student(&mut self, curve: Option<StudentCurve>) {
        let same = match (&self.student, &curve) {
            (Some(a), Some(b)) => a.same(b),
            (None, None) => true,
            _ => false,
        };
        if !same {
            self.student = curve;
            self.student_revision = self.student_revision.wrapping_add(1);
        }
    }

    /// Draws the figure of `trajectory` with markers at `at` onto `target` (the same
    /// picture as [`draw_figure_thinned`] on it). `revision` names the trajectory: the
    /// caller gives the same number again only for the same samples (then only the
    /// markers are drawn over the curves kept), another one after any re-sampling.
    /// `shared` holds what the figures of this trajectory compute alike (the caller gives
    /// every figure the same one, cleared when the samples change). The titles are in the
    /// language of `cat`; another language redraws the axes.
    ///
    /// # Errors
    /// As [`draw_figure_thinned`], and [`PlotError::NoOffscreen`] if an offscreen canvas
    /// cannot be made.
    pub fn draw(
        &mut self,
        target: &HtmlCanvasElement,
        (trajectory, shared): (&Trajectory, &Shared),
        revision: u64,
        at: Option<&Instant>,
        thinning: Thinning,
        cat: &'static Catalogue,
    ) -> Result<FigureLayout, PlotError> {
        let size = (target.width(), target.height());
        let root = backend(target)?.into_drawing_area();
        if trajectory.is_empty() {
            self.last = None;
            return draw_figure_thinned(&root, self.set, trajectory, at, thinning, cat);
        }
        let language = cat.language();
        let student = self.student_revision;
        let wanted = |c: &Curves| {
            c.revision == revision
                && c.student == student
                && c.thinning == thinning
                && c.size == size
                && c.language == language
        };
        let same_curves = self.last.as_ref().is_some_and(wanted);
        let (axes_layer, on_target) = match (&self.axes, same_curves) {
            (Some(layer), true) if layer.drawn => (layer, false),
            (_, true) => axes_for(
                &mut self.axes,
                self.set,
                (trajectory, shared),
                size,
                cat,
                None,
            )?,
            (_, false) => axes_for(
                &mut self.axes,
                self.set,
                (trajectory, shared),
                size,
                cat,
                Some(&root),
            )?,
        };
        let student_curve = &self.student;
        let curves_onto = |layer: &DrawingArea<HairlineCanvas, Shift>| {
            let points = draw_curves(layer, &axes_layer.axes, trajectory, shared, thinning)?;
            if let Some(curve) = student_curve {
                draw_student(layer, &axes_layer.axes, &trajectory.t, curve)?;
            }
            Ok::<_, PlotError>(points)
        };
        let drawn = |points| Curves {
            revision,
            student,
            language,
            thinning,
            size,
            points,
        };
        let points = if same_curves {
            // Only the time moved: the curves kept, then the markers.
            let kept = match self.curves.take() {
                Some((canvas, c)) if wanted(&c) => (canvas, c),
                old => {
                    let canvas = match old {
                        Some((canvas, c)) if c.size == size => canvas,
                        _ => offscreen(size)?,
                    };
                    copy(&canvas, &axes_layer.canvas)?;
                    let layer = backend(&canvas)?.into_drawing_area();
                    (canvas, drawn(curves_onto(&layer)?))
                }
            };
            copy(target, &kept.0)?;
            let points = kept.1.points.clone();
            self.curves = Some(kept);
            points
        } else {
            if !on_target {
                copy(target, &axes_layer.canvas)?;
            }
            curves_onto(&root)?
        };
        let markers = draw_markers(&root, &axes_layer.axes, at)?;
        root.present().map_err(failed)?;
        let layout = axes_layer.axes.layout(&points, &markers);
        self.last = Some(drawn(points));
        Ok(layout)
    }
}

/// The axes for the ranges of `trajectory` on a canvas of `size`: the ones kept in `layer`
/// if they are the same, bit for bit, and in the same language; else the charts whose
/// ranges changed drawn anew over the kept image; else, when no chart keeps its ranges and
/// `target` is given, drawn straight onto `target` (filled white first; then the kept
/// canvas does not hold them, and whether they are on `target` is the second value); else
/// drawn anew on the kept canvas.
fn axes_for<'a>(
    layer: &'a mut Option<AxesLayer>,
    set: FigureSet,
    (trajectory, shared): (&Trajectory, &Shared),
    size: (u32, u32),
    cat: &'static Catalogue,
    target: Option<&DrawingArea<HairlineCanvas, Shift>>,
) -> Result<(&'a AxesLayer, bool), PlotError> {
    let ranges = figure_ranges_with(set, trajectory, shared);
    let fits = |kept: &AxesLayer| {
        (kept.canvas.width(), kept.canvas.height()) == size
            && kept.language == cat.language()
            && kept.ranges.len() == ranges.len()
    };
    let kept_charts = |kept: &AxesLayer| {
        kept.ranges
            .iter()
            .zip(&ranges)
            .filter(|(a, b)| ChartRanges::same(&[**a], &[**b]))
            .count()
    };
    let mut on_target = false;
    let fresh = match layer.take() {
        Some(kept) if fits(&kept) && kept.drawn && kept_charts(&kept) == ranges.len() => kept,
        // Some charts' ranges changed (a parameter slider moved): those charts only.
        Some(mut kept) if fits(&kept) && kept.drawn && kept_charts(&kept) > 0 => {
            let root = backend(&kept.canvas)?.into_drawing_area();
            redraw_axes(&root, &mut kept.axes, &kept.ranges, &ranges, cat)?;
            root.present().map_err(failed)?;
            kept.ranges = ranges;
            kept
        }
        old => {
            let canvas = match old {
                Some(old) if (old.canvas.width(), old.canvas.height()) == size => {
                    // Drawn onto the figure's canvas last time: the same ranges again
                    // (or some charts' of them) are kept from now on.
                    let again = !old.drawn && fits(&old) && kept_charts(&old) > 0;
                    on_target = !again && target.is_some();
                    old.canvas
                }
                _ => {
                    on_target = target.is_some();
                    offscreen(size)?
                }
            };
            let axes = match (on_target, target) {
                (true, Some(root)) => {
                    root.fill(&WHITE).map_err(failed)?;
                    let axes = draw_axes(root, set, &ranges, cat)?;
                    root.present().map_err(failed)?;
                    axes
                }
                _ => {
                    let root = backend(&canvas)?.into_drawing_area();
                    root.fill(&WHITE).map_err(failed)?;
                    let axes = draw_axes(&root, set, &ranges, cat)?;
                    root.present().map_err(failed)?;
                    axes
                }
            };
            AxesLayer {
                canvas,
                language: cat.language(),
                ranges,
                axes,
                drawn: !on_target,
            }
        }
    };
    Ok((layer.insert(fresh), on_target))
}

fn backend(canvas: &HtmlCanvasElement) -> Result<HairlineCanvas, PlotError> {
    HairlineCanvas::new(canvas).ok_or(PlotError::NoContext)
}

/// A canvas of `(width, height)` that is not on the page.
fn offscreen((width, height): (u32, u32)) -> Result<HtmlCanvasElement, PlotError> {
    let canvas = web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.create_element("canvas").ok())
        .and_then(|e| e.dyn_into::<HtmlCanvasElement>().ok())
        .ok_or(PlotError::NoOffscreen)?;
    canvas.set_width(width);
    canvas.set_height(height);
    Ok(canvas)
}

/// Copies every pixel of `from` onto `to` (the same size, both opaque: the copy replaces).
fn copy(to: &HtmlCanvasElement, from: &HtmlCanvasElement) -> Result<(), PlotError> {
    let ctx = to
        .get_context("2d")
        .ok()
        .flatten()
        .and_then(|c| c.dyn_into::<CanvasRenderingContext2d>().ok())
        .ok_or(PlotError::NoContext)?;
    ctx.draw_image_with_html_canvas_element(from, 0.0, 0.0)
        .map_err(|_| PlotError::NoCopy)
}
