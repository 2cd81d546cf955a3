//! The kinematic core as course sites call it from JavaScript (`docs/javascript.md`):
//! a chain given as a built-in model's name or a chain file's text, results as plain
//! data (serialised to JSON objects by the wasm-bindgen layer, `src/js_api.rs`), errors
//! as sentences that name the place.
//!
//! Native and tested natively; the browser adds only the conversion to JavaScript values.

use std::collections::BTreeMap;

use serde::Serialize;

use crate::exercise;
use crate::i18n::{catalogue, Entry, Language, UserMessage};
use crate::kinematics::{Chain, TimeGrid};
use crate::model::{self, load_builtin, BUILTIN};
use crate::report::Snapshot;
use crate::steps::{self};
use crate::symbolic::Naming;
use crate::symbolic::Rendering;
use crate::workbench::{CellFeedback, Exercise};

/// A built-in model: its name and title.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct ModelEntry {
    /// `rr-paper`, …
    pub name: String,
    /// Its title.
    pub title: String,
}

/// Every built-in model.
#[must_use]
pub fn models() -> Vec<ModelEntry> {
    BUILTIN
        .iter()
        .filter_map(|b| {
            load_builtin(b.name).ok().map(|c| ModelEntry {
                name: b.name.to_string(),
                title: c.spec().title.clone(),
            })
        })
        .collect()
}

/// The chain `source` names: a built-in model (`rr-paper`) or a chain file's text.
///
/// # Errors
/// The model is unknown, or the file's error with its line, column and field.
pub fn chain(source: &str) -> Result<Chain, String> {
    let name = source.trim();
    if !name.contains(['\n', '=']) {
        return load_builtin(name).map_err(|e| e.to_string());
    }
    model::load(source).map_err(|e| e.to_string())
}

/// Every matrix of the chain at `t` (as `chainlab show --format json`).
///
/// # Errors
/// The chain cannot be read, or a value is not finite at `t`.
pub fn evaluate(source: &str, t: f64) -> Result<Snapshot, String> {
    let chain = chain(source)?;
    Snapshot::new(&chain, t).map_err(|e| e.to_string())
}

/// The trajectory of M on the grid `t0:dt:t1` (MATLAB's inclusive colon), as columns.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Columns {
    /// Times, s.
    pub t: Vec<f64>,
    /// x1M, y1M, z1M, m.
    pub x: Vec<f64>,
    #[allow(missing_docs)]
    pub y: Vec<f64>,
    #[allow(missing_docs)]
    pub z: Vec<f64>,
    /// v_1M's components, m/s.
    pub vx: Vec<f64>,
    #[allow(missing_docs)]
    pub vy: Vec<f64>,
    #[allow(missing_docs)]
    pub vz: Vec<f64>,
    /// a_1M's components, m/s².
    pub ax: Vec<f64>,
    #[allow(missing_docs)]
    pub ay: Vec<f64>,
    #[allow(missing_docs)]
    pub az: Vec<f64>,
}

/// The trajectory of M on `t0:dt:t1`.
///
/// # Errors
/// The chain cannot be read, the grid is not one (dt = 0, t1 < t0, too many samples), or
/// a value is not finite on it.
pub fn trajectory(source: &str, t0: f64, dt: f64, t1: f64) -> Result<Columns, String> {
    let chain = chain(source)?;
    let grid = TimeGrid::new(t0, dt, t1).map_err(|e| e.to_string())?;
    let tr = chain.sample(&grid).map_err(|e| e.to_string())?;
    let col = |f: &dyn Fn(usize) -> f64| (0..tr.len()).map(f).collect::<Vec<_>>();
    Ok(Columns {
        x: col(&|i| tr.r[i].x),
        y: col(&|i| tr.r[i].y),
        z: col(&|i| tr.r[i].z),
        vx: col(&|i| tr.v[i].x),
        vy: col(&|i| tr.v[i].y),
        vz: col(&|i| tr.v[i].z),
        ax: col(&|i| tr.a[i].x),
        ay: col(&|i| tr.a[i].y),
        az: col(&|i| tr.a[i].z),
        t: tr.t,
    })
}

/// One step multiplied out.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SymbolicStep {
    /// `T_12`, `T_23[1]`, `T_13`, `r_1M`, …
    pub name: String,
    /// As the paper multiplies it out (Fig. 3), in MATLAB syntax.
    pub paper: String,
    /// Simplified (angle sums folded), in MATLAB syntax.
    pub simplified: String,
    /// Simplified, in LaTeX.
    pub latex: String,
    /// Simplified, in MathML.
    pub mathml: String,
}

/// Every step of the chain multiplied out, with the joints' labels (`q1`) when `labels`.
///
/// # Errors
/// The chain cannot be read or is outside the symbolic engine's class.
pub fn symbolic(source: &str, labels: bool) -> Result<Vec<SymbolicStep>, String> {
    let chain = chain(source)?;
    let sym = crate::symbolic::SymbolicSteps::new(&chain).map_err(|e| e.to_string())?;
    let naming = if labels {
        Naming::labels(&chain)
    } else {
        Naming::names()
    };
    Ok(steps::steps(&chain)
        .into_iter()
        .filter_map(|step| {
            let paper = sym.show(&step, Rendering::Expanded, &naming)?;
            let simplified = sym.show(&step, Rendering::Simplified, &naming)?;
            Some(SymbolicStep {
                name: step.name.clone(),
                paper: paper.matlab,
                simplified: simplified.matlab,
                latex: simplified.latex,
                mathml: simplified.mathml,
            })
        })
        .collect())
}

/// The check of a student's answer to one step.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Checked {
    /// Every entry right.
    pub correct: bool,
    /// Per entry, row by row: `correct`, `wrong`, `unreadable` or `undecided`, and for
    /// all but a correct one the sentence the page shows.
    pub entries: Vec<CheckedEntry>,
    /// Findings about the whole matrix ("this is T_23·T_12: the order of the product is
    /// reversed").
    pub diagnoses: Vec<String>,
}

/// One entry's verdict.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CheckedEntry {
    /// `correct`, `wrong`, `unreadable` or `undecided`.
    pub verdict: &'static str,
    /// What is wrong, in one sentence.
    pub message: Option<String>,
}

/// Checks `cells` (row by row: 16 for a matrix, 4 for a vector) as the answer to the
/// step called `step` of the chain, written with the joints' labels when `labels`; the
/// messages in English.
///
/// # Errors
/// The chain cannot be read, or has no step `step`.
pub fn check(source: &str, step: &str, cells: &[String], labels: bool) -> Result<Checked, String> {
    check_in(source, step, cells, labels, Language::English)
}

/// [`check`], with the messages and diagnoses in `language`.
///
/// # Errors
/// The chain cannot be read, or has no step `step`.
pub fn check_in(
    source: &str,
    step: &str,
    cells: &[String],
    labels: bool,
    language: Language,
) -> Result<Checked, String> {
    let cat = catalogue(language);
    let chain = chain(source)?;
    let ex = Exercise::new(chain).map_err(|e| e.to_string())?;
    let Some(s) = ex.step(step) else {
        let names: Vec<&str> = ex.steps().iter().map(|s| s.name.as_str()).collect();
        return Err(format!(
            "the chain has no step '{step}' (its steps: {})",
            names.join(", ")
        ));
    };
    let result = ex.check(&s, cells, labels).map_err(|e| e.to_string())?;
    Ok(Checked {
        correct: result.is_correct(),
        entries: result
            .entries
            .iter()
            .map(|e| {
                let f = CellFeedback::of(e);
                CheckedEntry {
                    verdict: f.mark.word(),
                    message: f.sentence(cat),
                }
            })
            .collect(),
        diagnoses: result
            .diagnoses
            .iter()
            .map(|d| d.message().render(cat))
            .collect(),
    })
}

/// The share-link data (`e1.…`, what follows `#` in the page's address) of an exercise
/// file's text, once the text is checked to be a valid exercise.
///
/// # Errors
/// The exercise's error, with its line, column and field.
pub fn share_link(exercise_text: &str) -> Result<String, String> {
    exercise::load(exercise_text).map_err(|e| e.to_string())?;
    Ok(exercise::encode(exercise_text))
}

/// The language with code `code` (`en`, `sk`, `uk`).
///
/// # Errors
/// A code the page does not speak.
pub fn language(code: &str) -> Result<Language, String> {
    Language::from_code(code).ok_or_else(|| {
        let codes: Vec<&str> = Language::ALL.iter().map(|l| l.code()).collect();
        format!(
            "'{code}' is not a language of Chainlab (it speaks {})",
            codes.join(", ")
        )
    })
}

/// Every message of the page in `language`, by key: a text (`{name}` for what is filled
/// in), or for a counted message its text per plural category (`one`, `few`, `many`,
/// `other`). Course sites use it to label their own widgets as the page does.
#[must_use]
pub fn messages(language: Language) -> BTreeMap<String, serde_json::Value> {
    catalogue(language)
        .entries()
        .iter()
        .map(|(key, entry)| {
            let value = match entry {
                Entry::Text(text) => serde_json::Value::String(text.clone()),
                Entry::Counted(forms) => serde_json::Value::Object(
                    forms
                        .iter()
                        .map(|(p, t)| (p.name().to_string(), serde_json::Value::String(t.clone())))
                        .collect(),
                ),
            };
            (key.clone(), value)
        })
        .collect()
}
