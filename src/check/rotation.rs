//! Is a student's 3×3 rotation block a rotation? RᵀR = I and det R = 1, decided exactly
//! on canonical forms (sin² + cos² = 1 is built into them).

use super::diagnosis::StepDiagnosis;
use crate::symbolic::{Form, Rational, Symbol, SymbolicError};

fn dot(a: [&Form; 3], b: [&Form; 3]) -> Result<Form, SymbolicError> {
    let mut sum = Form::zero();
    for (x, y) in a.iter().zip(b.iter()) {
        sum = sum.checked_add(&x.checked_mul(y)?)?;
    }
    Ok(sum)
}

fn determinant(r: &[[&Form; 3]; 3]) -> Result<Form, SymbolicError> {
    let minor = |i: usize, j: usize, k: usize, l: usize| -> Result<Form, SymbolicError> {
        r[1][i]
            .checked_mul(r[2][j])?
            .checked_sub(&r[1][k].checked_mul(r[2][l])?)
    };
    let a = r[0][0].checked_mul(&minor(1, 2, 2, 1)?)?;
    let b = r[0][1].checked_mul(&minor(0, 2, 2, 0)?)?;
    let c = r[0][2].checked_mul(&minor(0, 1, 1, 0)?)?;
    a.checked_sub(&b)?.checked_add(&c)
}

/// Blocks with an entry of more terms than this are not examined (the products of a
/// whole PUMA 560 would cost milliseconds; a hand-derived block is far smaller). Nothing
/// is claimed about them.
const MAX_ENTRY_TERMS: usize = 16;

/// A deterministic pseudo-random value for a symbol: an angle-sized number in (−3, 3).
fn sample(s: Symbol) -> f64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in s.name().bytes() {
        h = (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3);
    }
    // 53 random bits as a fraction in [0, 1).
    #[allow(clippy::cast_precision_loss)]
    let unit = (h >> 11) as f64 / (1u64 << 53) as f64;
    6.0 * unit - 3.0
}

/// Whether the block looks like a rotation at one point, numerically. Used only to skip
/// the exact computation (which then would find nothing to claim): it never makes a
/// claim itself.
fn looks_like_rotation(r: &[[&Form; 3]; 3]) -> bool {
    let mut m = [[0.0f64; 3]; 3];
    for (i, row) in r.iter().enumerate() {
        for (j, f) in row.iter().enumerate() {
            match f.evaluate(|s| Some(sample(s))) {
                Ok(x) if x.is_finite() => m[i][j] = x,
                _ => return false,
            }
        }
    }
    let scale: f64 = m.iter().flatten().map(|x| x.abs()).fold(1.0, f64::max);
    let tolerance = 1e-9 * scale * scale;
    for i in 0..3 {
        for j in 0..3 {
            let dot: f64 = (0..3).map(|k| m[k][i] * m[k][j]).sum();
            let expected = if i == j { 1.0 } else { 0.0 };
            if (dot - expected).abs() > tolerance {
                return false;
            }
        }
    }
    let det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    (det - 1.0).abs() <= tolerance * scale
}

/// What is wrong with the block `r` (rows), if it is certainly not a rotation; `None` when
/// it is one, or when the exact computation does not fit (then nothing is claimed).
///
/// A block that is a rotation at a test point is not examined further (a block that is a
/// rotation everywhere would be found so exactly too, and no claim is made about it);
/// any other is decided exactly, unless an entry has more than 16 terms.
pub(crate) fn problem(r: &[[&Form; 3]; 3]) -> Option<StepDiagnosis> {
    if r.iter().flatten().any(|f| f.len() > MAX_ENTRY_TERMS) || looks_like_rotation(r) {
        return None;
    }
    let column = |j: usize| [r[0][j], r[1][j], r[2][j]];
    for i in 0..3 {
        for j in i..3 {
            let p = dot(column(i), column(j)).ok()?;
            let expected = if i == j { Form::one() } else { Form::zero() };
            if p != expected {
                return Some(StepDiagnosis::NotOrthonormal);
            }
        }
    }
    // Orthonormal: det² = 1 everywhere, so det is the constant 1 or −1.
    match determinant(r).ok()?.as_constant() {
        Some(d) if d == Rational::MINUS_ONE => Some(StepDiagnosis::Reflection),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::parse;

    fn block(rows: [[&str; 3]; 3]) -> [[Form; 3]; 3] {
        rows.map(|row| row.map(|t| Form::from_expr(&parse(t).unwrap()).unwrap()))
    }

    fn refs(b: &[[Form; 3]; 3]) -> [[&Form; 3]; 3] {
        std::array::from_fn(|i| std::array::from_fn(|j| &b[i][j]))
    }

    #[test]
    fn rotations_reflections_and_others() {
        let rz = block([
            ["cos(q)", "-sin(q)", "0"],
            ["sin(q)", "cos(q)", "0"],
            ["0", "0", "1"],
        ]);
        assert_eq!(problem(&refs(&rz)), None);
        let mirror = block([
            ["cos(q)", "sin(q)", "0"],
            ["sin(q)", "-cos(q)", "0"],
            ["0", "0", "1"],
        ]);
        assert_eq!(problem(&refs(&mirror)), Some(StepDiagnosis::Reflection));
        let sheared = block([
            ["cos(q)", "sin(q)", "0"],
            ["sin(q)", "cos(q)", "0"],
            ["0", "0", "1"],
        ]);
        assert_eq!(
            problem(&refs(&sheared)),
            Some(StepDiagnosis::NotOrthonormal)
        );
    }
}
