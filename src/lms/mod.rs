//! SCORM: the pure parts of the page inside an LMS (issue 12, item 4; `docs/lms.md`).
//!
//! The page (`src/ui/lms.rs`) finds the LMS's run-time API, initialises it, reads the
//! learner, restores the student's work from `suspend_data`, and after every checked
//! step writes the work back with the score and the status. Everything here is the part
//! that needs no browser:
//!
//! - [`ScormVersion`]: the two editions' names for the same things (the API object, its
//!   methods, the data model's elements, the size of `suspend_data`);
//! - [`requested`]: which editions the page address's `lms=` asks to look for;
//! - [`suspend`]: the work of one exercise as `suspend_data` (versioned, compressed);
//! - [`status`]: the score and status to report, from the workbench's progress;
//! - [`error`]: the run-time's error codes in words, for when the LMS gives none.
//!
//! # Examples
//! ```
//! use chainlab::lms::{requested, ScormVersion};
//! assert_eq!(requested("?embed=1&lms=scorm12&exercise=exercise.toml"), [ScormVersion::Scorm12]);
//! assert_eq!(ScormVersion::Scorm2004.api_name(), "API_1484_11");
//! assert_eq!(ScormVersion::Scorm12.suspend_limit(), 4096);
//! ```

pub mod error;
pub mod status;
pub mod suspend;

use std::fmt;

pub use error::{error_meaning, ApiError};
pub use status::{initial_status, report, session_time, status_element};
pub use suspend::{newer, Newer, SuspendData, SuspendError, SUSPEND_VERSION};

/// The SCORM edition: which run-time API, with which names.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ScormVersion {
    /// SCORM 1.2 (the run-time's `API` object, `LMSInitialize`, `cmi.core.*`).
    Scorm12,
    /// SCORM 2004 4th Edition (the run-time's `API_1484_11` object, `Initialize`).
    Scorm2004,
}

/// One of the run-time API's eight methods.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// `LMSInitialize("")` / `Initialize("")`.
    Initialize,
    /// `LMSFinish("")` / `Terminate("")`.
    Terminate,
    /// `LMSGetValue(element)` / `GetValue(element)`.
    GetValue,
    /// `LMSSetValue(element, value)` / `SetValue(element, value)`.
    SetValue,
    /// `LMSCommit("")` / `Commit("")`.
    Commit,
    /// `LMSGetLastError()` / `GetLastError()`.
    GetLastError,
    /// `LMSGetErrorString(code)` / `GetErrorString(code)`.
    GetErrorString,
    /// `LMSGetDiagnostic(code)` / `GetDiagnostic(code)`.
    GetDiagnostic,
}

/// A data model element the page reads or writes, named per edition by
/// [`ScormVersion::element`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Element {
    /// The learner's id (`cmi.core.student_id`, `cmi.learner_id`).
    LearnerId,
    /// The learner's name (`cmi.core.student_name`, `cmi.learner_name`).
    LearnerName,
    /// The work kept for the next session (`cmi.suspend_data`).
    SuspendData,
    /// How the session ends (`cmi.core.exit`, `cmi.exit`).
    Exit,
    /// The session's length (`cmi.core.session_time`, `cmi.session_time`).
    SessionTime,
}

impl ScormVersion {
    /// The name of the API object the LMS puts on one of the page's ancestors.
    #[must_use]
    pub fn api_name(self) -> &'static str {
        match self {
            Self::Scorm12 => "API",
            Self::Scorm2004 => "API_1484_11",
        }
    }

    /// The name of `method` on that object.
    #[must_use]
    pub fn method(self, method: Method) -> &'static str {
        // Row: the method, in the enum's order; column: the edition, 1.2 then 2004.
        const NAMES: [[&str; 2]; 8] = [
            ["LMSInitialize", "Initialize"],
            ["LMSFinish", "Terminate"],
            ["LMSGetValue", "GetValue"],
            ["LMSSetValue", "SetValue"],
            ["LMSCommit", "Commit"],
            ["LMSGetLastError", "GetLastError"],
            ["LMSGetErrorString", "GetErrorString"],
            ["LMSGetDiagnostic", "GetDiagnostic"],
        ];
        NAMES[method as usize][self as usize]
    }

    /// The name of `element` in this edition's data model.
    #[must_use]
    pub fn element(self, element: Element) -> &'static str {
        use Element as E;
        match (self, element) {
            (Self::Scorm12, E::LearnerId) => "cmi.core.student_id",
            (Self::Scorm12, E::LearnerName) => "cmi.core.student_name",
            (Self::Scorm12, E::Exit) => "cmi.core.exit",
            (Self::Scorm12, E::SessionTime) => "cmi.core.session_time",
            (Self::Scorm2004, E::LearnerId) => "cmi.learner_id",
            (Self::Scorm2004, E::LearnerName) => "cmi.learner_name",
            (Self::Scorm2004, E::Exit) => "cmi.exit",
            (Self::Scorm2004, E::SessionTime) => "cmi.session_time",
            (_, E::SuspendData) => "cmi.suspend_data",
        }
    }

    /// How many characters `cmi.suspend_data` holds: 4,096 in 1.2 (CMIString4096),
    /// 64,000 in 2004 4th Edition (its smallest permitted maximum).
    #[must_use]
    pub fn suspend_limit(self) -> usize {
        match self {
            Self::Scorm12 => 4096,
            Self::Scorm2004 => 64_000,
        }
    }

    /// How far up the frames the page looks for the API: the spec's search loops
    /// stop after 7 parents in 1.2 and 500 in 2004.
    #[must_use]
    pub fn search_depth(self) -> usize {
        match self {
            Self::Scorm12 => 7,
            Self::Scorm2004 => 500,
        }
    }

    /// The value of the page address's `lms` parameter: `scorm12`, `scorm2004`.
    #[must_use]
    pub fn parameter(self) -> &'static str {
        match self {
            Self::Scorm12 => "scorm12",
            Self::Scorm2004 => "scorm2004",
        }
    }

    /// `1.2`, `2004`: the edition as people name it.
    #[must_use]
    pub fn number(self) -> &'static str {
        match self {
            Self::Scorm12 => "1.2",
            Self::Scorm2004 => "2004",
        }
    }
}

impl fmt::Display for ScormVersion {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::Scorm12 => "SCORM 1.2",
            Self::Scorm2004 => "SCORM 2004 4th Edition",
        })
    }
}

/// The editions whose API the page address (`location.search`) asks the page to look
/// for: `lms=scorm12`, `lms=scorm2004`, or `lms=scorm` for either (2004 first). No
/// `lms` parameter, or another value: none, and the page works as outside an LMS.
#[must_use]
pub fn requested(search: &str) -> Vec<ScormVersion> {
    let value = search
        .trim_start_matches('?')
        .split('&')
        .filter_map(|pair| pair.split_once('='))
        .filter(|(name, _)| *name == "lms")
        .map(|(_, value)| value)
        .next_back();
    match value {
        Some("scorm12") => vec![ScormVersion::Scorm12],
        Some("scorm2004") => vec![ScormVersion::Scorm2004],
        Some("scorm") => vec![ScormVersion::Scorm2004, ScormVersion::Scorm12],
        _ => Vec::new(),
    }
}

/// The student as the LMS names them.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Learner {
    /// `cmi.core.student_id` / `cmi.learner_id`: stable per student in the LMS (what
    /// per-student variants are seeded with).
    pub id: String,
    /// `cmi.core.student_name` / `cmi.learner_name` (`Last, First` in most LMSs).
    pub name: String,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_address_asks_for_an_edition_or_none() {
        use ScormVersion::{Scorm12, Scorm2004};
        assert_eq!(requested(""), []);
        assert_eq!(requested("?embed=1"), []);
        assert_eq!(requested("?lms=aicc"), []);
        assert_eq!(requested("lms=scorm2004"), [Scorm2004]);
        assert_eq!(requested("?lms=scorm&x=1"), [Scorm2004, Scorm12]);
        assert_eq!(requested("?lms=scorm2004&lms=scorm12"), [Scorm12]);
    }

    #[test]
    fn each_edition_names_its_own_elements() {
        use ScormVersion::{Scorm12, Scorm2004};
        assert_eq!(Scorm12.method(Method::Terminate), "LMSFinish");
        assert_eq!(Scorm2004.method(Method::GetDiagnostic), "GetDiagnostic");
        assert_eq!(Scorm12.element(Element::LearnerId), "cmi.core.student_id");
        assert_eq!(Scorm2004.element(Element::LearnerName), "cmi.learner_name");
        assert_eq!(Scorm2004.element(Element::SuspendData), "cmi.suspend_data");
        assert_eq!(
            (Scorm12.number(), Scorm2004.suspend_limit()),
            ("1.2", 64_000)
        );
    }
}
