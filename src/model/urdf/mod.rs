//! URDF robot descriptions as chain files: each joint between a base link and a tip link
//! becomes elementary matrices in Brát's notation (see `docs/chain-format.md`, "From a
//! URDF file").
//!
//! A joint's `<origin xyz rpy>` is T_Z1(x)·T_Z2(y)·T_Z3(z)·T_Z6(yaw)·T_Z5(pitch)·T_Z4(roll)
//! (zeros left out), its motion about or along ±x, ±y, ±z is T_Z4/5/6(±q) or
//! T_Z1/2/3(±d). Fixed joints fold into the next transform (the last ones into the last
//! transform), continuous joints are revolute joints without limits, limits become the
//! joint's range, mimic joints an expression of the joint they follow. An rpy angle
//! within [`SNAP_TOLERANCE`](crate::symbolic::SNAP_TOLERANCE) of a multiple of π/2 (`1.570796325`) is written as that
//! multiple (`pi/2`), and said so. Visuals, collisions, inertials and meshes are not
//! kinematics: they are ignored, and said so once.

mod elementary;
mod error;
mod tree;
mod write;
mod xml;

pub use error::{too_big, UrdfError};

use crate::i18n::{msg, Message};
use crate::text::comma_separated;
use error::at;

/// The largest URDF file read: a description of an arm is a few kilobytes; anything
/// this large is not one (and a page must not hang on it).
pub const MAX_URDF_BYTES: usize = 1_000_000;

/// What to import: the chain from `base` to `tip` (links), with M at `point` in the tip
/// frame.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct UrdfOptions {
    /// The base link (default: the root link).
    pub base: Option<String>,
    /// The tip link (default: the only leaf below the base).
    pub tip: Option<String>,
    /// M in the tip link's frame (default: its origin).
    pub point: Option<[f64; 3]>,
}

/// A chain read from a URDF file.
#[derive(Debug, Clone, PartialEq)]
pub struct UrdfChain {
    /// The chain file (TOML), ready for [`load`](super::load).
    pub toml: String,
    /// What the reader did that the file does not say: angles read as multiples of π/2,
    /// elements ignored, mimic joints (`urdf.note.*` messages).
    pub notes: Vec<Message>,
    /// The links of the members, from the base: member i is `members[i - 1]`.
    pub members: Vec<String>,
}

/// Reads a URDF file and writes the chain from the base to the tip as a chain file.
///
/// # Errors
/// A [`UrdfError`] with the line and the element: not XML, no `<robot>`, a joint with an
/// unknown type or an axis that is not ±x, ±y or ±z, a link with two parents, a cycle, a
/// joint naming a link that is not declared, a base or tip that does not exist (or a tip
/// not below the base), several leaves and no tip chosen, a file over 1 MB.
///
/// # Examples
/// ```
/// use chainlab::model::urdf::{import_urdf, UrdfOptions};
/// let urdf = r#"<robot name="arm">
///   <link name="base"/><link name="upper"/>
///   <joint name="shoulder" type="revolute">
///     <parent link="base"/><child link="upper"/>
///     <origin xyz="0 0 0.5" rpy="1.570796325 0 0"/>
///     <axis xyz="0 0 1"/>
///     <limit lower="-1.5" upper="1.5" effort="1" velocity="1"/>
///   </joint>
/// </robot>"#;
/// let imported = import_urdf(urdf, &UrdfOptions::default())?;
/// assert!(imported.toml.contains(r#"ops = ["T_Z3(0.5)", "T_Z4(pi/2)", "T_Z6(shoulder)"]"#));
/// let chain = chainlab::model::load(&imported.toml)?;
/// assert_eq!(chain.joints()[0].range, Some((-1.5, 1.5)));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn import_urdf(text: &str, options: &UrdfOptions) -> Result<UrdfChain, UrdfError> {
    let robot = xml::read_robot(text)?;
    let path = tree::path(&robot, options)?;
    let chain = elementary::elementary(&path)?;
    let mut notes = chain.notes.clone();
    if !robot.ignored.is_empty() {
        let parts = comma_separated(robot.ignored.iter().map(|(what, n)| format!("{n} {what}")));
        notes.push(
            msg("urdf.note.ignored")
                .counted(robot.ignored.values().sum())
                .with("parts", parts),
        );
    }
    let toml = write::chain_file(
        &robot.name,
        (&path.base, &path.tip),
        &chain,
        &notes,
        options.point.unwrap_or([0.0; 3]),
    );
    // The result must be a chain this build reads: anything else is a bug here, said as
    // an error rather than a file that will not load.
    if let Err(e) = super::load(&toml) {
        return Err(at(0, "", msg("urdf.error.does_not_load").with("error", e)));
    }
    Ok(UrdfChain {
        toml,
        notes,
        members: chain.members,
    })
}

/// A URDF file as a draft for the page's chain editor: [`import_urdf`], then the chain
/// as the editor edits it, with the notes.
///
/// # Errors
/// As for [`import_urdf`].
pub fn urdf_draft(
    text: &str,
    options: &UrdfOptions,
) -> Result<(super::Draft, UrdfChain), UrdfError> {
    let imported = import_urdf(text, options)?;
    let chain = super::load(&imported.toml)
        .map_err(|e| at(0, "", msg("urdf.error.does_not_load").with("error", e)))?;
    Ok((super::Draft::from_chain(&chain), imported))
}
