//! The messages an embedded page (`?embed=1`) posts to its host page, as JSON objects
//! (`docs/embedding.md` documents them for course sites).
//!
//! Every message has `source: "chainlab"` and `version: 1`, so a host page can tell them
//! from other frames' messages, and a `type`: `ready`, `height`, `step-checked` or
//! `exercise-complete`.

use serde::Serialize;

use super::progress::Progress;

/// The version of the message format.
pub const HOST_MESSAGE_VERSION: u32 = 1;

/// What the page tells its host.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "type", rename_all = "kebab-case")]
pub enum HostMessage {
    /// The page is loaded and shows `title` with `steps` steps.
    Ready {
        /// The exercise's title, or the model's.
        title: String,
        /// The exercise's key (stable per exercise text), or the model's name.
        exercise: String,
        /// How many steps it asks.
        steps: usize,
    },
    /// The page's content is `height` CSS pixels high: size the iframe to it.
    Height {
        /// CSS pixels.
        height: u32,
    },
    /// The student checked `step`.
    StepChecked {
        /// The exercise's key, or the model's name.
        exercise: String,
        /// The step's name (`T_13`, `r_1M`).
        step: String,
        /// Every entry right.
        correct: bool,
        /// The step's solution had been revealed (in part or whole).
        revealed: bool,
        /// Steps correct, revealed and all, after this check.
        progress: ProgressCounts,
    },
    /// Every step is correct (each by the student's work or revealed).
    ExerciseComplete {
        /// The exercise's key, or the model's name.
        exercise: String,
        /// Steps correct without a reveal, divided by all steps (0 to 1).
        score: f64,
        /// Steps correct without a reveal.
        correct: usize,
        /// All the steps.
        total: usize,
        /// The names of the steps whose solutions were revealed (in part or whole), in the
        /// exercise's order.
        revealed: Vec<String>,
    },
}

/// [`Progress`] as the messages carry it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct ProgressCounts {
    /// Checked correct without a reveal.
    pub correct: usize,
    /// With a revealed solution.
    pub revealed: usize,
    /// All the steps.
    pub total: usize,
}

impl From<Progress> for ProgressCounts {
    fn from(p: Progress) -> Self {
        Self {
            correct: p.correct,
            revealed: p.revealed,
            total: p.total,
        }
    }
}

#[derive(Serialize)]
struct Envelope<'a> {
    source: &'static str,
    version: u32,
    #[serde(flatten)]
    message: &'a HostMessage,
}

impl HostMessage {
    /// The completion message when `progress` has every step done, else `None`;
    /// `revealed` names the revealed steps.
    #[must_use]
    pub fn completion(exercise: &str, progress: Progress, revealed: Vec<String>) -> Option<Self> {
        let done = progress.total > 0 && progress.correct + progress.revealed == progress.total;
        #[allow(clippy::cast_precision_loss)] // step counts are small
        let score = progress.correct as f64 / progress.total.max(1) as f64;
        done.then(|| Self::ExerciseComplete {
            exercise: exercise.to_string(),
            score,
            correct: progress.correct,
            total: progress.total,
            revealed,
        })
    }

    /// The message as the JSON text of the object posted.
    ///
    /// # Examples
    /// ```
    /// use chainlab::workbench::HostMessage;
    /// let json = HostMessage::Height { height: 640 }.to_json();
    /// assert_eq!(json, r#"{"source":"chainlab","version":1,"type":"height","height":640}"#);
    /// ```
    #[must_use]
    pub fn to_json(&self) -> String {
        let envelope = Envelope {
            source: "chainlab",
            version: HOST_MESSAGE_VERSION,
            message: self,
        };
        // Plain data: serialising cannot fail.
        serde_json::to_string(&envelope).unwrap_or_default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn completion_only_when_every_step_is_done() {
        let p = |correct, revealed, total| Progress {
            correct,
            revealed,
            total,
        };
        assert_eq!(HostMessage::completion("rr", p(3, 0, 4), vec![]), None);
        assert_eq!(HostMessage::completion("rr", p(0, 0, 0), vec![]), None);
        let done = HostMessage::completion("rr", p(3, 1, 4), vec!["T_13".into()]);
        assert_eq!(
            done.map(|m| m.to_json()).as_deref(),
            Some(
                r#"{"source":"chainlab","version":1,"type":"exercise-complete","exercise":"rr","score":0.75,"correct":3,"total":4,"revealed":["T_13"]}"#
            )
        );
    }

    #[test]
    fn step_checked_carries_the_progress() {
        let m = HostMessage::StepChecked {
            exercise: "rr-paper".into(),
            step: "T_12".into(),
            correct: true,
            revealed: false,
            progress: ProgressCounts {
                correct: 1,
                revealed: 0,
                total: 9,
            },
        };
        assert_eq!(
            m.to_json(),
            r#"{"source":"chainlab","version":1,"type":"step-checked","exercise":"rr-paper","step":"T_12","correct":true,"revealed":false,"progress":{"correct":1,"revealed":0,"total":9}}"#
        );
    }
}
