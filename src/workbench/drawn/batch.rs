//! A step's entries compiled together for a whole time grid: one graph of operations in
//! which a subexpression that several entries share (`cos(q1+q2)` in x and y of r_1M,
//! `q1+q2` under both a sine and a cosine) is computed once, and the sine and the cosine
//! of the same argument together. The graph is evaluated a block of samples at a time,
//! one operation over the whole block (structure of arrays, as the trajectory sampler
//! does), so that the interpretation costs once per operation and block instead of once
//! per sample; what depends only on the parameters is folded when compiling.

// The loops index several lanes in step: iterators would hide that.
#![allow(clippy::needless_range_loop)]

use std::collections::HashMap;

use crate::expr::{BinaryOp, Expr, Function};
use crate::kinematics::program::Binding;
use crate::kinematics::trig::sin_cos_slice;
use crate::kinematics::{Chain, MotionLaw};

/// Samples per block.
const BLOCK: usize = 256;

/// One operation of the graph; operands are the indices of earlier nodes.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Node {
    Const(f64),
    /// A joint slot: `order · n + j` (q, q̇, q̈ of joint j).
    Joint(usize),
    Time,
    Neg(usize),
    Add(usize, usize),
    Sub(usize, usize),
    Mul(usize, usize),
    Div(usize, usize),
    Pow(usize, usize),
    Sin(usize),
    Cos(usize),
    Tan(usize),
    Sqrt(usize),
}

/// A node as a key for sharing: the same operation on the same operands is one node
/// (a constant by its bits, so that `-0.0` and `0.0` stay apart).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
enum Key {
    Const(u64),
    Joint(usize),
    Time,
    Unary(u8, usize),
    Binary(u8, usize, usize),
}

impl Node {
    fn key(self) -> Key {
        match self {
            Self::Const(c) => Key::Const(c.to_bits()),
            Self::Joint(j) => Key::Joint(j),
            Self::Time => Key::Time,
            Self::Neg(a) => Key::Unary(0, a),
            Self::Sin(a) => Key::Unary(1, a),
            Self::Cos(a) => Key::Unary(2, a),
            Self::Tan(a) => Key::Unary(3, a),
            Self::Sqrt(a) => Key::Unary(4, a),
            Self::Add(a, b) => Key::Binary(0, a, b),
            Self::Sub(a, b) => Key::Binary(1, a, b),
            Self::Mul(a, b) => Key::Binary(2, a, b),
            Self::Div(a, b) => Key::Binary(3, a, b),
            Self::Pow(a, b) => Key::Binary(4, a, b),
        }
    }
}

/// The entries of a step as one graph, each entry an output node (or none: skipped).
#[derive(Debug, Clone, Default, PartialEq)]
pub(super) struct Batch {
    nodes: Vec<Node>,
    /// For a sine or cosine: the node of the other one of the same argument, if any.
    partner: Vec<Option<usize>>,
    outputs: Vec<Option<usize>>,
    /// The number of joints n (the joint slots are q 0..n, q̇ n..2n, q̈ 2n..3n).
    joints: usize,
}

/// What an expression compiles to: a constant (folded, not yet a node) or a node.
#[derive(Debug, Clone, Copy)]
enum Operand {
    Const(f64),
    Node(usize),
}

/// `op` on constants, as the lanes compute it (the sines and cosines of the sampler).
fn fold_unary(op: Function, x: f64) -> f64 {
    match op {
        Function::Sin | Function::Cos => {
            let (mut s, mut c) = ([0.0], [0.0]);
            sin_cos_slice(&[x], &mut s, &mut c);
            if op == Function::Sin {
                s[0]
            } else {
                c[0]
            }
        }
        Function::Tan => x.tan(),
        Function::Sqrt => x.sqrt(),
    }
}

impl Batch {
    /// An empty graph for a chain of `joints` joints.
    pub(super) fn new(joints: usize) -> Self {
        Self {
            joints,
            ..Self::default()
        }
    }

    /// Adds an entry that is not drawn.
    pub(super) fn skip(&mut self) {
        self.outputs.push(None);
    }

    /// Adds the entry `expr` (whose names are all in `names`: it compiled as a
    /// [`Program`](crate::kinematics::program::Program); a name missing after all skips
    /// the entry).
    pub(super) fn add(&mut self, expr: &Expr, names: &HashMap<String, Binding>) {
        let mut index = self
            .nodes
            .iter()
            .enumerate()
            .map(|(i, n)| (n.key(), i))
            .collect();
        let out = self
            .emit(expr, names, &mut index)
            .map(|o| self.node(o, &mut index));
        self.outputs.push(out);
    }

    /// The node of `operand` (a constant becomes one).
    fn node(&mut self, operand: Operand, index: &mut HashMap<Key, usize>) -> usize {
        match operand {
            Operand::Node(i) => i,
            Operand::Const(c) => self.push(Node::Const(c), index),
        }
    }

    /// The node `node`, shared with an equal one already there.
    fn push(&mut self, node: Node, index: &mut HashMap<Key, usize>) -> usize {
        if let Some(&i) = index.get(&node.key()) {
            return i;
        }
        let i = self.nodes.len();
        let other = match node {
            Node::Sin(a) => index.get(&Node::Cos(a).key()).copied(),
            Node::Cos(a) => index.get(&Node::Sin(a).key()).copied(),
            _ => None,
        };
        self.nodes.push(node);
        self.partner.push(other);
        if let Some(o) = other {
            self.partner[o] = Some(i);
        }
        index.insert(node.key(), i);
        i
    }

    fn emit(
        &mut self,
        expr: &Expr,
        names: &HashMap<String, Binding>,
        index: &mut HashMap<Key, usize>,
    ) -> Option<Operand> {
        Some(match expr {
            Expr::Number { value, .. } => Operand::Const(*value),
            Expr::Pi { .. } => Operand::Const(std::f64::consts::PI),
            Expr::Symbol { name, .. } => match names.get(name)? {
                Binding::Constant(v) => Operand::Const(*v),
                Binding::Joint(j) => Operand::Node(self.push(Node::Joint(*j), index)),
                Binding::Time => Operand::Node(self.push(Node::Time, index)),
            },
            Expr::Neg { arg, .. } => match self.emit(arg, names, index)? {
                Operand::Const(c) => Operand::Const(-c),
                Operand::Node(a) => Operand::Node(self.push(Node::Neg(a), index)),
            },
            Expr::Call { function, arg, .. } => match self.emit(arg, names, index)? {
                Operand::Const(c) => Operand::Const(fold_unary(*function, c)),
                Operand::Node(a) => {
                    let node = match function {
                        Function::Sin => Node::Sin(a),
                        Function::Cos => Node::Cos(a),
                        Function::Tan => Node::Tan(a),
                        Function::Sqrt => Node::Sqrt(a),
                    };
                    Operand::Node(self.push(node, index))
                }
            },
            Expr::Binary(op, a, b) => {
                let a = self.emit(a, names, index)?;
                let b = self.emit(b, names, index)?;
                if let (Operand::Const(a), Operand::Const(b)) = (a, b) {
                    return Some(Operand::Const(op.apply(a, b)));
                }
                let (a, b) = (self.node(a, index), self.node(b, index));
                let node = match op {
                    BinaryOp::Add => Node::Add(a, b),
                    BinaryOp::Sub => Node::Sub(a, b),
                    BinaryOp::Mul => Node::Mul(a, b),
                    BinaryOp::Div => Node::Div(a, b),
                    BinaryOp::Pow => Node::Pow(a, b),
                };
                Operand::Node(self.push(node, index))
            }
        })
    }

    /// How many operations the graph has (each computed once per sample).
    #[cfg(all(test, not(target_arch = "wasm32")))]
    pub(super) fn len(&self) -> usize {
        self.nodes.len()
    }

    /// The first `used` entries at every time of `times`, on `chain`'s motion laws, into
    /// `out` (one row per time; NaN where an entry is skipped or not finite).
    pub(super) fn sample<const N: usize>(
        &self,
        chain: &Chain,
        times: impl Iterator<Item = f64>,
        out: &mut Vec<[f64; N]>,
    ) {
        let laws: Vec<MotionLaw> = chain.joints().iter().map(|j| j.motion).collect();
        let mut lanes = vec![[0.0; BLOCK]; self.nodes.len()];
        // Constants are the same in every block.
        for (lane, node) in lanes.iter_mut().zip(&self.nodes) {
            if let Node::Const(c) = node {
                lane.fill(*c);
            }
        }
        let outputs: [Option<usize>; N] =
            std::array::from_fn(|k| self.outputs.get(k).copied().flatten());
        let mut t = [0.0; BLOCK];
        let mut times = times.peekable();
        while times.peek().is_some() {
            let mut n = 0;
            for (slot, time) in t.iter_mut().zip(times.by_ref()) {
                *slot = time;
                n += 1;
            }
            self.block(&laws, &t[..n], &mut lanes);
            for k in 0..n {
                out.push(std::array::from_fn(|e| match outputs[e] {
                    Some(i) if lanes[i][k].is_finite() => lanes[i][k],
                    _ => f64::NAN,
                }));
            }
        }
    }

    /// Every node over the block of times `t` (at most `BLOCK`).
    fn block(&self, laws: &[MotionLaw], t: &[f64], lanes: &mut [[f64; BLOCK]]) {
        let n = t.len().min(BLOCK);
        let joints = self.joints;
        let mut done = vec![false; self.nodes.len()];
        for i in 0..self.nodes.len() {
            if done[i] {
                continue;
            }
            let (before, rest) = lanes.split_at_mut(i);
            let out = &mut rest[0];
            match self.nodes[i] {
                Node::Const(_) => {}
                Node::Time => out[..n].copy_from_slice(&t[..n]),
                Node::Joint(slot) => {
                    let (order, j) = (slot / joints.max(1), slot % joints.max(1));
                    let law = laws.get(j).copied();
                    motion(law, order, &t[..n], &mut out[..n]);
                }
                Node::Neg(a) => unary(&before[a], out, n, |x| -x),
                Node::Tan(a) => unary(&before[a], out, n, f64::tan),
                Node::Sqrt(a) => unary(&before[a], out, n, f64::sqrt),
                Node::Add(a, b) => binary(&before[a], &before[b], out, n, |x, y| x + y),
                Node::Sub(a, b) => binary(&before[a], &before[b], out, n, |x, y| x - y),
                Node::Mul(a, b) => binary(&before[a], &before[b], out, n, |x, y| x * y),
                Node::Div(a, b) => binary(&before[a], &before[b], out, n, |x, y| x / y),
                Node::Pow(a, b) => binary(&before[a], &before[b], out, n, f64::powf),
                Node::Sin(a) | Node::Cos(a) => {
                    let sine = matches!(self.nodes[i], Node::Sin(_));
                    match self.partner[i] {
                        Some(p) => {
                            // The partner comes later: both at once.
                            let (here, later) = rest.split_at_mut(p - i);
                            let (s, c) = if sine {
                                (&mut here[0], &mut later[0])
                            } else {
                                (&mut later[0], &mut here[0])
                            };
                            sin_cos_slice(&before[a][..n], &mut s[..n], &mut c[..n]);
                            done[p] = true;
                        }
                        None => {
                            let mut other = [0.0; BLOCK];
                            let (s, c) = if sine {
                                (out, &mut other)
                            } else {
                                (&mut other, out)
                            };
                            sin_cos_slice(&before[a][..n], &mut s[..n], &mut c[..n]);
                        }
                    }
                }
            }
        }
    }
}

fn unary(a: &[f64; BLOCK], out: &mut [f64; BLOCK], n: usize, f: impl Fn(f64) -> f64) {
    let n = n.min(BLOCK);
    for k in 0..n {
        out[k] = f(a[k]);
    }
}

fn binary(
    a: &[f64; BLOCK],
    b: &[f64; BLOCK],
    out: &mut [f64; BLOCK],
    n: usize,
    f: impl Fn(f64, f64) -> f64,
) {
    let n = n.min(BLOCK);
    for k in 0..n {
        out[k] = f(a[k], b[k]);
    }
}

/// The joint's value (`order` 0), rate (1) or second rate (2) at each time of `t`.
fn motion(law: Option<MotionLaw>, order: usize, t: &[f64], out: &mut [f64]) {
    let Some(law) = law else {
        out.fill(0.0);
        return;
    };
    match (law, order) {
        (MotionLaw::Linear { q0, omega }, 0) => {
            for (o, t) in out.iter_mut().zip(t) {
                *o = q0 + omega * t;
            }
        }
        (MotionLaw::Linear { omega, .. }, 1) => out.fill(omega),
        (MotionLaw::Linear { .. } | MotionLaw::Constant { .. }, _) if order >= 1 => out.fill(0.0),
        _ => {
            for (o, t) in out.iter_mut().zip(t) {
                let q = law.at(*t);
                *o = match order {
                    0 => q.value,
                    1 => q.d1,
                    _ => q.d2,
                };
            }
        }
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))] // proptest is a native dev-dependency
#[allow(clippy::unwrap_used)]
mod tests {
    use proptest::prelude::*;

    use super::super::{DrawnAnswer, Scratch};
    use crate::kinematics::TimeGrid;
    use crate::model::load_builtin;
    use crate::symbolic::{evaluate, Naming};

    fn texts(entries: &[&str]) -> Vec<String> {
        entries.iter().map(|s| (*s).to_string()).collect()
    }

    /// `texts` drawn over `grid` on rr-paper, checked at every sample against the tree
    /// evaluator (`symbolic::evaluate`, on the motion laws' values) and the instant's
    /// programs ([`DrawnAnswer::at`]).
    fn agrees_with_the_tree(typed: &[String], grid: &TimeGrid) {
        let chain = load_builtin("rr-paper").unwrap();
        let naming = Naming::labels(&chain);
        let answer = DrawnAnswer::compile(&chain, typed, &naming, false);
        let drawn = answer.sample_vector(&chain, grid);
        assert_eq!(drawn.len(), grid.len());
        let exprs: Vec<_> = typed
            .iter()
            .map(|t| naming.to_chain(&crate::expr::parse(t).unwrap()))
            .collect();
        let mut scratch = Scratch::default();
        for (t, row) in grid.times().zip(&drawn) {
            let q = chain.joint_positions(t);
            let value = |name: &str| -> Option<f64> {
                let p = chain.spec().parameters.iter().find(|p| p.name == name);
                match name {
                    "t" => Some(t),
                    "phi2" => Some(q[0].value),
                    "phi3" => Some(q[1].value),
                    "phi2_dot" => Some(q[0].d1),
                    "phi3_dot" => Some(q[1].d1),
                    "phi2_ddot" => Some(q[0].d2),
                    "phi3_ddot" => Some(q[1].d2),
                    _ => p.map(|p| p.value),
                }
            };
            let at = answer.at(&chain, t, &mut scratch);
            for (k, expr) in exprs.iter().enumerate().take(3) {
                let tree = evaluate(expr, &value).unwrap();
                let (got, one) = (row[k], at[k]);
                if !tree.is_finite() {
                    assert!(got.is_nan(), "{}: {got} at t = {t}, tree {tree}", typed[k]);
                    continue;
                }
                let tolerance = 1e-9 * (1.0 + tree.abs());
                assert!(
                    (got - tree).abs() <= tolerance && (got - one).abs() <= tolerance,
                    "{}: {got} (instant {one}) against {tree} at t = {t}",
                    typed[k]
                );
            }
        }
    }

    #[test]
    fn a_conventional_r_1m_is_the_tree_evaluators_at_every_sample() {
        let grid = TimeGrid::new(1.0, 0.001, 30.0).unwrap();
        agrees_with_the_tree(
            &texts(&[
                "l2*cos(q1) + l3*cos(q1+q2)",
                "l2*sin(q1) + l3*sin(q1+q2)",
                "0",
                "1",
            ]),
            &grid,
        );
    }

    #[test]
    fn rates_time_powers_roots_and_gaps_are_the_tree_evaluators() {
        let grid = TimeGrid::new(0.0, 0.25, 12.0).unwrap();
        agrees_with_the_tree(
            &texts(&[
                "-(l2+l3)*q1_dot*sin(q1+q2) + t^2/(t-3)",
                "sqrt(q1) * tan(q2/4) - q2_ddot + 2^(-l2)",
                "(q1-1)^0.5 + pi*cos(-q2)",
            ]),
            &grid,
        );
    }

    #[test]
    fn what_the_entries_share_is_one_node() {
        let chain = load_builtin("rr-paper").unwrap();
        let naming = Naming::labels(&chain);
        let compile = |t: &[&str]| DrawnAnswer::compile(&chain, &texts(t), &naming, false);
        // q1, q2, q1+q2, cos, l2, ·, l3, ·: cos(q1+q2) once for both entries.
        let shared = compile(&["l2*cos(q1+q2)", "l3*cos(q1+q2)", "0"]);
        assert_eq!(shared.batch.len(), 9, "{:?}", shared.batch);
        // Its sine pairs with it: one more node, computed in the same pass.
        let paired = compile(&["cos(q1+q2)", "sin(q1+q2)", ""]);
        assert_eq!(paired.batch.len(), 5);
        assert_eq!(paired.batch.partner[3], Some(4));
        assert_eq!(paired.batch.partner[4], Some(3));
        // What the parameters alone give is folded: l2 + l3 is one constant.
        let folded = compile(&["(l2+l3)*q1", "", ""]);
        assert_eq!(folded.batch.len(), 3);
    }

    /// An entry of the kind a student types: sums and products of the joints, rates,
    /// time, parameters and numbers under sines and cosines.
    fn entry() -> impl Strategy<Value = String> {
        let leaf = prop_oneof![
            Just("q1".to_string()),
            Just("q2".to_string()),
            Just("q1_dot".to_string()),
            Just("t".to_string()),
            Just("l2".to_string()),
            Just("l3".to_string()),
            (-20i32..20).prop_map(|k| format!("{}", f64::from(k) / 4.0)),
        ];
        leaf.prop_recursive(3, 16, 2, |inner| {
            prop_oneof![
                (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("({a}) + ({b})")),
                (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("({a}) - ({b})")),
                (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("({a})*({b})")),
                inner.clone().prop_map(|a| format!("sin({a})")),
                inner.clone().prop_map(|a| format!("cos({a})")),
                inner.prop_map(|a| format!("-({a})")),
            ]
        })
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]
        #[test]
        fn any_typed_entries_are_the_tree_evaluators(x in entry(), y in entry(), z in entry()) {
            let grid = TimeGrid::new(1.0, 0.37, 30.0).unwrap();
            agrees_with_the_tree(&[x, y, z], &grid);
        }
    }
}
