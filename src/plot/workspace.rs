//! The workspace figure (the paper's "effector handling space"): the positions M reaches,
//! as a cloud of points in 3D and in the three projections x-y, x-z, y-z, each thinned to
//! one point per pixel ([`unique_pixels`]). Drawn for any plotters backend, like the
//! other figures: the page's canvas and the SVG export are the same picture.

use glam::DVec3;
use plotters::coord::Shift;
use plotters::prelude::*;

use super::decimate::unique_pixels;
use super::draw::{
    colour, failed, plot_rect, space_chart, text_style, tick_label_in, up_z, ChartLayout,
    FigureLayout, PlotError, TEXT,
};
use super::figure::{Part, Quantity, Rgb};
use super::range::padded_range;
use crate::i18n::{Catalogue, Language};

/// The workspace figure's size in pixels (width, height): four charts, 2 × 2.
pub const WORKSPACE_SIZE: (u32, u32) = (960, 640);

const X: Quantity = Quantity::position(Part::X);
const Y: Quantity = Quantity::position(Part::Y);
const Z: Quantity = Quantity::position(Part::Z);

/// Draws the workspace `points` (r_1M of each lattice point) onto `root`, filled white
/// first: "Workspace of point M" in 3D, then the projections y1M(x1M), z1M(x1M), z1M(y1M),
/// titled in the language of `cat`.
///
/// # Errors
/// [`PlotError::NoSamples`] when there are no points yet (the area is left white), or
/// [`PlotError::Drawing`] if the backend fails.
pub fn draw_workspace<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    points: &[DVec3],
    cat: &'static Catalogue,
) -> Result<FigureLayout, PlotError> {
    root.fill(&WHITE).map_err(failed)?;
    if points.is_empty() {
        root.present().map_err(failed)?;
        return Err(PlotError::NoSamples);
    }
    let areas = root.split_evenly((2, 2));
    let mut charts = Vec::with_capacity(4);
    if let Some(area) = areas.first() {
        charts.push(draw_cloud_space(area, points, cat)?);
    }
    for ((qx, qy, c), area) in [(X, Y, Rgb::CYAN), (X, Z, Rgb::MAGENTA), (Y, Z, Rgb::GREEN)]
        .into_iter()
        .zip(areas.iter().skip(1))
    {
        let (x, y) = (qx.symbol(), qy.symbol());
        let title = cat.fill("figures.chart.projection", &[("x", &x), ("y", &y)]);
        charts.push(draw_cloud_plane(
            area,
            &title,
            (qx, qy),
            c,
            points,
            cat.language(),
        )?);
    }
    root.present().map_err(failed)?;
    Ok(FigureLayout {
        figure: "workspace",
        charts,
    })
}

/// The workspace figure as an SVG document of [`WORKSPACE_SIZE`].
///
/// # Errors
/// As [`draw_workspace`].
///
/// # Examples
/// ```
/// use chainlab::plot::svg_workspace;
/// use chainlab::scene::Workspace;
/// let chain = chainlab::model::load_builtin("rtt-paper")?;
/// let mut w = Workspace::new(&chain, 1_000);
/// w.next_chunk(1_000);
/// let svg = svg_workspace(w.points(), chainlab::i18n::english())?;
/// assert!(svg.contains("Workspace of point M") && svg.contains("Projection z1M(y1M)"));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn svg_workspace(points: &[DVec3], cat: &'static Catalogue) -> Result<String, PlotError> {
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, WORKSPACE_SIZE).into_drawing_area();
        draw_workspace(&root, points, cat)?;
    }
    Ok(out)
}

fn draw_cloud_plane<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    (qx, qy): (Quantity, Quantity),
    c: Rgb,
    points: &[DVec3],
    language: Language,
) -> Result<ChartLayout, PlotError> {
    let xr = padded_range(points.iter().map(|p| qx.of(*p)));
    let yr = padded_range(points.iter().map(|p| qy.of(*p)));
    let mut chart = ChartBuilder::on(area)
        .caption(title, text_style(15))
        .margin(8)
        .margin_right(16)
        .x_label_area_size(38)
        .y_label_area_size(62)
        .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
        .map_err(failed)?;
    chart
        .configure_mesh()
        .x_desc(qx.label())
        .y_desc(qy.label())
        .x_labels(6)
        .y_labels(6)
        .x_label_formatter(&|v| tick_label_in(*v, language))
        .y_label_formatter(&|v| tick_label_in(*v, language))
        .label_style(text_style(11))
        .axis_desc_style(text_style(12))
        .axis_style(TEXT)
        .draw()
        .map_err(failed)?;
    let rect = plot_rect(chart.plotting_area());
    let kept = unique_pixels(
        points.iter().map(|p| (qx.of(*p), qy.of(*p))),
        |p| Some(chart.backend_coord(p)),
        rect,
    );
    let drawn = kept.len();
    let style = colour(c);
    chart
        .draw_series(kept.into_iter().map(|p| Pixel::new(p, style)))
        .map_err(failed)?;
    Ok(ChartLayout {
        title: title.to_string(),
        kind: "plane",
        plot: rect,
        x_range: [xr.0, xr.1],
        y_range: [yr.0, yr.1],
        colour: c.to_hex(),
        points: drawn,
        marker: None,
    })
}

fn draw_cloud_space<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    points: &[DVec3],
    cat: &'static Catalogue,
) -> Result<ChartLayout, PlotError> {
    let title = cat.text("figures.chart.workspace");
    let c = Rgb::BLUE;
    let [xr, yr, zr] = [X, Y, Z].map(|q| padded_range(points.iter().map(|p| q.of(*p))));
    let mut chart = space_chart(area, title, (xr, yr, zr), cat.language())?;
    let rect = plot_rect(chart.plotting_area());
    let coord = chart.as_coord_spec();
    let kept = unique_pixels(
        points.iter().map(|p| up_z(*p)),
        |p| Some(coord.translate(p)),
        rect,
    );
    let drawn = kept.len();
    let style = colour(c);
    chart
        .draw_series(kept.into_iter().map(|p| Pixel::new(p, style)))
        .map_err(failed)?;
    Ok(ChartLayout {
        title: title.to_string(),
        kind: "space",
        plot: rect,
        x_range: [xr.0, xr.1],
        y_range: [yr.0, yr.1],
        colour: c.to_hex(),
        points: drawn,
        marker: None,
    })
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use crate::model::load_builtin;
    use crate::scene::Workspace;

    #[test]
    fn the_workspace_figure_has_four_charts_of_one_point_per_pixel() {
        let chain = load_builtin("rtt-paper").unwrap();
        let mut w = Workspace::new(&chain, 200_000);
        while !w.next_chunk(50_000).is_done() {}
        let mut svg = String::new();
        let layout = {
            let root = SVGBackend::with_string(&mut svg, WORKSPACE_SIZE).into_drawing_area();
            draw_workspace(&root, w.points(), crate::i18n::english()).unwrap()
        };
        assert_eq!(layout.figure, "workspace");
        assert_eq!(layout.charts.len(), 4);
        assert_eq!(layout.charts[0].kind, "space");
        for c in &layout.charts {
            let [l, t, r, b] = c.plot;
            let pixels = usize::try_from((r - l) * (b - t)).unwrap();
            assert!(
                c.points > 500 && c.points <= pixels,
                "{}: {}",
                c.title,
                c.points
            );
            assert!(c.points < w.points().len() / 4, "{}: not thinned", c.title);
        }
        // x1M-y1M: the annulus 0.5 ≤ r ≤ 3.5 m around the base.
        let xy = &layout.charts[1];
        assert!(
            xy.x_range[0] < -3.4 && xy.x_range[1] > 3.4,
            "{:?}",
            xy.x_range
        );
        for title in [
            "Workspace of point M",
            "Projection y1M(x1M)",
            "x1M [m]",
            "z1M [m]",
        ] {
            assert!(svg.contains(title), "{title}");
        }
        assert_eq!(
            svg_workspace(&[], crate::i18n::english()),
            Err(PlotError::NoSamples)
        );
    }
}
