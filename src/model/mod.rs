//! Chain files: the human-writable TOML format (see `docs/chain-format.md`) and the
//! built-in models under `models/`, each read as a [`Model`]: the chain and its words.

mod builtin;
pub mod draft;
pub(crate) mod entries;
mod file;
mod located;
pub mod stored;
pub mod urdf;
pub(crate) mod walk;
mod wording;

#[cfg(test)]
pub(crate) use builtin::builtin_chains;
#[cfg(any(test, not(target_arch = "wasm32")))]
pub(crate) use builtin::with_head;
pub use builtin::{
    builtin, builtin_names, companion, load_builtin, load_builtin_model, Builtin, Companion,
    BUILTIN,
};
pub use draft::{Draft, DraftError, Field, Problem};
pub(crate) use file::line_column;
pub use file::{load, load_model, parse_spec, ModelError, FORMAT_VERSION, MAX_TRANSFORMS};
pub use located::located;
pub use wording::{Model, Wording};
