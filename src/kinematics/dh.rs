//! Denavit–Hartenberg rows, expanded into Brát's elementary matrices.

use glam::DMat4;

use super::elementary::Elementary;

/// Which Denavit–Hartenberg convention a row follows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum DhConvention {
    /// Standard (distal) DH: T = Rz(θ)·Tz(d)·Tx(a)·Rx(α) = T_Z6(θ)·T_Z3(d)·T_Z1(a)·T_Z4(α).
    #[default]
    Standard,
    /// Modified (proximal, Craig) DH: T = Rx(α)·Tx(a)·Rz(θ)·Tz(d) = T_Z4(α)·T_Z1(a)·T_Z6(θ)·T_Z3(d),
    /// where α and a are those of the previous axis (α_{i−1}, a_{i−1}).
    Modified,
}

impl DhConvention {
    /// `standard` or `modified`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Standard => "standard",
            Self::Modified => "modified",
        }
    }
}

/// One Denavit–Hartenberg row; each entry is an expression (`q1`, `0.4318`, `-pi/2`).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DhRow {
    /// The convention the row follows.
    pub convention: DhConvention,
    /// θ, rotation about z (rad)
    pub theta: String,
    /// d, offset along z (m)
    pub d: String,
    /// a, length along x (m)
    pub a: String,
    /// α, twist about x (rad)
    pub alpha: String,
}

/// The four fields of a row, by name, in the order their matrices are multiplied.
pub(crate) fn expansion(row: &DhRow) -> [(&'static str, Elementary, &str); 4] {
    match row.convention {
        DhConvention::Standard => [
            ("theta", Elementary::Z6, row.theta.as_str()),
            ("d", Elementary::Z3, row.d.as_str()),
            ("a", Elementary::Z1, row.a.as_str()),
            ("alpha", Elementary::Z4, row.alpha.as_str()),
        ],
        DhConvention::Modified => [
            ("alpha", Elementary::Z4, row.alpha.as_str()),
            ("a", Elementary::Z1, row.a.as_str()),
            ("theta", Elementary::Z6, row.theta.as_str()),
            ("d", Elementary::Z3, row.d.as_str()),
        ],
    }
}

/// The closed-form DH matrix, as textbooks print it (used to check the expansion).
#[must_use]
pub fn dh_matrix(convention: DhConvention, theta: f64, d: f64, a: f64, alpha: f64) -> DMat4 {
    let (st, ct) = theta.sin_cos();
    let (sa, ca) = alpha.sin_cos();
    let rows = match convention {
        DhConvention::Standard => [
            [ct, -st * ca, st * sa, a * ct],
            [st, ct * ca, -ct * sa, a * st],
            [0.0, sa, ca, d],
            [0.0, 0.0, 0.0, 1.0],
        ],
        DhConvention::Modified => [
            [ct, -st, 0.0, a],
            [st * ca, ct * ca, -sa, -sa * d],
            [st * sa, ct * sa, ca, ca * d],
            [0.0, 0.0, 0.0, 1.0],
        ],
    };
    DMat4::from_cols_array_2d(&rows).transpose()
}
