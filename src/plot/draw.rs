//! Drawing a figure with plotters, for any backend: the page's canvas, an SVG string.
//!
//! Every chart has its title, axis labels with units, a grid, the curve thinned to the
//! pixels it is drawn into, and a red marker at the current time.

use std::fmt;

use glam::DVec3;
use plotters::coord::cartesian::{Cartesian2d, Cartesian3d};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use serde::Serialize;

use super::decimate::{dedupe_pixels, thin_by_distance};
use super::figure::{ChartKind, ChartSpec, FigureSet, Part, Quantity, Rgb, Vector};
use super::range::{time_range, Extremes};
use super::shared::Shared;
use crate::i18n::{english, Catalogue, Language};
use crate::kinematics::{PointJet, Trajectory};

/// The font of titles and labels (the browser's or the SVG viewer's sans-serif).
const FONT: &str = "sans-serif";
/// Radius of the marker at the current time, in pixels.
const MARKER_RADIUS: i32 = 5;
/// The 3D view of the trajectory: rotation about the vertical and elevation, radians.
const SPACE_YAW: f64 = 0.65;
const SPACE_PITCH: f64 = 0.35;
/// The 3D curve keeps points at least this many pixels apart.
const SPACE_STEP: f64 = 3.0;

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

impl PlotError {
    /// What is wrong, in the language of `cat`.
    #[must_use]
    pub fn message(&self, cat: &'static Catalogue) -> String {
        match self {
            Self::NoSamples => cat.text("figures.error.no_samples").to_string(),
            Self::Drawing(e) => cat.fill("figures.error.drawing", &[("error", e)]),
            Self::NoContext => {
                let e = cat.text("figures.error.no_context");
                cat.fill("figures.error.drawing", &[("error", e)])
            }
            Self::NoOffscreen => {
                let e = cat.text("figures.error.no_offscreen");
                cat.fill("figures.error.drawing", &[("error", e)])
            }
            Self::NoCopy => {
                let e = cat.text("figures.error.no_copy");
                cat.fill("figures.error.drawing", &[("error", e)])
            }
        }
    }
}

impl fmt::Display for PlotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message(english()))
    }
}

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
    root.fill(&WHITE).map_err(failed)?;
    if trajectory.is_empty() {
        root.present().map_err(failed)?;
        return Err(PlotError::NoSamples);
    }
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
        let marker = draw_chart_marker(root, &axes, at)?;
        charts.push(axes.layout(points, marker));
    }
    root.present().map_err(failed)?;
    Ok(FigureLayout {
        figure: set.id(),
        charts,
    })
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
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, set.size()).into_drawing_area();
        draw_figure(&root, set, trajectory, at, cat)?;
    }
    Ok(out)
}

/// The axis ranges of one chart: horizontal, vertical and, for a 3D chart, z1M (the
/// horizontal and vertical of a 3D chart are x1M and y1M).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChartRanges {
    /// The horizontal axis (for a 3D chart: x1M).
    pub x: (f64, f64),
    /// The vertical axis (for a 3D chart: y1M).
    pub y: (f64, f64),
    /// z1M, for a 3D chart only.
    pub z: Option<(f64, f64)>,
}

impl ChartRanges {
    /// The ends of the ranges as bits: two charts whose bits are equal draw the same axes
    /// (`-0.0` and `0.0` are different labels).
    fn bits(&self) -> [u64; 6] {
        let (z0, z1) = self.z.unwrap_or((f64::NAN, f64::NAN));
        [self.x.0, self.x.1, self.y.0, self.y.1, z0, z1].map(f64::to_bits)
    }

    /// Whether `a` and `b` are the same ranges, bit for bit.
    #[must_use]
    pub fn same(a: &[Self], b: &[Self]) -> bool {
        a.len() == b.len() && a.iter().zip(b).all(|(a, b)| a.bits() == b.bits())
    }
}

/// The axis ranges of each chart of `set` for `trajectory` (time exactly, the rest
/// [`padded_range`](super::padded_range)), in the order of [`FigureSet::charts`]. One pass over the samples per
/// vector plotted (r_1M, v_1M, a_1M), all its parts at once.
#[must_use]
pub fn figure_ranges(set: FigureSet, trajectory: &Trajectory) -> Vec<ChartRanges> {
    figure_ranges_with(set, trajectory, &Shared::new())
}

/// [`figure_ranges`], with the extremes of each vector taken from `shared` (computed
/// there once for every figure of the trajectory).
#[must_use]
pub fn figure_ranges_with(
    set: FigureSet,
    trajectory: &Trajectory,
    shared: &Shared,
) -> Vec<ChartRanges> {
    let specs = set.charts();
    let quantities = |spec: &ChartSpec| match spec.kind {
        ChartKind::Time(q) => [Some(q), None, None],
        ChartKind::Plane { x, y } => [Some(x), Some(y), None],
        ChartKind::Space => [Part::X, Part::Y, Part::Z].map(|p| Some(Quantity::position(p))),
    };
    let mut plotted = [false; 3];
    for q in specs.iter().flat_map(quantities).flatten() {
        plotted[vector_index(q.vector)] = true;
    }
    let n = trajectory.len();
    let extremes = [Vector::Position, Vector::Velocity, Vector::Acceleration].map(|vector| {
        let index = vector_index(vector);
        if plotted[index] {
            shared.extremes(index, vector_list(trajectory, vector), n)
        } else {
            [Extremes::NONE; 4]
        }
    });
    let range = |q: Quantity| {
        let part = match q.part {
            Part::X => 0,
            Part::Y => 1,
            Part::Z => 2,
            Part::Magnitude => 3,
        };
        extremes[vector_index(q.vector)][part].padded()
    };
    specs
        .iter()
        .map(|spec| match spec.kind {
            ChartKind::Time(q) => ChartRanges {
                x: time_range(&trajectory.t),
                y: range(q),
                z: None,
            },
            ChartKind::Plane { x, y } => ChartRanges {
                x: range(x),
                y: range(y),
                z: None,
            },
            ChartKind::Space => ChartRanges {
                x: range(Quantity::position(Part::X)),
                y: range(Quantity::position(Part::Y)),
                z: Some(range(Quantity::position(Part::Z))),
            },
        })
        .collect()
}

fn vector_list(trajectory: &Trajectory, v: Vector) -> &[DVec3] {
    match v {
        Vector::Position => &trajectory.r,
        Vector::Velocity => &trajectory.v,
        Vector::Acceleration => &trajectory.a,
    }
}

fn vector_index(v: Vector) -> usize {
    match v {
        Vector::Position => 0,
        Vector::Velocity => 1,
        Vector::Acceleration => 2,
    }
}

/// The coordinates of a chart whose axes are drawn.
#[derive(Clone)]
pub(super) enum Coord {
    /// A 2D chart.
    Flat(Cartesian2d<RangedCoordf64, RangedCoordf64>),
    /// A 3D chart (plotters' y up: the paper's (x, y, z) is drawn at (x, z, y)).
    Space(Cartesian3d<RangedCoordf64, RangedCoordf64, RangedCoordf64>),
}

/// A chart whose axes are drawn: what its curve and its marker need to be drawn over them,
/// on the same backend or on another of the same kind and size.
#[derive(Clone)]
pub(super) struct ChartAxes {
    pub(super) spec: ChartSpec,
    ranges: ChartRanges,
    /// The plotting area in backend pixels: left, top, right, bottom.
    pub(super) plot: [i32; 4],
    pub(super) coord: Coord,
}

/// The axes of every chart of a figure, as [`draw_axes`] drew them: where each plotting
/// area is and its coordinates, so that [`draw_curves`] and [`draw_markers`] can draw over
/// them, on the same backend or over a copy of its pixels (the page's cached axes).
#[derive(Clone)]
pub struct FigureAxes {
    set: FigureSet,
    pub(super) charts: Vec<ChartAxes>,
}

impl ChartAxes {
    fn layout(&self, points: usize, marker: Option<[i32; 2]>) -> ChartLayout {
        let kind = match self.spec.kind {
            ChartKind::Time(_) => "time",
            ChartKind::Plane { .. } => "plane",
            ChartKind::Space => "space",
        };
        ChartLayout {
            title: self.spec.title.clone(),
            kind,
            plot: self.plot,
            x_range: [self.ranges.x.0, self.ranges.x.1],
            y_range: [self.ranges.y.0, self.ranges.y.1],
            colour: self.spec.colour.to_hex(),
            points,
            marker,
        }
    }

    /// The plotting area on `root` (a backend with the same pixels as the one the axes
    /// were drawn on), with the chart's coordinates.
    fn area<DB: DrawingBackend, CT: CoordTranslate>(
        &self,
        root: &DrawingArea<DB, Shift>,
        coord: CT,
    ) -> DrawingArea<DB, CT> {
        let (bx, by) = root.get_base_pixel();
        let [l, t, r, b] = self.plot;
        root.clone()
            .shrink((l - bx, t - by), (r - l, b - t))
            .apply_coord_spec(coord)
    }
}

impl FigureAxes {
    /// The layout of the figure with these curves' vertex counts and markers.
    pub fn layout(&self, points: &[usize], markers: &[Option<[i32; 2]>]) -> FigureLayout {
        FigureLayout {
            figure: self.set.id(),
            charts: self
                .charts
                .iter()
                .zip(points)
                .zip(markers)
                .map(|((c, p), m)| c.layout(*p, *m))
                .collect(),
        }
    }
}

/// Layer 1 of [`draw_figure_thinned`]: the axes of every chart of `set` with the `ranges`
/// of [`figure_ranges`] (titles, frames, grids, ticks and labels) onto `root`, which is not
/// filled first.
///
/// # Errors
/// [`PlotError::Drawing`] if the backend fails.
pub fn draw_axes<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    set: FigureSet,
    ranges: &[ChartRanges],
    cat: &'static Catalogue,
) -> Result<FigureAxes, PlotError> {
    let charts = set
        .charts_in(cat)
        .into_iter()
        .zip(root.split_evenly(set.grid()))
        .zip(ranges)
        .map(|((spec, area), r)| draw_chart_axes(&area, spec, *r, cat.language()))
        .collect::<Result<_, _>>()?;
    Ok(FigureAxes { set, charts })
}

/// Layer 2 of [`draw_figure_thinned`]: the curve of each chart of `axes` onto `root`
/// (whose pixels are those `axes` were drawn on); the number of vertices of each. Curves
/// thinned for another figure of the trajectory are taken from `shared`.
///
/// # Errors
/// [`PlotError::Drawing`] if the backend fails.
pub fn draw_curves<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    axes: &FigureAxes,
    trajectory: &Trajectory,
    shared: &Shared,
    thinning: Thinning,
) -> Result<Vec<usize>, PlotError> {
    axes.charts
        .iter()
        .map(|c| draw_chart_curve(root, c, trajectory, shared, thinning))
        .collect()
}

/// Layer 3 of [`draw_figure_thinned`]: the marker of each chart of `axes` at `at` onto
/// `root`; where each is (`None` where it falls outside its chart, or `at` is `None`).
///
/// # Errors
/// [`PlotError::Drawing`] if the backend fails.
pub fn draw_markers<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    axes: &FigureAxes,
    at: Option<&Instant>,
) -> Result<Vec<Option<[i32; 2]>>, PlotError> {
    axes.charts
        .iter()
        .map(|c| draw_chart_marker(root, c, at))
        .collect()
}

/// The plotting area's rectangle in backend pixels.
pub(super) fn plot_rect<DB: DrawingBackend, CT: CoordTranslate>(
    area: &DrawingArea<DB, CT>,
) -> [i32; 4] {
    let (left, top) = area.get_base_pixel();
    let (w, h) = area.dim_in_pixel();
    let (w, h) = (i32::try_from(w).unwrap_or(0), i32::try_from(h).unwrap_or(0));
    [left, top, left + w, top + h]
}

fn inside(v: f64, (lo, hi): (f64, f64)) -> bool {
    v.is_finite() && v >= lo && v <= hi
}

/// The axes of one chart in its `area`.
fn draw_chart_axes<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    spec: ChartSpec,
    ranges: ChartRanges,
    language: Language,
) -> Result<ChartAxes, PlotError> {
    let (plot, coord, ranges) = match (spec.kind, ranges.z) {
        (ChartKind::Space, Some(z)) => {
            let (plot, coord) = draw_space_axes(area, &spec, (ranges.x, ranges.y, z), language)?;
            (plot, coord, ranges)
        }
        (ChartKind::Time(_), _) => draw_flat_axes(area, &spec, &ranges, 7, false, language)?,
        // A trajectory's projection: a metre is as long across as up (a circle is round).
        _ => draw_flat_axes(area, &spec, &ranges, 6, true, language)?,
    };
    Ok(ChartAxes {
        spec,
        ranges,
        plot,
        coord,
    })
}

/// A tick label for a reader of `language` (`0.5`, `0,5`): [`tick_label`] with the
/// language's decimal separator.
#[must_use]
pub fn tick_label_in(v: f64, language: Language) -> String {
    crate::i18n::with_decimal_separator(&tick_label(v), language)
}

/// A tick label: plotters' own, but a value that rounds to zero is `0.0`, never `-0.0`.
#[must_use]
pub fn tick_label(v: f64) -> String {
    use plotters::coord::ranged1d::ValueFormatter;
    let s = <RangedCoordf64 as ValueFormatter<f64>>::format(&v);
    match s.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        _ => s,
    }
}

/// `x` and `y` widened about their middles so that one unit is as many pixels along x
/// (over `width` pixels) as along y (over `height`): the larger of the two scales is kept.
#[must_use]
pub fn equal_scales(
    x: (f64, f64),
    y: (f64, f64),
    (width, height): (u32, u32),
) -> ((f64, f64), (f64, f64)) {
    let (w, h) = (f64::from(width.max(1)), f64::from(height.max(1)));
    let per_pixel = ((x.1 - x.0) / w).max((y.1 - y.0) / h);
    if !per_pixel.is_finite() || per_pixel <= 0.0 {
        return (x, y);
    }
    let widen = |(lo, hi): (f64, f64), pixels: f64| {
        let (mid, half) = (0.5 * (lo + hi), 0.5 * per_pixel * pixels);
        (mid - half, mid + half)
    };
    (widen(x, w), widen(y, h))
}

/// The axes of a 2D chart (a quantity against time, or against another), with at most
/// `x_labels` tick labels along x; at equal scales along x and y when `equal` (the ranges
/// are widened to it). The ranges drawn are returned.
fn draw_flat_axes<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    spec: &ChartSpec,
    ranges: &ChartRanges,
    x_labels: usize,
    equal: bool,
    language: Language,
) -> Result<([i32; 4], Coord, ChartRanges), PlotError> {
    // As plotters' `ChartBuilder::caption` lays it out (margins, then the title), so that
    // the plotting area is known before its ranges are chosen.
    let titled = area
        .margin(8, 8, 8, 16)
        .titled(&spec.title, text_style(15))
        .map_err(failed)?;
    let build = |(xr, yr): ((f64, f64), (f64, f64))| {
        ChartBuilder::on(&titled)
            .x_label_area_size(38)
            .y_label_area_size(62)
            .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
            .map_err(failed)
    };
    let mut chart = build((ranges.x, ranges.y))?;
    let mut drawn = *ranges;
    if equal {
        let (x, y) = equal_scales(ranges.x, ranges.y, chart.plotting_area().dim_in_pixel());
        drawn = ChartRanges { x, y, z: None };
        chart = build((x, y))?;
    }
    chart
        .configure_mesh()
        .x_desc(spec.x_label())
        .y_desc(spec.y_label())
        // Major grid lines only, as MATLAB's `grid on` (and a tenth of the strokes).
        .max_light_lines(1)
        .x_labels(x_labels)
        .y_labels(6)
        .x_label_formatter(&|v| tick_label_in(*v, language))
        .y_label_formatter(&|v| tick_label_in(*v, language))
        .label_style(text_style(11))
        .axis_desc_style(text_style(12))
        .axis_style(TEXT)
        .draw()
        .map_err(failed)?;
    Ok((
        plot_rect(chart.plotting_area()),
        Coord::Flat(chart.as_coord_spec().clone()),
        drawn,
    ))
}

/// A 3D chart titled `title` over the ranges of x, y, z (the paper's z drawn up), its
/// axes and their titles drawn, seen as every 3D figure is: the trajectory's and the
/// workspace's.
pub(super) fn space_chart<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    title: &str,
    (xr, yr, zr): ((f64, f64), (f64, f64), (f64, f64)),
    language: Language,
) -> Result<
    ChartContext<'a, DB, Cartesian3d<RangedCoordf64, RangedCoordf64, RangedCoordf64>>,
    PlotError,
> {
    let mut chart = ChartBuilder::on(area)
        .caption(title, text_style(15))
        .margin(8)
        .build_cartesian_3d(xr.0..xr.1, zr.0..zr.1, yr.0..yr.1)
        .map_err(failed)?;
    chart.with_projection(|mut p| {
        p.yaw = SPACE_YAW;
        p.pitch = SPACE_PITCH;
        p.scale = 0.72;
        p.into_matrix()
    });
    chart
        .configure_axes()
        .label_style(text_style(10))
        .light_grid_style(BLACK.mix(0.08))
        .bold_grid_style(BLACK.mix(0.2))
        .max_light_lines(2)
        .x_labels(4)
        .y_labels(4)
        .z_labels(4)
        .x_formatter(&|v| tick_label_in(*v, language))
        .y_formatter(&|v| tick_label_in(*v, language))
        .z_formatter(&|v| tick_label_in(*v, language))
        .draw()
        .map_err(failed)?;
    draw_space_labels(&chart, area, (xr, yr, zr))?;
    Ok(chart)
}

/// The axes of the 3D chart of M's trajectory, z up, with their titles.
fn draw_space_axes<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    spec: &ChartSpec,
    ranges: ((f64, f64), (f64, f64), (f64, f64)),
    language: Language,
) -> Result<([i32; 4], Coord), PlotError> {
    let chart = space_chart(area, &spec.title, ranges, language)?;
    Ok((
        plot_rect(chart.plotting_area()),
        Coord::Space(chart.as_coord_spec().clone()),
    ))
}

/// The curve of one chart over its axes, thinned as asked; how many vertices it has.
fn draw_chart_curve<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    axes: &ChartAxes,
    trajectory: &Trajectory,
    shared: &Shared,
    thinning: Thinning,
) -> Result<usize, PlotError> {
    let n = trajectory.len();
    let style = colour(axes.spec.colour).stroke_width(2);
    match (&axes.coord, axes.spec.kind) {
        (Coord::Flat(coord), ChartKind::Time(q)) => {
            let columns = u32::try_from(axes.plot[2] - axes.plot[0]).unwrap_or(0);
            let t = &trajectory.t;
            let points = match thinning {
                Thinning::PerPixel => {
                    let part = match q.part {
                        Part::X => 0,
                        Part::Y => 1,
                        Part::Z => 2,
                        Part::Magnitude => 3,
                    };
                    let list = (vector_index(q.vector), vector_list(trajectory, q.vector));
                    shared
                        .thinned(trajectory, list, part, axes.ranges.x, columns)
                        .to_vec()
                }
                Thinning::None => (0..n).map(|k| (t[k], q.at(trajectory, k))).collect(),
            };
            draw_line(&axes.area(root, coord.clone()), points, style)
        }
        (Coord::Flat(coord), ChartKind::Plane { x: qx, y: qy }) => {
            let point = |k| (qx.at(trajectory, k), qy.at(trajectory, k));
            let points = match thinning {
                Thinning::PerPixel => dedupe_pixels(n, point, |p| {
                    (p.0.is_finite() && p.1.is_finite()).then(|| coord.translate(p))
                }),
                Thinning::None => (0..n).map(point).collect(),
            };
            draw_line(&axes.area(root, coord.clone()), points, style)
        }
        (Coord::Space(coord), _) => {
            let r = &trajectory.r;
            // Plotters rounds to whole pixels in 3D before projecting: points closer than
            // SPACE_STEP pixels are dropped so that the rounding does not show as jitter.
            let points = match thinning {
                Thinning::PerPixel => thin_by_distance(
                    r.len(),
                    |k| up_z(r[k]),
                    |p| {
                        (p.0.is_finite() && p.1.is_finite() && p.2.is_finite())
                            .then(|| coord.translate(p))
                    },
                    SPACE_STEP,
                ),
                Thinning::None => r.iter().map(|v| up_z(*v)).collect(),
            };
            draw_line(&axes.area(root, coord.clone()), points, style)
        }
        (Coord::Flat(_), ChartKind::Space) => Ok(0),
    }
}

/// A polyline of `points` in `area`; how many vertices it has.
fn draw_line<DB: DrawingBackend, CT: CoordTranslate>(
    area: &DrawingArea<DB, CT>,
    points: Vec<CT::From>,
    style: ShapeStyle,
) -> Result<usize, PlotError>
where
    CT::From: Clone + 'static,
{
    let drawn = points.len();
    for element in LineSeries::new(points, style) {
        area.draw(&element).map_err(failed)?;
    }
    Ok(drawn)
}

/// The marker of one chart at `at` (and, against time, a faint line at t), if it falls
/// inside the chart; where its centre is.
fn dot<C>(p: C) -> Circle<C, i32> {
    Circle::new(p, MARKER_RADIUS, colour(Rgb::MARKER).filled())
}

fn draw_chart_marker<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    axes: &ChartAxes,
    at: Option<&Instant>,
) -> Result<Option<[i32; 2]>, PlotError> {
    let Some(i) = at.filter(|i| i.t.is_finite()) else {
        return Ok(None);
    };
    let ChartRanges { x: xr, y: yr, z } = axes.ranges;
    match (&axes.coord, axes.spec.kind) {
        (Coord::Flat(coord), ChartKind::Time(q)) => {
            let y = i.value(q);
            if !(inside(i.t, xr) && inside(y, yr)) {
                return Ok(None);
            }
            let area = axes.area(root, coord.clone());
            let line = PathElement::new(
                vec![(i.t, yr.0), (i.t, yr.1)],
                colour(Rgb::MARKER).mix(0.35).stroke_width(1),
            );
            area.draw(&line).map_err(failed)?;
            area.draw(&dot((i.t, y))).map_err(failed)?;
            let (px, py) = coord.translate(&(i.t, y));
            Ok(Some([px, py]))
        }
        (Coord::Flat(coord), ChartKind::Plane { x: qx, y: qy }) => {
            let p = (i.value(qx), i.value(qy));
            if !(inside(p.0, xr) && inside(p.1, yr)) {
                return Ok(None);
            }
            axes.area(root, coord.clone())
                .draw(&dot(p))
                .map_err(failed)?;
            let (px, py) = coord.translate(&p);
            Ok(Some([px, py]))
        }
        (Coord::Space(coord), _) => {
            let p = i.point.r;
            let zr = z.unwrap_or(yr);
            if !(inside(p.x, xr) && inside(p.y, yr) && inside(p.z, zr)) {
                return Ok(None);
            }
            axes.area(root, coord.clone())
                .draw(&dot(up_z(p)))
                .map_err(failed)?;
            let (px, py) = coord.translate(&up_z(p));
            Ok(Some([px, py]))
        }
        (Coord::Flat(_), ChartKind::Space) => Ok(None),
    }
}

/// plotters' 3D charts have y up: (x, y, z) of the paper is drawn at (x, z, y).
pub(super) fn up_z(r: DVec3) -> (f64, f64, f64) {
    (r.x, r.z, r.y)
}

/// The axis titles of a 3D chart: x1M and y1M beside the bottom edge nearest the viewer
/// along their axes, z1M above the leftmost vertical edge.
fn draw_space_labels<DB: DrawingBackend, X, Y, Z>(
    chart: &ChartContext<'_, DB, Cartesian3d<X, Y, Z>>,
    area: &DrawingArea<DB, Shift>,
    (xr, yr, zr): ((f64, f64), (f64, f64), (f64, f64)),
) -> Result<(), PlotError>
where
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
    Z: Ranged<ValueType = f64>,
{
    let coord = chart.as_coord_spec();
    let px = |r: DVec3| {
        let (x, y) = coord.translate(&up_z(r));
        (f64::from(x), f64::from(y))
    };
    let centre = px(DVec3::new(
        0.5 * (xr.0 + xr.1),
        0.5 * (yr.0 + yr.1),
        0.5 * (zr.0 + zr.1),
    ));
    // The midpoints of the bottom edges along x (at y = lo, hi) and along y (x = lo, hi).
    let lowest = |a: DVec3, b: DVec3| if px(a).1 >= px(b).1 { px(a) } else { px(b) };
    let x_mid = lowest(
        DVec3::new(0.5 * (xr.0 + xr.1), yr.0, zr.0),
        DVec3::new(0.5 * (xr.0 + xr.1), yr.1, zr.0),
    );
    let y_mid = lowest(
        DVec3::new(xr.0, 0.5 * (yr.0 + yr.1), zr.0),
        DVec3::new(xr.1, 0.5 * (yr.0 + yr.1), zr.0),
    );
    let leftmost = [(xr.0, yr.0), (xr.0, yr.1), (xr.1, yr.0), (xr.1, yr.1)]
        .into_iter()
        .map(|(x, y)| px(DVec3::new(x, y, zr.1)))
        .fold((f64::INFINITY, 0.0), |a, b| if b.0 < a.0 { b } else { a });
    let away = |p: (f64, f64), by: f64| {
        let (dx, dy) = (p.0 - centre.0, p.1 - centre.1);
        let len = dx.hypot(dy).max(1.0);
        (p.0 + dx / len * by, p.1 + dy / len * by)
    };
    let (base_x, base_y) = area.get_base_pixel();
    let style = text_style(12).pos(Pos::new(HPos::Center, VPos::Center));
    let z_style = text_style(12).pos(Pos::new(HPos::Center, VPos::Bottom));
    for (text, (x, y), style) in [
        (
            Quantity::position(Part::X).label(),
            away(x_mid, 42.0),
            &style,
        ),
        (
            Quantity::position(Part::Y).label(),
            away(y_mid, 42.0),
            &style,
        ),
        (
            Quantity::position(Part::Z).label(),
            (leftmost.0, leftmost.1 - 8.0),
            &z_style,
        ),
    ] {
        #[allow(clippy::cast_possible_truncation)] // ok: pixels inside the canvas
        let at = (x.round() as i32 - base_x, y.round() as i32 - base_y);
        area.draw(&Text::new(text, at, style.clone()))
            .map_err(failed)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use crate::model::load_builtin;

    fn instant(chain: &crate::kinematics::Chain, t: f64) -> Instant {
        let k = chain.evaluate(t).unwrap();
        Instant { t, point: k.end }
    }

    #[test]
    fn tick_labels_are_in_the_readers_format() {
        let chain = load_builtin("rr-paper").unwrap();
        let trajectory = chain.sample(&chain.grid()).unwrap();
        let labels = |svg: &str| -> Vec<String> {
            svg.split("<text")
                .skip(1)
                .filter_map(|t| {
                    Some(
                        t.split_once('>')?
                            .1
                            .split_once("</text>")?
                            .0
                            .trim()
                            .to_string(),
                    )
                })
                .filter(|t| t.starts_with(|c: char| c == '-' || c.is_ascii_digit()))
                .collect()
        };
        let en = labels(&svg_figure(FigureSet::Fig4, &trajectory, None, english()).unwrap());
        let sk = labels(
            &svg_figure(
                FigureSet::Fig4,
                &trajectory,
                None,
                crate::i18n::catalogue(Language::Slovak),
            )
            .unwrap(),
        );
        assert!(en.iter().any(|t| t.contains('.')), "{en:?}");
        assert_eq!(
            sk,
            en.iter().map(|t| t.replace('.', ",")).collect::<Vec<_>>()
        );
    }

    #[test]
    fn every_figure_of_every_paper_model_draws_into_svg() {
        for name in ["rr-paper", "rtt-paper", "rrtr-basket"] {
            let chain = load_builtin(name).unwrap();
            let trajectory = chain.sample(&chain.grid()).unwrap();
            let at = instant(&chain, 10.0);
            for set in FigureSet::ALL {
                let svg = svg_figure(set, &trajectory, Some(&at), english()).unwrap();
                assert!(svg.starts_with("<svg"), "{name} {set:?}");
                assert!(
                    svg.contains("<polyline") || svg.contains("<path"),
                    "{name} {set:?}"
                );
                for c in set.charts() {
                    assert!(svg.contains(&c.title), "{name} {set:?}: {}", c.title);
                }
                assert!(svg.contains("t [s]") || set == FigureSet::Fig8, "{set:?}");
            }
        }
    }

    #[test]
    fn curves_are_thinned_to_the_pixels_and_markers_sit_inside_the_plot() {
        let chain = load_builtin("rr-paper").unwrap();
        let trajectory = chain.sample(&chain.grid()).unwrap();
        assert_eq!(trajectory.len(), 29_001);
        let at = instant(&chain, 10.0);
        let mut svg = String::new();
        let layout = {
            let root =
                SVGBackend::with_string(&mut svg, FigureSet::Fig4.size()).into_drawing_area();
            draw_figure(&root, FigureSet::Fig4, &trajectory, Some(&at), english()).unwrap()
        };
        assert_eq!(layout.figure, "fig4");
        assert_eq!(layout.charts.len(), 3);
        for c in &layout.charts {
            let [l, t, r, b] = c.plot;
            assert!(l < r && t < b, "{c:?}");
            let width = usize::try_from(r - l).unwrap();
            if c.kind == "time" {
                assert!(
                    c.points <= 2 * width + 2,
                    "{}: {} points for {width} columns",
                    c.title,
                    c.points
                );
            } else {
                assert!(c.points < 29_001 / 5, "{}: {} points", c.title, c.points);
            }
            assert!(c.points > 10, "{}", c.title);
            let [mx, my] = c.marker.unwrap();
            assert!(
                mx >= l && mx < r && my >= t && my < b,
                "{}: marker {mx},{my} outside {:?}",
                c.title,
                c.plot
            );
        }
        // x1M(t): the marker is where t = 10 and x1M(10) map linearly into the plot.
        let c = &layout.charts[1];
        let [l, top, r, b] = c.plot;
        let fx = (10.0 - c.x_range[0]) / (c.x_range[1] - c.x_range[0]);
        let fy = (c.y_range[1] - at.point.r.x) / (c.y_range[1] - c.y_range[0]);
        let expected = [
            f64::from(l) + fx * f64::from(r - l),
            f64::from(top) + fy * f64::from(b - top),
        ];
        let [mx, my] = c.marker.unwrap();
        assert!(
            (f64::from(mx) - expected[0]).abs() <= 2.0,
            "{mx} vs {}",
            expected[0]
        );
        assert!(
            (f64::from(my) - expected[1]).abs() <= 2.0,
            "{my} vs {}",
            expected[1]
        );
    }

    #[test]
    fn the_three_layers_draw_what_the_whole_figure_draws() {
        // Layer by layer (all axes, then all curves, then all markers) the SVG has the
        // same elements as the figure drawn chart by chart, and the same layout.
        for name in ["rr-paper", "rtt-paper"] {
            let chain = load_builtin(name).unwrap();
            let trajectory = chain.sample(&chain.grid()).unwrap();
            let at = instant(&chain, 10.0);
            for set in FigureSet::ALL {
                let whole = svg_figure(set, &trajectory, Some(&at), english()).unwrap();
                let mut layered = String::new();
                let layout = {
                    let root =
                        SVGBackend::with_string(&mut layered, set.size()).into_drawing_area();
                    root.fill(&WHITE).unwrap();
                    let ranges = figure_ranges(set, &trajectory);
                    let axes = draw_axes(&root, set, &ranges, english()).unwrap();
                    let points = draw_curves(
                        &root,
                        &axes,
                        &trajectory,
                        &Shared::new(),
                        Thinning::PerPixel,
                    );
                    let markers = draw_markers(&root, &axes, Some(&at)).unwrap();
                    axes.layout(&points.unwrap(), &markers)
                };
                let sorted = |svg: &str| {
                    let mut lines: Vec<String> = svg.lines().map(str::to_string).collect();
                    lines.sort();
                    lines
                };
                assert_eq!(sorted(&layered), sorted(&whole), "{name} {set:?}");
                let mut svg = String::new();
                let expected = {
                    let root = SVGBackend::with_string(&mut svg, set.size()).into_drawing_area();
                    draw_figure(&root, set, &trajectory, Some(&at), english()).unwrap()
                };
                assert_eq!(layout, expected, "{name} {set:?}");
            }
        }
    }

    #[test]
    fn tick_labels_never_read_minus_zero() {
        assert_eq!(tick_label(-1e-17), tick_label(0.0));
        assert!(!tick_label(-1e-17).starts_with('-'));
        assert_eq!(tick_label(-0.5), "-0.5");
        assert_eq!(tick_label_in(-0.5, Language::Slovak), "-0,5");
        assert_eq!(
            tick_label_in(-1e-17, Language::Ukrainian),
            tick_label_in(0.0, Language::Ukrainian)
        );
    }

    #[test]
    fn projections_are_drawn_at_equal_scales() {
        let (x, y) = equal_scales((-1.0, 1.0), (-1.0, 1.0), (400, 200));
        assert_eq!((x, y), ((-2.0, 2.0), (-1.0, 1.0)));
        let (x, y) = equal_scales((0.0, 4.0), (0.0, 1.0), (200, 200));
        assert_eq!((x, y), ((0.0, 4.0), (-1.5, 2.5)));
        // In every figure: a metre is as many pixels across as up, within a pixel.
        let chain = crate::model::load_builtin("rr-paper").unwrap();
        let trajectory = chain.sample(&chain.grid()).unwrap();
        for set in [FigureSet::Fig4, FigureSet::Fig8] {
            let mut svg = String::new();
            let layout = {
                let root = SVGBackend::with_string(&mut svg, set.size()).into_drawing_area();
                draw_figure(&root, set, &trajectory, None, english()).unwrap()
            };
            for c in layout.charts.iter().filter(|c| c.kind == "plane") {
                let [l, t, r, b] = c.plot;
                let across = f64::from(r - l) / (c.x_range[1] - c.x_range[0]);
                let up = f64::from(b - t) / (c.y_range[1] - c.y_range[0]);
                assert!(
                    (across / up - 1.0).abs() < 0.01,
                    "{}: {across} / {up}",
                    c.title
                );
            }
        }
    }

    #[test]
    fn ranges_are_compared_bit_for_bit() {
        let chain = load_builtin("rr-paper").unwrap();
        let trajectory = chain.sample(&chain.grid()).unwrap();
        let a = figure_ranges(FigureSet::Fig11, &trajectory);
        assert_eq!(a.len(), 4);
        assert!(ChartRanges::same(
            &a,
            &figure_ranges(FigureSet::Fig11, &trajectory)
        ));
        let mut b = a.clone();
        b[3].y.0 = f64::from_bits(b[3].y.0.to_bits() + 1);
        assert!(!ChartRanges::same(&a, &b));
        assert!(!ChartRanges::same(&a, &a[..3]));
        let zero = [ChartRanges {
            x: (0.0, 1.0),
            y: (0.0, 1.0),
            z: None,
        }];
        let negative_zero = [ChartRanges {
            x: (-0.0, 1.0),
            ..zero[0]
        }];
        assert!(!ChartRanges::same(&zero, &negative_zero));
    }

    #[test]
    fn an_empty_trajectory_is_an_error_not_a_panic() {
        let empty = Trajectory::default();
        for set in FigureSet::ALL {
            assert_eq!(
                svg_figure(set, &empty, None, english()),
                Err(PlotError::NoSamples)
            );
        }
        let bad = Instant {
            t: f64::NAN,
            point: PointJet::default(),
        };
        let chain = load_builtin("rtt-paper").unwrap();
        let trajectory = chain
            .sample(&crate::kinematics::TimeGrid::single(2.0))
            .unwrap();
        for set in FigureSet::ALL {
            assert!(
                svg_figure(set, &trajectory, Some(&bad), english()).is_ok(),
                "{set:?}"
            );
        }
    }

    #[test]
    fn titles_follow_the_language() {
        use crate::i18n::{catalogue, Language};
        let chain = load_builtin("rr-paper").unwrap();
        let trajectory = chain.sample(&chain.grid()).unwrap();
        let sk = svg_figure(
            FigureSet::Fig4,
            &trajectory,
            None,
            catalogue(Language::Slovak),
        )
        .unwrap();
        assert!(sk.contains("Trajektória y1M = y1M(x1M)"));
        assert!(sk.contains("x1M [m]") && sk.contains("t [s]"));
        let uk = svg_figure(
            FigureSet::Fig11,
            &trajectory,
            None,
            catalogue(Language::Ukrainian),
        )
        .unwrap();
        assert!(uk.contains("Модуль |r1M|(t)"));
        let en = svg_figure(FigureSet::Fig4, &trajectory, None, english()).unwrap();
        assert!(en.contains("Trajectory y1M = y1M(x1M)"));
    }
}
