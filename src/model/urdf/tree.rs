//! The robot as a tree: every joint's links declared, one parent per link, no cycle; the
//! base and the tip (given or found), and the joints between them.

use std::collections::{BTreeMap, BTreeSet};

use super::error::{at, UrdfError};
use super::xml::{JointElement, Robot};
use super::UrdfOptions;
use crate::i18n::msg;

/// The chain chosen in the tree: its base and tip links and the joints from one to the
/// other.
pub(super) struct Path<'a> {
    pub(super) base: String,
    pub(super) tip: String,
    pub(super) joints: Vec<&'a JointElement>,
}

/// Checks that the robot is a tree and finds the path from the base to the tip.
pub(super) fn path<'a>(robot: &'a Robot, options: &UrdfOptions) -> Result<Path<'a>, UrdfError> {
    let links = &robot.links;
    let joints = &robot.joints;
    // Every joint's links are declared; every link has at most one parent.
    let mut parent_joint: BTreeMap<&str, usize> = BTreeMap::new();
    let mut names: BTreeMap<&str, usize> = BTreeMap::new();
    for (i, j) in joints.iter().enumerate() {
        if let Some(&first) = names.get(j.name.as_str()) {
            return Err(at(
                j.line,
                &j.tag,
                msg("urdf.error.joint_twice")
                    .with("name", &j.name)
                    .with("first", joints[first].line),
            ));
        }
        names.insert(&j.name, i);
        let undeclared = if links.contains_key(&j.parent) {
            (!links.contains_key(&j.child))
                .then(|| msg("urdf.error.child_undeclared").with("link", &j.child))
        } else {
            Some(msg("urdf.error.parent_undeclared").with("link", &j.parent))
        };
        if let Some(message) = undeclared {
            return Err(at(j.line, &j.tag, message));
        }
        if j.parent == j.child {
            return Err(at(
                j.line,
                &j.tag,
                msg("urdf.error.own_parent").with("link", &j.child),
            ));
        }
        if let Some(&other) = parent_joint.get(j.child.as_str()) {
            let o = &joints[other];
            return Err(at(
                j.line,
                &j.tag,
                msg("urdf.error.two_parents")
                    .with("link", &j.child)
                    .with("parent", &j.parent)
                    .with("other", &o.parent)
                    .with("joint", &o.name)
                    .with("line", o.line),
            ));
        }
        parent_joint.insert(&j.child, i);
    }
    // A cycle: following the parents from some link comes back to it.
    for start in links.keys() {
        let mut seen = BTreeSet::new();
        let mut link = start.as_str();
        while let Some(&i) = parent_joint.get(link) {
            if !seen.insert(link) {
                let j = &joints[i];
                return Err(at(
                    j.line,
                    &j.tag,
                    msg("urdf.error.cycle").with("link", link),
                ));
            }
            link = &joints[i].parent;
        }
    }
    let all_links: Vec<&str> = links.keys().map(String::as_str).collect();
    let all_links = all_links.join(", ");
    let missing = |name: &str, tip: bool| {
        let message = if tip {
            msg("urdf.error.no_tip")
        } else {
            msg("urdf.error.no_base")
        };
        at(0, "", message.with("name", name).with("links", &all_links))
    };

    let base = match &options.base {
        Some(b) if links.contains_key(b) => b.clone(),
        Some(b) => return Err(missing(b, false)),
        None => {
            let roots: Vec<&str> = links
                .keys()
                .filter(|l| !parent_joint.contains_key(l.as_str()))
                .map(String::as_str)
                .collect();
            match roots.as_slice() {
                [r] => (*r).to_string(),
                [] => return Err(at(0, "", msg("urdf.error.no_root"))),
                many => {
                    return Err(at(
                        0,
                        "",
                        msg("urdf.error.several_roots").with("roots", many.join(", ")),
                    ))
                }
            }
        }
    };
    // The links below the base, and the leaves among them.
    let below = |link: &str| -> bool {
        let mut l = link;
        loop {
            if l == base {
                return true;
            }
            match parent_joint.get(l) {
                Some(&i) => l = &joints[i].parent,
                None => return false,
            }
        }
    };
    let tip = match &options.tip {
        Some(t) if !links.contains_key(t) => return Err(missing(t, true)),
        Some(t) if !below(t) => {
            return Err(at(
                0,
                "",
                msg("urdf.error.not_below")
                    .with("tip", t)
                    .with("base", &base),
            ))
        }
        Some(t) => t.clone(),
        None => {
            let has_child: BTreeSet<&str> = joints.iter().map(|j| j.parent.as_str()).collect();
            let leaves: Vec<String> = links
                .keys()
                .filter(|l| !has_child.contains(l.as_str()) && below(l))
                .cloned()
                .collect();
            match leaves.as_slice() {
                [l] => l.clone(),
                _ => {
                    let mut e = at(
                        0,
                        "",
                        msg("urdf.error.several_leaves")
                            .with("base", &base)
                            .with("leaves", leaves.join(", ")),
                    );
                    e.leaves = leaves;
                    return Err(e);
                }
            }
        }
    };

    // The joints from the base to the tip.
    let mut path: Vec<&JointElement> = Vec::new();
    let mut link = tip.as_str();
    while link != base {
        let Some(&i) = parent_joint.get(link) else {
            break;
        };
        path.push(&joints[i]);
        link = &joints[i].parent;
    }
    path.reverse();
    Ok(Path {
        base,
        tip,
        joints: path,
    })
}
