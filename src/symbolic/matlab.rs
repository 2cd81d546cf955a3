//! The way MATLAB echoes a result, as in Fig. 3 (`T12 =` and one `[ …]` line a row).
//! MATLAB text to paste (`[a, b, c, d; …]`) is [`Notation::Matlab`](super::Notation).

use super::paper::{render_paper, PaperExpr, PaperMatrix, PaperVector, Spacing};
use super::Naming;

/// The width of MATLAB's command window: an echoed row longer than this continues on
/// the next line after a comma, as the rows of T13 do in Fig. 3.
pub const MATLAB_WIDTH: usize = 80;

/// A matrix as MATLAB echoes it (Fig. 3): `name =`, then each row as
/// `[ a, b, c, d]`, continued on the next line after a comma where it would pass
/// [`MATLAB_WIDTH`]; every line ends with a newline.
///
/// # Examples
/// ```
/// use chainlab::expr::parse;
/// use chainlab::kinematics::Elementary;
/// use chainlab::symbolic::{matlab_display_matrix, paper_elementary, Naming, Spacing};
/// let m = paper_elementary(Elementary::Z1, &parse("l2")?);
/// assert_eq!(
///     matlab_display_matrix("T23t", &m, &Naming::names(), Spacing::Compact),
///     "T23t =\n[ 1, 0, 0, l2]\n[ 0, 1, 0, 0]\n[ 0, 0, 1, 0]\n[ 0, 0, 0, 1]\n"
/// );
/// # Ok::<(), chainlab::expr::ParseError>(())
/// ```
#[must_use]
pub fn matlab_display_matrix(
    name: &str,
    m: &PaperMatrix,
    naming: &Naming,
    spacing: Spacing,
) -> String {
    echo(
        name,
        m.rows().iter().flat_map(|row| {
            let texts: Vec<String> = row
                .iter()
                .map(|e| render_paper(e, naming, spacing))
                .collect();
            wrapped_row(&texts)
        }),
    )
}

/// `[ a, b, c, d]`, continued on the next line after a comma where it would pass
/// [`MATLAB_WIDTH`].
fn wrapped_row(texts: &[String]) -> Vec<String> {
    let last = texts.len().saturating_sub(1);
    let mut lines = Vec::new();
    let mut line = String::from("[");
    for (i, t) in texts.iter().enumerate() {
        let piece = if i == last {
            format!("{t}]")
        } else {
            format!("{t},")
        };
        if i > 0 && line.chars().count() + 1 + piece.chars().count() > MATLAB_WIDTH {
            lines.push(std::mem::replace(&mut line, piece));
        } else {
            line.push(' ');
            line.push_str(&piece);
        }
    }
    lines.push(line);
    lines
}

/// `name =`, then each line, every line ending with a newline.
fn echo(name: &str, lines: impl IntoIterator<Item = String>) -> String {
    let mut out = format!("{name} =\n");
    for line in lines {
        out.push_str(&line);
        out.push('\n');
    }
    out
}

/// A column vector as MATLAB echoes it in Fig. 3: `name =`, then one entry a line.
#[must_use]
pub fn matlab_display_vector(
    name: &str,
    v: &PaperVector,
    naming: &Naming,
    spacing: Spacing,
) -> String {
    echo(
        name,
        v.entries().iter().map(|e| render_paper(e, naming, spacing)),
    )
}

/// A scalar as MATLAB echoes it (`x1M =` and the expression on the next line).
#[must_use]
pub fn matlab_display_scalar(
    name: &str,
    e: &PaperExpr,
    naming: &Naming,
    spacing: Spacing,
) -> String {
    echo(name, [render_paper(e, naming, spacing)])
}
