//! The student's workbench: the steps of the matrix method done by hand, checked entry by
//! entry, and the work kept between visits.
//!
//! Plain domain types, no UI: the page ([`crate::ui`]'s `Workbench`) is a thin layer over
//! them and stores [`Work::to_json`] in the browser's `localStorage`.
//!
//! - [`work`]: what the student typed, per model and per step ([`Work`], [`ModelWork`],
//!   [`StepWork`]), as versioned JSON;
//! - [`exercise`]: one chain's steps, their checks and their solutions ([`Exercise`], a
//!   thin adapter over [`Checker`](crate::check::Checker) and
//!   [`SymbolicSteps`](crate::symbolic::SymbolicSteps));
//! - [`drawn`]: the student's answer evaluated over time, to draw it ([`DrawnAnswer`]);
//! - [`disclosure`]: which steps' solutions the page may show in an exercise that
//!   forbids revealing ([`Disclosure`]);
//! - [`feedback`]: one sentence per checked entry ([`CellFeedback`]);
//! - [`host`]: the messages an embedded page posts to its host ([`HostMessage`]);
//! - [`progress`]: how far the student is ([`Progress`], [`StepStatus`]);
//! - [`numeric`]: steps asked as numbers at a time, checked ([`NumericSteps`]);
//! - [`navigation`]: which cell an arrow key moves to ([`Move`]);
//! - [`paste`]: what pasting a whole matrix into a cell does ([`Paste`]).
//!
//! # Examples
//! T_12 of the paper's R-R arm, eq. (4), typed with the joints' labels:
//! ```
//! use chainlab::workbench::{Exercise, StepWork};
//! let chain = chainlab::model::load_builtin("rr-paper")?;
//! let exercise = Exercise::new(chain)?;
//! let step = exercise.step("T_12").ok_or("no T_12")?;
//! let mut work = StepWork::default();
//! let typed = ["cos(q1)", "-sin(q1)", "0", "0", "sin(q1)", "cos(q1)", "0", "0",
//!              "0", "0", "1", "0", "0", "0", "0", "1"];
//! for (i, text) in typed.into_iter().enumerate() {
//!     work.set_cell(i, text);
//! }
//! assert!(exercise.check(&step, &work.cells, true)?.is_correct());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod disclosure;
pub mod drawn;
pub mod exercise;
pub mod feedback;
pub mod hand_in;
pub mod host;
pub mod navigation;
pub mod numeric;
pub mod paste;
pub mod progress;
pub mod work;

pub use crate::model::stored::{StoredError, StoredProblem};
pub use disclosure::Disclosure;
pub use drawn::{curve_points, ghost_frame, DrawnAnswer, NotDrawn, Skipped, TypedStep};
pub use exercise::{cell_count, Exercise};
pub use feedback::{CellFeedback, Mark};
pub use hand_in::{answer_file, answer_file_name};
pub use host::{HostMessage, ProgressCounts, HOST_MESSAGE_VERSION};
pub use navigation::{arrow_move, Direction, Move};
pub use numeric::NumericSteps;
pub use paste::Paste;
pub use progress::{Progress, StepStatus};
pub use work::{ModelWork, Restored, Reveal, StepWork, Work, WORK_FORMAT_VERSION};
