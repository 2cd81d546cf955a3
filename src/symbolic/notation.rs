//! The notations a symbolic result is written in: presentation MathML to show on the
//! page, LaTeX and MATLAB text to copy. One [`Notation`] value says which (and how it
//! is typeset); every result, an expression, a matrix or a column, in the paper's
//! expanded form or simplified, is written through it.

use super::paper::{render_paper, MathStyle, Multiplication, Spacing, TrigParentheses};
use super::paper::{PaperExpr, PaperMatrix, PaperVector};
use super::{latex, mathml, Form, Matrix4, Naming, Vector4};

/// How a symbolic result is written down.
///
/// # Examples
/// Eq. (18), the x component of v_1M of the R-T-T, in LaTeX; its z component in
/// MathML; an elementary matrix as MATLAB text:
/// ```
/// use chainlab::expr::parse;
/// use chainlab::kinematics::Elementary;
/// use chainlab::symbolic::{paper_elementary, Naming, Notation, SymbolicChain};
/// let chain = chainlab::model::load_builtin("rtt-paper")?;
/// let s = SymbolicChain::new(&chain)?;
/// let names = Naming::names();
/// assert_eq!(
///     Notation::LATEX.form(&s.v_1m().entries()[0], &names),
///     r"\dot{\eta}_{34} \cos \varphi_{12} - (d_{4} + \eta_{34})\,\dot{\varphi}_{12} \sin \varphi_{12}"
/// );
/// assert_eq!(
///     Notation::MATHML.form(&s.v_1m().entries()[2], &names),
///     "<math xmlns=\"http://www.w3.org/1998/Math/MathML\"><msub><mover accent=\"true\"><mi>ξ</mi><mo>˙</mo></mover><mn>23</mn></msub></math>"
/// );
/// let m = paper_elementary(Elementary::Z6, &parse("q1")?);
/// assert_eq!(
///     Notation::MATLAB.paper_matrix(&m, &names),
///     "[cos(q1), -sin(q1), 0, 0; sin(q1), cos(q1), 0, 0; 0, 0, 1, 0; 0, 0, 0, 1]"
/// );
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Notation {
    /// Presentation MathML, one `<math>` element (`<msub>` subscripts, `<mover>` dots,
    /// `<mfrac>` fractions, `<mtable>` matrices in brackets); every text that comes from
    /// a name or a number is escaped, so it can be inserted into a page as markup.
    MathMl(MathStyle),
    /// LaTeX: `phi12` is `\varphi_{12}`, `phi12_dot` is `\dot{\varphi}_{12}`, matrices
    /// are `bmatrix`es (amsmath).
    Latex(MathStyle),
    /// MATLAB text to paste: matrices as `[a, b, c, d; …]`, columns as `[x; y; z; 1]`
    /// (each cell reads back with [`crate::expr::split_matrix`] and
    /// [`crate::expr::parse`]).
    Matlab(Spacing),
}

/// [`MathStyle::default`], as a constant.
const DEFAULT_STYLE: MathStyle = MathStyle {
    trig_parentheses: TrigParentheses::WhenNeeded,
    multiplication: Multiplication::ThinSpace,
};

impl Notation {
    /// MathML in the default [`MathStyle`]: what the page shows.
    pub const MATHML: Self = Self::MathMl(DEFAULT_STYLE);
    /// LaTeX in the default [`MathStyle`].
    pub const LATEX: Self = Self::Latex(DEFAULT_STYLE);
    /// MATLAB text as MATLAB writes it, [`Spacing::Compact`] (`a*b-c*d`).
    pub const MATLAB: Self = Self::Matlab(Spacing::Compact);

    /// An expression as written (the paper's expanded form, or a simplified form's
    /// layout).
    #[must_use]
    pub fn expr(self, expr: &PaperExpr, naming: &Naming) -> String {
        match self {
            Self::MathMl(style) => mathml::expr(&style, expr, naming),
            Self::Latex(style) => latex::expr(&style, expr, naming),
            Self::Matlab(spacing) => render_paper(expr, naming, spacing),
        }
    }

    /// A simplified form, laid out as [`render`](super::render) writes it.
    #[must_use]
    pub fn form(self, form: &Form, naming: &Naming) -> String {
        self.expr(&PaperExpr::from_form(form), naming)
    }

    /// Rows of cells as a matrix (a column when each row has one cell).
    fn table(self, rows: &[&[PaperExpr]], naming: &Naming) -> String {
        match self {
            Self::MathMl(style) => mathml::table(&style, rows, naming),
            Self::Latex(style) => latex::bmatrix(&style, rows, naming),
            Self::Matlab(spacing) => {
                let body: Vec<String> = rows
                    .iter()
                    .map(|r| {
                        let cells: Vec<String> =
                            r.iter().map(|e| render_paper(e, naming, spacing)).collect();
                        cells.join(", ")
                    })
                    .collect();
                format!("[{}]", body.join("; "))
            }
        }
    }

    /// A paper-form matrix.
    #[must_use]
    pub fn paper_matrix(self, m: &PaperMatrix, naming: &Naming) -> String {
        let rows: Vec<&[PaperExpr]> = m.rows().iter().map(|r| r.as_slice()).collect();
        self.table(&rows, naming)
    }

    /// A simplified matrix.
    #[must_use]
    pub fn matrix(self, m: &Matrix4, naming: &Naming) -> String {
        self.paper_matrix(&PaperMatrix::from_matrix(m), naming)
    }

    /// A paper-form vector, as a column.
    #[must_use]
    pub fn paper_vector(self, v: &PaperVector, naming: &Naming) -> String {
        let rows: Vec<&[PaperExpr]> = v.entries().iter().map(std::slice::from_ref).collect();
        self.table(&rows, naming)
    }

    /// A simplified vector, as a column.
    #[must_use]
    pub fn vector(self, v: &Vector4, naming: &Naming) -> String {
        self.paper_vector(&PaperVector::from_vector(v), naming)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_notations_use_the_default_style() {
        assert_eq!(Notation::MATHML, Notation::MathMl(MathStyle::default()));
        assert_eq!(Notation::LATEX, Notation::Latex(MathStyle::default()));
    }
}
