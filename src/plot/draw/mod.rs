//! Drawing a figure with plotters, for any backend: the page's canvas, an SVG string.
//!
//! Every chart has its title, axis labels with units, a grid, the curve thinned to the
//! pixels it is drawn into, and a red marker at the current time. By job: the ranges of
//! the axes ([`figure_ranges`], `ranges.rs`), the three layers of a chart and the types
//! they hand over (`layers.rs`), the axes of a 2D chart (`flat.rs`) and of the 3D one
//! (`space.rs`), the curve (`curve.rs`) and the marker (`marker.rs`); the figure as a
//! whole and its SVG are here.

use glam::DVec3;
use plotters::coord::Shift;
use plotters::prelude::*;
use serde::Serialize;

use super::figure::{FigureSet, Quantity, Rgb, Vector};
use super::shared::Shared;
use super::student::{draw_chart_student, StudentCurve};
use crate::i18n::{msg, Catalogue, Message, UserMessage};
use crate::kinematics::{PointJet, Trajectory};

mod curve;
mod flat;
mod layers;
mod marker;
mod ranges;
mod space;
#[cfg(test)]
mod tests;

use curve::draw_chart_curve;
pub use flat::tick_label;
pub(super) use flat::{draw_flat_axes, FlatGrid};
use layers::draw_chart_axes;
pub use layers::{draw_axes, draw_curves, draw_markers, redraw_axes, FigureAxes};
pub(super) use layers::{ChartAxes, Coord};
use marker::draw_chart_marker;
pub use ranges::{equal_scales, figure_ranges, figure_ranges_with, ChartRanges};
pub(super) use space::{draw_space_axes, up_z};

/// The font of titles and labels (the browser's or the SVG viewer's sans-serif).
const FONT: &str = "sans-serif";

/// The current instant: the time and M's position, velocity and acceleration there (what
/// the page shows in its tables).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Instant {
    /// The time, seconds.
    pub t: f64,
    /// r_1M, v_1M, a_1M.
    pub point: PointJet,
}

impl Instant {
    fn vector(&self, q: Quantity) -> DVec3 {
        match q.vector {
            Vector::Position => self.point.r,
            Vector::Velocity => self.point.v,
            Vector::Acceleration => self.point.a,
        }
    }

    fn value(&self, q: Quantity) -> f64 {
        q.of(self.vector(q))
    }
}

/// Where a chart was drawn, in backend pixels (what a test or a pointer needs to find
/// the curve and the marker again).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ChartLayout {
    /// The chart's title.
    pub title: String,
    /// `time`, `plane` or `space`.
    pub kind: &'static str,
    /// The plotting area: left, top, right, bottom (right and bottom exclusive).
    pub plot: [i32; 4],
    /// The horizontal axis range (for `space`: x1M).
    pub x_range: [f64; 2],
    /// The vertical axis range (for `space`: y1M).
    pub y_range: [f64; 2],
    /// The curve's colour, `#rrggbb`.
    pub colour: String,
    /// The number of vertices of the drawn curve (after thinning).
    pub points: usize,
    /// The centre of the marker at the current time, if one was drawn.
    pub marker: Option<[i32; 2]>,
}

/// Where each chart of a figure was drawn, in the order of [`FigureSet::charts`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FigureLayout {
    /// The figure's id, e.g. `fig4`.
    pub figure: &'static str,
    /// The charts.
    pub charts: Vec<ChartLayout>,
}

/// Why a figure cannot be drawn.
#[derive(Debug, Clone, PartialEq)]
pub enum PlotError {
    /// The trajectory has no samples.
    NoSamples,
    /// The backend failed (a canvas that is gone, ...).
    Drawing(String),
    /// The browser gives no 2D context to draw on a canvas.
    NoContext,
    /// No offscreen canvas can be made.
    NoOffscreen,
    /// A canvas cannot be copied onto another.
    NoCopy,
}

/// What is wrong, naming the browser's or the backend's reason.
impl UserMessage for PlotError {
    fn message(&self) -> Message {
        let drawing = |why: Message| msg("figures.error.drawing").with_message("error", why);
        match self {
            Self::NoSamples => msg("figures.error.no_samples"),
            Self::Drawing(e) => msg("figures.error.drawing").with("error", e),
            Self::NoContext => drawing(msg("figures.error.no_context")),
            Self::NoOffscreen => drawing(msg("figures.error.no_offscreen")),
            Self::NoCopy => drawing(msg("figures.error.no_copy")),
        }
    }
}

crate::display_in_english!(PlotError);

impl std::error::Error for PlotError {}

pub(super) fn failed<E: std::error::Error + Send + Sync>(e: DrawingAreaErrorKind<E>) -> PlotError {
    PlotError::Drawing(e.to_string())
}

pub(super) fn colour(c: Rgb) -> RGBColor {
    RGBColor(c.0, c.1, c.2)
}

/// The colour of all text: dark grey, so that no text is taken for a black curve.
pub(super) const TEXT: RGBColor = RGBColor(51, 51, 51);

pub(super) fn text_style(size: u32) -> TextStyle<'static> {
    TextStyle::from((FONT, size).into_font()).color(&TEXT)
}

/// Draws the figure `set` of `trajectory` onto `root` (filled white first), with markers
/// at `at`.
///
/// # Errors
/// [`PlotError::NoSamples`] for an empty trajectory (the area is left white), or
/// [`PlotError::Drawing`] if the backend fails.
pub fn draw_figure<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    set: FigureSet,
    trajectory: &Trajectory,
    at: Option<&Instant>,
    cat: &'static Catalogue,
) -> Result<FigureLayout, PlotError> {
    draw_figure_thinned(root, set, trajectory, at, Thinning::PerPixel, cat)
}

/// Whether a curve is thinned to its pixels before it is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Thinning {
    /// Only the samples that change the picture (what the page does).
    PerPixel,
    /// Every sample (to compare, in the benchmarks).
    None,
}

/// [`draw_figure`] with the thinning chosen.
///
/// Each chart is drawn in three layers, in this order: its axes (title, frame, grid,
/// ticks, labels), its curve and its marker. The page's canvases keep the axes (and the
/// curves while only the time moves) as images and draw only what changed (`FigureCanvas`
/// in the wasm32 build); drawn here in one go, the SVG export is the same picture through
/// the same code.
///
/// # Errors
/// As [`draw_figure`].
pub fn draw_figure_thinned<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    set: FigureSet,
    trajectory: &Trajectory,
    at: Option<&Instant>,
    thinning: Thinning,
    cat: &'static Catalogue,
) -> Result<FigureLayout, PlotError> {
    draw_figure_with(root, set, trajectory, at, thinning, None, cat)
}

/// [`draw_figure_thinned`], and the student's answer dashed over each chart's curve.
fn draw_figure_with<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    set: FigureSet,
    trajectory: &Trajectory,
    at: Option<&Instant>,
    thinning: Thinning,
    student: Option<&StudentCurve>,
    cat: &'static Catalogue,
) -> Result<FigureLayout, PlotError> {
    on_white(root, set.id(), trajectory.is_empty(), || {
        let shared = Shared::new();
        let ranges = figure_ranges_with(set, trajectory, &shared);
        let mut charts = Vec::new();
        for ((spec, area), ranges) in set
            .charts_in(cat)
            .into_iter()
            .zip(root.split_evenly(set.grid()))
            .zip(ranges)
        {
            let axes = draw_chart_axes(&area, spec, ranges, cat.language())?;
            let points = draw_chart_curve(root, &axes, trajectory, &shared, thinning)?;
            if let Some(curve) = student {
                draw_chart_student(root, &axes, &trajectory.t, curve)?;
            }
            let marker = draw_chart_marker(root, &axes, at)?;
            charts.push(axes.layout(points, marker));
        }
        Ok(charts)
    })
}

/// The figure `figure` whose `charts` are drawn onto `root`, filled white first: a
/// figure with nothing to draw (`empty`) is left white, [`PlotError::NoSamples`].
pub(super) fn on_white<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    figure: &'static str,
    empty: bool,
    charts: impl FnOnce() -> Result<Vec<ChartLayout>, PlotError>,
) -> Result<FigureLayout, PlotError> {
    root.fill(&WHITE).map_err(failed)?;
    if empty {
        root.present().map_err(failed)?;
        return Err(PlotError::NoSamples);
    }
    let charts = charts()?;
    root.present().map_err(failed)?;
    Ok(FigureLayout { figure, charts })
}

/// The figure `set` as an SVG document of [`FigureSet::size`], its titles in the language
/// of `cat`.
///
/// # Errors
/// As [`draw_figure`].
///
/// # Examples
/// ```
/// use chainlab::plot::{svg_figure, FigureSet};
/// let chain = chainlab::model::load_builtin("rr-paper")?;
/// let trajectory = chain.sample(&chain.grid())?;
/// let svg = svg_figure(FigureSet::Fig4, &trajectory, None, chainlab::i18n::english())?;
/// assert!(svg.starts_with("<svg") && svg.contains("x1M = x1M(t)"));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn svg_figure(
    set: FigureSet,
    trajectory: &Trajectory,
    at: Option<&Instant>,
    cat: &'static Catalogue,
) -> Result<String, PlotError> {
    svg_figure_with_answer(set, trajectory, at, None, cat)
}

/// [`svg_figure`] with the student's answer `student` drawn dashed over the curves, as
/// the page's canvases draw it (the figure opened large).
///
/// # Errors
/// As [`draw_figure`].
pub fn svg_figure_with_answer(
    set: FigureSet,
    trajectory: &Trajectory,
    at: Option<&Instant>,
    student: Option<&StudentCurve>,
    cat: &'static Catalogue,
) -> Result<String, PlotError> {
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, set.size()).into_drawing_area();
        draw_figure_with(&root, set, trajectory, at, Thinning::PerPixel, student, cat)?;
    }
    Ok(out)
}
