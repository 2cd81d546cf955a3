//! Reading exercise files (TOML, `chainlab-exercise = 1`). Every error names the field,
//! the line and the column; see `docs/exercise-format.md`.
//!
//! An exercise file may come from anyone (a share link, a download), so it is untrusted:
//! its texts are kept as plain text, never interpreted, and every size is bounded.

use std::ops::Range;

use indexmap::IndexMap;
use serde::Deserialize;

use crate::model::entries::{MotionEntry, ParameterValue};
use toml::Spanned;

use super::error::{ExerciseError, Problem, TextField, VariantProblem};
use super::statement::{Language, Statement};
use super::variant::{
    apply, check_student, in_joint_unit, law_values, Values, Variable, VariantError, Variants,
    Varied, MAX_VARIANT_VALUES, VARIANTS_VERSION,
};
use crate::check::{CheckerOptions, Substituted, Tolerance};
use crate::kinematics::{Chain, ChainError, Place};
use crate::model::{builtin, builtin_names, line_column, load as load_chain};
use crate::steps::{grid_text, in_grid, steps as chain_steps, NumericStep, Step, StepTime};

/// The version of the exercise format this build reads (`chainlab-exercise = 1`).
pub const EXERCISE_FORMAT_VERSION: i64 = 1;
/// The largest exercise file, in bytes (256 KiB); also the most a share link may hold.
pub const MAX_FILE_BYTES: usize = 256 * 1024;
/// The longest title, in characters.
pub const MAX_TITLE_CHARS: usize = 200;
/// The longest statement, in characters (each language's text on its own).
pub const MAX_STATEMENT_CHARS: usize = 20_000;
/// The most steps an exercise may ask.
pub const MAX_STEPS: usize = 200;
/// The most hints in an exercise, all steps together.
pub const MAX_HINTS: usize = 200;
/// The longest hint, in characters.
pub const MAX_HINT_CHARS: usize = 2_000;
/// The most transforms T_i,i+1 in an exercise's chain (its steps grow with their square).
pub const MAX_TRANSFORMS: usize = 50;
/// The most elementary matrices in an exercise's chain, all transforms together.
pub const MAX_OPERATIONS: usize = 400;

/// Where an exercise's chain comes from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ChainSource {
    /// A built-in model, `model = "rr-paper"`.
    Builtin(String),
    /// A complete chain file in the exercise, `chain = """ … """`.
    Inline,
}

/// An exercise file, read and checked: the chain (with the exercise's overrides applied),
/// the steps asked in order, the hints and what the checker accepts.
#[derive(Debug, Clone)]
pub struct ExerciseFile {
    title: Statement,
    statement: Statement,
    /// The statement as written, with its `{d4}` placeholders.
    written: Statement,
    source: ChainSource,
    chain: Chain,
    steps: Vec<Step>,
    numeric: Vec<NumericStep>,
    asked: Vec<String>,
    times: IndexMap<String, f64>,
    tolerance: Tolerance,
    variants: Variants,
    tests: Vec<ExerciseTest>,
    hints: IndexMap<String, Vec<String>>,
    /// Each hint in every language it is written in.
    translated_hints: IndexMap<String, Vec<Statement>>,
    reveal: bool,
    shorthand: bool,
    labels: bool,
    substituted: Substituted,
    follow_through: Option<f64>,
}

/// A student's own exercise: the exercise with the student's values put in.
#[derive(Debug, Clone)]
pub struct Variant {
    /// The student's id.
    pub student: String,
    /// The seed the values come from.
    pub seed: u64,
    /// Each varied value, by its field (`parameters.d4`, `motion.q1.omega`, `times.t`),
    /// in SI units, in the file's order.
    pub values: Vec<(String, f64)>,
    /// The exercise with them: its chain (parameters, motion) and its numeric steps' times.
    pub exercise: ExerciseFile,
}

impl ExerciseFile {
    /// The exercise's `[[tests]]`, in order.
    #[must_use]
    pub fn tests(&self) -> &[ExerciseTest] {
        &self.tests
    }

    /// What varies per student (empty when the file has no `[variants]`).
    #[must_use]
    pub fn variants(&self) -> &Variants {
        &self.variants
    }

    /// The exercise of the student `id`: the values of `[variants]` drawn from the
    /// exercise and the id (the same on every build), put into the chain and the times.
    ///
    /// # Errors
    /// [`VariantError`] for an empty or overlong id, or values that make the chain invalid.
    ///
    /// # Examples
    /// ```
    /// let text = "chainlab-exercise = 1\ntitle = \"R-T-T\"\nstatement = \"Find r_1M at t.\"\nmodel = \"rtt-paper\"\nsteps = [\"r_1M@t\"]\n[variants.parameters]\nd4 = { from = 0.4, to = 0.6, step = 0.05 }\n[variants.times]\nt = { choices = [2, 4] }\n";
    /// let exercise = chainlab::exercise::load(text)?;
    /// let v = exercise.for_student("s-001")?;
    /// let d4 = v.exercise.chain().spec().parameters[0].value;
    /// assert!([0.4, 0.45, 0.5, 0.55, 0.6].contains(&d4));
    /// assert_eq!(v.values[0], ("parameters.d4".to_string(), d4));
    /// assert_eq!(exercise.for_student("s-001")?.seed, v.seed);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn for_student(&self, id: &str) -> Result<Variant, VariantError> {
        check_student(id)?;
        let indices = self.variants.indices(id);
        let mut chain_values = Vec::new();
        let mut values = Vec::new();
        let mut exercise = self.clone();
        for (variable, k) in self.variants.variables.iter().zip(indices) {
            let x = variable.values.get(k);
            values.push((variable.field.clone(), x));
            match &variable.varied {
                Varied::Time(name) => {
                    exercise.times.insert(name.clone(), x);
                }
                other => chain_values.push((other.clone(), x)),
            }
        }
        if !chain_values.is_empty() {
            exercise.chain = apply(&self.chain, &chain_values)?;
        }
        for step in &mut exercise.numeric {
            if let StepTime::Named(name) = &step.at {
                if let Some(t) = exercise.times.get(name) {
                    step.time = *t;
                }
            }
        }
        exercise.statement = self.written.with_values(&values);
        Ok(Variant {
            student: id.to_string(),
            seed: self.variants.seed(id),
            values,
            exercise,
        })
    }

    /// The steps asked as numbers at a time (`r_1M@2.5`, `v_1M@t`), in the order asked.
    /// They are not among [`steps`](Self::steps).
    #[must_use]
    pub fn numeric_steps(&self) -> &[NumericStep] {
        &self.numeric
    }

    /// The names of every step asked, symbolic and numeric, in the file's order.
    #[must_use]
    pub fn asked(&self) -> &[String] {
        &self.asked
    }

    /// The exercise's named times (`t` of `r_1M@t`) and their values in seconds.
    #[must_use]
    pub fn times(&self) -> &IndexMap<String, f64> {
        &self.times
    }

    /// How close a numeric answer must be (`tolerance`, default: 4 significant digits
    /// pass, 1% does not).
    #[must_use]
    pub fn tolerance(&self) -> Tolerance {
        self.tolerance
    }

    /// The title (in English, else the first language given: the title of files,
    /// reports and packages).
    #[must_use]
    pub fn title(&self) -> &str {
        self.title.text(Language::English)
    }

    /// The title for a reader of `language` (that translation, else English, else the
    /// first one given).
    ///
    /// # Examples
    /// ```
    /// use chainlab::exercise::Language;
    /// let text = "chainlab-exercise = 1\ntitle = { en = \"The R-R\", sk = \"Manipulátor R-R\" }\nstatement = \"Find T_12.\"\nmodel = \"rr-paper\"\nsteps = [\"T_12\"]\n";
    /// let exercise = chainlab::exercise::load(text)?;
    /// assert_eq!(exercise.title_in(Language::Slovak), "Manipulátor R-R");
    /// assert_eq!(exercise.title_in(Language::Ukrainian), "The R-R");
    /// assert_eq!(exercise.title(), "The R-R");
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    #[must_use]
    pub fn title_in(&self, language: Language) -> &str {
        self.title.text(language)
    }

    /// The title in every language it is written in.
    #[must_use]
    pub fn titles(&self) -> &Statement {
        &self.title
    }

    /// What the exercise asks, as plain text.
    #[must_use]
    pub fn statement(&self) -> &Statement {
        &self.statement
    }

    /// Where the chain comes from.
    #[must_use]
    pub fn source(&self) -> &ChainSource {
        &self.source
    }

    /// The chain, with the exercise's `[parameters]` and `[motion]` applied.
    #[must_use]
    pub fn chain(&self) -> &Chain {
        &self.chain
    }

    /// The steps asked, in the order asked (every step of the chain, in the paper's
    /// order, when the file has no `steps`).
    #[must_use]
    pub fn steps(&self) -> &[Step] {
        &self.steps
    }

    /// The hints for the step called `step`, in order (none if it has no hints).
    #[must_use]
    pub fn hints(&self, step: &str) -> &[String] {
        self.hints.get(step).map_or(&[], Vec::as_slice)
    }

    /// Every step's hints, by step name, in the file's order.
    #[must_use]
    pub fn all_hints(&self) -> &IndexMap<String, Vec<String>> {
        &self.hints
    }

    /// The hints for the step called `step` in every language each is written in.
    #[must_use]
    pub fn translated_hints(&self, step: &str) -> &[Statement] {
        self.translated_hints.get(step).map_or(&[], Vec::as_slice)
    }

    /// The hints for the step called `step` for a reader of `language`, in order (each
    /// hint in that language, else English, else the first one given).
    #[must_use]
    pub fn hints_in(&self, step: &str, language: Language) -> Vec<&str> {
        self.translated_hints
            .get(step)
            .map(|h| h.iter().map(|s| s.text(language)).collect())
            .unwrap_or_default()
    }

    /// Whether the student may have a step's solution revealed (`reveal`, default true).
    #[must_use]
    pub fn reveal(&self) -> bool {
        self.reveal
    }

    /// Whether the textbook shorthand `c1`, `s12` is accepted (`shorthand`, default false).
    #[must_use]
    pub fn shorthand(&self) -> bool {
        self.shorthand
    }

    /// Whether answers are written with the joints' labels `q1`, `q2` (`labels`,
    /// default false; names stay accepted).
    #[must_use]
    pub fn labels(&self) -> bool {
        self.labels
    }

    /// The checker's options for this exercise: its `labels` and `shorthand`, the
    /// default numeric check.
    #[must_use]
    pub fn checker_options(&self) -> CheckerOptions {
        CheckerOptions {
            labels: self.labels,
            shorthand: self.shorthand,
            substituted: self.substituted,
            ..CheckerOptions::default()
        }
    }

    /// Whether an entry with values substituted for symbols counts as correct
    /// (`substituted = "accept"`) or is wrong with a diagnosis that says what was
    /// substituted (`"reject"`, the default).
    #[must_use]
    pub fn substituted(&self) -> Substituted {
        self.substituted
    }

    /// The credit, 0 to 1 of a step, for a step that follows correctly from the
    /// student's own wrong earlier answers (`follow_through`); `None` (the default): it
    /// is shown as consistent, with no credit.
    #[must_use]
    pub fn follow_through(&self) -> Option<f64> {
        self.follow_through
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    #[serde(rename = "chainlab-exercise")]
    version: Spanned<i64>,
    title: Spanned<toml::Value>,
    statement: Spanned<toml::Value>,
    #[serde(default)]
    model: Option<Spanned<String>>,
    #[serde(default)]
    chain: Option<Spanned<String>>,
    #[serde(default)]
    parameters: IndexMap<String, Spanned<ParameterValue>>,
    #[serde(default)]
    motion: IndexMap<String, Spanned<MotionEntry>>,
    #[serde(default)]
    steps: Option<Spanned<Vec<Spanned<String>>>>,
    #[serde(default)]
    hints: IndexMap<String, Spanned<Vec<Spanned<toml::Value>>>>,
    #[serde(default)]
    reveal: Option<bool>,
    #[serde(default)]
    shorthand: bool,
    #[serde(default)]
    labels: bool,
    #[serde(default)]
    tolerance: Option<Spanned<ToleranceEntry>>,
    #[serde(default)]
    substituted: Option<Spanned<String>>,
    #[serde(default)]
    follow_through: Option<Spanned<toml::Value>>,
    #[serde(default)]
    variants: Option<Spanned<VariantsEntry>>,
    #[serde(default)]
    tests: Vec<Spanned<TestEntry>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct TestEntry {
    name: String,
    #[serde(default)]
    student: Option<String>,
    #[serde(default)]
    labels: Option<bool>,
    #[serde(default)]
    shorthand: Option<bool>,
    answers: toml::Table,
    expect: IndexMap<String, Spanned<toml::Value>>,
}

/// One of an exercise's `[[tests]]`: answers and the verdicts their author expects.
#[derive(Debug, Clone, PartialEq)]
pub struct ExerciseTest {
    /// Its name.
    pub name: String,
    /// Its line in the exercise file.
    pub line: usize,
    /// The variant it answers (none: the exercise as written).
    pub student: Option<String>,
    /// The answers, as an answer file's text.
    pub answers: String,
    /// For each step named: the status expected, and the diagnosis kinds if given.
    pub expect: Vec<(String, super::grade::StepStatus, Option<Vec<String>>)>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct VariantsEntry {
    #[serde(default)]
    version: Option<Spanned<i64>>,
    #[serde(default)]
    seed: Option<Spanned<String>>,
    #[serde(default)]
    parameters: IndexMap<String, Spanned<toml::Value>>,
    #[serde(default)]
    motion: IndexMap<String, Spanned<IndexMap<String, Spanned<toml::Value>>>>,
    #[serde(default)]
    times: IndexMap<String, Spanned<toml::Value>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ToleranceEntry {
    #[serde(default)]
    relative: Option<f64>,
    #[serde(default)]
    absolute: Option<f64>,
}

/// The exercise file's text, for placing errors.
struct Source<'a> {
    text: &'a str,
}

impl Source<'_> {
    fn error(
        &self,
        span: Range<usize>,
        field: impl Into<String>,
        problem: Problem,
    ) -> ExerciseError {
        let (line, column) = line_column(self.text, span.start);
        ExerciseError::at(line, column, field, problem)
    }
}

/// Checks that `text` is plain text of at most `max` characters: no control characters
/// but line breaks and tabs, not empty.
fn plain_text(
    src: &Source<'_>,
    span: Range<usize>,
    field: &str,
    text: &str,
    what: &TextField,
    max: usize,
) -> Result<(), ExerciseError> {
    let length = text.chars().count();
    if length > max {
        return Err(src.error(
            span,
            field,
            Problem::TextTooLong {
                what: what.clone(),
                length,
                max,
            },
        ));
    }
    if text.trim().is_empty() {
        return Err(src.error(span, field, Problem::TextEmpty { what: what.clone() }));
    }
    if let Some(c) = text
        .chars()
        .find(|c| c.is_control() && !matches!(c, '\n' | '\r' | '\t'))
    {
        return Err(src.error(
            span,
            field,
            Problem::ControlCharacter {
                what: what.clone(),
                code: u32::from(c),
            },
        ));
    }
    Ok(())
}

/// Reads and checks an exercise file.
///
/// # Errors
/// An [`ExerciseError`] with the line, column and field of the first problem. An error
/// inside an inline `chain = """ … """` is placed on the exercise file's line.
///
/// # Examples
/// ```
/// let text = "chainlab-exercise = 1\ntitle = \"R-R\"\nstatement = \"Find r_1M.\"\nmodel = \"rr-paper\"\nsteps = [\"T_12\", \"r_1M\"]\n";
/// let exercise = chainlab::exercise::load(text)?;
/// assert_eq!(exercise.steps().len(), 2);
/// let err = chainlab::exercise::load(&text.replace("r_1M\"]", "r_9M\"]")).unwrap_err();
/// assert_eq!((err.line, err.field.as_str()), (5, "steps[1]"));
/// # Ok::<(), chainlab::exercise::ExerciseError>(())
/// ```
pub fn load(text: &str) -> Result<ExerciseFile, ExerciseError> {
    if text.len() > MAX_FILE_BYTES {
        return Err(ExerciseError::problem_of_file(Problem::FileTooLarge {
            bytes: text.len(),
            max: MAX_FILE_BYTES,
        }));
    }
    let src = Source { text };
    let file: File = toml::from_str(text).map_err(|e| {
        let span = e.span().unwrap_or(0..0);
        src.error(span, "", Problem::Text(e.message().trim().to_string()))
    })?;
    if *file.version.get_ref() != EXERCISE_FORMAT_VERSION {
        return Err(src.error(
            file.version.span(),
            "chainlab-exercise",
            Problem::Version {
                found: *file.version.get_ref(),
                reads: EXERCISE_FORMAT_VERSION,
            },
        ));
    }
    let title = translated(
        &src,
        file.title.span(),
        "title",
        file.title.get_ref(),
        &TextField::Title,
        MAX_TITLE_CHARS,
    )?;
    let statement = statement(&src, &file.statement)?;
    let (source, chain, chain_span, chain_field) = chain(&src, &file)?;
    let transforms = chain.transforms().len();
    let operations: usize = chain.transforms().iter().map(|t| t.operations.len()).sum();
    if transforms > MAX_TRANSFORMS || operations > MAX_OPERATIONS {
        return Err(src.error(
            chain_span,
            chain_field,
            Problem::ChainTooLarge {
                transforms,
                operations,
                max_transforms: MAX_TRANSFORMS,
                max_operations: MAX_OPERATIONS,
            },
        ));
    }
    let chain = overrides(&src, &file, &chain, chain_span, chain_field)?;
    let variants = variants(&src, &file, &chain, super::address::fingerprint(text))?;
    let times: IndexMap<String, f64> = variants
        .variables
        .iter()
        .filter_map(|v| match &v.varied {
            Varied::Time(name) => Some((name.clone(), v.values.get(0))),
            _ => None,
        })
        .collect();
    let (steps, numeric, asked) = asked_steps(&src, &file, &chain, &times)?;
    let written = statement;
    let statement = written.with_values(&base_values(&variants, &chain));
    let translated_hints = hints(&src, &file, &chain, &asked)?;
    let hints = translated_hints
        .iter()
        .map(|(step, list)| {
            let english = list.iter().map(|h| h.text(Language::English).to_string());
            (step.clone(), english.collect())
        })
        .collect();
    let tolerance = tolerance(&src, file.tolerance.as_ref())?;
    let (substituted, follow_through) = credit_options(&src, &file)?;
    let tests = tests(&src, &file, &asked)?;
    Ok(ExerciseFile {
        title,
        statement,
        written,
        source,
        chain,
        steps,
        numeric,
        asked,
        times,
        tolerance,
        variants,
        tests,
        hints,
        translated_hints,
        reveal: file.reveal.unwrap_or(true),
        shorthand: file.shorthand,
        labels: file.labels,
        substituted,
        follow_through,
    })
}

/// `substituted = "accept" | "reject"` and `follow_through = 0.5` (0 to 1).
fn credit_options(
    src: &Source<'_>,
    file: &File,
) -> Result<(Substituted, Option<f64>), ExerciseError> {
    let substituted = match &file.substituted {
        None => Substituted::Reject,
        Some(s) => match s.get_ref().as_str() {
            "reject" => Substituted::Reject,
            "accept" => Substituted::Accept,
            other => {
                return Err(src.error(
                    s.span(),
                    "substituted",
                    Problem::Text(format!(
                        "substituted is \"accept\" or \"reject\", not \"{other}\""
                    )),
                ))
            }
        },
    };
    let follow_through = match &file.follow_through {
        None => None,
        Some(v) => {
            #[allow(clippy::cast_precision_loss)]
            let x = match v.get_ref() {
                toml::Value::Float(x) => Some(*x),
                toml::Value::Integer(i) => Some(*i as f64),
                _ => None,
            };
            match x {
                Some(x) if (0.0..=1.0).contains(&x) => Some(x),
                _ => {
                    return Err(src.error(
                        v.span(),
                        "follow_through",
                        Problem::Text(
                            "follow_through is the credit for a step that follows correctly from the student's own wrong answers: a number from 0 to 1, such as 0.5".into(),
                        ),
                    ))
                }
            }
        }
    };
    Ok((substituted, follow_through))
}

/// A title or a hint: one string, or a table of languages (`en = "…", sk = "…"`), as
/// the statement is.
fn translated(
    src: &Source<'_>,
    span: Range<usize>,
    field: &str,
    value: &toml::Value,
    what: &TextField,
    max: usize,
) -> Result<Statement, ExerciseError> {
    match value {
        toml::Value::String(text) => {
            plain_text(src, span, field, text, what, max)?;
            Ok(Statement::Plain(text.clone()))
        }
        toml::Value::Table(texts) => {
            if texts.is_empty() {
                let problem = Problem::NoTranslatedText {
                    field: field.to_string(),
                };
                return Err(src.error(span, field, problem));
            }
            let mut out = Vec::new();
            for (code, value) in texts {
                let at = format!("{field}.{code}");
                let Some(language) = Language::from_code(code) else {
                    let problem = Problem::UnknownLanguage { code: code.clone() };
                    return Err(src.error(span, at, problem));
                };
                let toml::Value::String(text) = value else {
                    let problem = Problem::TranslationNotString {
                        field: at.clone(),
                        found: value.type_str().to_string(),
                    };
                    return Err(src.error(span, at, problem));
                };
                plain_text(src, span.clone(), &at, text, what, max)?;
                out.push((language, text.clone()));
            }
            Ok(Statement::Translated(out))
        }
        other => {
            let problem = Problem::TranslatedShape {
                field: field.to_string(),
                found: other.type_str().to_string(),
            };
            Err(src.error(span, field, problem))
        }
    }
}

fn statement(src: &Source<'_>, entry: &Spanned<toml::Value>) -> Result<Statement, ExerciseError> {
    let span = entry.span();
    match entry.get_ref() {
        toml::Value::String(text) => {
            plain_text(
                src,
                span,
                "statement",
                text,
                &TextField::Statement,
                MAX_STATEMENT_CHARS,
            )?;
            Ok(Statement::Plain(text.clone()))
        }
        toml::Value::Table(texts) => {
            if texts.is_empty() {
                return Err(src.error(span, "statement", Problem::NoStatementText));
            }
            let mut out = Vec::new();
            for (code, value) in texts {
                let field = format!("statement.{code}");
                let Some(language) = Language::from_code(code) else {
                    return Err(src.error(
                        span,
                        field,
                        Problem::UnknownLanguage { code: code.clone() },
                    ));
                };
                let toml::Value::String(text) = value else {
                    return Err(src.error(
                        span,
                        field,
                        Problem::StatementNotString {
                            code: code.clone(),
                            found: value.type_str().to_string(),
                        },
                    ));
                };
                plain_text(
                    src,
                    span.clone(),
                    &field,
                    text,
                    &TextField::StatementIn(code.clone()),
                    MAX_STATEMENT_CHARS,
                )?;
                out.push((language, text.clone()));
            }
            Ok(Statement::Translated(out))
        }
        other => Err(src.error(
            span,
            "statement",
            Problem::StatementShape {
                found: other.type_str().to_string(),
            },
        )),
    }
}

type Loaded = (ChainSource, Chain, Range<usize>, &'static str);

fn chain(src: &Source<'_>, file: &File) -> Result<Loaded, ExerciseError> {
    match (&file.model, &file.chain) {
        (Some(model), None) => {
            let name = model.get_ref();
            let Some(b) = builtin(name) else {
                return Err(src.error(
                    model.span(),
                    "model",
                    Problem::NoModel {
                        name: name.clone(),
                        known: builtin_names().iter().map(ToString::to_string).collect(),
                    },
                ));
            };
            let chain = load_chain(b.source).map_err(|e| {
                src.error(
                    model.span(),
                    "model",
                    Problem::ModelDoesNotLoad {
                        name: name.clone(),
                        error: e.to_string(),
                    },
                )
            })?;
            Ok((
                ChainSource::Builtin(name.clone()),
                chain,
                model.span(),
                "model",
            ))
        }
        (None, Some(inline)) => {
            let chain = inline_chain(src, inline)?;
            Ok((ChainSource::Inline, chain, inline.span(), "chain"))
        }
        (Some(_), Some(inline)) => Err(src.error(inline.span(), "chain", Problem::ModelAndChain)),
        (None, None) => Err(src.error(file.title.span(), "model", Problem::NoChain)),
    }
}

/// Loads an inline chain file and places its errors on the exercise file's lines: the
/// chain's line n is the n-th line of the string's content.
fn inline_chain(src: &Source<'_>, inline: &Spanned<String>) -> Result<Chain, ExerciseError> {
    let span = inline.span();
    let (open_line, open_column) = line_column(src.text, span.start);
    let raw = src.text.get(span.clone()).unwrap_or("");
    let triple = raw.starts_with("\"\"\"") || raw.starts_with("'''");
    // The content's first line, and how many columns precede it on that line. TOML drops
    // a line break right after the opening """.
    let (first_line, shift) = if triple {
        let after = raw.get(3..).unwrap_or("");
        if after.starts_with('\n') || after.starts_with("\r\n") {
            (open_line + 1, 0)
        } else {
            (open_line, open_column + 2)
        }
    } else {
        (open_line, open_column)
    };
    load_chain(inline.get_ref()).map_err(|e| {
        let field = if e.field.is_empty() {
            "chain".to_string()
        } else {
            format!("chain.{}", e.field)
        };
        let (line, column) = match e.line {
            0 => (open_line, open_column),
            1 => (first_line, e.column + shift),
            n => (first_line + n - 1, e.column),
        };
        ExerciseError::at(line, column, field, Problem::Text(e.message))
    })
}

fn overrides(
    src: &Source<'_>,
    file: &File,
    chain: &Chain,
    chain_span: Range<usize>,
    chain_field: &str,
) -> Result<Chain, ExerciseError> {
    if file.parameters.is_empty() && file.motion.is_empty() {
        return Ok(chain.clone());
    }
    let mut spec = chain.spec().clone();
    let mut parameter_spans = vec![None; spec.parameters.len()];
    let parameter_names: Vec<String> = spec.parameters.iter().map(|p| p.name.clone()).collect();
    for (name, value) in &file.parameters {
        let field = format!("parameters.{name}");
        let Some(i) = parameter_names.iter().position(|n| n == name) else {
            return Err(src.error(
                value.span(),
                field,
                Problem::NoParameter {
                    name: name.clone(),
                    known: parameter_names.clone(),
                },
            ));
        };
        let p = &mut spec.parameters[i];
        let (v, u) = value.get_ref().to_si(p.unit).map_err(|s| {
            src.error(
                value.span(),
                field.clone(),
                Problem::UnknownUnit {
                    unit: s.to_string(),
                },
            )
        })?;
        if !v.is_finite() {
            return Err(src.error(value.span(), field, Problem::NotFinite));
        }
        p.value = v;
        p.unit = u;
        parameter_spans[i] = Some((value.span(), field));
    }
    let mut joint_spans = vec![None; spec.joints.len()];
    let joint_names: Vec<String> = spec.joints.iter().map(|j| j.name.clone()).collect();
    for (name, motion) in &file.motion {
        let field = format!("motion.{name}");
        let found = spec
            .joints
            .iter()
            .position(|j| j.name == *name)
            .or_else(|| {
                spec.joints
                    .iter()
                    .position(|j| j.label.as_deref() == Some(name))
            });
        let Some(i) = found else {
            return Err(src.error(
                motion.span(),
                field,
                Problem::NoJoint {
                    name: name.clone(),
                    known: joint_names.clone(),
                },
            ));
        };
        let joint = &mut spec.joints[i];
        let law = motion.get_ref().to_si(joint.unit);
        if law.coefficients().iter().any(|x| !x.is_finite()) {
            return Err(src.error(motion.span(), field, Problem::LawNotFinite));
        }
        joint.motion = law;
        joint_spans[i] = Some((motion.span(), field));
    }
    Chain::new(spec).map_err(|e: ChainError| {
        let place = match e.place() {
            Place::Parameter(i) => parameter_spans.get(i).cloned().flatten(),
            Place::Joint(i) => joint_spans.get(i).cloned().flatten(),
            _ => None,
        };
        let (span, field) = place.unwrap_or((chain_span.clone(), chain_field.to_string()));
        src.error(span, field, Problem::Text(e.to_string()))
    })
}

fn tolerance(
    src: &Source<'_>,
    entry: Option<&Spanned<ToleranceEntry>>,
) -> Result<Tolerance, ExerciseError> {
    let mut out = Tolerance::default();
    let Some(entry) = entry else {
        return Ok(out);
    };
    let t = entry.get_ref();
    for (which, value, slot, below) in [
        ("relative", t.relative, &mut out.relative, 1.0),
        ("absolute", t.absolute, &mut out.absolute, f64::INFINITY),
    ] {
        if let Some(v) = value {
            if !(v.is_finite() && v >= 0.0 && v < below) {
                return Err(src.error(
                    entry.span(),
                    format!("tolerance.{which}"),
                    Problem::BadTolerance {
                        which: which.to_string(),
                    },
                ));
            }
            *slot = v;
        }
    }
    Ok(out)
}

/// A key as TOML: quoted.
fn toml_key(key: &str) -> String {
    serde_json::to_string(key).unwrap_or_default()
}

/// A value as TOML text (inline), for the answer file of a test.
fn toml_text(value: &toml::Value) -> String {
    match value {
        toml::Value::String(s) => toml_key(s),
        toml::Value::Integer(i) => i.to_string(),
        toml::Value::Float(x) if x.is_nan() => "nan".into(),
        toml::Value::Float(x) => format!("{x:?}"),
        toml::Value::Boolean(b) => b.to_string(),
        toml::Value::Datetime(d) => d.to_string(),
        toml::Value::Array(items) => format!(
            "[{}]",
            items.iter().map(toml_text).collect::<Vec<_>>().join(", ")
        ),
        toml::Value::Table(t) => format!(
            "{{ {} }}",
            t.iter()
                .map(|(k, v)| format!("{} = {}", toml_key(k), toml_text(v)))
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

fn tests(
    src: &Source<'_>,
    file: &File,
    asked: &[String],
) -> Result<Vec<ExerciseTest>, ExerciseError> {
    use super::grade::StepStatus;
    let mut out = Vec::new();
    for (k, entry) in file.tests.iter().enumerate() {
        let t = entry.get_ref();
        let (line, _) = line_column(src.text, entry.span().start);
        let mut head = toml::Table::new();
        head.insert("chainlab-answers".into(), toml::Value::Integer(1));
        if let Some(s) = &t.student {
            head.insert("student".into(), toml::Value::String(s.clone()));
        }
        head.insert(
            "labels".into(),
            toml::Value::Boolean(t.labels.unwrap_or(file.labels)),
        );
        head.insert(
            "shorthand".into(),
            toml::Value::Boolean(t.shorthand.unwrap_or(file.shorthand)),
        );
        head.insert("answers".into(), toml::Value::Table(t.answers.clone()));
        let answers: String = head
            .iter()
            .map(|(key, value)| format!("{} = {}\n", toml_key(key), toml_text(value)))
            .collect();
        let mut expect = Vec::new();
        for (step, value) in &t.expect {
            let field = format!("tests[{k}].expect.{step}");
            if !asked.iter().any(|a| a == step) {
                return Err(src.error(
                    value.span(),
                    field,
                    Problem::NotAStep {
                        step: step.clone(),
                        known: asked.to_vec(),
                    },
                ));
            }
            let bad = |what: &str| {
                src.error(
                    value.span(),
                    field.clone(),
                    Problem::Text(format!(
                        "{what}: expect a status (\"correct\", \"wrong\", \"unreadable\", \"incomplete\", \"missing\") or {{ status = \"wrong\", diagnoses = [\"degrees\"] }}"
                    )),
                )
            };
            let (status, diagnoses) = match value.get_ref() {
                toml::Value::String(s) => (s.clone(), None),
                toml::Value::Table(table) => {
                    if table.keys().any(|k| k != "status" && k != "diagnoses") {
                        return Err(bad("unknown key"));
                    }
                    let status = table
                        .get("status")
                        .and_then(toml::Value::as_str)
                        .ok_or_else(|| bad("no status"))?
                        .to_string();
                    let diagnoses = match table.get("diagnoses") {
                        None => None,
                        Some(toml::Value::Array(items)) => Some(
                            items
                                .iter()
                                .map(|d| d.as_str().map(ToString::to_string))
                                .collect::<Option<Vec<_>>>()
                                .ok_or_else(|| bad("a diagnosis is a kind's name"))?,
                        ),
                        Some(_) => return Err(bad("diagnoses is a list")),
                    };
                    (status, diagnoses)
                }
                _ => return Err(bad("not a status")),
            };
            let Some(status) = StepStatus::from_name(&status) else {
                return Err(bad(&format!("'{status}' is not a status")));
            };
            expect.push((step.clone(), status, diagnoses));
        }
        out.push(ExerciseTest {
            name: t.name.clone(),
            line,
            student: t.student.clone(),
            answers,
            expect,
        });
    }
    Ok(out)
}

/// The values of the exercise as written, for each variable of `variants`: the chain's
/// parameters and motion-law values, a time's first value.
fn base_values(variants: &Variants, chain: &Chain) -> Vec<(String, f64)> {
    let spec = chain.spec();
    variants
        .variables
        .iter()
        .map(|v| {
            let x = match &v.varied {
                Varied::Parameter(i) => spec.parameters.get(*i).map_or(0.0, |p| p.value),
                Varied::Motion { joint, value } => spec.joints.get(*joint).map_or(0.0, |j| {
                    law_values(&j.motion)
                        .iter()
                        .position(|n| n == value)
                        .and_then(|k| j.motion.coefficients().get(k).copied())
                        .unwrap_or(0.0)
                }),
                Varied::Time(_) => v.values.get(0),
            };
            (v.field.clone(), x)
        })
        .collect()
}

/// Reads one variant's values: `{ from, to, step }` or `{ choices }`, with an optional
/// `unit` where `unit_allowed`; `si` converts a value written in the default unit.
fn variant_values(
    src: &Source<'_>,
    entry: &Spanned<toml::Value>,
    field: &str,
    unit_allowed: bool,
    si: &dyn Fn(f64) -> f64,
) -> Result<Values, ExerciseError> {
    let bad =
        |reason: VariantProblem| src.error(entry.span(), field, Problem::BadVariant { reason });
    let toml::Value::Table(table) = entry.get_ref() else {
        return Err(bad(VariantProblem::Shape));
    };
    let number = |key: &str| -> Option<Result<f64, ExerciseError>> {
        table.get(key).map(|v| match v {
            toml::Value::Float(x) => Ok(*x),
            #[allow(clippy::cast_precision_loss)]
            toml::Value::Integer(i) => Ok(*i as f64),
            _ => Err(bad(VariantProblem::Range)),
        })
    };
    let mut convert: Box<dyn Fn(f64) -> f64 + '_> = Box::new(si);
    for key in table.keys() {
        let known = ["from", "to", "step", "choices"].contains(&key.as_str())
            || (unit_allowed && key == "unit");
        if !known {
            return Err(src.error(
                entry.span(),
                format!("{field}.{key}"),
                Problem::BadVariant {
                    reason: VariantProblem::Shape,
                },
            ));
        }
    }
    if let Some(unit) = table.get("unit") {
        let text = unit.as_str().unwrap_or("");
        let Some(u) = crate::kinematics::Unit::from_symbol(text) else {
            return Err(src.error(
                entry.span(),
                format!("{field}.unit"),
                Problem::UnknownUnit {
                    unit: text.to_string(),
                },
            ));
        };
        convert = Box::new(move |x| u.to_si(x));
    }
    match (
        table.get("choices"),
        number("from"),
        number("to"),
        number("step"),
    ) {
        (Some(choices), None, None, None) => {
            let toml::Value::Array(items) = choices else {
                return Err(bad(VariantProblem::Shape));
            };
            if items.is_empty() {
                return Err(bad(VariantProblem::Shape));
            }
            if items.len() > MAX_VARIANT_VALUES {
                return Err(bad(VariantProblem::TooManyValues {
                    count: items.len(),
                    max: MAX_VARIANT_VALUES,
                }));
            }
            let mut out = Vec::with_capacity(items.len());
            for item in items {
                let x = match item {
                    toml::Value::Float(x) => *x,
                    #[allow(clippy::cast_precision_loss)]
                    toml::Value::Integer(i) => *i as f64,
                    _ => return Err(bad(VariantProblem::Shape)),
                };
                let x = convert(x);
                if !x.is_finite() {
                    return Err(bad(VariantProblem::Range));
                }
                out.push(x);
            }
            Ok(Values::Choices(out))
        }
        (None, Some(from), Some(to), Some(step)) => {
            let (from, to, step) = (from?, to?, step?);
            if !(from.is_finite() && to.is_finite() && step.is_finite() && step > 0.0 && to >= from)
            {
                return Err(bad(VariantProblem::Range));
            }
            let n = ((to - from) / step + 1e-9).floor() + 1.0;
            #[allow(clippy::cast_precision_loss)]
            if n > MAX_VARIANT_VALUES as f64 {
                #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
                return Err(bad(VariantProblem::TooManyValues {
                    count: n.min(1e18) as usize,
                    max: MAX_VARIANT_VALUES,
                }));
            }
            #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
            let count = n as usize;
            let (a, b) = (convert(from), convert(from + step));
            Ok(Values::Range {
                from: a,
                step: b - a,
                count,
            })
        }
        _ => Err(bad(VariantProblem::Shape)),
    }
}

fn variants(
    src: &Source<'_>,
    file: &File,
    chain: &Chain,
    fingerprint: String,
) -> Result<Variants, ExerciseError> {
    let Some(entry) = &file.variants else {
        return Ok(Variants {
            version: VARIANTS_VERSION,
            key: fingerprint,
            seeded: false,
            variables: Vec::new(),
        });
    };
    let v = entry.get_ref();
    let version = match &v.version {
        None => VARIANTS_VERSION,
        Some(n) if *n.get_ref() == VARIANTS_VERSION => VARIANTS_VERSION,
        Some(n) => {
            return Err(src.error(
                n.span(),
                "variants.version",
                Problem::BadVariant {
                    reason: VariantProblem::Version {
                        found: n.get_ref().to_string(),
                    },
                },
            ))
        }
    };
    let key = v
        .seed
        .as_ref()
        .map_or(fingerprint, |s| format!("seed:{}", s.get_ref()));
    let spec = chain.spec();
    let mut variables = Vec::new();
    for (name, value) in &v.parameters {
        let field = format!("variants.parameters.{name}");
        let Some(i) = spec.parameters.iter().position(|p| p.name == *name) else {
            return Err(src.error(
                value.span(),
                field,
                Problem::NoParameter {
                    name: name.clone(),
                    known: spec.parameters.iter().map(|p| p.name.clone()).collect(),
                },
            ));
        };
        let values = variant_values(src, value, &field, true, &|x| x)?;
        variables.push(Variable {
            varied: Varied::Parameter(i),
            field: format!("parameters.{name}"),
            values,
        });
    }
    for (joint, laws) in &v.motion {
        let found = spec
            .joints
            .iter()
            .position(|j| j.name == *joint || j.label.as_deref() == Some(joint));
        let Some(i) = found else {
            return Err(src.error(
                laws.span(),
                format!("variants.motion.{joint}"),
                Problem::NoJoint {
                    name: joint.clone(),
                    known: spec.joints.iter().map(|j| j.name.clone()).collect(),
                },
            ));
        };
        let j = &spec.joints[i];
        let known = law_values(&j.motion);
        for (name, value) in laws.get_ref() {
            let field = format!("variants.motion.{joint}.{name}");
            if !known.contains(&name.as_str()) {
                return Err(src.error(
                    value.span(),
                    field,
                    Problem::BadVariant {
                        reason: VariantProblem::NoLawValue {
                            name: name.clone(),
                            known: known.iter().map(ToString::to_string).collect(),
                        },
                    },
                ));
            }
            let unit = j.unit;
            let scaled = in_joint_unit(name);
            let values = variant_values(src, value, &field, false, &move |x| {
                if scaled {
                    unit.to_si(x)
                } else {
                    x
                }
            })?;
            variables.push(Variable {
                varied: Varied::Motion {
                    joint: i,
                    value: name.clone(),
                },
                field: format!("motion.{joint}.{name}"),
                values,
            });
        }
    }
    let grid = chain.grid();
    for (name, value) in &v.times {
        let field = format!("variants.times.{name}");
        if !matches!(StepTime::parse(name), Some(StepTime::Named(_))) {
            return Err(src.error(
                value.span(),
                field,
                Problem::NotATime { text: name.clone() },
            ));
        }
        let values = variant_values(src, value, &field, false, &|x| x)?;
        for t in [values.get(0), values.get(values.len().saturating_sub(1))]
            .into_iter()
            .chain(match &values {
                Values::Choices(c) => c.clone(),
                Values::Range { .. } => Vec::new(),
            })
        {
            if !in_grid(&grid, t) {
                return Err(src.error(
                    value.span(),
                    field,
                    Problem::TimeOutsideGrid {
                        time: t.to_string(),
                        grid: grid_text(&grid),
                    },
                ));
            }
        }
        variables.push(Variable {
            varied: Varied::Time(name.clone()),
            field: format!("times.{name}"),
            values,
        });
    }
    Ok(Variants {
        version,
        key,
        seeded: v.seed.is_some(),
        variables,
    })
}

type Asked = (Vec<Step>, Vec<NumericStep>, Vec<String>);

/// A numeric step named `name` (`r_1M@2.5`, `v_1M@t`), checked against the grid.
fn numeric_step(
    src: &Source<'_>,
    span: Range<usize>,
    field: &str,
    chain: &Chain,
    all: &[Step],
    (step, at): (&str, &str),
    times: &IndexMap<String, f64>,
) -> Result<NumericStep, ExerciseError> {
    let Some(found) = all.iter().find(|s| s.name == step) else {
        let known: Vec<String> = all.iter().map(|s| s.name.clone()).collect();
        return Err(src.error(
            span,
            field,
            Problem::NotAStep {
                step: step.to_string(),
                known,
            },
        ));
    };
    let Some(time) = StepTime::parse(at) else {
        return Err(src.error(
            span,
            field,
            Problem::NotATime {
                text: at.to_string(),
            },
        ));
    };
    let seconds = match &time {
        StepTime::Seconds(t, _) => *t,
        StepTime::Named(name) => match times.get(name) {
            Some(t) => *t,
            None => {
                return Err(src.error(
                    span,
                    field,
                    Problem::UnknownTime {
                        name: name.clone(),
                        known: times.keys().cloned().collect(),
                    },
                ))
            }
        },
    };
    let grid = chain.grid();
    if !in_grid(&grid, seconds) {
        return Err(src.error(
            span,
            field,
            Problem::TimeOutsideGrid {
                time: seconds.to_string(),
                grid: grid_text(&grid),
            },
        ));
    }
    Ok(NumericStep {
        step: found.clone(),
        at: time,
        time: seconds,
    })
}

fn asked_steps(
    src: &Source<'_>,
    file: &File,
    chain: &Chain,
    times: &IndexMap<String, f64>,
) -> Result<Asked, ExerciseError> {
    let all = chain_steps(chain);
    let Some(asked) = &file.steps else {
        let names = all.iter().map(|s| s.name.clone()).collect();
        return Ok((all, Vec::new(), names));
    };
    let list = asked.get_ref();
    if list.len() > MAX_STEPS {
        return Err(src.error(
            asked.span(),
            "steps",
            Problem::TooManySteps {
                count: list.len(),
                max: MAX_STEPS,
            },
        ));
    }
    if list.is_empty() {
        return Err(src.error(asked.span(), "steps", Problem::NoSteps));
    }
    let mut out: Vec<Step> = Vec::new();
    let mut numeric: Vec<NumericStep> = Vec::new();
    let mut names: Vec<String> = Vec::new();
    for (k, name) in list.iter().enumerate() {
        let field = format!("steps[{k}]");
        let n = name.get_ref();
        if let Some(first) = names.iter().position(|s| s == n) {
            return Err(src.error(
                name.span(),
                field,
                Problem::AskedTwice {
                    step: n.clone(),
                    first,
                },
            ));
        }
        names.push(n.clone());
        if let Some(parts) = crate::steps::split_time(n) {
            numeric.push(numeric_step(
                src,
                name.span(),
                &field,
                chain,
                &all,
                parts,
                times,
            )?);
            continue;
        }
        let Some(step) = all.iter().find(|s| s.name == *n) else {
            let known: Vec<String> = all.iter().map(|s| s.name.clone()).collect();
            return Err(src.error(
                name.span(),
                field,
                Problem::NotAStep {
                    step: n.clone(),
                    known,
                },
            ));
        };
        out.push(step.clone());
    }
    Ok((out, numeric, names))
}

fn hints(
    src: &Source<'_>,
    file: &File,
    chain: &Chain,
    asked: &[String],
) -> Result<IndexMap<String, Vec<Statement>>, ExerciseError> {
    let total: usize = file.hints.values().map(|h| h.get_ref().len()).sum();
    if total > MAX_HINTS {
        let span = file.hints.values().next().map_or(0..0, Spanned::span);
        return Err(src.error(
            span,
            "hints",
            Problem::TooManyHints {
                count: total,
                max: MAX_HINTS,
            },
        ));
    }
    let mut out = IndexMap::new();
    for (step, list) in &file.hints {
        let field = format!("hints.{step}");
        if !asked.iter().any(|s| s == step) {
            let problem = if chain_steps(chain).iter().any(|s| s.name == *step) {
                Problem::HintNotAsked { step: step.clone() }
            } else {
                Problem::HintNotAStep { step: step.clone() }
            };
            return Err(src.error(list.span(), field, problem));
        }
        let mut texts = Vec::new();
        for (j, hint) in list.get_ref().iter().enumerate() {
            texts.push(translated(
                src,
                hint.span(),
                &format!("{field}[{j}]"),
                hint.get_ref(),
                &TextField::Hint,
                MAX_HINT_CHARS,
            )?);
        }
        out.insert(step.clone(), texts);
    }
    Ok(out)
}
