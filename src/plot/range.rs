//! Axis ranges that always make a drawable chart.

/// The range of the finite `values`, widened by 5 % on each side. A constant (e.g. z1M of
/// a planar arm) gets a range of ±10 % of its value, at least ±0.1, around it; no finite
/// value at all gives −1..1. The result always has `lo < hi`, both finite.
///
/// # Examples
/// ```
/// use chainlab::plot::padded_range;
/// assert_eq!(padded_range([0.0, 10.0]), (-0.5, 10.5));
/// assert_eq!(padded_range([0.0, 0.0]), (-0.1, 0.1));
/// assert_eq!(padded_range([f64::NAN]), (-1.0, 1.0));
/// ```
#[must_use]
pub fn padded_range(values: impl IntoIterator<Item = f64>) -> (f64, f64) {
    let mut e = Extremes::NONE;
    for v in values {
        e.add(v);
    }
    e.padded()
}

/// The least and the greatest finite value of a series, gathered one value at a time
/// (so that several series can be gathered in one pass over a trajectory).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Extremes {
    lo: f64,
    hi: f64,
}

impl Extremes {
    /// No value yet.
    pub(super) const NONE: Self = Self {
        lo: f64::INFINITY,
        hi: f64::NEG_INFINITY,
    };

    /// Takes `v` into account if it is finite.
    #[inline(always)]
    pub(super) fn add(&mut self, v: f64) {
        if v.is_finite() {
            self.lo = self.lo.min(v);
            self.hi = self.hi.max(v);
        }
    }

    /// The range of [`padded_range`] for the values added.
    pub(super) fn padded(self) -> (f64, f64) {
        let Self { lo, hi } = self;
        if lo > hi {
            return (-1.0, 1.0);
        }
        let span = hi - lo;
        let magnitude = lo.abs().max(hi.abs());
        if !span.is_finite() || magnitude > 1e300 {
            return (-1.0, 1.0);
        }
        if span <= 1e-9 * magnitude.max(1.0) {
            let half = (0.1 * magnitude).max(0.1);
            let centre = 0.5 * (lo + hi);
            return (centre - half, centre + half);
        }
        (lo - 0.05 * span, hi + 0.05 * span)
    }
}

/// How many steps of a round size an axis range spans at most once its ends are moved
/// out to such steps ([`at_round_steps`]).
const ROUND_STEPS: f64 = 8.0;

/// `(lo, hi)` widened to the nearest multiples of a round step (1, 2 or 5 times a power
/// of ten: the smallest that spans the range in at most eight steps), as MATLAB's
/// `axis auto` puts the limits at ticks: a range that changes a little (a parameter
/// slider moving) keeps its limits, so that the axes drawn for it can be kept. A range
/// that is not finite, or too wide or too narrow to be stepped, is given back as it is.
///
/// # Examples
/// ```
/// use chainlab::plot::at_round_steps;
/// assert_eq!(at_round_steps((-0.735, 0.735)), (-0.8, 0.8));
/// assert_eq!(at_round_steps((-0.74, 0.74)), (-0.8, 0.8));
/// assert_eq!(at_round_steps((-0.1, 0.1)), (-0.1, 0.1));
/// assert_eq!(at_round_steps((0.63, 0.77)), (0.62, 0.78));
/// ```
#[must_use]
pub fn at_round_steps((lo, hi): (f64, f64)) -> (f64, f64) {
    let span = hi - lo;
    if !(span.is_finite() && (1e-200..=1e200).contains(&span)) {
        return (lo, hi);
    }
    // A step of m·10^e is exact as the quotient or product of integers below: the limits
    // are the doubles nearest to the decimals (−0.8, not −0.8000000000000002).
    #[allow(clippy::cast_possible_truncation)] // ok: |log10| < 200
    let first = (span / ROUND_STEPS).log10().floor() as i32 - 1;
    for e in first..first + 3 {
        for m in [1.0, 2.0, 5.0] {
            let of = |k: f64| {
                if e < 0 {
                    k * m / 10f64.powi(-e)
                } else {
                    k * m * 10f64.powi(e)
                }
            };
            let step = of(1.0);
            // Ends within a billionth of a step of a multiple are on it.
            let below = (lo / step + 1e-9).floor();
            let above = (hi / step - 1e-9).ceil();
            if above - below <= ROUND_STEPS {
                let (a, b) = (of(below), of(above));
                return if a.is_finite() && b.is_finite() && a < b {
                    (a + 0.0, b + 0.0)
                } else {
                    (lo, hi)
                };
            }
        }
    }
    (lo, hi)
}

/// The exact range of increasing times (first to last), widened like [`padded_range`] only
/// when it is a single instant.
#[must_use]
pub fn time_range(times: &[f64]) -> (f64, f64) {
    match (times.first(), times.last()) {
        (Some(&a), Some(&b)) if a.is_finite() && b.is_finite() && a < b => (a, b),
        _ => padded_range(times.iter().copied()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_are_never_empty() {
        for values in [
            vec![],
            vec![f64::NAN, f64::INFINITY],
            vec![3.0],
            vec![-2.5, -2.5],
            vec![1e-12, 1e-12],
            vec![f64::MAX, -f64::MAX],
        ] {
            let (lo, hi) = padded_range(values.clone());
            assert!(
                lo.is_finite() && hi.is_finite() && lo < hi,
                "{values:?}: {lo}..{hi}"
            );
        }
        assert_eq!(padded_range([3.0]), (2.7, 3.3));
        for (lo, hi) in [
            (-1.0, 1.0),
            (-0.735, 0.735),
            (2.7, 3.3),
            (1e-12, 3e-12),
            (-1234.5, 0.25),
            (0.0, 10.5),
        ] {
            let (a, b) = at_round_steps((lo, hi));
            assert!(a <= lo && b >= hi && a < b, "{lo}..{hi}: {a}..{b}");
            // No wider than needed: the step before failed only by more than eight steps.
            assert!(b - a < 3.4 * (hi - lo), "{lo}..{hi}: {a}..{b}");
        }
        assert_eq!(at_round_steps((0.0, 10.5)), (0.0, 12.0));
        assert_eq!(at_round_steps((-0.0, 1.0)), (0.0, 1.0));
        assert_eq!(at_round_steps((f64::NAN, 1.0)).1, 1.0);
        assert_eq!(time_range(&[1.0, 2.0, 30.0]), (1.0, 30.0));
        assert_eq!(time_range(&[2.0]), (1.8, 2.2));
    }
}
