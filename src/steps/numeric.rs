//! Steps asked as numbers at one time: `r_1M@2.5` is r_1M at t = 2.5 s, `T_13@t` is T_13
//! at the time an exercise calls `t` (a time that may vary per student).

use std::fmt;

use super::{find, Step};
use crate::kinematics::{Chain, TimeGrid};

/// When a numeric step is asked: a time in seconds as written, or a time the exercise
/// names (`@t`, given by its `[variants.times]`).
#[derive(Debug, Clone, PartialEq)]
pub enum StepTime {
    /// `@2.5`: the seconds, and the text as written.
    Seconds(f64, String),
    /// `@t`: a named time.
    Named(String),
}

impl StepTime {
    /// Reads the text after `@`: a finite number of seconds, or a name (a letter, then
    /// letters, digits and `_`). `None` for anything else.
    #[must_use]
    pub fn parse(text: &str) -> Option<Self> {
        let t = text.trim();
        if let Ok(x) = t.parse::<f64>() {
            return x.is_finite().then(|| Self::Seconds(x, t.to_string()));
        }
        let mut chars = t.chars();
        let first = chars.next()?;
        (first.is_ascii_alphabetic() && chars.all(|c| c.is_ascii_alphanumeric() || c == '_'))
            .then(|| Self::Named(t.to_string()))
    }
}

impl fmt::Display for StepTime {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Seconds(_, text) => f.write_str(text),
            Self::Named(name) => f.write_str(name),
        }
    }
}

/// A step asked as numbers at one time.
#[derive(Debug, Clone, PartialEq)]
pub struct NumericStep {
    /// The step whose numbers are asked (r_1M, T_13, …).
    pub step: Step,
    /// When, as written.
    pub at: StepTime,
    /// The time in seconds (a named time's value in the exercise or the student's variant).
    pub time: f64,
}

impl NumericStep {
    /// Its name as asked and as answer files key it: `r_1M@2.5`, `v_1M@t`.
    #[must_use]
    pub fn name(&self) -> String {
        format!("{}@{}", self.step.name, self.at)
    }
}

/// Splits `r_1M@2.5` into the step's name and the time's text; `None` without an `@`.
#[must_use]
pub fn split_time(name: &str) -> Option<(&str, &str)> {
    name.rsplit_once('@')
}

/// Whether `t` is inside `grid` (from its first to its last time, inclusive, with a
/// rounding margin of a millionth of a step).
#[must_use]
pub fn in_grid(grid: &TimeGrid, t: f64) -> bool {
    let (t0, dt, _) = grid.bounds();
    let last = grid.time(grid.len().saturating_sub(1));
    let margin = dt * 1e-6;
    t >= t0 - margin && t <= last + margin
}

/// The grid as MATLAB writes it: `1:0.001:30`.
#[must_use]
pub fn grid_text(grid: &TimeGrid) -> String {
    let (t0, dt, t1) = grid.bounds();
    format!("{t0}:{dt}:{t1}")
}

/// The step of `chain` a numeric step's name asks for, and its time as written; `None`
/// when the part before `@` is not a step of the chain or the time is neither a number
/// nor a name.
///
/// # Examples
/// ```
/// use chainlab::steps::{numeric_target, StepTime};
/// let chain = chainlab::model::load_builtin("rtt-paper")?;
/// let (step, at) = numeric_target(&chain, "v_1M@2.5").ok_or("no step")?;
/// assert_eq!((step.name.as_str(), at), ("v_1M", StepTime::Seconds(2.5, "2.5".into())));
/// assert!(numeric_target(&chain, "r_1M@").is_none());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[must_use]
pub fn numeric_target(chain: &Chain, name: &str) -> Option<(Step, StepTime)> {
    let (step, time) = split_time(name)?;
    Some((find(chain, step)?, StepTime::parse(time)?))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn times_are_numbers_or_names() {
        assert_eq!(
            StepTime::parse("2.5"),
            Some(StepTime::Seconds(2.5, "2.5".into()))
        );
        assert_eq!(StepTime::parse("t_1"), Some(StepTime::Named("t_1".into())));
        assert_eq!(StepTime::parse("1x"), None);
        assert_eq!(StepTime::parse("inf"), None);
        assert_eq!(StepTime::parse(""), None);
    }

    #[test]
    fn the_grid_includes_its_ends() {
        let g = TimeGrid::new(1.0, 0.001, 30.0).unwrap();
        assert!(in_grid(&g, 1.0) && in_grid(&g, 30.0) && in_grid(&g, 2.5));
        assert!(!in_grid(&g, 0.5) && !in_grid(&g, 30.1));
        assert_eq!(grid_text(&g), "1:0.001:30");
    }
}
