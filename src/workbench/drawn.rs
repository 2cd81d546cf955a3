//! The student's answer, drawn: the entries of a step compiled against the chain's names
//! and evaluated at any time on the chain's motion laws, so that the page can draw what
//! the student's T_13 or r_1M means beside the truth (a ghost frame, a dashed curve).
//!
//! An entry may use what an answer may: the chain's parameters and joints (or their
//! labels, with [`Naming`]), the rates `q1_dot`, `q1_ddot`, `t`, and with `shorthand` the
//! textbook's `c1`, `s12`. Entries that are empty, do not parse or name something else
//! are skipped (each with its reason); the others are compiled once into the same postfix
//! programs the chain runs on (for one instant), and together into one graph that shares
//! what the entries have in common (for a whole time grid, `batch.rs`).

mod batch;

use std::collections::HashMap;

use glam::{DMat4, DVec3, DVec4};

use crate::check::expand_shorthand;
use crate::expr::{parse, ParseError};
use crate::kinematics::program::{Binding, Program};
use crate::kinematics::{Chain, Jet, Kinematics, TimeGrid};
use crate::steps::{Step, StepKind};
use crate::symbolic::Naming;
use crate::symbolic::TimeDependence;

/// The step the student is on and what they typed in it, as the workbench keeps it: what
/// the page draws the student's answer from.
#[derive(Debug, Clone, PartialEq)]
pub struct TypedStep {
    /// The step.
    pub step: Step,
    /// Its cells' texts, row by row (16 for a matrix, 4 for a vector).
    pub texts: Vec<String>,
    /// Whether the answers are written with the joints' labels (q1, q2).
    pub labels: bool,
}

/// Why an entry is not drawn.
#[derive(Debug, Clone, PartialEq)]
pub enum Skipped {
    /// Nothing typed.
    Empty,
    /// The text does not parse.
    Unreadable(ParseError),
    /// A name that is not the chain's, at this column.
    Unknown {
        /// the name as typed
        name: String,
        /// its column, from 1
        column: usize,
    },
}

/// One entry: compiled, or skipped with its reason.
#[derive(Debug, Clone, PartialEq)]
enum Entry {
    Drawn(Program),
    Skipped(Skipped),
}

/// A step's typed entries, compiled for drawing.
#[derive(Debug, Clone, PartialEq)]
pub struct DrawnAnswer {
    entries: Vec<Entry>,
    /// The drawn entries as one graph, for a whole time grid.
    batch: batch::Batch,
    /// the number of joints n: the program's joint slots are q (0..n), q̇ (n..2n), q̈ (2n..3n)
    joints: usize,
}

/// Reusable buffers for [`DrawnAnswer::at`].
#[derive(Debug, Default)]
pub struct Scratch {
    slots: Vec<f64>,
    stack: Vec<f64>,
}

impl DrawnAnswer {
    /// Compiles `texts` (row by row, as the workbench keeps them) against `chain`.
    #[must_use]
    pub fn compile(chain: &Chain, texts: &[String], naming: &Naming, shorthand: bool) -> Self {
        let joints = chain.joints();
        let n = joints.len();
        let mut names: HashMap<String, Binding> = HashMap::new();
        for p in &chain.spec().parameters {
            names.insert(p.name.clone(), Binding::Constant(p.value));
        }
        for (j, joint) in joints.iter().enumerate() {
            for order in 0..3 {
                let slot = Binding::Joint(order * n + j);
                names.insert(TimeDependence::derivative_name(&joint.name, order), slot);
            }
        }
        names.insert("t".to_string(), Binding::Time);
        let joint_names: Vec<String> = joints.iter().map(|j| j.name.clone()).collect();
        let defined = |s: &str| names.contains_key(s);
        let mut batch = batch::Batch::new(n);
        let entries = texts
            .iter()
            .map(|text| {
                if text.trim().is_empty() {
                    batch.skip();
                    return Entry::Skipped(Skipped::Empty);
                }
                let expr = match parse(text) {
                    Ok(e) => naming.to_chain(&e),
                    Err(e) => {
                        batch.skip();
                        return Entry::Skipped(Skipped::Unreadable(e));
                    }
                };
                let expr = if shorthand {
                    expand_shorthand(&expr, &joint_names, &defined)
                } else {
                    expr
                };
                match Program::compile(&expr, &names) {
                    Ok(p) => {
                        batch.add(&expr, &names);
                        Entry::Drawn(p)
                    }
                    Err(u) => {
                        batch.skip();
                        Entry::Skipped(Skipped::Unknown {
                            name: naming.display(u.name).into_owned(),
                            column: u.column,
                        })
                    }
                }
            })
            .collect();
        Self {
            entries,
            batch,
            joints: n,
        }
    }

    /// The entries not drawn, with their index and reason.
    pub fn skipped(&self) -> impl Iterator<Item = (usize, &Skipped)> + '_ {
        self.entries
            .iter()
            .enumerate()
            .filter_map(|(i, e)| match e {
                Entry::Skipped(s) => Some((i, s)),
                Entry::Drawn(_) => None,
            })
    }

    /// Whether every entry is drawn.
    #[must_use]
    pub fn is_complete(&self) -> bool {
        self.skipped().next().is_none()
    }

    /// Every entry's value at `t` on the chain's motion laws (NaN where skipped).
    pub fn at(&self, chain: &Chain, t: f64, scratch: &mut Scratch) -> Vec<f64> {
        let mut out = vec![f64::NAN; self.entries.len()];
        self.at_into(chain, t, scratch, &mut out);
        out
    }

    fn at_into(&self, chain: &Chain, t: f64, scratch: &mut Scratch, out: &mut [f64]) {
        let joints = chain.joints().iter().map(|joint| joint.motion.at(t));
        self.eval_into(joints, t, scratch, out);
    }

    fn eval_into(
        &self,
        joints: impl Iterator<Item = Jet>,
        t: f64,
        scratch: &mut Scratch,
        out: &mut [f64],
    ) {
        let n = self.joints;
        scratch.slots.clear();
        scratch.slots.resize(3 * n, 0.0);
        for (j, q) in joints.take(n).enumerate() {
            scratch.slots[j] = q.value;
            scratch.slots[n + j] = q.d1;
            scratch.slots[2 * n + j] = q.d2;
        }
        for (entry, value) in self.entries.iter().zip(out.iter_mut()) {
            *value = match entry {
                Entry::Drawn(p) => p.eval_value(&scratch.slots, t, &mut scratch.stack),
                Entry::Skipped(_) => f64::NAN,
            };
        }
    }

    /// A 4×4 answer at `t` as a matrix (rows as typed), when all 16 entries are drawn and
    /// finite: the frame the student's transform places.
    #[must_use]
    pub fn matrix_at(&self, chain: &Chain, t: f64, scratch: &mut Scratch) -> Option<DMat4> {
        if self.entries.len() != 16 || !self.is_complete() {
            return None;
        }
        let v = self.at(chain, t, scratch);
        if !v.iter().all(|x| x.is_finite()) {
            return None;
        }
        let column = |c: usize| DVec4::new(v[c], v[4 + c], v[8 + c], v[12 + c]);
        Some(DMat4::from_cols(column(0), column(1), column(2), column(3)))
    }

    /// A 4×4 answer as a matrix at the instant of `k` (its time and joint values, which
    /// may be set by hand), when all 16 entries are drawn and finite.
    #[must_use]
    pub fn matrix_in(&self, k: &Kinematics, scratch: &mut Scratch) -> Option<DMat4> {
        if self.entries.len() != 16 || !self.is_complete() {
            return None;
        }
        let mut v = vec![f64::NAN; 16];
        self.eval_into(k.joints.iter().copied(), k.t, scratch, &mut v);
        if !v.iter().all(|x| x.is_finite()) {
            return None;
        }
        let column = |c: usize| DVec4::new(v[c], v[4 + c], v[8 + c], v[12 + c]);
        Some(DMat4::from_cols(column(0), column(1), column(2), column(3)))
    }

    /// The first three entries of a vector answer over `grid`: x, y, z per sample, NaN
    /// where an entry is skipped or not finite (a drawing leaves a gap there). What the
    /// entries share is computed once per sample, a block of samples at a time; the values
    /// are those of [`DrawnAnswer::at`] up to the rounding of the sines and cosines
    /// (those of the trajectory sampler, within 2 ulp of the standard library's).
    #[must_use]
    pub fn sample_vector(&self, chain: &Chain, grid: &TimeGrid) -> Vec<[f64; 3]> {
        let mut out = Vec::with_capacity(grid.len());
        self.batch.sample(chain, grid.times(), &mut out);
        out
    }
}

/// Why (part of) a student's answer is not drawn.
#[derive(Debug, Clone, PartialEq)]
pub enum NotDrawn {
    /// These entries (by index, row by row) do not read or name something else.
    Unreadable(Vec<usize>),
    /// Some entries are still empty.
    Incomplete,
    /// The answer is not a number at some or all times (a gap, or no frame).
    NotANumber,
}

impl DrawnAnswer {
    /// Whether nothing is typed in the first `used` entries (there is nothing to draw,
    /// and nothing to say about it).
    #[must_use]
    pub fn is_blank(&self, used: usize) -> bool {
        self.entries[..used.min(self.entries.len())]
            .iter()
            .all(|e| matches!(e, Entry::Skipped(Skipped::Empty)))
    }

    /// Why the first `used` entries (16 for a frame, 3 for a curve) are not all drawn,
    /// when they are not; `None` too when nothing is typed (nothing to say).
    #[must_use]
    pub fn not_drawn(&self, used: usize) -> Option<NotDrawn> {
        if self.is_blank(used) {
            return None;
        }
        let used = &self.entries[..used.min(self.entries.len())];
        let empty = |e: &Entry| matches!(e, Entry::Skipped(Skipped::Empty));
        let unreadable: Vec<usize> = used
            .iter()
            .enumerate()
            .filter(|(_, e)| matches!(e, Entry::Skipped(s) if *s != Skipped::Empty))
            .map(|(i, _)| i)
            .collect();
        if !unreadable.is_empty() {
            Some(NotDrawn::Unreadable(unreadable))
        } else if used.iter().any(empty) {
            Some(NotDrawn::Incomplete)
        } else {
            None
        }
    }
}

/// Where the frame of a student's matrix answer `answer` to `step` is, in the base frame,
/// at the instant of `k`: for T_i,i+1 the true T_1i (from `k`) times the answer, for a
/// partial product T_1i the answer itself. `None` for the other steps (an elementary
/// matrix places no member's frame).
#[must_use]
pub fn ghost_frame(step: &Step, answer: DMat4, k: &Kinematics) -> Option<DMat4> {
    match step.kind {
        StepKind::Transform(0) | StepKind::Partial(_) => Some(answer),
        StepKind::Transform(i) => k.partial.get(i - 1).map(|before| before.m * answer),
        _ => None,
    }
}

/// The student's vector answer over a grid as points (x, y, z; NaN where an entry is not
/// drawn or not a number), and whether some were not a number.
#[must_use]
pub fn curve_points(sampled: &[[f64; 3]]) -> (Vec<DVec3>, bool) {
    let points: Vec<DVec3> = sampled.iter().map(|p| DVec3::from_array(*p)).collect();
    let gaps = points.iter().any(|p| !p.is_finite());
    (points, gaps)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::model::load_builtin;
    use crate::scene::{parameter_index, parameter_values};

    fn texts(entries: &[&str]) -> Vec<String> {
        entries.iter().map(|s| (*s).to_string()).collect()
    }

    /// The entries compiled with the chain's labels (`q1`), shorthand as `shorthand` says.
    fn compiled(chain: &Chain, entries: &[&str], shorthand: bool) -> DrawnAnswer {
        DrawnAnswer::compile(chain, &texts(entries), &Naming::labels(chain), shorthand)
    }

    /// A matrix typed as a rotation about z by q1, its entries above and below the
    /// diagonal given (`["-sin(q1)", "sin(q1)"]` is T_Z6(q1)).
    fn rotation_about_z(chain: &Chain, [above, below]: [&str; 2]) -> DrawnAnswer {
        let typed = [
            "cos(q1)", above, "0", "0", below, "cos(q1)", "0", "0", "0", "0", "1", "0", "0", "0",
            "0", "1",
        ];
        compiled(chain, &typed, false)
    }

    #[test]
    fn a_correct_r_1m_follows_eq_8_over_the_grid() {
        let chain = load_builtin("rr-paper").unwrap();
        let answer = compiled(
            &chain,
            &["(l2+l3)*cos(q1+q2)", "(l2+l3)*sin(q1+q2)", "0", "1"],
            false,
        );
        assert!(answer.is_complete());
        let grid = TimeGrid::new(1.0, 0.5, 30.0).unwrap();
        let drawn = answer.sample_vector(&chain, &grid);
        assert_eq!(drawn.len(), grid.len());
        for (t, p) in grid.times().zip(&drawn) {
            let r = chain.evaluate(t).unwrap().r_1m();
            assert!(
                (p[0] - r.x).abs() < 1e-12 && (p[1] - r.y).abs() < 1e-12,
                "t = {t}"
            );
            assert_eq!(p[2], 0.0);
        }
    }

    #[test]
    fn rates_and_time_are_the_motion_laws_values() {
        let chain = load_builtin("rr-paper").unwrap();
        let answer = compiled(&chain, &["q1_dot", "q2_ddot", "t", "l2"], false);
        let q = chain.joint_positions(2.0);
        let v = answer.at(&chain, 2.0, &mut Scratch::default());
        let l2 = parameter_values(&chain)[parameter_index(&chain, "l2").unwrap()];
        assert_eq!(v, vec![q[0].d1, q[1].d2, 2.0, l2]);
    }

    #[test]
    fn a_wrong_t_12_places_its_own_frame() {
        let chain = load_builtin("rr-paper").unwrap();
        // The rotation's sines swapped: a rotation by -q1.
        let answer = rotation_about_z(&chain, ["sin(q1)", "-sin(q1)"]);
        let m = answer
            .matrix_at(&chain, 3.0, &mut Scratch::default())
            .unwrap();
        let q1 = chain.joint_positions(3.0)[0].value;
        assert!(
            (m.x_axis.y + q1.sin()).abs() < 1e-15,
            "x axis turned by -q1"
        );
        assert_eq!(m.w_axis, DVec4::W);
    }

    #[test]
    fn entries_that_cannot_be_drawn_are_skipped_with_their_reason() {
        let chain = load_builtin("rr-paper").unwrap();
        let answer = compiled(&chain, &["cos(q1", "l4*cos(q1)", "", "1"], false);
        let skipped: Vec<_> = answer.skipped().collect();
        assert_eq!(skipped.len(), 3);
        assert!(matches!(skipped[0], (0, Skipped::Unreadable(_))));
        assert_eq!(
            skipped[1],
            (
                1,
                &Skipped::Unknown {
                    name: "l4".into(),
                    column: 1
                }
            )
        );
        assert_eq!(skipped[2], (2, &Skipped::Empty));
        let grid = TimeGrid::new(0.0, 1.0, 2.0).unwrap();
        assert!(answer
            .sample_vector(&chain, &grid)
            .iter()
            .all(|p| p.iter().all(|x| x.is_nan())));
        assert!(answer
            .matrix_at(&chain, 0.0, &mut Scratch::default())
            .is_none());
    }

    #[test]
    fn a_wrong_t_23_is_placed_after_the_true_t_12_and_a_right_one_on_the_true_frame() {
        let chain = load_builtin("rr-paper").unwrap();
        let steps = crate::steps::steps(&chain);
        let t_23 = steps
            .iter()
            .find(|s| s.kind == StepKind::Transform(1))
            .unwrap();
        let k = chain.evaluate(5.0).unwrap();
        let right = k.transforms[1].m;
        let frame = ghost_frame(t_23, right, &k).unwrap();
        assert!(frame.abs_diff_eq(k.partial[1].m, 1e-12));
        let wrong = DMat4::from_translation(DVec3::new(0.0, 0.0, 1.0));
        let frame = ghost_frame(t_23, wrong, &k).unwrap();
        assert!(frame.abs_diff_eq(k.partial[0].m * wrong, 1e-12));
        let elementary = steps
            .iter()
            .find(|s| matches!(s.kind, StepKind::Elementary { .. }))
            .unwrap();
        assert!(ghost_frame(elementary, right, &k).is_none());
    }

    #[test]
    fn a_matrix_is_read_at_the_joints_set_by_hand() {
        let chain = load_builtin("rr-paper").unwrap();
        let answer = rotation_about_z(&chain, ["-sin(q1)", "sin(q1)"]);
        let k = chain
            .evaluate_with_joints(2.0, vec![Jet::constant(0.3), Jet::constant(-0.2)])
            .unwrap();
        let m = answer.matrix_in(&k, &mut Scratch::default()).unwrap();
        assert!((m.x_axis.x - 0.3_f64.cos()).abs() < 1e-15);
        let (points, gaps) = curve_points(&[[1.0, 2.0, 3.0], [f64::NAN, 0.0, 0.0]]);
        assert!(gaps && points[0] == DVec3::new(1.0, 2.0, 3.0));
    }

    #[test]
    fn what_is_not_drawn_is_said() {
        let chain = load_builtin("rr-paper").unwrap();
        let not_drawn = |t: &[&str]| compiled(&chain, t, false).not_drawn(3);
        assert_eq!(not_drawn(&["", "", "", ""]), None);
        let blank = |t: &[&str]| compiled(&chain, t, false).is_blank(3);
        assert!(blank(&["", "", "", "1"]) && !blank(&["l2", "", "", ""]));
        assert_eq!(not_drawn(&["l2", "l3", "0", ""]), None);
        assert_eq!(not_drawn(&["l2", "", "0", "1"]), Some(NotDrawn::Incomplete));
        assert_eq!(
            not_drawn(&["l2*", "l9", "0", "1"]),
            Some(NotDrawn::Unreadable(vec![0, 1]))
        );
    }

    #[test]
    fn shorthand_is_expanded_when_the_exercise_accepts_it() {
        let chain = load_builtin("rr-paper").unwrap();
        let typed = ["(l2+l3)*c12", "(l2+l3)*s12", "0", "1"];
        let with = compiled(&chain, &typed, true);
        let without = compiled(&chain, &typed, false);
        assert!(with.is_complete());
        assert!(!without.is_complete());
        let r = chain.evaluate(4.0).unwrap().r_1m();
        let v = with.at(&chain, 4.0, &mut Scratch::default());
        assert!((v[0] - r.x).abs() < 1e-12 && (v[1] - r.y).abs() < 1e-12);
    }

    #[test]
    fn a_division_by_zero_leaves_a_gap_not_a_panic() {
        let chain = load_builtin("rr-paper").unwrap();
        let answer = DrawnAnswer::compile(
            &chain,
            &texts(&["1/(t-1)", "0", "0", "1"]),
            &Naming::names(),
            false,
        );
        let grid = TimeGrid::new(0.0, 1.0, 2.0).unwrap();
        let drawn = answer.sample_vector(&chain, &grid);
        assert_eq!(drawn[0][0], -1.0);
        assert!(drawn[1][0].is_nan());
        assert_eq!(drawn[2][0], 1.0);
    }
}
