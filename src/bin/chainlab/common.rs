//! What the subcommands share: why a command failed (its exit code), reading a model or
//! an exercise file, and writing to stdout, a file or stderr.

use std::fs;
use std::io::{self, Write};
use std::path::Path;

use chainlab::kinematics::Chain;
use chainlab::model;

use crate::args::ModelArg;

/// Why a command failed; decides the exit code.
#[derive(Debug)]
pub(crate) enum Failure {
    /// An unknown model, an unreadable or invalid file, a bad time grid: exit 2.
    Input(String),
    /// A result is NaN or infinite: exit 1.
    Evaluation(String),
    /// The output cannot be written: exit 1.
    Output(String),
}

impl Failure {
    pub(crate) fn code(&self) -> u8 {
        match self {
            Self::Input(_) => 2,
            Self::Evaluation(_) | Self::Output(_) => 1,
        }
    }

    pub(crate) fn message(&self) -> &str {
        match self {
            Self::Input(m) | Self::Evaluation(m) | Self::Output(m) => m,
        }
    }
}

pub(crate) fn looks_like_path(model: &str) -> bool {
    model.contains('/')
        || model.contains(std::path::MAIN_SEPARATOR)
        || model.ends_with(".toml")
        || Path::new(model).is_file()
}

/// Loads a built-in model by name or a chain file by path.
pub(crate) fn load_model(arg: &ModelArg) -> Result<Chain, Failure> {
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
pub(crate) fn write_stdout(bytes: &[u8]) -> Result<(), Failure> {
    let mut out = io::stdout().lock();
    match out.write_all(bytes).and_then(|()| out.flush()) {
        Err(e) if e.kind() != io::ErrorKind::BrokenPipe => {
            Err(Failure::Output(format!("cannot write to stdout: {e}")))
        }
        _ => Ok(()),
    }
}

/// Writes `text` to `path` (created or overwritten), or to stdout.
pub(crate) fn write_output(path: Option<&Path>, text: &str) -> Result<(), Failure> {
    match path {
        Some(path) => fs::write(path, text).map_err(|e| {
            Failure::Output(format!("{}: cannot write the file: {e}", path.display()))
        }),
        None => write_stdout(text.as_bytes()),
    }
}

/// Reads and loads an exercise file.
pub(crate) fn load_exercise(path: &Path) -> Result<chainlab::exercise::ExerciseFile, Failure> {
    let shown = path.display();
    let text = fs::read_to_string(path)
        .map_err(|e| Failure::Input(format!("{shown}: cannot read the file: {e}")))?;
    chainlab::exercise::load(&text).map_err(|e| Failure::Input(format!("{shown}: {e}")))
}

/// Says on stderr when `exercise` varies without a `seed` (its students' numbers
/// would change with any edit of the file); the command goes on.
pub(crate) fn warn_unseeded(path: &Path, exercise: &chainlab::exercise::ExerciseFile) {
    if let Some(warning) = exercise.variants().unseeded_warning() {
        report_error(&format!(
            "chainlab: warning: {}: {warning}\n",
            path.display()
        ));
    }
}

pub(crate) fn json_text(value: &serde_json::Value) -> Result<String, Failure> {
    let mut json = serde_json::to_string_pretty(value)
        .map_err(|e| Failure::Output(format!("cannot write JSON: {e}")))?;
    json.push('\n');
    Ok(json)
}

/// Writes to stderr, ignoring a failure (there is nowhere left to report it).
pub(crate) fn report_error(text: &str) {
    let _ = io::stderr().lock().write_all(text.as_bytes());
}
