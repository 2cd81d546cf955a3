//! The steps asked (symbolic, and numeric at a time, `r_1M@2.5`) and the hints per step.

use std::ops::Range;

use indexmap::IndexMap;
use toml::Spanned;

use super::entries::File;
use super::load::Source;
use super::text::translated;
use super::{MAX_HINTS, MAX_HINT_CHARS, MAX_STEPS};
use crate::exercise::error::{ExerciseError, Problem, TextField};
use crate::exercise::statement::Statement;
use crate::kinematics::Chain;
use crate::steps::{grid_text, in_grid, steps as chain_steps, NumericStep, Step, StepTime};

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
    let error = |problem| src.error(span.clone(), field, problem);
    let Some(found) = all.iter().find(|s| s.name == step) else {
        let known: Vec<String> = all.iter().map(|s| s.name.clone()).collect();
        return Err(error(Problem::NotAStep {
            step: step.to_string(),
            known,
        }));
    };
    let Some(time) = StepTime::parse(at) else {
        return Err(error(Problem::NotATime {
            text: at.to_string(),
        }));
    };
    let seconds = match &time {
        StepTime::Seconds(t, _) => *t,
        StepTime::Named(name) => match times.get(name) {
            Some(t) => *t,
            None => {
                return Err(error(Problem::UnknownTime {
                    name: name.clone(),
                    known: times.keys().cloned().collect(),
                }))
            }
        },
    };
    let grid = chain.grid();
    if !in_grid(&grid, seconds) {
        return Err(error(Problem::TimeOutsideGrid {
            time: seconds.to_string(),
            grid: grid_text(&grid),
        }));
    }
    Ok(NumericStep {
        step: found.clone(),
        at: time,
        time: seconds,
    })
}

pub(super) fn asked_steps(
    src: &Source<'_>,
    file: &File<'_, '_>,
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

pub(super) fn hints(
    src: &Source<'_>,
    file: &File<'_, '_>,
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
