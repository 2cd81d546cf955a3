#![allow(clippy::unwrap_used, clippy::expect_used)]
//! Constant angles in the checker (answers written with sqrt(3)/2, cos(pi/6), 3^(1/2)/2;
//! decimals that round a root diagnosed), and URDF robot descriptions imported as chains.

use crate::support;

use chainlab::check::*;
use chainlab::i18n::UserMessage;
use chainlab::kinematics::Chain;
use chainlab::symbolic::SymbolicChain;

/// A chain tilted by 30° and 45°, leaked so a checker can borrow it.
fn tilted() -> &'static (Chain, SymbolicChain) {
    let chain = chainlab::model::load(
        r#"chainlab = 1
name = "tilted"
point = ["l2", 0, 0]
[parameters]
l2 = 0.4
[[joints]]
name = "q1"
motion = { law = "linear", omega = 0.5 }
[[transforms]]
ops = ["T_Z4(pi/6)", "T_Z6(q1)"]
[[transforms]]
ops = ["T_Z5(pi/4)", "T_Z1(l2)"]
"#,
    )
    .unwrap();
    let symbolic = SymbolicChain::new(&chain).unwrap();
    Box::leak(Box::new((chain, symbolic)))
}

fn checker() -> Checker<'static> {
    let (chain, symbolic) = tilted();
    Checker::new(chain, symbolic, CheckerOptions::default())
}

fn verdict(c: &Checker<'_>, step: &str, position: Position, text: &str) -> EntryVerdict {
    let step = c.step(step).unwrap();
    c.check(&step, &Answer::scalar(position, text))
        .unwrap()
        .entries
        .remove(0)
        .verdict
}

#[test]
fn exact_roots_are_accepted_however_written() {
    let c = checker();
    // T_12 = T_Z4(pi/6)·T_Z6(q1): row 2 is (0, cos(pi/6)·cos(q1)... ) — entry (2, 2).
    for text in [
        "sqrt(3)*cos(q1)/2",
        "cos(pi/6)*cos(q1)",
        "3^(1/2)/2*cos(q1)",
        "cos(q1)*sqrt(0.75)",
        "cos(q1)/(2/sqrt(3))",
        "cos(30*pi/180)*cos(q1)",
    ] {
        let v = verdict(&c, "T_12", Position::Matrix(1, 1), text);
        assert!(v.is_correct(), "{text}: {}", v.summary());
    }
    let v = verdict(&c, "T_12", Position::Matrix(2, 2), "sqrt(3)/2");
    assert!(v.is_correct(), "{}", v.summary());
    let v = verdict(&c, "T_23", Position::Matrix(0, 2), "1/sqrt(2)");
    assert!(v.is_correct(), "{}", v.summary());
}

#[test]
fn a_decimal_for_a_root_is_wrong_and_said_rounded() {
    let c = checker();
    for (text, message) in [
        ("0.866", "rounded: write sqrt(3)/2 for 0.866"),
        ("0.8660254", "rounded: write sqrt(3)/2 for 0.8660254"),
    ] {
        let v = verdict(&c, "T_12", Position::Matrix(2, 2), text);
        let EntryVerdict::Wrong { diagnoses, .. } = &v else {
            panic!("{text}: {v:?}")
        };
        let said: Vec<String> = diagnoses.iter().map(ToString::to_string).collect();
        assert_eq!(said, [message], "{text}");
        assert_eq!(diagnoses[0].kind(), "rounded");
    }
    let v = verdict(&c, "T_12", Position::Matrix(1, 1), "0.866*cos(q1)");
    assert!(
        matches!(&v, EntryVerdict::Wrong { diagnoses, .. } if diagnoses.iter().any(|d| d.kind() == "rounded")),
        "{v:?}"
    );
    // A wrong decimal that rounds no root is not called rounded.
    let v = verdict(&c, "T_12", Position::Matrix(2, 2), "0.5");
    assert!(
        matches!(&v, EntryVerdict::Wrong { diagnoses, .. } if diagnoses.iter().all(|d| d.kind() != "rounded")),
        "{v:?}"
    );
    // The Slovak and Ukrainian words exist.
    for language in [
        chainlab::i18n::Language::Slovak,
        chainlab::i18n::Language::Ukrainian,
    ] {
        let d = Diagnosis::Rounded {
            roundings: vec![Rounding {
                decimal: "0.866".into(),
                exact: "sqrt(3)/2".into(),
            }],
        };
        let text = d.message().render(chainlab::i18n::catalogue(language));
        assert!(
            text.contains("sqrt(3)/2") && !text.contains("urdf."),
            "{text}"
        );
    }
}

// ---------------------------------------------------------------------------------------
// URDF files from rtb-data (tests/urdf/, see its NOTICE.md) against roboticstoolbox-python
// ---------------------------------------------------------------------------------------

use std::process::Command;
use std::sync::OnceLock;

use chainlab::kinematics::MotionLaw;
use chainlab::model::urdf::{import_urdf, UrdfChain, UrdfOptions};

/// The vendored files and the tip of the arm in each (their default tip is ambiguous when
/// the description also has a fixed `base` frame beside `base_link`).
const ROBOTS: [(&str, Option<&str>, usize); 5] = [
    ("irb140.urdf", Some("tool0"), 6),
    ("kr16_2.urdf", Some("tool0"), 6),
    ("lbr_iiwa_14_r820.urdf", Some("tool0"), 7),
    ("al5d_robot.urdf", None, 4),
    ("puma560_robot.urdf", None, 6),
];

const RTB_HELP: &str = "python3 with roboticstoolbox-python is needed for the URDF tests: run scripts/tools.sh test (its ensure_rtb step: pip install roboticstoolbox-python)";

fn python_with_rtb() -> &'static str {
    static OK: OnceLock<Result<(), String>> = OnceLock::new();
    let ok = OK.get_or_init(|| {
        let out = Command::new("python3")
            .args(["-c", "import roboticstoolbox, numpy"])
            .output()
            .map_err(|e| format!("{RTB_HELP} (python3 does not run: {e})"))?;
        if out.status.success() {
            Ok(())
        } else {
            Err(format!(
                "{RTB_HELP} ({})",
                String::from_utf8_lossy(&out.stderr).trim()
            ))
        }
    });
    if let Err(e) = ok {
        panic!("{e}");
    }
    "python3"
}

fn urdf_text(file: &str) -> String {
    std::fs::read_to_string(format!("{}/tests/urdf/{file}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

fn imported(file: &str, tip: Option<&str>) -> UrdfChain {
    import_urdf(
        &urdf_text(file),
        &UrdfOptions {
            tip: tip.map(str::to_string),
            ..UrdfOptions::default()
        },
    )
    .unwrap_or_else(|e| panic!("{file}: {e}"))
}

/// The chain held at `pose` (SI values, one per joint).
fn at_pose(chain: &Chain, pose: &[f64]) -> Chain {
    let mut spec = chain.spec().clone();
    for (j, &q) in spec.joints.iter_mut().zip(pose) {
        j.motion = MotionLaw::Constant { q0: q };
    }
    Chain::new(spec).unwrap()
}

/// Poses inside each joint's range (or ±2 rad), deterministic: the zero pose and three
/// spread over the ranges.
fn poses(chain: &Chain) -> Vec<Vec<f64>> {
    let mut out = vec![vec![0.0; chain.joints().len()]];
    for k in 1..=3 {
        out.push(
            chain
                .joints()
                .iter()
                .enumerate()
                .map(|(i, j)| {
                    let (lo, hi) = j.range.unwrap_or((-2.0, 2.0));
                    // A fraction in (0, 1) that differs per joint and pose.
                    let f = ((i as f64 + 1.0) * 0.6180339887 * k as f64).fract() * 0.9 + 0.05;
                    lo + f * (hi - lo)
                })
                .collect(),
        );
    }
    out
}

/// T_1n of the URDF at each pose, by roboticstoolbox-python, the joints matched by the
/// links they move (the members after the base).
fn rtb_fkine(file: &str, tip: &str, moved: &[String], poses: &[Vec<f64>]) -> Vec<[[f64; 4]; 4]> {
    let script = r#"
import json, re, sys
import numpy as np
import roboticstoolbox as rtb
from roboticstoolbox.models.URDF import URDFRobot
job = json.loads(sys.stdin.read())
text = open(job["file"]).read()
# Meshes are not kinematics, and their package:// paths do not resolve here.
text = re.sub(r"<(visual|collision)\b.*?</\1>", "", text, flags=re.S)
elinks, name = URDFRobot._parse_urdf(text)
robot = rtb.Robot(elinks, name=name)
out = []
for pose in job["poses"]:
    q = np.zeros(robot.n)
    for link in robot.links:
        if link.isjoint:
            q[link.jindex] = pose[job["moved"].index(link.name)]
    out.append(robot.fkine(q, end=job["tip"]).A.tolist())
print(json.dumps(out))
"#;
    let job = serde_json::json!({
        "file": format!("{}/tests/urdf/{file}", env!("CARGO_MANIFEST_DIR")),
        "tip": tip,
        "moved": moved,
        "poses": poses,
    });
    let mut child = Command::new(python_with_rtb())
        .args(["-c", script])
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    use std::io::Write;
    child
        .stdin
        .take()
        .unwrap()
        .write_all(job.to_string().as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(
        out.status.success(),
        "{file}: roboticstoolbox failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn every_vendored_robot_matches_roboticstoolbox_at_several_poses() {
    for (file, tip, dof) in ROBOTS {
        let u = imported(file, tip);
        let chain = chainlab::model::load(&u.toml).unwrap();
        assert_eq!(chain.joints().len(), dof, "{file}");
        let tip_link = u.members.last().unwrap().clone();
        // The members moved by the joints, in order: after the base, one per transform
        // (the last member is the tip, where trailing fixed joints were folded in).
        let moved = moved_links(file, &u);
        let poses = poses(&chain);
        let expected = rtb_fkine(file, &tip_link, &moved, &poses);
        let symbolic = SymbolicChain::new(&chain).unwrap_or_else(|e| panic!("{file}: {e}"));
        for (pose, want) in poses.iter().zip(&expected) {
            let k = at_pose(&chain, pose).evaluate(0.0).unwrap();
            let got = k.t_1n();
            // The symbolic product at the same pose: the steps a student derives.
            let values = |s: chainlab::symbolic::Symbol| {
                chain
                    .joints()
                    .iter()
                    .position(|j| j.name == s.name())
                    .map(|i| pose[i])
            };
            let t_1n = symbolic.t_1n().unwrap();
            for (r, row) in want.iter().enumerate() {
                for (c, &rtb) in row.iter().enumerate() {
                    let ours = got.col(c)[r];
                    let sym = t_1n.get(r, c).unwrap().evaluate(values).unwrap();
                    // rtb uses the angles as written (3.14159265); the chain reads them as
                    // pi: 1e-8 rad over metre-long links.
                    assert!(
                        (ours - rtb).abs() < 1e-7,
                        "{file} at {pose:?}: T_1n[{r}][{c}] = {ours}, roboticstoolbox {rtb}"
                    );
                    assert!(
                        (sym - ours).abs() < 1e-9,
                        "{file} at {pose:?}: symbolic T_1n[{r}][{c}] = {sym}, numeric {ours}"
                    );
                }
            }
        }
    }
}

/// The child link of each joint coordinate, in the chain's joint order.
fn moved_links(file: &str, u: &UrdfChain) -> Vec<String> {
    let text = urdf_text(file);
    let doc = roxmltree_free_links(&text);
    let chain = chainlab::model::load(&u.toml).unwrap();
    chain
        .joints()
        .iter()
        .map(|j| {
            doc.iter()
                .find(|(joint, _)| chainlab_name(joint) == j.name)
                .map(|(_, child)| child.clone())
                .unwrap_or_else(|| panic!("{file}: no joint {}", j.name))
        })
        .collect()
}

/// (joint name, child link) of every joint, read plainly from the text.
fn roxmltree_free_links(text: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    for part in text.split("<joint ").skip(1) {
        let attr = |s: &str, key: &str| -> Option<String> {
            let i = s.find(&format!("{key}=\""))? + key.len() + 2;
            Some(s[i..i + s[i..].find('"')?].to_string())
        };
        let name = attr(part, "name").unwrap();
        let child_at = part.find("<child").unwrap();
        let child = attr(&part[child_at..], "link").unwrap();
        out.push((name, child));
    }
    out
}

fn chainlab_name(urdf: &str) -> String {
    urdf.chars()
        .map(|c| {
            if c.is_alphanumeric() || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect()
}

// ---------------------------------------------------------------------------------------
// Bad input: a clear error with the line and the element, never a panic
// ---------------------------------------------------------------------------------------

fn error_of(text: &str, options: &UrdfOptions) -> String {
    match import_urdf(text, options) {
        Ok(u) => panic!("should fail:\n{text}\n→\n{}", u.toml),
        Err(e) => e.to_string(),
    }
}

const TWO: &str = r#"<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <link name="c"/>
  JOINTS
</robot>"#;

fn with_joints(joints: &str) -> String {
    TWO.replace("JOINTS", joints)
}

#[test]
fn bad_files_are_errors_that_say_where() {
    let none = UrdfOptions::default();
    let revolute = |name: &str, parent: &str, child: &str| {
        format!(
            r#"<joint name="{name}" type="revolute"><parent link="{parent}"/><child link="{child}"/><axis xyz="0 0 1"/></joint>"#
        )
    };
    for (text, options, expected) in [
        ("not xml at all <".to_string(), none.clone(), "line 1: this is not XML"),
        ("<robot><link name=\"a\"></robot>".to_string(), none.clone(), "line 1: this is not XML"),
        (
            "<?xml version=\"1.0\"?>\n<sdf name=\"x\"/>".to_string(),
            none.clone(),
            "line 2, <sdf name=\"x\">: a URDF file's root element is <robot>",
        ),
        (
            with_joints(&format!("{}\n  {}\n  {}", revolute("j1", "a", "b"), revolute("j2", "b", "c"), revolute("j3", "c", "a"))),
            none.clone(),
            "a cycle through the link",
        ),
        (
            with_joints(&format!("{}\n  {}", revolute("j1", "a", "c"), revolute("j2", "b", "c"))),
            none.clone(),
            "line 6, <joint name=\"j2\">: the link 'c' has two parents: 'b' here and 'a' by the joint 'j1' on line 5",
        ),
        (
            with_joints(r#"<joint name="j1" type="ball"><parent link="a"/><child link="b"/></joint>"#),
            none.clone(),
            "line 5, <joint name=\"j1\">: unknown joint type 'ball'",
        ),
        (
            with_joints(r#"<joint name="j1" type="floating"><parent link="a"/><child link="b"/></joint>"#),
            none.clone(),
            "line 5, <joint name=\"j1\">: a floating joint moves in more than one coordinate",
        ),
        (
            with_joints(&revolute("j1", "a", "d")),
            none.clone(),
            "line 5, <joint name=\"j1\">: its child link 'd' is not declared",
        ),
        (
            with_joints(&format!("{}\n  {}", revolute("j1", "a", "b"), revolute("j2", "b", "c"))),
            UrdfOptions { tip: Some("hand".into()), ..UrdfOptions::default() },
            "there is no link 'hand' for the tip (the links: a, b, c)",
        ),
        (
            with_joints(&format!("{}\n  {}", revolute("j1", "a", "b"), revolute("j2", "a", "c"))),
            none.clone(),
            "several leaves (b, c): choose the tip with --tip",
        ),
        (
            with_joints(r#"<joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 1 1"/></joint>"#),
            none.clone(),
            "line 5, <joint name=\"j1\">: the axis (0 1 1) is not along x, y or z",
        ),
        (
            with_joints(r#"<joint name="j1" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0 0"/></joint>"#),
            none.clone(),
            "line 5, <joint name=\"j1\">: xyz=\"0 0\" must be three numbers",
        ),
        (
            with_joints(r#"<joint name="j1" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0 0 nan"/></joint>"#),
            none.clone(),
            "xyz: 'nan' is not a finite number",
        ),
        (
            with_joints(r#"<joint name="j1" type="fixed"><parent link="a"/><child link="b"/></joint>"#),
            UrdfOptions { base: Some("a".into()), tip: Some("b".into()), ..UrdfOptions::default() },
            "no joint between 'a' and 'b' moves",
        ),
        (
            format!("<robot name=\"big\">{}</robot>", "<!-- padding -->".repeat(70_000)),
            none.clone(),
            "a URDF file may be at most 1 MB",
        ),
    ] {
        let e = error_of(&text, &options);
        assert!(e.contains(expected), "{text:.200}\n→ {e}\nexpected: {expected}");
    }
}

/// Every error and note is a catalogue message: the page shows it in the reader's
/// language, with the line and the element in that language's words.
#[test]
fn errors_and_notes_are_shown_in_the_readers_language() {
    use chainlab::i18n::{catalogue, Language, UserMessage};
    let text =
        with_joints(r#"<joint name="j1" type="ball"><parent link="a"/><child link="b"/></joint>"#);
    let e = import_urdf(&text, &UrdfOptions::default()).unwrap_err();
    assert_eq!(e.message.key(), "urdf.error.unknown_type");
    for (language, expected) in [
        (
            Language::Slovak,
            "riadok 5, <joint name=\"j1\">: neznámy typ kĺbu 'ball'",
        ),
        (
            Language::Ukrainian,
            "рядок 5, <joint name=\"j1\">: невідомий тип суглоба 'ball'",
        ),
    ] {
        let shown = e.message().render(catalogue(language));
        assert!(shown.starts_with(expected), "{language}: {shown}");
    }
    let e = import_urdf(&with_joints(""), &UrdfOptions::default()).unwrap_err();
    assert!(
        e.message()
            .render(catalogue(Language::Slovak))
            .starts_with("články tvoria niekoľko stromov (korene: a, b, c)"),
        "{e}"
    );
    let u = import_urdf(&urdf_text("puma560_robot.urdf"), &UrdfOptions::default()).unwrap();
    let slovak: Vec<String> = u
        .notes
        .iter()
        .map(|n| n.render(catalogue(Language::Slovak)))
        .collect();
    assert!(
        slovak
            .iter()
            .any(|n| n.contains("náklon (roll) 1.570796325 sa číta ako pi/2")),
        "{slovak:?}"
    );
    assert!(
        slovak.iter().any(|n| n.starts_with("vynechané prvky")),
        "{slovak:?}"
    );
    // The chain file's comments stay English, the file's own language.
    assert!(u.toml.contains("# joint '"), "{}", u.toml);
}

#[test]
fn fixed_joints_fold_limits_become_ranges_and_mimics_follow() {
    let text = r#"<robot name="gripper arm">
  <link name="base"/><link name="plate"/><link name="arm"/><link name="slide"/><link name="finger"/><link name="tool"/>
  <joint name="mount" type="fixed"><parent link="base"/><child link="plate"/><origin xyz="0 0 0.1" rpy="0 0 3.14159265"/></joint>
  <joint name="turn" type="continuous"><parent link="plate"/><child link="arm"/><axis xyz="0 0 -1"/></joint>
  <joint name="lift-1" type="prismatic"><parent link="arm"/><child link="slide"/><origin xyz="0.3 0 0"/><axis xyz="0 1 0"/><limit lower="0" upper="0.2" effort="1" velocity="1"/></joint>
  <joint name="grip" type="prismatic"><parent link="slide"/><child link="finger"/><axis xyz="1 0 0"/><mimic joint="lift-1" multiplier="-0.5" offset="0.01"/></joint>
  <joint name="flange" type="fixed"><parent link="finger"/><child link="tool"/><origin xyz="0 0 0.05"/></joint>
</robot>"#;
    let u = import_urdf(
        text,
        &UrdfOptions {
            point: Some([0.0, 0.0, 0.02]),
            ..UrdfOptions::default()
        },
    )
    .unwrap();
    assert!(
        u.toml
            .contains(r#"ops = ["T_Z3(0.1)", "T_Z6(pi)", "T_Z6(-turn)"]"#),
        "{}",
        u.toml
    );
    assert!(
        u.toml.contains(r#"ops = ["T_Z1(0.3)", "T_Z2(lift_1)"]"#),
        "{}",
        u.toml
    );
    assert!(
        u.toml
            .contains(r#"ops = ["T_Z1((-0.5*lift_1 + 0.01))", "T_Z3(0.05)"]"#),
        "{}",
        u.toml
    );
    assert!(
        u.notes
            .iter()
            .any(|n| n.to_string().contains("the yaw 3.14159265 is read as pi")),
        "{:?}",
        u.notes
    );
    assert!(
        u.notes
            .iter()
            .any(|n| n.to_string().contains("'grip' mimics 'lift-1'")),
        "{:?}",
        u.notes
    );
    assert_eq!(u.members, ["base", "arm", "slide", "tool"]);
    let chain = chainlab::model::load(&u.toml).unwrap();
    assert_eq!(chain.joints().len(), 2);
    assert_eq!(chain.joints()[0].range, None, "continuous: no limits");
    assert_eq!(chain.joints()[1].range, Some((0.0, 0.2)));
    assert_eq!(chain.joints()[1].unit.symbol(), "m");
    // M at the tip's (0, 0, 0.02): at q = 0 it is 0.1 + 0.05 + 0.02 up, 0.3 + 0.01 out
    // along the turned (yaw pi) x.
    let k = at_pose(&chain, &[0.0, 0.0]).evaluate(0.0).unwrap();
    let m = k.r_1m();
    assert!(
        (m.x + 0.31).abs() < 1e-7 && m.y.abs() < 1e-7 && (m.z - 0.17).abs() < 1e-12,
        "{m:?}"
    );
}

// ---------------------------------------------------------------------------------------
// The command line: import, then show --pose and symbolic on the chain it wrote
// ---------------------------------------------------------------------------------------

#[test]
fn import_writes_a_chain_that_show_and_symbolic_read() {
    let dir = std::env::temp_dir().join(format!("chainlab-urdf-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("puma.toml");
    let urdf = format!(
        "{}/tests/urdf/puma560_robot.urdf",
        env!("CARGO_MANIFEST_DIR")
    );
    let r = support::chainlab(&["import", &urdf, "-o", out.to_str().unwrap()]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let notes = String::from_utf8_lossy(&r.stderr);
    assert!(
        notes.contains("the roll 1.570796325 is read as pi/2"),
        "{notes}"
    );
    assert_eq!(notes.matches("ignored").count(), 1, "said once: {notes}");
    let r = support::chainlab(&["show", out.to_str().unwrap(), "--pose", "0,0,0,0,0,0"]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let table = String::from_utf8_lossy(&r.stdout);
    // The flange at the zero pose, as roboticstoolbox-python has it.
    assert!(
        table.contains("r_1M   0.431800  -0.150100   0.162600"),
        "{table}"
    );
    assert!(
        table.contains("v_1M   0.000000   0.000000   0.000000"),
        "{table}"
    );
    let r = support::chainlab(&["show", out.to_str().unwrap(), "--pose", "0,0"]);
    assert_eq!(r.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&r.stderr).contains("has 6 joints"));
    let r = support::chainlab(&[
        "symbolic",
        out.to_str().unwrap(),
        "--step",
        "T_12",
        "--form",
        "simplified",
    ]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let text = String::from_utf8_lossy(&r.stdout);
    assert!(text.contains("T_12"), "{text}");
    // A bad file: exit 2 and the line.
    let bad = dir.join("bad.urdf");
    std::fs::write(
        &bad,
        "<robot name=\"x\">\n<joint name=\"j\" type=\"ball\"/>\n</robot>",
    )
    .unwrap();
    let r = support::chainlab(&["import", bad.to_str().unwrap()]);
    assert_eq!(r.status.code(), Some(2));
    let e = String::from_utf8_lossy(&r.stderr);
    assert!(
        e.contains("line 2, <joint name=\"j\">: unknown joint type 'ball'"),
        "{e}"
    );
    // An axis along no coordinate axis names its joint and line; so do the other errors
    // through the command (a tip that is not there, a file over 1 MB); nothing is written.
    let tilted = dir.join("tilted.urdf");
    std::fs::write(
        &tilted,
        "<robot name=\"x\">\n<link name=\"a\"/><link name=\"b\"/>\n\
         <joint name=\"wrist\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>\n\
         <axis xyz=\"0 0.6 0.8\"/></joint>\n</robot>",
    )
    .unwrap();
    let written = dir.join("never.toml");
    let big = dir.join("big.urdf");
    std::fs::write(
        &big,
        format!("<robot name=\"big\">{}</robot>", " ".repeat(1_100_000)),
    )
    .unwrap();
    for (file, extra, expected) in [
        (
            &tilted,
            &[][..],
            "line 3, <joint name=\"wrist\">: the axis (0 0.6 0.8) is not along x, y or z",
        ),
        (
            &bad,
            &["--tip", "hand"][..],
            "line 2, <joint name=\"j\">: unknown joint type 'ball'",
        ),
        (&big, &[][..], "a URDF file may be at most 1 MB"),
    ] {
        let mut args = vec![
            "import",
            file.to_str().unwrap(),
            "-o",
            written.to_str().unwrap(),
        ];
        args.extend_from_slice(extra);
        let r = support::chainlab(&args);
        assert_eq!(r.status.code(), Some(2), "{file:?}");
        let e = String::from_utf8_lossy(&r.stderr);
        assert!(e.contains(expected), "{file:?}: {e}");
        assert!(!written.exists(), "{file:?}: a chain was written");
    }
    let r = support::chainlab(&["import", &urdf, "--tip", "hand"]);
    assert_eq!(r.status.code(), Some(2));
    let e = String::from_utf8_lossy(&r.stderr);
    assert!(e.contains("there is no link 'hand' for the tip"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_urdf_opens_as_a_draft_and_an_ambiguous_tip_lists_the_choices() {
    use chainlab::model::urdf::urdf_draft;
    let text = urdf_text("irb140.urdf");
    let e = urdf_draft(&text, &UrdfOptions::default()).unwrap_err();
    assert_eq!(e.leaves, ["base", "tool0"]);
    let (draft, u) = urdf_draft(
        &text,
        &UrdfOptions {
            tip: Some("tool0".into()),
            ..UrdfOptions::default()
        },
    )
    .unwrap();
    assert_eq!(draft.members.len(), 6);
    let built = draft.build().unwrap();
    let direct = chainlab::model::load(&u.toml).unwrap();
    let pose = [0.3, -0.2, 0.4, 0.1, 0.5, -0.6];
    let a = at_pose(&built, &pose).evaluate(0.0).unwrap().t_1n();
    let b = at_pose(&direct, &pose).evaluate(0.0).unwrap().t_1n();
    assert!(a.abs_diff_eq(b, 1e-12), "{a} vs {b}");
    assert_eq!(built.joints()[1].range, Some((-1.7453, 1.9199)));
}

/// The built-in puma560 is Corke's standard DH table of the PUMA 560 (mdl_puma560); the
/// vendored URDF (rtb-data, from the ROS description) is the same arm with other numbers
/// in three places, found by comparing the two chains joint by joint:
///
/// - the elbow's 20.3 mm offset sits on the upper arm in the URDF (joint j3's origin is
///   at x = 0.4318, y = −0.0203 of the shoulder's frame, so the shoulder-to-elbow common
///   normal is √(0.4318² + 0.0203²) = 0.43228 m and the forearm's roll axis meets the
///   elbow axis), on the forearm in the table (a2 = 0.4318, a3 = 0.0203);
/// - the shoulder's side offset d3 is 0.1501 m in the URDF, 0.15005 m in the table;
/// - the forearm d4 is 0.4331 m in the URDF, 0.4318 m in the table.
///
/// With those put into the table (a2 = 0.43228, a3 = 0 and the angle δ = atan2(0.0203,
/// 0.4318) moved from θ2 to θ3, d3 = 0.1501, d4 = 0.4331) the two are the same chain up
/// to constant frames: T_1n of the URDF = T_Z3(0.6718) · T_1n of the table · T_Z6(π) ·
/// T_Z3(0.0558) at joint values (q1, q2, q3 + π, q4, −q5, q6): the URDF's base is on the
/// floor 0.6718 m below the shoulder, its tool frame 0.0558 m beyond the wrist centre and
/// turned by π about the flange's axis, its elbow's zero is the table's plus π and its q5
/// turns the other way. The table as shipped then differs only in where M is (up to
/// 41 mm at these poses: the elbow offset rotates with the forearm there), never in the
/// flange's orientation.
#[test]
fn the_builtin_puma560_is_the_urdfs_arm_once_its_table_has_the_urdfs_dimensions() {
    use glam::{DMat4, DVec3};
    use std::f64::consts::PI;
    let urdf = chainlab::model::load(&imported("puma560_robot.urdf", None).toml).unwrap();
    let shipped = std::fs::read_to_string(format!(
        "{}/models/puma560.toml",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    let a2 = 0.4318_f64.hypot(0.0203);
    let delta = 0.0203_f64.atan2(0.4318);
    let rows = [
        (
            r#"dh = { theta = "q2", d = 0, a = 0.4318, alpha = 0 }"#.to_string(),
            format!(r#"dh = {{ theta = "q2 - {delta}", d = 0, a = {a2}, alpha = 0 }}"#),
        ),
        (
            r#"dh = { theta = "q3", d = 0.15005, a = 0.0203, alpha = "-pi/2" }"#.to_string(),
            format!(r#"dh = {{ theta = "q3 + {delta}", d = 0.1501, a = 0, alpha = "-pi/2" }}"#),
        ),
        (
            r#"dh = { theta = "q4", d = 0.4318, a = 0, alpha = "pi/2" }"#.to_string(),
            r#"dh = { theta = "q4", d = 0.4331, a = 0, alpha = "pi/2" }"#.to_string(),
        ),
    ];
    let mut resized = shipped.clone();
    for (table, urdf_dimensions) in &rows {
        assert_eq!(
            shipped.matches(table.as_str()).count(),
            1,
            "models/puma560.toml has no row {table}"
        );
        resized = resized.replace(table.as_str(), urdf_dimensions);
    }
    let shipped = chainlab::model::load(&shipped).unwrap();
    let resized = chainlab::model::load(&resized).unwrap();
    let base = DMat4::from_translation(DVec3::new(0.0, 0.0, 0.6718));
    let tool = DMat4::from_rotation_z(PI) * DMat4::from_translation(DVec3::new(0.0, 0.0, 0.0558));
    let mut farthest: f64 = 0.0;
    for pose in poses(&urdf) {
        let q = [pose[0], pose[1], pose[2] - PI, pose[3], -pose[4], pose[5]];
        let want = at_pose(&urdf, &pose).evaluate(0.0).unwrap().t_1n();
        let same = base * at_pose(&resized, &q).evaluate(0.0).unwrap().t_1n() * tool;
        let table = base * at_pose(&shipped, &q).evaluate(0.0).unwrap().t_1n() * tool;
        for c in 0..4 {
            for r in 0..3 {
                // The URDF writes pi/2 as 1.570796325: 2e-9 rad per angle, metre-long links.
                let (w, s, t) = (want.col(c)[r], same.col(c)[r], table.col(c)[r]);
                assert!(
                    (w - s).abs() < 1e-7,
                    "at {pose:?}: T_1n[{r}][{c}] = {w}, the resized table {s}"
                );
                if c < 3 {
                    assert!(
                        (w - t).abs() < 1e-7,
                        "at {pose:?}: the flange's orientation [{r}][{c}] = {w}, the table {t}"
                    );
                }
            }
        }
        let moved = (want.col(3).truncate() - table.col(3).truncate()).length();
        assert!(
            moved < 0.045,
            "at {pose:?}: M is {moved} m from the table's"
        );
        farthest = farthest.max(moved);
    }
    // The shipped table is not the URDF's numbers: M differs by millimetres at least.
    assert!(
        farthest > 0.005,
        "the shipped table's M is within {farthest} m of the URDF's"
    );
}

#[test]
fn a_base_below_the_root_and_a_point_in_the_tip_frame_are_kept() {
    let full = imported("puma560_robot.urdf", None);
    let part = import_urdf(
        &urdf_text("puma560_robot.urdf"),
        &UrdfOptions {
            base: Some("link2".into()),
            point: Some([0.0, 0.0, 0.1]),
            ..UrdfOptions::default()
        },
    )
    .unwrap();
    assert_eq!(part.members.first().map(String::as_str), Some("link2"));
    assert_eq!(part.members.last().map(String::as_str), Some("link7"));
    let full = chainlab::model::load(&full.toml).unwrap();
    let part = chainlab::model::load(&part.toml).unwrap();
    // The chain from link2 has the joints below it: j2 ... j6.
    let names: Vec<&str> = part.joints().iter().map(|j| j.name.as_str()).collect();
    assert_eq!(names, ["j2", "j3", "j4", "j5", "j6"]);
    let pose = [0.3, -0.4, 0.5, 0.2, -0.6, 0.7];
    let whole = at_pose(&full, &pose).evaluate(0.0).unwrap();
    let below = at_pose(&part, &pose[1..]).evaluate(0.0).unwrap();
    // From link2: T_12 of the whole chain taken off.
    let t_12 = whole.transforms[0].m;
    assert!((t_12.inverse() * whole.t_1n()).abs_diff_eq(below.t_1n(), 1e-9));
    // M is 0.1 m along the tip frame's z.
    let m = below.t_1n() * glam::DVec4::new(0.0, 0.0, 0.1, 1.0);
    assert!(
        m.abs_diff_eq(below.r_1m(), 1e-12),
        "{m} vs {}",
        below.r_1m()
    );
}
