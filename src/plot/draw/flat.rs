//! The axes of a 2D chart: a quantity against time, or a projection of the trajectory at
//! equal scales; and the tick labels of every chart.

use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;

use super::layers::{plot_rect, Coord};
use super::{equal_scales, failed, text_style, ChartRanges, PlotError, TEXT};
use crate::i18n::Language;
use crate::plot::figure::ChartSpec;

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

/// How the axes of a 2D chart are drawn.
#[derive(Debug, Clone, Copy)]
pub(in crate::plot) struct FlatGrid {
    /// At most this many tick labels along x (six along y).
    pub x_labels: usize,
    /// At most this many minor grid lines between two labels.
    pub light_lines: usize,
    /// At equal scales along x and y (the ranges are widened to it).
    pub equal: bool,
}

impl FlatGrid {
    /// A quantity against time: major grid lines only, as MATLAB's `grid on` (and a
    /// tenth of the strokes).
    pub(super) const TIME: Self = Self {
        x_labels: 7,
        light_lines: 1,
        equal: false,
    };
    /// A trajectory's projection: a metre is as long across as up (a circle is round).
    pub(super) const PROJECTION: Self = Self {
        x_labels: 6,
        light_lines: 1,
        equal: true,
    };
}

/// The axes of a 2D chart (a quantity against time, or against another) drawn as `grid`
/// says. The ranges drawn are returned.
pub(in crate::plot) fn draw_flat_axes<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    spec: &ChartSpec,
    ranges: &ChartRanges,
    grid: FlatGrid,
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
    if grid.equal {
        let (x, y) = equal_scales(ranges.x, ranges.y, chart.plotting_area().dim_in_pixel());
        drawn = ChartRanges { x, y, z: None };
        chart = build((x, y))?;
    }
    chart
        .configure_mesh()
        .x_desc(spec.x_label())
        .y_desc(spec.y_label())
        .max_light_lines(grid.light_lines)
        .x_labels(grid.x_labels)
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
