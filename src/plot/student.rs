//! The student's answer for r_1M, v_1M or a_1M drawn over a figure: a dashed curve in
//! every chart that plots that vector, beside the true curve, clipped to the plotting
//! area (the axes stay the truth's).

use std::sync::Arc;

use glam::DVec3;
use plotters::coord::Shift;
use plotters::prelude::*;

use super::draw::{failed, up_z, ChartAxes, Coord, FigureAxes, PlotError};
use super::figure::{ChartKind, Rgb, Vector};

/// The colour of the student's curves (and of their frame in the 3D view): purple, a
/// colour no true curve has.
pub const STUDENT: Rgb = Rgb(123, 31, 162);
/// A dash and the gap after it, in pixels.
const DASH: f64 = 7.0;
const GAP: f64 = 5.0;

/// A vector the student wrote, over the trajectory's time grid (one point a sample, NaN
/// where it is not drawn).
#[derive(Debug, Clone, PartialEq)]
pub struct StudentCurve {
    /// Which vector it answers.
    pub vector: Vector,
    /// Its value at each sample of the grid (shared: the page hands it to every figure).
    pub points: Arc<[DVec3]>,
}

impl StudentCurve {
    /// Whether `self` and `other` are the same curve: the same points, or the same copy.
    #[must_use]
    pub fn same(&self, other: &Self) -> bool {
        self.vector == other.vector
            && (Arc::ptr_eq(&self.points, &other.points) || self.points == other.points)
    }
}

/// Draws `curve` dashed over every chart of `axes` that plots its vector (`times`: the
/// trajectory's); how many dashes each chart got.
///
/// # Errors
/// [`PlotError::Drawing`] if the backend fails.
pub fn draw_student<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    axes: &FigureAxes,
    times: &[f64],
    curve: &StudentCurve,
) -> Result<Vec<usize>, PlotError> {
    axes.charts
        .iter()
        .map(|c| draw_chart_student(root, c, times, curve))
        .collect()
}

pub(super) fn draw_chart_student<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    axes: &ChartAxes,
    times: &[f64],
    curve: &StudentCurve,
) -> Result<usize, PlotError> {
    let n = times.len().min(curve.points.len());
    let pixels: Vec<Option<(f64, f64)>> = match (&axes.coord, axes.spec.kind) {
        (Coord::Flat(coord), ChartKind::Time(q)) if q.vector == curve.vector => (0..n)
            .map(|k| {
                let v = q.of(curve.points[k]);
                v.is_finite().then(|| coord.translate(&(times[k], v)))
            })
            .map(|p| p.map(|(x, y)| (f64::from(x), f64::from(y))))
            .collect(),
        (Coord::Flat(coord), ChartKind::Plane { x, y })
            if x.vector == curve.vector && y.vector == curve.vector =>
        {
            (0..n)
                .map(|k| {
                    let p = (x.of(curve.points[k]), y.of(curve.points[k]));
                    (p.0.is_finite() && p.1.is_finite()).then(|| coord.translate(&p))
                })
                .map(|p| p.map(|(x, y)| (f64::from(x), f64::from(y))))
                .collect()
        }
        (Coord::Space(coord), ChartKind::Space) if curve.vector == Vector::Position => (0..n)
            .map(|k| {
                let p = curve.points[k];
                p.is_finite().then(|| coord.translate(&up_z(p)))
            })
            .map(|p| p.map(|(x, y)| (f64::from(x), f64::from(y))))
            .collect(),
        _ => return Ok(0),
    };
    let [l, t, r, b] = axes.plot.map(f64::from);
    let inside = |p: &(f64, f64)| p.0 >= l && p.0 <= r && p.1 >= t && p.1 <= b;
    let dashes = dashes(pixels.into_iter().map(|p| p.filter(inside)));
    let style = ShapeStyle::from(&RGBColor(STUDENT.0, STUDENT.1, STUDENT.2)).stroke_width(2);
    for dash in &dashes {
        #[allow(clippy::cast_possible_truncation)] // ok: pixel coordinates
        let points: Vec<(i32, i32)> = dash
            .iter()
            .map(|p| (p.0.round() as i32, p.1.round() as i32))
            .collect();
        root.draw(&PathElement::new(points, style))
            .map_err(failed)?;
    }
    Ok(dashes.len())
}

/// A polyline of pixels (`None`: a gap) cut into dashes of [`DASH`] pixels with gaps of
/// [`GAP`], the pattern running on along the curve.
#[must_use]
pub fn dashes(pixels: impl IntoIterator<Item = Option<(f64, f64)>>) -> Vec<Vec<(f64, f64)>> {
    let mut out: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut dash: Vec<(f64, f64)> = Vec::new();
    // Where along the pattern (0..DASH + GAP) the last point is.
    let mut phase = 0.0_f64;
    let mut last: Option<(f64, f64)> = None;
    let close = |dash: &mut Vec<(f64, f64)>, out: &mut Vec<Vec<(f64, f64)>>| {
        if dash.len() >= 2 {
            out.push(std::mem::take(dash));
        } else {
            dash.clear();
        }
    };
    for p in pixels {
        let Some(p) = p else {
            close(&mut dash, &mut out);
            last = None;
            continue;
        };
        let Some(mut a) = last else {
            last = Some(p);
            if phase < DASH {
                dash.push(p);
            }
            continue;
        };
        let mut rest = (p.0 - a.0).hypot(p.1 - a.1);
        if rest < 0.5 {
            continue;
        }
        while rest > 0.0 {
            let on = phase < DASH;
            let to_edge = if on { DASH - phase } else { DASH + GAP - phase };
            let step = to_edge.min(rest);
            let f = step / rest;
            let b = (a.0 + f * (p.0 - a.0), a.1 + f * (p.1 - a.1));
            if on {
                if dash.is_empty() {
                    dash.push(a);
                }
                dash.push(b);
            }
            phase += step;
            rest -= step;
            a = b;
            if phase >= DASH + GAP - 1e-9 {
                phase = 0.0;
            } else if on && phase >= DASH - 1e-9 {
                close(&mut dash, &mut out);
            }
        }
        last = Some(p);
    }
    close(&mut dash, &mut out);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// rr-paper's trajectory, and a wrong r_1M: half the true one (inside every chart).
    #[allow(clippy::unwrap_used)]
    fn rr_paper_and_half_its_r_1m() -> (crate::kinematics::Trajectory, StudentCurve) {
        let chain = crate::model::load_builtin("rr-paper").unwrap();
        let trajectory = chain.sample(&chain.grid()).unwrap();
        let half: Vec<DVec3> = trajectory.r.iter().map(|r| 0.5 * *r).collect();
        let curve = StudentCurve {
            vector: Vector::Position,
            points: Arc::from(half),
        };
        (trajectory, curve)
    }

    #[test]
    fn a_straight_line_is_cut_into_dashes_and_gaps() {
        let line = (0..=24).map(|x| Some((f64::from(x), 0.0)));
        let d = dashes(line);
        assert_eq!(d.len(), 2, "{d:?}");
        assert_eq!(d[0].first(), Some(&(0.0, 0.0)));
        assert_eq!(d[0].last(), Some(&(7.0, 0.0)));
        assert_eq!(d[1].first(), Some(&(12.0, 0.0)));
        assert_eq!(d[1].last(), Some(&(19.0, 0.0)));
        let longer = dashes((0..=30).map(|x| Some((f64::from(x), 0.0))));
        assert_eq!(longer.len(), 3);
        assert_eq!(
            longer[2],
            vec![
                (24.0, 0.0),
                (25.0, 0.0),
                (26.0, 0.0),
                (27.0, 0.0),
                (28.0, 0.0),
                (29.0, 0.0),
                (30.0, 0.0)
            ]
        );
    }

    #[test]
    #[allow(clippy::unwrap_used)]
    fn a_wrong_r_1m_is_drawn_dashed_inside_every_position_chart_only() {
        use crate::plot::{draw_axes, figure_ranges, FigureSet};
        let (trajectory, curve) = rr_paper_and_half_its_r_1m();
        for (set, charts_with) in [(FigureSet::Fig4, 3), (FigureSet::Velocity, 0)] {
            let mut svg = String::new();
            let dashes = {
                let root = plotters::backend::SVGBackend::with_string(&mut svg, set.size())
                    .into_drawing_area();
                let ranges = figure_ranges(set, &trajectory);
                let axes = draw_axes(&root, set, &ranges, crate::i18n::english()).unwrap();
                draw_student(&root, &axes, &trajectory.t, &curve).unwrap()
            };
            assert_eq!(
                dashes.iter().filter(|&&d| d > 5).count(),
                charts_with,
                "{set:?}: {dashes:?}"
            );
            let purple = svg.matches("stroke=\"#7B1FA2\"").count();
            assert_eq!(purple, dashes.iter().sum::<usize>(), "{set:?}");
        }
    }

    #[test]
    #[allow(clippy::unwrap_used)]
    fn the_figure_opened_large_draws_the_answer_as_the_canvas_does() {
        use crate::plot::{svg_figure, svg_figure_with_answer, FigureSet};
        let (trajectory, curve) = rr_paper_and_half_its_r_1m();
        let en = crate::i18n::english();
        let purple = |svg: &str| svg.matches("stroke=\"#7B1FA2\"").count();
        let with = svg_figure_with_answer(FigureSet::Fig4, &trajectory, None, Some(&curve), en);
        let with = with.unwrap();
        let plain = svg_figure(FigureSet::Fig4, &trajectory, None, en).unwrap();
        assert_eq!(purple(&plain), 0);
        // Each of Fig. 4's three charts plots r_1M: each has its dashes.
        assert!(purple(&with) > 3 * 5, "{}", purple(&with));
        // The rest of the picture is the plain figure's: the true curves and the axes.
        let without_purple = |svg: &str| {
            svg.lines()
                .filter(|l| !l.contains("#7B1FA2"))
                .collect::<Vec<_>>()
                .join("\n")
        };
        assert_eq!(without_purple(&with), without_purple(&plain));
        // An answer for another vector draws nothing over Fig. 4.
        let velocity = StudentCurve {
            vector: Vector::Velocity,
            ..curve
        };
        let other = svg_figure_with_answer(FigureSet::Fig4, &trajectory, None, Some(&velocity), en);
        assert_eq!(other.unwrap(), plain);
    }

    #[test]
    fn a_gap_in_the_curve_ends_a_dash() {
        let d = dashes([
            Some((0.0, 0.0)),
            Some((3.0, 0.0)),
            None,
            Some((50.0, 0.0)),
            Some((53.0, 0.0)),
        ]);
        assert_eq!(d.len(), 2);
        assert!(d.iter().all(|dash| dash.len() >= 2));
        assert!(dashes([None, Some((1.0, 1.0)), None]).is_empty());
    }
}
