//! The three layers of a chart (axes, curve, marker) and what the axes hand over to the
//! other two: where the plotting area is and its coordinates.

use plotters::coord::cartesian::{Cartesian2d, Cartesian3d};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;

use super::flat::{draw_flat_axes, FlatGrid};
use super::space::draw_space_axes;
use super::{
    draw_chart_curve, draw_chart_marker, ChartLayout, ChartRanges, FigureLayout, Instant,
    PlotError, Thinning,
};
use crate::i18n::{Catalogue, Language};
use crate::kinematics::Trajectory;
use crate::plot::figure::{ChartKind, ChartSpec, FigureSet};
use crate::plot::shared::Shared;

/// The coordinates of a chart whose axes are drawn.
#[derive(Clone)]
pub(in crate::plot) enum Coord {
    /// A 2D chart.
    Flat(Cartesian2d<RangedCoordf64, RangedCoordf64>),
    /// A 3D chart (plotters' y up: the paper's (x, y, z) is drawn at (x, z, y)).
    Space(Cartesian3d<RangedCoordf64, RangedCoordf64, RangedCoordf64>),
}

/// A chart whose axes are drawn: what its curve and its marker need to be drawn over them,
/// on the same backend or on another of the same kind and size.
#[derive(Clone)]
pub(in crate::plot) struct ChartAxes {
    pub(in crate::plot) spec: ChartSpec,
    pub(in crate::plot) ranges: ChartRanges,
    /// The plotting area in backend pixels: left, top, right, bottom.
    pub(in crate::plot) plot: [i32; 4],
    pub(in crate::plot) coord: Coord,
}

/// The axes of every chart of a figure, as [`draw_axes`] drew them: where each plotting
/// area is and its coordinates, so that [`draw_curves`] and [`draw_markers`] can draw over
/// them, on the same backend or over a copy of its pixels (the page's cached axes).
#[derive(Clone)]
pub struct FigureAxes {
    set: FigureSet,
    pub(in crate::plot) charts: Vec<ChartAxes>,
}

impl ChartAxes {
    pub(in crate::plot) fn layout(&self, points: usize, marker: Option<[i32; 2]>) -> ChartLayout {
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
    pub(in crate::plot) fn area<DB: DrawingBackend, CT: CoordTranslate>(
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

/// Layer 1 of [`draw_figure_thinned`](super::draw_figure_thinned): the axes of every
/// chart of `set` with the `ranges` of [`figure_ranges`](super::figure_ranges) (titles,
/// frames, grids, ticks and labels) onto `root`, which is not filled first.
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

/// Layer 1 again, for new `ranges`, over the axes `axes` drew on `root` for the ranges
/// `old`: only the charts whose ranges changed (bit for bit) are drawn anew, each over its
/// own area filled white first; the others' pixels are kept. How many were drawn.
///
/// # Errors
/// [`PlotError::Drawing`] if the backend fails.
pub fn redraw_axes<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    axes: &mut FigureAxes,
    old: &[ChartRanges],
    ranges: &[ChartRanges],
    cat: &'static Catalogue,
) -> Result<usize, PlotError> {
    let set = axes.set;
    let mut drawn = 0;
    for (k, ((spec, area), r)) in set
        .charts_in(cat)
        .into_iter()
        .zip(root.split_evenly(set.grid()))
        .zip(ranges)
        .enumerate()
    {
        let kept = old.get(k).is_some_and(|o| ChartRanges::same(&[*o], &[*r]));
        if kept && k < axes.charts.len() {
            continue;
        }
        area.fill(&WHITE).map_err(super::failed)?;
        let chart = draw_chart_axes(&area, spec, *r, cat.language())?;
        if let Some(c) = axes.charts.get_mut(k) {
            *c = chart;
        } else {
            axes.charts.push(chart);
        }
        drawn += 1;
    }
    axes.charts.truncate(ranges.len());
    Ok(drawn)
}

/// Layer 2 of [`draw_figure_thinned`](super::draw_figure_thinned): the curve of each
/// chart of `axes` onto `root` (whose pixels are those `axes` were drawn on); the number
/// of vertices of each. Curves thinned for another figure of the trajectory are taken
/// from `shared`.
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

/// Layer 3 of [`draw_figure_thinned`](super::draw_figure_thinned): the marker of each
/// chart of `axes` at `at` onto `root`; where each is (`None` where it falls outside its
/// chart, or `at` is `None`).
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
pub(in crate::plot) fn plot_rect<DB: DrawingBackend, CT: CoordTranslate>(
    area: &DrawingArea<DB, CT>,
) -> [i32; 4] {
    let (left, top) = area.get_base_pixel();
    let (w, h) = area.dim_in_pixel();
    let (w, h) = (i32::try_from(w).unwrap_or(0), i32::try_from(h).unwrap_or(0));
    [left, top, left + w, top + h]
}

pub(super) fn inside(v: f64, (lo, hi): (f64, f64)) -> bool {
    v.is_finite() && v >= lo && v <= hi
}

/// The axes of one chart in its `area`.
pub(super) fn draw_chart_axes<DB: DrawingBackend>(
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
        (ChartKind::Time(_), _) => draw_flat_axes(area, &spec, &ranges, FlatGrid::TIME, language)?,
        _ => draw_flat_axes(area, &spec, &ranges, FlatGrid::PROJECTION, language)?,
    };
    Ok(ChartAxes {
        spec,
        ranges,
        plot,
        coord,
    })
}
