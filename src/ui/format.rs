//! How numbers are printed on the page.

/// The number of decimals every computed number is printed with.
pub const DECIMALS: usize = 6;

/// `x` with [`DECIMALS`] decimals, never `-0.000000`: a value that rounds to zero is
/// printed without a sign. NaN and infinities are printed as `NaN`, `inf`, `-inf`.
/// So `0.25` is `0.250000` and `-1e-12` is `0.000000`.
#[must_use]
pub fn fixed(x: f64) -> String {
    if !x.is_finite() {
        return x.to_string();
    }
    let s = format!("{x:.DECIMALS$}");
    match s.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        _ => s,
    }
}

/// A number given by the user or a model file (a time, a grid bound, a parameter) as a
/// student would write it: the shortest decimal that reads back as the same number
/// (`1`, `2.5`, `0.001`).
#[must_use]
pub fn shortest(x: f64) -> String {
    format!("{x}")
}
