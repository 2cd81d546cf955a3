//! Parameter sliders: the range each named constant of a chain (a length `l2`, an offset
//! `b`) is offered over, and the chain with the values the student set.

use std::f64::consts::PI;

use super::joints::JointRange;
use crate::kinematics::{Chain, ChainError};

/// For each parameter of `chain`, the range of its slider (SI units): its own `range` when
/// the chain file gives one, else 0 to twice its value for a length (the value to 0 when it
/// is negative; ±0.5 m around a zero length) and ±π around its value for an angle. Always
/// finite with `min < max`, and holding the value.
///
/// # Examples
/// ```
/// let chain = chainlab::model::load_builtin("rr-paper")?;
/// let r = chainlab::scene::parameter_ranges(&chain);
/// let l2 = chain.spec().parameters.iter().position(|p| p.name == "l2").unwrap();
/// assert_eq!((r[l2].min, r[l2].max), (0.0, 2.0 * chain.spec().parameters[l2].value));
/// # Ok::<(), chainlab::model::ModelError>(())
/// ```
#[must_use]
pub fn parameter_ranges(chain: &Chain) -> Vec<JointRange> {
    chain
        .spec()
        .parameters
        .iter()
        .map(|p| {
            let v = p.value;
            match p.range {
                Some((min, max)) if min.is_finite() && max.is_finite() && min < max => JointRange {
                    min: min.min(v),
                    max: max.max(v),
                },
                _ if p.unit.is_angle() => JointRange {
                    min: v - PI,
                    max: v + PI,
                },
                _ if v.abs() < 1e-12 => JointRange {
                    min: v - 0.5,
                    max: v + 0.5,
                },
                _ if v > 0.0 => JointRange {
                    min: 0.0,
                    max: 2.0 * v,
                },
                _ => JointRange {
                    min: 2.0 * v,
                    max: 0.0,
                },
            }
        })
        .collect()
}

/// `chain` with its parameters set to `values` (SI units, in the chain's order; missing
/// values keep the chain's own), built anew.
///
/// # Errors
/// [`ChainError::NotFinite`] when a value is not a finite number.
pub fn with_parameters(chain: &Chain, values: &[f64]) -> Result<Chain, ChainError> {
    let mut spec = chain.spec().clone();
    for (p, v) in spec.parameters.iter_mut().zip(values) {
        p.value = *v;
    }
    Chain::new(spec)
}

/// The parameter values of `chain` (SI units, in its order).
#[must_use]
pub fn parameter_values(chain: &Chain) -> Vec<f64> {
    chain.spec().parameters.iter().map(|p| p.value).collect()
}

/// Where the parameter called `name` is in `chain`'s list (the order of
/// [`parameter_values`] and [`parameter_ranges`]), if it has one.
///
/// # Examples
/// ```
/// let chain = chainlab::model::load_builtin("rr-paper")?;
/// let l2 = chainlab::scene::parameter_index(&chain, "l2").unwrap();
/// assert_eq!(chain.spec().parameters[l2].name, "l2");
/// assert_eq!(chainlab::scene::parameter_index(&chain, "l9"), None);
/// # Ok::<(), chainlab::model::ModelError>(())
/// ```
#[must_use]
pub fn parameter_index(chain: &Chain, name: &str) -> Option<usize> {
    chain.spec().parameters.iter().position(|p| p.name == name)
}

/// `x` in at most six decimals, trailing zeros dropped, never `-0`: how a slider's value
/// is written in its field (`0.35`, `120`, `-0.5`).
#[must_use]
pub fn tidy(x: f64) -> String {
    if !x.is_finite() {
        return x.to_string();
    }
    let s = format!("{x:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    match s {
        "-0" | "" => "0".to_string(),
        _ => s.to_string(),
    }
}

/// Reads a typed value in the parameter's unit: a finite number (a dot for decimals; a
/// comma is read as one too).
#[must_use]
pub fn read_value(text: &str) -> Option<f64> {
    let v: f64 = text.trim().replace(',', ".").parse().ok()?;
    v.is_finite().then_some(v)
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use crate::model::{builtin_chains, load, load_builtin};

    #[test]
    fn every_range_holds_its_value_and_is_a_range() {
        for (b, chain) in builtin_chains() {
            for (p, r) in chain.spec().parameters.iter().zip(parameter_ranges(&chain)) {
                assert!(r.min < r.max && r.min.is_finite() && r.max.is_finite());
                assert!(
                    p.value >= r.min && p.value <= r.max,
                    "{} {}",
                    b.name,
                    p.name
                );
            }
        }
    }

    #[test]
    fn a_range_in_the_file_is_the_sliders_and_a_zero_length_gets_a_metre() {
        let chain = load(
            "chainlab = 1\nname = \"x\"\npoint = [\"a + b + c\", 0, 0]\n\
             [parameters]\na = { value = 200, unit = \"mm\", range = [100, 400] }\nb = 0\n\
             c = { value = 30, unit = \"deg\" }\n[[transforms]]\nops = [\"T_Z6(c)\"]\n",
        )
        .unwrap();
        let r = parameter_ranges(&chain);
        assert!((r[0].min - 0.1).abs() < 1e-15 && (r[0].max - 0.4).abs() < 1e-15);
        assert_eq!((r[1].min, r[1].max), (-0.5, 0.5));
        let c = 30_f64.to_radians();
        assert!((r[2].min - (c - PI)).abs() < 1e-15 && (r[2].max - (c + PI)).abs() < 1e-15);
    }

    #[test]
    fn a_longer_l2_moves_m_by_the_difference() {
        // rr-paper: r_1M = (l2 + l3)·[cos(φ2+φ3), sin(φ2+φ3), 0] (eq. 8)
        let chain = load_builtin("rr-paper").unwrap();
        let mut values = parameter_values(&chain);
        let l2 = parameter_index(&chain, "l2").unwrap();
        values[l2] += 0.25;
        let longer = with_parameters(&chain, &values).unwrap();
        for t in [1.0, 7.5, 22.0] {
            let (a, b) = (chain.evaluate(t).unwrap(), longer.evaluate(t).unwrap());
            let r = a.r_1m().truncate();
            let grown = b.r_1m().truncate().length() - r.length();
            assert!((grown - 0.25).abs() < 1e-12, "t = {t}: {grown}");
            assert!(r
                .normalize()
                .abs_diff_eq(b.r_1m().truncate().normalize(), 1e-12));
        }
        assert!(with_parameters(&chain, &[f64::NAN]).is_err());
        assert_eq!(with_parameters(&chain, &[]).unwrap(), chain);
    }

    #[test]
    fn values_are_written_short_and_never_negative_zero() {
        assert_eq!(tidy(0.35), "0.35");
        assert_eq!(tidy(0.1 + 0.2), "0.3");
        assert_eq!(tidy(120.0), "120");
        assert_eq!(tidy(-1e-9), "0");
        assert_eq!(tidy(-0.5), "-0.5");
        assert_eq!(read_value(" 0,4 "), Some(0.4));
        assert_eq!(read_value("l2"), None);
        assert_eq!(read_value("inf"), None);
    }
}
