//! `chainlab`: the command-line tool for teachers. It lists the built-in models, prints
//! every matrix of a chain at given times (the answer key of an exercise), writes
//! sampled trajectories as CSV and checks students' answer files. See `docs/cli.md`.
//!
//! Results go to stdout, errors to stderr as `chainlab: <message>`. Exit codes: 0 on
//! success, 2 for usage errors and unreadable or invalid input, 1 when a result is not a
//! finite number or the output cannot be written, and for `check` when an answer is
//! wrong or unreadable.
//!
//! clap is a native-only dependency: on wasm32 this binary is an empty `main`.

#![warn(clippy::unwrap_used, clippy::expect_used)]

#[cfg(not(target_arch = "wasm32"))]
mod cli {
    use std::fs::{self, File};
    use std::io::{self, BufWriter, Write};
    use std::path::{Path, PathBuf};
    use std::process::ExitCode;

    use chainlab::check::AnswerFile;
    use chainlab::kinematics::{Chain, TimeGrid};
    use chainlab::model::{self, BUILTIN};
    use chainlab::report::{self, Report};
    use chainlab::symbolic::{CheckOptions, Rendering, SymbolicChain};
    use clap::{Args, Parser, Subcommand, ValueEnum};

    /// Kinematics of open kinematic chains by Brát's matrix method (Hroncová 2018).
    ///
    /// Prints every matrix of a chain at chosen times, for answer keys, samples the
    /// point M on a time grid as CSV, and checks students' answer files against the
    /// exact matrices. All values are in SI units (m, rad, s).
    #[derive(Debug, Parser)]
    #[command(name = "chainlab", version)]
    struct Cli {
        #[command(subcommand)]
        command: Command,
    }

    /// The subcommands. Each takes its own argument struct; the model argument and the
    /// loading, error and output helpers below are shared between them.
    #[derive(Debug, Subcommand)]
    enum Command {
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
    struct ImportArgs {
        /// The URDF file.
        #[arg(value_name = "ROBOT.urdf")]
        urdf: PathBuf,
        /// The base link [default: the root link].
        #[arg(long, value_name = "LINK")]
        base: Option<String>,
        /// The tip link [default: the only leaf below the base].
        #[arg(long, value_name = "LINK")]
        tip: Option<String>,
        /// M in the tip link's frame, in metres [default: its origin].
        #[arg(long, value_name = "X,Y,Z", value_parser = point, allow_hyphen_values = true)]
        point: Option<[f64; 3]>,
        /// Write the chain file here [default: stdout].
        #[arg(short, long, value_name = "chain.toml")]
        output: Option<PathBuf>,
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
    struct Pose(Vec<f64>);

    fn pose(s: &str) -> Result<Pose, String> {
        numbers(s).map(Pose)
    }

    /// The arguments of `test`.
    #[derive(Debug, Args)]
    struct TestArgs {
        /// The exercise files.
        #[arg(value_name = "EXERCISE.toml", required = true)]
        exercises: Vec<PathBuf>,
    }

    /// The arguments of `variant`.
    #[derive(Debug, Args)]
    struct VariantArgs {
        /// The exercise file.
        #[arg(value_name = "EXERCISE.toml")]
        exercise: PathBuf,
        /// The student's id (as in their answer file's `student`, or the LMS's).
        #[arg(long, value_name = "ID")]
        student: String,
        /// How to print it.
        #[arg(long, value_enum, default_value_t = TextOrJson::Text)]
        format: TextOrJson,
    }

    /// Text or JSON.
    #[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
    enum TextOrJson {
        /// Plain text for people.
        Text,
        /// JSON for programs.
        Json,
    }

    /// The arguments of `grade`.
    #[derive(Debug, Args)]
    struct GradeArgs {
        /// The exercise file.
        #[arg(value_name = "EXERCISE.toml")]
        exercise: PathBuf,
        /// The students' answer files.
        #[arg(value_name = "ANSWERS.toml", required = true)]
        answers: Vec<PathBuf>,
        /// How to print the grades.
        #[arg(long, value_enum, default_value_t = GradeFormat::Text)]
        format: GradeFormat,
    }

    /// How `grade` prints.
    #[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
    enum GradeFormat {
        /// One block per student, then the class summary.
        Text,
        /// One row per student: score, each step's status and diagnosis kinds.
        Csv,
        /// `{"students": [...], "summary": {...}}`.
        Json,
    }

    /// Which model to read.
    #[derive(Debug, Args)]
    struct ModelArg {
        /// A built-in model (see `chainlab models`) or a chain file. It is read as a
        /// file if it contains '/', ends in .toml or names an existing file.
        #[arg(value_name = "MODEL")]
        model: String,
    }

    #[derive(Debug, Args)]
    struct ShowArgs {
        #[command(flatten)]
        model: ModelArg,
        /// A time in seconds; repeat for several times [default: the first time of the
        /// model's grid].
        #[arg(short, long = "t", value_name = "SECONDS", value_parser = finite, allow_negative_numbers = true)]
        t: Vec<f64>,
        /// Joint values q1,q2,... in the joints' units (v and a zero), instead of the
        /// motion laws at a time: the answer key at a pose, as the page's joint sliders.
        #[arg(long, value_name = "Q1,Q2,...", value_parser = pose, allow_hyphen_values = true, conflicts_with = "t")]
        pose: Option<Pose>,
        /// How to print the report.
        #[arg(long, value_enum, default_value_t = Format::Table)]
        format: Format,
    }

    /// How `show` prints.
    #[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
    enum Format {
        /// Aligned plain text with six decimals.
        Table,
        /// JSON in full precision, for programs.
        Json,
    }

    #[derive(Debug, Args)]
    struct TrajectoryArgs {
        #[command(flatten)]
        model: ModelArg,
        /// Start time in seconds [default: the model's].
        #[arg(long, value_name = "SECONDS", value_parser = finite, allow_negative_numbers = true)]
        t0: Option<f64>,
        /// Time step in seconds, positive [default: the model's].
        #[arg(long, value_name = "SECONDS", value_parser = finite, allow_negative_numbers = true)]
        dt: Option<f64>,
        /// End time in seconds, included when the grid reaches it [default: the model's].
        #[arg(long, value_name = "SECONDS", value_parser = finite, allow_negative_numbers = true)]
        t1: Option<f64>,
        /// Write the CSV to this file instead of stdout.
        #[arg(short, long, value_name = "FILE")]
        output: Option<PathBuf>,
    }

    /// The arguments of `check`.
    #[derive(Debug, Args)]
    struct CheckArgs {
        #[command(flatten)]
        model: ModelArg,
        /// The student's answer file (TOML, see docs/answers-format.md).
        #[arg(value_name = "ANSWERS.toml")]
        answers: PathBuf,
        /// How to print the verdicts.
        #[arg(long, value_enum, default_value_t = CheckFormat::Text)]
        format: CheckFormat,
    }

    /// The arguments of `symbolic`.
    #[derive(Debug, Args)]
    struct SymbolicArgs {
        #[command(flatten)]
        model: ModelArg,
        /// Only this step (`T_13`, `T_23[2]`, `r_1M`, ...); repeat for several [default: all].
        #[arg(long = "step", value_name = "STEP")]
        steps: Vec<String>,
        /// The paper's expanded product or the simplified form.
        #[arg(long, default_value = Rendering::Expanded.name(), value_parser = rendering_parser())]
        form: Rendering,
        /// How to write it.
        #[arg(long = "as", value_enum, default_value_t = SymbolicOutput::Text)]
        output: SymbolicOutput,
        /// Write the joints with their labels (q1, q2, ... as the paper's MATLAB scripts).
        #[arg(long)]
        labels: bool,
        /// Put the motion laws in: print r_1M, v_1M and a_1M as functions of t.
        #[arg(long)]
        laws: bool,
        /// With --laws, put the parameters' values in too (as the paper's scripts do).
        #[arg(long, requires = "laws")]
        values: bool,
    }

    /// The arguments of `export`.
    #[derive(Debug, Args)]
    #[command(group(clap::ArgGroup::new("source").required(true).args(["model", "exercise"])))]
    struct ExportArgs {
        /// A built-in model (see `chainlab models`) or a chain file. It is read as a
        /// file if it contains '/', ends in .toml or names an existing file.
        #[arg(value_name = "MODEL")]
        model: Option<String>,
        /// An exercise file instead of a model: its chain, with its parameters and motion
        /// laws.
        #[arg(long, value_name = "FILE.toml")]
        exercise: Option<PathBuf>,
        /// The script's language [default: from the extension of -o, .m or .py].
        #[arg(long, value_enum)]
        format: Option<ExportFormat>,
        /// Write the script to this file instead of stdout.
        #[arg(short, long, value_name = "FILE")]
        output: Option<PathBuf>,
    }

    /// The arguments of `scorm`.
    #[derive(Debug, Args)]
    struct ScormArgs {
        /// An exercise file, or the name of a shipped exercise (rr-paper, rtt-paper, ...).
        #[arg(value_name = "EXERCISE")]
        exercise: String,
        /// The SCORM edition the LMS expects.
        #[arg(long, value_enum, default_value_t = ScormEdition::V1_2)]
        version: ScormEdition,
        /// The built page to put in the package: the folder `trunk build --release &&
        /// node scripts/postbuild.mjs dist` writes.
        #[arg(long, value_name = "DIR", default_value = "dist")]
        dist: PathBuf,
        /// The package to write (a .zip).
        #[arg(short, long, value_name = "PACKAGE.zip")]
        output: PathBuf,
    }

    /// The edition `scorm` writes.
    #[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
    enum ScormEdition {
        /// SCORM 1.2 (what most LMSs play best; 4,096 characters of saved work).
        #[value(name = "1.2")]
        V1_2,
        /// SCORM 2004 4th Edition (64,000 characters of saved work).
        #[value(name = "2004")]
        V2004,
    }

    /// The language of `export`.
    #[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
    enum ExportFormat {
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
    enum SymbolicOutput {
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
    enum CheckFormat {
        /// One block per answer, every entry marked ✓, ✗ or ?.
        Text,
        /// The same data as JSON, for programs.
        Json,
    }

    /// Why a command failed; decides the exit code.
    #[derive(Debug)]
    enum Failure {
        /// An unknown model, an unreadable or invalid file, a bad time grid: exit 2.
        Input(String),
        /// A result is NaN or infinite: exit 1.
        Evaluation(String),
        /// The output cannot be written: exit 1.
        Output(String),
    }

    impl Failure {
        fn code(&self) -> u8 {
            match self {
                Self::Input(_) => 2,
                Self::Evaluation(_) | Self::Output(_) => 1,
            }
        }

        fn message(&self) -> &str {
            match self {
                Self::Input(m) | Self::Evaluation(m) | Self::Output(m) => m,
            }
        }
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

    fn looks_like_path(model: &str) -> bool {
        model.contains('/')
            || model.contains(std::path::MAIN_SEPARATOR)
            || model.ends_with(".toml")
            || Path::new(model).is_file()
    }

    /// Loads a built-in model by name or a chain file by path.
    fn load_model(arg: &ModelArg) -> Result<Chain, Failure> {
        let name = arg.model.as_str();
        if looks_like_path(name) {
            let text = fs::read_to_string(name)
                .map_err(|e| Failure::Input(format!("{name}: cannot read the file: {e}")))?;
            model::load(&text).map_err(|e| Failure::Input(format!("{name}: {e}")))
        } else {
            model::load_builtin(name).map_err(|e| {
                if e.line == 0 {
                    Failure::Input(format!("{e}; to read a chain file, give its path"))
                } else {
                    Failure::Input(format!("built-in model {name}: {e}"))
                }
            })
        }
    }

    /// Writes `bytes` to stdout. A closed pipe (`chainlab ... | head`) is not an error.
    fn write_stdout(bytes: &[u8]) -> Result<(), Failure> {
        let mut out = io::stdout().lock();
        match out.write_all(bytes).and_then(|()| out.flush()) {
            Err(e) if e.kind() != io::ErrorKind::BrokenPipe => {
                Err(Failure::Output(format!("cannot write to stdout: {e}")))
            }
            _ => Ok(()),
        }
    }

    fn models() -> Result<(), Failure> {
        let width = BUILTIN.iter().map(|b| b.name.len()).max().unwrap_or(0);
        let mut text = String::new();
        for b in BUILTIN {
            let spec = model::parse_spec(b.source)
                .map_err(|e| Failure::Input(format!("built-in model {}: {e}", b.name)))?;
            text.push_str(format!("{:<width$}  {}", b.name, spec.title).trim_end());
            text.push('\n');
        }
        write_stdout(text.as_bytes())
    }

    /// What the symbolic engine reads differently from what is written: a constant angle
    /// within 1e-8 of a multiple of π/2 is that multiple (`1.570796325` is pi/2).
    fn snapped_notes(chain: &Chain) -> String {
        let Ok(sym) = SymbolicChain::new(chain) else {
            return String::new();
        };
        let mut out = String::new();
        for (place, snap) in sym.snapped() {
            out.push_str(&format!(
                "note: {}: the angle {} is read as {} (within {:e} of it)\n",
                place.describe(chainlab::i18n::english()),
                snap.written,
                snap.read_as(),
                chainlab::symbolic::SNAP_TOLERANCE
            ));
        }
        out
    }

    /// The chain held at `pose` (each joint constant at its value, in its unit).
    fn at_pose(chain: &Chain, pose: &[f64], model: &str) -> Result<Chain, Failure> {
        use chainlab::kinematics::MotionLaw;
        let joints = chain.joints();
        if pose.len() != joints.len() {
            let names: Vec<&str> = joints.iter().map(|j| j.name.as_str()).collect();
            return Err(Failure::Input(format!(
                "{model} has {} joints ({}): --pose gives {} values",
                joints.len(),
                names.join(", "),
                pose.len()
            )));
        }
        let mut spec = chain.spec().clone();
        for (joint, &value) in spec.joints.iter_mut().zip(pose) {
            joint.motion = MotionLaw::Constant {
                q0: joint.unit.to_si(value),
            };
        }
        Chain::new(spec).map_err(|e| Failure::Input(format!("{model}: {e}")))
    }

    fn show(args: &ShowArgs) -> Result<(), Failure> {
        let chain = load_model(&args.model)?;
        let chain = match &args.pose {
            Some(Pose(pose)) => at_pose(&chain, pose, &args.model.model)?,
            None => chain,
        };
        let times = if args.t.is_empty() {
            vec![chain.grid().time(0)]
        } else {
            args.t.clone()
        };
        let report = Report::new(&chain, &times)
            .map_err(|e| Failure::Evaluation(format!("{}: {e}", args.model.model)))?;
        let notes = snapped_notes(&chain);
        let text = match args.format {
            Format::Table => format!("{}{notes}", report.to_table()),
            Format::Json => {
                report_error(&notes);
                let mut json = serde_json::to_string_pretty(&report).map_err(|e| {
                    Failure::Output(format!("cannot write the report as JSON: {e}"))
                })?;
                json.push('\n');
                json
            }
        };
        write_stdout(text.as_bytes())
    }

    fn import(args: &ImportArgs) -> Result<(), Failure> {
        use chainlab::model::urdf::{import_urdf, UrdfOptions, MAX_URDF_BYTES};
        let shown = args.urdf.display();
        // Refuse a huge file before reading it all.
        if let Ok(meta) = fs::metadata(&args.urdf) {
            if meta.len() > MAX_URDF_BYTES as u64 {
                return Err(Failure::Input(format!(
                    "{shown}: the file is {:.1} MB: a URDF file may be at most 1 MB",
                    meta.len() as f64 / 1e6
                )));
            }
        }
        let text = fs::read_to_string(&args.urdf)
            .map_err(|e| Failure::Input(format!("{shown}: cannot read the file: {e}")))?;
        let options = UrdfOptions {
            base: args.base.clone(),
            tip: args.tip.clone(),
            point: args.point,
        };
        let imported =
            import_urdf(&text, &options).map_err(|e| Failure::Input(format!("{shown}: {e}")))?;
        let notes: String = imported
            .notes
            .iter()
            .map(|n| format!("chainlab: note: {n}\n"))
            .collect();
        report_error(&notes);
        write_output(args.output.as_deref(), &imported.toml)
    }

    fn trajectory(args: &TrajectoryArgs) -> Result<(), Failure> {
        let chain = load_model(&args.model)?;
        let (t0, dt, t1) = chain.grid().bounds();
        let grid = TimeGrid::new(
            args.t0.unwrap_or(t0),
            args.dt.unwrap_or(dt),
            args.t1.unwrap_or(t1),
        )
        .map_err(|e| Failure::Input(format!("bad time grid: {e}")))?;
        // Sample first: on failure no file is created or overwritten.
        let trajectory = chain
            .sample(&grid)
            .map_err(|e| Failure::Evaluation(format!("{}: {e}", args.model.model)))?;
        match &args.output {
            Some(path) => {
                let shown = path.display();
                let file = File::create(path).map_err(|e| {
                    Failure::Output(format!("{shown}: cannot create the file: {e}"))
                })?;
                let mut out = BufWriter::new(file);
                report::write_trajectory_csv(&mut out, &chain, &trajectory)
                    .and_then(|()| out.flush())
                    .map_err(|e| Failure::Output(format!("{shown}: cannot write the file: {e}")))
            }
            None => {
                let mut out = BufWriter::new(io::stdout().lock());
                match report::write_trajectory_csv(&mut out, &chain, &trajectory)
                    .and_then(|()| out.flush())
                {
                    Err(e) if e.kind() != io::ErrorKind::BrokenPipe => {
                        Err(Failure::Output(format!("cannot write to stdout: {e}")))
                    }
                    _ => Ok(()),
                }
            }
        }
    }

    /// Checks an answer file; `Ok(true)` when every entry of every answer is correct.
    fn check(args: &CheckArgs) -> Result<bool, Failure> {
        let chain = load_model(&args.model)?;
        let symbolic = SymbolicChain::new(&chain).map_err(|e| {
            Failure::Input(format!(
                "{}: the exact matrices cannot be computed, so answers cannot be checked: {e}",
                args.model.model
            ))
        })?;
        let shown = args.answers.display();
        let text = fs::read_to_string(&args.answers)
            .map_err(|e| Failure::Input(format!("{shown}: cannot read the file: {e}")))?;
        let file = AnswerFile::parse(&text, &chain)
            .map_err(|e| Failure::Input(format!("{shown}: {e}")))?;
        let result = file.check(&chain, &symbolic, &CheckOptions::default());
        let model = chain.spec().name.as_str();
        let out = match args.format {
            CheckFormat::Text => result.to_text(model),
            CheckFormat::Json => {
                let mut json =
                    serde_json::to_string_pretty(&result.to_json(model)).map_err(|e| {
                        Failure::Output(format!("cannot write the verdicts as JSON: {e}"))
                    })?;
                json.push('\n');
                json
            }
        };
        write_stdout(out.as_bytes())?;
        Ok(result.all_correct())
    }

    /// Writes `text` to `path` (created or overwritten), or to stdout.
    fn write_output(path: Option<&Path>, text: &str) -> Result<(), Failure> {
        match path {
            Some(path) => fs::write(path, text).map_err(|e| {
                Failure::Output(format!("{}: cannot write the file: {e}", path.display()))
            }),
            None => write_stdout(text.as_bytes()),
        }
    }

    fn export(args: &ExportArgs) -> Result<(), Failure> {
        use chainlab::export::{exercise_script, script, Format};
        let format = match (args.format, &args.output) {
            (Some(ExportFormat::Matlab), _) => Format::Matlab,
            (Some(ExportFormat::Python), _) => Format::Python,
            (None, Some(path)) => Format::from_path(&path.to_string_lossy()).ok_or_else(|| {
                Failure::Input(format!(
                    "{}: cannot tell the language from the extension (.m or .py): give --format matlab or --format python",
                    path.display()
                ))
            })?,
            (None, None) => {
                return Err(Failure::Input(
                    "give --format matlab or --format python (or -o FILE.m, -o FILE.py)".into(),
                ))
            }
        };
        let text = match (&args.exercise, &args.model) {
            (Some(path), _) => {
                let shown = path.display();
                let text = fs::read_to_string(path)
                    .map_err(|e| Failure::Input(format!("{shown}: cannot read the file: {e}")))?;
                let exercise = chainlab::exercise::load(&text)
                    .map_err(|e| Failure::Input(format!("{shown}: {e}")))?;
                exercise_script(&exercise, format)
            }
            (None, Some(model)) => {
                let chain = load_model(&ModelArg {
                    model: model.clone(),
                })?;
                script(&chain, format)
            }
            (None, None) => return Err(Failure::Input("give a MODEL or --exercise FILE".into())),
        };
        write_output(args.output.as_deref(), &text)
    }

    /// How to build the page `scorm` packages, for its errors.
    const BUILD_PAGE: &str =
        "build it with `trunk build --release && node scripts/postbuild.mjs dist` in Chainlab's folder, or give --dist DIR";

    /// Every file under `dir` as (path relative to `dir` with '/', bytes), sorted; hidden
    /// files (`.name`) left out.
    fn read_tree(dir: &Path) -> Result<Vec<(String, Vec<u8>)>, Failure> {
        fn walk(dir: &Path, prefix: &str, out: &mut Vec<(String, Vec<u8>)>) -> Result<(), Failure> {
            let cannot = |e: io::Error| {
                Failure::Input(format!("{}: cannot read the folder: {e}", dir.display()))
            };
            let mut entries: Vec<_> = fs::read_dir(dir)
                .map_err(cannot)?
                .collect::<Result<_, _>>()
                .map_err(cannot)?;
            entries.sort_by_key(fs::DirEntry::file_name);
            for entry in entries {
                let Some(name) = entry.file_name().to_str().map(str::to_string) else {
                    return Err(Failure::Input(format!(
                        "{}: a file's name is not UTF-8",
                        dir.display()
                    )));
                };
                if name.starts_with('.') {
                    continue;
                }
                let path = entry.path();
                let relative = format!("{prefix}{name}");
                if path.is_dir() {
                    walk(&path, &format!("{relative}/"), out)?;
                } else {
                    let bytes = fs::read(&path).map_err(|e| {
                        Failure::Input(format!("{}: cannot read the file: {e}", path.display()))
                    })?;
                    out.push((relative, bytes));
                }
            }
            Ok(())
        }
        let mut out = Vec::new();
        walk(dir, "", &mut out)?;
        Ok(out)
    }

    fn scorm(args: &ScormArgs) -> Result<(), Failure> {
        use chainlab::export::{package, ScormError, ScormVersion, LAUNCH_PAGE};
        let name = args.exercise.as_str();
        let (exercise, text) = if looks_like_path(name) {
            let text = fs::read_to_string(name)
                .map_err(|e| Failure::Input(format!("{name}: cannot read the file: {e}")))?;
            let exercise = chainlab::exercise::load(&text)
                .map_err(|e| Failure::Input(format!("{name}: {e}")))?;
            warn_unseeded(Path::new(name), &exercise);
            (exercise, text)
        } else {
            let Some(shipped) = chainlab::exercise::builtin_exercise(name) else {
                let known: Vec<&str> = chainlab::exercise::EXERCISES
                    .iter()
                    .map(|e| e.name)
                    .collect();
                return Err(Failure::Input(format!(
                    "there is no shipped exercise '{name}' (they are: {}); to package an exercise file, give its path",
                    known.join(", ")
                )));
            };
            let exercise = chainlab::exercise::load(shipped.source)
                .map_err(|e| Failure::Input(format!("shipped exercise {name}: {e}")))?;
            (exercise, shipped.source.to_string())
        };
        let dist = args.dist.display();
        if !args.dist.is_dir() {
            return Err(Failure::Input(format!(
                "{dist}: there is no built page here (no such folder): {BUILD_PAGE}"
            )));
        }
        if !args.dist.join(LAUNCH_PAGE).is_file() {
            return Err(Failure::Input(format!(
                "{dist}: there is no built page here (no {LAUNCH_PAGE}): {BUILD_PAGE}"
            )));
        }
        let site = read_tree(&args.dist)?;
        let version = match args.version {
            ScormEdition::V1_2 => ScormVersion::Scorm12,
            ScormEdition::V2004 => ScormVersion::Scorm2004,
        };
        let bytes = package(&exercise, &text, version, &site).map_err(|e| match e {
            ScormError::NoLaunchPage => Failure::Input(format!(
                "{dist}: there is no built page here (no {LAUNCH_PAGE}): {BUILD_PAGE}"
            )),
            e => Failure::Input(format!("{dist}: {e}")),
        })?;
        fs::write(&args.output, bytes).map_err(|e| {
            Failure::Output(format!(
                "{}: cannot write the file: {e}",
                args.output.display()
            ))
        })
    }

    /// Writes to stderr, ignoring a failure (there is nowhere left to report it).
    fn symbolic(args: &SymbolicArgs) -> Result<(), Failure> {
        use chainlab::steps::{find, steps};
        use chainlab::symbolic::Naming;
        use chainlab::symbolic::SymbolicSteps;
        let chain = load_model(&args.model)?;
        let chosen = if args.steps.is_empty() {
            steps(&chain)
        } else {
            let mut chosen = Vec::new();
            for name in &args.steps {
                let Some(step) = find(&chain, name) else {
                    let all: Vec<String> = steps(&chain).into_iter().map(|s| s.name).collect();
                    return Err(Failure::Input(format!(
                        "{} has no step '{name}' (its steps: {})",
                        args.model.model,
                        all.join(", ")
                    )));
                };
                chosen.push(step);
            }
            chosen
        };
        let sym = SymbolicSteps::new(&chain)
            .map_err(|e| Failure::Evaluation(format!("{}: {e}", args.model.model)))?;
        let naming = if args.labels {
            Naming::labels(&chain)
        } else {
            Naming::names()
        };
        let rendering = args.form;
        let notes = snapped_notes(&chain);
        let mut out = String::new();
        if matches!(args.output, SymbolicOutput::Text) {
            out.push_str(&notes);
        } else {
            // LaTeX, MathML and MATLAB text are pasted as they are: the note goes aside.
            report_error(&notes);
        }
        if args.laws {
            use chainlab::steps::StepKind;
            for step in &chosen {
                let v = match step.kind {
                    StepKind::Position => sym.symbolic().r_1m(),
                    StepKind::Velocity => sym.symbolic().v_1m(),
                    StepKind::Acceleration => sym.symbolic().a_1m(),
                    _ => continue,
                };
                out.push_str(&format!("{}(t) =\n", step.name));
                for entry in v.entries() {
                    let line = chainlab::symbolic::in_time(entry, &chain, args.values)
                        .map_or_else(|e| format!("({e})"), |f| f.text);
                    out.push_str(&line);
                    out.push('\n');
                }
                out.push('\n');
            }
            return write_stdout(out.as_bytes());
        }
        for step in &chosen {
            let text = match args.output {
                SymbolicOutput::Text => sym.display(step, rendering, &naming),
                other => sym.show(step, rendering, &naming).map(|s| {
                    let body = match other {
                        SymbolicOutput::Latex => s.latex,
                        SymbolicOutput::Mathml => s.mathml,
                        _ => s.matlab,
                    };
                    format!("% {}\n{body}\n", step.title)
                }),
            };
            if let Some(text) = text {
                out.push_str(&text);
                out.push('\n');
            }
        }
        write_stdout(out.as_bytes())
    }

    /// Reads and loads an exercise file.
    fn load_exercise(path: &Path) -> Result<chainlab::exercise::ExerciseFile, Failure> {
        let shown = path.display();
        let text = fs::read_to_string(path)
            .map_err(|e| Failure::Input(format!("{shown}: cannot read the file: {e}")))?;
        chainlab::exercise::load(&text).map_err(|e| Failure::Input(format!("{shown}: {e}")))
    }

    /// Says on stderr when `exercise` varies without a `seed` (its students' numbers
    /// would change with any edit of the file); the command goes on.
    fn warn_unseeded(path: &Path, exercise: &chainlab::exercise::ExerciseFile) {
        if let Some(warning) = exercise.variants().unseeded_warning() {
            report_error(&format!(
                "chainlab: warning: {}: {warning}\n",
                path.display()
            ));
        }
    }

    fn json_text(value: &serde_json::Value) -> Result<String, Failure> {
        let mut json = serde_json::to_string_pretty(value)
            .map_err(|e| Failure::Output(format!("cannot write JSON: {e}")))?;
        json.push('\n');
        Ok(json)
    }

    fn variant(args: &VariantArgs) -> Result<(), Failure> {
        use chainlab::exercise::grade::variant_json;
        let exercise = load_exercise(&args.exercise)?;
        warn_unseeded(&args.exercise, &exercise);
        let v = exercise
            .for_student(&args.student)
            .map_err(|e| Failure::Input(format!("{}: {e}", args.exercise.display())))?;
        let json = variant_json(&v).map_err(Failure::Evaluation)?;
        let out = match args.format {
            TextOrJson::Json => json_text(&json)?,
            TextOrJson::Text => {
                let mut out = format!(
                    "{}: the variant of {} (seed {:016x})\n",
                    exercise.title(),
                    v.student,
                    v.seed
                );
                if v.values.is_empty() {
                    out.push_str(
                        "\nThe exercise has no [variants]: every student has its numbers.\n",
                    );
                } else {
                    out.push_str("\nValues (SI):\n");
                    for (field, x) in &v.values {
                        out.push_str(&format!("  {field} = {x}\n"));
                    }
                }
                let key = chainlab::exercise::grade::answer_key(&v.exercise)
                    .map_err(Failure::Evaluation)?;
                if !key.is_empty() {
                    out.push_str("\nAnswer key:\n");
                    for (step, values) in key {
                        out.push_str(&format!("  {} (t = {} s):", step.name(), step.time));
                        if values.len() == 16 {
                            for row in values.chunks(4) {
                                let r: Vec<String> =
                                    row.iter().map(|x| format!("{x:.6}")).collect();
                                out.push_str(&format!("\n    [{}]", r.join(", ")));
                            }
                            out.push('\n');
                        } else {
                            let r: Vec<String> = values.iter().map(|x| format!("{x:.6}")).collect();
                            out.push_str(&format!(" [{}]\n", r.join(", ")));
                        }
                    }
                }
                out
            }
        };
        write_stdout(out.as_bytes())
    }

    /// Grades answer files; `Ok(false)` when some file could not be graded.
    fn grade(args: &GradeArgs) -> Result<bool, Failure> {
        let exercise = load_exercise(&args.exercise)?;
        warn_unseeded(&args.exercise, &exercise);
        let mut files = Vec::with_capacity(args.answers.len());
        let mut unread = Vec::new();
        for path in &args.answers {
            let name = path.display().to_string();
            match fs::read_to_string(path) {
                Ok(text) => files.push((name, text)),
                Err(e) => unread.push(chainlab::exercise::grade::FileProblem {
                    file: name,
                    message: format!("cannot read the file: {e}"),
                }),
            }
        }
        let mut class = chainlab::exercise::grade::grade_class(&exercise, &files).map_err(|e| {
            Failure::Input(format!(
                "{}: the exact matrices cannot be computed, so answers cannot be graded: {e}",
                args.exercise.display()
            ))
        })?;
        class.problems.splice(0..0, unread);
        let out = match args.format {
            GradeFormat::Text => class.to_text(exercise.title()),
            GradeFormat::Csv => class.to_csv(),
            GradeFormat::Json => json_text(&class.to_json())?,
        };
        write_stdout(out.as_bytes())?;
        let mut messages = String::new();
        for p in &class.problems {
            messages.push_str(&format!("chainlab: {}: {}\n", p.file, p.message));
        }
        for (student, files) in &class.repeated {
            messages.push_str(&format!(
                "chainlab: student {student} is in {} files: {}\n",
                files.len(),
                files.join(", ")
            ));
        }
        report_error(&messages);
        Ok(class.problems.is_empty())
    }

    /// Runs exercises' [[tests]]; `Ok(false)` when one differs.
    fn test(args: &TestArgs) -> Result<bool, Failure> {
        let mut out = String::new();
        let mut all = true;
        let (mut passed, mut failed) = (0, 0);
        for path in &args.exercises {
            let shown = path.display();
            let exercise = load_exercise(path)?;
            warn_unseeded(path, &exercise);
            let outcomes = chainlab::exercise::grade::run_tests(&exercise)
                .map_err(|e| Failure::Input(format!("{shown}: {e}")))?;
            if outcomes.is_empty() {
                out.push_str(&format!("{shown}: no [[tests]]\n"));
                all = false;
                failed += 1;
                continue;
            }
            for o in outcomes {
                if o.passed() {
                    passed += 1;
                    out.push_str(&format!("ok     {shown}: {} (line {})\n", o.name, o.line));
                } else {
                    failed += 1;
                    all = false;
                    out.push_str(&format!("FAILED {shown}: {} (line {})\n", o.name, o.line));
                    for d in o.differences {
                        out.push_str(&format!("         {d}\n"));
                    }
                }
            }
        }
        out.push_str(&format!("\n{passed} passed, {failed} failed\n"));
        write_stdout(out.as_bytes())?;
        Ok(all)
    }

    fn report_error(text: &str) {
        let _ = io::stderr().lock().write_all(text.as_bytes());
    }

    /// Parses the arguments, runs the subcommand and returns the exit code.
    pub fn run() -> ExitCode {
        let cli = match Cli::try_parse() {
            Ok(cli) => cli,
            Err(e) => {
                if !e.use_stderr() {
                    // --help, --version
                    let _ = e.print();
                    return ExitCode::SUCCESS;
                }
                let text = e.render().to_string();
                match text.strip_prefix("error: ") {
                    Some(rest) => report_error(&format!("chainlab: {rest}")),
                    None => report_error(&text),
                }
                return ExitCode::from(2);
            }
        };
        let result = match &cli.command {
            Command::Models => models().map(|()| true),
            Command::Show(args) => show(args).map(|()| true),
            Command::Trajectory(args) => trajectory(args).map(|()| true),
            Command::Check(args) => check(args),
            Command::Symbolic(args) => symbolic(args).map(|()| true),
            Command::Export(args) => export(args).map(|()| true),
            Command::Variant(args) => variant(args).map(|()| true),
            Command::Grade(args) => grade(args),
            Command::Test(args) => test(args),
            Command::Scorm(args) => scorm(args).map(|()| true),
            Command::Import(args) => import(args).map(|()| true),
        };
        match result {
            Ok(true) => ExitCode::SUCCESS,
            // Some answer is wrong or unreadable: the report says which.
            Ok(false) => ExitCode::from(1),
            Err(failure) => {
                report_error(&format!("chainlab: {}\n", failure.message()));
                ExitCode::from(failure.code())
            }
        }
    }
}

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    cli::run()
}

#[cfg(target_arch = "wasm32")]
fn main() {}
