//! The page's panels (shown as tabs, the WAI-ARIA tabs pattern): which there are, how the
//! arrow keys move between their tabs, and which one the page opens on.

use super::parts::EmbedParts;

/// One of the page's panels.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Panel {
    /// The workbench (with the model and exercise pickers and the statement).
    Work,
    /// The chain: its description, elementary matrices and numbers at the current time.
    Chain,
    /// Every step multiplied out.
    Symbolic,
    /// The workspace M reaches.
    Workspace,
    /// The chain editor.
    Editor,
    /// The MATLAB/Octave and Python scripts.
    Exports,
}

impl Panel {
    /// Every panel, in the order of their tabs.
    pub const ALL: [Self; 6] = [
        Self::Work,
        Self::Chain,
        Self::Symbolic,
        Self::Workspace,
        Self::Editor,
        Self::Exports,
    ];

    /// Its name in ids and test ids (`tab-<id>`, `panel-<id>`), and as it is remembered.
    #[must_use]
    pub fn id(self) -> &'static str {
        match self {
            Self::Work => "work",
            Self::Chain => "chain",
            Self::Symbolic => "symbolic",
            Self::Workspace => "workspace",
            Self::Editor => "editor",
            Self::Exports => "exports",
        }
    }

    /// The panel whose [`id`](Self::id) is `id`, if any.
    #[must_use]
    pub fn from_id(id: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|p| p.id() == id)
    }

    /// The panels of a page: all of them, or in the compact embed (`embedded`) the
    /// workbench and the parts its host asked for (never the editor: the host fixes
    /// the chain).
    #[must_use]
    pub fn shown(embedded: bool, parts: EmbedParts) -> Vec<Self> {
        Self::ALL
            .into_iter()
            .filter(|p| match p {
                Self::Work => true,
                Self::Chain => parts.numbers,
                Self::Symbolic => parts.symbolic,
                Self::Workspace => parts.workspace,
                Self::Editor => !embedded,
                Self::Exports => parts.scripts,
            })
            .collect()
    }

    /// The panel a page that reopens where it was left opens on: the one chosen last
    /// (`remembered`, an id) if the page shows it, else the workbench. (A page opened for
    /// an exercise, or embedded, starts at its workbench.)
    #[must_use]
    pub fn opening(remembered: Option<&str>, shown: &[Self]) -> Self {
        remembered
            .and_then(Self::from_id)
            .filter(|p| shown.contains(p))
            .unwrap_or(Self::Work)
    }
}

/// Where an arrow, Home or End key moves in a tab list of `len` tabs from `at`
/// (wrapping at the ends), or `None` for another key.
#[must_use]
pub fn tab_move(key: &str, at: usize, len: usize) -> Option<usize> {
    if len == 0 {
        return None;
    }
    match key {
        "ArrowRight" | "ArrowDown" => Some((at + 1) % len),
        "ArrowLeft" | "ArrowUp" => Some((at + len - 1) % len),
        "Home" => Some(0),
        "End" => Some(len - 1),
        _ => None,
    }
}
