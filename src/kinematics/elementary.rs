//! Brát's six elementary matrices T_Z1..T_Z6 (the paper's basic movements).

use glam::{DMat4, DVec3, DVec4};

use super::jet::Jet;
use super::matjet::{MatJet, PointJet};
use crate::expr::{self, Expr, ParseError};

/// One of Brát's elementary 4×4 matrices: T_Z1, T_Z2, T_Z3 translate along x, y, z;
/// T_Z4, T_Z5, T_Z6 rotate about x, y, z (right-handed, radians).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Elementary {
    /// T_Z1(x): translation along x.
    Z1,
    /// T_Z2(y): translation along y.
    Z2,
    /// T_Z3(z): translation along z.
    Z3,
    /// T_Z4(φ): rotation about x.
    Z4,
    /// T_Z5(φ): rotation about y.
    Z5,
    /// T_Z6(φ): rotation about z.
    Z6,
}

/// A coordinate axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Axis {
    /// x
    X,
    /// y
    Y,
    /// z
    Z,
}

impl Axis {
    /// The unit vector along the axis.
    #[must_use]
    pub fn unit(self) -> DVec3 {
        match self {
            Self::X => DVec3::X,
            Self::Y => DVec3::Y,
            Self::Z => DVec3::Z,
        }
    }

    /// `x`, `y` or `z`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::X => "x",
            Self::Y => "y",
            Self::Z => "z",
        }
    }
}

impl Elementary {
    /// All six, in Brát's order.
    pub const ALL: [Self; 6] = [Self::Z1, Self::Z2, Self::Z3, Self::Z4, Self::Z5, Self::Z6];

    /// The paper's name: `T_Z1` .. `T_Z6`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Z1 => "T_Z1",
            Self::Z2 => "T_Z2",
            Self::Z3 => "T_Z3",
            Self::Z4 => "T_Z4",
            Self::Z5 => "T_Z5",
            Self::Z6 => "T_Z6",
        }
    }

    /// Reads a name: Brát's `T_Z1`..`T_Z6` (also `TZ1`, `Z1`), or the aliases
    /// `Tx Ty Tz` (translations) and `Rx Ry Rz` (rotations). Case-insensitive.
    #[must_use]
    pub fn from_name(name: &str) -> Option<Self> {
        Some(match name.to_ascii_lowercase().as_str() {
            "t_z1" | "tz1" | "z1" | "tx" => Self::Z1,
            "t_z2" | "tz2" | "z2" | "ty" => Self::Z2,
            "t_z3" | "tz3" | "z3" | "tz" => Self::Z3,
            "t_z4" | "tz4" | "z4" | "rx" => Self::Z4,
            "t_z5" | "tz5" | "z5" | "ry" => Self::Z5,
            "t_z6" | "tz6" | "z6" | "rz" => Self::Z6,
            _ => return None,
        })
    }

    /// Whether this is a rotation (T_Z4..T_Z6) rather than a translation.
    #[must_use]
    pub fn is_rotation(self) -> bool {
        matches!(self, Self::Z4 | Self::Z5 | Self::Z6)
    }

    /// The axis it translates along or rotates about.
    #[must_use]
    pub fn axis(self) -> Axis {
        match self {
            Self::Z1 | Self::Z4 => Axis::X,
            Self::Z2 | Self::Z5 => Axis::Y,
            Self::Z3 | Self::Z6 => Axis::Z,
        }
    }

    /// The matrix for argument `x` (metres for T_Z1..T_Z3, radians for T_Z4..T_Z6).
    ///
    /// # Examples
    /// ```
    /// use chainlab::kinematics::Elementary;
    /// use glam::DVec4;
    /// let m = Elementary::Z6.matrix(std::f64::consts::FRAC_PI_2);
    /// let p = m * DVec4::new(1.0, 0.0, 0.0, 1.0);
    /// assert!(p.abs_diff_eq(DVec4::new(0.0, 1.0, 0.0, 1.0), 1e-15));
    /// ```
    #[must_use]
    pub fn matrix(self, x: f64) -> DMat4 {
        match self {
            Self::Z1 | Self::Z2 | Self::Z3 => DMat4::from_translation(self.axis().unit() * x),
            Self::Z4 => DMat4::from_rotation_x(x),
            Self::Z5 => DMat4::from_rotation_y(x),
            Self::Z6 => DMat4::from_rotation_z(x),
        }
    }

    /// dT/dx, the derivative of [`matrix`](Self::matrix) with respect to its argument.
    #[must_use]
    pub fn derivative(self, x: f64) -> DMat4 {
        if !self.is_rotation() {
            let mut m = DMat4::ZERO;
            m.w_axis = self.axis().unit().extend(0.0);
            return m;
        }
        // d/dφ R(φ) = R(φ)·K with K the cross-product matrix of the axis.
        let r = self.matrix(x);
        let mut k = DMat4::from_mat3(glam::DMat3::from_cols(
            self.axis().unit().cross(DVec3::X),
            self.axis().unit().cross(DVec3::Y),
            self.axis().unit().cross(DVec3::Z),
        ));
        k.w_axis = DVec4::ZERO;
        r * k
    }

    /// d²T/dx².
    #[must_use]
    pub fn second_derivative(self, x: f64) -> DMat4 {
        if !self.is_rotation() {
            return DMat4::ZERO;
        }
        // R·K·K: the rotation block of −R restricted to the plane normal to the axis.
        let r = self.matrix(x);
        let a = self.axis().unit();
        let mut m = DMat4::ZERO;
        for (i, e) in [DVec3::X, DVec3::Y, DVec3::Z].into_iter().enumerate() {
            let kk = a.cross(a.cross(e));
            *m.col_mut(i) = (r * kk.extend(0.0)).truncate().extend(0.0);
        }
        m
    }

    /// The matrix with its time derivatives when the argument is the jet `x`.
    #[must_use]
    pub fn matrix_jet(self, x: Jet) -> MatJet {
        let d = self.derivative(x.value);
        MatJet {
            m: self.matrix(x.value),
            d1: d * x.d1,
            d2: self.second_derivative(x.value) * (x.d1 * x.d1) + d * x.d2,
        }
    }

    /// Applies the matrix, with argument jet `x`, to the point jet `p`: the fast path used
    /// for trajectories. Equal to `self.matrix_jet(x) * p`.
    #[must_use]
    pub fn apply(self, x: Jet, p: PointJet) -> PointJet {
        let e = self.axis().unit();
        if !self.is_rotation() {
            return PointJet {
                r: p.r + e * x.value,
                v: p.v + e * x.d1,
                a: p.a + e * x.d2,
            };
        }
        // r = R p; ṙ = R (ṗ + θ̇ K p); r̈ = R (p̈ + 2θ̇ K ṗ + θ̈ K p + θ̇² K K p).
        let kp = e.cross(p.r);
        let kv = e.cross(p.v);
        let kkp = e.cross(kp);
        let (s, c) = x.value.sin_cos();
        let rot = |u: DVec3| -> DVec3 {
            match self {
                Self::Z4 => DVec3::new(u.x, c * u.y - s * u.z, s * u.y + c * u.z),
                Self::Z5 => DVec3::new(c * u.x + s * u.z, u.y, -s * u.x + c * u.z),
                _ => DVec3::new(c * u.x - s * u.y, s * u.x + c * u.y, u.z),
            }
        };
        PointJet {
            r: rot(p.r),
            v: rot(p.v + kp * x.d1),
            a: rot(p.a + kv * (2.0 * x.d1) + kp * x.d2 + kkp * (x.d1 * x.d1)),
        }
    }
}

/// Parses one elementary operation as written in a chain file: `T_Z6(phi2)`,
/// `Z1(l2)`, `Rz(q1 + pi/2)`. Columns in errors count from the start of `text`.
///
/// # Errors
/// A [`ParseError`] at the name or in the argument.
pub fn parse_operation(text: &str) -> Result<(Elementary, Expr), ParseError> {
    let lead = text.chars().take_while(|c| c.is_whitespace()).count();
    let rest: String = text.chars().skip(lead).collect();
    let name_len = rest.chars().take_while(|c| c.is_alphanumeric() || *c == '_').count();
    let name: String = rest.chars().take(name_len).collect();
    let after: String = rest.chars().skip(name_len).collect();
    let column = lead + 1;
    if name.is_empty() {
        return Err(ParseError {
            column,
            message: "expected an elementary matrix such as T_Z6(phi2)".into(),
        });
    }
    let Some(kind) = Elementary::from_name(&name) else {
        return Err(ParseError {
            column,
            message: format!("unknown elementary matrix '{name}': use T_Z1..T_Z6 (or Tx, Ty, Tz, Rx, Ry, Rz)"),
        });
    };
    let trimmed = after.trim_end();
    let open = lead + name_len + 1;
    if !trimmed.starts_with('(') {
        return Err(ParseError {
            column: open,
            message: format!("expected '(' after {name}: write {name}(argument)"),
        });
    }
    if !trimmed.ends_with(')') || trimmed.chars().count() < 2 {
        return Err(ParseError {
            column: open,
            message: "missing ')'".into(),
        });
    }
    let inner: String = {
        let n = trimmed.chars().count();
        trimmed.chars().skip(1).take(n - 2).collect()
    };
    let mut arg = expr::parse(&inner).map_err(|e| ParseError {
        column: e.column + open,
        message: e.message,
    })?;
    arg.shift_columns(open);
    Ok((kind, arg))
}
