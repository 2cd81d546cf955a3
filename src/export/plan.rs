//! What an exported script says, whatever its language: the symbols, the elementary
//! matrices with their names, the products, the point, the parameters' values, the
//! motion laws, the time grid, and how x1M, y1M, z1M are computed on it.

use super::names::{comment_lines, Identifiers};
use crate::expr::{parse, Expr};
use crate::kinematics::{member_pair_label, Chain, Elementary, MotionLaw};
use crate::symbolic::{render_paper, Naming, PaperChain, Spacing, SymbolicChain};

/// The longest r_1M entry written out as a formula on the grid; a longer one (a long
/// chain) is computed by applying the elementary matrices to the point instead.
pub(super) const MAX_FORMULA_CHARS: usize = 4000;

/// The width the head's comment lines are wrapped to (a comment marker comes before).
const HEADER_WIDTH: usize = 86;

/// `line` broken at spaces into lines of at most `width` characters (a longer word
/// stays whole); an empty line stays one empty line.
fn wrap(line: &str, width: usize) -> Vec<String> {
    let mut out = Vec::new();
    let mut current = String::new();
    for word in line.split(' ').filter(|w| !w.is_empty()) {
        let len = current.chars().count();
        if len > 0 && len + 1 + word.chars().count() > width {
            out.push(std::mem::take(&mut current));
        }
        if !current.is_empty() {
            current.push(' ');
        }
        current.push_str(word);
    }
    out.push(current);
    out
}

/// One elementary matrix of a transform.
#[derive(Debug, Clone)]
pub(super) struct OpCode {
    /// Its variable: `T12` (a transform of one matrix), `T23r`, `T23t`, `T12r1`, …
    pub var: String,
    /// Which matrix.
    pub kind: Elementary,
    /// Its argument.
    pub arg: Expr,
    /// As the chain writes it: `T_Z6(phi3)`.
    pub written: String,
}

/// One transform T_i,i+1.
#[derive(Debug, Clone)]
pub(super) struct TransformCode {
    /// Its variable, `T23`.
    pub var: String,
    /// Its label, `T_23`.
    pub label: String,
    /// Its elementary matrices, in order of multiplication.
    pub ops: Vec<OpCode>,
}

/// How x1M, y1M, z1M are computed on the grid.
#[derive(Debug, Clone)]
pub(super) enum Position {
    /// Written out, as Fig. 2b and Fig. 6 do: the entries of r_1M as the paper's
    /// expanded product gives them (MATLAB's `syms` text), in the chain's names.
    Formula([Expr; 3]),
    /// The elementary matrices applied to the point, the last first, every time at once.
    Product,
}

/// A joint and its motion law.
#[derive(Debug, Clone)]
pub(super) struct JointCode {
    /// Its identifier in the script (`q1`).
    pub id: String,
    /// Its name in the chain (`phi2`).
    pub name: String,
    /// `rad` or `m`.
    pub unit: &'static str,
    /// The law, SI.
    pub law: MotionLaw,
}

/// Everything a script is made from.
#[derive(Debug, Clone)]
pub(super) struct Plan {
    pub names: Identifiers,
    /// Comment lines for the script's head.
    pub header: Vec<String>,
    /// The symbols of Fig. 2a's `syms` line: joints, parameters, then `t` if used.
    pub syms: Vec<String>,
    pub transforms: Vec<TransformCode>,
    /// The partial products: (variable, left factor, right factor), `("T13", "T12", "T23")`.
    pub partials: Vec<(String, String, String)>,
    /// The variable of T_1n.
    pub t_1n: String,
    /// The variable of r_nM, `r3M`.
    pub r_nm: String,
    /// r_nM's x, y, z.
    pub point: [Expr; 3],
    /// (identifier, value SI, unit) of each parameter.
    pub parameters: Vec<(String, f64, &'static str)>,
    pub joints: Vec<JointCode>,
    /// t0, dt, t1 as given, the number of samples and the last sample.
    pub grid: (f64, f64, f64, usize, f64),
    pub position: Position,
    /// Whether M stays in the plane z1 = 0 (the R-R: Fig. 2b's figure, else Fig. 6's).
    pub planar: bool,
}

/// `T_23` → `T23`, `T_9,10` → `T9_10`.
fn variable(label: &str) -> String {
    label.replacen("_", "", 1).replace(',', "_")
}

/// The variables of a transform's elementary matrices: `r`/`t` for rotation and
/// translation as the paper's `T23r`, `T23t`, numbered when a kind repeats.
fn op_vars(transform: &str, kinds: &[Elementary]) -> Vec<String> {
    if kinds.len() == 1 {
        return vec![transform.to_string()];
    }
    let letter = |k: &Elementary| if k.is_rotation() { 'r' } else { 't' };
    let count = |c: char| kinds.iter().filter(|k| letter(k) == c).count();
    let mut seen = [0usize; 2];
    kinds
        .iter()
        .map(|k| {
            let c = letter(k);
            let slot = usize::from(c == 't');
            seen[slot] += 1;
            if count(c) > 1 {
                format!("{transform}{c}{}", seen[slot])
            } else {
                format!("{transform}{c}")
            }
        })
        .collect()
}

fn uses_time(e: &Expr) -> bool {
    e.symbols().iter().any(|(s, _)| *s == "t")
}

fn unit(is_angle: bool) -> &'static str {
    if is_angle {
        "rad"
    } else {
        "m"
    }
}

/// r_1M's entries in the paper's expanded form, when they are short enough to write.
fn formula(chain: &Chain) -> Option<[Expr; 3]> {
    let paper = PaperChain::new(chain).ok()?;
    let naming = Naming::names();
    let mut out = Vec::with_capacity(3);
    for e in paper.r_1m().entries().iter().take(3) {
        let text = render_paper(e, &naming, Spacing::Compact);
        if text.len() > MAX_FORMULA_CHARS {
            return None;
        }
        out.push(parse(&text).ok()?);
    }
    out.try_into().ok()
}

impl Plan {
    /// The plan of `chain`'s scripts, with `header` (the exercise's title and
    /// statement, say) at the head.
    pub(super) fn new(chain: &Chain, header: &[String]) -> Self {
        let spec = chain.spec();
        let names = Identifiers::new(chain);
        let mut lines = Vec::new();
        for h in header {
            for l in comment_lines(h) {
                lines.extend(wrap(&l, HEADER_WIDTH));
            }
        }
        let transforms: Vec<TransformCode> = chain
            .transforms()
            .iter()
            .enumerate()
            .map(|(i, tr)| {
                let label = member_pair_label("T", i + 1, i + 2);
                let var = variable(&label);
                let kinds: Vec<Elementary> = tr.operations.iter().map(|o| o.kind).collect();
                let ops = tr
                    .operations
                    .iter()
                    .zip(op_vars(&var, &kinds))
                    .map(|(op, v)| OpCode {
                        var: v,
                        kind: op.kind,
                        arg: op.arg.clone(),
                        written: op.to_text(),
                    })
                    .collect();
                TransformCode { var, label, ops }
            })
            .collect();
        let mut partials = Vec::new();
        let mut previous = transforms
            .first()
            .map(|t| t.var.clone())
            .unwrap_or_default();
        for (i, t) in transforms.iter().enumerate().skip(1) {
            let var = variable(&member_pair_label("T", 1, i + 2));
            partials.push((var.clone(), previous, t.var.clone()));
            previous = var;
        }
        let members = chain.members();
        let point = chain.point().clone();
        let time_used = chain
            .transforms()
            .iter()
            .flat_map(|t| t.operations.iter())
            .any(|o| uses_time(&o.arg))
            || point.iter().any(uses_time);
        let mut syms: Vec<String> = spec.joints.iter().map(|j| names.get(&j.name)).collect();
        syms.extend(spec.parameters.iter().map(|p| names.get(&p.name)));
        if time_used {
            syms.push("t".into());
        }
        let parameters = spec
            .parameters
            .iter()
            .map(|p| (names.get(&p.name), p.value, unit(p.unit.is_angle())))
            .collect();
        let joints = spec
            .joints
            .iter()
            .map(|j| JointCode {
                id: names.get(&j.name),
                name: j.name.clone(),
                unit: unit(j.unit.is_angle()),
                law: j.motion,
            })
            .collect();
        let grid = chain.grid();
        let (t0, dt, t1) = grid.bounds();
        let planar = SymbolicChain::new(chain).is_ok_and(|s| s.r_1m().entries()[2].is_zero());
        Self {
            names,
            header: lines,
            syms,
            transforms,
            partials,
            t_1n: previous,
            r_nm: format!("r{members}M"),
            point,
            parameters,
            joints,
            grid: (t0, dt, t1, grid.len(), grid.time(grid.len() - 1)),
            position: formula(chain).map_or(Position::Product, Position::Formula),
            planar,
        }
    }

    /// Whether `e` changes with time (mentions a joint or `t`), so it is an array on the
    /// grid rather than one number.
    pub(super) fn moves(&self, e: &Expr) -> bool {
        e.symbols()
            .iter()
            .any(|(s, _)| *s == "t" || self.joints.iter().any(|j| j.name == *s))
    }

    /// The description lines of the model for the script's head.
    pub(super) fn describe(chain: &Chain) -> Vec<String> {
        let spec = chain.spec();
        let mut out = vec![format!("{}: {}", spec.name, spec.title)];
        if !spec.description.is_empty() {
            out.push(String::new());
            out.push(spec.description.clone());
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_head_is_wrapped_at_spaces() {
        assert_eq!(wrap("aa bb cc", 5), ["aa bb", "cc"]);
        assert_eq!(wrap("", 5), [""]);
        assert_eq!(wrap("abcdefg h", 5), ["abcdefg", "h"]);
    }

    #[test]
    fn matrices_are_named_as_the_paper_names_them() {
        use Elementary::*;
        assert_eq!(op_vars("T12", &[Z6]), ["T12"]);
        assert_eq!(op_vars("T23", &[Z6, Z1]), ["T23r", "T23t"]);
        assert_eq!(op_vars("T12", &[Z3, Z6, Z1]), ["T12t1", "T12r", "T12t2"]);
        assert_eq!(variable("T_9,10"), "T9_10");
    }

    #[test]
    fn the_rr_plan_is_fig_2a() {
        let chain = crate::model::load_builtin("rr-paper").unwrap();
        let plan = Plan::new(&chain, &[]);
        assert_eq!(plan.syms, ["q1", "q2", "l2", "l3"]);
        assert_eq!(plan.partials, [("T13".into(), "T12".into(), "T23".into())]);
        assert_eq!(plan.r_nm, "r3M");
        assert!(plan.planar);
        assert_eq!(plan.grid.3, 29_001);
        assert!(matches!(plan.position, Position::Formula(_)));
    }
}
