//! Specially constructed wrong references for a step: what a student gets by a typical
//! mistake of method, built exactly so that matching one is a certain diagnosis.
//!
//! - the product in the reversed order: T_i,i+1 made of several elementary matrices
//!   multiplied right to left; a partial product T_1k as T_k-1,k·…·T_12, or its last
//!   step reversed (T_34·T_13 for T_14); r_1M as T_n,n+1·…·T_12·r_nM, and its
//!   derivatives for v_1M and a_1M;
//! - one T_i,i+1's elementary matrices in the reversed order inside a later product: T_13
//!   as T_12·T_Z1(l2)·T_Z6(φ3) for T_23 = T_Z6(φ3)·T_Z1(l2), and r_1M as
//!   T_12·T_Z1(l2)·T_Z6(φ3)·r_3M (the chain of a textbook that translates first), and
//!   their derivatives;
//! - a factor left out of the product (T_Z1(l2) for T_23 = T_Z6(φ3)·T_Z1(l2), T_12·T_34
//!   for T_14, T_12·r_3M for r_1M);
//! - an angle's direction reversed: the reference with φ → −φ (and φ̇ → −φ̇, …), for each
//!   angle alone and for all of them together.
//!
//! They are recipes, not values: one entry of a wrong reference costs a row of products,
//! and a whole one is built only when an entry of the answer has matched it (a mistake of
//! method must explain the whole answer), so a wrong entry of the PUMA 560's T_17 does
//! not multiply out a dozen wrong six-matrix products.

use std::collections::BTreeSet;

use super::answer::Position;
use super::substitute::negate_symbols;
use crate::kinematics::{member_pair_label, transform_label, Chain};
use crate::steps::{Step, StepKind};
use crate::symbolic::Naming;
use crate::symbolic::{
    time_derivative, Form, Matrix4, Symbol, SymbolicChain, SymbolicError, TimeDependence, Vector4,
};

/// A matrix or a vector of forms.
#[derive(Debug, Clone)]
pub(crate) enum Value {
    Matrix(Box<Matrix4>),
    Vector(Vector4),
}

impl Value {
    /// The entry at `p`.
    pub(crate) fn get(&self, p: Position) -> Option<&Form> {
        match (self, p) {
            (Self::Matrix(m), Position::Matrix(r, c)) => m.get(r, c),
            (Self::Vector(v), Position::Vector(r)) => v.entries().get(r),
            _ => None,
        }
    }

    fn entries(&self) -> Vec<&Form> {
        match self {
            Self::Matrix(m) => m.rows().iter().flatten().collect(),
            Self::Vector(v) => v.entries().iter().collect(),
        }
    }
}

/// Which mistake an alternative stands for.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) enum Mistake {
    /// The product in the reversed order, written as in the paper.
    ReversedOrder(String),
    /// These angles (in the student's names) with the wrong direction.
    AngleReversed(Vec<String>),
    /// A factor left out: (the product without it, the factor).
    FactorMissing(String, String),
    /// One T_i,i+1's elementary matrices in the reversed order inside a longer product:
    /// that product, written as in the paper. Said as the product in the reversed order,
    /// unless a member's angle left unsummed explains the entry as well (SCARA's
    /// `a1*cos(q1) + a2*cos(q1)` is both): that is the more direct reading.
    ReversedWithin(String),
}

/// How to compute a wrong reference.
#[derive(Debug, Clone)]
enum Recipe<'s> {
    /// The product of these matrices, in this order.
    Product(Vec<&'s Matrix4>),
    /// The product of these matrices times the point r_nM, differentiated `order` times
    /// with respect to time.
    Point {
        factors: Vec<&'s Matrix4>,
        point: &'s Vector4,
        order: usize,
        time: &'s TimeDependence,
    },
    /// The reference with these angles (and their rates) negated.
    Negated(BTreeSet<Symbol>),
}

/// A wrong reference.
#[derive(Debug, Clone)]
pub(crate) struct Alternative<'s> {
    pub mistake: Mistake,
    recipe: Recipe<'s>,
}

/// `row` · `m`: a row vector times a matrix.
fn row_times(row: &[Form; 4], m: &Matrix4) -> Result<[Form; 4], SymbolicError> {
    let mut out: [Form; 4] = Default::default();
    for (k, slot) in out.iter_mut().enumerate() {
        let mut sum = Form::zero();
        for (j, x) in row.iter().enumerate() {
            let y = m.get(j, k).ok_or(SymbolicError::TOO_LARGE)?;
            if !x.is_zero() && !y.is_zero() {
                sum = sum.checked_add(&x.checked_mul(y)?)?;
            }
        }
        *slot = sum;
    }
    Ok(out)
}

fn product(factors: &[&Matrix4]) -> Result<Matrix4, SymbolicError> {
    let mut p = Matrix4::identity();
    for f in factors {
        p = p.checked_mul(f)?;
    }
    Ok(p)
}

fn differentiate(f: Form, order: usize, time: &TimeDependence) -> Result<Form, SymbolicError> {
    (0..order).try_fold(f, |f, _| time_derivative(&f, time))
}

impl Alternative<'_> {
    /// The wrong reference's entry at `p` (computed alone); `None` when it does not fit
    /// in exact arithmetic, or for a position the reference does not have.
    pub(crate) fn entry(&self, p: Position, reference: &Value) -> Option<Form> {
        match (&self.recipe, p) {
            (Recipe::Product(factors), Position::Matrix(r, c)) => {
                let first = factors.first()?;
                let mut row: [Form; 4] = first.rows().get(r)?.clone();
                for m in &factors[1..] {
                    row = row_times(&row, m).ok()?;
                }
                row.get(c).cloned()
            }
            (
                Recipe::Point {
                    factors,
                    point,
                    order,
                    time,
                },
                Position::Vector(r),
            ) => {
                let mut v = (*point).clone();
                for m in factors.iter().rev() {
                    v = m.checked_mul_vector(&v).ok()?;
                }
                let f = v.entries().get(r)?.clone();
                differentiate(f, *order, time).ok()
            }
            (Recipe::Negated(angles), p) => {
                negate_symbols(reference.get(p)?, &|s| negates(angles, s)).ok()
            }
            _ => None,
        }
    }

    /// The whole wrong reference; `None` when it does not fit in exact arithmetic.
    pub(crate) fn value(&self, reference: &Value) -> Option<Value> {
        match &self.recipe {
            Recipe::Product(factors) => Some(Value::Matrix(Box::new(product(factors).ok()?))),
            Recipe::Point {
                factors,
                point,
                order,
                time,
            } => {
                let v = product(factors).ok()?.checked_mul_vector(point).ok()?;
                let v = v.try_map(|f| differentiate(f.clone(), *order, time)).ok()?;
                Some(Value::Vector(v))
            }
            Recipe::Negated(angles) => {
                let rule = |s: Symbol| negates(angles, s);
                match reference {
                    Value::Matrix(m) => {
                        let mut rows: [[Form; 4]; 4] = Default::default();
                        for (dst, src) in rows.iter_mut().zip(m.rows()) {
                            for (d, s) in dst.iter_mut().zip(src) {
                                *d = negate_symbols(s, &rule).ok()?;
                            }
                        }
                        Some(Value::Matrix(Box::new(Matrix4::from_rows(rows))))
                    }
                    Value::Vector(v) => {
                        Some(Value::Vector(v.try_map(|f| negate_symbols(f, &rule)).ok()?))
                    }
                }
            }
        }
    }
}

/// Whether `s` is one of `angles` or a rate of one.
fn negates(angles: &BTreeSet<Symbol>, s: Symbol) -> bool {
    angles.contains(&s)
        || angles
            .iter()
            .any(|a| TimeDependence::split_derivative(s.name()).0 == a.name())
}

/// Elementary matrices' texts as their product in the reversed order: `T_Z1(l2)·T_Z6(phi3)`.
fn written_reversed(texts: &[String]) -> String {
    texts.iter().rev().cloned().collect::<Vec<_>>().join("·")
}

/// The items without the one at `j`.
fn without<T: Clone>(items: &[T], j: usize) -> Vec<T> {
    items
        .iter()
        .enumerate()
        .filter(|&(i, _)| i != j)
        .map(|(_, x)| x.clone())
        .collect()
}

/// The wrong references for `step`, whose reference is `reference`.
pub(crate) fn build<'s>(
    chain: &Chain,
    symbolic: &'s SymbolicChain,
    step: &Step,
    reference: &Value,
    naming: &Naming,
) -> Vec<Alternative<'s>> {
    let mut out = Vec::new();
    let mut push = |mistake: Mistake, recipe: Recipe<'s>| out.push(Alternative { mistake, recipe });
    let transforms: Vec<&Matrix4> = symbolic.transforms().iter().collect();
    let n = transforms.len();
    let reversed_label = |upto: usize| {
        (0..=upto)
            .rev()
            .map(transform_label)
            .collect::<Vec<_>>()
            .join("·")
    };
    // T_i,i+1's elementary matrices and their texts (`T_Z6(phi3)`), when it has them.
    let elementary = |i: usize| -> (Vec<&'s Matrix4>, Vec<String>) {
        let ops: Vec<&Matrix4> = symbolic
            .elementary()
            .get(i)
            .map_or_else(Vec::new, |o| o.iter().collect());
        let texts: Vec<String> = chain.transforms().get(i).map_or_else(Vec::new, |t| {
            t.operations
                .iter()
                .map(|op| format!("{}({})", op.kind.name(), naming.to_student(&op.arg)))
                .collect()
        });
        (ops, texts)
    };
    // The product T_12·…·T_k,k+1 with the elementary matrices of one T_i,i+1 (of two or
    // more) in the reversed order, for each such i: the factors and the product's text.
    let reversed_inside = |upto: usize| -> Vec<(Vec<&'s Matrix4>, String)> {
        (0..=upto)
            .filter_map(|i| {
                let (ops, texts) = elementary(i);
                if ops.len() < 2 || ops.len() != texts.len() {
                    return None;
                }
                let mut factors: Vec<&Matrix4> = transforms[..i].to_vec();
                factors.extend(ops.iter().rev().copied());
                factors.extend(&transforms[i + 1..=upto]);
                let label = (0..=upto)
                    .map(|j| {
                        if j == i {
                            written_reversed(&texts)
                        } else {
                            transform_label(j)
                        }
                    })
                    .collect::<Vec<_>>()
                    .join("·");
                Some((factors, label))
            })
            .collect()
    };
    match step.kind {
        StepKind::Transform(i) => {
            let (ops, texts) = elementary(i);
            if ops.len() > 1 && ops.len() == texts.len() {
                let label = written_reversed(&texts);
                let reversed = ops.iter().rev().copied().collect();
                push(Mistake::ReversedOrder(label), Recipe::Product(reversed));
                for (j, text) in texts.iter().enumerate() {
                    push(
                        Mistake::FactorMissing(without(&texts, j).join("·"), text.clone()),
                        Recipe::Product(without(&ops, j)),
                    );
                }
            }
        }
        StepKind::Partial(k) if k < n => {
            let reversed = transforms[..=k].iter().rev().copied().collect();
            push(
                Mistake::ReversedOrder(reversed_label(k)),
                Recipe::Product(reversed),
            );
            if let (true, Some(before)) = (k >= 2, symbolic.partial().get(k - 1)) {
                let label = format!(
                    "{}·{}",
                    transform_label(k),
                    member_pair_label("T", 1, k + 1)
                );
                push(
                    Mistake::ReversedOrder(label),
                    Recipe::Product(vec![transforms[k], before]),
                );
            }
            let labels: Vec<String> = (0..=k).map(transform_label).collect();
            for (j, label) in labels.iter().enumerate() {
                push(
                    Mistake::FactorMissing(without(&labels, j).join("·"), label.clone()),
                    Recipe::Product(without(&transforms[..=k], j)),
                );
            }
            for (factors, label) in reversed_inside(k) {
                push(Mistake::ReversedWithin(label), Recipe::Product(factors));
            }
        }
        StepKind::Position | StepKind::Velocity | StepKind::Acceleration if n >= 2 => {
            let order = match step.kind {
                StepKind::Position => 0,
                StepKind::Velocity => 1,
                _ => 2,
            };
            let describe = |point: String| match order {
                0 => point,
                1 => format!("the derivative of {point}"),
                _ => format!("the second derivative of {point}"),
            };
            let recipe = |factors: Vec<&'s Matrix4>| Recipe::Point {
                factors,
                point: symbolic.r_nm(),
                order,
                time: symbolic.time_dependence(),
            };
            let point = format!("{}·r_{}M", reversed_label(n - 1), n + 1);
            push(
                Mistake::ReversedOrder(describe(point)),
                recipe(transforms.iter().rev().copied().collect()),
            );
            let labels: Vec<String> = (0..n).map(transform_label).collect();
            for (j, label) in labels.iter().enumerate() {
                let point = format!("{}·r_{}M", without(&labels, j).join("·"), n + 1);
                push(
                    Mistake::FactorMissing(describe(point), label.clone()),
                    recipe(without(&transforms, j)),
                );
            }
            for (factors, label) in reversed_inside(n - 1) {
                let point = format!("{label}·r_{}M", n + 1);
                push(Mistake::ReversedWithin(describe(point)), recipe(factors));
            }
        }
        _ => {}
    }

    // φ → −φ, with the rates φ̇, φ̈ (a substitution of the function of time).
    let angles: BTreeSet<Symbol> = reference
        .entries()
        .iter()
        .flat_map(|f| f.angle_symbols())
        .collect();
    for &a in &angles {
        push(
            Mistake::AngleReversed(vec![naming.display(a.name()).into_owned()]),
            Recipe::Negated(BTreeSet::from([a])),
        );
    }
    if angles.len() > 1 {
        let names = angles
            .iter()
            .map(|a| naming.display(a.name()).into_owned())
            .collect();
        push(Mistake::AngleReversed(names), Recipe::Negated(angles));
    }
    out
}
