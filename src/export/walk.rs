//! The one walk over a [`Plan`] that both scripts share (issue 12, item 7): part 1's
//! elementary matrices, transforms, partial products and point, and part 2's
//! parameters, motion laws and x1M, y1M, z1M, in the plan's order. A [`Target`] says how
//! one item is written in its language; the walk decides what comes, in which order.

use std::fmt::Write as _;

use super::code::{elementary_rows, float, operand, Dialect};
use super::plan::{JointCode, Plan, Position};
use crate::expr::Expr;
use crate::kinematics::{Elementary, MotionLaw};

/// The coordinates a point carried through the matrices is held in, by axis.
pub(super) const AXES: [&str; 3] = ["x", "y", "z"];

/// How a script's language writes each item of the walk.
pub(super) trait Target {
    /// The dialect of part 1's symbolic expressions.
    fn symbolic(&self) -> Dialect;
    /// The dialect of part 2's numeric expressions.
    fn numeric(&self) -> Dialect;
    /// A comment line.
    fn comment(&self, out: &mut String, text: &str);
    /// How a symbolic 4×4 matrix is written: the prefix of `cos` and `sin` (`sp.`), what
    /// separates the cells of a row and the rows, and what opens and closes the matrix.
    fn matrix_syntax(&self) -> MatrixSyntax;
    /// `var` = `matrix`, one elementary matrix; `written` as the chain writes it when
    /// its transform has several.
    fn matrix(&self, out: &mut String, var: &str, matrix: &str, written: Option<&str>);
    /// `var` = the product of `factors`.
    fn product(&self, out: &mut String, var: &str, factors: &[&str]);
    /// `var` = the 4×4 identity (a transform without matrices).
    fn identity(&self, out: &mut String, var: &str);
    /// `var` = the column `[x; y; z; 1]`.
    fn point(&self, out: &mut String, var: &str, entries: [String; 3]);
    /// `id` = `code` in part 2, with a trailing comment if any.
    fn assign(&self, out: &mut String, id: &str, code: &str, comment: Option<&str>);
    /// How a motion law's arithmetic is written on the grid `t`.
    fn law_syntax(&self) -> LawSyntax;
    /// A constant law `q0` on the grid `t`.
    fn constant_law(&self, q0: f64) -> String;
    /// A constant `code` (`"0"` among them) as an array the size of `t`.
    fn constant_on_grid(&self, code: &str) -> String;
    /// The comment before the point is carried through the matrices.
    fn product_intro(&self, out: &mut String, t_1n: &str, r_nm: &str);
    /// x, y, z start at r_nM's entries, arrays the size of `t`.
    fn product_start(&self, out: &mut String, entries: [String; 3], r_nm: &str);
    /// One elementary matrix applied to x, y, z; `var` and `written` name it.
    fn apply(&self, out: &mut String, kind: Elementary, a: &str, var: &str, written: &str);
    /// x1M, y1M, z1M from x, y, z.
    fn product_end(&self, out: &mut String);
}

/// The pieces of [`Target::matrix_syntax`].
pub(super) struct MatrixSyntax {
    /// Before `cos(` and `sin(`.
    pub trig: &'static str,
    /// Between the cells of a row.
    pub cells: &'static str,
    /// Between the rows.
    pub rows: &'static str,
    /// Around the rows.
    pub open: &'static str,
    /// After the rows.
    pub close: &'static str,
}

/// The pieces of [`Target::law_syntax`].
pub(super) struct LawSyntax {
    /// Addition.
    pub plus: &'static str,
    /// Element-wise multiplication.
    pub times: &'static str,
    /// t²/2 element-wise.
    pub half_square: &'static str,
    /// The sine of an array.
    pub sin: &'static str,
}

/// `kind(a)`, Brát's elementary matrix with `a` the argument's code, as a symbolic 4×4
/// matrix of the target's language.
fn elementary(kind: Elementary, a: &str, target: &dyn Target) -> String {
    let MatrixSyntax {
        trig,
        cells,
        rows,
        open,
        close,
    } = target.matrix_syntax();
    let (c, s, ms) = (
        format!("{trig}cos({a})"),
        format!("{trig}sin({a})"),
        format!("-{trig}sin({a})"),
    );
    let written: Vec<String> = elementary_rows(kind, a, &c, &s, &ms)
        .iter()
        .map(|r| format!("[{}]", r.join(cells)))
        .collect();
    format!("{open}{}{close}", written.join(rows))
}

/// A motion law's code on the grid `t`.
fn law(l: &MotionLaw, target: &dyn Target) -> String {
    let LawSyntax {
        plus,
        times,
        half_square,
        sin,
    } = target.law_syntax();
    let (q, w) = (float, operand);
    match *l {
        MotionLaw::Constant { q0 } => target.constant_law(q0),
        MotionLaw::Linear { q0, omega } => format!("{}{plus}{}{times}t", q(q0), w(omega)),
        MotionLaw::Quadratic { q0, omega, epsilon } => {
            let (q0, omega, epsilon) = (q(q0), w(omega), w(epsilon));
            format!("{q0}{plus}{omega}{times}t{plus}{epsilon}{times}{half_square}")
        }
        MotionLaw::Harmonic {
            centre: c,
            amplitude: a,
            frequency: f,
            phase: p,
        } => {
            let (c, a, f, p) = (q(c), w(a), w(f), w(p));
            format!("{c}{plus}{a}{times}{sin}({f}{times}t{plus}{p})")
        }
    }
}

/// The script's first comment lines, each begun by `mark` (`%`, `#`): what exported it,
/// then the plan's header.
pub(super) fn header(out: &mut String, plan: &Plan, file: &str, mark: &str) {
    line!(
        out,
        "{mark} {file}: exported by Chainlab {}",
        env!("CARGO_PKG_VERSION")
    );
    for l in &plan.header {
        if l.is_empty() {
            line!(out, "{mark}");
        } else {
            line!(out, "{mark} {l}");
        }
    }
}

/// Part 1: each transform's elementary matrices and product, the partial products,
/// and r_nM.
pub(super) fn products(out: &mut String, plan: &Plan, target: &dyn Target) {
    let sym = |e: &Expr| target.symbolic().expr(e, &plan.names);
    for tr in &plan.transforms {
        let written: Vec<&str> = tr.ops.iter().map(|o| o.written.as_str()).collect();
        target.comment(out, &format!("{} = {}", tr.label, written.join("*")));
        let several = tr.ops.len() > 1;
        for op in &tr.ops {
            let m = elementary(op.kind, &sym(&op.arg), target);
            target.matrix(out, &op.var, &m, several.then_some(op.written.as_str()));
        }
        if several {
            let vars: Vec<&str> = tr.ops.iter().map(|o| o.var.as_str()).collect();
            target.product(out, &tr.var, &vars);
        } else if tr.ops.is_empty() {
            target.identity(out, &tr.var);
        }
    }
    for (v, l, r) in &plan.partials {
        target.product(out, v, &[l, r]);
    }
    let [px, py, pz] = &plan.point;
    target.point(out, &plan.r_nm, [sym(px), sym(py), sym(pz)]);
}

/// Part 2's parameters, with their values and units.
pub(super) fn parameters(out: &mut String, plan: &Plan, target: &dyn Target) {
    for (id, value, unit) in &plan.parameters {
        target.assign(out, id, &float(*value), Some(unit));
    }
}

/// What a law is, for its comment.
pub(super) fn law_comment(l: &MotionLaw, unit: &str) -> String {
    match *l {
        MotionLaw::Constant { q0 } => format!("constant, q0 = {} {unit}", float(q0)),
        MotionLaw::Linear { q0, omega } => {
            format!("linear, q0 + omega*t: q0 = {} {unit}, omega = {} {unit}/s", float(q0), float(omega))
        }
        MotionLaw::Quadratic { q0, omega, epsilon } => format!(
            "quadratic, q0 + omega*t + epsilon*t^2/2: q0 = {} {unit}, omega = {} {unit}/s, epsilon = {} {unit}/s^2",
            float(q0),
            float(omega),
            float(epsilon)
        ),
        MotionLaw::Harmonic {
            centre,
            amplitude,
            frequency,
            phase,
        } => format!(
            "harmonic, c + A*sin(W*t + p): c = {} {unit}, A = {} {unit}, W = {} rad/s, p = {} rad",
            float(centre),
            float(amplitude),
            float(frequency),
            float(phase)
        ),
    }
}

/// Part 2's motion laws on the grid.
pub(super) fn laws(out: &mut String, plan: &Plan, target: &dyn Target) {
    if !plan.joints.is_empty() {
        target.comment(out, "the motion laws");
    }
    for j in &plan.joints {
        let JointCode {
            id,
            name,
            unit,
            law,
        } = j;
        let comment = format!("{name} [{unit}]: {}", law_comment(law, unit));
        target.assign(out, id, &self::law(law, target), Some(&comment));
    }
}

/// Part 2's x1M, y1M, z1M on the grid: the formula of part 1, or the point carried
/// through the elementary matrices, the last first.
pub(super) fn position(out: &mut String, plan: &Plan, target: &dyn Target) {
    let num = |e: &Expr| target.numeric().expr(e, &plan.names);
    match &plan.position {
        Position::Formula(r) => {
            target.comment(out, "r_1M as part 1 multiplies it out, every time at once");
            for (v, e) in ["x1M", "y1M", "z1M"].iter().zip(r) {
                let code = num(e);
                let code = if plan.moves(e) {
                    code
                } else {
                    target.constant_on_grid(&code)
                };
                target.assign(out, v, &code, None);
            }
        }
        Position::Product => {
            target.product_intro(out, &plan.t_1n, &plan.r_nm);
            let [px, py, pz] = &plan.point;
            target.product_start(out, [num(px), num(py), num(pz)], &plan.r_nm);
            for tr in plan.transforms.iter().rev() {
                for op in tr.ops.iter().rev() {
                    target.apply(out, op.kind, &num(&op.arg), &op.var, &op.written);
                }
            }
            target.product_end(out);
        }
    }
}

/// A panel of a figure of part 2: what is plotted against what, in which colour, with
/// which words.
pub(super) struct Panel {
    /// Its place in the figure's grid of panels, from 1.
    pub at: usize,
    /// The variables plotted: x, y and, in a 3D panel, z.
    pub x: &'static str,
    pub y: &'static str,
    pub z: Option<&'static str>,
    /// The line's colour (MATLAB's and matplotlib's letter).
    pub colour: &'static str,
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub z_label: Option<&'static str>,
    /// A projection of the trajectory (y1M against x1M, …).
    pub projection: bool,
}

/// A figure of part 2, numbered as the paper's MATLAB scripts number them.
pub(super) struct Figure {
    pub number: u8,
    pub name: &'static str,
    /// A comment before it, if any.
    pub note: Option<&'static str>,
    /// Its panels' grid, rows and columns.
    pub grid: (u8, u8),
    /// Its size in inches (matplotlib's `figsize`).
    pub size: (u8, u8),
    pub panels: Vec<Panel>,
}

/// Part 2's figures: Fig. 2b's three panels for a chain whose M stays in the plane
/// z1 = 0, Fig. 6a and 6b for a spatial one.
pub(super) fn figures(planar: bool) -> Vec<Figure> {
    let panel = |at, (x, y), colour, title: String, (x_label, y_label): (String, String)| Panel {
        at,
        x,
        y,
        z: None,
        colour,
        title,
        x_label,
        y_label,
        z_label: None,
        projection: false,
    };
    if planar {
        let metres = |v: &str| format!("{v} [m]");
        let panels = vec![
            panel(
                1,
                ("x1M", "y1M"),
                "k",
                "Trajectory y1M=y1M(x1M)".into(),
                (metres("x1M"), metres("y1M")),
            ),
            panel(
                2,
                ("t", "x1M"),
                "b",
                "x1M=x1M(t)".into(),
                ("Time [sec]".into(), metres("x1M")),
            ),
            panel(
                3,
                ("t", "y1M"),
                "g",
                "y1M=y1M(t)".into(),
                ("Time [sec]".into(), metres("y1M")),
            ),
        ];
        return vec![Figure {
            number: 4,
            name: "Trajectory y1M=f(x1M) of M, position x1M=x1M(t), y1M=y1M(t)",
            note: None,
            grid: (1, 3),
            size: (15, 5),
            panels,
        }];
    }
    let trajectory = || Panel {
        at: 1,
        x: "x1M",
        y: "y1M",
        z: Some("z1M"),
        colour: "k",
        title: "Trajectory of point M".into(),
        x_label: "x1M [m]".into(),
        y_label: "y1M [m]".into(),
        z_label: Some("z1M [m]"),
        projection: false,
    };
    let colours = ["c", "m", "g"];
    let mut positions = vec![trajectory()];
    for (k, v) in ["x1M", "y1M", "z1M"].into_iter().enumerate() {
        let words = ("t [s]".to_string(), format!("{v} [m]"));
        positions.push(panel(
            k + 2,
            ("t", v),
            colours[k],
            format!("Position {v}={v}(t)"),
            words,
        ));
    }
    let mut projections = vec![trajectory()];
    for (k, (x, y)) in [("x1M", "y1M"), ("x1M", "z1M"), ("y1M", "z1M")]
        .into_iter()
        .enumerate()
    {
        let words = (format!("{x} [m]"), format!("{y} [m]"));
        let mut p = panel(k + 2, (x, y), colours[k], format!("{y}={y}({x})"), words);
        p.projection = true;
        projections.push(p);
    }
    let spatial = |number, name, note, panels| Figure {
        number,
        name,
        note: Some(note),
        grid: (2, 2),
        size: (10, 8),
        panels,
    };
    vec![
        spatial(
            5,
            "Position x1M=x1M(t), y1M=y1M(t), z1M=z1M(t)",
            "Fig. 6a: the trajectory and x1M(t), y1M(t), z1M(t)",
            positions,
        ),
        spatial(
            6,
            "Trajectory and position y1M=y1M(x1M), z1M=z1M(x1M), z1M=z1M(y1M)",
            "Fig. 6b: the trajectory and its projections",
            projections,
        ),
    ]
}
