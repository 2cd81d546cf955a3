//! Units a value may be written in. Everything is stored in SI units and radians.

use std::f64::consts::PI;

/// A unit of length or angle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Unit {
    /// metre (SI), the default for lengths
    #[default]
    Metre,
    /// millimetre
    Millimetre,
    /// radian (SI), the default for angles
    Radian,
    /// degree
    Degree,
}

impl Unit {
    /// Reads `m`, `mm`, `rad` or `deg`.
    #[must_use]
    pub fn from_symbol(s: &str) -> Option<Self> {
        match s {
            "m" => Some(Self::Metre),
            "mm" => Some(Self::Millimetre),
            "rad" => Some(Self::Radian),
            "deg" | "°" => Some(Self::Degree),
            _ => None,
        }
    }

    /// `m`, `mm`, `rad` or `deg`.
    #[must_use]
    pub fn symbol(self) -> &'static str {
        match self {
            Self::Metre => "m",
            Self::Millimetre => "mm",
            Self::Radian => "rad",
            Self::Degree => "deg",
        }
    }

    /// Whether this is an angle unit.
    #[must_use]
    pub fn is_angle(self) -> bool {
        matches!(self, Self::Radian | Self::Degree)
    }

    /// The value, written in this unit, in SI units (metres or radians).
    #[must_use]
    pub fn to_si(self, value: f64) -> f64 {
        match self {
            Self::Metre | Self::Radian => value,
            Self::Millimetre => value / 1000.0,
            Self::Degree => value * PI / 180.0,
        }
    }

    /// The SI value expressed in this unit.
    #[must_use]
    pub fn from_si(self, value: f64) -> f64 {
        match self {
            Self::Metre | Self::Radian => value,
            Self::Millimetre => value * 1000.0,
            Self::Degree => value * 180.0 / PI,
        }
    }
}
