//! The workspace figure (the paper's "effector handling space"): the positions M reaches,
//! as a cloud of points in 3D and in the three projections x-y, x-z, y-z, each thinned to
//! one point per pixel ([`unique_pixels`]). Drawn for any plotters backend, like the
//! other figures: the page's canvas and the SVG export are the same picture.

use glam::DVec3;
use plotters::coord::Shift;
use plotters::prelude::*;

use super::decimate::unique_pixels;
use super::draw::{
    colour, draw_flat_axes, draw_space_axes, failed, on_white, up_z, ChartAxes, ChartLayout,
    ChartRanges, Coord, FigureLayout, FlatGrid, PlotError,
};
use super::figure::{ChartKind, ChartSpec, Part, Quantity, Rgb};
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
    on_white(root, "workspace", points.is_empty(), || {
        let space = ChartSpec {
            title: cat.text("figures.chart.workspace").to_string(),
            kind: ChartKind::Space,
            colour: Rgb::BLUE,
        };
        let planes =
            [(X, Y, Rgb::CYAN), (X, Z, Rgb::MAGENTA), (Y, Z, Rgb::GREEN)].map(|(x, y, colour)| {
                let (sx, sy) = (x.symbol(), y.symbol());
                ChartSpec {
                    title: cat.fill("figures.chart.projection", &[("x", &sx), ("y", &sy)]),
                    kind: ChartKind::Plane { x, y },
                    colour,
                }
            });
        std::iter::once(space)
            .chain(planes)
            .zip(root.split_evenly((2, 2)))
            .map(|(spec, area)| draw_cloud(&area, spec, points, cat.language()))
            .collect()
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

/// One chart of the workspace: its axes over the ranges of `points`, then the points,
/// one per pixel.
fn draw_cloud<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    spec: ChartSpec,
    points: &[DVec3],
    language: Language,
) -> Result<ChartLayout, PlotError> {
    let range = |q: Quantity| padded_range(points.iter().map(|p| q.of(*p)));
    let (plot, coord, ranges) = match spec.kind {
        ChartKind::Plane { x, y } => {
            let ranges = ChartRanges {
                x: range(x),
                y: range(y),
                z: None,
            };
            draw_flat_axes(area, &spec, &ranges, CLOUD_GRID, language)?
        }
        _ => {
            let [x, y, z] = [X, Y, Z].map(range);
            let (plot, coord) = draw_space_axes(area, &spec, (x, y, z), language)?;
            (plot, coord, ChartRanges { x, y, z: Some(z) })
        }
    };
    let axes = ChartAxes {
        spec,
        ranges,
        plot,
        coord,
    };
    let style = colour(axes.spec.colour);
    let drawn = match (&axes.coord, axes.spec.kind) {
        (Coord::Flat(c), ChartKind::Plane { x, y }) => {
            let cloud = points.iter().map(|p| (x.of(*p), y.of(*p)));
            draw_pixels(&axes.area(area, c.clone()), cloud, style, plot)?
        }
        (Coord::Space(c), _) => {
            let cloud = points.iter().map(|p| up_z(*p));
            draw_pixels(&axes.area(area, c.clone()), cloud, style, plot)?
        }
        (Coord::Flat(_), _) => 0,
    };
    Ok(axes.layout(drawn, None))
}

/// The projections' axes: six tick labels along each, the minor grid lines as plotters
/// draws them, each axis over its own range.
const CLOUD_GRID: FlatGrid = FlatGrid {
    x_labels: 6,
    light_lines: 10,
    equal: false,
};

/// The `points` as pixels of `style` in `area`, one per pixel of its rectangle `rect`
/// ([`unique_pixels`]); how many were drawn.
fn draw_pixels<DB: DrawingBackend, CT: CoordTranslate>(
    area: &DrawingArea<DB, CT>,
    points: impl IntoIterator<Item = CT::From>,
    style: RGBColor,
    rect: [i32; 4],
) -> Result<usize, PlotError>
where
    CT::From: Copy,
{
    let kept = unique_pixels(points, |p| Some(area.map_coordinate(p)), rect);
    for p in &kept {
        area.draw(&Pixel::new(*p, style)).map_err(failed)?;
    }
    Ok(kept.len())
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
