//! What the page shows of a step symbolically: the paper's expanded form or the
//! simplified one, as MathML (to display), LaTeX and MATLAB text (to copy).

use crate::kinematics::Chain;
use crate::steps::{Step, StepKind};
use crate::symbolic::{
    matlab_display_matrix, matlab_display_vector, Matrix4, Naming, Notation, PaperChain,
    PaperMatrix, PaperVector, Spacing, SymbolicChain, SymbolicError, Vector4,
};

/// How a symbolic result is written: shown on the page, revealed as a solution, printed
/// by `chainlab symbolic --form`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Rendering {
    /// The naive product as the paper (and MATLAB's `syms`) writes it: Fig. 3. A step
    /// that has no expanded form (v_1M, a_1M, a product too large) is simplified.
    #[default]
    Expanded,
    /// Angle sums folded and common factors pulled out: `(l2 + l3)*cos(phi2 + phi3)`.
    Simplified,
}

impl Rendering {
    /// Every rendering, the default first.
    pub const ALL: [Self; 2] = [Self::Expanded, Self::Simplified];

    /// Its name on the command line: `expanded`, `simplified`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Expanded => "expanded",
            Self::Simplified => "simplified",
        }
    }

    /// The rendering called `name` (as [`name`](Self::name) writes it).
    #[must_use]
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|r| r.name() == name)
    }
}

/// One step, rendered.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Shown {
    /// Presentation MathML (`<math>…</math>`), names escaped.
    pub mathml: String,
    /// LaTeX (`\begin{bmatrix}…`).
    pub latex: String,
    /// MATLAB text (`[a, b; c, d]`).
    pub matlab: String,
    /// The rendering used: v_1M and a_1M, and entries too large to expand, have only the
    /// simplified one.
    pub rendering: Rendering,
}

/// The symbolic results of every step of a chain, computed once.
pub struct SymbolicSteps {
    symbolic: SymbolicChain,
    /// `None` when the expanded product is too large to show (the PUMA's T_17, say).
    paper: Option<PaperChain>,
}

enum Found<'a> {
    Matrix(&'a Matrix4, Option<&'a PaperMatrix>),
    Vector(&'a Vector4, Option<&'a PaperVector>),
}

impl SymbolicSteps {
    /// Multiplies the chain out symbolically, both ways.
    ///
    /// # Errors
    /// A [`SymbolicError`] when the chain is outside the exact class (an argument like
    /// `sqrt(q1)`) or too large.
    pub fn new(chain: &Chain) -> Result<Self, SymbolicError> {
        Ok(Self {
            symbolic: SymbolicChain::new(chain)?,
            paper: PaperChain::new(chain).ok(),
        })
    }

    /// The exact symbolic chain.
    #[must_use]
    pub fn symbolic(&self) -> &SymbolicChain {
        &self.symbolic
    }

    fn find(&self, step: &Step) -> Option<Found<'_>> {
        let p = self.paper.as_ref();
        let s = &self.symbolic;
        Some(match step.kind {
            StepKind::Elementary { transform, op } => Found::Matrix(
                s.elementary().get(transform)?.get(op)?,
                p.and_then(|p| p.elementary().get(transform)?.get(op)),
            ),
            StepKind::Transform(i) => Found::Matrix(
                s.transforms().get(i)?,
                p.and_then(|p| p.transforms().get(i)),
            ),
            StepKind::Partial(k) => {
                Found::Matrix(s.partial().get(k)?, p.and_then(|p| p.partial().get(k)))
            }
            StepKind::Position => Found::Vector(s.r_1m(), p.map(PaperChain::r_1m)),
            StepKind::Velocity => Found::Vector(s.v_1m(), None),
            StepKind::Acceleration => Found::Vector(s.a_1m(), None),
        })
    }

    /// `step` in `rendering` (or the simplified one where there is no expanded form).
    /// `None` if the step is not one of this chain's.
    #[must_use]
    pub fn show(&self, step: &Step, rendering: Rendering, naming: &Naming) -> Option<Shown> {
        let expanded = rendering == Rendering::Expanded;
        let shown = |write: &dyn Fn(Notation) -> String, rendering: Rendering| Shown {
            mathml: write(Notation::MATHML),
            latex: write(Notation::LATEX),
            matlab: write(Notation::MATLAB),
            rendering,
        };
        Some(match self.find(step)? {
            Found::Matrix(_, Some(paper)) if expanded => shown(
                &|n: Notation| n.paper_matrix(paper, naming),
                Rendering::Expanded,
            ),
            Found::Vector(_, Some(paper)) if expanded => shown(
                &|n: Notation| n.paper_vector(paper, naming),
                Rendering::Expanded,
            ),
            Found::Matrix(m, _) => shown(&|n: Notation| n.matrix(m, naming), Rendering::Simplified),
            Found::Vector(v, _) => shown(&|n: Notation| n.vector(v, naming), Rendering::Simplified),
        })
    }
}

impl SymbolicSteps {
    /// `step` printed as MATLAB's `syms` echoes it (Fig. 3): `T_13 =` and one bracketed
    /// row per line, in `rendering` (or the simplified one where there is no expanded form).
    #[must_use]
    pub fn display(&self, step: &Step, rendering: Rendering, naming: &Naming) -> Option<String> {
        let expanded = rendering == Rendering::Expanded;
        let name = step.name.as_str();
        Some(match self.find(step)? {
            Found::Matrix(_, Some(paper)) if expanded => {
                matlab_display_matrix(name, paper, naming, Spacing::Compact)
            }
            Found::Vector(_, Some(paper)) if expanded => {
                matlab_display_vector(name, paper, naming, Spacing::Compact)
            }
            Found::Matrix(m, _) => {
                matlab_display_matrix(name, &PaperMatrix::from_matrix(m), naming, Spacing::Spaced)
            }
            Found::Vector(v, _) => {
                matlab_display_vector(name, &PaperVector::from_vector(v), naming, Spacing::Spaced)
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{builtin_chains, load_builtin};
    use crate::steps::{find, steps};

    #[test]
    fn the_paper_rr_t13_and_r1m_read_as_fig_3() {
        let chain = load_builtin("rr-paper").unwrap();
        let s = SymbolicSteps::new(&chain).unwrap();
        let labels = Naming::labels(&chain);
        let step = find(&chain, "T_13").unwrap();
        let shown = s.show(&step, Rendering::Expanded, &labels).unwrap();
        assert_eq!(shown.rendering, Rendering::Expanded);
        assert!(
            shown.matlab.starts_with("[cos(q1)*cos(q2)-sin(q1)*sin(q2), -cos(q1)*sin(q2)-sin(q1)*cos(q2), 0, cos(q1)*cos(q2)*l2-sin(q1)*sin(q2)*l2;"),
            "{}",
            shown.matlab
        );
        let simplified = s
            .show(&step, Rendering::Simplified, &Naming::names())
            .unwrap();
        assert!(
            simplified.matlab.contains("cos(phi2 + phi3)")
                || simplified.matlab.contains("cos(phi2+phi3)"),
            "{}",
            simplified.matlab
        );
        let v = s
            .show(
                &find(&chain, "v_1M").unwrap(),
                Rendering::Expanded,
                &Naming::names(),
            )
            .unwrap();
        assert_eq!(v.rendering, Rendering::Simplified);

        // r_1M is echoed as MATLAB echoes it in Fig. 3.
        let r = find(&chain, "r_1M").unwrap();
        let text = s.display(&r, Rendering::Expanded, &labels).unwrap();
        assert_eq!(
            text,
            "r_1M =\n(cos(q1)*cos(q2)-sin(q1)*sin(q2))*l3+cos(q1)*cos(q2)*l2-sin(q1)*sin(q2)*l2\n\
             (sin(q1)*cos(q2)+cos(q1)*sin(q2))*l3+sin(q1)*cos(q2)*l2+cos(q1)*sin(q2)*l2\n0\n1\n"
        );
        let text = s
            .display(&r, Rendering::Simplified, &Naming::names())
            .unwrap();
        assert!(text.contains("(l2 + l3)*cos(phi2 + phi3)"), "{text}");
    }

    #[test]
    fn every_step_of_every_model_shows() {
        for (b, chain) in builtin_chains() {
            let s = SymbolicSteps::new(&chain).unwrap();
            for step in steps(&chain) {
                for r in [Rendering::Expanded, Rendering::Simplified] {
                    let shown = s.show(&step, r, &Naming::names()).unwrap();
                    assert!(
                        shown.mathml.starts_with("<math"),
                        "{} {}",
                        b.name,
                        step.name
                    );
                    assert!(shown.latex.contains("bmatrix"));
                    assert!(shown.matlab.starts_with('['));
                }
            }
        }
    }
}
