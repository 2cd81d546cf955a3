//! The entries a chain file and an exercise file share: parameter values and motion
//! laws, as written (in the file's units).

use serde::Deserialize;

use crate::kinematics::{MotionLaw, Unit};

/// A parameter's value: a bare number (SI), or a value with its unit.
#[derive(Deserialize)]
#[serde(untagged)]
pub(crate) enum ParameterValue {
    /// a number in SI units
    Plain(f64),
    /// `{ value, unit }`
    WithUnit(ParameterWithUnit),
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct ParameterWithUnit {
    pub value: f64,
    #[serde(default)]
    pub unit: Option<String>,
    /// `[min, max]` of its slider, in `unit`
    #[serde(default)]
    pub range: Option<Vec<f64>>,
}

impl ParameterValue {
    /// The slider's range as written (`[min, max]` in the parameter's unit), if given.
    pub(crate) fn range(&self) -> Option<&[f64]> {
        match self {
            Self::Plain(_) => None,
            Self::WithUnit(p) => p.range.as_deref(),
        }
    }

    /// The value in SI units and the unit it was written in (`default` for a bare
    /// number); `Err` with the unknown unit's text.
    pub(crate) fn to_si(&self, default: Unit) -> Result<(f64, Unit), String> {
        match self {
            Self::Plain(v) => Ok((*v, default)),
            Self::WithUnit(p) => {
                let u = match &p.unit {
                    None => Unit::Metre,
                    Some(s) => Unit::from_symbol(s).ok_or_else(|| s.clone())?,
                };
                Ok((u.to_si(p.value), u))
            }
        }
    }
}

/// A motion law as written: `{ law = "linear", q0 = 0, omega = 0.35 }`.
#[derive(Deserialize)]
#[serde(tag = "law", rename_all = "lowercase", deny_unknown_fields)]
pub(crate) enum MotionEntry {
    Constant {
        q0: f64,
    },
    Linear {
        #[serde(default)]
        q0: f64,
        omega: f64,
    },
    Quadratic {
        #[serde(default)]
        q0: f64,
        #[serde(default)]
        omega: f64,
        epsilon: f64,
    },
    Harmonic {
        #[serde(default)]
        centre: f64,
        amplitude: f64,
        frequency: f64,
        #[serde(default)]
        phase: f64,
    },
}

impl MotionEntry {
    /// The law in SI units, for a joint whose values are written in `unit` (the
    /// frequency and phase of a harmonic law are rad/s and rad whatever the unit).
    pub(crate) fn to_si(&self, unit: Unit) -> MotionLaw {
        let c = |x: f64| unit.to_si(x);
        match *self {
            Self::Constant { q0 } => MotionLaw::Constant { q0: c(q0) },
            Self::Linear { q0, omega } => MotionLaw::Linear {
                q0: c(q0),
                omega: c(omega),
            },
            Self::Quadratic { q0, omega, epsilon } => MotionLaw::Quadratic {
                q0: c(q0),
                omega: c(omega),
                epsilon: c(epsilon),
            },
            Self::Harmonic {
                centre,
                amplitude,
                frequency,
                phase,
            } => MotionLaw::Harmonic {
                centre: c(centre),
                amplitude: c(amplitude),
                frequency,
                phase,
            },
        }
    }
}
