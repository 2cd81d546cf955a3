//! Presentation MathML for the page ([`Notation::MathMl`](super::Notation::MathMl)): the
//! same typesetting as LaTeX (`<msub>` subscripts, `<mover accent="true">` dots,
//! `<mfrac>` fractions, `<mtable>` matrices in brackets). Every text that comes from a name or a number is escaped, so
//! the result can be inserted into a page as markup.

use super::paper::{
    self, anatomy, scientific, Anatomy, Letter, MathStyle, PaperExpr, PaperFactor, Separator,
    Subscript, Typeset,
};
use super::Naming;
use crate::expr::Function;

/// The opening tag of every result.
const MATH_OPEN: &str = "<math xmlns=\"http://www.w3.org/1998/Math/MathML\">";

/// The notation of this module's [`Writer`]s.
struct MathMl;

type Writer<'a> = paper::Writer<'a, MathMl>;

impl Writer<'_> {
    fn element(&mut self, tag: &str, text: &str) {
        self.out.push('<');
        self.out.push_str(tag);
        self.out.push('>');
        // `&#39;`: the page puts the result into HTML.
        crate::markup::escape_into(&mut self.out, text, "&#39;");
        self.out.push_str("</");
        self.out.push_str(tag);
        self.out.push('>');
    }

    fn operator(&mut self, op: &str) {
        self.out.push_str("<mo>");
        self.out.push_str(op);
        self.out.push_str("</mo>");
    }

    fn letter(&mut self, letter: Letter<'_>) {
        match letter {
            Letter::Greek(_, c) => self.element("mi", c.encode_utf8(&mut [0; 4])),
            Letter::Single(s) | Letter::Word(s) => self.element("mi", s),
        }
    }

    /// The letter with its dots, without the subscript.
    fn core(&mut self, a: &Anatomy<'_>) {
        match a.dots {
            0 => self.letter(a.letter),
            1..=3 => {
                self.out.push_str("<mover accent=\"true\">");
                self.letter(a.letter);
                self.operator(["\u{2D9}", "\u{A8}", "\u{20DB}"][a.dots - 1]);
                self.out.push_str("</mover>");
            }
            n => {
                self.out.push_str("<msup>");
                self.letter(a.letter);
                self.out.push_str("<mrow>");
                self.operator("(");
                self.element("mn", &n.to_string());
                self.operator(")");
                self.out.push_str("</mrow></msup>");
            }
        }
    }

    fn subscript(&mut self, s: &Subscript<'_>) {
        match s {
            Subscript::Digits(d) => self.element("mn", d),
            Subscript::Name(inner) => self.anatomy(inner),
        }
    }
}

impl Typeset for Writer<'_> {
    /// The expression as one element.
    fn expr(&mut self, e: &PaperExpr) {
        match e.terms() {
            [] => self.element("mn", "0"),
            [t] if !t.is_negative() => self.term(t),
            terms => {
                self.out.push_str("<mrow>");
                for (i, t) in terms.iter().enumerate() {
                    match (i, t.is_negative()) {
                        (0, false) => {}
                        (_, true) => self.operator("\u{2212}"),
                        (_, false) => self.operator("+"),
                    }
                    self.term(t);
                }
                self.out.push_str("</mrow>");
            }
        }
    }

    fn anatomy(&mut self, a: &Anatomy<'_>) {
        match &a.subscript {
            None => self.core(a),
            Some(s) => {
                self.out.push_str("<msub>");
                self.core(a);
                self.subscript(s);
                self.out.push_str("</msub>");
            }
        }
    }

    /// The factors of a product as one element (`<mn>1</mn>` when there are none).
    fn product(&mut self, factors: &[PaperFactor]) {
        match factors {
            [] => self.element("mn", "1"),
            [f] => self.factor(f, self.style.bare_trig(factors)),
            _ => {
                self.out.push_str("<mrow>");
                self.factors(factors);
                self.out.push_str("</mrow>");
            }
        }
    }

    fn coefficient(
        &mut self,
        numerator: Option<&PaperFactor>,
        denominator: &[PaperFactor],
        rest: &[PaperFactor],
    ) {
        if !rest.is_empty() {
            self.out.push_str("<mrow>");
        }
        self.out.push_str("<mfrac>");
        match numerator {
            Some(n) => self.factor(n, true),
            None => self.element("mn", "1"),
        }
        self.product(denominator);
        self.out.push_str("</mfrac>");
        if let Some(first) = rest.first() {
            self.separator(None, first);
            self.factors(rest);
            self.out.push_str("</mrow>");
        }
    }

    fn fraction(&mut self, numerator: &[PaperFactor], denominator: &[PaperFactor]) {
        self.out.push_str("<mfrac>");
        self.product(numerator);
        self.product(denominator);
        self.out.push_str("</mfrac>");
    }

    fn separator(&mut self, prev: Option<&PaperFactor>, next: &PaperFactor) {
        match self.style.separator(prev, next) {
            Separator::Dot => self.operator("\u{22C5}"),
            Separator::None | Separator::Juxtapose => self.operator("\u{2062}"),
            Separator::Thin => {
                self.operator("\u{2062}");
                self.out.push_str("<mspace width=\"0.1667em\"/>");
            }
        }
    }

    fn number(&mut self, text: &str) {
        match scientific(text) {
            Some((mantissa, exponent)) => {
                self.out.push_str("<mrow>");
                self.element("mn", mantissa);
                self.operator("\u{D7}");
                self.out.push_str("<msup><mn>10</mn>");
                match exponent.strip_prefix('-') {
                    Some(e) => {
                        self.out.push_str("<mrow>");
                        self.operator("\u{2212}");
                        self.element("mn", e);
                        self.out.push_str("</mrow>");
                    }
                    None => self.element("mn", exponent),
                }
                self.out.push_str("</msup></mrow>");
            }
            None => self.element("mn", text),
        }
    }

    fn pi(&mut self) {
        self.element("mi", "\u{3C0}");
    }

    fn sqrt(&mut self, arg: &PaperExpr) {
        self.around("<msqrt>", arg, "</msqrt>");
    }

    fn call(&mut self, function: Function, arg: &PaperExpr, bare: bool) {
        self.out.push_str("<mrow>");
        self.element("mi", function.name());
        self.operator("\u{2061}");
        if !bare {
            self.parenthesised(arg);
        } else {
            self.expr(arg);
        }
        self.out.push_str("</mrow>");
    }

    fn parenthesised(&mut self, e: &PaperExpr) {
        self.out.push_str("<mrow>");
        self.operator("(");
        self.expr(e);
        self.operator(")");
        self.out.push_str("</mrow>");
    }

    fn power(&mut self, base: &PaperFactor, exponent: &PaperExpr) {
        // A subscripted name takes its exponent beside the subscript.
        if let PaperFactor::Symbol(name) = base {
            let shown = self.naming.display(name);
            let a = anatomy(&shown);
            if let Some(s) = &a.subscript {
                self.out.push_str("<msubsup>");
                self.core(&a);
                self.subscript(s);
                self.expr(exponent);
                self.out.push_str("</msubsup>");
                return;
            }
        }
        self.out.push_str("<msup>");
        self.factor(base, false);
        self.expr(exponent);
        self.out.push_str("</msup>");
    }
}

/// `write`'s element inside `<math>`.
fn math(style: &MathStyle, naming: &Naming, write: impl FnOnce(&mut Writer<'_>)) -> String {
    let mut w = Writer::new(style, naming, String::from(MATH_OPEN));
    write(&mut w);
    w.out.push_str("</math>");
    w.out
}

/// An expression as written (paper form, or a simplified form's layout) as a `<math>`
/// element, typeset in `style`.
pub(super) fn expr(style: &MathStyle, expr: &PaperExpr, naming: &Naming) -> String {
    math(style, naming, |w| w.expr(expr))
}

/// Rows of cells as a `<math>` element: an `<mtable>` in brackets.
pub(super) fn table(style: &MathStyle, rows: &[&[PaperExpr]], naming: &Naming) -> String {
    math(style, naming, |w| {
        w.out.push_str("<mrow>");
        w.operator("[");
        w.out.push_str("<mtable>");
        for row in rows {
            w.out.push_str("<mtr>");
            for e in *row {
                w.out.push_str("<mtd>");
                w.expr(e);
                w.out.push_str("</mtd>");
            }
            w.out.push_str("</mtr>");
        }
        w.out.push_str("</mtable>");
        w.operator("]");
        w.out.push_str("</mrow>");
    })
}
