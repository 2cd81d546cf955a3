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

use crate::i18n::{english, Catalogue, Language};
use crate::kinematics::{
    transform_label, Chain, ChainError, ChainSpec, DhConvention, DhRow, Elementary, GridError,
    Joint, MotionLaw, Parameter, Place, TimeGrid, TransformSpec, Unit,
};
use crate::model::entries::{ParameterValue, ParameterWithUnit};
use crate::model::file::MAX_TRANSFORMS;
use crate::model::{Model, Wording};

mod error;
mod field;
mod storage;
mod toml;
mod validate;

pub use crate::kinematics::DhEntry;
pub use crate::model::stored::{StoredError, StoredProblem};
pub use error::{DraftError, Problem};
pub use field::Field;
pub use storage::{restore, RestoredDraft, DRAFT_FORMAT_VERSION};
pub(crate) use toml::{key as toml_key, quote as toml_string};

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

impl DhDraft {
    /// The text of entry `e`.
    #[must_use]
    pub fn entry(&self, e: DhEntry) -> &str {
        e.pick([&self.theta, &self.d, &self.a, &self.alpha])
    }

    /// The text of entry `e`, to change.
    pub fn entry_mut(&mut self, e: DhEntry) -> &mut String {
        e.pick([&mut self.theta, &mut self.d, &mut self.a, &mut self.alpha])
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
            translations: Vec::new(),
        }
    }

    /// The draft of a chain (of no file: no translations).
    #[must_use]
    pub fn from_chain(chain: &Chain) -> Self {
        Self::from_spec(chain.spec())
    }

    /// The draft of a model: its chain, and its file's translations carried as they are.
    #[must_use]
    pub fn from_model(model: &Model) -> Self {
        Self {
            translations: model
                .translations()
                .iter()
                .map(|w| TranslationDraft {
                    language: w.language.code().to_string(),
                    title: w.title.clone(),
                    description: w.description.clone(),
                })
                .collect(),
            ..Self::from_chain(model.chain())
        }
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
}

/// A serde `with` module for a type stored as its name: `$name` writes it, `$read`
/// reads it back, and any other text is "unknown $what '…'".
macro_rules! stored_by_name {
    ($module:ident, $t:ty, $name:expr, $read:expr, $what:literal) => {
        mod $module {
            use serde::{Deserialize, Deserializer, Serializer};

            use crate::kinematics::*;

            pub(super) fn serialize<S: Serializer>(v: &$t, s: S) -> Result<S::Ok, S::Error> {
                s.serialize_str($name(*v))
            }

            pub(super) fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<$t, D::Error> {
                let name = String::deserialize(d)?;
                $read(&name).ok_or_else(|| {
                    serde::de::Error::custom(format!(concat!("unknown ", $what, " '{}'"), name))
                })
            }
        }
    };
}

stored_by_name!(
    elementary_name,
    Elementary,
    Elementary::name,
    Elementary::from_name,
    "elementary matrix"
);
stored_by_name!(unit_symbol, Unit, Unit::symbol, Unit::from_symbol, "unit");
stored_by_name!(
    convention_name,
    DhConvention,
    DhConvention::name,
    |name: &str| match name {
        "standard" => Some(DhConvention::Standard),
        "modified" => Some(DhConvention::Modified),
        _ => None,
    },
    "DH convention"
);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::i18n::{catalogue, Language, UserMessage};

    #[test]
    fn messages_follow_the_language() {
        let mut draft = Draft::empty();
        draft.name = " ".into();
        let errors = draft.build().unwrap_err();
        let e = errors.iter().find(|e| e.field == Field::Name).unwrap();
        assert_eq!(e.to_string(), e.message().render(english()));
        assert!(e.to_string().starts_with("name: the chain needs a name"));
        let sk = catalogue(Language::Slovak);
        assert!(
            e.message()
                .render(sk)
                .starts_with("name: reťazec potrebuje názov"),
            "{}",
            e.message().render(sk)
        );
        let uk = catalogue(Language::Ukrainian);
        assert_eq!(Field::Point(1).label_in(uk), "Точка M, y");
        assert_eq!(Field::Point(1).label(), "Point M, y");
        let stored = StoredError {
            stored: crate::model::stored::Stored::Chain,
            reads: DRAFT_FORMAT_VERSION,
            problem: StoredProblem::UnsupportedVersion { found: 9 },
        };
        assert!(stored
            .to_string()
            .starts_with("the stored chain has version 9"));
        assert!(stored
            .message()
            .render(uk)
            .starts_with("збережений ланцюг має версію 9"));
    }
}
