//! The paper's figures as plots: which charts each figure has ([`FigureSet`]), how a long
//! series is thinned to what the pixels can show ([`min_max_per_column`],
//! [`dedupe_pixels`]), and the drawing itself ([`draw_figure`]), written once for any
//! plotters backend so that the page's canvas and the SVG export are the same picture.
//!
//! Plain Rust: no web dependency, tested natively (`draw_figure` into an SVG string);
//! only [`FigureCanvas`] (the wasm32 build) knows the page's canvases: it keeps each
//! figure's axes as an image and redraws only what changed, through the same code.

#[cfg(target_arch = "wasm32")]
mod canvas;
mod decimate;
mod draw;
mod figure;
#[cfg(target_arch = "wasm32")]
mod hairline_canvas;
#[cfg(target_arch = "wasm32")]
mod polyline;
mod range;
mod shared;
mod student;
mod workspace;

#[cfg(target_arch = "wasm32")]
pub use canvas::FigureCanvas;
pub use decimate::{
    dedupe_pixels, min_max_per_column, min_max_per_column_parts, min_max_per_column_vectors,
    nearest_sample, thin_by_distance, unique_pixels,
};
pub use draw::{
    draw_axes, draw_curves, draw_figure, draw_figure_thinned, draw_markers, equal_scales,
    figure_ranges, figure_ranges_with, redraw_axes, svg_figure, svg_figure_with_answer, tick_label,
    ChartLayout, ChartRanges, FigureAxes, FigureLayout, Instant, PlotError, Thinning,
};
pub use figure::{ChartKind, ChartSpec, FigureSet, Part, Quantity, Rgb, Vector, TIME_LABEL};
#[cfg(target_arch = "wasm32")]
pub use hairline_canvas::{forget_text_sizes, keep_collinear, HairlineCanvas};
#[cfg(target_arch = "wasm32")]
pub use polyline::{stroke_polyline, stroke_polyline_pixels};
pub use range::{at_round_steps, padded_range, time_range};
pub use shared::Shared;
pub use student::{dashes, draw_student, StudentCurve, STUDENT};
pub use workspace::{draw_workspace, svg_workspace, WORKSPACE_SIZE};

use crate::kinematics::{Chain, NotFiniteError, TimeGrid, Trajectory};

/// A chain's trajectory on its default grid, as the figures draw it: the samples, and why
/// sampling stopped early if it did (a result that is not a finite number).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Sampled {
    /// The samples (up to the first bad one).
    pub trajectory: Trajectory,
    /// Why the samples end before the grid does.
    pub error: Option<NotFiniteError>,
    /// What the figures compute alike from the samples (cleared with each re-sampling).
    pub shared: Shared,
}

impl Sampled {
    /// Samples `chain` on its default grid into the buffers already held (no new
    /// allocation when the size is the same).
    pub fn resample(&mut self, chain: &Chain) {
        self.resample_on(chain, &chain.grid());
    }

    /// Samples `chain` on `grid` (the one the student typed) into the buffers already held.
    pub fn resample_on(&mut self, chain: &Chain, grid: &TimeGrid) {
        self.error = chain.sample_into(grid, &mut self.trajectory).err();
        self.shared.clear();
    }

    /// No samples (the model cannot be loaded), keeping the buffers.
    pub fn clear(&mut self) {
        let t = &mut self.trajectory;
        t.t.clear();
        t.r.clear();
        t.v.clear();
        t.a.clear();
        self.error = None;
        self.shared.clear();
    }
}
