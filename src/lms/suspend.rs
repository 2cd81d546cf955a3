//! The student's work on one exercise as SCORM `suspend_data`, so it follows them to
//! another computer.
//!
//! Format version 1: `w1.` then base64url (no padding) of the raw deflate of the JSON
//! `{"saved": <ms since 1970>, "work": <the exercise's work>}`, where the work is the
//! workbench's [`ModelWork`] (each step's cells and whether it was revealed, the current
//! step, the labels switch). The characters are those of base64url, which every LMS
//! stores as they are. SCORM 1.2 keeps 4,096 characters: [`SuspendData::check_fits`]
//! says when the work does not fit.

use std::fmt;

use serde::{Deserialize, Serialize};

use super::ScormVersion;
use crate::exercise::base64url;
use crate::workbench::ModelWork;

/// The version of the format this code writes and reads.
pub const SUSPEND_VERSION: u32 = 1;
/// The prefix of a version-1 `suspend_data`.
const PREFIX: &str = "w1.";
/// The most bytes the JSON may inflate to (far more than any exercise's work).
const MAX_JSON_BYTES: usize = 1 << 20;

/// The work kept in the LMS, and when it was saved.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct SuspendData {
    /// When the page wrote it: milliseconds since 1970 (the browser's clock).
    pub saved: u64,
    /// The work on the exercise.
    pub work: ModelWork,
}

/// Why `suspend_data` cannot be read, or cannot be written.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum SuspendError {
    /// It does not start with a version this page reads (`w1.`): written by another
    /// page or a newer Chainlab.
    UnknownVersion {
        /// what it starts with (at most eight characters)
        found: String,
    },
    /// Not base64url, not deflate, too large or not the work's JSON: cut or changed.
    Damaged {
        /// what the decoder said
        reason: String,
    },
    /// The encoded work is longer than the edition keeps.
    TooLong {
        /// its length in characters
        length: usize,
        /// what the edition keeps
        limit: usize,
    },
}

impl fmt::Display for SuspendError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::UnknownVersion { found } => write!(
                f,
                "the saved work starts with '{}', not a format this page reads",
                found.escape_debug()
            ),
            Self::Damaged { reason } => write!(f, "the saved work is damaged: {reason}"),
            Self::TooLong { length, limit } => write!(
                f,
                "the work is {length} characters compressed, more than the {limit} the LMS keeps"
            ),
        }
    }
}

impl std::error::Error for SuspendError {}

impl SuspendData {
    /// The text to store in `cmi.suspend_data`.
    ///
    /// # Examples
    /// ```
    /// use chainlab::lms::SuspendData;
    /// let mut data = SuspendData { saved: 1_700_000_000_000, ..Default::default() };
    /// data.work.step_mut("T_12").set_cell(0, "cos(q1)");
    /// let text = data.encode();
    /// assert!(text.starts_with("w1."));
    /// assert_eq!(SuspendData::decode(&text)?, Some(data));
    /// # Ok::<(), chainlab::lms::SuspendError>(())
    /// ```
    #[must_use]
    pub fn encode(&self) -> String {
        // Plain data: serialising cannot fail.
        let json = serde_json::to_string(self).unwrap_or_default();
        let deflated = miniz_oxide::deflate::compress_to_vec(json.as_bytes(), 10);
        format!("{PREFIX}{}", base64url::encode(&deflated))
    }

    /// Reads `cmi.suspend_data`: `None` when it is empty (a first session).
    ///
    /// # Errors
    /// [`SuspendError::UnknownVersion`] or [`SuspendError::Damaged`].
    pub fn decode(text: &str) -> Result<Option<Self>, SuspendError> {
        let text = text.trim();
        if text.is_empty() {
            return Ok(None);
        }
        let Some(data) = text.strip_prefix(PREFIX) else {
            return Err(SuspendError::UnknownVersion {
                found: text.chars().take(8).collect(),
            });
        };
        let damaged = |reason: String| SuspendError::Damaged { reason };
        let deflated = base64url::decode(data).map_err(|e| damaged(e.to_string()))?;
        let json = miniz_oxide::inflate::decompress_to_vec_with_limit(&deflated, MAX_JSON_BYTES)
            .map_err(|e| damaged(format!("it does not inflate ({:?})", e.status)))?;
        serde_json::from_slice(&json)
            .map(Some)
            .map_err(|e| damaged(e.to_string()))
    }

    /// Whether `encoded` fits in `version`'s `suspend_data`.
    ///
    /// # Errors
    /// [`SuspendError::TooLong`] with the length and the limit.
    pub fn check_fits(encoded: &str, version: ScormVersion) -> Result<(), SuspendError> {
        let length = encoded.chars().count();
        let limit = version.suspend_limit();
        if length > limit {
            Err(SuspendError::TooLong { length, limit })
        } else {
            Ok(())
        }
    }
}

/// Which work the page continues with when both the LMS and this browser have some.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Newer {
    /// The LMS's `suspend_data`: it goes into the browser's storage.
    Lms,
    /// The browser's: it has changes the LMS never received (a save that failed or did
    /// not fit), made after the LMS's copy was saved.
    Browser,
}

/// Decides between the LMS's copy, saved at `lms_saved`, and this browser's, whose last
/// change the LMS did not receive was at `unsent` (`None`: the LMS received all).
#[must_use]
pub fn newer(lms_saved: Option<u64>, unsent: Option<u64>) -> Newer {
    match (lms_saved, unsent) {
        (_, None) => Newer::Lms,
        (None, Some(_)) => Newer::Browser,
        (Some(lms), Some(local)) if local > lms => Newer::Browser,
        _ => Newer::Lms,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn full_rr_work() -> ModelWork {
        // Every step of the paper's R-R filled as a student types it.
        let chain = crate::model::load_builtin("rr-paper").unwrap();
        let ex = crate::workbench::Exercise::new(chain).unwrap();
        let mut work = ModelWork::default();
        for step in ex.steps() {
            let cells = ex
                .solution(step, crate::symbolic::Rendering::Expanded, true)
                .unwrap();
            for (i, c) in cells.into_iter().enumerate() {
                work.step_mut(&step.name).set_cell(i, c);
            }
        }
        work.current = Some("a_1M".into());
        work.labels = true;
        work
    }

    #[test]
    fn the_work_round_trips_and_fits_scorm_12() {
        let data = SuspendData {
            saved: 1_765_000_000_123,
            work: full_rr_work(),
        };
        let text = data.encode();
        assert!(
            text.chars()
                .all(|c| c.is_ascii_alphanumeric() || "-_.".contains(c)),
            "{text}"
        );
        assert_eq!(SuspendData::decode(&text).unwrap(), Some(data.clone()));
        assert_eq!(
            SuspendData::check_fits(&text, ScormVersion::Scorm12),
            Ok(())
        );
        let json = serde_json::to_string(&data).unwrap();
        assert!(
            text.len() * 2 < json.len(),
            "{} of {}",
            text.len(),
            json.len()
        );
    }

    #[test]
    fn too_much_work_is_too_long_for_scorm_12_only() {
        let mut data = SuspendData::default();
        // Incompressible text: a long pseudo-random expression per cell.
        let mut x: u64 = 0x2545_F491_4F6C_DD1D;
        for s in 0..40 {
            for c in 0..16 {
                let text: String = (0..24)
                    .map(|_| {
                        x ^= x << 13;
                        x ^= x >> 7;
                        x ^= x << 17;
                        char::from(b'a' + (x % 26) as u8)
                    })
                    .collect();
                data.work.step_mut(&format!("T_{s}")).set_cell(c, text);
            }
        }
        let text = data.encode();
        let e = SuspendData::check_fits(&text, ScormVersion::Scorm12).unwrap_err();
        assert!(
            matches!(e, SuspendError::TooLong { length, limit: 4096 } if length == text.len()),
            "{e:?}"
        );
        assert!(
            e.to_string().ends_with("more than the 4096 the LMS keeps"),
            "{e}"
        );
        assert_eq!(
            SuspendData::check_fits(&text, ScormVersion::Scorm2004),
            Ok(())
        );
    }

    #[test]
    fn empty_foreign_and_damaged_data_are_told_apart() {
        assert_eq!(SuspendData::decode(""), Ok(None));
        assert_eq!(SuspendData::decode("  "), Ok(None));
        assert_eq!(
            SuspendData::decode("bookmark=page7;score=3"),
            Err(SuspendError::UnknownVersion {
                found: "bookmark".into()
            })
        );
        let good = SuspendData::default().encode();
        for bad in ["w1.ab+c", "w1.AAAA", &good[..good.len() - 3]] {
            let e = SuspendData::decode(bad).unwrap_err();
            assert!(matches!(e, SuspendError::Damaged { .. }), "{bad}: {e:?}");
            assert!(
                e.to_string().starts_with("the saved work is damaged"),
                "{e}"
            );
        }
        // Valid deflate of JSON that is not the work.
        let other = format!(
            "w1.{}",
            base64url::encode(&miniz_oxide::deflate::compress_to_vec(b"[1,2]", 6))
        );
        assert!(matches!(
            SuspendData::decode(&other),
            Err(SuspendError::Damaged { .. })
        ));
    }

    #[test]
    fn unsent_browser_work_wins_only_when_newer() {
        assert_eq!(newer(Some(5), None), Newer::Lms);
        assert_eq!(newer(None, None), Newer::Lms);
        assert_eq!(newer(None, Some(1)), Newer::Browser);
        assert_eq!(newer(Some(5), Some(9)), Newer::Browser);
        assert_eq!(newer(Some(9), Some(5)), Newer::Lms);
    }
}
