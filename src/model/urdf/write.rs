//! The chain file (TOML) of an imported chain: a header saying where it came from and
//! the notes, the members, a gentle motion for each joint inside its limits, the
//! transforms with what each is in the URDF.

use super::elementary::{identifier, Elementary};
use super::xml::Kind;
use crate::i18n::Message;
use crate::text::comma_separated;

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

/// The chain file of `chain`, the robot `robot_name` from `base` to `tip`, with M at
/// `point` and `notes` as comments (in English: the file's own language).
pub(super) fn chain_file(
    robot_name: &str,
    (base, tip): (&str, &str),
    chain: &Elementary<'_>,
    notes: &[Message],
    point: [f64; 3],
) -> String {
    let mut out = String::new();
    out.push_str(&format!(
        "# Imported from the URDF robot '{robot_name}' by `chainlab import`: the links {base} to {tip}.\n"
    ));
    for n in notes {
        out.push_str(&format!("# {n}\n"));
    }
    out.push_str("chainlab = 1\n");
    out.push_str(&format!("name = {}\n", quoted(&identifier(robot_name))));
    out.push_str(&format!(
        "title = {}\n",
        quoted(&format!("{robot_name} (from URDF)"))
    ));
    let member_list = comma_separated(
        chain
            .members
            .iter()
            .enumerate()
            .map(|(i, m)| format!("{} {m}", i + 1)),
    );
    out.push_str(&format!(
        "description = {}\n",
        quoted(&format!(
            "The URDF robot '{robot_name}' from {base} to {tip}. Members: {}. M is the origin of {tip}'s frame unless a point was given.",
            member_list
        ))
    ));
    out.push_str(&format!(
        "point = [{}, {}, {}]\n\n[time]\nt0 = 0\ndt = 0.01\nt1 = 10\n",
        toml_number(point[0]),
        toml_number(point[1]),
        toml_number(point[2])
    ));
    for (k, (q, j)) in chain.coordinates.iter().enumerate() {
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
    for (i, t) in chain.transforms.iter().enumerate() {
        out.push_str(&format!(
            "\n[[transforms]]   # T_{}{}: {}\n",
            i + 1,
            i + 2,
            t.comment
        ));
        let ops: Vec<String> = t.ops.iter().map(|o| quoted(o)).collect();
        out.push_str(&format!("ops = [{}]\n", ops.join(", ")));
    }
    out
}
