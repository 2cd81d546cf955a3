//! The 3D chart of the trajectory (and of the workspace): its view, axes and axis titles.

use glam::DVec3;
use plotters::coord::cartesian::Cartesian3d;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::flat::tick_label_in;
use super::layers::{plot_rect, Coord};
use super::{failed, text_style, PlotError};
use crate::i18n::Language;
use crate::plot::figure::{ChartSpec, Part, Quantity};

/// The 3D view of the trajectory: rotation about the vertical and elevation, radians.
const SPACE_YAW: f64 = 0.65;
const SPACE_PITCH: f64 = 0.35;

/// A 3D chart titled `title` over the ranges of x, y, z (the paper's z drawn up), its
/// axes and their titles drawn, seen as every 3D figure is: the trajectory's and the
/// workspace's.
fn space_chart<'a, DB: DrawingBackend>(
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
pub(in crate::plot) fn draw_space_axes<DB: DrawingBackend>(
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

/// plotters' 3D charts have y up: (x, y, z) of the paper is drawn at (x, z, y).
pub(in crate::plot) fn up_z(r: DVec3) -> (f64, f64, f64) {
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
