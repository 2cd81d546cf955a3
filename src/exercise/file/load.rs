//! [`load`]: the whole file read in order, and the options read on their own
//! (`tolerance`, `substituted`, `follow_through`).

use std::ops::Range;

use indexmap::IndexMap;
use toml::Spanned;

use super::chain::{chain, overrides};
use super::entries::{File, ToleranceEntry};
use super::steps::{asked_steps, hints};
use super::tests_table::tests;
use super::text::{statement, translated};
use super::variants::{base_values, variants};
use super::{
    ExerciseFile, EXERCISE_FORMAT_VERSION, MAX_CHAIN_TRANSFORMS, MAX_FILE_BYTES, MAX_OPERATIONS,
    MAX_TITLE_CHARS,
};
use crate::check::{Substituted, Tolerance};
use crate::exercise::error::{ExerciseError, Problem, TextField};
use crate::exercise::statement::Language;
use crate::exercise::variant::Varied;
use crate::model::line_column;
use crate::model::walk::{self, Bad};

/// The exercise file's text, for placing errors.
pub(super) struct Source<'a> {
    pub(super) text: &'a str,
}

impl Source<'_> {
    pub(super) fn error(
        &self,
        span: Range<usize>,
        field: impl Into<String>,
        problem: Problem,
    ) -> ExerciseError {
        let (line, column) = line_column(self.text, span.start);
        ExerciseError::at(line, column, field, problem)
    }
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
    let bad = |e: Bad| src.error(e.span, "", Problem::Text(e.message));
    let document = walk::parse(text).map_err(bad)?;
    let file = File::read(&document).map_err(bad)?;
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
    let statement = statement(&src, file.statement)?;
    let (source, model, chain_span, chain_field) = chain(&src, &file)?;
    let chain = model.chain();
    let transforms = chain.transforms().len();
    let operations: usize = chain.transforms().iter().map(|t| t.operations.len()).sum();
    if transforms > MAX_CHAIN_TRANSFORMS || operations > MAX_OPERATIONS {
        return Err(src.error(
            chain_span,
            chain_field,
            Problem::ChainTooLarge {
                transforms,
                operations,
                max_transforms: MAX_CHAIN_TRANSFORMS,
                max_operations: MAX_OPERATIONS,
            },
        ));
    }
    let chain = overrides(&src, &file, chain, chain_span, chain_field)?;
    let translations = model.translations().to_vec();
    let variants = variants(
        &src,
        &file,
        &chain,
        crate::exercise::address::fingerprint(text),
    )?;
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
        translations,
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
    file: &File<'_, '_>,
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
            match walk::as_number(v) {
                Some(Ok(x)) if (0.0..=1.0).contains(&x) => Some(x),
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
