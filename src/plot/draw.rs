//! Drawing a figure with plotters, for any backend: the page's canvas, an SVG string.
//!
//! Every chart has its title, axis labels with units, a grid, the curve thinned to the
//! pixels it is drawn into, and a red marker at the current time.

use std::fmt;

use glam::DVec3;
use plotters::coord::cartesian::Cartesian3d;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use serde::Serialize;

use super::decimate::{dedupe_pixels, min_max_per_column, thin_by_distance};
use super::figure::{ChartKind, ChartSpec, FigureSet, Part, Quantity, Rgb};
use super::range::{padded_range, time_range};
use crate::kinematics::{PointJet, Trajectory};

/// The font of titles and labels (the browser's or the SVG viewer's sans-serif).
const FONT: &str = "sans-serif";
/// Radius of the marker at the current time, in pixels.
const MARKER_RADIUS: i32 = 5;
/// The 3D view of the trajectory: rotation about the vertical and elevation, radians.
pub(super) const SPACE_YAW: f64 = 0.65;
pub(super) const SPACE_PITCH: f64 = 0.35;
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
            super::figure::Vector::Position => self.point.r,
            super::figure::Vector::Velocity => self.point.v,
            super::figure::Vector::Acceleration => self.point.a,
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
}

impl fmt::Display for PlotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NoSamples => {
                f.write_str("there is nothing to plot: the trajectory has no samples")
            }
            Self::Drawing(e) => write!(f, "the figure cannot be drawn: {e}"),
        }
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
) -> Result<FigureLayout, PlotError> {
    draw_figure_thinned(root, set, trajectory, at, Thinning::PerPixel)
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
/// # Errors
/// As [`draw_figure`].
pub fn draw_figure_thinned<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    set: FigureSet,
    trajectory: &Trajectory,
    at: Option<&Instant>,
    thinning: Thinning,
) -> Result<FigureLayout, PlotError> {
    root.fill(&WHITE).map_err(failed)?;
    if trajectory.is_empty() {
        root.present().map_err(failed)?;
        return Err(PlotError::NoSamples);
    }
    let at = at.filter(|i| i.t.is_finite());
    let mut charts = Vec::new();
    let specs = set.charts();
    for (spec, area) in specs.iter().zip(root.split_evenly(set.grid())) {
        let layout = match spec.kind {
            ChartKind::Time(q) => draw_time(&area, spec, q, trajectory, at, thinning),
            ChartKind::Plane { x, y } => draw_plane(&area, spec, (x, y), trajectory, at, thinning),
            ChartKind::Space => draw_space(&area, spec, trajectory, at, thinning),
        }?;
        charts.push(layout);
    }
    root.present().map_err(failed)?;
    Ok(FigureLayout {
        figure: set.id(),
        charts,
    })
}

/// The figure `set` as an SVG document of [`FigureSet::size`].
///
/// # Errors
/// As [`draw_figure`].
///
/// # Examples
/// ```
/// use chainlab::plot::{svg_figure, FigureSet};
/// let chain = chainlab::model::load_builtin("rr-paper")?;
/// let trajectory = chain.sample(&chain.grid())?;
/// let svg = svg_figure(FigureSet::Fig4, &trajectory, None)?;
/// assert!(svg.starts_with("<svg") && svg.contains("x1M = x1M(t)"));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn svg_figure(
    set: FigureSet,
    trajectory: &Trajectory,
    at: Option<&Instant>,
) -> Result<String, PlotError> {
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, set.size()).into_drawing_area();
        draw_figure(&root, set, trajectory, at)?;
    }
    Ok(out)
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

fn draw_time<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    spec: &ChartSpec,
    q: Quantity,
    trajectory: &Trajectory,
    at: Option<&Instant>,
    thinning: Thinning,
) -> Result<ChartLayout, PlotError> {
    let n = trajectory.len();
    let xr = time_range(&trajectory.t);
    let yr = padded_range((0..n).map(|k| q.at(trajectory, k)));
    let mut chart = ChartBuilder::on(area)
        .caption(&spec.title, text_style(15))
        .margin(8)
        .margin_right(16)
        .x_label_area_size(38)
        .y_label_area_size(62)
        .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
        .map_err(failed)?;
    chart
        .configure_mesh()
        .x_desc(spec.x_label())
        .y_desc(spec.y_label())
        // Major grid lines only, as MATLAB's `grid on` (and a tenth of the strokes).
        .max_light_lines(1)
        .x_labels(7)
        .y_labels(6)
        .label_style(text_style(11))
        .axis_desc_style(text_style(12))
        .axis_style(TEXT)
        .draw()
        .map_err(failed)?;
    let (columns, _) = chart.plotting_area().dim_in_pixel();
    let points = match thinning {
        Thinning::PerPixel => {
            min_max_per_column(n, |k| trajectory.t[k], |k| q.at(trajectory, k), xr, columns)
        }
        Thinning::None => (0..n)
            .map(|k| (trajectory.t[k], q.at(trajectory, k)))
            .collect(),
    };
    let drawn = points.len();
    chart
        .draw_series(LineSeries::new(points, colour(spec.colour).stroke_width(2)))
        .map_err(failed)?;
    let mut marker = None;
    if let Some(i) = at {
        let y = i.value(q);
        if inside(i.t, xr) && inside(y, yr) {
            let line = PathElement::new(
                vec![(i.t, yr.0), (i.t, yr.1)],
                colour(Rgb::MARKER).mix(0.35).stroke_width(1),
            );
            chart.draw_series(std::iter::once(line)).map_err(failed)?;
            chart
                .draw_series(std::iter::once(Circle::new(
                    (i.t, y),
                    MARKER_RADIUS,
                    colour(Rgb::MARKER).filled(),
                )))
                .map_err(failed)?;
            let (px, py) = chart.backend_coord(&(i.t, y));
            marker = Some([px, py]);
        }
    }
    Ok(ChartLayout {
        title: spec.title.clone(),
        kind: "time",
        plot: plot_rect(chart.plotting_area()),
        x_range: [xr.0, xr.1],
        y_range: [yr.0, yr.1],
        colour: spec.colour.to_hex(),
        points: drawn,
        marker,
    })
}

fn draw_plane<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    spec: &ChartSpec,
    (qx, qy): (Quantity, Quantity),
    trajectory: &Trajectory,
    at: Option<&Instant>,
    thinning: Thinning,
) -> Result<ChartLayout, PlotError> {
    let n = trajectory.len();
    let xr = padded_range((0..n).map(|k| qx.at(trajectory, k)));
    let yr = padded_range((0..n).map(|k| qy.at(trajectory, k)));
    let mut chart = ChartBuilder::on(area)
        .caption(&spec.title, text_style(15))
        .margin(8)
        .margin_right(16)
        .x_label_area_size(38)
        .y_label_area_size(62)
        .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
        .map_err(failed)?;
    chart
        .configure_mesh()
        .x_desc(spec.x_label())
        .y_desc(spec.y_label())
        .max_light_lines(1)
        .x_labels(6)
        .y_labels(6)
        .label_style(text_style(11))
        .axis_desc_style(text_style(12))
        .axis_style(TEXT)
        .draw()
        .map_err(failed)?;
    let point = |k| (qx.at(trajectory, k), qy.at(trajectory, k));
    let points = match thinning {
        Thinning::PerPixel => dedupe_pixels(n, point, |p| {
            (p.0.is_finite() && p.1.is_finite()).then(|| chart.backend_coord(p))
        }),
        Thinning::None => (0..n).map(point).collect(),
    };
    let drawn = points.len();
    chart
        .draw_series(LineSeries::new(points, colour(spec.colour).stroke_width(2)))
        .map_err(failed)?;
    let mut marker = None;
    if let Some(i) = at {
        let p = (i.value(qx), i.value(qy));
        if inside(p.0, xr) && inside(p.1, yr) {
            chart
                .draw_series(std::iter::once(Circle::new(
                    p,
                    MARKER_RADIUS,
                    colour(Rgb::MARKER).filled(),
                )))
                .map_err(failed)?;
            let (px, py) = chart.backend_coord(&p);
            marker = Some([px, py]);
        }
    }
    Ok(ChartLayout {
        title: spec.title.clone(),
        kind: "plane",
        plot: plot_rect(chart.plotting_area()),
        x_range: [xr.0, xr.1],
        y_range: [yr.0, yr.1],
        colour: spec.colour.to_hex(),
        points: drawn,
        marker,
    })
}

/// plotters' 3D charts have y up: (x, y, z) of the paper is drawn at (x, z, y).
pub(super) fn up_z(r: DVec3) -> (f64, f64, f64) {
    (r.x, r.z, r.y)
}

fn draw_space<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    spec: &ChartSpec,
    trajectory: &Trajectory,
    at: Option<&Instant>,
    thinning: Thinning,
) -> Result<ChartLayout, PlotError> {
    let r = &trajectory.r;
    let [xr, yr, zr] = [Part::X, Part::Y, Part::Z]
        .map(|p| padded_range(r.iter().map(|v| Quantity::position(p).of(*v))));
    let mut chart = ChartBuilder::on(area)
        .caption(&spec.title, text_style(15))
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
        .draw()
        .map_err(failed)?;
    draw_space_labels(&chart, area, (xr, yr, zr))?;
    let coord = chart.as_coord_spec();
    // Plotters rounds to whole pixels in 3D before projecting: points closer than
    // SPACE_STEP pixels are dropped so that the rounding does not show as jitter.
    let points = match thinning {
        Thinning::PerPixel => thin_by_distance(
            r.len(),
            |k| up_z(r[k]),
            |p| (p.0.is_finite() && p.1.is_finite() && p.2.is_finite()).then(|| coord.translate(p)),
            SPACE_STEP,
        ),
        Thinning::None => r.iter().map(|v| up_z(*v)).collect(),
    };
    let drawn = points.len();
    chart
        .draw_series(LineSeries::new(points, colour(spec.colour).stroke_width(2)))
        .map_err(failed)?;
    let mut marker = None;
    if let Some(i) = at {
        let p = i.point.r;
        if inside(p.x, xr) && inside(p.y, yr) && inside(p.z, zr) {
            chart
                .draw_series(std::iter::once(Circle::new(
                    up_z(p),
                    MARKER_RADIUS,
                    colour(Rgb::MARKER).filled(),
                )))
                .map_err(failed)?;
            let (px, py) = chart.as_coord_spec().translate(&up_z(p));
            marker = Some([px, py]);
        }
    }
    Ok(ChartLayout {
        title: spec.title.clone(),
        kind: "space",
        plot: plot_rect(chart.plotting_area()),
        x_range: [xr.0, xr.1],
        y_range: [yr.0, yr.1],
        colour: spec.colour.to_hex(),
        points: drawn,
        marker,
    })
}

/// The axis titles of a 3D chart: x1M and y1M beside the bottom edge nearest the viewer
/// along their axes, z1M above the leftmost vertical edge.
pub(super) fn draw_space_labels<DB: DrawingBackend, X, Y, Z>(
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
    fn every_figure_of_every_paper_model_draws_into_svg() {
        for name in ["rr-paper", "rtt-paper", "rrtr-basket"] {
            let chain = load_builtin(name).unwrap();
            let trajectory = chain.sample(&chain.grid()).unwrap();
            let at = instant(&chain, 10.0);
            for set in FigureSet::ALL {
                let svg = svg_figure(set, &trajectory, Some(&at)).unwrap();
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
            draw_figure(&root, FigureSet::Fig4, &trajectory, Some(&at)).unwrap()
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
    fn an_empty_trajectory_is_an_error_not_a_panic() {
        let empty = Trajectory::default();
        for set in FigureSet::ALL {
            assert_eq!(svg_figure(set, &empty, None), Err(PlotError::NoSamples));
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
            assert!(svg_figure(set, &trajectory, Some(&bad)).is_ok(), "{set:?}");
        }
    }
}
