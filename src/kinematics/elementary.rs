//! Brát's six elementary matrices T_Z1..T_Z6 (the paper's basic movements).

use glam::{DMat4, DVec3, DVec4};

use super::jet::Jet;
use super::matjet::{MatJet, PointJet};
use crate::expr::{self, Expr, ParseError};
use crate::i18n::msg;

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

/// The plane a rotation turns: rows and columns `u` and `w` of its matrix, with
/// (u, w, axis) right-handed (T_Z4: y, z; T_Z5: z, x; T_Z6: x, y).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Plane {
    /// The first axis of the plane, as an index (0 = x).
    pub u: usize,
    /// The second axis.
    pub w: usize,
}

impl Plane {
    /// Puts a rotation into `m` (the identity elsewhere): `cos` at (u, u) and (w, w),
    /// `minus_sin` at (u, w), `sin` at (w, u).
    pub fn place<T: Clone>(self, m: &mut [[T; 4]; 4], cos: T, sin: T, minus_sin: T) {
        let Self { u, w } = self;
        m[u][u] = cos.clone();
        m[u][w] = minus_sin;
        m[w][u] = sin;
        m[w][w] = cos;
    }
}

/// Where an elementary matrix's argument goes: the one statement of Brát's T_Z1..T_Z6
/// that every reader fills in (the symbolic engine, the paper's typesetting, the
/// exporters, the editor's matrix text; the numeric [`Elementary::matrix`] is tested
/// against it).
///
/// # Examples
/// ```
/// use chainlab::kinematics::{Elementary, Layout, Plane};
/// assert_eq!(Elementary::Z2.layout(), Layout::Translation { row: 1 });
/// let Layout::Rotation(plane) = Elementary::Z5.layout() else { unreachable!() };
/// let mut m = [["1", "0", "0", "0"], ["0", "1", "0", "0"], ["0", "0", "1", "0"], ["0", "0", "0", "1"]];
/// plane.place(&mut m, "c", "s", "-s");
/// assert_eq!(m[0], ["c", "0", "s", "0"]);
/// assert_eq!(m[2], ["-s", "0", "c", "0"]);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Layout {
    /// A translation: the argument in row `row` of the last column.
    Translation {
        /// The row (0 = x).
        row: usize,
    },
    /// A rotation in a plane.
    Rotation(Plane),
}

impl Layout {
    /// `kind`'s matrix as cells of `T`: the identity of `one` and `zero`, with the
    /// argument `arg` of a translation or the `cos`, `sin`, `minus_sin` of a rotation's
    /// argument (each asked for only where the layout has it).
    pub fn cells<T: Clone>(
        self,
        one: T,
        zero: T,
        arg: impl FnOnce() -> T,
        trig: impl FnOnce() -> (T, T, T),
    ) -> [[T; 4]; 4] {
        let mut m: [[T; 4]; 4] = std::array::from_fn(|i| {
            std::array::from_fn(|j| if i == j { one.clone() } else { zero.clone() })
        });
        match self {
            Self::Translation { row } => m[row][3] = arg(),
            Self::Rotation(plane) => {
                let (cos, sin, minus_sin) = trig();
                plane.place(&mut m, cos, sin, minus_sin);
            }
        }
        m
    }
}

impl Elementary {
    /// Where its argument goes in its matrix.
    #[must_use]
    pub fn layout(self) -> Layout {
        let rotation = |u, w| Layout::Rotation(Plane { u, w });
        match self {
            Self::Z1 => Layout::Translation { row: 0 },
            Self::Z2 => Layout::Translation { row: 1 },
            Self::Z3 => Layout::Translation { row: 2 },
            Self::Z4 => rotation(1, 2),
            Self::Z5 => rotation(2, 0),
            Self::Z6 => rotation(0, 1),
        }
    }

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
    #[inline]
    pub fn apply(self, x: Jet, p: PointJet) -> PointJet {
        let sc = if self.is_rotation() {
            super::trig::sin_cos(x.value)
        } else {
            (0.0, 1.0)
        };
        self.apply_with(x, sc, p)
    }

    /// [`apply`](Self::apply) with `sin_cos = (sin x, cos x)` already known (for a
    /// constant argument, computed once rather than at every sample).
    #[must_use]
    #[inline]
    pub fn apply_with(self, x: Jet, sin_cos: (f64, f64), p: PointJet) -> PointJet {
        let e = self.axis().unit();
        if !self.is_rotation() {
            return PointJet {
                r: p.r + e * x.value,
                v: p.v + e * x.d1,
                a: p.a + e * x.d2,
            };
        }
        // r = R p; ṙ = R (ṗ + θ̇ K p); r̈ = R (p̈ + 2θ̇ K ṗ + θ̈ K p + θ̇² K K p), with K the
        // cross-product matrix of the axis. In the plane normal to the axis, with
        // coordinates (u, w) such that (u, w, axis) is right-handed, K (u, w) = (−w, u)
        // and K K (u, w) = −(u, w).
        let (s, c) = sin_cos;
        let (w1, w2) = (x.d1, x.d2);
        let split = |q: DVec3| -> (f64, f64, f64) {
            match self {
                Self::Z4 => (q.y, q.z, q.x),
                Self::Z5 => (q.z, q.x, q.y),
                _ => (q.x, q.y, q.z),
            }
        };
        let join = |u: f64, w: f64, along: f64| -> DVec3 {
            match self {
                Self::Z4 => DVec3::new(along, u, w),
                Self::Z5 => DVec3::new(w, along, u),
                _ => DVec3::new(u, w, along),
            }
        };
        let (pu, pw, pa) = split(p.r);
        let (vu, vw, va) = split(p.v);
        let (au, aw, aa) = split(p.a);
        let (kpu, kpw) = (-pw, pu); // K p
        let (kvu, kvw) = (-vw, vu); // K ṗ
        let (vu, vw) = (vu + w1 * kpu, vw + w1 * kpw);
        let (au, aw) = (
            au + 2.0 * w1 * kvu + w2 * kpu - w1 * w1 * pu,
            aw + 2.0 * w1 * kvw + w2 * kpw - w1 * w1 * pw,
        );
        PointJet {
            r: join(c * pu - s * pw, s * pu + c * pw, pa),
            v: join(c * vu - s * vw, s * vu + c * vw, va),
            a: join(c * au - s * aw, s * au + c * aw, aa),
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
    let name_len = rest
        .chars()
        .take_while(|c| c.is_alphanumeric() || *c == '_')
        .count();
    let name: String = rest.chars().take(name_len).collect();
    let after: String = rest.chars().skip(name_len).collect();
    let column = lead + 1;
    if name.is_empty() {
        return Err(ParseError {
            column,
            message: msg("check.elementary.expected"),
        });
    }
    let Some(kind) = Elementary::from_name(&name) else {
        return Err(ParseError {
            column,
            message: msg("check.elementary.unknown").with("name", &name),
        });
    };
    let trimmed = after.trim_end();
    let open = lead + name_len + 1;
    if !trimmed.starts_with('(') {
        return Err(ParseError {
            column: open,
            message: msg("check.elementary.open").with("name", &name),
        });
    }
    if !trimmed.ends_with(')') || trimmed.chars().count() < 2 {
        return Err(ParseError {
            column: open,
            message: msg("check.expr.missing_close"),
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_numeric_matrices_are_the_layout_filled_in() {
        for kind in Elementary::ALL {
            for x in [0.0_f64, 0.7, -2.9, 1.3e-3] {
                let cells = kind
                    .layout()
                    .cells(1.0, 0.0, || x, || (x.cos(), x.sin(), -x.sin()));
                let m = kind.matrix(x);
                for (i, row) in cells.iter().enumerate() {
                    for (j, cell) in row.iter().enumerate() {
                        let got = m.col(j)[i];
                        assert!(
                            (got - cell).abs() < 1e-15,
                            "{kind:?}({x}) [{i}][{j}]: {got} vs {cell}"
                        );
                    }
                }
            }
            // The layout's row or plane is the kind's axis.
            let axis = match kind.axis() {
                Axis::X => 0,
                Axis::Y => 1,
                Axis::Z => 2,
            };
            match kind.layout() {
                Layout::Translation { row } => assert_eq!(row, axis, "{kind:?}"),
                Layout::Rotation(Plane { u, w }) => {
                    assert_eq!(((u + 1) % 3, (w + 1) % 3), (w, axis), "{kind:?}");
                }
            }
        }
    }

    #[test]
    fn fast_path_equals_matrix_product() {
        let p = PointJet {
            r: DVec3::new(0.3, -1.2, 0.7),
            v: DVec3::new(-0.4, 0.25, 1.1),
            a: DVec3::new(0.9, 0.05, -0.6),
        };
        for kind in Elementary::ALL {
            for x in [
                Jet::new(0.7, 0.35, -0.2),
                Jet::new(-2.9, -1.5, 3.0),
                Jet::constant(0.0),
            ] {
                let fast = kind.apply(x, p);
                let slow = kind.matrix_jet(x) * p;
                for (a, b) in [(fast.r, slow.r), (fast.v, slow.v), (fast.a, slow.a)] {
                    assert!(a.abs_diff_eq(b, 1e-14), "{kind:?} {x:?}: {a} vs {b}");
                }
            }
        }
    }

    #[test]
    fn operations_parse_with_columns() {
        let (k, e) = parse_operation("  Rz(q1 + pi/2)").unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(k, Elementary::Z6);
        assert_eq!(e.symbols(), vec![("q1", 6)]);
        let err = parse_operation("T_Z1 l2").unwrap_err();
        assert_eq!(err.column, 5);
        let err = parse_operation("T_Z1(l2 +)").unwrap_err();
        assert_eq!(
            (err.column, err.message.to_string().as_str()),
            (10, "expected a number or a name after '+'")
        );
    }
}
