//! The paper's expanded form: matrix products written out as MATLAB's `syms` prints them
//! (Fig. 3), not simplified.
//!
//! A canonical [`Form`](crate::symbolic::Form) decides equality but forgets how a
//! result was produced; a student following eq. (7) by hand writes the naive product
//! Σ_k A_ik·B_kj. This module keeps that structure in a light tree ([`PaperExpr`]: a
//! signed sum of products of symbols, numbers, `cos(arg)`/`sin(arg)` of the argument as
//! written, and parenthesised sums) and forms each product entry with MATLAB's rules:
//!
//! - a term with a factor 0 is dropped, a factor 1 is dropped;
//! - products are flattened (`cos(q1)*cos(q2)*l2`), a sum multiplied by a factor is kept
//!   as a parenthesised factor (`(cos(q1)*cos(q2)-sin(q1)*sin(q2))*l3`), a sum added to a
//!   sum is flattened;
//! - each term's sign is pulled to its front, and the terms stay in the order produced
//!   except that the positive ones come before the negative ones (stably).
//!
//! With these rules the paper's R-R gives exactly the text of Fig. 3 (with the joints'
//! labels, [`Naming::labels`](crate::symbolic::Naming::labels), and [`Spacing::Compact`]). [`PaperChain`] writes out every
//! elementary matrix, each T_i,i+1, the partial products and r_1M = T_1n·r_nM; v_1M and
//! a_1M have no expanded product and are shown in their simplified form
//! ([`PaperVector::from_vector`]). Each entry reads back ([`crate::expr::parse`],
//! [`Form::from_expr`](crate::symbolic::Form::from_expr)) to the canonical form of the
//! same entry of [`SymbolicChain`](crate::symbolic::SymbolicChain).
//!
//! The same tree carries the layout of a simplified form ([`PaperExpr::from_form`]), so
//! the text and every [`Notation`](crate::symbolic::Notation) (LaTeX, MathML, MATLAB) of
//! both forms share one walk.

mod chain;
mod matrix;
mod naming;
mod text;
mod tree;
mod typeset;

pub use chain::PaperChain;
pub use matrix::{paper_elementary, PaperMatrix, PaperVector, MAX_PAPER_WEIGHT};
pub(crate) use naming::{anatomy, Anatomy, Letter, Subscript};
pub use text::{render_paper, render_simplified, Spacing};
pub use tree::{FactorOrder, PaperExpr, PaperFactor, PaperTerm};
pub(crate) use typeset::{scientific, Separator, Typeset, Writer};
pub use typeset::{MathStyle, Multiplication, TrigParentheses};
