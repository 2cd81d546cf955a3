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

/// The four entries of a DH row.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum DhEntry {
    /// θ
    Theta,
    /// d
    D,
    /// a
    A,
    /// α
    Alpha,
}

impl DhEntry {
    /// All four, in the order θ, d, a, α.
    pub const ALL: [Self; 4] = [Self::Theta, Self::D, Self::A, Self::Alpha];

    /// The chain file's name: `theta`, `d`, `a`, `alpha`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Theta => "theta",
            Self::D => "d",
            Self::A => "a",
            Self::Alpha => "alpha",
        }
    }

    /// The elementary matrix it is the argument of: θ T_Z6, d T_Z3, a T_Z1, α T_Z4.
    #[must_use]
    pub fn elementary(self) -> Elementary {
        match self {
            Self::Theta => Elementary::Z6,
            Self::D => Elementary::Z3,
            Self::A => Elementary::Z1,
            Self::Alpha => Elementary::Z4,
        }
    }

    /// Of four things in the order θ, d, a, α, the one of this entry.
    pub fn pick<T>(self, [theta, d, a, alpha]: [T; 4]) -> T {
        match self {
            Self::Theta => theta,
            Self::D => d,
            Self::A => a,
            Self::Alpha => alpha,
        }
    }

    /// Its place in the order θ, d, a, α (in [`ALL`](Self::ALL)).
    #[must_use]
    pub fn index(self) -> usize {
        self as usize
    }

    /// The symbol: θ, d, a, α.
    #[must_use]
    pub fn symbol(self) -> &'static str {
        match self {
            Self::Theta => "θ",
            Self::D => "d",
            Self::A => "a",
            Self::Alpha => "α",
        }
    }

    /// The entry the chain file calls `name`.
    #[must_use]
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|e| e.name() == name)
    }
}

/// The four fields of a row, in the order their matrices are multiplied.
pub(crate) fn expansion(row: &DhRow) -> [(DhEntry, Elementary, &str); 4] {
    let order = match row.convention {
        DhConvention::Standard => [DhEntry::Theta, DhEntry::D, DhEntry::A, DhEntry::Alpha],
        DhConvention::Modified => [DhEntry::Alpha, DhEntry::A, DhEntry::Theta, DhEntry::D],
    };
    order.map(|e| {
        (
            e,
            e.elementary(),
            e.pick([&row.theta, &row.d, &row.a, &row.alpha]).as_str(),
        )
    })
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
