//! Reading exercise files (TOML, `chainlab-exercise = 1`). Every error names the field,
//! the line and the column; see `docs/exercise-format.md`.
//!
//! An exercise file may come from anyone (a share link, a download), so it is untrusted:
//! its texts are kept as plain text, never interpreted, and every size is bounded.
//!
//! By job: [`load`] and the options read on their own (`load.rs`), the file's shape
//! read from the parsed document (`entries.rs`), titles, statements and hints as plain
//! text (`text.rs`), the chain and its overrides (`chain.rs`), the steps asked and their
//! hints (`steps.rs`), `[variants]` (`variants.rs`) and the exercise's own `[[tests]]`
//! (`tests_table.rs`).

use indexmap::IndexMap;

use super::statement::{Language, Statement};
use super::variant::{apply, check_student, VariantError, Variants, Varied};
use crate::check::{CheckerOptions, Substituted, Tolerance};
use crate::kinematics::Chain;
use crate::model::{Model, Wording};
use crate::steps::{NumericStep, Step, StepTime};

mod chain;
mod entries;
mod load;
mod steps;
mod tests_table;
mod text;
mod variants;

pub use load::load;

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
/// The most transforms T_i,i+1 in an exercise's chain: fewer than a chain file may have
/// ([`crate::model::MAX_TRANSFORMS`]), since an exercise is checked and graded step by step
/// and its steps grow with the square of this.
pub const MAX_CHAIN_TRANSFORMS: usize = 50;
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
    /// The model file's title and description in other languages.
    translations: Vec<Wording>,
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

    /// The chain ([`chain`](Self::chain)) with its model file's words, as the page
    /// shows it.
    #[must_use]
    pub fn to_model(&self) -> Model {
        Model::new(self.chain.clone(), self.translations.clone())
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
