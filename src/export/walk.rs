//! The one walk over a [`Plan`] that both scripts share (issue 12, item 7): part 1's
//! elementary matrices, transforms, partial products and point, and part 2's
//! parameters, motion laws and x1M, y1M, z1M, in the plan's order. A [`Target`] says how
//! one item is written in its language; the walk decides what comes, in which order.

use super::code::{float, Dialect};
use super::plan::{JointCode, Plan, Position};
use crate::expr::Expr;
use crate::kinematics::{Elementary, MotionLaw};

/// How a script's language writes each item of the walk.
pub(super) trait Target {
    /// The dialect of part 1's symbolic expressions.
    fn symbolic(&self) -> Dialect;
    /// The dialect of part 2's numeric expressions.
    fn numeric(&self) -> Dialect;
    /// A comment line.
    fn comment(&self, out: &mut String, text: &str);
    /// `kind(a)` as a symbolic 4×4 matrix, `a` the argument's code.
    fn elementary(&self, kind: Elementary, a: &str) -> String;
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
    /// A motion law's code on the grid `t`.
    fn law(&self, law: &MotionLaw) -> String;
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

/// Part 1: each transform's elementary matrices and product, the partial products,
/// and r_nM.
pub(super) fn products(out: &mut String, plan: &Plan, target: &dyn Target) {
    let sym = |e: &Expr| target.symbolic().expr(e, &plan.names);
    for tr in &plan.transforms {
        let written: Vec<&str> = tr.ops.iter().map(|o| o.written.as_str()).collect();
        target.comment(out, &format!("{} = {}", tr.label, written.join("*")));
        let several = tr.ops.len() > 1;
        for op in &tr.ops {
            let m = target.elementary(op.kind, &sym(&op.arg));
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
        target.assign(out, id, &target.law(law), Some(&comment));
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
