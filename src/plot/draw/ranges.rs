//! The axis ranges of a figure's charts, from the extremes of the trajectory.

use glam::DVec3;

use crate::kinematics::Trajectory;
use crate::plot::figure::{ChartKind, ChartSpec, FigureSet, Part, Quantity, Vector};
use crate::plot::range::{at_round_steps, time_range, Extremes};
use crate::plot::shared::Shared;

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
/// [`padded_range`](crate::plot::padded_range) widened to round steps,
/// [`at_round_steps`]), in the order of [`FigureSet::charts`].
/// One pass over the samples per vector plotted (r_1M, v_1M, a_1M), all its parts at once.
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
        at_round_steps(extremes[vector_index(q.vector)][part].padded())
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

pub(super) fn vector_list(trajectory: &Trajectory, v: Vector) -> &[DVec3] {
    match v {
        Vector::Position => &trajectory.r,
        Vector::Velocity => &trajectory.v,
        Vector::Acceleration => &trajectory.a,
    }
}

pub(super) fn vector_index(v: Vector) -> usize {
    match v {
        Vector::Position => 0,
        Vector::Velocity => 1,
        Vector::Acceleration => 2,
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
