//! What is wrong with an entry or with a whole answer: data, plus one English sentence
//! each (`Display`).
//!
//! Every diagnosis is a certain fact about the student's answer, established exactly
//! (canonical forms compared) or by an agreeing numeric check for entries outside the
//! exact class. Symbols are written as the student writes them: joint labels (`q1`)
//! when the answers use labels, the chain's names (`phi2`) otherwise.

use std::fmt;

use super::answer::Position;
use crate::i18n::{msg, Message};
use crate::steps::Shape;

/// A degree value found inside a sine or cosine, and how to write it in radians.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DegreeConversion {
    /// The number as the student typed it (`90`).
    pub degrees: String,
    /// The same angle in radians, in the input syntax (`pi/2`).
    pub radians: String,
}

/// A decimal that rounds an exact root (`0.866` for `sqrt(3)/2`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Rounding {
    /// The number as the student typed it.
    pub decimal: String,
    /// The exact value, in the input syntax.
    pub exact: String,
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
    /// Decimals round exact roots: with the roots the entry is correct.
    Rounded {
        /// Each decimal and the root it rounds.
        roundings: Vec<Rounding>,
    },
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
            Self::Rounded { .. } => "rounded",
            Self::UnknownSymbol { .. } => "unknown-symbol",
        }
    }
}

/// `a`, `a and b`, `a, b and c`.
fn negated(angles: &[String]) -> Vec<String> {
    angles.iter().map(|a| format!("−{a}")).collect()
}

impl Diagnosis {
    /// What it says, in any language.
    #[must_use]
    pub fn message(&self) -> Message {
        match self {
            Self::SignReversed => msg("check.diagnosis.sign_reversed"),
            Self::Missing { terms } => msg("check.diagnosis.missing").with("terms", terms),
            Self::Extra { terms } => msg("check.diagnosis.extra").with("terms", terms),
            Self::TermSignReversed { terms } => {
                msg("check.diagnosis.term_sign_reversed").with("terms", terms)
            }
            Self::MissingFactor { factor } => {
                msg("check.diagnosis.missing_factor").with("factor", factor)
            }
            Self::ExtraFactor { factor } => {
                msg("check.diagnosis.extra_factor").with("factor", factor)
            }
            Self::Swapped { other } => {
                msg("check.diagnosis.swapped").with_message("position", other.message())
            }
            Self::BelongsAt { other } => {
                msg("check.diagnosis.belongs_at").with_message("position", other.message())
            }
            Self::ReversedOrder { product } => {
                msg("check.diagnosis.reversed_order").with("product", product)
            }
            Self::FactorMissing { product, missing } => msg("check.diagnosis.factor_missing")
                .with("product", product)
                .with("missing", missing),
            Self::AngleReversed { angles } => msg("check.diagnosis.angle_reversed_entry")
                .counted(angles.len())
                .with_list("angles", angles)
                .with_list("negated", &negated(angles)),
            Self::Degrees { conversions } => {
                let parts = conversions
                    .iter()
                    .map(|c| {
                        msg("check.diagnosis.degrees_as")
                            .with("degrees", &c.degrees)
                            .with("radians", &c.radians)
                    })
                    .collect();
                msg("check.diagnosis.degrees").with_message_list("conversions", parts)
            }
            Self::SinCosSwapped => msg("check.diagnosis.sin_cos_swapped"),
            Self::Rounded { roundings } => {
                let parts = roundings
                    .iter()
                    .map(|r| {
                        msg("urdf.rounded_as")
                            .with("decimal", &r.decimal)
                            .with("exact", &r.exact)
                    })
                    .collect();
                msg("urdf.rounded").with_message_list("roundings", parts)
            }
            Self::UnknownSymbol {
                name,
                label_of: Some(joint),
                ..
            } => msg("check.diagnosis.label_of_joint")
                .with("name", name)
                .with("joint", joint),
            Self::UnknownSymbol { name, known, .. } => msg("check.diagnosis.unknown_symbol")
                .with("name", name)
                .with_list("known", known),
        }
    }
}

impl fmt::Display for Diagnosis {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.message().fmt(f)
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

impl StepDiagnosis {
    /// What it says, in any language.
    #[must_use]
    pub fn message(&self) -> Message {
        match self {
            Self::ReversedOrder { product } => {
                msg("check.diagnosis.reversed_order").with("product", product)
            }
            Self::FactorMissing { product, missing } => msg("check.diagnosis.factor_missing")
                .with("product", product)
                .with("missing", missing),
            Self::AngleReversed { angles, shape } => match shape {
                Shape::Matrix => msg("check.diagnosis.angle_reversed_matrix"),
                Shape::Vector => msg("check.diagnosis.angle_reversed_vector"),
            }
            .counted(angles.len())
            .with_list("angles", angles)
            .with_list("negated", &negated(angles)),
            Self::RotationTransposed => msg("check.diagnosis.rotation_transposed"),
            Self::NotOrthonormal => msg("check.diagnosis.not_orthonormal"),
            Self::Reflection => msg("check.diagnosis.reflection"),
            Self::LastRow => msg("check.diagnosis.last_row"),
            Self::LastEntry { expected: 1 } => msg("check.diagnosis.last_entry_position"),
            Self::LastEntry { .. } => msg("check.diagnosis.last_entry_rate"),
        }
    }
}

impl fmt::Display for StepDiagnosis {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.message().fmt(f)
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
        let sk = crate::i18n::catalogue(crate::i18n::Language::Slovak);
        assert_eq!(
            Diagnosis::AngleReversed {
                angles: vec!["q1".into(), "q2".into()]
            }
            .message()
            .render(sk),
            "uhly q1 a q2 majú opačný smer: toto je prvok pre −q1 a −q2"
        );
        assert_eq!(
            crate::i18n::english().list(&["a".into(), "b".into(), "c".into()]),
            "a, b and c"
        );
    }
}
