//! Reading the XML: the `<robot>`'s links and joints as written (names, origins, axes,
//! limits, mimics, with their lines), and what is not kinematics, counted.

use std::collections::BTreeMap;

use super::error::{at, too_big, UrdfError};
use super::MAX_URDF_BYTES;
use crate::i18n::{msg, Message};

/// How a joint moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Kind {
    Revolute,
    Continuous,
    Prismatic,
    Fixed,
}

impl Kind {
    /// The URDF keyword (`revolute`).
    pub(super) fn keyword(self) -> &'static str {
        match self {
            Self::Revolute => "revolute",
            Self::Continuous => "continuous",
            Self::Prismatic => "prismatic",
            Self::Fixed => "fixed",
        }
    }
}

/// `<joint>` as read.
#[derive(Debug, Clone)]
pub(super) struct JointElement {
    pub(super) name: String,
    pub(super) kind: Kind,
    pub(super) parent: String,
    pub(super) child: String,
    /// xyz and rpy as written (text and value).
    pub(super) xyz: [(String, f64); 3],
    pub(super) rpy: [(String, f64); 3],
    pub(super) axis: [f64; 3],
    pub(super) limit: Option<(f64, f64)>,
    pub(super) mimic: Option<Mimic>,
    pub(super) line: usize,
    pub(super) tag: String,
}

/// `<mimic joint multiplier offset>` as read.
#[derive(Debug, Clone)]
pub(super) struct Mimic {
    pub(super) joint: String,
    pub(super) multiplier: (String, f64),
    pub(super) offset: (String, f64),
}

/// The `<robot>` as read.
#[derive(Debug, Clone)]
pub(super) struct Robot {
    /// Its name (`robot` when it has none).
    pub(super) name: String,
    /// Every link and the line it is declared on.
    pub(super) links: BTreeMap<String, usize>,
    /// Every joint, in the file's order.
    pub(super) joints: Vec<JointElement>,
    /// Elements that are not kinematics, counted by name (`visual`, `transmission`).
    pub(super) ignored: BTreeMap<&'static str, usize>,
}

fn line_of(doc: &roxmltree::Document<'_>, node: roxmltree::Node<'_, '_>) -> usize {
    doc.text_pos_at(node.range().start).row as usize
}

/// `<joint name="j1">`, as the element is written (its name, if any).
fn tag_of(node: roxmltree::Node<'_, '_>) -> String {
    match node.attribute("name") {
        Some(name) => format!("<{} name=\"{name}\">", node.tag_name().name()),
        None => format!("<{}>", node.tag_name().name()),
    }
}

/// Where a value is read: the line, and the element as written (`<joint name="j1">`),
/// which every error about it names.
#[derive(Clone, Copy)]
struct Here<'a> {
    line: usize,
    tag: &'a str,
}

impl<'a> Here<'a> {
    /// Where `node` starts, in the element `tag`.
    fn of(doc: &roxmltree::Document<'_>, node: roxmltree::Node<'_, '_>, tag: &'a str) -> Self {
        Self {
            line: line_of(doc, node),
            tag,
        }
    }

    /// The error `message` here.
    fn error(self, message: Message) -> UrdfError {
        at(self.line, self.tag, message)
    }
}

/// Three numbers, as written and as values: `xyz="0 0 0.6718"`.
fn triple(text: &str, what: &str, here: Here<'_>) -> Result<[(String, f64); 3], UrdfError> {
    let parts: Vec<&str> = text.split_whitespace().collect();
    if parts.len() != 3 {
        return Err(here.error(
            msg("urdf.error.three_numbers")
                .with("what", what)
                .with("text", text),
        ));
    }
    let mut out: [(String, f64); 3] = Default::default();
    for (slot, part) in out.iter_mut().zip(parts) {
        *slot = number(part, what, here)?;
    }
    Ok(out)
}

fn number(text: &str, what: &str, here: Here<'_>) -> Result<(String, f64), UrdfError> {
    let value: f64 = text
        .parse()
        .ok()
        .filter(|v: &f64| v.is_finite())
        .ok_or_else(|| {
            here.error(
                msg("urdf.error.not_finite")
                    .with("what", what)
                    .with("text", text),
            )
        })?;
    // As written, in the chain syntax: no leading '+', a leading '.' given its 0.
    let mut written = text.trim_start_matches('+').to_string();
    if written.starts_with('.') {
        written.insert(0, '0');
    } else if written.starts_with("-.") {
        written.insert(1, '0');
    }
    if crate::expr::parse(&written).is_err() {
        written = format!("{value}");
    }
    Ok((written, value))
}

fn attribute<'a>(
    node: roxmltree::Node<'a, '_>,
    name: &str,
    here: Here<'_>,
) -> Result<&'a str, UrdfError> {
    node.attribute(name)
        .ok_or_else(|| here.error(msg("urdf.error.attribute_missing").with("name", name)))
}

/// The child element `<name>` and its `link` attribute (`<parent link="base"/>`).
fn link_of(
    doc: &roxmltree::Document<'_>,
    joint: roxmltree::Node<'_, '_>,
    name: &str,
    tag: &str,
) -> Result<String, UrdfError> {
    let node = joint
        .children()
        .find(|c| c.has_tag_name(name))
        .ok_or_else(|| {
            Here::of(doc, joint, tag).error(msg("urdf.error.link_missing").with("name", name))
        })?;
    Ok(attribute(node, "link", Here::of(doc, node, tag))?.to_string())
}

/// The message for an axis along no coordinate axis.
pub(super) fn axis_error(j: &JointElement) -> UrdfError {
    at(
        j.line,
        &j.tag,
        msg("urdf.error.axis")
            .with("x", j.axis[0])
            .with("y", j.axis[1])
            .with("z", j.axis[2]),
    )
}

fn read_joint(
    doc: &roxmltree::Document<'_>,
    node: roxmltree::Node<'_, '_>,
) -> Result<JointElement, UrdfError> {
    let line = line_of(doc, node);
    let tag = tag_of(node);
    let here = Here { line, tag: &tag };
    let name = attribute(node, "name", here)?.to_string();
    let kind = match attribute(node, "type", here)? {
        "revolute" => Kind::Revolute,
        "continuous" => Kind::Continuous,
        "prismatic" => Kind::Prismatic,
        "fixed" => Kind::Fixed,
        other @ ("floating" | "planar") => {
            return Err(here.error(msg("urdf.error.several_coordinates").with("kind", other)))
        }
        other => return Err(here.error(msg("urdf.error.unknown_type").with("kind", other))),
    };
    let parent = link_of(doc, node, "parent", &tag)?;
    let child = link_of(doc, node, "child", &tag)?;
    let zero = || {
        [
            ("0".to_string(), 0.0),
            ("0".to_string(), 0.0),
            ("0".to_string(), 0.0),
        ]
    };
    let (mut xyz, mut rpy) = (zero(), zero());
    let mut axis = [1.0, 0.0, 0.0];
    let mut limit = None;
    let mut mimic = None;
    for c in node.children().filter(roxmltree::Node::is_element) {
        let here = Here::of(doc, c, &tag);
        match c.tag_name().name() {
            "origin" => {
                if let Some(t) = c.attribute("xyz") {
                    xyz = triple(t, "xyz", here)?;
                }
                if let Some(t) = c.attribute("rpy") {
                    rpy = triple(t, "rpy", here)?;
                }
            }
            "axis" => {
                if let Some(t) = c.attribute("xyz") {
                    let a = triple(t, "axis xyz", here)?;
                    axis = [a[0].1, a[1].1, a[2].1];
                }
            }
            "limit" => {
                let bound = |name: &str| -> Result<Option<f64>, UrdfError> {
                    c.attribute(name)
                        .map(|t| number(t, name, here).map(|(_, v)| v))
                        .transpose()
                };
                let (lower, upper) = (bound("lower")?, bound("upper")?);
                let (lower, upper) = (lower.unwrap_or(0.0), upper.unwrap_or(0.0));
                if lower > upper {
                    return Err(here.error(
                        msg("urdf.error.limit_order")
                            .with("lower", lower)
                            .with("upper", upper),
                    ));
                }
                // lower = upper (URDF's default 0, 0) is no range at all.
                limit = (lower < upper).then_some((lower, upper));
            }
            "mimic" => {
                let joint = attribute(c, "joint", here)?.to_string();
                let value = |name: &str, default: &str| {
                    number(c.attribute(name).unwrap_or(default), name, here)
                };
                mimic = Some(Mimic {
                    joint,
                    multiplier: value("multiplier", "1")?,
                    offset: value("offset", "0")?,
                });
            }
            _ => {}
        }
    }
    let joint = JointElement {
        name,
        kind,
        parent,
        child,
        xyz,
        rpy,
        axis,
        limit,
        mimic,
        line,
        tag,
    };
    if kind != Kind::Fixed && super::elementary::motion_op(axis, false, "q").is_none() {
        return Err(axis_error(&joint));
    }
    Ok(joint)
}

/// Reads the file's `<robot>`: its links and joints.
pub(super) fn read_robot(text: &str) -> Result<Robot, UrdfError> {
    if text.len() > MAX_URDF_BYTES {
        return Err(at(0, "", too_big(text.len() as f64)));
    }
    let doc = roxmltree::Document::parse(text).map_err(|e| {
        let pos = e.pos();
        at(
            pos.row as usize,
            "",
            msg("urdf.error.not_xml")
                .with("column", pos.col)
                .with("error", e),
        )
    })?;
    let robot = doc.root_element();
    if !robot.has_tag_name("robot") {
        return Err(at(
            line_of(&doc, robot),
            &tag_of(robot),
            msg("urdf.error.not_robot"),
        ));
    }
    let name = robot.attribute("name").unwrap_or("robot").to_string();

    let mut links: BTreeMap<String, usize> = BTreeMap::new();
    let mut joints: Vec<JointElement> = Vec::new();
    let mut ignored: BTreeMap<&'static str, usize> = BTreeMap::new();
    for node in robot.children().filter(roxmltree::Node::is_element) {
        let line = line_of(&doc, node);
        match node.tag_name().name() {
            "link" => {
                let tag = tag_of(node);
                let here = Here { line, tag: &tag };
                let name = attribute(node, "name", here)?.to_string();
                if let Some(first) = links.insert(name.clone(), line) {
                    return Err(here.error(
                        msg("urdf.error.link_twice")
                            .with("name", name)
                            .with("first", first),
                    ));
                }
                for d in node.descendants().filter(roxmltree::Node::is_element) {
                    let n = match d.tag_name().name() {
                        "visual" => "visual",
                        "collision" => "collision",
                        "inertial" => "inertial",
                        "mesh" => "mesh",
                        _ => continue,
                    };
                    *ignored.entry(n).or_default() += 1;
                }
            }
            "joint" => joints.push(read_joint(&doc, node)?),
            other => {
                let other = match other {
                    "transmission" => "transmission",
                    "gazebo" => "gazebo",
                    "material" => "material",
                    _ => "other",
                };
                *ignored.entry(other).or_default() += 1;
            }
        }
    }
    Ok(Robot {
        name,
        links,
        joints,
        ignored,
    })
}
