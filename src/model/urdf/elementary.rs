//! Joints as elementary matrices: a joint's origin as translations and rotations
//! T_Z1..T_Z6, its motion about or along ±x, ±y, ±z, fixed joints folded into the next
//! transform, mimic joints as an expression of the joint they follow.

use std::collections::{BTreeMap, BTreeSet};

use super::error::{at, UrdfError};
use super::tree::Path;
use super::xml::{axis_error, JointElement, Kind};
use crate::i18n::{msg, Message};
use crate::symbolic::SNAP_TOLERANCE;

/// One transform T_i,i+1 of the chain: its elementary matrices and what it is in the
/// URDF (for the chain file's comment).
pub(super) struct Transform {
    pub(super) ops: Vec<String>,
    pub(super) comment: String,
}

/// The chain in Brát's matrices.
pub(super) struct Elementary<'a> {
    pub(super) transforms: Vec<Transform>,
    /// The chain's joint coordinates: the name in the chain and the URDF joint.
    pub(super) coordinates: Vec<(String, &'a JointElement)>,
    /// The links of the members, from the base.
    pub(super) members: Vec<String>,
    /// What was read that the file does not say.
    pub(super) notes: Vec<Message>,
}

/// `pi/2`, `-pi`, `3*pi/2` for k quarter turns.
fn quarter_turns(k: i64) -> String {
    crate::symbolic::SnappedAngle {
        written: 0.0,
        quarter_turns: k,
    }
    .read_as()
}

/// The multiple of π/2 within [`SNAP_TOLERANCE`] of `angle`, if any.
fn near_quarter_turn(angle: f64) -> Option<i64> {
    let k = (angle / std::f64::consts::FRAC_PI_2).round();
    let near = (angle - k * std::f64::consts::FRAC_PI_2).abs() < SNAP_TOLERANCE && k.abs() < 1e6;
    // |k| < 1e6: the conversion is exact.
    #[allow(clippy::cast_possible_truncation)]
    near.then_some(k as i64)
}

/// A joint name as a chain name: letters, digits and `_`, not starting with a digit,
/// none of the reserved words.
pub(super) fn identifier(name: &str) -> String {
    let mut out: String = name
        .chars()
        .map(|c| {
            if c.is_alphanumeric() || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    if out.is_empty() || out.starts_with(|c: char| c.is_ascii_digit()) {
        out.insert_str(0, "j_");
    }
    if matches!(out.as_str(), "t" | "pi" | "sin" | "cos" | "tan" | "sqrt") {
        out.push('_');
    }
    out
}

/// The elementary matrix of a motion about or along a coordinate axis, or `None` when
/// the axis is none of ±x, ±y, ±z.
pub(super) fn motion_op(axis: [f64; 3], prismatic: bool, q: &str) -> Option<String> {
    let norm = (axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]).sqrt();
    if norm < 1e-12 {
        return None;
    }
    let unit = axis.map(|a| a / norm);
    let i = (0..3).find(|&i| (unit[i].abs() - 1.0).abs() < 1e-9)?;
    let kind = if prismatic { i + 1 } else { i + 4 };
    let sign = if unit[i] < 0.0 { "-" } else { "" };
    Some(format!("T_Z{kind}({sign}{q})"))
}

/// The origin `xyz rpy` of `j` as T_Z1(x)·T_Z2(y)·T_Z3(z)·T_Z6(yaw)·T_Z5(pitch)·T_Z4(roll),
/// zeros left out, angles near a multiple of π/2 read as it (said in `notes`).
fn origin_ops(j: &JointElement, notes: &mut Vec<Message>) -> Vec<String> {
    let mut ops = Vec::new();
    for ((text, value), kind) in j.xyz.iter().zip(1..) {
        if *value != 0.0 {
            ops.push(format!("T_Z{kind}({text})"));
        }
    }
    let angles = [
        (4, msg("urdf.note.roll")),
        (5, msg("urdf.note.pitch")),
        (6, msg("urdf.note.yaw")),
    ];
    for ((text, value), (kind, what)) in j.rpy.iter().zip(angles).rev() {
        if *value == 0.0 {
            continue;
        }
        let snapped = |read: &str| {
            msg("urdf.note.snapped")
                .with("joint", &j.name)
                .with_message("angle", what.clone())
                .with("text", text)
                .with("read", read)
                .with("tolerance", format!("{SNAP_TOLERANCE:e}"))
        };
        match near_quarter_turn(*value) {
            Some(0) => notes.push(snapped("0")),
            Some(k) => {
                let read = quarter_turns(k);
                if read != *text {
                    notes.push(snapped(&read));
                }
                ops.push(format!("T_Z{kind}({read})"));
            }
            None => ops.push(format!("T_Z{kind}({text})")),
        }
    }
    ops
}

/// The joints of `path` as the chain's transforms, one per moving joint.
pub(super) fn elementary<'a>(path: &Path<'a>) -> Result<Elementary<'a>, UrdfError> {
    let mut notes = Vec::new();
    let mut names_used: BTreeMap<String, String> = BTreeMap::new();
    let mut chain_name = |urdf: &str| -> String {
        if let Some(n) = names_used.get(urdf) {
            return n.clone();
        }
        let mut n = identifier(urdf);
        while names_used.values().any(|v| *v == n) {
            n.push('_');
        }
        names_used.insert(urdf.to_string(), n.clone());
        n
    };
    let movable: BTreeSet<&str> = path
        .joints
        .iter()
        .filter(|j| j.kind != Kind::Fixed && j.mimic.is_none())
        .map(|j| j.name.as_str())
        .collect();

    let mut transforms: Vec<Transform> = Vec::new();
    let mut pending: Vec<String> = Vec::new();
    let mut pending_fixed: Vec<String> = Vec::new();
    let mut coordinates: Vec<(String, &JointElement)> = Vec::new();
    let mut members = vec![path.base.clone()];
    for &j in &path.joints {
        let mut ops = origin_ops(j, &mut notes);
        if j.kind == Kind::Fixed {
            pending.extend(ops);
            pending_fixed.push(j.name.clone());
            continue;
        }
        let argument = match &j.mimic {
            Some(m) if movable.contains(m.joint.as_str()) => {
                let followed = chain_name(&m.joint);
                let k = m.multiplier.1;
                let mut e = if k == 1.0 {
                    followed.clone()
                } else if k == -1.0 {
                    format!("-{followed}")
                } else {
                    format!("{}*{followed}", m.multiplier.0)
                };
                if m.offset.1 != 0.0 {
                    let (sign, magnitude) = match m.offset.0.strip_prefix('-') {
                        Some(rest) => ("-", rest.to_string()),
                        None => ("+", m.offset.0.clone()),
                    };
                    e = format!("{e} {sign} {magnitude}");
                }
                notes.push(
                    msg("urdf.note.mimics")
                        .with("joint", &j.name)
                        .with("followed", &m.joint)
                        .with("expression", &e),
                );
                if e.contains(' ') {
                    format!("({e})")
                } else {
                    e
                }
            }
            other => {
                if let Some(m) = other {
                    notes.push(
                        msg("urdf.note.mimics_outside")
                            .with("joint", &j.name)
                            .with("followed", &m.joint),
                    );
                }
                let q = chain_name(&j.name);
                coordinates.push((q.clone(), j));
                q
            }
        };
        let prismatic = j.kind == Kind::Prismatic;
        let Some(motion) = motion_op(j.axis, prismatic, &argument) else {
            return Err(axis_error(j));
        };
        ops.push(motion);
        let mut all = std::mem::take(&mut pending);
        all.extend(ops);
        let from = members.last().cloned().unwrap_or_default();
        let mut comment = format!(
            "{from} → {} by the {} joint '{}'",
            j.child,
            j.kind.keyword(),
            j.name
        );
        if !pending_fixed.is_empty() {
            comment.push_str(&format!(
                " (the fixed joint{} '{}' folded in)",
                if pending_fixed.len() > 1 { "s" } else { "" },
                pending_fixed.join("', '")
            ));
            pending_fixed.clear();
        }
        transforms.push(Transform { ops: all, comment });
        members.push(j.child.clone());
    }
    if transforms.is_empty() {
        return Err(at(
            0,
            "",
            msg("urdf.error.nothing_moves")
                .with("base", &path.base)
                .with("tip", &path.tip),
        ));
    }
    if !pending.is_empty() || !pending_fixed.is_empty() {
        if let Some(last) = transforms.last_mut() {
            last.ops.extend(std::mem::take(&mut pending));
            last.comment.push_str(&format!(
                ", then to {} by the fixed joint{} '{}'",
                path.tip,
                if pending_fixed.len() > 1 { "s" } else { "" },
                pending_fixed.join("', '")
            ));
        }
        if let Some(m) = members.last_mut() {
            m.clone_from(&path.tip);
        }
    }
    Ok(Elementary {
        transforms,
        coordinates,
        members,
        notes,
    })
}
