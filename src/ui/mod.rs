//! The web page (Leptos, client-side rendered).
//!
//! A thin layer over [`crate::kinematics`] and [`crate::model`]: the components show a chain
//! and what [`Chain::evaluate`](crate::kinematics::Chain::evaluate) returns at the chosen
//! time; they compute nothing the core can. One file per component:
//!
//! - [`App`] (`app/`): the whole page: the address it was opened with, its model (a signal
//!   per field of [`page::PageState`] and of where the chain comes from), its side effects
//!   in `Effect`s (storage, host messages), and its two columns as small components;
//! - [`Source`] and [`OpenExercise`] (`source.rs`): a model, the student's own chain or an
//!   exercise, and opening the exercise of a share link or of a file beside the page;
//! - [`ExercisePanel`] (`exercise_panel.rs`): the exercise's title, statement and share link;
//! - [`install_panic_notice`] (`crash.rs`): what the student sees if Chainlab itself fails;
//! - `embed.rs`: the embed mode's messages to the host page; `language.rs`: the
//!   reader's language, remembered; [`lms`]: the page inside an LMS (SCORM);
//! - [`ModelPicker`] (`model_picker.rs`): the "Model" select over [`BUILTIN`](crate::model::BUILTIN);
//! - [`ModelInfo`] (`model_info.rs`): title, description, parameters, joints and motion laws;
//! - [`ChainOperations`] (`chain_operations.rs`): each T_i,i+1 as elementary matrices, and r_nM;
//! - [`CompanionNote`] (`companion.rs`): the lesson of the paper's R-R beside the conventional one;
//! - [`TimeControl`] (`time_control.rs`): the slider and the "t [s]" field, kept in sync,
//!   and the player (play, pause, step, speed, loop);
//! - [`GridControl`] (`grid_control.rs`): the time grid t0 : dt : t1 the figures are sampled on;
//! - [`Plots`] and [`FigureView`] (`plots.rs`): the paper's figures on canvases, with
//!   their SVG, PNG and CSV exports (the drawing itself is [`crate::plot`]);
//! - [`WorkspaceView`] (`workspace.rs`): the workspace M reaches, computed in chunks with
//!   progress and Cancel (the computing is [`crate::scene::Workspace`]);
//! - [`JointSliders`] (`joint_sliders.rs`): the joint coordinates set by hand;
//! - [`ParameterSliders`] (`parameter_sliders.rs`): the chain's parameters set by hand;
//! - [`Scene`] (`scene.rs`): the chain in 3D on a canvas, with orbit, zoom and standard
//!   views (the camera is [`crate::scene`]);
//! - [`panels`]: the tabs over the page's panels (WAI-ARIA tabs, panels kept mounted);
//! - [`Workbench`] (`workbench/`): the student's step-by-step exercise, checked per entry;
//! - [`SymbolicView`] (`symbolic_view.rs`): every step multiplied out symbolically (Fig. 3);
//! - [`Results`] (`results.rs`): everything at the current time;
//! - [`JointValues`] (`joint_values.rs`): q, q̇, q̈ of each joint;
//! - [`Matrix`] (`matrix.rs`) and [`ColumnVector`] (`column_vector.rs`): numeric tables.
//! - `checkbox.rs`: a checkbox bound to a switch of the page, its label after it.
//!
//! Plain Rust, also built natively and tested by `cargo test` (tests/it/page.rs): [`format`]
//! (numbers with a fixed number of decimals), [`time_input`] (reading the typed time) and
//! [`page`] (the page's state apart from its view: time, grid, player, parameters, panels).

mod app;
mod canvas;
mod chain_editor;
mod chain_operations;
mod checkbox;
pub mod checking;
mod column_vector;
mod companion;
mod crash;
mod download;
mod embed;
mod exercise_figure;
mod exercise_panel;
mod export_scripts;
mod figure_zoom;
pub mod format;
mod grid_control;
mod joint_sliders;
mod joint_values;
mod language;
pub mod lazy;
pub mod lms;
pub mod local_store;
mod matrix;
mod model_info;
mod model_picker;
mod offline;
pub mod page;
pub mod panels;
mod parameter_sliders;
mod plots;
mod reading;
mod results;
mod scene;
mod scorm_download;
mod source;
mod student;
mod symbolic_view;
mod time_control;
pub mod time_input;
mod workbench;
mod workspace;

pub use app::{App, DEFAULT_MODEL, OWN_CHAIN};
pub use chain_editor::ChainEditor;
pub use chain_operations::ChainOperations;
pub use column_vector::ColumnVector;
pub use companion::CompanionNote;
pub use crash::{install_panic_notice, show_crash_notice, CRASH_NOTICE_ID};
pub use exercise_panel::ExercisePanel;
pub use export_scripts::ExportScripts;
pub use grid_control::GridControl;
pub use joint_sliders::JointSliders;
pub use joint_values::JointValues;
pub use language::{asked_language, load_language};
pub use matrix::Matrix;
pub use model_info::ModelInfo;
pub use model_picker::ModelPicker;
pub use offline::register_offline;
pub use parameter_sliders::ParameterSliders;
pub use plots::{FigureView, Plots};
pub use results::Results;
pub use scene::{draw_scene, trace_every_pixel, Scene, SCENE_SIZE};
pub use source::{prefetch_exercise, OpenExercise, Source};
pub use symbolic_view::SymbolicView;
pub use time_control::TimeControl;
pub use workbench::{Workbench, STORAGE_KEY as WORKBENCH_STORAGE_KEY};
pub use workspace::WorkspaceView;
