//! One chain's exercise: its steps, the check of a step's cells and the solutions to
//! reveal. A thin adapter over [`Checker`] and [`SymbolicSteps`]: the checker takes an
//! [`Answer`], the page has a list of cell texts.

use std::cell::OnceCell;
use std::collections::BTreeMap;

use super::numeric::NumericSteps;
use super::work::ModelWork;
use crate::check::{
    Answer, CheckError, Checker, CheckerOptions, Earlier, StepCheck, StepDiagnosis,
};
use crate::exercise::ExerciseFile;
use crate::expr::Expr;
use crate::i18n::Message;
use crate::kinematics::{Chain, Operation};
use crate::steps::{steps, Shape, Step};
use crate::symbolic::{Naming, SymbolicError};
use crate::symbolic::{Rendering, Shown, SymbolicSteps};

/// How many cells an answer of `shape` has: 16 for a 4×4 matrix, 4 for a vector.
#[must_use]
pub fn cell_count(shape: Shape) -> usize {
    match shape {
        Shape::Matrix => 16,
        Shape::Vector => 4,
    }
}

/// The answer of `step` from its cells, row by row (missing cells are empty).
fn answer_of(step: &Step, cells: &[String]) -> Answer {
    let text = |i: usize| cells.get(i).cloned().unwrap_or_default();
    match step.shape() {
        Shape::Matrix => Answer::matrix(std::array::from_fn(|r| {
            std::array::from_fn(|c| text(r * 4 + c))
        })),
        Shape::Vector => Answer::vector(std::array::from_fn(text)),
    }
}

/// The steps of one chain, checked against its exact symbolic matrices: every step in the
/// paper's order ([`Exercise::new`]), or the steps a teacher's exercise file asks, with
/// its hints, its reveal rule and the shorthand it accepts ([`Exercise::from_file`]).
pub struct Exercise {
    chain: Chain,
    steps: Vec<Step>,
    /// The chain multiplied out: at once ([`new`](Self::new), [`from_file`](Self::from_file)),
    /// or at the first check, solution or [`ready`](Self::ready) (the `deferred` ones).
    symbolic: OnceCell<Result<SymbolicSteps, SymbolicError>>,
    /// The checker's options but `labels`, which the student switches.
    options: CheckerOptions,
    reveal: bool,
    hints: BTreeMap<String, Vec<String>>,
    /// Each hint in every language its file gives.
    translated_hints: BTreeMap<String, Vec<crate::exercise::Statement>>,
    labels: bool,
    /// The steps asked as numbers at a time (`r_1M@t`): without the "calculator in
    /// degrees" diagnosis in a deferred exercise until it is [`ready`](Self::ready).
    numeric: NumericSteps,
    /// `numeric` with that diagnosis, once the chain is multiplied out.
    numeric_with_degrees: OnceCell<NumericSteps>,
    /// Every step's name, symbolic and numeric, in the order asked.
    asked: Vec<String>,
}

impl Exercise {
    /// The exercise of `chain`: every step, solutions may be revealed, no hints;
    /// multiplies the chain out symbolically once.
    ///
    /// # Errors
    /// A [`SymbolicError`] when the chain is outside the exact class or too large.
    pub fn new(chain: Chain) -> Result<Self, SymbolicError> {
        let exercise = Self::deferred(chain);
        exercise.ready()?;
        Ok(exercise)
    }

    /// [`new`](Self::new), multiplying the chain out only when first needed (a check, a
    /// solution, [`ready`](Self::ready)): the page shows the workbench first.
    #[must_use]
    pub fn deferred(chain: Chain) -> Self {
        let steps = steps(&chain);
        Self {
            asked: steps.iter().map(|s| s.name.clone()).collect(),
            numeric: NumericSteps::default(),
            numeric_with_degrees: OnceCell::new(),
            steps,
            chain,
            symbolic: OnceCell::new(),
            options: CheckerOptions::default(),
            reveal: true,
            hints: BTreeMap::new(),
            translated_hints: BTreeMap::new(),
            labels: false,
        }
    }

    /// The exercise a teacher's file asks: its chain (with its overrides), its steps in
    /// its order, its hints, whether solutions may be revealed, and its checker options
    /// (the shorthand `c1`, `s12` when it accepts it).
    ///
    /// # Errors
    /// A [`SymbolicError`] when the chain is outside the exact class or too large.
    pub fn from_file(file: &ExerciseFile) -> Result<Self, SymbolicError> {
        let exercise = Self::from_file_deferred(file)?;
        exercise.ready()?;
        Ok(exercise)
    }

    /// [`from_file`](Self::from_file), multiplying the chain out only when first needed:
    /// until then its numeric steps (`r_1M@t`) are checked without the "calculator in
    /// degrees" diagnosis, which needs the chain multiplied out.
    ///
    /// # Errors
    /// None today: the `Result` is [`from_file`](Self::from_file)'s.
    pub fn from_file_deferred(file: &ExerciseFile) -> Result<Self, SymbolicError> {
        let chain = file.chain().clone();
        Ok(Self {
            numeric: NumericSteps::numbers_only(file),
            numeric_with_degrees: OnceCell::new(),
            asked: file.asked().to_vec(),
            steps: file.steps().to_vec(),
            chain,
            symbolic: OnceCell::new(),
            options: file.checker_options(),
            reveal: file.reveal(),
            hints: file
                .all_hints()
                .iter()
                .map(|(k, v)| (k.clone(), v.clone()))
                .collect(),
            translated_hints: file
                .all_hints()
                .keys()
                .map(|k| (k.clone(), file.translated_hints(k).to_vec()))
                .collect(),
            labels: file.labels(),
        })
    }

    /// Multiplies the chain out if that is not done yet (and gives the numeric steps
    /// their "calculator in degrees" diagnosis).
    ///
    /// # Errors
    /// A [`SymbolicError`] when the chain is outside the exact class or too large (then
    /// nothing symbolic can be checked or revealed; numeric steps still can).
    pub fn ready(&self) -> Result<(), SymbolicError> {
        let symbolic = self.symbolic()?;
        if !self.numeric.is_empty() {
            self.numeric_with_degrees
                .get_or_init(|| self.numeric.with_degrees(&self.chain, symbolic.symbolic()));
        }
        Ok(())
    }

    fn symbolic(&self) -> Result<&SymbolicSteps, SymbolicError> {
        self.symbolic
            .get_or_init(|| SymbolicSteps::new(&self.chain))
            .as_ref()
            .map_err(Clone::clone)
    }

    /// The steps asked as numbers at a time (`r_1M@t`), in the order asked.
    #[must_use]
    pub fn numeric(&self) -> &NumericSteps {
        self.numeric_with_degrees.get().unwrap_or(&self.numeric)
    }

    /// Every step's name, symbolic and numeric (`r_1M@t`), in the order asked.
    #[must_use]
    pub fn asked(&self) -> &[String] {
        &self.asked
    }

    /// Whether the answers may use the textbook shorthand (`c1`, `s12`).
    #[must_use]
    pub fn shorthand(&self) -> bool {
        self.options.shorthand
    }

    /// Whether the student may have solutions revealed.
    #[must_use]
    pub fn reveal_allowed(&self) -> bool {
        self.reveal
    }

    /// The hints for the step called `step`, in order (none if it has none).
    #[must_use]
    pub fn hints(&self, step: &str) -> &[String] {
        self.hints.get(step).map_or(&[], Vec::as_slice)
    }

    /// The hints for the step called `step` for a reader of `language` (each in that
    /// language, else English, else the first one given).
    #[must_use]
    pub fn hints_in(&self, step: &str, language: crate::i18n::Language) -> Vec<String> {
        self.translated_hints.get(step).map_or_else(Vec::new, |h| {
            h.iter().map(|s| s.text(language).to_string()).collect()
        })
    }

    /// Whether answers are written with the joints' labels until the student switches
    /// (the exercise's `labels`; false for a plain chain).
    #[must_use]
    pub fn labels_by_default(&self) -> bool {
        self.labels
    }

    /// The chain.
    #[must_use]
    pub fn chain(&self) -> &Chain {
        &self.chain
    }

    /// Every step, in the paper's order.
    #[must_use]
    pub fn steps(&self) -> &[Step] {
        &self.steps
    }

    /// The step called `name`.
    #[must_use]
    pub fn step(&self, name: &str) -> Option<Step> {
        self.steps.iter().find(|s| s.name == name).cloned()
    }

    /// The title of `step` as the student reads it: `T_Z6(q1)` with the joints' labels.
    #[must_use]
    pub fn step_title(&self, step: &Step, labels: bool) -> Message {
        if !labels {
            return step.title.clone();
        }
        let naming = self.naming(true);
        let shown = |name: &str| {
            let label = naming.display(name);
            (label != name).then(|| Expr::Symbol {
                name: label.into_owned(),
                column: 0,
            })
        };
        let text = |op: &Operation| format!("{}({})", op.kind.name(), op.arg.substitute(&shown));
        crate::steps::steps_with(&self.chain, &text)
            .into_iter()
            .find(|s| s.name == step.name)
            .map_or_else(|| step.title.clone(), |s| s.title)
    }

    fn naming(&self, labels: bool) -> Naming {
        if labels {
            Naming::labels(&self.chain)
        } else {
            Naming::names()
        }
    }

    /// Checks the cells of `step` (row by row; missing cells are empty), written with
    /// the joints' labels when `labels`.
    ///
    /// # Errors
    /// A [`CheckError`] when the step is not this chain's (never for a student's text).
    pub fn check(
        &self,
        step: &Step,
        cells: &[String],
        labels: bool,
    ) -> Result<StepCheck, CheckError> {
        let text = |i: usize| cells.get(i).cloned().unwrap_or_default();
        let answer = match step.shape() {
            Shape::Matrix => Answer::matrix(std::array::from_fn(|r| {
                std::array::from_fn(|c| text(r * 4 + c))
            })),
            Shape::Vector => Answer::vector(std::array::from_fn(text)),
        };
        let options = CheckerOptions {
            labels,
            ..self.options.clone()
        };
        let symbolic = self.symbolic().map_err(CheckError::Symbolic)?;
        Checker::new(&self.chain, symbolic.symbolic(), options).check(step, &answer)
    }

    /// Checks `step` as [`check`](Self::check) does, with the page's time `at` (for
    /// joint values substituted) and, when the step is wrong, whether it follows
    /// correctly from the student's own other steps in `work` (every cell filled), some
    /// of them wrong: then its diagnoses start with
    /// [`StepDiagnosis::CarriedForward`] ("follows correctly from your T_12, which is
    /// wrong") and the step list shows it as consistent.
    ///
    /// # Errors
    /// A [`CheckError`] when the step is not this chain's (never for a student's text).
    pub fn check_in(
        &self,
        step: &Step,
        cells: &[String],
        labels: bool,
        at: Option<f64>,
        work: Option<&ModelWork>,
    ) -> Result<StepCheck, CheckError> {
        let options = CheckerOptions {
            labels,
            at,
            ..self.options.clone()
        };
        let symbolic = self.symbolic().map_err(CheckError::Symbolic)?;
        let checker = Checker::new(&self.chain, symbolic.symbolic(), options);
        let answer = answer_of(step, cells);
        let mut check = checker.check(step, &answer)?;
        let Some(work) = work.filter(|_| !check.is_correct()) else {
            return Ok(check);
        };
        let mut others: Vec<(Step, Answer, bool)> = Vec::new();
        for other in self.steps.iter().filter(|s| s.name != step.name) {
            let Some(w) = work.step(&other.name) else {
                continue;
            };
            let cells = w.texts(cell_count(other.shape()));
            if cells.iter().any(|c| c.trim().is_empty()) {
                continue;
            }
            let answer = answer_of(other, &cells);
            let correct = checker.check(other, &answer).is_ok_and(|c| c.is_correct());
            others.push((other.clone(), answer, correct));
        }
        let earlier: Vec<Earlier<'_>> = others
            .iter()
            .map(|(step, answer, correct)| Earlier {
                step,
                answer,
                correct: *correct,
            })
            .collect();
        if let Some(steps) = checker.carried_forward(step, &answer, &earlier) {
            check
                .diagnoses
                .insert(0, StepDiagnosis::CarriedForward { steps });
        }
        Ok(check)
    }

    /// The solution of `step`, one text per cell, in `form`, with the joints' labels
    /// when `labels`. `None` if the step is not this chain's.
    #[must_use]
    pub fn solution(&self, step: &Step, form: Rendering, labels: bool) -> Option<Vec<String>> {
        let shown = self
            .symbolic()
            .ok()?
            .show(step, form, &self.naming(labels))?;
        // The MATLAB text is the matrix the page shows: read back into its entries.
        let answer = Answer::from_text(&shown.matlab, step.shape()).ok()?;
        Some(
            answer
                .entries()
                .into_iter()
                .map(|(_, t)| t.trim().to_string())
                .collect(),
        )
    }

    /// The checks of every step of `work` whose cells are all filled (as on opening the
    /// page again, or after switching to or from labels), by step name.
    #[must_use]
    pub fn check_filled(
        &self,
        work: Option<&ModelWork>,
        labels: bool,
    ) -> BTreeMap<String, StepCheck> {
        let mut out = BTreeMap::new();
        let Some(work) = work else {
            return out;
        };
        for step in &self.steps {
            let Some(w) = work.step(&step.name) else {
                continue;
            };
            let cells = w.texts(cell_count(step.shape()));
            if cells.iter().any(|c| c.trim().is_empty()) {
                continue;
            }
            if let Ok(check) = self.check(step, &cells, labels) {
                out.insert(step.name.clone(), check);
            }
        }
        out
    }

    /// `step` typeset (MathML, LaTeX, MATLAB), in the paper's form where it has one.
    #[must_use]
    pub fn show(&self, step: &Step, labels: bool) -> Option<Shown> {
        self.symbolic()
            .ok()?
            .show(step, Rendering::Expanded, &self.naming(labels))
    }

    /// `step` typeset simplified (angle sums folded, common factors out).
    #[must_use]
    pub fn show_simplified(&self, step: &Step, labels: bool) -> Option<Shown> {
        self.symbolic()
            .ok()?
            .show(step, Rendering::Simplified, &self.naming(labels))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::check::{Diagnosis, StepDiagnosis};
    use crate::model::load_builtin;

    fn cells(texts: &[&str]) -> Vec<String> {
        texts.iter().map(|t| (*t).to_string()).collect()
    }

    /// planar-3r's r_1M in the shorthand its exercise accepts.
    const PLANAR_3R_R_1M_SHORTHAND: [&str; 4] = [
        "l1*c1 + l2*c12 + l3*c123",
        "l1*s1 + l2*s12 + l3*s123",
        "0",
        "1",
    ];

    #[test]
    fn step_titles_follow_the_labels_option() {
        let ex = Exercise::new(load_builtin("rr-paper").unwrap()).unwrap();
        let t12 = ex.step("T_12").unwrap();
        assert_eq!(ex.step_title(&t12, false).to_string(), "T_12 = T_Z6(phi2)");
        assert_eq!(ex.step_title(&t12, true).to_string(), "T_12 = T_Z6(q1)");
        let t23 = ex.step("T_23").unwrap();
        assert_eq!(
            ex.step_title(&t23, true).to_string(),
            "T_23 = T_Z6(q2)·T_Z1(l2)"
        );
        let r = ex.step("r_1M").unwrap();
        assert_eq!(ex.step_title(&r, true), r.title);
    }

    #[test]
    fn every_revealed_solution_checks_correct() {
        for model in crate::model::BUILTIN.iter().map(|b| b.name) {
            let ex = Exercise::new(load_builtin(model).unwrap()).unwrap();
            for step in ex.steps() {
                for form in [Rendering::Simplified, Rendering::Expanded] {
                    for labels in [false, true] {
                        let s = ex.solution(step, form, labels).unwrap();
                        assert_eq!(s.len(), cell_count(step.shape()), "{model} {}", step.name);
                        let check = ex.check(step, &s, labels).unwrap();
                        assert!(
                            check.is_correct(),
                            "{model} {} {form:?} {labels}: {s:?}",
                            step.name
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn the_paper_t13_with_labels_and_its_mistakes() {
        let ex = Exercise::new(load_builtin("rr-paper").unwrap()).unwrap();
        let t13 = ex.step("T_13").unwrap();
        let paper = ex.solution(&t13, Rendering::Expanded, true).unwrap();
        assert_eq!(paper[0], "cos(q1)*cos(q2)-sin(q1)*sin(q2)");
        let mut flipped = paper.clone();
        flipped[4] = format!("-({})", flipped[4]);
        let check = ex.check(&t13, &flipped, true).unwrap();
        for (i, e) in check.entries.iter().enumerate() {
            assert_eq!(e.verdict.is_correct(), i != 4, "entry {i}");
        }
        assert!(check.entries[4]
            .verdict
            .diagnoses()
            .contains(&Diagnosis::SignReversed));
        let reversed = cells(&[
            "cos(q1+q2)",
            "-sin(q1+q2)",
            "0",
            "l2*cos(q2)",
            "sin(q1+q2)",
            "cos(q1+q2)",
            "0",
            "l2*sin(q2)",
            "0",
            "0",
            "1",
            "0",
            "0",
            "0",
            "0",
            "1",
        ]);
        let check = ex.check(&t13, &reversed, true).unwrap();
        assert!(check.diagnoses.contains(&StepDiagnosis::ReversedOrder {
            product: "T_23·T_12".into()
        }));
        // Only fully typed steps are checked again.
        let mut work = ModelWork::default();
        for (i, t) in reversed.iter().enumerate() {
            work.step_mut("T_13").set_cell(i, t.clone());
        }
        work.step_mut("T_12").set_cell(0, "cos(q1)");
        let again = ex.check_filled(Some(&work), true);
        assert_eq!(again.keys().collect::<Vec<_>>(), ["T_13"]);
        assert!(ex.check_filled(None, true).is_empty());
        // Missing cells are empty: unreadable, never a panic.
        let check = ex.check(&t13, &[], false).unwrap();
        assert_eq!(check.counts().unreadable, 16);
    }

    #[test]
    fn an_exercise_file_sets_the_steps_hints_reveal_and_shorthand() {
        let file = crate::exercise::load_builtin_exercise("planar-3r").unwrap();
        let ex = Exercise::from_file(&file).unwrap();
        let names: Vec<&str> = ex.steps().iter().map(|s| s.name.as_str()).collect();
        assert_eq!(names, ["T_12", "T_23", "T_34", "T_13", "T_14", "r_1M"]);
        assert!(ex.step("T_1n").is_none() && ex.step("v_1M").is_none());
        assert!(ex.reveal_allowed() && ex.labels_by_default());
        assert_eq!(ex.hints("r_1M").len(), 2);
        assert!(ex.hints("T_12").is_empty());
        // The exercise accepts the shorthand; the plain chain does not.
        let r = ex.step("r_1M").unwrap();
        let typed = cells(&PLANAR_3R_R_1M_SHORTHAND);
        assert!(ex.check(&r, &typed, true).unwrap().is_correct());
        let plain = Exercise::new(file.chain().clone()).unwrap();
        assert!(!plain.check(&r, &typed, true).unwrap().is_correct());
        assert!(plain.reveal_allowed() && !plain.labels_by_default());
    }

    #[test]
    fn a_deferred_exercise_checks_and_reveals_as_the_eager_one() {
        let chain = load_builtin("rr-paper").unwrap();
        let (eager, deferred) = (
            Exercise::new(chain.clone()).unwrap(),
            Exercise::deferred(chain),
        );
        assert_eq!(eager.asked(), deferred.asked());
        assert!(
            deferred.symbolic.get().is_none(),
            "multiplied out before it was needed"
        );
        let t13 = deferred.step("T_13").unwrap();
        let typed = cells(&["cos(phi2)", "x", "", "1"]);
        assert_eq!(
            deferred.check(&t13, &typed, false),
            eager.check(&t13, &typed, false)
        );
        assert_eq!(
            deferred.solution(&t13, Rendering::Simplified, true),
            eager.solution(&t13, Rendering::Simplified, true)
        );
        let file = crate::exercise::load_builtin_exercise("planar-3r").unwrap();
        let deferred = Exercise::from_file_deferred(&file).unwrap();
        assert!(deferred.symbolic.get().is_none());
        let r = deferred.step("r_1M").unwrap();
        let typed = cells(&PLANAR_3R_R_1M_SHORTHAND);
        assert!(deferred.check(&r, &typed, true).unwrap().is_correct());
        assert!(deferred.ready().is_ok());
        // Numbers at a time: the same numbers at once, the degrees slip named once ready.
        let file =
            crate::exercise::load(include_str!("../../exercises/rtt-variants.toml")).unwrap();
        let (eager, deferred) = (
            Exercise::from_file(&file).unwrap(),
            Exercise::from_file_deferred(&file).unwrap(),
        );
        assert!(deferred.symbolic.get().is_none());
        let in_degrees = cells(&["0.69995", "0.008552", "0.5", "1"]);
        let numeric = |ex: &Exercise| ex.numeric().check("r_1M@t", &in_degrees);
        assert_eq!(
            deferred.numeric().solution("r_1M@t"),
            eager.numeric().solution("r_1M@t")
        );
        assert_ne!(numeric(&deferred), numeric(&eager));
        assert!(deferred.ready().is_ok());
        assert_eq!(numeric(&deferred), numeric(&eager));
    }

    #[test]
    fn a_chain_outside_the_exact_class_fails_when_first_needed() {
        let chain = crate::model::load(
            "chainlab = 1\nname = \"x\"\npoint = [1, 0, 0]\n[[joints]]\nname = \"q\"\nmotion = { law = \"linear\", q0 = 1, omega = 1 }\n\
             [[transforms]]\nops = [\"Tx(sqrt(q))\"]\n",
        )
        .unwrap();
        let eager = Exercise::new(chain.clone()).err();
        assert!(
            matches!(eager, Some(SymbolicError::InChain { .. })),
            "{eager:?}"
        );
        let deferred = Exercise::deferred(chain);
        assert_eq!(deferred.ready().err(), eager);
        let step = deferred.steps()[0].clone();
        assert_eq!(
            deferred.check(&step, &cells(&["1"]), false).err(),
            eager.map(CheckError::Symbolic)
        );
        assert!(deferred
            .solution(&step, Rendering::Expanded, false)
            .is_none());
        assert!(deferred.show(&step, false).is_none());
        // The same chain in an exercise file: read, then failing when multiplied out.
        let file = crate::exercise::load(
            "chainlab-exercise = 1\ntitle = \"x\"\nstatement = \"x\"\nsteps = [\"T_12\"]\nchain = \"\"\"\nchainlab = 1\nname = \"x\"\npoint = [1, 0, 0]\n[[joints]]\nname = \"q\"\nmotion = { law = \"linear\", q0 = 1, omega = 1 }\n[[transforms]]\nops = [\"Tx(sqrt(q))\"]\n\"\"\"\n",
        )
        .unwrap();
        assert!(Exercise::from_file(&file).is_err());
        let deferred = Exercise::from_file_deferred(&file).unwrap();
        assert!(matches!(
            deferred.ready(),
            Err(SymbolicError::InChain { .. })
        ));
    }
}
