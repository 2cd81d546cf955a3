#![doc = include_str!("../README.md")]
#![warn(missing_docs)]
#![warn(clippy::unwrap_used, clippy::expect_used)]

/// The files of a folder of the repository compiled in, as a table:
/// `shipped_files!(Builtin, "models", "rr-paper", "scara")` is
/// `&[Builtin { name: "rr-paper", source: <models/rr-paper.toml> }, …]`.
macro_rules! shipped_files {
    ($ty:ident, $dir:literal, $($name:literal),* $(,)?) => {
        &[$($ty {
            name: $name,
            source: include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/", $dir, "/", $name, ".toml")),
        },)*]
    };
}

pub mod api;
pub mod bench;
#[cfg(target_arch = "wasm32")]
pub mod bench_page;
pub mod check;
pub mod exercise;
pub mod export;
pub mod expr;
pub mod i18n;
#[cfg(target_arch = "wasm32")]
pub mod js_api;
pub mod kinematics;
pub mod lms;
mod markup;
pub mod model;
pub mod plot;
pub mod report;
pub mod scene;
pub mod steps;
pub mod symbolic;
mod text;
#[cfg(target_arch = "wasm32")]
pub mod ui;
/// The page's plain-Rust parts, built and tested natively too (the page itself, [`ui`]
/// on wasm32, is Leptos): how numbers are printed, the typed time, the page's state, the
/// chain editor's words for the elementary matrices.
#[cfg(not(target_arch = "wasm32"))]
pub mod ui {
    /// The chain editor's words for the elementary matrices.
    pub mod chain_editor {
        pub mod caption;
    }
    pub mod format;
    pub mod page;
    pub mod time_input;
}
pub mod workbench;
