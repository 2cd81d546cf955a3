//! Plain text in the input syntax (which is MATLAB's): `cos(q1)*cos(q2)-sin(q1)*sin(q2)`
//! as Fig. 3 prints it, or with spaced operators as the rest of Chainlab does.

use super::tree::{PaperExpr, PaperFactor, PaperTerm};
use crate::symbolic::Form;
use crate::symbolic::Naming;

/// How `+` and `-` between terms are spaced (products are always written `a*b`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Spacing {
    /// MATLAB's output, as in Fig. 3: `a*b-c*d`, `cos(q1+q2)`.
    Compact,
    /// `a*b - c*d`, `cos(q1 + q2)`, as [`render`](crate::symbolic::render) writes.
    #[default]
    Spaced,
}

struct Writer<'a> {
    naming: &'a Naming,
    spacing: Spacing,
    out: String,
}

impl Writer<'_> {
    fn expr(&mut self, e: &PaperExpr) {
        if e.is_zero() {
            self.out.push('0');
            return;
        }
        for (i, t) in e.terms().iter().enumerate() {
            let sign = match (i, t.is_negative(), self.spacing) {
                (0, false, _) => "",
                (0, true, _) => "-",
                (_, false, Spacing::Compact) => "+",
                (_, true, Spacing::Compact) => "-",
                (_, false, Spacing::Spaced) => " + ",
                (_, true, Spacing::Spaced) => " - ",
            };
            self.out.push_str(sign);
            self.term(t);
        }
    }

    fn term(&mut self, t: &PaperTerm) {
        if t.factors().is_empty() {
            self.out.push('1');
        }
        for (i, f) in t.factors().iter().enumerate() {
            if i > 0 {
                self.out.push('*');
            }
            self.factor(f);
        }
        for d in t.divisors() {
            self.out.push('/');
            self.factor(d);
        }
    }

    fn group(&mut self, e: &PaperExpr) {
        self.out.push('(');
        self.expr(e);
        self.out.push(')');
    }

    fn factor(&mut self, f: &PaperFactor) {
        match f {
            PaperFactor::Symbol(name) => {
                let shown = self.naming.display(name);
                self.out.push_str(&shown);
            }
            PaperFactor::Number(text) => self.out.push_str(text),
            PaperFactor::Pi => self.out.push_str("pi"),
            PaperFactor::Call(function, arg) => {
                self.out.push_str(function.name());
                self.group(arg);
            }
            PaperFactor::Group(e) => self.group(e),
            PaperFactor::Power(base, exponent) => {
                self.factor(base);
                self.out.push('^');
                if is_atom(exponent) {
                    self.expr(exponent);
                } else {
                    self.group(exponent);
                }
            }
        }
    }
}

/// Whether `e` is one positive symbol, number or π (no parentheses needed after `^`).
pub(crate) fn is_atom(e: &PaperExpr) -> bool {
    match e.terms() {
        [t] => {
            !t.is_negative()
                && t.divisors().is_empty()
                && matches!(
                    t.factors(),
                    [PaperFactor::Symbol(_) | PaperFactor::Number(_) | PaperFactor::Pi]
                )
        }
        _ => false,
    }
}

/// The expression as text in the input syntax, every symbol shown as `naming` says:
/// `parse` and [`Form::from_expr`] read it back to the same value.
///
/// # Examples
/// ```
/// use chainlab::expr::parse;
/// use chainlab::symbolic::{render_paper, Naming, PaperExpr, Spacing};
/// let e = PaperExpr::from_expr(&parse("cos(phi2)*cos(phi3) - sin(phi2)*sin(phi3)")?);
/// let labels = Naming::names().with("phi2", "q1").with("phi3", "q2");
/// assert_eq!(render_paper(&e, &labels, Spacing::Compact), "cos(q1)*cos(q2)-sin(q1)*sin(q2)");
/// # Ok::<(), chainlab::expr::ParseError>(())
/// ```
#[must_use]
pub fn render_paper(expr: &PaperExpr, naming: &Naming, spacing: Spacing) -> String {
    let mut w = Writer {
        naming,
        spacing,
        out: String::new(),
    };
    w.expr(expr);
    w.out
}

/// The simplified form as text, like [`render`](crate::symbolic::render) (the same text
/// with [`Naming::names`] and [`Spacing::Spaced`]), with `naming`'s names and `spacing`.
///
/// # Examples
/// ```
/// use chainlab::symbolic::{render_simplified, Naming, Spacing, SymbolicChain};
/// let chain = chainlab::model::load_builtin("rr-paper")?;
/// let s = SymbolicChain::new(&chain)?;
/// let x = &s.r_1m().entries()[0];
/// assert_eq!(render_simplified(x, &Naming::labels(&chain), Spacing::Compact), "(l2+l3)*cos(q1+q2)");
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[must_use]
pub fn render_simplified(form: &Form, naming: &Naming, spacing: Spacing) -> String {
    render_paper(&PaperExpr::from_form(form), naming, spacing)
}
