//! The chain editor's state as plain data: a [`Draft`] holds everything a student types
//! to define a chain (members as rows of elementary matrices or DH rows, the point M,
//! parameters with their units, joints with their motion laws and ranges, the time grid),
//! exactly as typed. It builds a [`Chain`] through the core ([`Draft::build`]), maps every
//! problem to the field it is in ([`Field`], with the column inside an expression), writes
//! a chain file ([`Draft::to_toml`]) and is stored as versioned JSON ([`Draft::to_json`]).
//!
//! Nothing here is reset by a problem: an invalid draft stays as typed, with its errors.
//!
//! # Examples
//! The paper's R-R from nothing (eqs. 4–6):
//! ```
//! use chainlab::kinematics::Elementary;
//! use chainlab::model::draft::{Draft, Law, MemberKind};
//! let mut d = Draft::empty();
//! d.add_member(MemberKind::Operations);
//! d.members[0].ops[0].kind = Elementary::Z6;
//! d.members[0].ops[0].arg = "phi2".into();
//! d.add_member(MemberKind::Operations);
//! d.members[1].ops[0].kind = Elementary::Z6;
//! d.members[1].ops[0].arg = "phi3".into();
//! d.add_operation(1);
//! d.members[1].ops[1].arg = "l2".into();
//! d.point = ["l3".into(), "0".into(), "0".into()];
//! for (i, (name, value)) in [("l2", "0.4"), ("l3", "0.3")].into_iter().enumerate() {
//!     d.add_parameter();
//!     (d.parameters[i].name, d.parameters[i].value) = (name.into(), value.into());
//! }
//! for (i, name) in ["phi2", "phi3"].into_iter().enumerate() {
//!     d.add_joint();
//!     d.joints[i].name = name.into();
//!     d.joints[i].motion.law = Law::Linear;
//!     d.joints[i].motion.omega = "0.35".into();
//! }
//! let chain = d.build().map_err(|e| e[0].to_string())?;
//! let r = chain.evaluate(0.0)?.r_1m();
//! assert!((r.x - 0.7).abs() < 1e-12);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use std::fmt;

use serde::{Deserialize, Serialize};

use super::entries::{MotionEntry, ParameterValue, ParameterWithUnit};
use super::file::MAX_TRANSFORMS;
use crate::i18n::{english, Catalogue, Language};
use crate::kinematics::{
    transform_label, Chain, ChainError, ChainSpec, DhConvention, DhRow, Elementary, GridError,
    Joint, MotionLaw, Parameter, Place, TimeGrid, TransformSpec, Unit, Wording,
};

/// The version of the stored JSON this code writes and reads.
pub const DRAFT_FORMAT_VERSION: u32 = 1;

/// How a member's transform T_i,i+1 is written.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum MemberKind {
    /// A product of elementary matrices T_Z1..T_Z6.
    #[default]
    Operations,
    /// A Denavit–Hartenberg row (θ, d, a, α).
    Dh,
}

/// One elementary matrix of a member, as typed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OperationDraft {
    /// Which of T_Z1..T_Z6.
    #[serde(with = "elementary_name")]
    pub kind: Elementary,
    /// Its argument, an expression (`phi2`, `l2`, `d4 + eta34`).
    pub arg: String,
}

impl OperationDraft {
    /// The operation as a chain file writes it: `T_Z6(phi2)`.
    #[must_use]
    pub fn to_text(&self) -> String {
        format!("{}({})", self.kind.name(), self.arg)
    }
}

/// A DH row, as typed: each entry an expression.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct DhDraft {
    /// Standard or modified (Craig).
    #[serde(with = "convention_name")]
    pub convention: DhConvention,
    /// θ, rotation about z (rad)
    pub theta: String,
    /// d, offset along z (m)
    pub d: String,
    /// a, length along x (m)
    pub a: String,
    /// α, twist about x (rad)
    pub alpha: String,
}

/// The four entries of a DH row.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum DhEntry {
    /// θ
    Theta,
    /// d
    D,
    /// a
    A,
    /// α
    Alpha,
}

impl DhEntry {
    /// All four, in the order θ, d, a, α.
    pub const ALL: [Self; 4] = [Self::Theta, Self::D, Self::A, Self::Alpha];

    /// The chain file's name: `theta`, `d`, `a`, `alpha`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Theta => "theta",
            Self::D => "d",
            Self::A => "a",
            Self::Alpha => "alpha",
        }
    }

    /// The symbol: θ, d, a, α.
    #[must_use]
    pub fn symbol(self) -> &'static str {
        match self {
            Self::Theta => "θ",
            Self::D => "d",
            Self::A => "a",
            Self::Alpha => "α",
        }
    }

    fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|e| e.name() == name)
    }
}

impl DhDraft {
    /// The text of entry `e`.
    #[must_use]
    pub fn entry(&self, e: DhEntry) -> &str {
        match e {
            DhEntry::Theta => &self.theta,
            DhEntry::D => &self.d,
            DhEntry::A => &self.a,
            DhEntry::Alpha => &self.alpha,
        }
    }

    /// The text of entry `e`, to change.
    pub fn entry_mut(&mut self, e: DhEntry) -> &mut String {
        match e {
            DhEntry::Theta => &mut self.theta,
            DhEntry::D => &mut self.d,
            DhEntry::A => &mut self.a,
            DhEntry::Alpha => &mut self.alpha,
        }
    }
}

/// One member's transform T_i,i+1. Both ways of writing it are kept, so switching the
/// kind back and forth loses nothing typed.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct MemberDraft {
    /// Which of the two is used.
    pub kind: MemberKind,
    /// The elementary matrices, multiplied left to right.
    #[serde(default)]
    pub ops: Vec<OperationDraft>,
    /// The DH row.
    #[serde(default)]
    pub dh: DhDraft,
}

/// A named constant, as typed: the value in the unit it is written in.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ParameterDraft {
    /// The name used in expressions.
    pub name: String,
    /// The number, as typed, in `unit`.
    pub value: String,
    /// The unit the value is written in.
    #[serde(with = "unit_symbol")]
    pub unit: Unit,
}

/// The motion laws a joint may follow (see `docs/chain-format.md`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Law {
    /// q0
    Constant,
    /// q0 + ω·t
    #[default]
    Linear,
    /// q0 + ω·t + ε·t²/2
    Quadratic,
    /// c + A·sin(Ω·t + φ)
    Harmonic,
}

/// A number of a motion law.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Coefficient {
    /// q0, the value at t = 0
    Q0,
    /// ω, the rate
    Omega,
    /// ε, the second derivative
    Epsilon,
    /// c, the centre of a harmonic law
    Centre,
    /// A, its amplitude
    Amplitude,
    /// Ω, its angular frequency (rad/s)
    Frequency,
    /// φ, its phase (rad)
    Phase,
}

impl Coefficient {
    /// The chain file's name: `q0`, `omega`, ...
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Q0 => "q0",
            Self::Omega => "omega",
            Self::Epsilon => "epsilon",
            Self::Centre => "centre",
            Self::Amplitude => "amplitude",
            Self::Frequency => "frequency",
            Self::Phase => "phase",
        }
    }

    /// The symbol shown beside the field: `q0`, `ω`, `ε`, `c`, `A`, `Ω`, `φ`.
    #[must_use]
    pub fn symbol(self) -> &'static str {
        match self {
            Self::Q0 => "q0",
            Self::Omega => "ω",
            Self::Epsilon => "ε",
            Self::Centre => "c",
            Self::Amplitude => "A",
            Self::Frequency => "Ω",
            Self::Phase => "φ",
        }
    }

    /// Whether it is in the joint's unit (else rad/s or rad whatever the unit).
    #[must_use]
    pub fn in_joint_unit(self) -> bool {
        !matches!(self, Self::Frequency | Self::Phase)
    }

    fn from_name(name: &str) -> Option<Self> {
        [
            Self::Q0,
            Self::Omega,
            Self::Epsilon,
            Self::Centre,
            Self::Amplitude,
            Self::Frequency,
            Self::Phase,
        ]
        .into_iter()
        .find(|c| c.name() == name)
    }
}

impl Law {
    /// Every law, in the order of the chain format's table.
    pub const ALL: [Self; 4] = [
        Self::Constant,
        Self::Linear,
        Self::Quadratic,
        Self::Harmonic,
    ];

    /// The chain file's name: `constant`, `linear`, `quadratic`, `harmonic`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Constant => "constant",
            Self::Linear => "linear",
            Self::Quadratic => "quadratic",
            Self::Harmonic => "harmonic",
        }
    }

    /// q(t), as the chain format writes it.
    #[must_use]
    pub fn formula(self) -> &'static str {
        match self {
            Self::Constant => "q0",
            Self::Linear => "q0 + ω·t",
            Self::Quadratic => "q0 + ω·t + ε·t²/2",
            Self::Harmonic => "c + A·sin(Ω·t + φ)",
        }
    }

    /// Reads `constant`, `linear`, `quadratic` or `harmonic`.
    #[must_use]
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|l| l.name() == name)
    }

    /// Its numbers, each with whether it must be given (the others default to 0).
    #[must_use]
    pub fn coefficients(self) -> &'static [(Coefficient, bool)] {
        use Coefficient as C;
        match self {
            Self::Constant => &[(C::Q0, true)],
            Self::Linear => &[(C::Q0, false), (C::Omega, true)],
            Self::Quadratic => &[(C::Q0, false), (C::Omega, false), (C::Epsilon, true)],
            Self::Harmonic => &[
                (C::Centre, false),
                (C::Amplitude, true),
                (C::Frequency, true),
                (C::Phase, false),
            ],
        }
    }
}

/// A joint's motion law, as typed. Every law's numbers are kept, so switching the law
/// loses nothing typed.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct MotionDraft {
    /// The law used.
    pub law: Law,
    /// q0
    pub q0: String,
    /// ω
    pub omega: String,
    /// ε
    pub epsilon: String,
    /// c
    pub centre: String,
    /// A
    pub amplitude: String,
    /// Ω
    pub frequency: String,
    /// φ
    pub phase: String,
}

impl MotionDraft {
    /// The text of coefficient `c`.
    #[must_use]
    pub fn text(&self, c: Coefficient) -> &str {
        match c {
            Coefficient::Q0 => &self.q0,
            Coefficient::Omega => &self.omega,
            Coefficient::Epsilon => &self.epsilon,
            Coefficient::Centre => &self.centre,
            Coefficient::Amplitude => &self.amplitude,
            Coefficient::Frequency => &self.frequency,
            Coefficient::Phase => &self.phase,
        }
    }

    /// The text of coefficient `c`, to change.
    pub fn text_mut(&mut self, c: Coefficient) -> &mut String {
        match c {
            Coefficient::Q0 => &mut self.q0,
            Coefficient::Omega => &mut self.omega,
            Coefficient::Epsilon => &mut self.epsilon,
            Coefficient::Centre => &mut self.centre,
            Coefficient::Amplitude => &mut self.amplitude,
            Coefficient::Frequency => &mut self.frequency,
            Coefficient::Phase => &mut self.phase,
        }
    }
}

/// A joint coordinate, as typed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct JointDraft {
    /// The name used in expressions (`phi2`).
    pub name: String,
    /// The generalised coordinate it is (`q1`); empty for none.
    #[serde(default)]
    pub label: String,
    /// The unit of its values (rad, deg, m, mm).
    #[serde(with = "unit_symbol")]
    pub unit: Unit,
    /// Its motion law.
    pub motion: MotionDraft,
    /// `[min, max]` in its unit; both empty for no range.
    #[serde(default)]
    pub range: [String; 2],
}

/// Everything the student typed to define a chain.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Draft {
    /// The format version, [`DRAFT_FORMAT_VERSION`].
    pub version: u32,
    /// The chain's short identifier (`my-arm`).
    pub name: String,
    /// Its human title (optional).
    #[serde(default)]
    pub title: String,
    /// A paragraph about it (optional).
    #[serde(default)]
    pub description: String,
    /// T_12, T_23, ...
    pub members: Vec<MemberDraft>,
    /// The point M in the last member's frame: x, y, z.
    pub point: [String; 3],
    /// Named constants.
    #[serde(default)]
    pub parameters: Vec<ParameterDraft>,
    /// Joint coordinates.
    #[serde(default)]
    pub joints: Vec<JointDraft>,
    /// The time grid t0, dt, t1, as typed.
    pub time: [String; 3],
    /// The title and description in other languages, carried from the chain file as
    /// they are (the editor edits the file's own, English ones).
    #[serde(default)]
    pub translations: Vec<TranslationDraft>,
}

/// A title and description in another language (`sk`, `uk`).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct TranslationDraft {
    /// The language's code.
    pub language: String,
    /// The title in it.
    pub title: String,
    /// The description in it.
    pub description: String,
}

/// Where in a [`Draft`] something is: one field the student can type into.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Field {
    /// The chain's name.
    Name,
    /// The list of members as a whole (none, or too many).
    Members,
    /// The argument of operation `op` of member `member` (both 0-based; 0 is T_12).
    Operation {
        /// member index, 0 is T_12
        member: usize,
        /// operation index within it
        op: usize,
    },
    /// An entry of the DH row of member `member`.
    Dh {
        /// member index, 0 is T_12
        member: usize,
        /// which entry
        entry: DhEntry,
    },
    /// Coordinate 0, 1 or 2 (x, y, z) of the point M.
    Point(usize),
    /// The name of parameter `i`.
    ParameterName(usize),
    /// The value of parameter `i`.
    ParameterValue(usize),
    /// The name of joint `i`.
    JointName(usize),
    /// A number of joint `i`'s motion law.
    Motion {
        /// joint index
        joint: usize,
        /// which number
        coefficient: Coefficient,
    },
    /// End 0 (min) or 1 (max) of joint `i`'s range.
    Range {
        /// joint index
        joint: usize,
        /// 0 min, 1 max
        end: usize,
    },
    /// Field 0, 1 or 2 (t0, dt, t1) of the time grid.
    Time(usize),
}

impl fmt::Display for Field {
    /// The field as a path into the draft: `members[1].ops[0]`, `parameters[0].value`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Self::Name => f.write_str("name"),
            Self::Members => f.write_str("members"),
            Self::Operation { member, op } => write!(f, "members[{member}].ops[{op}]"),
            Self::Dh { member, entry } => write!(f, "members[{member}].dh.{}", entry.name()),
            Self::Point(c) => write!(f, "point[{c}]"),
            Self::ParameterName(i) => write!(f, "parameters[{i}].name"),
            Self::ParameterValue(i) => write!(f, "parameters[{i}].value"),
            Self::JointName(i) => write!(f, "joints[{i}].name"),
            Self::Motion { joint, coefficient } => {
                write!(f, "joints[{joint}].motion.{}", coefficient.name())
            }
            Self::Range { joint, end } => write!(f, "joints[{joint}].range[{end}]"),
            Self::Time(k) => write!(f, "time.{}", TIME_FIELDS[k.min(2)]),
        }
    }
}

impl Field {
    /// The field in words, as the editor labels its input: `T_23, matrix 2, argument`,
    /// `Parameter 1, value`, `Joint 2, ω`, `Point M, x`, `Time grid, dt`.
    #[must_use]
    pub fn label(&self) -> String {
        self.label_in(english())
    }

    /// [`label`](Self::label) in the language of `cat`.
    #[must_use]
    pub fn label_in(&self, cat: &'static Catalogue) -> String {
        match *self {
            Self::Name => cat.text("editor.field.name").to_string(),
            Self::Members => cat.text("editor.field.members").to_string(),
            Self::Operation { member, op } => {
                let (member, k) = (transform_label(member), (op + 1).to_string());
                cat.fill("editor.field.operation", &[("member", &member), ("k", &k)])
            }
            Self::Dh { member, entry } => {
                let member = transform_label(member);
                let args = [("member", member.as_str()), ("entry", entry.symbol())];
                cat.fill("editor.field.dh", &args)
            }
            Self::Point(c) => cat.fill("editor.field.point", &[("c", ["x", "y", "z"][c.min(2)])]),
            Self::ParameterName(i) => {
                let i = (i + 1).to_string();
                cat.fill("editor.field.parameter_name", &[("i", &i)])
            }
            Self::ParameterValue(i) => {
                let i = (i + 1).to_string();
                cat.fill("editor.field.parameter_value", &[("i", &i)])
            }
            Self::JointName(i) => {
                cat.fill("editor.field.joint_name", &[("i", &(i + 1).to_string())])
            }
            Self::Motion { joint, coefficient } => {
                let i = (joint + 1).to_string();
                let args = [("i", i.as_str()), ("coefficient", coefficient.symbol())];
                cat.fill("editor.field.motion", &args)
            }
            Self::Range { joint, end } => {
                let i = (joint + 1).to_string();
                if end == 0 {
                    cat.fill("editor.field.range_min", &[("i", &i)])
                } else {
                    cat.fill("editor.field.range_max", &[("i", &i)])
                }
            }
            Self::Time(k) => cat.fill("editor.field.time", &[("f", TIME_FIELDS[k.min(2)])]),
        }
    }

    /// Reads a path written by `Display` back (`members[1].ops[0]`).
    #[must_use]
    pub fn from_path(path: &str) -> Option<Self> {
        fn index(s: &str, prefix: &str) -> Option<(usize, String)> {
            let rest = s.strip_prefix(prefix)?.strip_prefix('[')?;
            let close = rest.find(']')?;
            let i = rest.get(..close)?.parse().ok()?;
            Some((i, rest.get(close + 1..)?.to_string()))
        }
        match path {
            "name" => return Some(Self::Name),
            "members" => return Some(Self::Members),
            _ => {}
        }
        if let Some(t) = path.strip_prefix("time.") {
            return TIME_FIELDS.iter().position(|f| *f == t).map(Self::Time);
        }
        if let Some((c, rest)) = index(path, "point") {
            return (rest.is_empty() && c < 3).then_some(Self::Point(c));
        }
        if let Some((member, rest)) = index(path, "members") {
            if let Some((op, tail)) = index(&rest, ".ops") {
                return tail.is_empty().then_some(Self::Operation { member, op });
            }
            let entry = DhEntry::from_name(rest.strip_prefix(".dh.")?)?;
            return Some(Self::Dh { member, entry });
        }
        if let Some((i, rest)) = index(path, "parameters") {
            return match rest.as_str() {
                ".name" => Some(Self::ParameterName(i)),
                ".value" => Some(Self::ParameterValue(i)),
                _ => None,
            };
        }
        let (joint, rest) = index(path, "joints")?;
        if rest == ".name" {
            return Some(Self::JointName(joint));
        }
        if let Some(c) = rest.strip_prefix(".motion.") {
            let coefficient = Coefficient::from_name(c)?;
            return Some(Self::Motion { joint, coefficient });
        }
        let (end, tail) = index(&rest, ".range")?;
        (tail.is_empty() && end < 2).then_some(Self::Range { joint, end })
    }
}

const TIME_FIELDS: [&str; 3] = ["t0", "dt", "t1"];

/// The start of the names that stand in for bad ones while the other problems are looked
/// for (a name nobody types).
const STAND_IN: &str = "_draft_stand_in_";

/// What is wrong in a field of a draft.
#[derive(Debug, Clone, PartialEq)]
pub enum Problem {
    /// The chain has no name.
    NoName,
    /// More members than a chain may have.
    TooManyMembers {
        /// How many there are.
        count: usize,
    },
    /// A number is needed and the field is empty.
    EnterNumber,
    /// A number that is not finite.
    NotFinite,
    /// Text that is not a number.
    NotANumber {
        /// The text, trimmed.
        text: String,
    },
    /// A range whose min is not below its max.
    RangeOrder {
        /// The min, as shown.
        min: String,
        /// The max, as shown.
        max: String,
    },
    /// The time grid cannot be made.
    Grid(GridError),
    /// A problem building the chain (a name, an expression), its names put in place of
    /// bad ones left out.
    Chain(ChainError),
}

impl Problem {
    /// The problem in words, in the language of `cat`.
    #[must_use]
    pub fn message(&self, cat: &'static Catalogue) -> String {
        match self {
            Self::NoName => cat.text("editor.problem.no_name").to_string(),
            Self::TooManyMembers { count } => {
                let (count, max) = (count.to_string(), MAX_TRANSFORMS.to_string());
                let args = [("count", count.as_str()), ("max", max.as_str())];
                cat.fill("editor.problem.too_many_members", &args)
            }
            Self::EnterNumber => cat.text("editor.problem.enter_number").to_string(),
            Self::NotFinite => cat.text("editor.problem.not_finite").to_string(),
            Self::NotANumber { text } => cat.fill("editor.problem.not_a_number", &[("text", text)]),
            Self::RangeOrder { min, max } => {
                cat.fill("editor.problem.range_order", &[("min", min), ("max", max)])
            }
            Self::Grid(e) => e.message(cat),
            Self::Chain(e) => e.message_in(cat),
        }
    }
}

/// A problem in a draft, at the field it is in.
#[derive(Debug, Clone, PartialEq)]
pub struct DraftError {
    /// The field.
    pub field: Field,
    /// The 1-based column in the field's text, when the problem is inside an expression.
    pub column: Option<usize>,
    /// What is wrong ([`DraftError::what`]).
    pub problem: Problem,
}

impl DraftError {
    /// The problem `problem` at `field` (and `column`).
    #[must_use]
    pub fn new(field: Field, column: Option<usize>, problem: Problem) -> Self {
        Self {
            field,
            column,
            problem,
        }
    }

    /// What is wrong, without the field, in the language of `cat`.
    #[must_use]
    pub fn what(&self, cat: &'static Catalogue) -> String {
        self.problem.message(cat)
    }

    /// The whole message, `members[0].ops[1], column 3: …`, in the language of `cat`.
    #[must_use]
    pub fn message(&self, cat: &'static Catalogue) -> String {
        let field = self.field.to_string();
        let what = self.what(cat);
        match self.column {
            Some(c) => {
                let column = c.to_string();
                let args = [
                    ("field", field.as_str()),
                    ("column", &column),
                    ("message", &what),
                ];
                cat.fill("editor.error.at_column", &args)
            }
            None => {
                let args = [("field", field.as_str()), ("message", &what)];
                cat.fill("editor.error.at_field", &args)
            }
        }
    }
}

impl fmt::Display for DraftError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message(english()))
    }
}

impl std::error::Error for DraftError {}

/// The caption of an elementary matrix in the editor's list: `T_Z1 translate x`,
/// `T_Z6 rotate z`.
#[must_use]
pub fn elementary_caption(kind: Elementary) -> String {
    elementary_caption_in(kind, english())
}

/// [`elementary_caption`] in the language of `cat`.
#[must_use]
pub fn elementary_caption_in(kind: Elementary, cat: &'static Catalogue) -> String {
    let name = [("name", kind.name())];
    match kind {
        Elementary::Z1 => cat.fill("editor.op.z1", &name),
        Elementary::Z2 => cat.fill("editor.op.z2", &name),
        Elementary::Z3 => cat.fill("editor.op.z3", &name),
        Elementary::Z4 => cat.fill("editor.op.z4", &name),
        Elementary::Z5 => cat.fill("editor.op.z5", &name),
        Elementary::Z6 => cat.fill("editor.op.z6", &name),
    }
}

/// The matrix of `kind` with the argument `arg` written in (`x` or `φ` when it is
/// empty), row by row: T_Z6(phi2) has `cos(phi2)`, `-sin(phi2)` in its first row.
#[must_use]
pub fn elementary_matrix_text(kind: Elementary, arg: &str) -> [[String; 4]; 4] {
    let arg = arg.trim();
    let a = match (arg.is_empty(), kind.is_rotation()) {
        (true, true) => "φ".to_string(),
        (true, false) => "x".to_string(),
        (false, _) => arg.to_string(),
    };
    let simple = a
        .chars()
        .all(|c| c.is_alphanumeric() || c == '_' || c == '.');
    let wrapped = if simple { a.clone() } else { format!("({a})") };
    let (c, s, ms) = (
        format!("cos({a})"),
        format!("sin({a})"),
        format!("-sin({a})"),
    );
    let mut m: [[String; 4]; 4] =
        std::array::from_fn(|i| std::array::from_fn(|j| if i == j { "1" } else { "0" }.into()));
    match kind {
        Elementary::Z1 => m[0][3] = wrapped,
        Elementary::Z2 => m[1][3] = wrapped,
        Elementary::Z3 => m[2][3] = wrapped,
        Elementary::Z4 => {
            (m[1][1], m[1][2], m[2][1], m[2][2]) = (c.clone(), ms, s, c);
        }
        Elementary::Z5 => {
            (m[0][0], m[0][2], m[2][0], m[2][2]) = (c.clone(), s, ms, c);
        }
        Elementary::Z6 => {
            (m[0][0], m[0][1], m[1][0], m[1][1]) = (c.clone(), ms, s, c);
        }
    }
    m
}

/// A number as typed: trimmed, finite.
fn number(text: &str, field: Field, errors: &mut Vec<DraftError>) -> Option<f64> {
    let t = text.trim();
    let problem = if t.is_empty() {
        Problem::EnterNumber
    } else {
        match t.parse::<f64>() {
            Ok(v) if v.is_finite() => return Some(v),
            Ok(_) => Problem::NotFinite,
            Err(_) => Problem::NotANumber {
                text: t.to_string(),
            },
        }
    };
    errors.push(DraftError::new(field, None, problem));
    None
}

/// How `value` (in `unit`) is shown: the shortest decimal whose SI value is exactly
/// `si` (so 90° reads `90`, not `90.00000000000001`).
fn number_text(unit: Unit, si: f64) -> String {
    let shown = unit.from_si(si);
    for digits in 1..=17 {
        let candidate = format!("{:.*e}", digits - 1, shown);
        if let Ok(v) = candidate.parse::<f64>() {
            if unit.to_si(v) == si {
                return format!("{v}");
            }
        }
    }
    format!("{shown}")
}

/// The shortest text of a plain number.
fn plain_text(x: f64) -> String {
    format!("{x}")
}

/// Splits `T_Z6(phi2)` into the matrix and the text of its argument.
fn split_operation(text: &str) -> OperationDraft {
    let t = text.trim();
    let split = t.find('(').and_then(|open| {
        let kind = Elementary::from_name(t.get(..open)?.trim())?;
        let inner = t.get(open + 1..)?.strip_suffix(')')?;
        Some(OperationDraft {
            kind,
            arg: inner.trim().to_string(),
        })
    });
    split.unwrap_or_else(|| OperationDraft {
        kind: Elementary::Z1,
        arg: t.to_string(),
    })
}

/// Why stored text is not a draft this version can read.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum StoredDraftError {
    /// Not JSON at all.
    NotJson {
        /// The JSON parser's message.
        message: String,
    },
    /// JSON without a numeric `version` field.
    NoVersion,
    /// A version this code does not know.
    UnsupportedVersion {
        /// The stored version.
        found: u64,
    },
    /// The right version, but the fields are not what it has.
    Invalid {
        /// The parser's message.
        message: String,
    },
}

impl StoredDraftError {
    /// Why the stored chain cannot be read, in the language of `cat` (the JSON parser's
    /// own words stay as they are).
    #[must_use]
    pub fn message(&self, cat: &'static Catalogue) -> String {
        match self {
            Self::NotJson { message } => {
                cat.fill("editor.stored.not_json", &[("message", message)])
            }
            Self::NoVersion => cat.text("editor.stored.no_version").to_string(),
            Self::UnsupportedVersion { found } => {
                let (found, version) = (found.to_string(), DRAFT_FORMAT_VERSION.to_string());
                let args = [("found", found.as_str()), ("version", version.as_str())];
                cat.fill("editor.stored.unsupported_version", &args)
            }
            Self::Invalid { message } => cat.fill("editor.stored.invalid", &[("message", message)]),
        }
    }
}

impl fmt::Display for StoredDraftError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message(english()))
    }
}

impl std::error::Error for StoredDraftError {}

impl Default for Draft {
    fn default() -> Self {
        Self::empty()
    }
}

/// Moves item `from` of `items` to `to` (both clamped); `false` when nothing moved.
fn move_item<T>(items: &mut Vec<T>, from: usize, to: usize) -> bool {
    if from >= items.len() || to >= items.len() || from == to {
        return false;
    }
    let item = items.remove(from);
    items.insert(to, item);
    true
}

impl Draft {
    /// An empty chain: no members, M at the origin of the last frame, the default grid
    /// 0:0.01:10.
    #[must_use]
    pub fn empty() -> Self {
        Self {
            version: DRAFT_FORMAT_VERSION,
            name: "my-chain".into(),
            title: String::new(),
            description: String::new(),
            members: Vec::new(),
            point: ["0".into(), "0".into(), "0".into()],
            parameters: Vec::new(),
            joints: Vec::new(),
            time: ["0".into(), "0.01".into(), "10".into()],
            translations: Vec::new(),
        }
    }

    /// The draft of a chain's spec: every number in the unit it is shown in.
    #[must_use]
    pub fn from_spec(spec: &ChainSpec) -> Self {
        let members = spec
            .transforms
            .iter()
            .map(|t| match t {
                TransformSpec::Operations(ops) => MemberDraft {
                    kind: MemberKind::Operations,
                    ops: ops.iter().map(|o| split_operation(o)).collect(),
                    dh: DhDraft::default(),
                },
                TransformSpec::Dh(row) => MemberDraft {
                    kind: MemberKind::Dh,
                    ops: Vec::new(),
                    dh: DhDraft {
                        convention: row.convention,
                        theta: row.theta.clone(),
                        d: row.d.clone(),
                        a: row.a.clone(),
                        alpha: row.alpha.clone(),
                    },
                },
            })
            .collect();
        let parameters = spec
            .parameters
            .iter()
            .map(|p| ParameterDraft {
                name: p.name.clone(),
                value: number_text(p.unit, p.value),
                unit: p.unit,
            })
            .collect();
        let joints = spec
            .joints
            .iter()
            .map(|j| {
                let u = |x: f64| number_text(j.unit, x);
                let mut motion = MotionDraft::default();
                match j.motion {
                    MotionLaw::Constant { q0 } => {
                        motion.law = Law::Constant;
                        motion.q0 = u(q0);
                    }
                    MotionLaw::Linear { q0, omega } => {
                        motion.law = Law::Linear;
                        (motion.q0, motion.omega) = (u(q0), u(omega));
                    }
                    MotionLaw::Quadratic { q0, omega, epsilon } => {
                        motion.law = Law::Quadratic;
                        (motion.q0, motion.omega, motion.epsilon) = (u(q0), u(omega), u(epsilon));
                    }
                    MotionLaw::Harmonic {
                        centre,
                        amplitude,
                        frequency,
                        phase,
                    } => {
                        motion.law = Law::Harmonic;
                        (motion.centre, motion.amplitude) = (u(centre), u(amplitude));
                        (motion.frequency, motion.phase) =
                            (plain_text(frequency), plain_text(phase));
                    }
                }
                JointDraft {
                    name: j.name.clone(),
                    label: j.label.clone().unwrap_or_default(),
                    unit: j.unit,
                    motion,
                    range: j.range.map_or_else(Default::default, |(a, b)| [u(a), u(b)]),
                }
            })
            .collect();
        let (t0, dt, t1) = spec.time;
        Self {
            version: DRAFT_FORMAT_VERSION,
            name: spec.name.clone(),
            title: spec.title.clone(),
            description: spec.description.clone(),
            members,
            point: spec.point.clone(),
            parameters,
            joints,
            time: [plain_text(t0), plain_text(dt), plain_text(t1)],
            translations: spec
                .translations
                .iter()
                .map(|w| TranslationDraft {
                    language: w.language.code().to_string(),
                    title: w.title.clone(),
                    description: w.description.clone(),
                })
                .collect(),
        }
    }

    /// The draft of a chain.
    #[must_use]
    pub fn from_chain(chain: &Chain) -> Self {
        Self::from_spec(chain.spec())
    }

    /// Adds a member at the end: a row with one elementary matrix T_Z6 (its argument
    /// empty), or a standard DH row with d = a = α = 0.
    pub fn add_member(&mut self, kind: MemberKind) {
        self.members.push(MemberDraft {
            kind,
            ops: vec![OperationDraft {
                kind: Elementary::Z6,
                arg: String::new(),
            }],
            dh: DhDraft {
                convention: DhConvention::Standard,
                theta: String::new(),
                d: "0".into(),
                a: "0".into(),
                alpha: "0".into(),
            },
        });
    }

    /// Removes member `i` (nothing when there is none).
    pub fn remove_member(&mut self, i: usize) {
        if i < self.members.len() {
            self.members.remove(i);
        }
    }

    /// Moves member `from` to position `to`; `false` when nothing moved.
    pub fn move_member(&mut self, from: usize, to: usize) -> bool {
        move_item(&mut self.members, from, to)
    }

    /// Adds an elementary matrix T_Z1 with an empty argument at the end of member `i`.
    pub fn add_operation(&mut self, i: usize) {
        if let Some(m) = self.members.get_mut(i) {
            m.ops.push(OperationDraft {
                kind: Elementary::Z1,
                arg: String::new(),
            });
        }
    }

    /// Removes operation `op` of member `i`.
    pub fn remove_operation(&mut self, i: usize, op: usize) {
        if let Some(m) = self.members.get_mut(i) {
            if op < m.ops.len() {
                m.ops.remove(op);
            }
        }
    }

    /// Moves operation `from` of member `i` to position `to`; `false` when nothing moved.
    pub fn move_operation(&mut self, i: usize, from: usize, to: usize) -> bool {
        self.members
            .get_mut(i)
            .is_some_and(|m| move_item(&mut m.ops, from, to))
    }

    /// Adds a parameter at the end: no name, value empty, in metres.
    pub fn add_parameter(&mut self) {
        self.parameters.push(ParameterDraft {
            name: String::new(),
            value: String::new(),
            unit: Unit::Metre,
        });
    }

    /// Removes parameter `i`.
    pub fn remove_parameter(&mut self, i: usize) {
        if i < self.parameters.len() {
            self.parameters.remove(i);
        }
    }

    /// Adds a joint at the end: no name, in radians, a linear law from 0 with ω empty,
    /// no range.
    pub fn add_joint(&mut self) {
        self.joints.push(JointDraft {
            name: String::new(),
            label: String::new(),
            unit: Unit::Radian,
            motion: MotionDraft {
                law: Law::Linear,
                q0: "0".into(),
                ..MotionDraft::default()
            },
            range: Default::default(),
        });
    }

    /// Removes joint `i`.
    pub fn remove_joint(&mut self, i: usize) {
        if i < self.joints.len() {
            self.joints.remove(i);
        }
    }

    /// Moves joint `from` to position `to`; `false` when nothing moved.
    pub fn move_joint(&mut self, from: usize, to: usize) -> bool {
        move_item(&mut self.joints, from, to)
    }

    /// The chain's spec, with every number read and converted to SI units and radians
    /// (through the chain files' own reading of `{ value, unit }` and motion laws).
    /// Expressions are not checked here: [`build`](Self::build) does.
    ///
    /// # Errors
    /// Every field that is not a number where one is needed, a range whose min is not
    /// below its max, a time grid that cannot be made, an empty name, too many members.
    pub fn to_spec(&self) -> Result<ChainSpec, Vec<DraftError>> {
        let mut errors = Vec::new();
        let error = |field, problem: Problem| DraftError::new(field, None, problem);
        if self.name.trim().is_empty() {
            let e = error(Field::Name, Problem::NoName);
            errors.push(e);
        }
        if self.members.len() > MAX_TRANSFORMS {
            let e = error(
                Field::Members,
                Problem::TooManyMembers {
                    count: self.members.len(),
                },
            );
            errors.push(e);
        }
        let mut parameters = Vec::new();
        for (i, p) in self.parameters.iter().enumerate() {
            let Some(v) = number(&p.value, Field::ParameterValue(i), &mut errors) else {
                continue;
            };
            let written = ParameterValue::WithUnit(ParameterWithUnit {
                value: v,
                unit: Some(p.unit.symbol().to_string()),
                range: None,
            });
            if let Ok((value, unit)) = written.to_si(Unit::Metre) {
                parameters.push(Parameter {
                    name: p.name.trim().to_string(),
                    value,
                    unit,
                    range: None,
                });
            }
        }
        let mut joints = Vec::new();
        for (i, j) in self.joints.iter().enumerate() {
            let read = |c: Coefficient, required: bool, errors: &mut Vec<DraftError>| {
                let text = j.motion.text(c);
                if !required && text.trim().is_empty() {
                    return Some(0.0);
                }
                let field = Field::Motion {
                    joint: i,
                    coefficient: c,
                };
                number(text, field, errors)
            };
            let values: Vec<Option<f64>> = j
                .motion
                .law
                .coefficients()
                .iter()
                .map(|&(c, required)| read(c, required, &mut errors))
                .collect();
            let range = match [j.range[0].trim(), j.range[1].trim()] {
                ["", ""] => Some(None),
                _ => {
                    let min = number(&j.range[0], Field::Range { joint: i, end: 0 }, &mut errors);
                    let max = number(&j.range[1], Field::Range { joint: i, end: 1 }, &mut errors);
                    match (min, max) {
                        (Some(a), Some(b)) if a < b => {
                            Some(Some((j.unit.to_si(a), j.unit.to_si(b))))
                        }
                        (Some(a), Some(b)) => {
                            errors.push(error(
                                Field::Range { joint: i, end: 1 },
                                Problem::RangeOrder {
                                    min: a.to_string(),
                                    max: b.to_string(),
                                },
                            ));
                            None
                        }
                        _ => None,
                    }
                }
            };
            let v: Option<Vec<f64>> = values.into_iter().collect();
            let (Some(v), Some(range)) = (v, range) else {
                continue;
            };
            let entry = match (j.motion.law, v.as_slice()) {
                (Law::Constant, &[q0]) => MotionEntry::Constant { q0 },
                (Law::Linear, &[q0, omega]) => MotionEntry::Linear { q0, omega },
                (Law::Quadratic, &[q0, omega, epsilon]) => {
                    MotionEntry::Quadratic { q0, omega, epsilon }
                }
                (Law::Harmonic, &[centre, amplitude, frequency, phase]) => MotionEntry::Harmonic {
                    centre,
                    amplitude,
                    frequency,
                    phase,
                },
                _ => continue, // ok-unreachable: one value per coefficient of the law
            };
            let label = j.label.trim();
            joints.push(Joint {
                name: j.name.trim().to_string(),
                label: (!label.is_empty()).then(|| label.to_string()),
                unit: j.unit,
                motion: entry.to_si(j.unit),
                range,
            });
        }
        let t: Vec<Option<f64>> = (0..3)
            .map(|k| number(&self.time[k], Field::Time(k), &mut errors))
            .collect();
        let time = match t.as_slice() {
            &[Some(t0), Some(dt), Some(t1)] => match TimeGrid::new(t0, dt, t1) {
                Ok(_) => Some((t0, dt, t1)),
                Err(e) => {
                    let field = match e {
                        GridError::NotFinite { field } => TIME_FIELDS
                            .iter()
                            .position(|f| *f == field)
                            .map_or(Field::Time(1), Field::Time),
                        GridError::StepNotPositive { .. } | GridError::TooManySamples { .. } => {
                            Field::Time(1)
                        }
                        GridError::EndBeforeStart { .. } => Field::Time(2),
                    };
                    errors.push(error(field, Problem::Grid(e)));
                    None
                }
            },
            _ => None,
        };
        if !errors.is_empty() {
            return Err(errors);
        }
        let transforms = self
            .members
            .iter()
            .map(|m| match m.kind {
                MemberKind::Operations => {
                    TransformSpec::Operations(m.ops.iter().map(OperationDraft::to_text).collect())
                }
                MemberKind::Dh => TransformSpec::Dh(DhRow {
                    convention: m.dh.convention,
                    theta: m.dh.theta.clone(),
                    d: m.dh.d.clone(),
                    a: m.dh.a.clone(),
                    alpha: m.dh.alpha.clone(),
                }),
            })
            .collect();
        Ok(ChainSpec {
            name: self.name.trim().to_string(),
            title: self.title.trim().to_string(),
            description: self.description.trim().to_string(),
            parameters,
            joints,
            transforms,
            point: self.point.clone(),
            time: time.unwrap_or((0.0, 0.01, 10.0)),
            translations: self
                .translations
                .iter()
                .filter_map(|t| {
                    Some(Wording {
                        language: Language::from_code(&t.language)?,
                        title: t.title.clone(),
                        description: t.description.clone(),
                    })
                })
                .collect(),
        })
    }

    /// The problem `e` of [`Chain::new`] at the field of this draft it is in, with the
    /// column in that field's text.
    fn map_chain_error(&self, e: &ChainError) -> DraftError {
        let (field, shift) = match e.place() {
            Place::Parameter(i) => match e {
                ChainError::NotFinite { .. } => (Field::ParameterValue(i), 0),
                _ => (Field::ParameterName(i), 0),
            },
            Place::Joint(i) => (Field::JointName(i), 0),
            Place::Operation { transform, op } => {
                // The argument's text starts after `T_Zk(`.
                let name = self
                    .members
                    .get(transform)
                    .and_then(|m| m.ops.get(op))
                    .map_or(4, |o| o.kind.name().chars().count());
                (
                    Field::Operation {
                        member: transform,
                        op,
                    },
                    name + 1,
                )
            }
            Place::Dh { transform, field } => (
                Field::Dh {
                    member: transform,
                    entry: DhEntry::from_name(field).unwrap_or(DhEntry::Theta),
                },
                0,
            ),
            Place::Point(c) => (Field::Point(c), 0),
            Place::Time => (Field::Time(1), 0),
            Place::Chain => (Field::Members, 0),
        };
        // The names put in place of bad ones are not the student's: leave them out.
        let problem = match e {
            ChainError::UnknownSymbol {
                place,
                name,
                column,
                known,
            } => ChainError::UnknownSymbol {
                place: place.clone(),
                name: name.clone(),
                column: *column,
                known: known
                    .iter()
                    .filter(|k| !k.starts_with(STAND_IN))
                    .cloned()
                    .collect(),
            },
            _ => e.clone(),
        };
        DraftError::new(
            field,
            e.column().map(|c| c.saturating_sub(shift).max(1)),
            Problem::Chain(problem),
        )
    }

    /// Builds the chain through the core ([`Chain::new`]).
    ///
    /// # Errors
    /// Every problem at its field: all the numbers that cannot be read, or else every
    /// name that cannot be used and every expression that does not parse or names
    /// something undefined.
    pub fn build(&self) -> Result<Chain, Vec<DraftError>> {
        let mut spec = self.to_spec()?;
        let mut errors = Vec::new();
        // Each problem is reported, its place made harmless (an expression set to 0, a
        // bad name replaced by one nobody types) and the chain built again, so every
        // problem is found at once. Each round clears one place.
        let places = spec.parameters.len()
            + spec.joints.len()
            + 3
            + self
                .members
                .iter()
                .map(|m| m.ops.len().max(4))
                .sum::<usize>();
        for _ in 0..=places {
            match Chain::new(spec.clone()) {
                Ok(chain) if errors.is_empty() => return Ok(chain),
                Ok(_) => return Err(errors),
                Err(e) => {
                    errors.push(self.map_chain_error(&e));
                    if !blank(&mut spec, &e.place()) {
                        return Err(errors);
                    }
                }
            }
        }
        Err(errors)
    }

    /// The chain file (TOML, format version 1) of this draft: numbers in the units they
    /// are typed in, expressions as typed. [`load`](super::load) reads it back into the
    /// chain [`build`](Self::build) makes.
    ///
    /// # Errors
    /// The draft's problems, as [`build`](Self::build): only a valid chain is written.
    pub fn to_toml(&self) -> Result<String, Vec<DraftError>> {
        self.build()?;
        let mut out = String::new();
        let line = |out: &mut String, s: String| {
            out.push_str(&s);
            out.push('\n');
        };
        line(
            &mut out,
            "# A chain made in Chainlab's chain editor.".into(),
        );
        line(&mut out, "chainlab = 1".into());
        line(&mut out, format!("name = {}", quote(self.name.trim())));
        if self.translations.is_empty() {
            if !self.title.trim().is_empty() {
                line(&mut out, format!("title = {}", quote(self.title.trim())));
            }
            if !self.description.trim().is_empty() {
                line(
                    &mut out,
                    format!("description = {}", quote(self.description.trim())),
                );
            }
        } else {
            // Each text per language (`title.en`, `title.sk`); the English one is required.
            line(&mut out, format!("title.en = {}", quote(self.title.trim())));
            for t in &self.translations {
                line(
                    &mut out,
                    format!("title.{} = {}", t.language, quote(&t.title)),
                );
            }
            line(
                &mut out,
                format!("description.en = {}", quote(self.description.trim())),
            );
            for t in &self.translations {
                line(
                    &mut out,
                    format!("description.{} = {}", t.language, quote(&t.description)),
                );
            }
        }
        let n = self.members.len() + 1;
        line(
            &mut out,
            format!(
                "point = [{}]                  # r_{n}M",
                self.point
                    .iter()
                    .map(|p| quote(p))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        );
        let num = |s: &str| format!("{:?}", s.trim().parse::<f64>().unwrap_or(0.0));
        line(&mut out, String::new());
        line(&mut out, "[time]".into());
        for (k, f) in TIME_FIELDS.iter().enumerate() {
            line(&mut out, format!("{f} = {}", num(&self.time[k])));
        }
        if !self.parameters.is_empty() {
            line(&mut out, String::new());
            line(&mut out, "[parameters]".into());
            for p in &self.parameters {
                line(
                    &mut out,
                    format!(
                        "{} = {{ value = {}, unit = \"{}\" }}",
                        key(p.name.trim()),
                        num(&p.value),
                        p.unit.symbol()
                    ),
                );
            }
        }
        for j in &self.joints {
            line(&mut out, String::new());
            line(&mut out, "[[joints]]".into());
            line(&mut out, format!("name = {}", quote(j.name.trim())));
            if !j.label.trim().is_empty() {
                line(&mut out, format!("label = {}", quote(j.label.trim())));
            }
            line(&mut out, format!("unit = \"{}\"", j.unit.symbol()));
            let mut fields = vec![format!("law = \"{}\"", j.motion.law.name())];
            for &(c, _) in j.motion.law.coefficients() {
                let text = j.motion.text(c);
                if !text.trim().is_empty() {
                    fields.push(format!("{} = {}", c.name(), num(text)));
                }
            }
            line(&mut out, format!("motion = {{ {} }}", fields.join(", ")));
            if !j.range[0].trim().is_empty() {
                line(
                    &mut out,
                    format!("range = [{}, {}]", num(&j.range[0]), num(&j.range[1])),
                );
            }
        }
        for (i, m) in self.members.iter().enumerate() {
            line(&mut out, String::new());
            line(
                &mut out,
                format!(
                    "[[transforms]]                        # {}",
                    transform_label(i)
                ),
            );
            match m.kind {
                MemberKind::Operations => {
                    let ops: Vec<String> = m.ops.iter().map(|o| quote(&o.to_text())).collect();
                    line(&mut out, format!("ops = [{}]", ops.join(", ")));
                }
                MemberKind::Dh => line(
                    &mut out,
                    format!(
                        "dh = {{ convention = \"{}\", theta = {}, d = {}, a = {}, alpha = {} }}",
                        m.dh.convention.name(),
                        quote(&m.dh.theta),
                        quote(&m.dh.d),
                        quote(&m.dh.a),
                        quote(&m.dh.alpha)
                    ),
                ),
            }
        }
        Ok(out)
    }

    /// The draft as JSON, to store.
    #[must_use]
    pub fn to_json(&self) -> String {
        // Strings, numbers and lists always serialise.
        serde_json::to_string(self).unwrap_or_default()
    }

    /// Reads stored JSON.
    ///
    /// # Errors
    /// A [`StoredDraftError`] when the text is not JSON, has no version or another
    /// version, or its fields are not those of this version.
    pub fn from_json(text: &str) -> Result<Self, StoredDraftError> {
        let value: serde_json::Value =
            serde_json::from_str(text).map_err(|e| StoredDraftError::NotJson {
                message: e.to_string(),
            })?;
        let version = value
            .get("version")
            .and_then(serde_json::Value::as_u64)
            .ok_or(StoredDraftError::NoVersion)?;
        if version != u64::from(DRAFT_FORMAT_VERSION) {
            return Err(StoredDraftError::UnsupportedVersion { found: version });
        }
        serde_json::from_value(value).map_err(|e| StoredDraftError::Invalid {
            message: e.to_string(),
        })
    }
}

/// Makes `place` harmless: an expression `0`, a name one nobody types; `false` when
/// nothing can be done there.
fn blank(spec: &mut ChainSpec, place: &Place) -> bool {
    match *place {
        Place::Operation { transform, op } => {
            match spec.transforms.get_mut(transform) {
                Some(TransformSpec::Operations(ops)) => match ops.get_mut(op) {
                    Some(text) => {
                        // Keep the matrix if its name reads; else a harmless one.
                        let kind = split_operation(text).kind;
                        *text = format!("{}(0)", kind.name());
                        true
                    }
                    None => false,
                },
                _ => false,
            }
        }
        Place::Dh { transform, field } => match spec.transforms.get_mut(transform) {
            Some(TransformSpec::Dh(row)) => {
                let slot = match field {
                    "theta" => &mut row.theta,
                    "d" => &mut row.d,
                    "a" => &mut row.a,
                    _ => &mut row.alpha,
                };
                *slot = "0".into();
                true
            }
            _ => false,
        },
        Place::Point(c) => match spec.point.get_mut(c) {
            Some(p) => {
                *p = "0".into();
                true
            }
            None => false,
        },
        Place::Parameter(i) => match spec.parameters.get_mut(i) {
            Some(p) => {
                p.name = format!("{STAND_IN}parameter_{i}");
                true
            }
            None => false,
        },
        Place::Joint(i) => match spec.joints.get_mut(i) {
            Some(j) => {
                j.name = format!("{STAND_IN}joint_{i}");
                true
            }
            None => false,
        },
        Place::Time | Place::Chain => false,
    }
}

/// A TOML basic string.
fn quote(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\t' => out.push_str("\\t"),
            '\r' => out.push_str("\\r"),
            c if c.is_control() => out.push_str(&format!("\\u{:04X}", u32::from(c))),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// A TOML key: bare when it can be, quoted otherwise (`φ12`).
fn key(s: &str) -> String {
    let bare = !s.is_empty()
        && s.chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
    if bare {
        s.to_string()
    } else {
        quote(s)
    }
}

/// What [`restore`] found in storage.
#[derive(Debug, Clone, PartialEq)]
pub struct RestoredDraft {
    /// The stored draft, if one could be read.
    pub draft: Option<Draft>,
    /// Why the stored text could not be read, if it could not: the caller keeps that text
    /// aside rather than overwriting it.
    pub error: Option<StoredDraftError>,
}

/// The draft to continue with, from what storage holds (`None`: nothing stored). Never
/// fails: unreadable text gives no draft and the reason.
#[must_use]
pub fn restore(stored: Option<&str>) -> RestoredDraft {
    match stored.map(Draft::from_json) {
        None => RestoredDraft {
            draft: None,
            error: None,
        },
        Some(Ok(d)) => RestoredDraft {
            draft: Some(d),
            error: None,
        },
        Some(Err(e)) => RestoredDraft {
            draft: None,
            error: Some(e),
        },
    }
}

mod elementary_name {
    use serde::{Deserialize, Deserializer, Serializer};

    use crate::kinematics::Elementary;

    pub(super) fn serialize<S: Serializer>(k: &Elementary, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(k.name())
    }

    pub(super) fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Elementary, D::Error> {
        let name = String::deserialize(d)?;
        Elementary::from_name(&name)
            .ok_or_else(|| serde::de::Error::custom(format!("unknown elementary matrix '{name}'")))
    }
}

mod unit_symbol {
    use serde::{Deserialize, Deserializer, Serializer};

    use crate::kinematics::Unit;

    pub(super) fn serialize<S: Serializer>(u: &Unit, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(u.symbol())
    }

    pub(super) fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Unit, D::Error> {
        let symbol = String::deserialize(d)?;
        Unit::from_symbol(&symbol)
            .ok_or_else(|| serde::de::Error::custom(format!("unknown unit '{symbol}'")))
    }
}

mod convention_name {
    use serde::{Deserialize, Deserializer, Serializer};

    use crate::kinematics::DhConvention;

    pub(super) fn serialize<S: Serializer>(c: &DhConvention, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(c.name())
    }

    pub(super) fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<DhConvention, D::Error> {
        match String::deserialize(d)?.as_str() {
            "standard" => Ok(DhConvention::Standard),
            "modified" => Ok(DhConvention::Modified),
            other => Err(serde::de::Error::custom(format!(
                "unknown DH convention '{other}'"
            ))),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::i18n::{catalogue, Language};

    #[test]
    fn messages_follow_the_language() {
        let mut draft = Draft::empty();
        draft.name = " ".into();
        let errors = draft.build().unwrap_err();
        let e = errors.iter().find(|e| e.field == Field::Name).unwrap();
        assert_eq!(e.to_string(), e.message(english()));
        assert!(e.to_string().starts_with("name: the chain needs a name"));
        let sk = catalogue(Language::Slovak);
        assert!(
            e.message(sk).starts_with("name: reťazec potrebuje názov"),
            "{}",
            e.message(sk)
        );
        let uk = catalogue(Language::Ukrainian);
        assert_eq!(Field::Point(1).label_in(uk), "Точка M, y");
        assert_eq!(Field::Point(1).label(), "Point M, y");
        assert_eq!(
            elementary_caption_in(Elementary::Z6, sk),
            "T_Z6 rotácia okolo z"
        );
        let stored = StoredDraftError::UnsupportedVersion { found: 9 };
        assert!(stored
            .to_string()
            .starts_with("the stored chain has version 9"));
        assert!(stored
            .message(uk)
            .starts_with("збережений ланцюг має версію 9"));
    }
}
