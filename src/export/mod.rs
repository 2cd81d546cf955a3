//! Scripts for the tools students also use: a chain or an exercise exported as a
//! MATLAB/Octave m-file or a Python script that does what the paper's scripts do
//! (issue 6, "Bridges to the tools students also use"; `docs/export.md`).
//!
//! Both scripts have two parts:
//!
//! 1. **Fig. 2a**, the symbolic product: `syms q1 q2 l2 l3` (sympy's `symbols` in
//!    Python), each elementary matrix T_Z1..T_Z6 written out as the paper writes it
//!    (`T12=[cos(q1) -sin(q1) 0 0;…]`, `T23r`, `T23t` for the factors of a transform of
//!    several), the transforms, the partial products `T13=T12*T23`, …, `r3M=[l3;0;0;1]`,
//!    `r1M=T13*r3M` and `simplify(r1M)`, then `x1M=r1M(1,1)`, … Parameters stay
//!    symbols; numbers are exact rationals (`sym(2159)/5000`, `sp.Rational(2159, 5000)`),
//!    π is `sym(pi)` / `sp.pi`.
//! 2. **Fig. 2b / Fig. 6**, the trajectory: the parameters' values, the grid
//!    `t = t0:dt:t1` (MATLAB's colon, so 1:0.001:30 has 29,001 times; numpy computes the
//!    same times as Chainlab's [`TimeGrid`](crate::kinematics::TimeGrid), not with
//!    `arange`), each joint's motion law, x1M, y1M, z1M on the grid (the r_1M entries of
//!    the paper's expanded product, as Fig. 2b writes them, or, for a long chain, the
//!    elementary matrices applied to the point), and the figures: Fig. 2b's three panels
//!    for a chain whose M stays in the plane z1 = 0, Fig. 6a and 6b for a spatial one.
//!
//! Both are written by one walk over the same plan (`walk.rs`: the products, the
//! parameters, the motion laws, x1M, y1M, z1M), each language a small `Target` that says
//! how one item is written (`matlab.rs`, `python.rs`); the rest of each file is its own
//! language's text (the head, the echo, the plots).
//!
//! Each script can write its numbers for comparison: the m-file when `chainlab_csv` is
//! set before it runs, the Python script with `--csv FILE`; both print part 1's r1M at a
//! point (`chainlab_point = struct('q1', 0.1, …)`, `--at q1=0.1 …`). The core makes the
//! text; nothing here knows about the page or the command line.
//!
//! An exercise also exports as a SCORM package for an LMS ([`package`], `docs/lms.md`):
//! the built page and the exercise, zipped by [`ZipWriter`].
//!
//! # Examples
//! ```
//! use chainlab::export::{script, Format};
//! let chain = chainlab::model::load_builtin("rr-paper")?;
//! let m = script(&chain, Format::Matlab);
//! assert!(m.contains("syms q1 q2 l2 l3"));
//! assert!(m.contains("T13=T12*T23"));
//! assert!(m.contains("t=(1:0.001:30);"));
//! let py = script(&chain, Format::Python);
//! assert!(py.contains("n = 29001"));
//! # Ok::<(), chainlab::model::ModelError>(())
//! ```

/// Appends one line to a `String` (the scripts are written line by line).
macro_rules! line {
    ($out:expr) => { $out.push('\n') };
    ($out:expr, $($arg:tt)*) => {{ let _ = writeln!($out, $($arg)*); }};
}

mod code;
mod crc32;
mod matlab;
mod names;
mod plan;
mod python;
mod scorm;
mod walk;
mod zip;

pub use crc32::crc32;
pub use scorm::{
    manifest, package, package_name, packaged, read_file_list, ScormError, ScormVersion,
    EXERCISE_FILE, FILE_LIST, LAUNCH_PAGE,
};
pub use zip::{ZipError, ZipWriter};

use crate::exercise::ExerciseFile;
use crate::kinematics::Chain;
use plan::Plan;

/// The language of an exported script.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Format {
    /// A MATLAB/Octave m-file.
    Matlab,
    /// A Python 3 script (numpy, sympy; matplotlib if installed).
    Python,
}

impl Format {
    /// Both formats.
    pub const ALL: [Self; 2] = [Self::Matlab, Self::Python];

    /// The file extension, without the dot: `m`, `py`.
    #[must_use]
    pub fn extension(self) -> &'static str {
        match self {
            Self::Matlab => "m",
            Self::Python => "py",
        }
    }

    /// The MIME type of the file, for a download.
    #[must_use]
    pub fn mime(self) -> &'static str {
        match self {
            Self::Matlab => "text/x-matlab",
            Self::Python => "text/x-python",
        }
    }

    /// The format a file name's extension asks for (`.m`, `.py`).
    #[must_use]
    pub fn from_path(path: &str) -> Option<Self> {
        let ext = path.rsplit_once('.')?.1;
        match ext.to_ascii_lowercase().as_str() {
            "m" => Some(Self::Matlab),
            "py" => Some(Self::Python),
            _ => None,
        }
    }
}

/// The file name for `chain`'s script: the model's name as an identifier (MATLAB runs a
/// script by its name), `rr-paper` → `rr_paper.m`, `rr_paper.py`.
///
/// # Examples
/// ```
/// use chainlab::export::{file_name, Format};
/// let chain = chainlab::model::load_builtin("rr-paper")?;
/// assert_eq!(file_name(&chain, Format::Matlab), "rr_paper.m");
/// # Ok::<(), chainlab::model::ModelError>(())
/// ```
#[must_use]
pub fn file_name(chain: &Chain, format: Format) -> String {
    format!(
        "{}.{}",
        names::script_stem(&chain.spec().name),
        format.extension()
    )
}

fn with_header(chain: &Chain, format: Format, header: &[String]) -> String {
    let plan = Plan::new(chain, header);
    let file = file_name(chain, format);
    match format {
        Format::Matlab => matlab::script(&plan, &file),
        Format::Python => python::script(&plan, &file),
    }
}

/// `chain` as a script in `format`, headed by the model's name, title and description.
#[must_use]
pub fn script(chain: &Chain, format: Format) -> String {
    with_header(chain, format, &Plan::describe(chain))
}

/// An exercise's chain (with its `[parameters]` and `[motion]` overrides) as a script,
/// headed by the exercise's title and English statement, then the model's description.
#[must_use]
pub fn exercise_script(exercise: &ExerciseFile, format: Format) -> String {
    let chain = exercise.chain();
    let mut header = vec![
        format!("Exercise: {}", exercise.title()),
        String::new(),
        exercise
            .statement()
            .text(crate::exercise::Language::English)
            .to_string(),
        String::new(),
        "The chain, with the exercise's parameters and motion laws:".to_string(),
    ];
    header.extend(Plan::describe(chain));
    with_header(chain, format, &header)
}

/// A symbol of the exported scripts: the chain's name for it and the script's.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ScriptSymbol {
    /// As the chain names it (`phi2`, `l2`, `t`).
    pub name: String,
    /// As the scripts name it (`q1`, `l2`, `t`): the joint's label where it has one.
    pub identifier: String,
}

/// The symbols of part 1's `syms` line, in its order (joints, parameters, then `t` if
/// the chain uses time): what `chainlab_point` and `--at` give values to.
///
/// # Examples
/// ```
/// let chain = chainlab::model::load_builtin("rr-paper")?;
/// let s = chainlab::export::symbols(&chain);
/// assert_eq!((s[0].name.as_str(), s[0].identifier.as_str()), ("phi2", "q1"));
/// assert_eq!(s.len(), 4);
/// # Ok::<(), chainlab::model::ModelError>(())
/// ```
#[must_use]
pub fn symbols(chain: &Chain) -> Vec<ScriptSymbol> {
    let plan = Plan::new(chain, &[]);
    let spec = chain.spec();
    let mut names: Vec<String> = spec.joints.iter().map(|j| j.name.clone()).collect();
    names.extend(spec.parameters.iter().map(|p| p.name.clone()));
    if plan.syms.last().is_some_and(|s| s == "t") {
        names.push("t".into());
    }
    names
        .into_iter()
        .zip(plan.syms)
        .map(|(name, identifier)| ScriptSymbol { name, identifier })
        .collect()
}
