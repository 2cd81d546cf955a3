//! Matrices and points with their first and second time derivatives, multiplied by the
//! product rule: (AB)' = A'B + AB', (AB)'' = A''B + 2A'B' + AB''.

use std::ops::Mul;

use glam::{DMat4, DVec3};

/// A homogeneous 4×4 matrix T(t) with Ṫ(t) and T̈(t).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MatJet {
    /// T
    pub m: DMat4,
    /// dT/dt
    pub d1: DMat4,
    /// d²T/dt²
    pub d2: DMat4,
}

impl MatJet {
    /// The identity, not changing with time.
    pub const IDENTITY: Self = Self {
        m: DMat4::IDENTITY,
        d1: DMat4::ZERO,
        d2: DMat4::ZERO,
    };
}

impl Mul for MatJet {
    type Output = Self;
    fn mul(self, o: Self) -> Self {
        Self {
            m: self.m * o.m,
            d1: self.d1 * o.m + self.m * o.d1,
            d2: self.d2 * o.m + (self.d1 * o.d1) * 2.0 + self.m * o.d2,
        }
    }
}

/// A point r(t) with its velocity and acceleration (3-vectors; the homogeneous 1 and the
/// zeros of v and a are implied).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PointJet {
    /// position r
    pub r: DVec3,
    /// velocity v = ṙ
    pub v: DVec3,
    /// acceleration a = r̈
    pub a: DVec3,
}

impl Mul<PointJet> for MatJet {
    type Output = PointJet;
    fn mul(self, p: PointJet) -> PointJet {
        let r = p.r.extend(1.0);
        let v = p.v.extend(0.0);
        let a = p.a.extend(0.0);
        PointJet {
            r: (self.m * r).truncate(),
            v: (self.d1 * r + self.m * v).truncate(),
            a: (self.d2 * r + (self.d1 * v) * 2.0 + self.m * a).truncate(),
        }
    }
}
