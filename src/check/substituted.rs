//! Values substituted where the exercise asks for symbols: the entry is the reference
//! with some parameters' values (`0.7*cos(q1 + q2)` for `(l2 + l3)*cos(q1 + q2)`), the
//! joints' values at the page's time, or the motion laws q(t) put in. Each candidate is
//! the reference with exactly those substitutions, compared with the entry (exactly, or
//! numerically when the substitution leaves the exact class).

use std::collections::BTreeSet;

use super::checker::Checker;
use super::diagnosis::Substitution;
use super::read::Read;
use crate::expr::{parse, Expr};
use crate::symbolic::{equivalent, in_time, render, Equivalence, Form, Symbol, TimeDependence};

/// With more parameters in an entry than this, only each one alone and all together
/// are tried (not every subset).
const MAX_SUBSET_PARAMETERS: usize = 4;

/// `x` as the parser reads it back, at most 6 significant digits for a message.
fn shown(x: f64) -> String {
    let s = format!("{x}");
    if s.len() <= 8 {
        s
    } else {
        let t = format!("{x:.6}");
        t.trim_end_matches('0').trim_end_matches('.').to_string()
    }
}

fn literal(x: f64) -> Option<Expr> {
    if x < 0.0 {
        parse(&format!("({x})")).ok()
    } else {
        parse(&format!("{x}")).ok()
    }
}

impl Checker<'_> {
    /// Whether `read` is `expected` (an expression in the chain's names).
    fn same(&self, read: &Read, expected: &Expr) -> bool {
        match (&read.form, Form::from_expr(expected)) {
            (Ok(a), Ok(b)) => *a == b,
            _ => {
                equivalent(&read.expr, expected, &self.options().numeric).equivalence
                    == Equivalence::Equivalent
            }
        }
    }

    /// What was substituted, if the wrong entry `read` is the reference `r` with values
    /// or the motion laws put in.
    pub(super) fn substitution(&self, read: &Read, r: &Form) -> Option<Substitution> {
        let chain = self.chain();
        let written: BTreeSet<&str> = read.expr.symbols().into_iter().map(|(n, _)| n).collect();
        let in_reference: BTreeSet<String> =
            r.symbols().iter().map(|s| s.name().to_string()).collect();
        let joint_of = |name: &str| {
            let base = TimeDependence::split_derivative(name).0;
            chain.joints().iter().find(|j| j.name == base)
        };
        // Parameters: the reference's, none of them written.
        let params: Vec<_> = chain
            .spec()
            .parameters
            .iter()
            .filter(|p| in_reference.contains(&p.name) && !written.contains(p.name.as_str()))
            // A value 0 or 1 would explain an entry that merely lacks a term or factor.
            .filter(|p| p.value != 0.0 && p.value != 1.0 && p.unit.from_si(p.value) != 1.0)
            .collect();
        let n = params.len();
        let joints_written = r
            .symbols()
            .iter()
            .any(|s| joint_of(s.name()).is_some() && written.contains(s.name()));
        if n == 0 && joints_written {
            return None;
        }
        let reference = parse(&render(r)).ok()?;
        let subsets: Vec<Vec<usize>> = if n == 0 {
            Vec::new()
        } else if n <= MAX_SUBSET_PARAMETERS {
            (1..(1usize << n))
                .map(|mask| (0..n).filter(|i| mask & (1 << i) != 0).collect())
                .collect()
        } else {
            let mut s: Vec<Vec<usize>> = (0..n).map(|i| vec![i]).collect();
            s.push((0..n).collect());
            s
        };
        let param_value = |name: &str| {
            params
                .iter()
                .find(|p| p.name == name)
                .and_then(|p| literal(p.value))
        };
        let describe = |ps: &[usize]| -> Vec<String> {
            ps.iter()
                .map(|&i| {
                    let p = params[i];
                    format!(
                        "{} = {} {}",
                        self.naming().display(&p.name),
                        shown(p.unit.from_si(p.value)),
                        p.unit.symbol()
                    )
                })
                .collect()
        };
        for subset in &subsets {
            let names: BTreeSet<&str> = subset.iter().map(|&i| params[i].name.as_str()).collect();
            let e = reference.substitute(&|s| {
                if names.contains(s) {
                    param_value(s)
                } else {
                    None
                }
            });
            if self.same(read, &e) {
                return Some(Substitution::Parameters {
                    values: describe(subset),
                });
            }
        }

        // The motion laws q(t), with or without the parameters' values.
        let joints: Vec<_> = chain
            .joints()
            .iter()
            .filter(|j| {
                r.symbols()
                    .iter()
                    .any(|s| TimeDependence::split_derivative(s.name()).0 == j.name)
            })
            .collect();
        if joints.is_empty() || joints_written {
            return None;
        }
        let all: Vec<usize> = (0..n).collect();
        if written.contains("t") {
            let laws: Vec<String> = joints
                .iter()
                .filter_map(|j| {
                    let law = in_time(&Form::symbol(Symbol::new(&j.name)), chain, false).ok()?;
                    Some(format!("{} = {}", self.naming().display(&j.name), law.text))
                })
                .collect();
            for values in [false, true] {
                let Ok(t) = in_time(r, chain, values) else {
                    continue;
                };
                let e = match &t.form {
                    Some(f) => parse(&render(f)).ok(),
                    None => parse(&t.text).ok(),
                };
                if e.is_some_and(|e| self.same(read, &e)) {
                    let mut laws = laws.clone();
                    if values {
                        laws.extend(describe(&all));
                    }
                    return Some(Substitution::Laws { laws });
                }
            }
        }

        // The joints' values at the page's time.
        let at = self.options().at?;
        let value_of = |name: &str| {
            let (base, order) = TimeDependence::split_derivative(name);
            let j = chain.joints().iter().find(|j| j.name == base)?;
            let q = j.motion.at(at);
            match order {
                0 => Some(q.value),
                1 => Some(q.d1),
                2 => Some(q.d2),
                _ => None,
            }
        };
        for values in [false, true] {
            let e = reference.substitute(&|s| {
                if let Some(x) = value_of(s) {
                    return literal(x);
                }
                if values {
                    param_value(s)
                } else {
                    None
                }
            });
            if self.same(read, &e) {
                let mut shown_values: Vec<String> = r
                    .symbols()
                    .iter()
                    .filter_map(|s| {
                        let x = value_of(s.name())?;
                        Some(format!(
                            "{} = {}",
                            self.naming().display(s.name()),
                            shown(x)
                        ))
                    })
                    .collect();
                if values {
                    shown_values.extend(describe(&all));
                }
                return Some(Substitution::Joints {
                    t: shown(at),
                    values: shown_values,
                });
            }
        }
        None
    }
}
