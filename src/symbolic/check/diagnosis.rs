//! What is wrong with an entry or with a whole answer: data, plus one English sentence
//! each (`Display`).
//!
//! Every diagnosis is a certain fact about the student's answer, established exactly
//! (canonical forms compared) or by an agreeing numeric check for entries outside the
//! exact class. Symbols are written as the student writes them: joint labels (`q1`)
//! when the answers use labels, the chain's names (`phi2`) otherwise.

use std::fmt;

use super::answer::Position;
use crate::steps::Shape;

/// A degree value found inside a sine or cosine, and how to write it in radians.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DegreeConversion {
    /// The number as the student typed it (`90`).
    pub degrees: String,
    /// The same angle in radians, in the input syntax (`pi/2`).
    pub radians: String,
}

/// One certain finding about a wrong entry.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Diagnosis {
    /// The entry is the reference with the opposite sign.
    SignReversed,
    /// The reference minus the entry is one or two terms of the reference (in its
    /// canonical form or multiplied out into sines and cosines of single angles): these
    /// terms are missing.
    Missing {
        /// The missing terms, in the input syntax (`-l2*sin(q1)*sin(q2)`).
        terms: String,
    },
    /// The entry minus the reference is one or two of the entry's own terms: they do not
    /// belong there.
    Extra {
        /// The extra terms, in the input syntax.
        terms: String,
    },
    /// The entry has one or two terms of the reference with the opposite sign.
    TermSignReversed {
        /// The reference's terms whose sign is reversed, in the input syntax.
        terms: String,
    },
    /// The entry times this symbol is the reference.
    MissingFactor {
        /// The symbol.
        factor: String,
    },
    /// The entry is the reference times this symbol.
    ExtraFactor {
        /// The symbol.
        factor: String,
    },
    /// The entry belongs at `other`, and the student's entry at `other` belongs here.
    Swapped {
        /// The other position.
        other: Position,
    },
    /// The entry is the reference's entry at `other` (and at no other position).
    BelongsAt {
        /// Where this entry belongs.
        other: Position,
    },
    /// The entry is the one of the product taken in the reversed order.
    ReversedOrder {
        /// That product, as written in the paper (`T_23·T_12`, `T_Z1(l2)·T_Z6(phi3)`).
        product: String,
    },
    /// The entry is the one of the product with a factor left out.
    FactorMissing {
        /// The product without it (`T_Z1(l2)`, `T_12·T_34`).
        product: String,
        /// The factor left out (`T_Z6(phi3)`, `T_23`).
        missing: String,
    },
    /// The entry is the reference's with these angles negated (φ → −φ, and their rates).
    AngleReversed {
        /// The angles.
        angles: Vec<String>,
    },
    /// A sine or cosine has an angle in degrees: in radians the entry is correct.
    Degrees {
        /// Each degree value and its radian form.
        conversions: Vec<DegreeConversion>,
    },
    /// With sin and cos exchanged everywhere in it, the entry is correct.
    SinCosSwapped,
    /// The entry uses a symbol the chain does not define.
    UnknownSymbol {
        /// The symbol.
        name: String,
        /// When the symbol is a joint's label (and the answers do not use labels), the
        /// joint's name it stands for.
        label_of: Option<String>,
        /// The symbols the chain defines (parameters and joints).
        known: Vec<String>,
    },
}

impl Diagnosis {
    /// A short stable identifier, for programs (`sign-reversed`, `missing`, …).
    #[must_use]
    pub fn kind(&self) -> &'static str {
        match self {
            Self::SignReversed => "sign-reversed",
            Self::Missing { .. } => "missing",
            Self::Extra { .. } => "extra",
            Self::TermSignReversed { .. } => "term-sign-reversed",
            Self::MissingFactor { .. } => "missing-factor",
            Self::ExtraFactor { .. } => "extra-factor",
            Self::Swapped { .. } => "swapped",
            Self::BelongsAt { .. } => "belongs-at",
            Self::ReversedOrder { .. } => "reversed-order",
            Self::FactorMissing { .. } => "factor-missing",
            Self::AngleReversed { .. } => "angle-reversed",
            Self::Degrees { .. } => "degrees",
            Self::SinCosSwapped => "sin-cos-swapped",
            Self::UnknownSymbol { .. } => "unknown-symbol",
        }
    }
}

/// `a`, `a and b`, `a, b and c`.
fn and_list(items: &[String]) -> String {
    match items {
        [] => String::new(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} and {last}", init.join(", ")),
    }
}

fn negated_angles(angles: &[String]) -> String {
    let minus: Vec<String> = angles.iter().map(|a| format!("−{a}")).collect();
    and_list(&minus)
}

fn angle_subject(angles: &[String]) -> String {
    if angles.len() == 1 {
        format!("the angle {} has", angles[0])
    } else {
        format!("the angles {} have", and_list(angles))
    }
}

/// The entry at a position, in words: `the entry in row 2, column 1`.
fn entry_at(p: Position) -> String {
    format!("the entry in {p}")
}

impl fmt::Display for Diagnosis {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::SignReversed => f.write_str("the sign of this entry is reversed"),
            Self::Missing { terms } => write!(f, "missing: {terms}"),
            Self::Extra { terms } => write!(f, "extra: {terms}"),
            Self::TermSignReversed { terms } => {
                write!(f, "the sign of the term {terms} is reversed")
            }
            Self::MissingFactor { factor } => write!(f, "a factor is missing: {factor}"),
            Self::ExtraFactor { factor } => write!(f, "an extra factor: {factor}"),
            Self::Swapped { other } => {
                write!(f, "this entry and {} are swapped", entry_at(*other))
            }
            Self::BelongsAt { other } => write!(f, "this is {}", entry_at(*other)),
            Self::ReversedOrder { product } => {
                write!(f, "this is {product}: the order of the product is reversed")
            }
            Self::FactorMissing { product, missing } => {
                write!(f, "this is {product}: {missing} is missing from the product")
            }
            Self::AngleReversed { angles } => write!(
                f,
                "{} the wrong direction: this is the entry for {}",
                angle_subject(angles),
                negated_angles(angles)
            ),
            Self::Degrees { conversions } => {
                let parts: Vec<String> = conversions
                    .iter()
                    .map(|c| format!("{} degrees as {}", c.degrees, c.radians))
                    .collect();
                write!(f, "degrees used: write {}", and_list(&parts))
            }
            Self::SinCosSwapped => f.write_str("sin and cos are swapped in this entry"),
            Self::UnknownSymbol {
                name,
                label_of: Some(joint),
                ..
            } => write!(
                f,
                "'{name}' is not a symbol of this chain: it is the label of the joint {joint}, so write {joint} or answer with labels"
            ),
            Self::UnknownSymbol { name, known, .. } => write!(
                f,
                "'{name}' is not a symbol of this chain (it has {}, and rates such as q_dot and q_ddot)",
                and_list(known)
            ),
        }
    }
}

/// A certain finding about a whole matrix or vector.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum StepDiagnosis {
    /// Every entry is that of the product taken in the reversed order.
    ReversedOrder {
        /// That product (`T_23·T_12`).
        product: String,
    },
    /// Every entry is that of the product with a factor left out.
    FactorMissing {
        /// The product without it.
        product: String,
        /// The factor left out.
        missing: String,
    },
    /// Every entry is the reference's with these angles negated.
    AngleReversed {
        /// The angles.
        angles: Vec<String>,
        /// Whether the answer is a matrix or a vector.
        shape: Shape,
    },
    /// The 3×3 rotation block is the transpose of the reference's (which is not
    /// symmetric): the inverse rotation.
    RotationTransposed,
    /// The rotation block R is not a rotation: RᵀR is not the identity.
    NotOrthonormal,
    /// The rotation block is orthonormal but its determinant is −1: a reflection.
    Reflection,
    /// The last row of the matrix is not `[0 0 0 1]`.
    LastRow,
    /// The last entry of the vector is not what a homogeneous vector has there.
    LastEntry {
        /// 1 for a position, 0 for a velocity or an acceleration.
        expected: u8,
    },
}

impl StepDiagnosis {
    /// A short stable identifier, for programs (`reversed-order`, `last-row`, …).
    #[must_use]
    pub fn kind(&self) -> &'static str {
        match self {
            Self::ReversedOrder { .. } => "reversed-order",
            Self::FactorMissing { .. } => "factor-missing",
            Self::AngleReversed { .. } => "angle-reversed",
            Self::RotationTransposed => "rotation-transposed",
            Self::NotOrthonormal => "not-orthonormal",
            Self::Reflection => "reflection",
            Self::LastRow => "last-row",
            Self::LastEntry { .. } => "last-entry",
        }
    }
}

impl fmt::Display for StepDiagnosis {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::ReversedOrder { product } => {
                write!(f, "this is {product}: the order of the product is reversed")
            }
            Self::FactorMissing { product, missing } => {
                write!(f, "this is {product}: {missing} is missing from the product")
            }
            Self::AngleReversed { angles, shape } => write!(
                f,
                "{} the wrong direction: this is the {} for {}",
                angle_subject(angles),
                match shape {
                    Shape::Matrix => "matrix",
                    Shape::Vector => "vector",
                },
                negated_angles(angles)
            ),
            Self::RotationTransposed => {
                f.write_str("the rotation block is transposed: this is the inverse rotation")
            }
            Self::NotOrthonormal => f.write_str(
                "the rotation block is not a rotation: its columns are not orthonormal (RᵀR is not the identity)",
            ),
            Self::Reflection => f.write_str(
                "the rotation block is not a rotation: its determinant is −1 (a reflection), not 1",
            ),
            Self::LastRow => f.write_str("the last row of a transformation matrix is [0 0 0 1]"),
            Self::LastEntry { expected: 1 } => {
                f.write_str("the last entry of a position vector is 1")
            }
            Self::LastEntry { .. } => f.write_str(
                "the last entry of a velocity or an acceleration vector is 0",
            ),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_read_as_sentences() {
        assert_eq!(
            Diagnosis::AngleReversed {
                angles: vec!["phi2".into()]
            }
            .to_string(),
            "the angle phi2 has the wrong direction: this is the entry for −phi2"
        );
        assert_eq!(
            Diagnosis::AngleReversed {
                angles: vec!["q1".into(), "q2".into()]
            }
            .to_string(),
            "the angles q1 and q2 have the wrong direction: this is the entry for −q1 and −q2"
        );
        assert_eq!(
            Diagnosis::Degrees {
                conversions: vec![
                    DegreeConversion {
                        degrees: "90".into(),
                        radians: "pi/2".into()
                    },
                    DegreeConversion {
                        degrees: "180".into(),
                        radians: "pi".into()
                    }
                ]
            }
            .to_string(),
            "degrees used: write 90 degrees as pi/2 and 180 degrees as pi"
        );
        assert_eq!(
            Diagnosis::Swapped {
                other: Position::Matrix(1, 0)
            }
            .to_string(),
            "this entry and the entry in row 2, column 1 are swapped"
        );
        assert_eq!(
            and_list(&["a".into(), "b".into(), "c".into()]),
            "a, b and c"
        );
    }
}
