//! LaTeX for symbolic results ([`Notation::Latex`](super::Notation::Latex)), simplified
//! or in the paper's expanded form: `phi12` is `\varphi_{12}`, `l2` is `l_{2}`,
//! `phi12_dot` is `\dot{\varphi}_{12}`, matrices are `bmatrix`es (amsmath).

use super::paper::{
    anatomy, layout, scientific, Anatomy, Letter, MathStyle, PaperExpr, PaperFactor, PaperTerm,
    Separator, Subscript, TermLayout,
};
use super::Naming;
use crate::expr::Function;

/// A character of a name, safe in math mode.
fn escape_into(out: &mut String, text: &str) {
    for c in text.chars() {
        match c {
            '#' | '$' | '%' | '&' | '_' | '{' | '}' => {
                out.push('\\');
                out.push(c);
            }
            '\\' => out.push_str("\\backslash{}"),
            '~' => out.push_str("\\sim{}"),
            '^' => out.push_str("\\hat{}"),
            _ => out.push(c),
        }
    }
}

struct Writer<'a> {
    naming: &'a Naming,
    style: &'a MathStyle,
    out: String,
}

impl Writer<'_> {
    fn letter(&mut self, letter: Letter<'_>) {
        match letter {
            Letter::Greek(tex, _) => self.out.push_str(tex),
            Letter::Single(s) => escape_into(&mut self.out, s),
            Letter::Word(s) => {
                self.out.push_str("\\mathit{");
                escape_into(&mut self.out, s);
                self.out.push('}');
            }
        }
    }

    fn anatomy(&mut self, a: &Anatomy<'_>) {
        match a.dots {
            0 => self.letter(a.letter),
            1..=3 => {
                self.out
                    .push_str(["\\dot{", "\\ddot{", "\\dddot{"][a.dots - 1]);
                self.letter(a.letter);
                self.out.push('}');
            }
            n => {
                self.letter(a.letter);
                self.out.push_str(&format!("^{{({n})}}"));
            }
        }
        match &a.subscript {
            None => {}
            Some(Subscript::Digits(d)) => {
                self.out.push_str("_{");
                self.out.push_str(d);
                self.out.push('}');
            }
            Some(Subscript::Name(inner)) => {
                self.out.push_str("_{");
                self.anatomy(inner);
                self.out.push('}');
            }
        }
    }

    fn symbol(&mut self, name: &str) {
        let shown = self.naming.display(name);
        self.anatomy(&anatomy(&shown));
    }

    fn number(&mut self, text: &str) {
        match scientific(text) {
            Some((mantissa, exponent)) => {
                escape_into(&mut self.out, mantissa);
                self.out.push_str(" \\times 10^{");
                escape_into(&mut self.out, exponent);
                self.out.push('}');
            }
            None => escape_into(&mut self.out, text),
        }
    }

    fn expr(&mut self, e: &PaperExpr) {
        if e.is_zero() {
            self.out.push('0');
            return;
        }
        for (i, t) in e.terms().iter().enumerate() {
            self.out.push_str(match (i, t.is_negative()) {
                (0, false) => "",
                (0, true) => "-",
                (_, false) => " + ",
                (_, true) => " - ",
            });
            self.term(t);
        }
    }

    fn term(&mut self, t: &PaperTerm) {
        match layout(t) {
            TermLayout::Product(factors) => self.product(factors),
            TermLayout::Coefficient {
                numerator,
                denominator,
                rest,
            } => {
                self.out.push_str("\\frac{");
                match numerator {
                    Some(n) => self.factor(n, true),
                    None => self.out.push('1'),
                }
                self.out.push_str("}{");
                self.product(denominator);
                self.out.push('}');
                if let Some(first) = rest.first() {
                    self.separator(None, first);
                    self.product(rest);
                }
            }
            TermLayout::Fraction {
                numerator,
                denominator,
            } => {
                self.out.push_str("\\frac{");
                self.product(numerator);
                self.out.push_str("}{");
                self.product(denominator);
                self.out.push('}');
            }
        }
    }

    fn separator(&mut self, prev: Option<&PaperFactor>, next: &PaperFactor) {
        self.out.push_str(match self.style.separator(prev, next) {
            Separator::None | Separator::Juxtapose => " ",
            Separator::Thin => "\\,",
            Separator::Dot => " \\cdot ",
        });
    }

    /// The factors of a product (1 when there are none).
    fn product(&mut self, factors: &[PaperFactor]) {
        if factors.is_empty() {
            self.out.push('1');
        }
        let bare = self.style.bare_trig(factors);
        for (i, f) in factors.iter().enumerate() {
            if i > 0 {
                self.separator(factors.get(i - 1), f);
            }
            self.factor(f, bare);
        }
    }

    fn parenthesised(&mut self, e: &PaperExpr) {
        self.out.push('(');
        self.expr(e);
        self.out.push(')');
    }

    /// One factor; `bare` when a trig call may go without parentheses
    /// ([`MathStyle::bare_trig`] of its product).
    fn factor(&mut self, f: &PaperFactor, bare: bool) {
        match f {
            PaperFactor::Symbol(name) => self.symbol(name),
            PaperFactor::Number(text) => self.number(text),
            PaperFactor::Pi => self.out.push_str("\\pi"),
            PaperFactor::Call(Function::Sqrt, arg) => {
                self.out.push_str("\\sqrt{");
                self.expr(arg);
                self.out.push('}');
            }
            PaperFactor::Call(function, arg) => {
                self.out.push('\\');
                self.out.push_str(function.name());
                if !bare {
                    self.parenthesised(arg);
                } else {
                    self.out.push(' ');
                    self.expr(arg);
                }
            }
            PaperFactor::Group(e) => self.parenthesised(e),
            PaperFactor::Power(base, exponent) => {
                match base.as_ref() {
                    PaperFactor::Number(text) if scientific(text).is_some() => {
                        self.out.push('(');
                        self.number(text);
                        self.out.push(')');
                    }
                    other => self.factor(other, false),
                }
                self.out.push_str("^{");
                self.expr(exponent);
                self.out.push('}');
            }
        }
    }
}

/// An expression as written (paper form, or a simplified form's layout) in LaTeX,
/// typeset in `style`.
pub(super) fn expr(style: &MathStyle, expr: &PaperExpr, naming: &Naming) -> String {
    let mut w = Writer {
        naming,
        style,
        out: String::new(),
    };
    w.expr(expr);
    w.out
}

/// Rows of cells as a `bmatrix`.
pub(super) fn bmatrix(style: &MathStyle, rows: &[&[PaperExpr]], naming: &Naming) -> String {
    let body: Vec<String> = rows
        .iter()
        .map(|r| {
            let cells: Vec<String> = r.iter().map(|e| expr(style, e, naming)).collect();
            cells.join(" & ")
        })
        .collect();
    format!(
        "\\begin{{bmatrix}} {} \\end{{bmatrix}}",
        body.join(" \\\\ ")
    )
}
