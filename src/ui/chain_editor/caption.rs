//! The editor's words for the elementary matrices: their captions and their matrices as
//! text. Plain Rust, built and tested natively too (tests/it/draft.rs).

use crate::i18n::Catalogue;
use crate::kinematics::Elementary;

/// The caption of an elementary matrix in the editor's list, in the language of `cat`:
/// `T_Z1 translate x`, `T_Z6 rotate z`.
#[must_use]
pub fn elementary_caption_in(kind: Elementary, cat: &'static Catalogue) -> String {
    let name = [("name", kind.name())];
    match kind {
        Elementary::Z1 => cat.fill("editor.op.z1", &name),
        Elementary::Z2 => cat.fill("editor.op.z2", &name),
        Elementary::Z3 => cat.fill("editor.op.z3", &name),
        Elementary::Z4 => cat.fill("editor.op.z4", &name),
        Elementary::Z5 => cat.fill("editor.op.z5", &name),
        Elementary::Z6 => cat.fill("editor.op.z6", &name),
    }
}

/// The matrix of `kind` with the argument `arg` written in (`x` or `φ` when it is
/// empty), row by row: T_Z6(phi2) has `cos(phi2)`, `-sin(phi2)` in its first row.
#[must_use]
pub fn elementary_matrix_text(kind: Elementary, arg: &str) -> [[String; 4]; 4] {
    let arg = arg.trim();
    let a = match (arg.is_empty(), kind.is_rotation()) {
        (true, true) => "φ".to_string(),
        (true, false) => "x".to_string(),
        (false, _) => arg.to_string(),
    };
    let simple = a
        .chars()
        .all(|c| c.is_alphanumeric() || c == '_' || c == '.');
    let wrapped = if simple { a.clone() } else { format!("({a})") };
    kind.layout().cells(
        "1".to_string(),
        "0".to_string(),
        || wrapped,
        || {
            (
                format!("cos({a})"),
                format!("sin({a})"),
                format!("-sin({a})"),
            )
        },
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::i18n::{catalogue, Language};

    #[test]
    fn captions_are_in_the_readers_language() {
        assert_eq!(
            elementary_caption_in(Elementary::Z6, crate::i18n::english()),
            "T_Z6 rotate z"
        );
        assert_eq!(
            elementary_caption_in(Elementary::Z6, catalogue(Language::Slovak)),
            "T_Z6 rotácia okolo z"
        );
    }
}
