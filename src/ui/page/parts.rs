//! What a host adds to the compact embed (`?embed=1&show=…`, docs/embedding.md).

/// The parts an embedding host adds to the compact page with `&show=…` (a comma list:
/// `numbers`, `symbolic`, `figures`, `joints`, `workspace`, `scripts`; unknown names are
/// ignored). Without it the embedded page shows the statement, the workbench and the
/// view (the 3D view, the player and the trajectory).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct EmbedParts {
    /// The chain and its numbers at the current time.
    pub numbers: bool,
    /// Every step multiplied out (as the exercise allows).
    pub symbolic: bool,
    /// The figure picker: more figures than the trajectory, their exports, the CSV.
    pub figures: bool,
    /// The joint sliders.
    pub joints: bool,
    /// The workspace.
    pub workspace: bool,
    /// The MATLAB/Octave and Python scripts.
    pub scripts: bool,
}

impl EmbedParts {
    /// The parts named by the `show` parameter of the query string `search` (`?a=b&…`).
    #[must_use]
    pub fn from_query(search: &str) -> Self {
        let mut parts = Self::default();
        let query = search.strip_prefix('?').unwrap_or(search);
        for pair in query.split('&') {
            let Some(list) = pair.strip_prefix("show=") else {
                continue;
            };
            let list = list
                .to_ascii_lowercase()
                .replace("%2c", ",")
                .replace("%20", " ");
            for name in list.split([',', '+', ' ']) {
                match name.trim() {
                    "numbers" => parts.numbers = true,
                    "symbolic" => parts.symbolic = true,
                    "figures" => parts.figures = true,
                    "joints" => parts.joints = true,
                    "workspace" => parts.workspace = true,
                    "scripts" => parts.scripts = true,
                    _ => {}
                }
            }
        }
        parts
    }

    /// Every part: the page as it is when not embedded.
    #[must_use]
    pub fn all() -> Self {
        Self {
            numbers: true,
            symbolic: true,
            figures: true,
            joints: true,
            workspace: true,
            scripts: true,
        }
    }
}
