//! What the page reports to the LMS: the score and the status, from the workbench's
//! progress, in each edition's elements; and the session's length in its format.
//!
//! The score is the share of steps checked correct without a reveal, as a percentage
//! (`score.raw` 0 to 100, `score.min` 0, `score.max` 100; 2004 also `score.scaled`, 0 to
//! 1). The exercise is complete when every step is correct, by the student's own work or
//! revealed. SCORM 1.2's `lesson_status` is `incomplete` until then, then `passed` when
//! nothing was revealed, else `completed`. SCORM 2004's `completion_status` is
//! `incomplete` or `completed`, and its `success_status` `passed` when complete with
//! nothing revealed, else `unknown` (the score says the rest).

use super::ScormVersion;
use crate::workbench::Progress;

/// A number with at most `decimals` decimals, without trailing zeros (`66.67`, `100`).
fn decimal(x: f64, decimals: usize) -> String {
    let text = format!("{x:.decimals$}");
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        text
    }
}

/// The elements to set, in order, for `progress` (steps correct, revealed, all).
///
/// # Examples
/// ```
/// use chainlab::lms::{report, ScormVersion};
/// use chainlab::workbench::Progress;
/// let p = Progress { correct: 2, revealed: 0, total: 3 };
/// let r = report(ScormVersion::Scorm12, p);
/// assert_eq!(r[0], ("cmi.core.score.raw", "66.67".to_string()));
/// assert!(r.contains(&("cmi.core.lesson_status", "incomplete".to_string())));
/// ```
#[must_use]
pub fn report(version: ScormVersion, progress: Progress) -> Vec<(&'static str, String)> {
    let total = progress.total.max(1);
    #[allow(clippy::cast_precision_loss)] // step counts are small
    let scaled = progress.correct.min(total) as f64 / total as f64;
    let complete = progress.total > 0 && progress.correct + progress.revealed >= progress.total;
    let passed = complete && progress.revealed == 0;
    let raw = decimal(100.0 * scaled, 2);
    match version {
        ScormVersion::Scorm12 => vec![
            ("cmi.core.score.raw", raw),
            ("cmi.core.score.min", "0".into()),
            ("cmi.core.score.max", "100".into()),
            (
                "cmi.core.lesson_status",
                match (complete, passed) {
                    (_, true) => "passed",
                    (true, false) => "completed",
                    (false, _) => "incomplete",
                }
                .into(),
            ),
        ],
        ScormVersion::Scorm2004 => vec![
            ("cmi.score.scaled", decimal(scaled, 4)),
            ("cmi.score.raw", raw),
            ("cmi.score.min", "0".into()),
            ("cmi.score.max", "100".into()),
            (
                "cmi.completion_status",
                if complete { "completed" } else { "incomplete" }.into(),
            ),
            (
                "cmi.success_status",
                if passed { "passed" } else { "unknown" }.into(),
            ),
        ],
    }
}

/// What to set when a session starts, given the status the LMS holds (`current`:
/// `cmi.core.lesson_status` in 1.2, `cmi.completion_status` in 2004): `incomplete` when
/// the student had not started (the LMS then counts the attempt), else nothing.
#[must_use]
pub fn initial_status(version: ScormVersion, current: &str) -> Option<(&'static str, String)> {
    match version {
        ScormVersion::Scorm12 => matches!(current, "" | "not attempted")
            .then(|| ("cmi.core.lesson_status", "incomplete".to_string())),
        ScormVersion::Scorm2004 => matches!(current, "" | "unknown" | "not attempted")
            .then(|| ("cmi.completion_status", "incomplete".to_string())),
    }
}

/// The element holding the status [`initial_status`] reads.
#[must_use]
pub fn status_element(version: ScormVersion) -> &'static str {
    match version {
        ScormVersion::Scorm12 => "cmi.core.lesson_status",
        ScormVersion::Scorm2004 => "cmi.completion_status",
    }
}

/// A session of `seconds` in the edition's format: 1.2's CMITimespan `HHHH:MM:SS.SS`,
/// 2004's ISO 8601 duration `PT#H#M#S`.
///
/// # Examples
/// ```
/// use chainlab::lms::{session_time, ScormVersion};
/// assert_eq!(session_time(ScormVersion::Scorm12, 3723.456), "0001:02:03.46");
/// assert_eq!(session_time(ScormVersion::Scorm2004, 3723.456), "PT1H2M3.46S");
/// ```
#[must_use]
pub fn session_time(version: ScormVersion, seconds: f64) -> String {
    // Hundredths, as both formats allow two decimals; at most 9999 hours in 1.2.
    let seconds = if seconds.is_finite() {
        seconds.max(0.0)
    } else {
        0.0
    };
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // clamped
    let hundredths = (seconds * 100.0).round().min(9999.0 * 3600.0 * 100.0) as u64;
    let (h, m, s, c) = (
        hundredths / 360_000,
        hundredths / 6000 % 60,
        hundredths / 100 % 60,
        hundredths % 100,
    );
    match version {
        ScormVersion::Scorm12 => format!("{h:04}:{m:02}:{s:02}.{c:02}"),
        ScormVersion::Scorm2004 => {
            let s = if c == 0 {
                format!("{s}")
            } else {
                format!("{s}.{c:02}").trim_end_matches('0').to_string()
            };
            format!("PT{h}H{m}M{s}S")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ScormVersion::{Scorm12, Scorm2004};

    fn p(correct: usize, revealed: usize, total: usize) -> Progress {
        Progress {
            correct,
            revealed,
            total,
        }
    }

    fn value(r: &[(&str, String)], element: &str) -> String {
        r.iter()
            .find(|(e, _)| *e == element)
            .map(|(_, v)| v.clone())
            .unwrap_or_else(|| panic!("no {element} in {r:?}"))
    }

    #[test]
    fn scorm_12_status_follows_the_steps_done() {
        let status = |pr| value(&report(Scorm12, pr), "cmi.core.lesson_status");
        assert_eq!(status(p(0, 0, 9)), "incomplete");
        assert_eq!(status(p(8, 0, 9)), "incomplete");
        assert_eq!(status(p(9, 0, 9)), "passed");
        assert_eq!(status(p(7, 2, 9)), "completed");
        assert_eq!(status(p(0, 0, 0)), "incomplete");
        let r = report(Scorm12, p(1, 0, 3));
        assert_eq!(value(&r, "cmi.core.score.raw"), "33.33");
        assert_eq!(value(&r, "cmi.core.score.min"), "0");
        assert_eq!(value(&r, "cmi.core.score.max"), "100");
        assert_eq!(
            value(&report(Scorm12, p(9, 0, 9)), "cmi.core.score.raw"),
            "100"
        );
        assert_eq!(
            value(&report(Scorm12, p(0, 0, 9)), "cmi.core.score.raw"),
            "0"
        );
    }

    #[test]
    fn scorm_2004_reports_completion_success_and_a_scaled_score() {
        let r = report(Scorm2004, p(2, 1, 3));
        assert_eq!(value(&r, "cmi.score.scaled"), "0.6667");
        assert_eq!(value(&r, "cmi.score.raw"), "66.67");
        assert_eq!(value(&r, "cmi.completion_status"), "completed");
        assert_eq!(value(&r, "cmi.success_status"), "unknown");
        let r = report(Scorm2004, p(3, 0, 3));
        assert_eq!(value(&r, "cmi.score.scaled"), "1");
        assert_eq!(value(&r, "cmi.success_status"), "passed");
        let r = report(Scorm2004, p(1, 0, 3));
        assert_eq!(value(&r, "cmi.completion_status"), "incomplete");
        // The scaled score is in [0, 1] even from inconsistent counts.
        assert_eq!(
            value(&report(Scorm2004, p(5, 0, 3)), "cmi.score.scaled"),
            "1"
        );
    }

    #[test]
    fn a_new_attempt_becomes_incomplete_and_a_finished_one_stays() {
        assert_eq!(
            initial_status(Scorm12, "not attempted"),
            Some(("cmi.core.lesson_status", "incomplete".into()))
        );
        assert_eq!(initial_status(Scorm12, "passed"), None);
        assert_eq!(initial_status(Scorm12, "incomplete"), None);
        assert_eq!(
            initial_status(Scorm2004, "unknown"),
            Some(("cmi.completion_status", "incomplete".into()))
        );
        assert_eq!(initial_status(Scorm2004, "completed"), None);
        assert_eq!(status_element(Scorm2004), "cmi.completion_status");
    }

    #[test]
    fn session_times_are_in_each_editions_format() {
        assert_eq!(session_time(Scorm12, 0.0), "0000:00:00.00");
        assert_eq!(session_time(Scorm12, 59.999), "0000:01:00.00");
        assert_eq!(session_time(Scorm12, f64::NAN), "0000:00:00.00");
        assert_eq!(session_time(Scorm12, 1e12), "9999:00:00.00");
        assert_eq!(session_time(Scorm2004, 0.0), "PT0H0M0S");
        assert_eq!(session_time(Scorm2004, 61.5), "PT0H1M1.5S");
        assert_eq!(session_time(Scorm2004, -3.0), "PT0H0M0S");
    }
}
