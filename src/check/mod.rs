//! Checking a student's answers: each entry of a step of the matrix method (a matrix
//! T_12, T_23[2], T_13, …, a vector r_1M, v_1M, a_1M, or one entry of them) against the
//! exact reference of [`SymbolicChain`](crate::symbolic::SymbolicChain).
//!
//! # Verdicts
//! Every entry gets one [`EntryVerdict`]:
//! - **correct**, with how it was decided: exactly (canonical forms compared, certain) or
//!   numerically (for entries outside the exact class, such as `sqrt` or `tan`);
//! - **wrong**, with the [`Diagnosis`]es that are *certain*: each one is established by
//!   comparing the entry with a specially constructed wrong reference (the sign reversed,
//!   the product in the reversed order, an angle's direction reversed, a term left out,
//!   degrees for radians, …), exactly or by an agreeing numeric check. When nothing
//!   explains the mistake for certain, the only message is "this entry is not correct";
//! - **unreadable**, with the parser's column and message (the student's text is kept as
//!   typed and never altered);
//! - **undecided**, when an entry outside the exact class could not be evaluated at
//!   enough points (`sqrt(-l2)`): neither right nor wrong is claimed.
//!
//! A whole matrix or vector also gets [`StepDiagnosis`]es: the whole answer is the
//! product in the reversed order, the rotation block is transposed or is not a rotation,
//! the last row is not `[0 0 0 1]`.
//!
//! # Names and labels
//! Students may write the joints' labels, the generalised coordinates of the paper
//! (`q1`, `q2` in Fig. 3), instead of the chain's names (`phi2`, `phi3`): with
//! [`CheckerOptions::labels`] the answers are renamed ([`Naming`](crate::symbolic::Naming)) before they are
//! compared, `q1_dot` becomes `phi2_dot`, and every message writes the student's names.
//!
//! # Examples
//! T_13 of the paper's R-R arm (Fig. 3), once right and once with the product reversed:
//! ```
//! use chainlab::check::{Answer, Checker, CheckerOptions, Diagnosis, StepDiagnosis};
//! use chainlab::symbolic::SymbolicChain;
//! let chain = chainlab::model::load_builtin("rr-paper")?;
//! let symbolic = SymbolicChain::new(&chain)?;
//! let checker = Checker::new(&chain, &symbolic, CheckerOptions { labels: true, ..CheckerOptions::default() });
//! let t13 = chainlab::steps::find(&chain, "T_13").ok_or("no T_13")?;
//!
//! let fig3 = Answer::matrix([
//!     ["cos(q1)*cos(q2)-sin(q1)*sin(q2)", "-cos(q1)*sin(q2)-sin(q1)*cos(q2)", "0", "cos(q1)*cos(q2)*l2-sin(q1)*sin(q2)*l2"],
//!     ["sin(q1)*cos(q2)+cos(q1)*sin(q2)", "cos(q1)*cos(q2)-sin(q1)*sin(q2)", "0", "sin(q1)*cos(q2)*l2+cos(q1)*sin(q2)*l2"],
//!     ["0", "0", "1", "0"],
//!     ["0", "0", "0", "1"],
//! ]);
//! assert!(checker.check(&t13, &fig3)?.is_correct());
//!
//! // T_23·T_12: the translation is l2 along the direction q2 only.
//! let reversed = Answer::from_text(
//!     "[cos(q1+q2) -sin(q1+q2) 0 l2*cos(q2); sin(q1+q2) cos(q1+q2) 0 l2*sin(q2); 0 0 1 0; 0 0 0 1]",
//!     chainlab::steps::Shape::Matrix,
//! )?;
//! let result = checker.check(&t13, &reversed)?;
//! assert!(!result.is_correct());
//! assert!(result.diagnoses.contains(&StepDiagnosis::ReversedOrder { product: "T_23·T_12".into() }));
//! assert_eq!(result.diagnoses[0].to_string(), "this is T_23·T_12: the order of the product is reversed");
//! assert!(result.entries[3].verdict.diagnoses().contains(&Diagnosis::ReversedOrder { product: "T_23·T_12".into() }));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod accumulated;
mod alternatives;
mod answer;
mod checker;
mod degrees;
mod diagnose;
mod diagnosis;
mod differentiation;
mod expansion;
mod explain;
mod file;
mod follow;
mod notation;
mod numeric;
mod read;
mod report;
mod rotation;
mod rounded;
mod shorthand;
mod substitute;
mod substituted;
mod terms;
mod verdict;

pub use answer::{Answer, AnswerError, Position};
pub use checker::{CheckError, Checker, CheckerOptions, Reference, Substituted};
pub use diagnosis::{DegreeConversion, Diagnosis, Rounding, StepDiagnosis, Substitution};
pub use explain::{explains, specificity, step_findings};
pub use file::{
    resolve_target, AnswerCheck, AnswerFile, AnswerFileError, FileAnswer, FileCheck,
    NumericContext, Outcome, ANSWERS_FORMAT_VERSION,
};
pub use follow::Earlier;
pub use numeric::{
    check_numeric, read_number, step_values, Alternative, NumericCheck, NumericDiagnosis,
    NumericEntry, NumericError, NumericReference, NumericVerdict, Tolerance,
};
pub use shorthand::expand_shorthand;
pub use substitute::rename_form;
pub use verdict::{Counts, EntryCheck, EntryVerdict, StepCheck};
