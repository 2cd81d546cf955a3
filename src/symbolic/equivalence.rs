//! Deciding whether two expressions are the same function: exactly when both are in the
//! exact class, else by a documented randomised numeric check.

use std::collections::{BTreeMap, BTreeSet};
use std::f64::consts::PI;

use super::error::SymbolicError;
use super::evaluate::{evaluate_scaled, form_scaled, Scaled};
use super::form::Form;
use super::random::SplitMix64;
use super::symbol::Symbol;
use crate::expr::{Expr, Function};

/// How the numeric fallback samples and compares.
///
/// At each of `points` pseudo-random points (from `seed`, so the answer is the same every
/// time) every symbol gets a value: from `ranges` if it is named there, else from
/// `angle_range` if it appears inside a `sin`, `cos` or `tan`, else from `other_range`.
/// Both sides are evaluated in `f64`; they agree at a point when
/// |a − b| ≤ `relative_tolerance` · scale + `absolute_tolerance`, where the scale bounds
/// the size of the intermediate results (so a large cancellation does not look like a
/// difference). Points where either side is not finite are skipped; fewer than
/// `min_points` finite points leave the question undecided.
///
/// The scale is a running bound on each side's rounding error (|a| + |b| for a sum, and
/// so on through every operation), at least the size of the value itself: so the
/// tolerance is relative to the value where there is no cancellation, and covers the
/// rounding of large intermediate results where there is. That is why the absolute floor
/// defaults to 0: a floor would call any two tiny expressions equal (`1e-50*x` and
/// `2e-50*x`).
#[derive(Debug, Clone, PartialEq)]
pub struct CheckOptions {
    /// How many points to try (12).
    pub points: usize,
    /// How many finite points are needed to call two expressions equivalent (8).
    pub min_points: usize,
    /// The seed of the pseudo-random points.
    pub seed: u64,
    /// Relative tolerance (1e-9).
    pub relative_tolerance: f64,
    /// Absolute floor of the tolerance (0; see above).
    pub absolute_tolerance: f64,
    /// The range of symbols that appear inside trig functions ([−π, π]).
    pub angle_range: (f64, f64),
    /// The range of every other symbol ([0.1, 2]).
    pub other_range: (f64, f64),
    /// Ranges for particular symbols, overriding the two above.
    pub ranges: BTreeMap<String, (f64, f64)>,
}

impl Default for CheckOptions {
    fn default() -> Self {
        Self {
            points: 12,
            min_points: 8,
            seed: 0x00C0_FFEE_2018,
            relative_tolerance: 1e-9,
            absolute_tolerance: 0.0,
            angle_range: (-PI, PI),
            other_range: (0.1, 2.0),
            ranges: BTreeMap::new(),
        }
    }
}

/// The answer of a check.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Equivalence {
    /// The two are the same function.
    Equivalent,
    /// They differ.
    Different,
    /// It could not be decided.
    Unknown,
}

/// How the answer was reached.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DecidedBy {
    /// Both sides are in the exact class and their canonical forms were compared: the
    /// answer is certain.
    Exact,
    /// A numeric comparison at `points` finite pseudo-random points (a difference at one
    /// point is certain up to rounding; agreement at all is overwhelming evidence, not
    /// proof).
    Numeric {
        /// How many finite points were compared.
        points: usize,
    },
    /// Too few points gave finite values on both sides.
    Undecided {
        /// How many did.
        finite_points: usize,
    },
}

/// A point where two expressions differ.
#[derive(Debug, Clone, PartialEq)]
pub struct Witness {
    /// The value of each symbol, sorted by name.
    pub values: Vec<(String, f64)>,
    /// The left side's value there.
    pub left: f64,
    /// The right side's value there.
    pub right: f64,
}

/// Why two expressions were found different.
#[derive(Debug, Clone, PartialEq)]
pub enum Evidence {
    /// Exactly: left − right, in canonical form (nonzero).
    Difference(Form),
    /// Numerically: a point where they differ.
    Point(Witness),
}

/// The result of [`equivalent`] or [`equivalent_to_form`].
#[derive(Debug, Clone, PartialEq)]
pub struct Verdict {
    /// The answer.
    pub equivalence: Equivalence,
    /// How it was reached.
    pub decided_by: DecidedBy,
    /// When the two were found different, why.
    pub evidence: Option<Evidence>,
    /// When the exact route could not be taken, why (the first side that failed).
    pub exact_failure: Option<SymbolicError>,
}

impl Verdict {
    /// Whether the two were found equivalent (exactly or numerically).
    #[must_use]
    pub fn is_equivalent(&self) -> bool {
        self.equivalence == Equivalence::Equivalent
    }

    /// Whether the two were found different (exactly or numerically).
    #[must_use]
    pub fn is_different(&self) -> bool {
        self.equivalence == Equivalence::Different
    }
}

/// Decides whether `a` and `b` are the same function of their symbols.
///
/// When both convert to canonical forms ([`Form::from_expr`]) the forms are compared
/// and the answer is certain ([`DecidedBy::Exact`]). Otherwise (`sqrt`, `tan`, division
/// by a symbol, …, or an exact result too large) the numeric check of [`CheckOptions`]
/// decides.
///
/// # Examples
/// ```
/// use chainlab::expr::parse;
/// use chainlab::symbolic::{equivalent, CheckOptions, DecidedBy};
/// let printed = parse("(cos(q1)*cos(q2) - sin(q1)*sin(q2))*l3 + cos(q1)*cos(q2)*l2 - sin(q1)*sin(q2)*l2")?;
/// let folded = parse("(l2 + l3)*cos(q1 + q2)")?;
/// let v = equivalent(&printed, &folded, &CheckOptions::default());
/// assert!(v.is_equivalent());
/// assert_eq!(v.decided_by, DecidedBy::Exact);
/// let wrong = parse("(l2 + l3)*cos(q1 - q2)")?;
/// assert!(equivalent(&printed, &wrong, &CheckOptions::default()).is_different());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[must_use]
pub fn equivalent(a: &Expr, b: &Expr, options: &CheckOptions) -> Verdict {
    match (Form::from_expr(a), Form::from_expr(b)) {
        (Ok(fa), Ok(fb)) => exact(&fa, &fb),
        (Err(e), _) | (_, Err(e)) => numeric(&Side::Expr(a), &Side::Expr(b), options, e),
    }
}

/// Decides whether `a` is the same function as the form `b` (a result of the symbolic
/// chain, say), like [`equivalent`].
#[must_use]
pub fn equivalent_to_form(a: &Expr, b: &Form, options: &CheckOptions) -> Verdict {
    match Form::from_expr(a) {
        Ok(fa) => exact(&fa, b),
        Err(e) => numeric(&Side::Expr(a), &Side::Form(b), options, e),
    }
}

/// The exact verdict: canonical forms are equal exactly when the functions are.
fn exact(a: &Form, b: &Form) -> Verdict {
    if a == b {
        return Verdict {
            equivalence: Equivalence::Equivalent,
            decided_by: DecidedBy::Exact,
            evidence: None,
            exact_failure: None,
        };
    }
    // Different forms are different functions; the difference is only the evidence, so
    // if it overflows the answer stands without it.
    Verdict {
        equivalence: Equivalence::Different,
        decided_by: DecidedBy::Exact,
        evidence: a.checked_sub(b).ok().map(Evidence::Difference),
        exact_failure: None,
    }
}

enum Side<'a> {
    Expr(&'a Expr),
    Form(&'a Form),
}

impl Side<'_> {
    fn symbols(&self, all: &mut BTreeSet<String>, angles: &mut BTreeSet<String>) {
        match self {
            Side::Expr(e) => collect(e, false, all, angles),
            Side::Form(f) => {
                all.extend(f.symbols().into_iter().map(|s| s.name().to_string()));
                angles.extend(f.angle_symbols().into_iter().map(|s| s.name().to_string()));
            }
        }
    }

    fn evaluate(&self, values: &BTreeMap<String, f64>) -> Option<Scaled> {
        let r = match self {
            Side::Expr(e) => evaluate_scaled(e, &|name| values.get(name).copied(), 0),
            Side::Form(f) => form_scaled(f, &|s: Symbol| values.get(s.name()).copied()),
        };
        r.ok()
            .filter(|s| s.value.is_finite() && s.scale.is_finite())
    }
}

fn collect(e: &Expr, in_trig: bool, all: &mut BTreeSet<String>, angles: &mut BTreeSet<String>) {
    match e {
        Expr::Number { .. } | Expr::Pi { .. } => {}
        Expr::Symbol { name, .. } => {
            if name != "pi" && name != "π" {
                all.insert(name.clone());
                if in_trig {
                    angles.insert(name.clone());
                }
            }
        }
        Expr::Neg { arg, .. } => collect(arg, in_trig, all, angles),
        Expr::Call { function, arg, .. } => {
            let trig = matches!(function, Function::Sin | Function::Cos | Function::Tan);
            collect(arg, in_trig || trig, all, angles);
        }
        Expr::Binary(_, a, b) => {
            collect(a, in_trig, all, angles);
            collect(b, in_trig, all, angles);
        }
    }
}

fn numeric(a: &Side<'_>, b: &Side<'_>, options: &CheckOptions, failure: SymbolicError) -> Verdict {
    let (mut all, mut angles) = (BTreeSet::new(), BTreeSet::new());
    a.symbols(&mut all, &mut angles);
    b.symbols(&mut all, &mut angles);
    let mut rng = SplitMix64::new(options.seed);
    let mut finite = 0;
    for _ in 0..options.points {
        let values: BTreeMap<String, f64> = all
            .iter()
            .map(|name| {
                let (lo, hi) =
                    options
                        .ranges
                        .get(name)
                        .copied()
                        .unwrap_or(if angles.contains(name) {
                            options.angle_range
                        } else {
                            options.other_range
                        });
                (name.clone(), rng.uniform(lo, hi))
            })
            .collect();
        let (Some(x), Some(y)) = (a.evaluate(&values), b.evaluate(&values)) else {
            continue;
        };
        finite += 1;
        let tolerance =
            options.relative_tolerance * x.scale.max(y.scale) + options.absolute_tolerance;
        // A NaN tolerance (bad options) counts as a difference, never as a match.
        let agree = matches!(
            (x.value - y.value).abs().partial_cmp(&tolerance),
            Some(std::cmp::Ordering::Less | std::cmp::Ordering::Equal)
        );
        if !agree {
            return Verdict {
                equivalence: Equivalence::Different,
                decided_by: DecidedBy::Numeric { points: finite },
                evidence: Some(Evidence::Point(Witness {
                    values: values.into_iter().collect(),
                    left: x.value,
                    right: y.value,
                })),
                exact_failure: Some(failure),
            };
        }
    }
    if finite < options.min_points.max(1) {
        return Verdict {
            equivalence: Equivalence::Unknown,
            decided_by: DecidedBy::Undecided {
                finite_points: finite,
            },
            evidence: None,
            exact_failure: Some(failure),
        };
    }
    Verdict {
        equivalence: Equivalence::Equivalent,
        decided_by: DecidedBy::Numeric { points: finite },
        evidence: None,
        exact_failure: Some(failure),
    }
}
