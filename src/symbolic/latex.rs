//! LaTeX for symbolic results ([`Notation::Latex`](super::Notation::Latex)), simplified
//! or in the paper's expanded form: `phi12` is `\varphi_{12}`, `l2` is `l_{2}`,
//! `phi12_dot` is `\dot{\varphi}_{12}`, matrices are `bmatrix`es (amsmath).

use super::paper::{
    self, scientific, Anatomy, Letter, MathStyle, PaperExpr, PaperFactor, Separator, Subscript,
    Typeset,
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

/// The notation of this module's [`Writer`]s.
struct Latex;

type Writer<'a> = paper::Writer<'a, Latex>;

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
}

impl Typeset for Writer<'_> {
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

    fn product(&mut self, factors: &[PaperFactor]) {
        if factors.is_empty() {
            self.out.push('1');
        }
        self.factors(factors);
    }

    fn coefficient(
        &mut self,
        numerator: Option<&PaperFactor>,
        denominator: &[PaperFactor],
        rest: &[PaperFactor],
    ) {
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

    fn fraction(&mut self, numerator: &[PaperFactor], denominator: &[PaperFactor]) {
        self.out.push_str("\\frac{");
        self.product(numerator);
        self.out.push_str("}{");
        self.product(denominator);
        self.out.push('}');
    }

    fn separator(&mut self, prev: Option<&PaperFactor>, next: &PaperFactor) {
        self.out.push_str(match self.style.separator(prev, next) {
            Separator::None | Separator::Juxtapose => " ",
            Separator::Thin => "\\,",
            Separator::Dot => " \\cdot ",
        });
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

    fn pi(&mut self) {
        self.out.push_str("\\pi");
    }

    fn sqrt(&mut self, arg: &PaperExpr) {
        self.around("\\sqrt{", arg, "}");
    }

    fn call(&mut self, function: Function, arg: &PaperExpr, bare: bool) {
        self.out.push('\\');
        self.out.push_str(function.name());
        if !bare {
            self.parenthesised(arg);
        } else {
            self.out.push(' ');
            self.expr(arg);
        }
    }

    fn parenthesised(&mut self, e: &PaperExpr) {
        self.around("(", e, ")");
    }

    fn power(&mut self, base: &PaperFactor, exponent: &PaperExpr) {
        match base {
            PaperFactor::Number(text) if scientific(text).is_some() => {
                self.out.push('(');
                self.number(text);
                self.out.push(')');
            }
            other => self.factor(other, false),
        }
        self.around("^{", exponent, "}");
    }
}

/// An expression as written (paper form, or a simplified form's layout) in LaTeX,
/// typeset in `style`.
pub(super) fn expr(style: &MathStyle, expr: &PaperExpr, naming: &Naming) -> String {
    let mut w = Writer::new(style, naming, String::new());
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
