//! Numeric steps on the workbench (`r_1M@2.5`, `v_1M@t`, `T_13@t`): a step asked as
//! numbers at one time, typed in a grid of numbers (each entry a number or a numeric
//! expression such as `0.4*cos(0.7)`) and checked by the same numeric checker as
//! `chainlab grade`, with its diagnoses in the page's language.
//!
//! The references are computed once per exercise (a student's variant: its chain and
//! times), as [`check_variant`](crate::exercise::grade::check_variant) does: the other
//! times asked feed the "another time" diagnosis. "Another student's variant" needs the
//! class, which only the grader has.

use std::collections::BTreeMap;

use crate::check::{
    check_numeric, Answer, NumericCheck, NumericDiagnosis, NumericEntry, NumericError,
    NumericReference, NumericVerdict, Tolerance,
};
use crate::exercise::ExerciseFile;
use crate::i18n::{msg, Message, UserMessage};
use crate::kinematics::Chain;
use crate::steps::{NumericStep, Shape};
use crate::symbolic::SymbolicChain;

/// One numeric step asked, with its right numbers (or why they cannot be computed).
#[derive(Debug, Clone)]
pub struct NumericAsked {
    /// The step and its time.
    pub step: NumericStep,
    /// Its name as asked: `r_1M@t`.
    pub name: String,
    reference: Result<NumericReference, NumericError>,
}

impl NumericAsked {
    /// The step's shape (4×4 or a vector of 4).
    #[must_use]
    pub fn shape(&self) -> Shape {
        self.step.step.shape()
    }

    /// The right numbers, row by row, when they can be computed.
    #[must_use]
    pub fn values(&self) -> Option<&[f64]> {
        self.reference.as_ref().ok().map(|r| r.values.as_slice())
    }
}

/// The numeric steps of an exercise, in the order asked.
#[derive(Debug, Clone, Default)]
pub struct NumericSteps {
    asked: Vec<NumericAsked>,
    tolerance: Tolerance,
}

impl NumericSteps {
    /// The numeric steps of `file` (a student's variant, or the exercise as written),
    /// their numbers from its chain at their times; `symbolic` is its chain multiplied
    /// out (for the "calculator in degrees" diagnosis).
    #[must_use]
    pub fn new(file: &ExerciseFile, symbolic: &SymbolicChain) -> Self {
        Self::computed(
            file.chain(),
            file.numeric_steps(),
            file.tolerance(),
            Some(symbolic),
        )
    }

    /// [`new`](Self::new) without the chain multiplied out: the right numbers and the
    /// other times, not the "calculator in degrees" diagnosis, until
    /// [`with_degrees`](Self::with_degrees) (the page multiplies out after its first
    /// screen, with the checker).
    #[must_use]
    pub fn numbers_only(file: &ExerciseFile) -> Self {
        Self::computed(file.chain(), file.numeric_steps(), file.tolerance(), None)
    }

    /// These steps again on `chain`, with the "calculator in degrees" diagnosis from
    /// `symbolic`, its chain multiplied out: as [`new`](Self::new) gives them.
    #[must_use]
    pub fn with_degrees(&self, chain: &Chain, symbolic: &SymbolicChain) -> Self {
        let steps: Vec<NumericStep> = self.asked.iter().map(|a| a.step.clone()).collect();
        Self::computed(chain, &steps, self.tolerance, Some(symbolic))
    }

    fn computed(
        chain: &Chain,
        steps: &[NumericStep],
        tolerance: Tolerance,
        symbolic: Option<&SymbolicChain>,
    ) -> Self {
        let times: Vec<(f64, Option<String>)> =
            steps.iter().map(|s| (s.time, Some(s.name()))).collect();
        let asked = steps
            .iter()
            .map(|s| NumericAsked {
                step: s.clone(),
                name: s.name(),
                reference: NumericReference::new(chain, symbolic, s, &times),
            })
            .collect();
        Self { asked, tolerance }
    }

    /// Whether there are none.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.asked.is_empty()
    }

    /// Every numeric step, in the order asked.
    #[must_use]
    pub fn all(&self) -> &[NumericAsked] {
        &self.asked
    }

    /// The numeric step called `name` (`r_1M@t`).
    #[must_use]
    pub fn get(&self, name: &str) -> Option<&NumericAsked> {
        self.asked.iter().find(|a| a.name == name)
    }

    /// How close an answer must be.
    #[must_use]
    pub fn tolerance(&self) -> Tolerance {
        self.tolerance
    }

    /// Checks the cells of the step `name` (row by row; missing cells are empty).
    /// `None` if it is not a numeric step of the exercise.
    ///
    /// # Errors
    /// Inside the option: why the step's numbers cannot be computed (a time outside the
    /// grid, which the exercise file's checks rule out; a chain not finite there).
    #[must_use]
    pub fn check(
        &self,
        name: &str,
        cells: &[String],
    ) -> Option<Result<NumericCheck, NumericError>> {
        let asked = self.get(name)?;
        let text = |i: usize| cells.get(i).cloned().unwrap_or_default();
        let answer = match asked.shape() {
            Shape::Matrix => Answer::matrix(std::array::from_fn(|r| {
                std::array::from_fn(|c| text(r * 4 + c))
            })),
            Shape::Vector => Answer::vector(std::array::from_fn(text)),
        };
        Some(
            asked
                .reference
                .as_ref()
                .map(|r| check_numeric(r, &answer, self.tolerance))
                .map_err(Clone::clone),
        )
    }

    /// The checks of every numeric step of `cells` (by step name) whose cells are all
    /// filled.
    #[must_use]
    pub fn check_filled(
        &self,
        cells: &BTreeMap<String, Vec<String>>,
    ) -> BTreeMap<String, NumericCheck> {
        let mut out = BTreeMap::new();
        for a in &self.asked {
            let Some(c) = cells.get(&a.name) else {
                continue;
            };
            let n = crate::workbench::cell_count(a.shape());
            if (0..n).any(|i| c.get(i).is_none_or(|t| t.trim().is_empty())) {
                continue;
            }
            if let Some(Ok(check)) = self.check(&a.name, c) {
                out.insert(a.name.clone(), check);
            }
        }
        out
    }

    /// The solution of the step `name`, one text per cell: each number to 6 significant
    /// digits (within any tolerance an exercise gives). `None` if it is not a numeric
    /// step or its numbers cannot be computed.
    #[must_use]
    pub fn solution(&self, name: &str) -> Option<Vec<String>> {
        let values = self.get(name)?.values()?;
        Some(values.iter().map(|x| significant(*x, 6)).collect())
    }

    /// The numeric steps not answered correctly in `checks` (by step name), each as the
    /// step whose numbers it asks (`r_1M`) and its time.
    pub fn unanswered<'a>(
        &'a self,
        checks: &'a BTreeMap<String, NumericCheck>,
    ) -> impl Iterator<Item = &'a NumericAsked> + 'a {
        self.asked
            .iter()
            .filter(move |a| !checks.get(&a.name).is_some_and(NumericCheck::is_correct))
    }
}

/// `x` to `digits` significant digits, without trailing zeros: `0.458905`, `-0.0588`, `1`.
#[must_use]
pub fn significant(x: f64, digits: usize) -> String {
    if x == 0.0 || !x.is_finite() {
        return if x == 0.0 { "0".into() } else { x.to_string() };
    }
    #[allow(clippy::cast_possible_truncation)]
    let magnitude = x.abs().log10().floor() as i64;
    let decimals = usize::try_from(i64::try_from(digits).unwrap_or(6) - 1 - magnitude).unwrap_or(0);
    let text = format!("{x:.decimals$}");
    let text = if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        text
    };
    if text == "-0" {
        "0".into()
    } else {
        text
    }
}

/// A numeric diagnosis, in any language (the times as the page writes them).
impl UserMessage for NumericDiagnosis {
    fn message(&self) -> Message {
        match self {
            NumericDiagnosis::Degrees => msg("variants.diagnosis.degrees"),
            NumericDiagnosis::OtherTime {
                t,
                asked,
                grid_steps,
            } => {
                let t = significant(*t, 6);
                match (asked, grid_steps) {
                    (Some(step), _) => msg("variants.diagnosis.other_time_asked")
                        .with("t", t)
                        .with("step", step),
                    (None, Some(k)) if *k < 0 => msg("variants.diagnosis.other_time_before")
                        .with("t", t)
                        .counted(usize::try_from(k.unsigned_abs()).unwrap_or(1)),
                    (None, Some(k)) => msg("variants.diagnosis.other_time_after")
                        .with("t", t)
                        .counted(usize::try_from(k.unsigned_abs()).unwrap_or(1)),
                    (None, None) => msg("variants.diagnosis.other_time").with("t", t),
                }
            }
            NumericDiagnosis::OtherStudent { students } => {
                msg("variants.diagnosis.other_student").with_list("students", students)
            }
            NumericDiagnosis::SignReversed => msg("variants.diagnosis.sign_reversed"),
            NumericDiagnosis::Swapped { with } => {
                msg("variants.diagnosis.swapped").with_message("with", with.message())
            }
            NumericDiagnosis::Rounded { digits } => {
                msg("variants.diagnosis.rounded").counted(*digits)
            }
            NumericDiagnosis::Millimetres => msg("variants.diagnosis.millimetres"),
        }
    }
}

/// What a checked number shows beside it: `None` when correct, else one message (its
/// certain diagnoses, or "not correct", or where it cannot be read).
#[must_use]
pub fn entry_message(entry: &NumericEntry, whole: &[NumericDiagnosis]) -> Option<Message> {
    match &entry.verdict {
        NumericVerdict::Correct => None,
        NumericVerdict::Wrong(diagnoses) => {
            // The whole answer's diagnoses are said once, above the grid.
            let own: Vec<Message> = diagnoses
                .iter()
                .filter(|d| !whole.contains(d))
                .map(UserMessage::message)
                .collect();
            Some(if own.is_empty() {
                msg("variants.entry.not_correct")
            } else {
                msg("workbench.feedback.diagnoses").with_joined("diagnoses", own, "; ")
            })
        }
        NumericVerdict::Unreadable { column, message } => Some(
            msg("variants.entry.unreadable")
                .with("column", column)
                .with("message", message),
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::i18n::english;

    fn rtt() -> (ExerciseFile, NumericSteps) {
        let text = include_str!("../../exercises/rtt-variants.toml");
        let file = crate::exercise::load(text).unwrap();
        let symbolic = SymbolicChain::new(file.chain()).unwrap();
        let steps = NumericSteps::new(&file, &symbolic);
        (file, steps)
    }

    fn cells(texts: &[&str]) -> Vec<String> {
        texts.iter().map(|t| (*t).to_string()).collect()
    }

    #[test]
    fn numbers_are_written_to_six_significant_digits() {
        assert_eq!(significant(0.458_904_7, 6), "0.458905");
        assert_eq!(significant(-0.058_8, 6), "-0.0588");
        assert_eq!(significant(1.0, 6), "1");
        assert_eq!(significant(0.0, 6), "0");
        assert_eq!(significant(-1e-17, 6), "-0.00000000000000001");
        assert_eq!(significant(1_234.567_89, 6), "1234.57");
    }

    #[test]
    fn the_paper_values_check_correct_and_degrees_are_diagnosed() {
        // As written: d4 = 0.5, q1 = 0.35·t, q3 = 0.1·t, t = 2 (eq. 17).
        let (_, steps) = rtt();
        let names: Vec<&str> = steps.all().iter().map(|a| a.name.as_str()).collect();
        assert_eq!(names, ["r_1M@t", "v_1M@t"]);
        let right = steps
            .check(
                "r_1M@t",
                &cells(&["0.7*cos(0.7)", "0.7*sin(0.7)", "0.5", "1"]),
            )
            .unwrap()
            .unwrap();
        assert!(right.is_correct());
        let degrees = steps
            .check("r_1M@t", &cells(&["0.69995", "0.008552", "0.5", "1"]))
            .unwrap()
            .unwrap();
        assert!(!degrees.is_correct());
        assert_eq!(degrees.diagnoses, [NumericDiagnosis::Degrees]);
        assert_eq!(
            degrees.diagnoses[0].message().render(english()),
            NumericDiagnosis::Degrees.to_string()
        );
        // The entries say nothing the whole answer said already.
        assert_eq!(
            entry_message(&degrees.entries[0], &degrees.diagnoses)
                .unwrap()
                .render(english()),
            "this number is not correct"
        );
        assert!(entry_message(&degrees.entries[2], &degrees.diagnoses).is_none());
        assert!(steps.check("T_12", &[]).is_none());
    }

    #[test]
    fn numbers_only_are_the_same_numbers_and_gain_degrees_from_the_product() {
        let (file, full) = rtt();
        let plain = NumericSteps::numbers_only(&file);
        let in_degrees = cells(&["0.69995", "0.008552", "0.5", "1"]);
        for (a, b) in plain.all().iter().zip(full.all()) {
            assert_eq!((&a.name, a.values()), (&b.name, b.values()));
        }
        // Without the product a degrees slip is only wrong; with it, named.
        let check = |s: &NumericSteps| s.check("r_1M@t", &in_degrees).unwrap().unwrap();
        assert!(!check(&plain).is_correct());
        assert!(!check(&plain).diagnoses.contains(&NumericDiagnosis::Degrees));
        let symbolic = SymbolicChain::new(file.chain()).unwrap();
        let gained = plain.with_degrees(file.chain(), &symbolic);
        assert_eq!(check(&gained), check(&full));
        assert_eq!(check(&gained).diagnoses, [NumericDiagnosis::Degrees]);
    }

    #[test]
    fn a_students_numbers_are_the_commands_answer_key() {
        let (file, _) = rtt();
        for id in ["ana", "s-002", "Jana Nováková"] {
            let variant = file.for_student(id).unwrap().exercise;
            let symbolic = SymbolicChain::new(variant.chain()).unwrap();
            let page = NumericSteps::new(&variant, &symbolic);
            let key = crate::exercise::grade::answer_key(&variant).unwrap();
            assert_eq!(page.all().len(), key.len());
            for (asked, (step, values)) in page.all().iter().zip(&key) {
                assert_eq!(asked.name, step.name());
                assert_eq!(asked.step.time, step.time, "{id} {}", asked.name);
                assert_eq!(
                    asked.values(),
                    Some(values.as_slice()),
                    "{id} {}",
                    asked.name
                );
            }
            // And they differ from the exercise as written.
            let written = NumericSteps::new(&file, &symbolic);
            assert_ne!(written.all()[0].values(), page.all()[0].values(), "{id}");
        }
    }

    #[test]
    fn every_solution_checks_correct_and_unreadable_entries_say_where() {
        let (_, steps) = rtt();
        for a in steps.all() {
            let s = steps.solution(&a.name).unwrap();
            assert!(
                steps.check(&a.name, &s).unwrap().unwrap().is_correct(),
                "{}",
                a.name
            );
        }
        let c = steps
            .check("v_1M@t", &cells(&["0.1 +", "q1", "", "0"]))
            .unwrap()
            .unwrap();
        assert!(c.has_unreadable());
        let m = entry_message(&c.entries[1], &c.diagnoses)
            .unwrap()
            .render(english());
        assert!(
            m.contains("column 1") && m.contains("'q1' is a symbol"),
            "{m}"
        );
        let mut filled = BTreeMap::new();
        filled.insert("v_1M@t".to_string(), cells(&["1", "2", "", "0"]));
        filled.insert("r_1M@t".to_string(), steps.solution("r_1M@t").unwrap());
        let again = steps.check_filled(&filled);
        assert_eq!(again.keys().collect::<Vec<_>>(), ["r_1M@t"]);
    }

    #[test]
    fn every_diagnosis_has_words_in_every_language() {
        let all = [
            NumericDiagnosis::Degrees,
            NumericDiagnosis::OtherTime {
                t: 2.0,
                asked: Some("v_1M@t".into()),
                grid_steps: None,
            },
            NumericDiagnosis::OtherTime {
                t: 2.0,
                asked: None,
                grid_steps: Some(-1),
            },
            NumericDiagnosis::OtherTime {
                t: 2.0,
                asked: None,
                grid_steps: Some(3),
            },
            NumericDiagnosis::OtherTime {
                t: 2.0,
                asked: None,
                grid_steps: None,
            },
            NumericDiagnosis::OtherStudent {
                students: vec!["ana".into()],
            },
            NumericDiagnosis::SignReversed,
            NumericDiagnosis::Swapped {
                with: crate::check::Position::Vector(1),
            },
            NumericDiagnosis::Rounded { digits: 2 },
            NumericDiagnosis::Millimetres,
        ];
        for d in &all {
            let en = d.message().render(english());
            assert_eq!(en, d.to_string());
            for language in [
                crate::i18n::Language::Slovak,
                crate::i18n::Language::Ukrainian,
            ] {
                let text = d.message().render(crate::i18n::catalogue(language));
                assert!(!text.contains('{') && text != en, "{language:?}: {text}");
            }
        }
    }
}
