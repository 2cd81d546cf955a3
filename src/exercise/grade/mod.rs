//! Grading a class: each answer file's `student` picks their variant, every step asked
//! is marked correct, wrong, unreadable or missing with its diagnoses, and the class
//! summary counts, per step, who got it right and how often each diagnosis occurred.
//! Numbers that are another student's variant name that student.

use std::collections::BTreeMap;

use serde_json::{json, Value};

use super::file::{ExerciseFile, Variant};
use crate::check::{
    explains, specificity, step_findings, step_values, Alternative, AnswerCheck, AnswerFile,
    CheckerOptions, FileCheck, NumericContext, NumericDiagnosis, NumericVerdict, Outcome,
};
use crate::kinematics::{Chain, MotionLaw};
use crate::steps::NumericStep;
use crate::symbolic::{CheckOptions, SymbolicChain};
use crate::text::comma_separated;

/// How a step asked came out for one student.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum StepStatus {
    /// Every entry correct.
    Correct,
    /// Some entry wrong, but the answer follows correctly from the student's own wrong
    /// earlier answers (error carried forward): credited with the exercise's
    /// `follow_through`, if any.
    CarriedForward,
    /// Some entry wrong.
    Wrong,
    /// Some entry unreadable, none wrong.
    Unreadable,
    /// Single entries answered, all correct, but not all of them.
    Incomplete,
    /// Its solution was shown to the student (the answer file's `revealed`): not
    /// counted as correct, whatever the answer.
    Revealed,
    /// Not answered.
    Missing,
}

impl StepStatus {
    /// `correct`, `carried-forward`, `wrong`, `unreadable`, `incomplete` or `missing`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Correct => "correct",
            Self::CarriedForward => "carried-forward",
            Self::Wrong => "wrong",
            Self::Unreadable => "unreadable",
            Self::Incomplete => "incomplete",
            Self::Revealed => "revealed",
            Self::Missing => "missing",
        }
    }

    /// Reads a status's name.
    #[must_use]
    pub fn from_name(name: &str) -> Option<Self> {
        [
            Self::Correct,
            Self::CarriedForward,
            Self::Wrong,
            Self::Unreadable,
            Self::Incomplete,
            Self::Revealed,
            Self::Missing,
        ]
        .into_iter()
        .find(|s| s.name() == name)
    }
}

/// One step asked, graded.
#[derive(Debug, Clone, PartialEq)]
pub struct StepGrade {
    /// The step as asked: `T_13`, `r_1M@t`.
    pub step: String,
    /// How it came out.
    pub status: StepStatus,
    /// The diagnoses, kind and message, each once, of the whole answer and its entries.
    pub diagnoses: Vec<(String, String)>,
    /// What the text of the grades says of the step, as the page does: the step's
    /// findings first, then for each wrong entry that none of them explains its most
    /// specific diagnosis; each once.
    pub said: Vec<String>,
}

impl StepGrade {
    /// The diagnosis kinds, sorted, each once.
    #[must_use]
    pub fn kinds(&self) -> Vec<&str> {
        let mut k: Vec<&str> = self.diagnoses.iter().map(|(k, _)| k.as_str()).collect();
        k.sort_unstable();
        k.dedup();
        k
    }
}

/// One student's grade.
#[derive(Debug, Clone, PartialEq)]
pub struct StudentGrade {
    /// The student's id.
    pub student: String,
    /// The answer file it came from, as given.
    pub file: String,
    /// (Steps correct + `follow_through` × steps carried forward) ÷ steps asked, 0 to 1.
    pub score: f64,
    /// Each step asked, in the exercise's order.
    pub steps: Vec<StepGrade>,
}

/// Why an answer file was not graded.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FileProblem {
    /// The file, as given.
    pub file: String,
    /// What is wrong, with the line and the field.
    pub message: String,
}

/// The whole class.
#[derive(Debug, Clone, PartialEq)]
pub struct ClassGrade {
    /// The steps asked, in order.
    pub asked: Vec<String>,
    /// One row per answer file graded, in the order given.
    pub students: Vec<StudentGrade>,
    /// The files that could not be graded (no student, unreadable).
    pub problems: Vec<FileProblem>,
    /// Student ids given by more than one file, with the files.
    pub repeated: Vec<(String, Vec<String>)>,
}

/// The numbers of every numeric step of an exercise (a student's variant), by step name.
///
/// # Errors
/// The step and why, when the chain is not finite at a step's time.
pub fn answer_key(exercise: &ExerciseFile) -> Result<Key, String> {
    exercise
        .numeric_steps()
        .iter()
        .map(|s| {
            step_values(exercise.chain(), s, s.time)
                .map(|v| (s.clone(), v))
                .map_err(|e| format!("{}: {e}", s.name()))
        })
        .collect()
}

/// A law as in chain files, SI: `{ "law": "linear", "q0": 0, "omega": 0.35 }`.
#[must_use]
pub fn law_json(law: &MotionLaw) -> Value {
    match *law {
        MotionLaw::Constant { q0 } => json!({ "law": "constant", "q0": q0 }),
        MotionLaw::Linear { q0, omega } => json!({ "law": "linear", "q0": q0, "omega": omega }),
        MotionLaw::Quadratic { q0, omega, epsilon } => {
            json!({ "law": "quadratic", "q0": q0, "omega": omega, "epsilon": epsilon })
        }
        MotionLaw::Harmonic {
            centre,
            amplitude,
            frequency,
            phase,
        } => json!({
            "law": "harmonic", "centre": centre, "amplitude": amplitude,
            "frequency": frequency, "phase": phase
        }),
    }
}

/// The numbers of a step as JSON: 4 numbers, or 4 rows of 4.
fn numbers_json(values: &[f64]) -> Value {
    if values.len() == 16 {
        Value::Array(values.chunks(4).map(|r| json!(r)).collect())
    } else {
        json!(values)
    }
}

/// A variant as JSON: `student`, `seed`, `values`, `parameters`, `motion`, `times`, `key`.
///
/// # Errors
/// When the answer key cannot be computed.
pub fn variant_json(variant: &Variant) -> Result<Value, String> {
    let chain: &Chain = variant.exercise.chain();
    let spec = chain.spec();
    let parameters: serde_json::Map<String, Value> = spec
        .parameters
        .iter()
        .map(|p| (p.name.clone(), json!(p.value)))
        .collect();
    let motion: serde_json::Map<String, Value> = spec
        .joints
        .iter()
        .map(|j| (j.name.clone(), law_json(&j.motion)))
        .collect();
    let key = answer_key(&variant.exercise)?;
    let times: serde_json::Map<String, Value> =
        key.iter().map(|(s, _)| (s.name(), json!(s.time))).collect();
    let numbers: serde_json::Map<String, Value> = key
        .iter()
        .map(|(s, v)| (s.name(), numbers_json(v)))
        .collect();
    let values: serde_json::Map<String, Value> = variant
        .values
        .iter()
        .map(|(f, x)| (f.clone(), json!(x)))
        .collect();
    Ok(json!({
        "student": variant.student,
        "seed": format!("{:016x}", variant.seed),
        "values": values,
        "parameters": parameters,
        "motion": motion,
        "times": times,
        "key": numbers,
    }))
}

fn answers_of<'a>(
    check: &'a FileCheck,
    asked: &str,
    numeric: Option<&NumericStep>,
) -> Vec<&'a AnswerCheck> {
    check
        .answers
        .iter()
        .filter(|a| match (numeric, &a.time) {
            (None, None) => a.step.name == asked,
            (Some(n), Some((_, t))) => a.step.name == n.step.name && (t - n.time).abs() < 1e-9,
            _ => false,
        })
        .collect()
}

/// What the grades' text says of `a`: one best sentence per mistake, as the page.
fn said_of(a: &AnswerCheck, out: &mut Vec<String>) {
    let mut push = |message: String| {
        if !out.contains(&message) {
            out.push(message);
        }
    };
    match &a.outcome {
        Outcome::Checked(c) => {
            for d in step_findings(c) {
                push(d.to_string());
            }
            for e in &c.entries {
                if c.diagnoses.iter().any(|d| explains(d, e.position)) {
                    continue;
                }
                if let Some(best) = e.verdict.diagnoses().iter().min_by_key(|d| specificity(d)) {
                    push(best.to_string());
                }
            }
        }
        Outcome::Numeric(_) => {
            let mut all = Vec::new();
            diagnoses_of(a, &mut all);
            for (_, m) in all {
                push(m);
            }
        }
        Outcome::Unreadable(_) | Outcome::NoNumbers(_) => {}
    }
}

fn diagnoses_of(a: &AnswerCheck, out: &mut Vec<(String, String)>) {
    let mut push = |kind: &str, message: String| {
        if !out.iter().any(|(k, m)| k == kind && *m == message) {
            out.push((kind.to_string(), message));
        }
    };
    match &a.outcome {
        Outcome::Checked(c) => {
            for d in &c.diagnoses {
                push(d.kind(), d.to_string());
            }
            for e in &c.entries {
                for d in e.verdict.diagnoses() {
                    push(d.kind(), d.to_string());
                }
            }
        }
        Outcome::Numeric(c) => {
            let all = c
                .diagnoses
                .iter()
                .chain(c.entries.iter().flat_map(|e| match &e.verdict {
                    NumericVerdict::Wrong(d) => d.as_slice(),
                    _ => &[],
                }));
            for d in all {
                push(d.kind(), d.to_string());
            }
        }
        Outcome::Unreadable(_) | Outcome::NoNumbers(_) => {}
    }
}

/// Grades the steps asked from a checked file.
#[must_use]
pub fn step_grades(exercise: &ExerciseFile, check: &FileCheck) -> Vec<StepGrade> {
    exercise
        .asked()
        .iter()
        .map(|name| {
            let numeric = exercise.numeric_steps().iter().find(|n| n.name() == *name);
            let answers = answers_of(check, name, numeric);
            let mut diagnoses = Vec::new();
            let mut said = Vec::new();
            for a in &answers {
                diagnoses_of(a, &mut diagnoses);
                said_of(a, &mut said);
            }
            let carried = |a: &&AnswerCheck| {
                matches!(&a.outcome, Outcome::Checked(c) if c.carried_forward().is_some())
            };
            let wrong: Vec<&&AnswerCheck> =
                answers.iter().filter(|a| a.counts().wrong > 0).collect();
            let status = if check.revealed.iter().any(|r| r == name) {
                StepStatus::Revealed
            } else if answers.is_empty() {
                StepStatus::Missing
            } else if !wrong.is_empty() && wrong.iter().all(|a| carried(a)) {
                StepStatus::CarriedForward
            } else if !wrong.is_empty() {
                StepStatus::Wrong
            } else if answers.iter().any(|a| !a.is_correct()) {
                StepStatus::Unreadable
            } else if answers.iter().any(|a| a.position.is_none()) {
                StepStatus::Correct
            } else {
                let size = answers.first().map_or(0, |a| match a.step.shape() {
                    crate::steps::Shape::Matrix => 16,
                    crate::steps::Shape::Vector => 4,
                });
                let mut positions: Vec<_> = answers.iter().filter_map(|a| a.position).collect();
                positions.sort();
                positions.dedup();
                if positions.len() == size {
                    StepStatus::Correct
                } else {
                    StepStatus::Incomplete
                }
            };
            StepGrade {
                step: name.clone(),
                status,
                diagnoses,
                said,
            }
        })
        .collect()
}

/// (Steps correct + `follow_through` × steps carried forward) ÷ steps asked.
#[must_use]
pub fn score(steps: &[StepGrade], follow_through: Option<f64>) -> f64 {
    let count = |status: StepStatus| steps.iter().filter(|s| s.status == status).count();
    #[allow(clippy::cast_precision_loss)]
    let credit = count(StepStatus::Correct) as f64
        + follow_through.unwrap_or(0.0) * count(StepStatus::CarriedForward) as f64;
    if steps.is_empty() {
        0.0
    } else {
        #[allow(clippy::cast_precision_loss)]
        let n = steps.len() as f64;
        credit / n
    }
}

/// Checks one answer file's text against a student's variant, with `extra` alternatives
/// (other students' numbers).
///
/// # Errors
/// The answer file's error (line, column, key).
pub fn check_variant(
    variant: &ExerciseFile,
    symbolic: &SymbolicChain,
    text: &str,
    extra: Vec<(String, f64, Alternative)>,
) -> Result<FileCheck, crate::check::AnswerFileError> {
    let times: Vec<(String, f64)> = variant
        .times()
        .iter()
        .map(|(k, v)| (k.clone(), *v))
        .collect();
    let file = AnswerFile::parse_with_times(text, variant.chain(), &times)?;
    let context = NumericContext {
        tolerance: variant.tolerance(),
        times: variant
            .numeric_steps()
            .iter()
            .map(|s| (s.time, Some(s.name())))
            .collect(),
        extra,
    };
    let options = CheckerOptions {
        substituted: variant.substituted(),
        numeric: CheckOptions::default(),
        ..CheckerOptions::default()
    };
    Ok(file.check_with_options(variant.chain(), symbolic, &options, &context))
}

/// The student id of an answer file (its `student`), or the problem, with the line.
fn student_of(text: &str) -> Result<String, String> {
    let document = crate::model::walk::parse(text).map_err(|e| {
        let (line, column) = crate::model::line_column(text, e.span.start);
        format!("line {line}, column {column}: {}", e.message)
    })?;
    match document.get_ref().get("student") {
        None => Err("line 1 (student): the file has no student: add student = \"ID\", the id that picks the student's variant".into()),
        Some(s) => {
            let (line, column) = crate::model::line_column(text, s.span().start);
            match s.get_ref() {
                toml::de::DeValue::String(id) => super::variant::check_student(id)
                    .map(|()| id.to_string())
                    .map_err(|e| format!("line {line}, column {column} (student): {e}")),
                other => Err(format!(
                    "line {line}, column {column} (student): the student's id is a string, not {}",
                    other.type_str()
                )),
            }
        }
    }
}

/// The answer key: each numeric step with its numbers.
type Key = Vec<(NumericStep, Vec<f64>)>;
/// A file to grade: its index, its student, their variant and answer key.
type Row = (usize, String, Variant, Key);

/// Grades a class: `files` are (name, text) of answer files.
///
/// # Errors
/// When the exercise's chain cannot be multiplied out symbolically.
pub fn grade_class(
    exercise: &ExerciseFile,
    files: &[(String, String)],
) -> Result<ClassGrade, String> {
    let symbolic = SymbolicChain::new(exercise.chain()).map_err(|e| e.to_string())?;
    let mut problems = Vec::new();
    // Each file's student, variant and answer key.
    let mut rows: Vec<Row> = Vec::new();
    for (i, (name, text)) in files.iter().enumerate() {
        let student = match student_of(text) {
            Ok(s) => s,
            Err(message) => {
                problems.push(FileProblem {
                    file: name.clone(),
                    message,
                });
                continue;
            }
        };
        match exercise.for_student(&student) {
            Ok(v) => match answer_key(&v.exercise) {
                Ok(key) => rows.push((i, student, v, key)),
                Err(message) => problems.push(FileProblem {
                    file: name.clone(),
                    message,
                }),
            },
            Err(e) => problems.push(FileProblem {
                file: name.clone(),
                message: e.to_string(),
            }),
        }
    }
    let mut by_id: BTreeMap<&str, Vec<String>> = BTreeMap::new();
    for (i, student, _, _) in &rows {
        by_id.entry(student).or_default().push(files[*i].0.clone());
    }
    let repeated: Vec<(String, Vec<String>)> = by_id
        .into_iter()
        .filter(|(_, f)| f.len() > 1)
        .map(|(s, f)| (s.to_string(), f))
        .collect();
    let mut students = Vec::new();
    for (i, student, variant, key) in &rows {
        // The other students' numbers, for each numeric step at this student's time.
        let mut extra = Vec::new();
        for (j, other, _, other_key) in &rows {
            if j == i || other == student {
                continue;
            }
            for ((mine, own), (_, theirs)) in key.iter().zip(other_key) {
                let same = own
                    .iter()
                    .zip(theirs)
                    .all(|(a, b)| exercise.tolerance().accepts(*b, *a));
                if !same {
                    extra.push((
                        mine.step.name.clone(),
                        mine.time,
                        Alternative {
                            diagnosis: NumericDiagnosis::OtherStudent {
                                students: vec![other.clone()],
                            },
                            values: theirs.clone(),
                        },
                    ));
                }
            }
        }
        let (name, text) = &files[*i];
        match check_variant(&variant.exercise, &symbolic, text, extra) {
            Ok(check) => {
                let steps = step_grades(&variant.exercise, &check);
                let score = score(&steps, variant.exercise.follow_through());
                students.push(StudentGrade {
                    student: student.clone(),
                    file: name.clone(),
                    score,
                    steps,
                });
            }
            Err(e) => problems.push(FileProblem {
                file: name.clone(),
                message: e.to_string(),
            }),
        }
    }
    Ok(ClassGrade {
        asked: exercise.asked().to_vec(),
        students,
        problems,
        repeated,
    })
}

/// Per step: how many students got it right, and how often each diagnosis kind occurred.
#[derive(Debug, Clone, PartialEq)]
pub struct StepSummary {
    /// The step as asked.
    pub step: String,
    /// Students graded.
    pub students: usize,
    /// How many got it right.
    pub correct: usize,
    /// How many of each status.
    pub statuses: BTreeMap<&'static str, usize>,
    /// How many students had each diagnosis kind.
    pub diagnoses: BTreeMap<String, usize>,
}

impl ClassGrade {
    /// The class summary, one row per step asked.
    #[must_use]
    pub fn summary(&self) -> Vec<StepSummary> {
        self.asked
            .iter()
            .enumerate()
            .map(|(k, step)| {
                let mut statuses = BTreeMap::new();
                let mut diagnoses: BTreeMap<String, usize> = BTreeMap::new();
                for s in &self.students {
                    if let Some(g) = s.steps.get(k) {
                        *statuses.entry(g.status.name()).or_insert(0) += 1;
                        for kind in g.kinds() {
                            *diagnoses.entry(kind.to_string()).or_insert(0) += 1;
                        }
                    }
                }
                StepSummary {
                    step: step.clone(),
                    students: self.students.len(),
                    correct: statuses.get("correct").copied().unwrap_or(0),
                    statuses,
                    diagnoses,
                }
            })
            .collect()
    }

    /// The mean score.
    #[must_use]
    pub fn mean_score(&self) -> f64 {
        if self.students.is_empty() {
            return 0.0;
        }
        #[allow(clippy::cast_precision_loss)]
        let n = self.students.len() as f64;
        self.students.iter().map(|s| s.score).sum::<f64>() / n
    }

    /// As JSON: `{"students": [...], "summary": {...}}` (docs/cli.md).
    #[must_use]
    pub fn to_json(&self) -> Value {
        let students: Vec<Value> = self
            .students
            .iter()
            .map(|s| {
                json!({
                    "student": s.student,
                    "file": s.file,
                    "score": s.score,
                    "steps": s.steps.iter().map(|g| json!({
                        "step": g.step,
                        "status": g.status.name(),
                        "diagnoses": g.diagnoses.iter().map(|(k, m)| json!({ "kind": k, "message": m })).collect::<Vec<_>>(),
                    })).collect::<Vec<_>>(),
                })
            })
            .collect();
        let steps: Vec<Value> = self
            .summary()
            .iter()
            .map(|s| {
                json!({
                    "step": s.step,
                    "students": s.students,
                    "correct": s.correct,
                    "statuses": s.statuses,
                    "diagnoses": s.diagnoses,
                })
            })
            .collect();
        json!({
            "students": students,
            "summary": {
                "students": self.students.len(),
                "mean_score": self.mean_score(),
                "steps": steps,
                "problems": self.problems.iter().map(|p| json!({ "file": p.file, "message": p.message })).collect::<Vec<_>>(),
                "repeated": self.repeated.iter().map(|(s, f)| json!({ "student": s, "files": f })).collect::<Vec<_>>(),
            },
        })
    }

    /// As CSV: `student,file,score`, then each step's status, then its diagnosis kinds
    /// (`r_1M@t diagnoses`: kinds separated by spaces).
    #[must_use]
    pub fn to_csv(&self) -> String {
        let quote = |s: &str| {
            if s.contains([',', '"', '\n']) {
                format!("\"{}\"", s.replace('"', "\"\""))
            } else {
                s.to_string()
            }
        };
        let mut out = String::from("student,file,score");
        for step in &self.asked {
            out.push(',');
            out.push_str(&quote(step));
        }
        for step in &self.asked {
            out.push(',');
            out.push_str(&quote(&format!("{step} diagnoses")));
        }
        out.push('\n');
        for s in &self.students {
            out.push_str(&format!(
                "{},{},{}",
                quote(&s.student),
                quote(&s.file),
                s.score
            ));
            for g in &s.steps {
                out.push(',');
                out.push_str(g.status.name());
            }
            for g in &s.steps {
                out.push(',');
                out.push_str(&quote(&g.kinds().join(" ")));
            }
            out.push('\n');
        }
        out
    }

    /// As text for people: one block per student, then the class summary.
    #[must_use]
    pub fn to_text(&self, title: &str) -> String {
        let mut out = format!(
            "Grades for {title}: {} students, {} steps asked\n",
            self.students.len(),
            self.asked.len()
        );
        for s in &self.students {
            let correct = s
                .steps
                .iter()
                .filter(|g| g.status == StepStatus::Correct)
                .count();
            out.push_str(&format!(
                "\n{} ({}): score {:.3} ({correct} of {} steps)\n",
                s.student,
                s.file,
                s.score,
                s.steps.len()
            ));
            for g in &s.steps {
                let mark = match g.status {
                    StepStatus::Correct => '✓',
                    StepStatus::CarriedForward => '~',
                    StepStatus::Wrong => '✗',
                    StepStatus::Revealed => '·',
                    _ => '?',
                };
                out.push_str(&format!("  {mark} {} {}", g.step, g.status.name()));
                let messages: Vec<&str> = g.said.iter().map(String::as_str).collect();
                if !messages.is_empty() {
                    out.push_str(": ");
                    out.push_str(&messages.join("; "));
                }
                out.push('\n');
            }
        }
        out.push_str(&format!(
            "\nClass summary: {} students, mean score {:.3}\n",
            self.students.len(),
            self.mean_score()
        ));
        let width = self.asked.iter().map(String::len).max().unwrap_or(4).max(4);
        out.push_str(&format!(
            "  {:<width$}  right  diagnoses (students)\n",
            "step"
        ));
        for s in self.summary() {
            let d = comma_separated(s.diagnoses.iter().map(|(k, n)| format!("{k} {n}")));
            out.push_str(
                format!(
                    "  {:<width$}  {:>5}  {}",
                    s.step,
                    format!("{}/{}", s.correct, s.students),
                    d
                )
                .trim_end(),
            );
            out.push('\n');
        }
        for (student, files) in &self.repeated {
            out.push_str(&format!(
                "\nstudent {student} is in {} files: {}\n",
                files.len(),
                files.join(", ")
            ));
        }
        for p in &self.problems {
            out.push_str(&format!("\nnot graded: {}: {}\n", p.file, p.message));
        }
        out
    }
}

/// How one of an exercise's `[[tests]]` came out: what differs from what its author
/// expects (nothing when it passes).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TestOutcome {
    /// The test's name.
    pub name: String,
    /// Its line in the exercise file.
    pub line: usize,
    /// Each difference, in words.
    pub differences: Vec<String>,
}

impl TestOutcome {
    /// Whether the test passes.
    #[must_use]
    pub fn passed(&self) -> bool {
        self.differences.is_empty()
    }
}

/// Runs an exercise's `[[tests]]`.
///
/// # Errors
/// When the exercise's chain cannot be multiplied out symbolically.
pub fn run_tests(exercise: &ExerciseFile) -> Result<Vec<TestOutcome>, String> {
    let symbolic = SymbolicChain::new(exercise.chain()).map_err(|e| e.to_string())?;
    let mut out = Vec::new();
    for test in exercise.tests() {
        let mut differences = Vec::new();
        let variant = match &test.student {
            Some(id) => exercise.for_student(id).map(|v| v.exercise),
            None => Ok(exercise.clone()),
        };
        match variant {
            Err(e) => differences.push(e.to_string()),
            Ok(variant) => match check_variant(&variant, &symbolic, &test.answers, Vec::new()) {
                Err(e) => differences.push(format!("the answers cannot be read: {}", e.message)),
                Ok(check) => {
                    let grades = step_grades(&variant, &check);
                    for (step, status, kinds) in &test.expect {
                        let Some(g) = grades.iter().find(|g| g.step == *step) else {
                            continue;
                        };
                        let got: Vec<&str> = g.kinds();
                        let want: Option<Vec<&str>> = kinds.as_ref().map(|k| {
                            let mut k: Vec<&str> = k.iter().map(String::as_str).collect();
                            k.sort_unstable();
                            k.dedup();
                            k
                        });
                        let kinds_differ = want.as_ref().is_some_and(|w| *w != got);
                        if g.status != *status || kinds_differ {
                            let shown = |s: StepStatus, k: &[&str]| {
                                if k.is_empty() {
                                    s.name().to_string()
                                } else {
                                    format!("{} [{}]", s.name(), k.join(", "))
                                }
                            };
                            differences.push(format!(
                                "{step}: expected {}, got {}",
                                shown(*status, want.as_deref().unwrap_or(&[])),
                                shown(g.status, &got)
                            ));
                        }
                    }
                }
            },
        }
        out.push(TestOutcome {
            name: test.name.clone(),
            line: test.line,
            differences,
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests;
