//! Reports of a chain's kinematics for people and programs: readable tables, JSON and CSV.
//!
//! A [`Report`] holds every matrix of Brát's method for a chain at chosen times: the
//! elementary matrices of each transform, the transforms T_i,i+1, the partial products
//! T_13, T_14, ..., the whole chain T_1n and the point M (r_nM, r_1M, v_1M, a_1M). It is
//! plain data that serializes with serde, so the command-line tool prints it as JSON and
//! the web page can show it; [`Report::table`] renders it as aligned plain text.
//! [`write_trajectory_csv`] writes a sampled [`Trajectory`] as CSV.
//!
//! All values are in SI units and radians (m, m/s, m/s²; rad, rad/s, rad/s²); time in s.
//! Matrices are 4×4 homogeneous matrices written row by row (`matrix[row][column]`);
//! vectors are homogeneous 4-vectors (w = 1 for a position, w = 0 for v and a).

use std::fmt;
use std::io;

use glam::{DMat4, DVec3, DVec4};
use serde::Serialize;

use crate::kinematics::{
    member_pair_label, transform_label, Chain, NotFiniteError, Trajectory, Unit,
};

/// A 4×4 matrix, row-major: `m[row][column]`.
pub type Matrix = [[f64; 4]; 4];

/// A homogeneous 4-vector `[x, y, z, w]`.
pub type Vector = [f64; 4];

/// The digits after the decimal point in [`Report::table`].
pub const TABLE_DECIMALS: usize = 6;

/// Every matrix of a chain at one or more times.
///
/// # Examples
/// The R-T-T manipulator of the paper at t = 2 s, checked against eq. (17):
/// ```
/// use chainlab::report::Report;
/// let chain = chainlab::model::load_builtin("rtt-paper")?;
/// let report = Report::new(&chain, &[2.0])?;
/// let at = &report.snapshots[0];
/// let (phi12, xi23, eta34) = (0.35 * 2.0_f64, 0.2, 0.2);
/// assert!((at.r_1m[0] - (0.5 + eta34) * phi12.cos()).abs() < 1e-12);
/// assert!((at.r_1m[2] - (0.3 + xi23)).abs() < 1e-12);
/// assert_eq!(at.transforms[0].label, "T_12");
/// assert_eq!(at.partial_products[0].label, "T_13");
/// assert!(report.table().to_string().contains("r_1M"));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Report {
    /// Which model this is.
    pub model: ModelInfo,
    /// The number of members, base included (n: the chain runs from member 1 to member n).
    pub members: usize,
    /// The named constants.
    pub parameters: Vec<ParameterRow>,
    /// The chain at each requested time, in the order asked for.
    pub snapshots: Vec<Snapshot>,
}

/// The model's identity.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModelInfo {
    /// Short identifier, e.g. `rr-paper`.
    pub name: String,
    /// Human title.
    pub title: String,
    /// A paragraph about the model.
    pub description: String,
    /// The point M in the last member's frame: x, y, z as expressions.
    pub point: [String; 3],
}

/// A named constant with its value.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ParameterRow {
    /// The name used in expressions.
    pub name: String,
    /// The value in SI units.
    pub value: f64,
    /// The SI unit of `value`: `m` or `rad`.
    pub unit: String,
}

/// A joint coordinate at one time.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct JointState {
    /// The name used in expressions (`phi2`).
    pub name: String,
    /// The generalised coordinate it is in the paper (`q1`), if the model says.
    pub label: Option<String>,
    /// The SI unit of `q`: `rad` or `m` (per s for `q_dot`, per s² for `q_ddot`).
    pub unit: String,
    /// q
    pub q: f64,
    /// q̇ = dq/dt
    pub q_dot: f64,
    /// q̈ = d²q/dt²
    pub q_ddot: f64,
}

/// One elementary matrix of a transform.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OperationReport {
    /// How it is written: `T_Z6(phi2)`.
    pub text: String,
    /// Its value.
    pub matrix: Matrix,
}

/// One transform T_i,i+1 and the elementary matrices it is the product of.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TransformReport {
    /// `T_12`, `T_23`, ... (see [`transform_label`]).
    pub label: String,
    /// The product it is, e.g. `T_Z6(phi3)·T_Z1(l2)`.
    pub text: String,
    /// Its elementary matrices, in order of multiplication.
    pub operations: Vec<OperationReport>,
    /// The product of `operations`.
    pub matrix: Matrix,
}

/// A matrix with its name.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LabelledMatrix {
    /// `T_13`, `T_14`, ...
    pub label: String,
    /// Its value.
    pub matrix: Matrix,
}

/// Every matrix of the chain at one time.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Snapshot {
    /// The time, s.
    pub t: f64,
    /// q, q̇, q̈ of each joint.
    pub joints: Vec<JointState>,
    /// T_12, T_23, ... with their elementary matrices.
    pub transforms: Vec<TransformReport>,
    /// The partial products T_13 = T_12·T_23, T_14 = T_13·T_34, ... (empty for a chain of
    /// one transform; the last one is T_1n).
    pub partial_products: Vec<LabelledMatrix>,
    /// T_1n = T_12·T_23·…·T_n-1,n, the whole chain (eq. 2 / eq. 10), labelled with its
    /// member numbers (`T_13` for three members).
    pub t_1n: LabelledMatrix,
    /// r_nM, the point M in the last member's frame (w = 1).
    pub r_nm: Vector,
    /// r_1M = T_1n·r_nM, the point M in the base frame (eqs. 1, 9, 17).
    pub r_1m: Vector,
    /// v_1M = ṙ_1M (eq. 18; w = 0).
    pub v_1m: Vector,
    /// a_1M = r̈_1M (eq. 19; w = 0).
    pub a_1m: Vector,
}

/// Turns -0.0 into 0.0 and leaves every other value as it is.
fn unsigned_zero(x: f64) -> f64 {
    x + 0.0
}

fn matrix(m: &DMat4) -> Matrix {
    [0, 1, 2, 3].map(|r| m.row(r).to_array().map(unsigned_zero))
}

fn vector(v: DVec4) -> Vector {
    v.to_array().map(unsigned_zero)
}

fn si_symbol(unit: Unit) -> &'static str {
    if unit.is_angle() {
        Unit::Radian.symbol()
    } else {
        Unit::Metre.symbol()
    }
}

impl Report {
    /// Evaluates `chain` at each of `times` (s).
    ///
    /// # Errors
    /// [`NotFiniteError`] at the first time where a result is NaN or infinite.
    pub fn new(chain: &Chain, times: &[f64]) -> Result<Self, NotFiniteError> {
        let spec = chain.spec();
        let point = chain.point();
        let model = ModelInfo {
            name: spec.name.clone(),
            title: spec.title.clone(),
            description: spec.description.clone(),
            point: [0, 1, 2].map(|c| point[c].to_string()),
        };
        let parameters = spec
            .parameters
            .iter()
            .map(|p| ParameterRow {
                name: p.name.clone(),
                value: unsigned_zero(p.value),
                unit: si_symbol(p.unit).to_string(),
            })
            .collect();
        let snapshots = times
            .iter()
            .map(|&t| Snapshot::new(chain, t))
            .collect::<Result<_, _>>()?;
        Ok(Self {
            model,
            members: chain.members(),
            parameters,
            snapshots,
        })
    }

    /// The report as aligned plain text, for reading or printing (see [`Table`]).
    #[must_use]
    pub fn table(&self) -> Table<'_> {
        Table { report: self }
    }

    /// The report as aligned plain text, as a string.
    #[must_use]
    pub fn to_table(&self) -> String {
        self.table().to_string()
    }
}

impl Snapshot {
    /// Evaluates `chain` at time `t` (s).
    ///
    /// # Errors
    /// [`NotFiniteError`] if a result is NaN or infinite.
    pub fn new(chain: &Chain, t: f64) -> Result<Self, NotFiniteError> {
        let k = chain.evaluate(t)?;
        let joints = chain
            .joints()
            .iter()
            .zip(&k.joints)
            .map(|(j, q)| JointState {
                name: j.name.clone(),
                label: j.label.clone(),
                unit: si_symbol(j.unit).to_string(),
                q: unsigned_zero(q.value),
                q_dot: unsigned_zero(q.d1),
                q_ddot: unsigned_zero(q.d2),
            })
            .collect();
        let transforms = chain
            .transforms()
            .iter()
            .zip(k.elementary.iter().zip(&k.transforms))
            .enumerate()
            .map(|(i, (tr, (elementary, product)))| {
                let operations: Vec<OperationReport> = tr
                    .operations
                    .iter()
                    .zip(elementary)
                    .map(|(op, m)| OperationReport {
                        text: op.to_text(),
                        matrix: matrix(&m.m),
                    })
                    .collect();
                TransformReport {
                    label: transform_label(i),
                    text: operations
                        .iter()
                        .map(|o| o.text.as_str())
                        .collect::<Vec<_>>()
                        .join("·"),
                    operations,
                    matrix: matrix(&product.m),
                }
            })
            .collect();
        let partial_products = k
            .partial
            .iter()
            .enumerate()
            .skip(1)
            .map(|(i, m)| LabelledMatrix {
                label: member_pair_label("T", 1, i + 2),
                matrix: matrix(&m.m),
            })
            .collect();
        Ok(Self {
            t,
            joints,
            transforms,
            partial_products,
            t_1n: LabelledMatrix {
                label: member_pair_label("T", 1, chain.members()),
                matrix: matrix(&k.t_1n()),
            },
            r_nm: vector(k.r_nm()),
            r_1m: vector(k.r_1m()),
            v_1m: vector(k.v_1m()),
            a_1m: vector(k.a_1m()),
        })
    }
}

/// `x` with [`TABLE_DECIMALS`] digits after the point; a value that rounds to zero is
/// written `0.000000`, never `-0.000000`.
///
/// # Examples
/// ```
/// use chainlab::report::fixed;
/// assert_eq!(fixed(-1e-17), "0.000000");
/// assert_eq!(fixed(-0.5), "-0.500000");
/// ```
#[must_use]
pub fn fixed(x: f64) -> String {
    let s = format!("{x:.TABLE_DECIMALS$}");
    match s.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        _ => s,
    }
}

/// How a column of a [`Grid`] is aligned.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Align {
    Left,
    Right,
}

/// Rows of cells, written after `indent` spaces with each column as wide as its widest
/// cell. Columns past `align` are right-aligned and at least `min_width` wide.
struct Grid<'a> {
    align: &'a [Align],
    rows: Vec<Vec<String>>,
    indent: usize,
    min_width: usize,
}

impl<'a> Grid<'a> {
    /// A table of labelled rows, indented by two spaces.
    fn new(align: &'a [Align], rows: Vec<Vec<String>>) -> Self {
        Self {
            align,
            rows,
            indent: 2,
            min_width: 0,
        }
    }

    /// A matrix, its columns at least as wide as `-0.000000` so that matrices line up.
    fn matrix(m: &Matrix, indent: usize) -> Self {
        Self {
            align: &[],
            rows: m
                .iter()
                .map(|row| row.iter().map(|&x| fixed(x)).collect())
                .collect(),
            indent,
            min_width: TABLE_DECIMALS + 3,
        }
    }
}

impl fmt::Display for Grid<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let columns = self.rows.iter().map(Vec::len).max().unwrap_or(0);
        let widths: Vec<usize> = (0..columns)
            .map(|c| {
                let min = match self.align.get(c) {
                    Some(Align::Left) => 0,
                    _ => self.min_width,
                };
                self.rows
                    .iter()
                    .filter_map(|r| r.get(c))
                    .map(|s| s.chars().count())
                    .fold(min, usize::max)
            })
            .collect();
        for row in &self.rows {
            let mut line = " ".repeat(self.indent);
            for (c, (cell, w)) in row.iter().zip(&widths).enumerate() {
                if c > 0 {
                    line.push_str("  ");
                }
                match self.align.get(c).copied().unwrap_or(Align::Right) {
                    Align::Left => line.push_str(&format!("{cell:<w$}")),
                    Align::Right => line.push_str(&format!("{cell:>w$}")),
                }
            }
            writeln!(f, "{}", line.trim_end())?;
        }
        Ok(())
    }
}

/// A [`Report`] as aligned plain text: the model, its parameters and, at each time, the
/// joints, every matrix and the point M. Numbers have [`TABLE_DECIMALS`] digits after the
/// point. Made by [`Report::table`]; write it with `{}`.
#[derive(Debug, Clone, Copy)]
pub struct Table<'a> {
    report: &'a Report,
}

impl fmt::Display for Table<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let r = self.report;
        let n = r.members;
        if r.model.title.is_empty() {
            writeln!(f, "{}", r.model.name)?;
        } else {
            writeln!(f, "{}: {}", r.model.name, r.model.title)?;
        }
        if !r.model.description.is_empty() {
            writeln!(f, "{}", r.model.description)?;
        }
        writeln!(
            f,
            "{n} members, {} transforms; SI units (m, rad, s), matrices row by row",
            n.saturating_sub(1)
        )?;
        if !r.parameters.is_empty() {
            writeln!(f, "\nParameters")?;
            let rows = r
                .parameters
                .iter()
                .map(|p| vec![p.name.clone(), fixed(p.value), p.unit.clone()])
                .collect();
            write!(
                f,
                "{}",
                Grid::new(&[Align::Left, Align::Right, Align::Left], rows)
            )?;
        }
        let [x, y, z] = &r.model.point;
        writeln!(f, "\nPoint M in member {n}: r_{n}M = [{x}, {y}, {z}, 1]")?;
        for s in &r.snapshots {
            writeln!(f)?;
            snapshot(f, s, n)?;
        }
        Ok(())
    }
}

/// One time of the [`Table`].
fn snapshot(f: &mut fmt::Formatter<'_>, s: &Snapshot, n: usize) -> fmt::Result {
    writeln!(f, "== t = {} s ==", s.t)?;
    if !s.joints.is_empty() {
        writeln!(f, "\nJoints")?;
        let mut rows = vec![["name", "label", "unit", "q", "q_dot", "q_ddot"]
            .map(String::from)
            .to_vec()];
        rows.extend(s.joints.iter().map(|j| {
            vec![
                j.name.clone(),
                j.label.clone().unwrap_or_default(),
                j.unit.clone(),
                fixed(j.q),
                fixed(j.q_dot),
                fixed(j.q_ddot),
            ]
        }));
        write!(
            f,
            "{}",
            Grid::new(&[Align::Left, Align::Left, Align::Left], rows)
        )?;
    }
    for tr in &s.transforms {
        writeln!(f, "\n{} = {}", tr.label, tr.text)?;
        if tr.operations.len() > 1 {
            for op in &tr.operations {
                writeln!(f, "  {}", op.text)?;
                write!(f, "{}", Grid::matrix(&op.matrix, 4))?;
            }
            writeln!(f, "  {}", tr.label)?;
        }
        write!(f, "{}", Grid::matrix(&tr.matrix, 4))?;
    }
    for (i, p) in s.partial_products.iter().enumerate() {
        let previous = member_pair_label("T", 1, i + 2);
        let last = transform_label(i + 1);
        writeln!(f, "\n{} = {previous}·{last}", p.label)?;
        write!(f, "{}", Grid::matrix(&p.matrix, 4))?;
    }
    writeln!(f, "\nT_1n = {}", s.t_1n.label)?;
    writeln!(f, "\nPoint M: r_1M = {}·r_{n}M", s.t_1n.label)?;
    let mut rows = vec![["", "x", "y", "z", "w"].map(String::from).to_vec()];
    for (label, v) in [
        (format!("r_{n}M"), &s.r_nm),
        ("r_1M".to_string(), &s.r_1m),
        ("v_1M".to_string(), &s.v_1m),
        ("a_1M".to_string(), &s.a_1m),
    ] {
        let mut row = vec![label];
        row.extend(v.iter().map(|&x| fixed(x)));
        rows.push(row);
    }
    let vectors = Grid {
        min_width: TABLE_DECIMALS + 3,
        ..Grid::new(&[Align::Left], rows)
    };
    write!(f, "{vectors}")
}

/// The CSV header for a trajectory of `chain`:
/// `t,<joint>,<joint>_dot,<joint>_ddot,...,x1M,y1M,z1M,vx1M,vy1M,vz1M,ax1M,ay1M,az1M`.
#[must_use]
pub fn csv_header(chain: &Chain) -> String {
    let mut h = String::from("t");
    for j in chain.joints() {
        h.push_str(&format!(",{0},{0}_dot,{0}_ddot", j.name));
    }
    h.push_str(",x1M,y1M,z1M,vx1M,vy1M,vz1M,ax1M,ay1M,az1M");
    h
}

fn push_number(line: &mut String, x: f64) {
    line.push(',');
    line.push_str(&unsigned_zero(x).to_string());
}

fn push_vector(line: &mut String, v: DVec3) {
    for x in v.to_array() {
        push_number(line, x);
    }
}

/// Writes `trajectory` (sampled from `chain`) as CSV: the [`csv_header`], then one row per
/// sample. Numbers are written in full precision (they read back as the same `f64`), with
/// `-0` written as `0`.
///
/// # Errors
/// An error from `out`.
///
/// # Examples
/// ```
/// use chainlab::kinematics::TimeGrid;
/// let chain = chainlab::model::load_builtin("rr-paper")?;
/// let trajectory = chain.sample(&TimeGrid::new(0.0, 0.5, 1.0)?)?;
/// let mut csv = Vec::new();
/// chainlab::report::write_trajectory_csv(&mut csv, &chain, &trajectory)?;
/// let csv = String::from_utf8(csv)?;
/// assert!(csv.starts_with("t,phi2,phi2_dot,phi2_ddot,phi3,"));
/// assert_eq!(csv.lines().count(), 4);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn write_trajectory_csv<W: io::Write>(
    out: &mut W,
    chain: &Chain,
    trajectory: &Trajectory,
) -> io::Result<()> {
    writeln!(out, "{}", csv_header(chain))?;
    let mut line = String::new();
    for (k, &t) in trajectory.t.iter().enumerate() {
        line.clear();
        line.push_str(&unsigned_zero(t).to_string());
        for q in chain.joint_positions(t) {
            for x in [q.value, q.d1, q.d2] {
                push_number(&mut line, x);
            }
        }
        for v in [&trajectory.r, &trajectory.v, &trajectory.a] {
            push_vector(&mut line, v.get(k).copied().unwrap_or_default());
        }
        line.push('\n');
        out.write_all(line.as_bytes())?;
    }
    Ok(())
}

/// [`write_trajectory_csv`] into a string.
///
/// # Errors
/// Never in practice (writing to memory); the type is that of [`write_trajectory_csv`].
pub fn trajectory_csv(chain: &Chain, trajectory: &Trajectory) -> io::Result<String> {
    let mut out = Vec::new();
    write_trajectory_csv(&mut out, chain, trajectory)?;
    String::from_utf8(out).map_err(|e| io::Error::new(io::ErrorKind::InvalidData, e))
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use crate::kinematics::TimeGrid;
    use crate::model::{load_builtin, BUILTIN};

    #[test]
    fn fixed_never_prints_negative_zero() {
        assert_eq!(fixed(0.0), "0.000000");
        assert_eq!(fixed(-0.0), "0.000000");
        assert_eq!(fixed(-4e-7), "0.000000");
        assert_eq!(fixed(-6e-7), "-0.000001");
        assert_eq!(fixed(1.5), "1.500000");
        assert_eq!(fixed(-12.25), "-12.250000");
    }

    #[test]
    fn rtt_matches_eqs_17_and_18() {
        let chain = load_builtin("rtt-paper").unwrap();
        let report = Report::new(&chain, &[2.0, 30.0]).unwrap();
        for s in &report.snapshots {
            let (phi, xi, eta) = (0.35 * s.t, 0.1 * s.t, 0.1 * s.t);
            let (d4, b) = (0.5, 0.3);
            let r = [(d4 + eta) * phi.cos(), (d4 + eta) * phi.sin(), b + xi, 1.0];
            let v = [
                0.1 * phi.cos() - (d4 + eta) * 0.35 * phi.sin(),
                0.1 * phi.sin() + (d4 + eta) * 0.35 * phi.cos(),
                0.1,
                0.0,
            ];
            for c in 0..4 {
                assert!((s.r_1m[c] - r[c]).abs() < 1e-12, "r_1M[{c}] at t = {}", s.t);
                assert!((s.v_1m[c] - v[c]).abs() < 1e-12, "v_1M[{c}] at t = {}", s.t);
            }
            assert_eq!(s.r_nm, [0.5, 0.0, 0.3, 1.0]);
        }
    }

    #[test]
    fn labels_and_products_are_consistent() {
        for b in BUILTIN {
            let chain = load_builtin(b.name).unwrap();
            let s = Snapshot::new(&chain, chain.grid().time(0)).unwrap();
            let n = chain.members();
            assert_eq!(s.transforms.len(), n - 1);
            assert_eq!(s.partial_products.len(), n - 2);
            assert_eq!(s.t_1n.label, member_pair_label("T", 1, n));
            if let Some(last) = s.partial_products.last() {
                assert_eq!(last.label, s.t_1n.label);
                assert_eq!(last.matrix, s.t_1n.matrix);
            }
            for (i, tr) in s.transforms.iter().enumerate() {
                assert_eq!(tr.label, transform_label(i));
                // Each transform is the product of its elementary matrices.
                let product = tr.operations.iter().fold(DMat4::IDENTITY, |acc, op| {
                    acc * DMat4::from_cols_array_2d(&op.matrix).transpose()
                });
                let m = DMat4::from_cols_array_2d(&tr.matrix).transpose();
                assert!(product.abs_diff_eq(m, 1e-12), "{} of {}", tr.label, b.name);
            }
            // r_1M = T_1n · r_nM
            let t1n = DMat4::from_cols_array_2d(&s.t_1n.matrix).transpose();
            let r = t1n * DVec4::from_array(s.r_nm);
            assert!(
                r.abs_diff_eq(DVec4::from_array(s.r_1m), 1e-12),
                "{}",
                b.name
            );
            assert!(s.r_1m[3] == 1.0 && s.v_1m[3] == 0.0 && s.a_1m[3] == 0.0);
        }
    }

    #[test]
    fn table_names_every_matrix() {
        let chain = load_builtin("rr-paper").unwrap();
        let text = Report::new(&chain, &[1.0]).unwrap().to_table();
        for label in [
            "T_12 = T_Z6(phi2)",
            "T_23 = T_Z6(phi3)·T_Z1(l2)",
            "T_Z1(l2)",
            "T_1n = T_13",
            "r_3M",
            "r_1M",
            "v_1M",
            "a_1M",
            "== t = 1 s ==",
        ] {
            assert!(text.contains(label), "{label} missing from\n{text}");
        }
        assert!(!text.contains("-0.000000"), "{text}");
    }

    #[test]
    fn csv_round_trips_and_has_one_row_per_sample() {
        let chain = load_builtin("rtt-paper").unwrap();
        let grid = TimeGrid::new(0.0, 0.1, 1.0).unwrap();
        let trajectory = chain.sample(&grid).unwrap();
        let csv = trajectory_csv(&chain, &trajectory).unwrap();
        let mut lines = csv.lines();
        assert_eq!(
            lines.next().unwrap(),
            "t,phi12,phi12_dot,phi12_ddot,xi23,xi23_dot,xi23_ddot,eta34,eta34_dot,eta34_ddot,\
             x1M,y1M,z1M,vx1M,vy1M,vz1M,ax1M,ay1M,az1M"
        );
        let rows: Vec<Vec<f64>> = lines
            .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
            .collect();
        assert_eq!(rows.len(), grid.len());
        for (k, row) in rows.iter().enumerate() {
            assert_eq!(row.len(), 19);
            assert_eq!(row[0], trajectory.t[k]);
            assert_eq!(row[10], trajectory.r[k].x);
            assert_eq!(row[18], trajectory.a[k].z);
        }
        assert_eq!(rows[10][0], 1.0);
    }
}
