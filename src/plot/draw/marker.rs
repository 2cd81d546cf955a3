//! The marker at the current time.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::layers::{inside, ChartAxes, Coord};
use super::space::up_z;
use super::{colour, failed, ChartRanges, Instant, PlotError};
use crate::plot::figure::{ChartKind, Rgb};

/// Radius of the marker at the current time, in pixels.
const MARKER_RADIUS: i32 = 5;

/// The marker's red dot at `p`.
fn dot<C>(p: C) -> Circle<C, i32> {
    Circle::new(p, MARKER_RADIUS, colour(Rgb::MARKER).filled())
}

/// The marker of one chart at `at` (and, against time, a faint line at t), if it falls
/// inside the chart; where its centre is.
pub(super) fn draw_chart_marker<DB: DrawingBackend>(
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
