//! URDF robot descriptions as chain files: each joint between a base link and a tip link
//! becomes elementary matrices in Brát's notation (see `docs/chain-format.md`, "From a
//! URDF file").
//!
//! A joint's `<origin xyz rpy>` is T_Z1(x)·T_Z2(y)·T_Z3(z)·T_Z6(yaw)·T_Z5(pitch)·T_Z4(roll)
//! (zeros left out), its motion about or along ±x, ±y, ±z is T_Z4/5/6(±q) or
//! T_Z1/2/3(±d). Fixed joints fold into the next transform (the last ones into the last
//! transform), continuous joints are revolute joints without limits, limits become the
//! joint's range, mimic joints an expression of the joint they follow. An rpy angle
//! within [`SNAP_TOLERANCE`] of a multiple of π/2 (`1.570796325`) is written as that
//! multiple (`pi/2`), and said so. Visuals, collisions, inertials and meshes are not
//! kinematics: they are ignored, and said so once.

use std::collections::{BTreeMap, BTreeSet};
use std::fmt;

use crate::symbolic::SNAP_TOLERANCE;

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
    /// elements ignored, mimic joints.
    pub notes: Vec<String>,
    /// The links of the members, from the base: member i is `members[i - 1]`.
    pub members: Vec<String>,
}

/// A problem in a URDF file, and where.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UrdfError {
    /// 1-based line (0 when the problem is not at one place: the file's size, the tip).
    pub line: usize,
    /// The element, as written: `<joint name="j1">` (empty when not at one).
    pub element: String,
    /// What is wrong.
    pub message: String,
    /// When the tip must be chosen (several leaves), the links to choose from.
    pub leaves: Vec<String>,
}

impl fmt::Display for UrdfError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (self.line, self.element.is_empty()) {
            (0, true) => f.write_str(&self.message),
            (0, false) => write!(f, "{}: {}", self.element, self.message),
            (line, true) => write!(f, "line {line}: {}", self.message),
            (line, false) => write!(f, "line {line}, {}: {}", self.element, self.message),
        }
    }
}

impl std::error::Error for UrdfError {}

/// How a joint moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    Revolute,
    Continuous,
    Prismatic,
    Fixed,
}

/// `<joint>` as read.
#[derive(Debug, Clone)]
struct JointElement {
    name: String,
    kind: Kind,
    parent: String,
    child: String,
    /// xyz and rpy as written (text and value).
    xyz: [(String, f64); 3],
    rpy: [(String, f64); 3],
    axis: [f64; 3],
    limit: Option<(f64, f64)>,
    mimic: Option<Mimic>,
    line: usize,
    tag: String,
}

#[derive(Debug, Clone)]
struct Mimic {
    joint: String,
    multiplier: (String, f64),
    offset: (String, f64),
}

fn at(line: usize, tag: &str, message: impl Into<String>) -> UrdfError {
    UrdfError {
        line,
        element: tag.to_string(),
        message: message.into(),
        leaves: Vec::new(),
    }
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

/// Three numbers, as written and as values: `xyz="0 0 0.6718"`.
fn triple(text: &str, what: &str, line: usize, tag: &str) -> Result<[(String, f64); 3], UrdfError> {
    let parts: Vec<&str> = text.split_whitespace().collect();
    if parts.len() != 3 {
        return Err(at(
            line,
            tag,
            format!("{what}=\"{text}\" must be three numbers"),
        ));
    }
    let mut out: [(String, f64); 3] = Default::default();
    for (slot, part) in out.iter_mut().zip(parts) {
        *slot = number(part, what, line, tag)?;
    }
    Ok(out)
}

fn number(text: &str, what: &str, line: usize, tag: &str) -> Result<(String, f64), UrdfError> {
    let value: f64 = text
        .parse()
        .ok()
        .filter(|v: &f64| v.is_finite())
        .ok_or_else(|| {
            at(
                line,
                tag,
                format!("{what}: '{text}' is not a finite number"),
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
    line: usize,
    tag: &str,
) -> Result<&'a str, UrdfError> {
    node.attribute(name)
        .ok_or_else(|| at(line, tag, format!("the attribute {name} is missing")))
}

/// The child element `<name>` and its `link` attribute (`<parent link="base"/>`).
fn link_of(
    doc: &roxmltree::Document<'_>,
    joint: roxmltree::Node<'_, '_>,
    name: &str,
    tag: &str,
) -> Result<String, UrdfError> {
    let line = line_of(doc, joint);
    let node = joint
        .children()
        .find(|c| c.has_tag_name(name))
        .ok_or_else(|| at(line, tag, format!("<{name} link=\"...\"/> is missing")))?;
    Ok(attribute(node, "link", line_of(doc, node), tag)?.to_string())
}

fn read_joint(
    doc: &roxmltree::Document<'_>,
    node: roxmltree::Node<'_, '_>,
) -> Result<JointElement, UrdfError> {
    let line = line_of(doc, node);
    let tag = tag_of(node);
    let name = attribute(node, "name", line, &tag)?.to_string();
    let kind = match attribute(node, "type", line, &tag)? {
        "revolute" => Kind::Revolute,
        "continuous" => Kind::Continuous,
        "prismatic" => Kind::Prismatic,
        "fixed" => Kind::Fixed,
        other @ ("floating" | "planar") => {
            return Err(at(
                line,
                &tag,
                format!("a {other} joint moves in more than one coordinate: an open chain of Brát's matrices has one per joint (revolute, continuous, prismatic or fixed)"),
            ))
        }
        other => {
            return Err(at(
                line,
                &tag,
                format!("unknown joint type '{other}' (URDF's are revolute, continuous, prismatic, fixed, floating and planar)"),
            ))
        }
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
        let cl = line_of(doc, c);
        match c.tag_name().name() {
            "origin" => {
                if let Some(t) = c.attribute("xyz") {
                    xyz = triple(t, "xyz", cl, &tag)?;
                }
                if let Some(t) = c.attribute("rpy") {
                    rpy = triple(t, "rpy", cl, &tag)?;
                }
            }
            "axis" => {
                if let Some(t) = c.attribute("xyz") {
                    let a = triple(t, "axis xyz", cl, &tag)?;
                    axis = [a[0].1, a[1].1, a[2].1];
                }
            }
            "limit" => {
                let bound = |name: &str| -> Result<Option<f64>, UrdfError> {
                    c.attribute(name)
                        .map(|t| number(t, name, cl, &tag).map(|(_, v)| v))
                        .transpose()
                };
                let (lower, upper) = (bound("lower")?, bound("upper")?);
                let (lower, upper) = (lower.unwrap_or(0.0), upper.unwrap_or(0.0));
                if lower > upper {
                    return Err(at(
                        cl,
                        &tag,
                        format!("the limit's lower {lower} is above its upper {upper}"),
                    ));
                }
                // lower = upper (URDF's default 0, 0) is no range at all.
                limit = (lower < upper).then_some((lower, upper));
            }
            "mimic" => {
                let joint = attribute(c, "joint", cl, &tag)?.to_string();
                let value = |name: &str, default: &str| {
                    number(c.attribute(name).unwrap_or(default), name, cl, &tag)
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
    if kind != Kind::Fixed && motion_op(axis, false, "q").is_none() {
        return Err(at(
            line,
            &tag,
            format!(
                "the axis ({} {} {}) is not along x, y or z (±): Brát's elementary matrices move about or along a coordinate axis",
                axis[0], axis[1], axis[2]
            ),
        ));
    }
    Ok(JointElement {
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
    })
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
fn identifier(name: &str) -> String {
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
fn motion_op(axis: [f64; 3], prismatic: bool, q: &str) -> Option<String> {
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

/// A number for the chain file (shortest text that reads back as the same f64).
fn toml_number(x: f64) -> String {
    let text = format!("{x}");
    if text.contains(['.', 'e', 'E']) || text.contains("inf") || text.contains("NaN") {
        text
    } else {
        format!("{text}.0")
    }
}

fn quoted(text: &str) -> String {
    let mut out = String::from("\"");
    for c in text.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if c.is_control() => out.push(' '),
            c => out.push(c),
        }
    }
    out.push('"');
    out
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
    if text.len() > MAX_URDF_BYTES {
        return Err(at(
            0,
            "",
            format!(
                "the file is {:.1} MB: a URDF file may be at most 1 MB (a robot arm's description is a few kilobytes)",
                text.len() as f64 / 1e6
            ),
        ));
    }
    let doc = roxmltree::Document::parse(text).map_err(|e| {
        let pos = e.pos();
        at(
            pos.row as usize,
            "",
            format!("this is not XML (column {}): {e}", pos.col),
        )
    })?;
    let robot = doc.root_element();
    if !robot.has_tag_name("robot") {
        return Err(at(
            line_of(&doc, robot),
            &tag_of(robot),
            "a URDF file's root element is <robot>",
        ));
    }
    let robot_name = robot.attribute("name").unwrap_or("robot").to_string();

    let mut links: BTreeMap<String, usize> = BTreeMap::new();
    let mut joints: Vec<JointElement> = Vec::new();
    let mut ignored: BTreeMap<&str, usize> = BTreeMap::new();
    for node in robot.children().filter(roxmltree::Node::is_element) {
        let line = line_of(&doc, node);
        match node.tag_name().name() {
            "link" => {
                let tag = tag_of(node);
                let name = attribute(node, "name", line, &tag)?.to_string();
                if let Some(first) = links.insert(name.clone(), line) {
                    return Err(at(
                        line,
                        &tag,
                        format!("the link '{name}' is declared twice (first on line {first})"),
                    ));
                }
                for d in node.descendants().filter(roxmltree::Node::is_element) {
                    let n = d.tag_name().name();
                    if matches!(n, "visual" | "collision" | "inertial" | "mesh") {
                        *ignored.entry(n).or_default() += 1;
                    }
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

    // Every joint's links are declared; every link has at most one parent.
    let mut parent_joint: BTreeMap<&str, usize> = BTreeMap::new();
    let mut names: BTreeMap<&str, usize> = BTreeMap::new();
    for (i, j) in joints.iter().enumerate() {
        if let Some(&first) = names.get(j.name.as_str()) {
            return Err(at(
                j.line,
                &j.tag,
                format!(
                    "the joint '{}' is declared twice (first on line {})",
                    j.name, joints[first].line
                ),
            ));
        }
        names.insert(&j.name, i);
        for (role, link) in [("parent", &j.parent), ("child", &j.child)] {
            if !links.contains_key(link) {
                return Err(at(
                    j.line,
                    &j.tag,
                    format!("its {role} link '{link}' is not declared (no <link name=\"{link}\">)"),
                ));
            }
        }
        if j.parent == j.child {
            return Err(at(
                j.line,
                &j.tag,
                format!("the link '{}' is its own parent: a cycle", j.child),
            ));
        }
        if let Some(&other) = parent_joint.get(j.child.as_str()) {
            let o = &joints[other];
            return Err(at(
                j.line,
                &j.tag,
                format!(
                    "the link '{}' has two parents: '{}' here and '{}' by the joint '{}' on line {}",
                    j.child, j.parent, o.parent, o.name, o.line
                ),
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
                    format!(
                        "the joints form a cycle through the link '{link}': a URDF robot is a tree"
                    ),
                ));
            }
            link = &joints[i].parent;
        }
    }
    let all_links = || links.keys().cloned().collect::<Vec<_>>().join(", ");
    let exists = |name: &str, role: &str| -> Result<(), UrdfError> {
        if links.contains_key(name) {
            Ok(())
        } else {
            Err(at(
                0,
                "",
                format!(
                    "there is no link '{name}' for the {role} (the links: {})",
                    all_links()
                ),
            ))
        }
    };

    let base = match &options.base {
        Some(b) => {
            exists(b, "base")?;
            b.clone()
        }
        None => {
            let roots: Vec<&String> = links
                .keys()
                .filter(|l| !parent_joint.contains_key(l.as_str()))
                .collect();
            match roots.as_slice() {
                [r] => (*r).clone(),
                [] => return Err(at(0, "", "no link is the root: every link has a parent")),
                many => {
                    let many: Vec<&str> = many.iter().map(|s| s.as_str()).collect();
                    return Err(at(
                        0,
                        "",
                        format!(
                            "the links form several trees (roots: {}): choose the base with --base",
                            many.join(", ")
                        ),
                    ));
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
        Some(t) => {
            exists(t, "tip")?;
            if !below(t) {
                return Err(at(
                    0,
                    "",
                    format!("the link '{t}' is not below the base '{base}'"),
                ));
            }
            t.clone()
        }
        None => {
            let has_child: BTreeSet<&str> = joints.iter().map(|j| j.parent.as_str()).collect();
            let leaves: Vec<&String> = links
                .keys()
                .filter(|l| !has_child.contains(l.as_str()) && below(l))
                .collect();
            match leaves.as_slice() {
                [l] => (*l).clone(),
                _ => {
                    let leaves: Vec<String> = leaves.iter().map(|s| (*s).clone()).collect();
                    let mut e = at(
                        0,
                        "",
                        format!(
                            "the tree below '{base}' has several leaves ({}): choose the tip with --tip",
                            leaves.join(", ")
                        ),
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
        .iter()
        .filter(|j| j.kind != Kind::Fixed && j.mimic.is_none())
        .map(|j| j.name.as_str())
        .collect();

    struct Transform {
        ops: Vec<String>,
        comment: String,
    }
    let mut transforms: Vec<Transform> = Vec::new();
    let mut pending: Vec<String> = Vec::new();
    let mut pending_fixed: Vec<String> = Vec::new();
    let mut coordinates: Vec<(String, &JointElement)> = Vec::new();
    let mut members = vec![base.clone()];
    for j in &path {
        let mut ops = Vec::new();
        for ((text, value), kind) in j.xyz.iter().zip(1..) {
            if *value != 0.0 {
                ops.push(format!("T_Z{kind}({text})"));
            }
        }
        // rpy: T_Z6(yaw)·T_Z5(pitch)·T_Z4(roll).
        for ((text, value), (kind, what)) in j
            .rpy
            .iter()
            .zip([(4, "roll"), (5, "pitch"), (6, "yaw")])
            .rev()
        {
            if *value == 0.0 {
                continue;
            }
            match near_quarter_turn(*value) {
                Some(0) => notes.push(format!(
                    "joint '{}': the {what} {text} is read as 0 (within {SNAP_TOLERANCE:e} of it)",
                    j.name
                )),
                Some(k) => {
                    let read = quarter_turns(k);
                    if read != *text {
                        notes.push(format!(
                            "joint '{}': the {what} {text} is read as {read} (within {SNAP_TOLERANCE:e} of it)",
                            j.name
                        ));
                    }
                    ops.push(format!("T_Z{kind}({read})"));
                }
                None => ops.push(format!("T_Z{kind}({text})")),
            }
        }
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
                notes.push(format!(
                    "joint '{}' mimics '{}': its coordinate is {e}",
                    j.name, m.joint
                ));
                if e.contains(' ') {
                    format!("({e})")
                } else {
                    e
                }
            }
            other => {
                if let Some(m) = other {
                    notes.push(format!(
                        "joint '{}' mimics '{}', which is not between the base and the tip: it is a coordinate of its own here",
                        j.name, m.joint
                    ));
                }
                let q = chain_name(&j.name);
                coordinates.push((q.clone(), j));
                q
            }
        };
        let prismatic = j.kind == Kind::Prismatic;
        let Some(motion) = motion_op(j.axis, prismatic, &argument) else {
            return Err(at(
                j.line,
                &j.tag,
                format!(
                    "the axis ({} {} {}) is not along x, y or z (±): Brát's elementary matrices move about or along a coordinate axis",
                    j.axis[0], j.axis[1], j.axis[2]
                ),
            ));
        };
        ops.push(motion);
        let mut all = std::mem::take(&mut pending);
        all.extend(ops);
        let from = members.last().cloned().unwrap_or_default();
        let kind = match j.kind {
            Kind::Revolute => "revolute",
            Kind::Continuous => "continuous",
            Kind::Prismatic => "prismatic",
            Kind::Fixed => "fixed",
        };
        let mut comment = format!("{from} → {} by the {kind} joint '{}'", j.child, j.name);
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
            format!("no joint between '{base}' and '{tip}' moves: a chain needs at least one"),
        ));
    }
    if !pending.is_empty() || !pending_fixed.is_empty() {
        if let Some(last) = transforms.last_mut() {
            last.ops.extend(std::mem::take(&mut pending));
            last.comment.push_str(&format!(
                ", then to {tip} by the fixed joint{} '{}'",
                if pending_fixed.len() > 1 { "s" } else { "" },
                pending_fixed.join("', '")
            ));
        }
        if let Some(m) = members.last_mut() {
            m.clone_from(&tip);
        }
    }
    if !ignored.is_empty() {
        let parts: Vec<String> = ignored
            .iter()
            .map(|(what, n)| format!("{n} {what}"))
            .collect();
        notes.push(format!(
            "ignored (not kinematics): {} element{}",
            parts.join(", "),
            if ignored.values().sum::<usize>() > 1 {
                "s"
            } else {
                ""
            }
        ));
    }

    // The chain file.
    let mut out = String::new();
    out.push_str(&format!(
        "# Imported from the URDF robot '{robot_name}' by `chainlab import`: the links {base} to {tip}.\n"
    ));
    for n in &notes {
        out.push_str(&format!("# {n}\n"));
    }
    out.push_str("chainlab = 1\n");
    out.push_str(&format!("name = {}\n", quoted(&identifier(&robot_name))));
    out.push_str(&format!(
        "title = {}\n",
        quoted(&format!("{robot_name} (from URDF)"))
    ));
    let member_list: Vec<String> = members
        .iter()
        .enumerate()
        .map(|(i, m)| format!("{} {m}", i + 1))
        .collect();
    out.push_str(&format!(
        "description = {}\n",
        quoted(&format!(
            "The URDF robot '{robot_name}' from {base} to {tip}. Members: {}. M is the origin of {tip}'s frame unless a point was given.",
            member_list.join(", ")
        ))
    ));
    let point = options.point.unwrap_or([0.0; 3]);
    out.push_str(&format!(
        "point = [{}, {}, {}]\n\n[time]\nt0 = 0\ndt = 0.01\nt1 = 10\n",
        toml_number(point[0]),
        toml_number(point[1]),
        toml_number(point[2])
    ));
    for (k, (q, j)) in coordinates.iter().enumerate() {
        out.push_str("\n[[joints]]\n");
        out.push_str(&format!("name = {}\n", quoted(q)));
        out.push_str(&format!("label = \"q{}\"\n", k + 1));
        let unit = if j.kind == Kind::Prismatic {
            "m"
        } else {
            "rad"
        };
        out.push_str(&format!("unit = \"{unit}\"\n"));
        // A gentle swing inside the limits, so the page's animation stays in them.
        let frequency = toml_number(0.5 + 0.1 * k as f64);
        match j.limit.filter(|_| j.kind != Kind::Continuous) {
            Some((lo, hi)) => {
                out.push_str(&format!(
                    "motion = {{ law = \"harmonic\", centre = {}, amplitude = {}, frequency = {frequency} }}\n",
                    toml_number((lo + hi) / 2.0),
                    toml_number((hi - lo) / 4.0)
                ));
                out.push_str(&format!(
                    "range = [{}, {}]\n",
                    toml_number(lo),
                    toml_number(hi)
                ));
            }
            None => {
                let amplitude = if j.kind == Kind::Prismatic { 0.1 } else { 1.0 };
                out.push_str(&format!(
                    "motion = {{ law = \"harmonic\", amplitude = {}, frequency = {frequency} }}\n",
                    toml_number(amplitude)
                ));
            }
        }
    }
    for (i, t) in transforms.iter().enumerate() {
        out.push_str(&format!(
            "\n[[transforms]]   # T_{}{}: {}\n",
            i + 1,
            i + 2,
            t.comment
        ));
        let ops: Vec<String> = t.ops.iter().map(|o| quoted(o)).collect();
        out.push_str(&format!("ops = [{}]\n", ops.join(", ")));
    }
    // The result must be a chain this build reads: anything else is a bug here, said as
    // an error rather than a file that will not load.
    if let Err(e) = super::load(&out) {
        return Err(at(
            0,
            "",
            format!("the chain made from this file does not load: {e}"),
        ));
    }
    Ok(UrdfChain {
        toml: out,
        notes,
        members,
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
    let chain = super::load(&imported.toml).map_err(|e| {
        at(
            0,
            "",
            format!("the chain made from this file does not load: {e}"),
        )
    })?;
    Ok((super::Draft::from_chain(&chain), imported))
}
