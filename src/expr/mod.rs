//! Expressions as students and teachers type them, in the syntax of the paper's MATLAB
//! scripts: `q1 + pi/2`, `-(l2 + l3)*cos(phi12)`, `0.35*t`.
//!
//! This module parses text into an [`Expr`] tree and evaluates it numerically, with exact
//! first and second time derivatives (see [`crate::kinematics::Jet`]). Nothing here knows
//! about chains: a symbol is just a name, resolved by whoever evaluates the expression.

mod ast;
mod matrix;
mod parse;

pub use ast::{BinaryOp, Expr, Function, Operand};
pub use matrix::{split_matrix, Cell};
pub use parse::{parse, ParseError, MAX_OPERATORS};
