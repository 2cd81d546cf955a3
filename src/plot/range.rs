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
        assert_eq!(time_range(&[1.0, 2.0, 30.0]), (1.0, 30.0));
        assert_eq!(time_range(&[2.0]), (1.8, 2.2));
    }
}
