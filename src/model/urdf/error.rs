//! What is wrong with a URDF file, and where: a catalogue message with the line and the
//! element, shown in the reader's language on the page and in English by the CLI.

use std::fmt;

use crate::i18n::{english, Catalogue, Message};

/// A problem in a URDF file, and where.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UrdfError {
    /// 1-based line (0 when the problem is not at one place: the file's size, the tip).
    pub line: usize,
    /// The element, as written: `<joint name="j1">` (empty when not at one).
    pub element: String,
    /// What is wrong (a `urdf.error.*` message).
    pub message: Message,
    /// When the tip must be chosen (several leaves), the links to choose from.
    pub leaves: Vec<String>,
}

impl UrdfError {
    /// The line, the element and what is wrong, in the language of `cat` (what
    /// `Display` writes in English).
    #[must_use]
    pub fn describe(&self, cat: &'static Catalogue) -> String {
        let message = self.message.render(cat);
        let line = self.line.to_string();
        match (self.line, self.element.is_empty()) {
            (0, true) => message,
            (0, false) => cat.fill(
                "urdf.error.at_element",
                &[("element", self.element.as_str()), ("message", &message)],
            ),
            (_, true) => cat.fill(
                "urdf.error.at_line",
                &[("line", line.as_str()), ("message", &message)],
            ),
            (_, false) => cat.fill(
                "urdf.error.at_line_element",
                &[
                    ("line", line.as_str()),
                    ("element", &self.element),
                    ("message", &message),
                ],
            ),
        }
    }
}

impl fmt::Display for UrdfError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.describe(english()))
    }
}

impl std::error::Error for UrdfError {}

/// The error `message` at `line` in the element `tag` (0 and "" when at no one place).
pub(super) fn at(line: usize, tag: &str, message: Message) -> UrdfError {
    UrdfError {
        line,
        element: tag.to_string(),
        message,
        leaves: Vec::new(),
    }
}

/// The message for a file of `bytes` bytes, over [`MAX_URDF_BYTES`](super::MAX_URDF_BYTES).
#[must_use]
pub fn too_big(bytes: f64) -> Message {
    crate::i18n::msg("urdf.error.too_big").with("size", format!("{:.1}", bytes / 1e6))
}
