//! The animated 3D view of a chain, as plain math: the pose of every member's frame at an
//! instant ([`Pose`]), the box the chain moves in ([`Bounds`]), an orbiting camera with
//! an orthographic projection ([`Camera`], [`Projection`]), the clock of the player
//! ([`playback`]), the typed time grid ([`parse_grid`]) and the ranges of the joint sliders
//! ([`joint_ranges`]), a chain as a small figure draws it ([`Sketch`]), and the workspace M reaches over the joints' ranges ([`Workspace`]). No web dependency: the page (`ui/scene.rs`) only draws what these give.
//!
//! Conventions: the base frame's z is up on the screen (as MATLAB's `plot3`), the screen's
//! y grows downwards (as a canvas's), angles are radians.

mod bounds;
mod camera;
mod grid_input;
mod joints;
mod labels;
mod parameters;
pub mod playback;
mod pose;
mod sketch;
mod workspace;

pub use bounds::Bounds;
pub use camera::{Camera, Projection, StandardView, ViewBasis};
pub use grid_input::{parse_grid, GridField, GridInputError, GridProblem};
pub(crate) use grid_input::{read_typed, Typed};
pub use joints::{joint_ranges, JointRange};
pub use labels::{declutter, AxisLabel};
pub use parameters::{
    parameter_index, parameter_ranges, parameter_values, read_value, tidy, with_parameters,
};
pub use pose::{Frame, Pose};
pub use sketch::Sketch;
pub use workspace::{
    JointLattice, PositionPath, Progress, Workspace, MAX_POINTS, MAX_STEPS_PER_JOINT,
};
