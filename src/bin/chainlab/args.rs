//! The command line as clap reads it: the subcommands, their arguments and the
//! parsers of their values. The doc comments are the `--help` text.

use std::path::PathBuf;

use chainlab::symbolic::Rendering;
use clap::{Args, Parser, Subcommand, ValueEnum};

/// Kinematics of open kinematic chains by Brát's matrix method (Hroncová 2018).
///
/// Prints every matrix of a chain at chosen times, for answer keys, samples the
/// point M on a time grid as CSV, and checks students' answer files against the
/// exact matrices. All values are in SI units (m, rad, s).
#[derive(Debug, Parser)]
#[command(name = "chainlab", version)]
pub(crate) struct Cli {
    #[command(subcommand)]
    pub(crate) command: Command,
}

/// The subcommands. Each takes its own argument struct; the model argument and the
/// loading, error and output helpers below are shared between them.
#[derive(Debug, Subcommand)]
pub(crate) enum Command {
    /// List the built-in models with their titles.
    Models,
    /// Print every matrix of a chain at one or more times (an answer key).
    ///
    /// At each time: the joints q, q̇, q̈; each transform T_i,i+1 with its elementary
    /// matrices; the partial products T_13, T_14, ...; T_1n; and r_nM, r_1M, v_1M, a_1M.
    Show(ShowArgs),
    /// Sample the joints and the point M on a time grid and write CSV.
    ///
    /// One row per time: t, then q, q̇, q̈ of each joint, then r_1M, v_1M, a_1M (x, y,
    /// z), in full precision.
    Trajectory(TrajectoryArgs),
    /// Check a student's answers (a TOML answer file) against the exact matrices.
    ///
    /// Every entry of every answer is marked correct, wrong (with what is certainly
    /// wrong: a reversed sign, a missing term, the product in the reversed order, …)
    /// or unreadable. Exit code 0 when all are correct, 1 when some are not, 2 when
    /// the input cannot be read. The file format is in docs/answers-format.md.
    Check(CheckArgs),
    /// Print every step of the method multiplied out symbolically.
    ///
    /// The steps in the paper's order (each elementary matrix, T_i,i+1, the partial
    /// products, r_1M, v_1M, a_1M), in the paper's expanded product (the R-R reads as
    /// Fig. 3 with --labels) or simplified, as MATLAB echoes them, or as LaTeX, MATLAB
    /// text to paste, or MathML.
    Symbolic(SymbolicArgs),
    /// Write a MATLAB/Octave or Python script that does what the paper's scripts do.
    ///
    /// Part 1 is Fig. 2a: the symbolic product T_12*T_23*...*r_nM with syms (sympy),
    /// simplified. Part 2 is Fig. 2b / Fig. 6: the time grid t0:dt:t1, the motion laws,
    /// x1M, y1M, z1M and their plots. Of a model or chain file, or of an exercise file
    /// (its chain with its parameters and motion laws). See docs/export.md.
    Export(ExportArgs),
    /// Print a student's variant of an exercise and its answer key.
    ///
    /// The values drawn for the student (parameters, motion-law values, times), the
    /// chain's parameters and motion laws with them (SI), and the numbers of every
    /// numeric step (r_1M@t, ...). The same id always gives the same variant.
    Variant(VariantArgs),
    /// Grade a class: every answer file against its student's variant.
    ///
    /// Each file's `student` picks the variant. One row per student with the score
    /// (steps correct ÷ steps asked) and each step's status and diagnoses, then the
    /// class summary: per step, how many got it right and how often each diagnosis
    /// occurred. Exit code 0 when every file was graded, 1 when some could not be
    /// (the others are graded), 2 when the exercise cannot be read.
    Grade(GradeArgs),
    /// Run the [[tests]] of exercise files: answers with the verdicts their author
    /// expects. Exit code 0 when all pass, 1 with what differs when one does not, 2
    /// when a file cannot be read.
    Test(TestArgs),
    /// Write a SCORM package of an exercise, for an LMS's SCORM activity (Moodle's).
    ///
    /// The package holds the built page (from --dist), the exercise and an
    /// imsmanifest.xml with one SCO that launches the page on the exercise. Inside
    /// the LMS the page reports the student's score and status and keeps their work
    /// in the LMS. See docs/lms.md.
    Scorm(ScormArgs),
    /// Read a URDF robot description as a chain file of Brát's matrices.
    ///
    /// The chain runs from the base link (default: the root) to the tip link
    /// (default: the only leaf): each joint's origin becomes T_Z1/2/3 and
    /// T_Z6(yaw)·T_Z5(pitch)·T_Z4(roll), its motion T_Z4/5/6(±q) or T_Z1/2/3(±d);
    /// fixed joints fold into the next transform, limits become ranges, mimic joints
    /// expressions. Notes (angles read as multiples of pi/2, ignored visuals) go to
    /// stderr. See docs/chain-format.md.
    Import(ImportArgs),
}

/// The arguments of `import`.
#[derive(Debug, Args)]
pub(crate) struct ImportArgs {
    /// The URDF file.
    #[arg(value_name = "ROBOT.urdf")]
    pub(crate) urdf: PathBuf,
    /// The base link [default: the root link].
    #[arg(long, value_name = "LINK")]
    pub(crate) base: Option<String>,
    /// The tip link [default: the only leaf below the base].
    #[arg(long, value_name = "LINK")]
    pub(crate) tip: Option<String>,
    /// M in the tip link's frame, in metres [default: its origin].
    #[arg(long, value_name = "X,Y,Z", value_parser = point, allow_hyphen_values = true)]
    pub(crate) point: Option<[f64; 3]>,
    /// Write the chain file here [default: stdout].
    #[arg(short, long, value_name = "chain.toml")]
    pub(crate) output: Option<PathBuf>,
}

/// Reads `x,y,z` for clap.
fn point(s: &str) -> Result<[f64; 3], String> {
    let v = numbers(s)?;
    <[f64; 3]>::try_from(v.as_slice()).map_err(|_| format!("'{s}' must be three numbers x,y,z"))
}

/// Reads `a,b,c,...` for clap, refusing NaN and infinities.
fn numbers(s: &str) -> Result<Vec<f64>, String> {
    s.split(',').map(finite).collect()
}

/// Joint values, one per joint (a type of its own: clap reads a `Vec` as many values).
#[derive(Debug, Clone)]
pub(crate) struct Pose(pub(crate) Vec<f64>);

fn pose(s: &str) -> Result<Pose, String> {
    numbers(s).map(Pose)
}

/// The arguments of `test`.
#[derive(Debug, Args)]
pub(crate) struct TestArgs {
    /// The exercise files.
    #[arg(value_name = "EXERCISE.toml", required = true)]
    pub(crate) exercises: Vec<PathBuf>,
}

/// The arguments of `variant`.
#[derive(Debug, Args)]
pub(crate) struct VariantArgs {
    /// The exercise file.
    #[arg(value_name = "EXERCISE.toml")]
    pub(crate) exercise: PathBuf,
    /// The student's id (as in their answer file's `student`, or the LMS's).
    #[arg(long, value_name = "ID")]
    pub(crate) student: String,
    /// How to print it.
    #[arg(long, value_enum, default_value_t = TextOrJson::Text)]
    pub(crate) format: TextOrJson,
}

/// Text or JSON.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub(crate) enum TextOrJson {
    /// Plain text for people.
    Text,
    /// JSON for programs.
    Json,
}

/// The arguments of `grade`.
#[derive(Debug, Args)]
pub(crate) struct GradeArgs {
    /// The exercise file.
    #[arg(value_name = "EXERCISE.toml")]
    pub(crate) exercise: PathBuf,
    /// The students' answer files.
    #[arg(value_name = "ANSWERS.toml", required = true)]
    pub(crate) answers: Vec<PathBuf>,
    /// How to print the grades.
    #[arg(long, value_enum, default_value_t = GradeFormat::Text)]
    pub(crate) format: GradeFormat,
}

/// How `grade` prints.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub(crate) enum GradeFormat {
    /// One block per student, then the class summary.
    Text,
    /// One row per student: score, each step's status and diagnosis kinds.
    Csv,
    /// `{"students": [...], "summary": {...}}`.
    Json,
}

/// Which model to read.
#[derive(Debug, Args)]
pub(crate) struct ModelArg {
    /// A built-in model (see `chainlab models`) or a chain file. It is read as a
    /// file if it contains '/', ends in .toml or names an existing file.
    #[arg(value_name = "MODEL")]
    pub(crate) model: String,
}

#[derive(Debug, Args)]
pub(crate) struct ShowArgs {
    #[command(flatten)]
    pub(crate) model: ModelArg,
    /// A time in seconds; repeat for several times [default: the first time of the
    /// model's grid].
    #[arg(short, long = "t", value_name = "SECONDS", value_parser = finite, allow_negative_numbers = true)]
    pub(crate) t: Vec<f64>,
    /// Joint values q1,q2,... in the joints' units (v and a zero), instead of the
    /// motion laws at a time: the answer key at a pose, as the page's joint sliders.
    #[arg(long, value_name = "Q1,Q2,...", value_parser = pose, allow_hyphen_values = true, conflicts_with = "t")]
    pub(crate) pose: Option<Pose>,
    /// How to print the report.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub(crate) format: Format,
}

/// How `show` prints.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub(crate) enum Format {
    /// Aligned plain text with six decimals.
    Table,
    /// JSON in full precision, for programs.
    Json,
}

#[derive(Debug, Args)]
pub(crate) struct TrajectoryArgs {
    #[command(flatten)]
    pub(crate) model: ModelArg,
    /// Start time in seconds [default: the model's].
    #[arg(long, value_name = "SECONDS", value_parser = finite, allow_negative_numbers = true)]
    pub(crate) t0: Option<f64>,
    /// Time step in seconds, positive [default: the model's].
    #[arg(long, value_name = "SECONDS", value_parser = finite, allow_negative_numbers = true)]
    pub(crate) dt: Option<f64>,
    /// End time in seconds, included when the grid reaches it [default: the model's].
    #[arg(long, value_name = "SECONDS", value_parser = finite, allow_negative_numbers = true)]
    pub(crate) t1: Option<f64>,
    /// Write the CSV to this file instead of stdout.
    #[arg(short, long, value_name = "FILE")]
    pub(crate) output: Option<PathBuf>,
}

/// The arguments of `check`.
#[derive(Debug, Args)]
pub(crate) struct CheckArgs {
    #[command(flatten)]
    pub(crate) model: ModelArg,
    /// The student's answer file (TOML, see docs/answers-format.md).
    #[arg(value_name = "ANSWERS.toml")]
    pub(crate) answers: PathBuf,
    /// How to print the verdicts.
    #[arg(long, value_enum, default_value_t = CheckFormat::Text)]
    pub(crate) format: CheckFormat,
}

/// The arguments of `symbolic`.
#[derive(Debug, Args)]
pub(crate) struct SymbolicArgs {
    #[command(flatten)]
    pub(crate) model: ModelArg,
    /// Only this step (`T_13`, `T_23[2]`, `r_1M`, ...); repeat for several [default: all].
    #[arg(long = "step", value_name = "STEP")]
    pub(crate) steps: Vec<String>,
    /// The paper's expanded product or the simplified form.
    #[arg(long, default_value = Rendering::Expanded.name(), value_parser = rendering_parser())]
    pub(crate) form: Rendering,
    /// How to write it.
    #[arg(long = "as", value_enum, default_value_t = SymbolicOutput::Text)]
    pub(crate) output: SymbolicOutput,
    /// Write the joints with their labels (q1, q2, ... as the paper's MATLAB scripts).
    #[arg(long)]
    pub(crate) labels: bool,
    /// Put the motion laws in: print r_1M, v_1M and a_1M as functions of t.
    #[arg(long)]
    pub(crate) laws: bool,
    /// With --laws, put the parameters' values in too (as the paper's scripts do).
    #[arg(long, requires = "laws")]
    pub(crate) values: bool,
}

/// The arguments of `export`.
#[derive(Debug, Args)]
#[command(group(clap::ArgGroup::new("source").required(true).args(["model", "exercise"])))]
pub(crate) struct ExportArgs {
    /// A built-in model (see `chainlab models`) or a chain file. It is read as a
    /// file if it contains '/', ends in .toml or names an existing file.
    #[arg(value_name = "MODEL")]
    pub(crate) model: Option<String>,
    /// An exercise file instead of a model: its chain, with its parameters and motion
    /// laws.
    #[arg(long, value_name = "FILE.toml")]
    pub(crate) exercise: Option<PathBuf>,
    /// The script's language [default: from the extension of -o, .m or .py].
    #[arg(long, value_enum)]
    pub(crate) format: Option<ExportFormat>,
    /// Write the script to this file instead of stdout.
    #[arg(short, long, value_name = "FILE")]
    pub(crate) output: Option<PathBuf>,
}

/// The arguments of `scorm`.
#[derive(Debug, Args)]
pub(crate) struct ScormArgs {
    /// An exercise file, or the name of a shipped exercise (rr-paper, rtt-paper, ...).
    #[arg(value_name = "EXERCISE")]
    pub(crate) exercise: String,
    /// The SCORM edition the LMS expects.
    #[arg(long, value_enum, default_value_t = ScormEdition::V1_2)]
    pub(crate) version: ScormEdition,
    /// The built page to put in the package: the folder `trunk build --release &&
    /// node scripts/postbuild.mjs dist` writes.
    #[arg(long, value_name = "DIR", default_value = "dist")]
    pub(crate) dist: PathBuf,
    /// The package to write (a .zip).
    #[arg(short, long, value_name = "PACKAGE.zip")]
    pub(crate) output: PathBuf,
}

/// The edition `scorm` writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub(crate) enum ScormEdition {
    /// SCORM 1.2 (what most LMSs play best; 4,096 characters of saved work).
    #[value(name = "1.2")]
    V1_2,
    /// SCORM 2004 4th Edition (64,000 characters of saved work).
    #[value(name = "2004")]
    V2004,
}

/// The language of `export`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub(crate) enum ExportFormat {
    /// A MATLAB/Octave m-file (Symbolic Math Toolbox or Octave's symbolic package
    /// for part 1).
    Matlab,
    /// A Python 3 script (numpy; sympy for part 1; matplotlib for the plots, if
    /// installed).
    Python,
}

/// The values of `symbolic --form`: each [`Rendering`] with its help line.
fn rendering_parser() -> impl clap::builder::TypedValueParser<Value = Rendering> {
    use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
    let values = Rendering::ALL.map(|r| {
        PossibleValue::new(r.name()).help(match r {
            Rendering::Expanded => {
                "The naive product, as the paper and MATLAB's syms multiply out (Fig. 3)"
            }
            Rendering::Simplified => "Angle sums folded, common factors pulled out",
        })
    });
    PossibleValuesParser::new(values)
        .try_map(|name: String| Rendering::from_name(&name).ok_or(format!("no form {name}")))
}

/// How `symbolic` writes each step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub(crate) enum SymbolicOutput {
    /// As MATLAB echoes a symbolic matrix: `T_13 =` and one row per line.
    Text,
    /// LaTeX (bmatrix).
    Latex,
    /// MATLAB text to paste: `[a, b; c, d]`.
    Matlab,
    /// Presentation MathML.
    Mathml,
}

/// How `check` prints.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub(crate) enum CheckFormat {
    /// One block per answer, every entry marked ✓, ✗ or ?.
    Text,
    /// The same data as JSON, for programs.
    Json,
}

/// Reads a number for clap, refusing NaN and infinities.
fn finite(s: &str) -> Result<f64, String> {
    let x: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("'{s}' is not a number"))?;
    if x.is_finite() {
        Ok(x)
    } else {
        Err(format!("'{s}' is not a finite number"))
    }
}
