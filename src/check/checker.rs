//! The checker: a student's answer to a step against the step's exact reference, entry
//! by entry, with certain diagnoses of what is wrong.

use std::collections::BTreeSet;
use std::fmt;

use super::accumulated;
use super::alternatives::{self, Alternative, Mistake, Value};
use super::answer::{Answer, Position};
use super::degrees;
use super::diagnosis::{Diagnosis, StepDiagnosis};
use super::differentiation::{self, Slips};
use super::notation;
use super::rotation;
use super::rounded;
use super::substitute::rename_form;
use super::verdict::{EntryCheck, EntryVerdict, StepCheck};
use crate::expr::{parse, Expr, ParseError};
use crate::i18n::{msg, Message};
use crate::kinematics::Chain;
use crate::steps::{self, Shape, Step, StepKind};
use crate::symbolic::Naming;
use crate::symbolic::{
    equivalent_to_form, render, CheckOptions, DecidedBy, Equivalence, Form, Matrix4, Symbol,
    SymbolicChain, SymbolicError, TimeDependence, Vector4,
};

/// How a [`Checker`] reads and compares answers.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct CheckerOptions {
    /// The answers use the joints' labels (`q1`, `q2`) instead of their names (`phi2`,
    /// `phi3`); names stay accepted.
    pub labels: bool,
    /// The numeric check for entries outside the exact class (`sqrt`, `tan`, division
    /// by a symbol, …).
    pub numeric: CheckOptions,
    /// The textbook shorthand is accepted: `c1` for cos(q1), `s12` for sin(q1 + q2)
    /// (see [`expand_shorthand`](super::expand_shorthand)).
    pub shorthand: bool,
    /// Whether an entry that is the reference with values substituted (parameters, the
    /// joints at [`at`](Self::at), the motion laws) counts as correct; by default it is
    /// wrong, with a diagnosis that says what was substituted.
    pub substituted: Substituted,
    /// The time (s) whose joint values a student may have substituted (the page's t).
    pub at: Option<f64>,
}

/// Whether values substituted for symbols count (the exercise's `substituted` option).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Substituted {
    /// Wrong, with the diagnosis "correct with … substituted; this exercise asks for the
    /// symbols".
    #[default]
    Reject,
    /// Correct, with a note of what was substituted.
    Accept,
}

/// The exact reference of a step: a matrix or a vector of the symbolic chain.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Reference<'a> {
    /// A 4×4 matrix (T_12, T_23[2], T_13, …).
    Matrix(&'a Matrix4),
    /// A 4-vector (r_1M, v_1M, a_1M).
    Vector(&'a Vector4),
}

impl<'a> Reference<'a> {
    /// The entry at `position`.
    #[must_use]
    pub fn get(&self, position: Position) -> Option<&'a Form> {
        match (*self, position) {
            (Self::Matrix(m), Position::Matrix(r, c)) => m.get(r, c),
            (Self::Vector(v), Position::Vector(r)) => v.entries().get(r),
            _ => None,
        }
    }

    /// A matrix or a vector.
    #[must_use]
    pub fn shape(&self) -> Shape {
        match self {
            Self::Matrix(_) => Shape::Matrix,
            Self::Vector(_) => Shape::Vector,
        }
    }

    fn to_value(self) -> Value {
        match self {
            Self::Matrix(m) => Value::Matrix(Box::new(m.clone())),
            Self::Vector(v) => Value::Vector(v.clone()),
        }
    }
}

/// Why an answer cannot be checked at all (the caller's mistake, not the student's).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum CheckError {
    /// The step is not a step of this chain.
    UnknownStep {
        /// Its name.
        name: String,
    },
    /// The answer is a matrix where the step asks for a vector, or the other way.
    Shape {
        /// The step.
        step: String,
        /// What it asks for.
        expected: Shape,
        /// What was given.
        found: Shape,
    },
    /// A scalar answer's position is outside the step's matrix or vector.
    Position {
        /// The step.
        step: String,
        /// The position.
        position: Position,
    },
}

/// "a 4×4 matrix" or "a vector of 4 entries".
pub(super) fn shape_name(shape: Shape) -> Message {
    match shape {
        Shape::Matrix => msg("check.shape.matrix"),
        Shape::Vector => msg("check.shape.vector"),
    }
}

impl CheckError {
    /// What is wrong, in any language.
    #[must_use]
    pub fn message(&self) -> Message {
        match self {
            Self::UnknownStep { name } => msg("check.error.unknown_step").with("name", name),
            Self::Shape {
                step,
                expected,
                found,
            } => msg("check.error.shape")
                .with("step", step)
                .with_message("expected", shape_name(*expected))
                .with_message("found", shape_name(*found)),
            Self::Position { step, position } => msg("check.error.position")
                .with("step", step)
                .with_message("position", position.message()),
        }
    }
}

impl fmt::Display for CheckError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.message().fmt(f)
    }
}

impl std::error::Error for CheckError {}

/// A readable entry: the expression in the chain's names and its canonical form, or why
/// it has none (then the numeric check decides).
pub(super) struct Read {
    pub(super) expr: Expr,
    pub(super) form: Result<Form, SymbolicError>,
}

impl Read {
    pub(super) fn new(expr: Expr) -> Self {
        let form = Form::from_expr(&expr);
        Self { expr, form }
    }
}

/// MATLAB's element-wise operators `.*`, `./`, `.^` read as `*`, `/`, `^` (the same for
/// scalars). Columns are kept: each is replaced by a space and the operator.
fn elementwise_operators(text: &str) -> std::borrow::Cow<'_, str> {
    if !text.contains(".*") && !text.contains("./") && !text.contains(".^") {
        return text.into();
    }
    let chars: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    for (i, &c) in chars.iter().enumerate() {
        let next = chars.get(i + 1).copied();
        if c == '.' && matches!(next, Some('*' | '/' | '^')) {
            out.push(' ');
        } else {
            out.push(c);
        }
    }
    out.into()
}

/// Checks students' answers against one chain's exact matrices.
///
/// Built once per chain (and naming); [`check`](Self::check) then takes any step's answer.
/// Its costs: parsing and the canonical form of each entry, and, only when an entry is
/// wrong, the wrong references of the step (see the module documentation).
#[derive(Debug, Clone)]
pub struct Checker<'a> {
    chain: &'a Chain,
    pub(super) symbolic: &'a SymbolicChain,
    options: CheckerOptions,
    pub(super) naming: Naming,
    /// The labels, for the hint when answers use labels without saying so.
    labels: Naming,
    /// Parameters and joints.
    known: BTreeSet<String>,
    joints: BTreeSet<String>,
}

impl<'a> Checker<'a> {
    /// A checker for `chain`, whose symbolic matrices are `symbolic`
    /// (`SymbolicChain::new(chain)`).
    #[must_use]
    pub fn new(chain: &'a Chain, symbolic: &'a SymbolicChain, options: CheckerOptions) -> Self {
        let labels = Naming::labels(chain);
        let naming = if options.labels {
            labels.clone()
        } else {
            Naming::names()
        };
        let joints: BTreeSet<String> = chain.joints().iter().map(|j| j.name.clone()).collect();
        let mut known: BTreeSet<String> = chain
            .spec()
            .parameters
            .iter()
            .map(|p| p.name.clone())
            .collect();
        known.extend(joints.iter().cloned());
        Self {
            chain,
            symbolic,
            options,
            naming,
            labels,
            known,
            joints,
        }
    }

    /// The chain.
    #[must_use]
    pub fn chain(&self) -> &'a Chain {
        self.chain
    }

    /// The options.
    #[must_use]
    pub fn options(&self) -> &CheckerOptions {
        &self.options
    }

    /// How the student's symbols map to the chain's.
    #[must_use]
    pub fn naming(&self) -> &Naming {
        &self.naming
    }

    /// The step called `name` (as [`steps::steps`] names them: `T_12`, `T_23[2]`, `r_1M`).
    #[must_use]
    pub fn step(&self, name: &str) -> Option<Step> {
        steps::find(self.chain, name)
    }

    /// The exact reference of `step`.
    ///
    /// # Errors
    /// [`CheckError::UnknownStep`] when the step's indices are not this chain's.
    pub fn reference(&self, step: &Step) -> Result<Reference<'a>, CheckError> {
        self.reference_of(step.kind)
            .ok_or_else(|| CheckError::UnknownStep {
                name: step.name.clone(),
            })
    }

    /// The exact reference of a step of this kind, if the chain has it.
    pub(super) fn reference_of(&self, kind: StepKind) -> Option<Reference<'a>> {
        let s = self.symbolic;
        match kind {
            StepKind::Elementary { transform, op } => s
                .elementary()
                .get(transform)
                .and_then(|ops| ops.get(op))
                .map(Reference::Matrix),
            StepKind::Transform(i) => s.transforms().get(i).map(Reference::Matrix),
            StepKind::Partial(k) => s.partial().get(k).map(Reference::Matrix),
            StepKind::Position => Some(Reference::Vector(s.r_1m())),
            StepKind::Velocity => Some(Reference::Vector(s.v_1m())),
            StepKind::Acceleration => Some(Reference::Vector(s.a_1m())),
        }
    }

    /// Checks `answer` to `step`: every entry's verdict and, for a whole matrix or
    /// vector, the findings about it as a whole.
    ///
    /// # Errors
    /// A [`CheckError`] when the step is not this chain's or the answer has the wrong
    /// shape for it; a student's mistake is never an error, it is a verdict.
    pub fn check(&self, step: &Step, answer: &Answer) -> Result<StepCheck, CheckError> {
        let reference = self.reference(step)?;
        let shape = step.shape();
        if answer.shape() != shape {
            return Err(CheckError::Shape {
                step: step.name.clone(),
                expected: shape,
                found: answer.shape(),
            });
        }
        let given = answer.entries();
        let mut refs = Vec::with_capacity(given.len());
        for &(position, _) in &given {
            refs.push(reference.get(position).ok_or(CheckError::Position {
                step: step.name.clone(),
                position,
            })?);
        }
        let reads: Vec<Result<Read, ParseError>> =
            given.iter().map(|(_, text)| self.read(text)).collect();
        let mut verdicts: Vec<EntryVerdict> = reads
            .iter()
            .zip(&refs)
            .map(|(read, r)| match read {
                Err(error) => EntryVerdict::Unreadable {
                    error: error.clone(),
                },
                Ok(read) => match self.decide(read, r) {
                    (Equivalence::Equivalent, decided_by) => EntryVerdict::Correct { decided_by },
                    (Equivalence::Different, decided_by) => EntryVerdict::Wrong {
                        decided_by,
                        diagnoses: Vec::new(),
                    },
                    (Equivalence::Unknown, DecidedBy::Undecided { finite_points }) => {
                        EntryVerdict::Undecided { finite_points }
                    }
                    (Equivalence::Unknown, _) => EntryVerdict::Undecided { finite_points: 0 },
                },
            })
            .collect();

        // Values substituted: accepted (correct, with a note) or said first.
        let mut substituted: Vec<Option<Diagnosis>> = vec![None; verdicts.len()];
        let mut accepted = Vec::new();
        for (i, verdict) in verdicts.iter_mut().enumerate() {
            let (EntryVerdict::Wrong { decided_by, .. }, Ok(read)) = (&*verdict, &reads[i]) else {
                continue;
            };
            let Some(s) = self.substitution(read, refs[i]) else {
                continue;
            };
            match self.options.substituted {
                Substituted::Accept => {
                    *verdict = EntryVerdict::Correct {
                        decided_by: *decided_by,
                    };
                    accepted.push((given[i].0, s));
                }
                Substituted::Reject => substituted[i] = Some(Diagnosis::Substituted(s)),
            }
        }

        let mut diagnoses = Vec::new();
        if verdicts.iter().any(EntryVerdict::is_wrong) {
            let value = reference.to_value();
            let alts = alternatives::build(self.chain, self.symbolic, step, &value, &self.naming);
            let slips: Vec<Option<Slips>> = given
                .iter()
                .zip(&verdicts)
                .map(|(&(p, _), verdict)| match (step.kind, p) {
                    (StepKind::Velocity | StepKind::Acceleration, Position::Vector(row))
                        if verdict.is_wrong() =>
                    {
                        Some(differentiation::slips(self.symbolic, step.kind, row))
                    }
                    _ => None,
                })
                .collect();
            let context = Context {
                reference: &value,
                answer,
                given: &given,
                reads: &reads,
                alts: &alts,
                kind: step.kind,
            };
            let (hits, supported) = self.explained(&context, &refs, &verdicts);
            for (i, verdict) in verdicts.iter_mut().enumerate() {
                if let (EntryVerdict::Wrong { diagnoses, .. }, Ok(read)) = (verdict, &reads[i]) {
                    let explained: Vec<bool> = hits[i]
                        .iter()
                        .zip(&supported)
                        .map(|(h, s)| *h && *s)
                        .collect();
                    *diagnoses = self.diagnose(given[i].0, read, refs[i], &context, &explained);
                    if let Some(d) = substituted[i].take() {
                        diagnoses.insert(0, d);
                    }
                    if let Some(Some(slips)) = slips.get(i) {
                        self.slipped(read, slips, diagnoses);
                    }
                }
            }
            if !matches!(answer, Answer::Scalar { .. }) {
                diagnoses = self.whole(&context, &verdicts, &supported);
            }
        }
        let entries = given
            .iter()
            .zip(verdicts)
            .map(|(&(position, text), verdict)| EntryCheck {
                position,
                text: text.to_string(),
                verdict,
            })
            .collect();
        Ok(StepCheck {
            step: step.clone(),
            entries,
            diagnoses,
            substituted: accepted,
        })
    }

    /// Which wrong reference each entry equals (`hits[entry][alternative]`), and which
    /// wrong references explain the answer (`supported`, see [`supported_mistakes`]).
    ///
    /// A mistake of method must explain the whole answer, so each wrong reference is
    /// first computed at the first wrong entry only, and built whole only if the
    /// student's entry there is its entry.
    fn explained(
        &self,
        cx: &Context<'_>,
        refs: &[&Form],
        verdicts: &[EntryVerdict],
    ) -> (Vec<Vec<bool>>, Vec<bool>) {
        let (given, reads, alts, value) = (cx.given, cx.reads, cx.alts, cx.reference);
        let first = verdicts
            .iter()
            .position(EntryVerdict::is_wrong)
            .unwrap_or(0);
        let probes: Vec<Option<Form>> = alts
            .iter()
            .map(|a| {
                let read = reads.get(first)?.as_ref().ok()?;
                let r = *refs.get(first)?;
                let c = a.entry(given.get(first)?.0, value)?;
                (c != *r && self.matches(read, &c)).then_some(c)
            })
            .collect();
        let hits: Vec<Vec<bool>> = if matches!(cx.answer, Answer::Scalar { .. }) {
            vec![probes.iter().map(Option::is_some).collect()]
        } else {
            let whole: Vec<Option<Value>> = alts
                .iter()
                .zip(&probes)
                .map(|(a, probe)| probe.as_ref().and_then(|_| a.value(value)))
                .collect();
            verdicts
                .iter()
                .enumerate()
                .map(|(i, verdict)| {
                    let (p, r) = (given[i].0, refs[i]);
                    whole
                        .iter()
                        .map(|w| {
                            let Some(c) = w.as_ref().and_then(|w| w.get(p)) else {
                                return false;
                            };
                            match (verdict, &reads[i]) {
                                (EntryVerdict::Correct { .. }, _) => c == r,
                                (EntryVerdict::Wrong { .. }, Ok(read)) => {
                                    c != r && self.matches(read, c)
                                }
                                _ => false,
                            }
                        })
                        .collect()
                })
                .collect()
        };
        let supported = supported_mistakes(cx.answer, alts, &hits, &probes);
        (hits, supported)
    }

    /// Parses an entry (empty is unreadable) and renames the student's symbols.
    pub(super) fn read(&self, text: &str) -> Result<Read, ParseError> {
        if text.trim().is_empty() {
            return Err(ParseError {
                column: 1,
                message: msg("check.entry_empty"),
            });
        }
        let typed = parse(&elementwise_operators(text))?;
        let typed = notation::read_display_names(&typed, &|n| {
            self.is_known(n) || self.naming.chain_name(n).is_some_and(|c| self.is_known(&c))
        });
        let mut expr = self.naming.to_chain(&typed);
        if self.options.shorthand {
            let joints: Vec<String> = self.chain.joints().iter().map(|j| j.name.clone()).collect();
            expr = super::expand_shorthand(&expr, &joints, &|n| self.is_known(n));
        }
        if let Some(unknown) = self.unknown_symbol(&expr) {
            return Err(unknown);
        }
        Ok(Read::new(expr))
    }

    /// The first symbol the chain does not define, as an unreadable entry's error: its
    /// column, and how to write it (the joint it is the label of, or the symbols there
    /// are). An entry that does not read as this chain's symbols is neither right nor
    /// wrong.
    fn unknown_symbol(&self, expr: &Expr) -> Option<ParseError> {
        let (name, column) = expr
            .symbols()
            .into_iter()
            .find(|(n, _)| !self.is_known(n))?;
        let label_of = if self.options.labels {
            None
        } else {
            self.labels.chain_name(name)
        };
        let known = self
            .known
            .iter()
            .map(|k| self.naming.display(k).into_owned())
            .collect();
        let d = Diagnosis::UnknownSymbol {
            name: name.to_string(),
            label_of,
            known,
        };
        Some(ParseError {
            column,
            message: d.message(),
        })
    }

    /// Exactly when the entry has a canonical form, else numerically.
    fn decide(&self, read: &Read, target: &Form) -> (Equivalence, DecidedBy) {
        match &read.form {
            Ok(f) if f == target => (Equivalence::Equivalent, DecidedBy::Exact),
            Ok(_) => (Equivalence::Different, DecidedBy::Exact),
            Err(_) => {
                let v = equivalent_to_form(&read.expr, target, &self.options.numeric);
                (v.equivalence, v.decided_by)
            }
        }
    }

    pub(super) fn matches(&self, read: &Read, target: &Form) -> bool {
        self.decide(read, target).0 == Equivalence::Equivalent
    }

    /// A form as text in the student's names.
    pub(super) fn render_for_student(&self, form: &Form) -> Option<String> {
        if self.naming.is_identity() {
            return Some(render(form));
        }
        let renamed = rename_form(form, &|s| match self.naming.student_name(s.name()) {
            Some(n) => Symbol::new(&n),
            None => s,
        })
        .ok()?;
        Some(render(&renamed))
    }

    /// `text` (in the student's names) if it reads back exactly as `expected`: the guard
    /// that makes every named term certain.
    pub(super) fn verified(&self, text: String, expected: &Form) -> Option<String> {
        let e = parse(&text).ok()?;
        let f = Form::from_expr(&self.naming.to_chain(&e)).ok()?;
        (f == *expected).then_some(text)
    }

    fn is_known(&self, name: &str) -> bool {
        name == "t"
            || self.known.contains(name)
            || self
                .joints
                .contains(TimeDependence::split_derivative(name).0)
    }

    /// Everything certain about a wrong entry `read` at `p`, whose reference is `r`.
    fn diagnose(
        &self,
        p: Position,
        read: &Read,
        r: &Form,
        cx: &Context<'_>,
        alt_hits: &[bool],
    ) -> Vec<Diagnosis> {
        let mut out: Vec<Diagnosis> = Vec::new();
        let push = |out: &mut Vec<Diagnosis>, d: Diagnosis| {
            if !out.contains(&d) {
                out.push(d);
            }
        };

        if let Some((fixed, conversions)) = degrees::in_radians(&read.expr) {
            if self.matches(&Read::new(fixed), r) {
                push(&mut out, Diagnosis::Degrees { conversions });
            }
        }

        if let Some((fixed, factors)) = degrees::without_conversions(&read.expr) {
            if self.matches(&Read::new(fixed), r) {
                push(&mut out, Diagnosis::RadiansAlready { factors });
            }
        }

        if let Some((fixed, roundings)) = rounded::exact_roots(&read.expr) {
            if self.matches(&Read::new(fixed), r) {
                push(&mut out, Diagnosis::Rounded { roundings });
            }
        }

        if !r.is_zero() && self.matches(read, &r.negated()) {
            push(&mut out, Diagnosis::SignReversed);
        }

        self.swaps(p, read, r, cx, &mut out);

        for (alt, _) in cx.alts.iter().zip(alt_hits).filter(|(_, &hit)| hit) {
            let d = match &alt.mistake {
                Mistake::ReversedOrder(product) => Diagnosis::ReversedOrder {
                    product: product.clone(),
                },
                Mistake::AngleReversed(angles) => Diagnosis::AngleReversed {
                    angles: angles.clone(),
                },
                Mistake::FactorMissing(product, missing) => Diagnosis::FactorMissing {
                    product: product.clone(),
                    missing: missing.clone(),
                },
            };
            push(&mut out, d);
        }

        // Degrees or rounded roots explain the whole entry: its terms in those wrong
        // constants (`-sin(q1 - 90)/2`) would only confuse.
        let explained = out
            .iter()
            .any(|d| matches!(d, Diagnosis::Degrees { .. } | Diagnosis::Rounded { .. }));
        let mut terms = Vec::new();
        match &read.form {
            _ if explained => {}
            Ok(s) => {
                self.exact_terms(s, r, &mut terms);
                self.factors(s, r, &mut terms);
            }
            Err(_) => self.numeric_terms(read, r, &mut terms),
        }
        for d in terms {
            push(&mut out, d);
        }

        let row = match p {
            Position::Vector(row) => Some(row),
            Position::Matrix(..) => None,
        };
        // A wrong product explains more than one angle left unsummed.
        let product = out.iter().any(|d| {
            matches!(
                d,
                Diagnosis::ReversedOrder { .. } | Diagnosis::FactorMissing { .. }
            )
        });
        if r.as_constant().is_none() && !product {
            for u in accumulated::unsummed(self.chain, self.symbolic, cx.kind, r, row) {
                if self.matches(read, &u.wrong) {
                    let sum = u
                        .sum
                        .components()
                        .iter()
                        .map(|(s, _)| self.naming.display(s.name()))
                        .collect::<Vec<_>>()
                        .join(" + ");
                    push(
                        &mut out,
                        Diagnosis::NotAccumulated {
                            term: self.naming.display(u.term.name()).into_owned(),
                            member: u.member,
                            sum,
                        },
                    );
                    break;
                }
            }
        }

        if let Some(swapped) = degrees::sin_cos_swapped(&read.expr) {
            if self.matches(&Read::new(swapped), r) {
                push(&mut out, Diagnosis::SinCosSwapped);
            }
        }
        out
    }

    /// A form in the student's names, read back exactly, in parentheses if it is a sum
    /// and `parenthesised`.
    pub(super) fn named(&self, form: &Form, parenthesised: bool) -> Option<String> {
        let text = self
            .render_for_student(form)
            .and_then(|t| self.verified(t, form))?;
        Some(if parenthesised && form.len() > 1 {
            format!("({text})")
        } else {
            text
        })
    }

    /// The slips in differentiating that give the wrong entry `read` of v_1M or a_1M
    /// (the first of equal wrong references); a named missing product-rule term replaces
    /// the plain "missing" that says the same.
    fn slipped(&self, read: &Read, slips: &Slips, out: &mut Vec<Diagnosis>) {
        let time = self.symbolic.time_dependence();
        let mut found = false;
        for (slip, wrong) in &slips.entries {
            if wrong.as_constant().is_some() || !self.matches(read, wrong) {
                continue;
            }
            let named = differentiation::diagnoses(
                slip,
                wrong,
                slips,
                time,
                &|f, p| self.named(f, p),
                &|s| self.naming.display(s).into_owned(),
            );
            for d in named.into_iter().flatten() {
                if !out.contains(&d) {
                    out.push(d);
                    found = true;
                }
            }
            break;
        }
        if found
            && out
                .iter()
                .any(|d| matches!(d, Diagnosis::ProductTermMissing { .. }))
        {
            out.retain(|d| !matches!(d, Diagnosis::Missing { .. }));
        }
    }

    /// The entry is another position's reference entry (not a constant: a 0 or a 1
    /// would match everywhere), swapped with it when the student's entry there is this
    /// one's.
    fn swaps(
        &self,
        p: Position,
        read: &Read,
        r: &Form,
        cx: &Context<'_>,
        out: &mut Vec<Diagnosis>,
    ) {
        let mut hits = Vec::new();
        for q in Position::all(p_shape(p)) {
            let Some(rq) = cx.reference.get(q) else {
                continue;
            };
            if q == p || rq == r || rq.as_constant().is_some() {
                continue;
            }
            if self.matches(read, rq) {
                hits.push(q);
            }
        }
        let mut mutual = false;
        for &q in &hits {
            if cx.read_at(q).is_some_and(|other| self.matches(other, r)) {
                out.push(Diagnosis::Swapped { other: q });
                mutual = true;
            }
        }
        if let ([q], false) = (hits.as_slice(), mutual) {
            out.push(Diagnosis::BelongsAt { other: *q });
        }
    }

    /// Findings about the whole answer.
    fn whole(
        &self,
        cx: &Context<'_>,
        verdicts: &[EntryVerdict],
        supported: &[bool],
    ) -> Vec<StepDiagnosis> {
        let mut out = Vec::new();
        let shape = match cx.reference {
            Value::Matrix(_) => Shape::Matrix,
            Value::Vector(_) => Shape::Vector,
        };
        for (alt, _) in cx.alts.iter().zip(supported).filter(|(_, &s)| s) {
            out.push(match &alt.mistake {
                Mistake::ReversedOrder(product) => StepDiagnosis::ReversedOrder {
                    product: product.clone(),
                },
                Mistake::AngleReversed(angles) => StepDiagnosis::AngleReversed {
                    angles: angles.clone(),
                    shape,
                },
                Mistake::FactorMissing(product, missing) => StepDiagnosis::FactorMissing {
                    product: product.clone(),
                    missing: missing.clone(),
                },
            });
        }
        let verdict_at = |p: Position| {
            cx.given
                .iter()
                .position(|(q, _)| *q == p)
                .and_then(|i| verdicts.get(i))
        };
        out.extend(
            throughout(verdicts)
                .into_iter()
                .map(StepDiagnosis::Throughout),
        );
        match cx.reference {
            Value::Matrix(m) => {
                let block: Vec<Position> = (0..9).map(|i| Position::Matrix(i / 3, i % 3)).collect();
                let block_wrong = block
                    .iter()
                    .any(|&p| verdict_at(p).is_some_and(EntryVerdict::is_wrong));
                if block_wrong {
                    let symmetric = block.iter().all(|&p| {
                        let (i, j) = (p.row(), p.column().unwrap_or(0));
                        m.get(i, j) == m.get(j, i)
                    });
                    let transposed = !symmetric
                        && block.iter().all(|&p| {
                            let (i, j) = (p.row(), p.column().unwrap_or(0));
                            let (Some(rij), Some(rji)) = (m.get(i, j), m.get(j, i)) else {
                                return false;
                            };
                            match (verdict_at(p), cx.read_at(p)) {
                                (Some(EntryVerdict::Correct { .. }), _) => rij == rji,
                                (Some(EntryVerdict::Wrong { .. }), Some(read)) => {
                                    self.matches(read, rji)
                                }
                                _ => false,
                            }
                        });
                    if transposed {
                        out.push(StepDiagnosis::RotationTransposed);
                    }
                    let forms: Option<Vec<&Form>> = block
                        .iter()
                        .map(|&p| cx.read_at(p).and_then(|r| r.form.as_ref().ok()))
                        .collect();
                    if let Some(f) = forms.filter(|f| f.len() == 9) {
                        let rows: [[&Form; 3]; 3] =
                            std::array::from_fn(|i| std::array::from_fn(|j| f[3 * i + j]));
                        if let Some(d) = rotation::problem(&rows) {
                            out.push(d);
                        }
                    }
                }
                let homogeneous = (0..4).all(|c| {
                    let expected = if c == 3 { Form::one() } else { Form::zero() };
                    m.get(3, c) == Some(&expected)
                });
                if homogeneous
                    && (0..4).any(|c| {
                        verdict_at(Position::Matrix(3, c)).is_some_and(EntryVerdict::is_wrong)
                    })
                {
                    out.push(StepDiagnosis::LastRow);
                }
            }
            Value::Vector(v) => {
                let w = v.entries()[3].as_constant();
                let expected = match w {
                    Some(c) if c.is_one() => Some(1),
                    Some(c) if c.is_zero() => Some(0),
                    _ => None,
                };
                if let (Some(expected), Some(true)) = (
                    expected,
                    verdict_at(Position::Vector(3)).map(EntryVerdict::is_wrong),
                ) {
                    out.push(StepDiagnosis::LastEntry { expected });
                }
            }
        }
        out
    }
}

/// Which wrong references explain the answer, so that matching one is a diagnosis: for
/// a whole matrix or vector, one the answer is entirely (every entry readable and equal
/// to it: a single coincidence, a `0` or an `l2`, proves nothing); for one entry, a
/// reference whose entry there is not a constant, and of the angle reversals only one
/// (two would contradict each other). `probes` holds each reference's entry where it
/// matched the first wrong entry.
fn supported_mistakes(
    answer: &Answer,
    alts: &[Alternative<'_>],
    hits: &[Vec<bool>],
    probes: &[Option<Form>],
) -> Vec<bool> {
    let is_angle = |a: &Alternative<'_>| matches!(a.mistake, Mistake::AngleReversed(_));
    if matches!(answer, Answer::Scalar { .. }) {
        let hit: Vec<bool> = probes
            .iter()
            .map(|p| p.as_ref().is_some_and(|c| c.as_constant().is_none()))
            .collect();
        let angle_hits = alts
            .iter()
            .zip(&hit)
            .filter(|(a, &h)| h && is_angle(a))
            .count();
        return alts
            .iter()
            .zip(hit)
            .map(|(a, h)| h && (angle_hits == 1 || !is_angle(a)))
            .collect();
    }
    (0..alts.len())
        .map(|a| hits.iter().all(|row| row.get(a).copied().unwrap_or(false)))
        .collect()
}

/// The slips in differentiating that every wrong entry has, when two or more are wrong
/// and none is unreadable: a mistake made throughout the vector.
fn throughout(verdicts: &[EntryVerdict]) -> Vec<Diagnosis> {
    let is_slip = |d: &Diagnosis| {
        matches!(
            d,
            Diagnosis::ChainFactorMissing { .. }
                | Diagnosis::DerivativeSign { .. }
                | Diagnosis::NotDifferentiated { .. }
                | Diagnosis::VelocityForAcceleration
                | Diagnosis::NotSquared { .. }
                | Diagnosis::SumOfSquares { .. }
                | Diagnosis::RatesConstant { .. }
        )
    };
    let wrong: Vec<&[Diagnosis]> = verdicts
        .iter()
        .filter(|v| v.is_wrong())
        .map(EntryVerdict::diagnoses)
        .collect();
    if wrong.len() < 2
        || verdicts
            .iter()
            .any(|v| matches!(v, EntryVerdict::Unreadable { .. }))
    {
        return Vec::new();
    }
    wrong[0]
        .iter()
        .filter(|d| is_slip(d) && wrong[1..].iter().all(|w| w.contains(d)))
        .cloned()
        .collect()
}

fn p_shape(p: Position) -> Shape {
    match p {
        Position::Vector(_) => Shape::Vector,
        Position::Matrix(..) => Shape::Matrix,
    }
}

/// What the diagnosis of one entry may look at.
struct Context<'c> {
    reference: &'c Value,
    answer: &'c Answer,
    given: &'c [(Position, &'c str)],
    reads: &'c [Result<Read, ParseError>],
    alts: &'c [Alternative<'c>],
    kind: StepKind,
}

impl Context<'_> {
    /// The student's readable entry at `p`, if the answer has one there.
    fn read_at(&self, p: Position) -> Option<&Read> {
        if matches!(self.answer, Answer::Scalar { .. }) {
            return None;
        }
        let i = self.given.iter().position(|(q, _)| *q == p)?;
        self.reads.get(i).and_then(|r| r.as_ref().ok())
    }
}
