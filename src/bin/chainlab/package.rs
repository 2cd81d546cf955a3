//! The subcommands that write files for other tools: `export` (a MATLAB/Octave or
//! Python script) and `scorm` (a package for an LMS).

use std::fs;
use std::io;
use std::path::Path;

use crate::args::{ExportArgs, ExportFormat, ModelArg, ScormArgs, ScormEdition};
use crate::common::{load_model, looks_like_path, warn_unseeded, write_output, Failure};

pub(crate) fn export(args: &ExportArgs) -> Result<(), Failure> {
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

pub(crate) fn scorm(args: &ScormArgs) -> Result<(), Failure> {
    use chainlab::export::{package, ScormError, ScormVersion, LAUNCH_PAGE};
    let name = args.exercise.as_str();
    let (exercise, text) = if looks_like_path(name) {
        let text = fs::read_to_string(name)
            .map_err(|e| Failure::Input(format!("{name}: cannot read the file: {e}")))?;
        let exercise =
            chainlab::exercise::load(&text).map_err(|e| Failure::Input(format!("{name}: {e}")))?;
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
