//! The web page (Leptos, client-side rendered).
//!
//! A thin layer over [`crate::kinematics`] and [`crate::model`]: the components show a chain
//! and what [`Chain::evaluate`](crate::kinematics::Chain::evaluate) returns at the chosen
//! time; they compute nothing the core can. One file per component:
//!
//! - [`App`] (`app.rs`): the whole page and its state (model name, typed time);
//! - [`ModelPicker`] (`model_picker.rs`): the "Model" select over [`BUILTIN`](crate::model::BUILTIN);
//! - [`ModelInfo`] (`model_info.rs`): title, description, parameters, joints and motion laws;
//! - [`ChainOperations`] (`chain_operations.rs`): each T_i,i+1 as elementary matrices, and r_nM;
//! - [`TimeControl`] (`time_control.rs`): the slider and the "t [s]" field, kept in sync;
//! - [`Results`] (`results.rs`): everything at the current time;
//! - [`JointValues`] (`joint_values.rs`): q, q̇, q̈ of each joint;
//! - [`Matrix`] (`matrix.rs`) and [`ColumnVector`] (`column_vector.rs`): numeric tables.
//!
//! Two small pure helpers: [`format`] (numbers with a fixed number of decimals) and
//! [`time_input`] (reading the typed time).

mod app;
mod chain_operations;
mod column_vector;
pub mod format;
mod joint_values;
mod matrix;
mod model_info;
mod model_picker;
mod results;
mod time_control;
pub mod time_input;

pub use app::{App, DEFAULT_MODEL};
pub use chain_operations::ChainOperations;
pub use column_vector::ColumnVector;
pub use joint_values::JointValues;
pub use matrix::Matrix;
pub use model_info::ModelInfo;
pub use model_picker::ModelPicker;
pub use results::Results;
pub use time_control::TimeControl;
