//! The typesetting choices LaTeX and MathML share: when `cos` takes parentheses, what
//! separates the factors of a product, and how a division becomes a fraction.

use std::marker::PhantomData;

use super::naming::{anatomy, Anatomy};
use super::text::is_atom;
use super::tree::{PaperExpr, PaperFactor, PaperTerm};
use crate::expr::Function;
use crate::symbolic::Naming;

/// When the argument of `\cos`, `\sin` is put in parentheses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TrigParentheses {
    /// Only when needed: around a sum or a product (`\cos(\varphi_{2} + \varphi_{3})`),
    /// and when another factor follows; a single symbol that ends its product is written
    /// `\cos \varphi_{12}`.
    #[default]
    WhenNeeded,
    /// Always, as eqs. (16)–(19) print them: `\cos(\varphi_{12})`.
    Always,
}

/// What is written between two factors of a product.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Multiplication {
    /// A thin space: `l_{2}\,\dot{\varphi}_{2}` (MathML: invisible times and a thin
    /// space).
    #[default]
    ThinSpace,
    /// Nothing but the invisible product: `l_{2} \dot{\varphi}_{2}`.
    Juxtaposition,
    /// A centred dot: `l_{2} \cdot \dot{\varphi}_{2}`.
    Cdot,
}

/// How LaTeX and MathML are typeset (names and subscripts are fixed: `phi12` is
/// `\varphi_{12}`, `phi12_dot` is `\dot{\varphi}_{12}`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct MathStyle {
    /// When `\cos`, `\sin` take parentheses.
    pub trig_parentheses: TrigParentheses,
    /// What separates the factors of a product (a centred dot before a number always).
    pub multiplication: Multiplication,
}

/// What goes between a factor and the next one.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Separator {
    /// Only what keeps the tokens apart (before `\cos`, which spaces itself).
    None,
    /// A thin space.
    Thin,
    /// The invisible product.
    Juxtapose,
    /// A centred dot.
    Dot,
}

fn is_number(f: &PaperFactor) -> bool {
    match f {
        PaperFactor::Number(_) => true,
        PaperFactor::Power(base, _) => is_number(base),
        _ => false,
    }
}

impl MathStyle {
    /// What separates `prev` from `next` in a product (`prev` is `None` after a
    /// rational coefficient): a centred dot before a number or in the
    /// [`Multiplication::Cdot`] style, nothing before `\cos` (it spaces itself) and
    /// after a number (`2\dot{q}`), else the style's separator.
    pub(crate) fn separator(&self, prev: Option<&PaperFactor>, next: &PaperFactor) -> Separator {
        if is_number(next) || self.multiplication == Multiplication::Cdot {
            return Separator::Dot;
        }
        if matches!(next, PaperFactor::Call(..)) {
            return Separator::None;
        }
        if prev.is_none_or(is_number) {
            return Separator::Juxtapose;
        }
        match self.multiplication {
            Multiplication::ThinSpace => Separator::Thin,
            _ => Separator::Juxtapose,
        }
    }

    /// Whether the trig calls of a product may go without parentheses: never when asked
    /// for them always; otherwise only when the one call of the product ends it and its
    /// argument is a single symbol or number (`l_{2} \cos q_{1}`, but
    /// `\cos(q_{1}) \cos(q_{2})`, `\cos(q_{1})\,l_{2}`, `\cos(q_{1} + q_{2})`).
    pub(crate) fn bare_trig(&self, factors: &[PaperFactor]) -> bool {
        if self.trig_parentheses == TrigParentheses::Always {
            return false;
        }
        let calls: Vec<(usize, &PaperExpr)> = factors
            .iter()
            .enumerate()
            .filter_map(|(i, f)| match f {
                PaperFactor::Call(_, arg) => Some((i, arg.as_ref())),
                _ => None,
            })
            .collect();
        match calls.as_slice() {
            [(i, arg)] => i + 1 == factors.len() && is_atom(arg),
            _ => false,
        }
    }
}

/// A term laid out for typesetting.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum TermLayout<'a> {
    /// A product without division (empty for 1).
    Product(&'a [PaperFactor]),
    /// A rational coefficient `\frac{3}{2}` (numerator `None` for 1) and the factors
    /// after it: `\frac{1}{2}\,l_{2}\cos(q_{1} - q_{2})`.
    Coefficient {
        /// The number on top, if any (else 1).
        numerator: Option<&'a PaperFactor>,
        /// The numbers below.
        denominator: &'a [PaperFactor],
        /// The factors that follow the coefficient.
        rest: &'a [PaperFactor],
    },
    /// `\frac{numerator}{denominator}` of two products: a division by a symbol, or a
    /// number, symbol or power over a number (`\frac{\pi}{2}`, `\frac{3 q_{2}}{2}`).
    Fraction {
        /// The factors on top (empty for 1).
        numerator: &'a [PaperFactor],
        /// The factors below.
        denominator: &'a [PaperFactor],
    },
}

/// How a term is typeset: a product; a rational coefficient and the product after it
/// (`\frac{1}{2} l_{2} \cos(q_{1} - q_{2})`); or one fraction.
pub(crate) fn layout(t: &PaperTerm) -> TermLayout<'_> {
    let (factors, divisors) = (t.factors(), t.divisors());
    if divisors.is_empty() {
        return TermLayout::Product(factors);
    }
    if divisors.iter().all(|d| matches!(d, PaperFactor::Number(_))) {
        let (numerator, rest) = match factors.split_first() {
            // `\frac{\sqrt{3}}{2} \cos q_1`: a root reads as part of the coefficient.
            Some((n @ (PaperFactor::Number(_) | PaperFactor::Call(Function::Sqrt, _)), rest))
                if !rest.is_empty() =>
            {
                (Some(n), rest)
            }
            Some((n @ PaperFactor::Number(_), rest)) => (Some(n), rest),
            _ => (None, factors),
        };
        // `\frac{\pi}{2}`, `\frac{3 a}{2}`, `\frac{\sqrt{3}}{2}`: one plain factor goes on top.
        let plain = match rest {
            [] => true,
            [f] => {
                matches!(
                    f,
                    PaperFactor::Symbol(_) | PaperFactor::Pi | PaperFactor::Call(Function::Sqrt, _)
                ) || matches!(f, PaperFactor::Power(b, _) if matches!(**b, PaperFactor::Symbol(_)))
            }
            _ => false,
        };
        if !plain {
            return TermLayout::Coefficient {
                numerator,
                denominator: divisors,
                rest,
            };
        }
    }
    TermLayout::Fraction {
        numerator: factors,
        denominator: divisors,
    }
}

/// A number literal split into mantissa and decimal exponent (`1.5e-3` is
/// (`1.5`, `-3`)); `None` for a plain decimal.
pub(crate) fn scientific(text: &str) -> Option<(&str, &str)> {
    let p = text.find(['e', 'E'])?;
    let exponent = text[p + 1..].trim_start_matches('+');
    Some((&text[..p], exponent))
}

/// A text being typeset in notation `N` (a marker type of the notation's module).
pub(crate) struct Writer<'a, N> {
    pub naming: &'a Naming,
    pub style: &'a MathStyle,
    pub out: String,
    notation: PhantomData<N>,
}

impl<'a, N> Writer<'a, N> {
    /// A writer that goes on from `out`.
    pub fn new(style: &'a MathStyle, naming: &'a Naming, out: String) -> Self {
        Self {
            naming,
            style,
            out,
            notation: PhantomData,
        }
    }
}

/// What a notation writes for each piece of an expression's layout; the walk that
/// picks the pieces is [`Writer`]'s, shared.
pub(crate) trait Typeset {
    /// A whole expression.
    fn expr(&mut self, e: &PaperExpr);
    /// A product of factors (1 when there are none), as one piece.
    fn product(&mut self, factors: &[PaperFactor]);
    /// A rational coefficient (numerator `None` for 1) and the factors after it.
    fn coefficient(
        &mut self,
        numerator: Option<&PaperFactor>,
        denominator: &[PaperFactor],
        rest: &[PaperFactor],
    );
    /// A fraction of two products.
    fn fraction(&mut self, numerator: &[PaperFactor], denominator: &[PaperFactor]);
    /// What separates `next` from the factor before it (`None` after a coefficient).
    fn separator(&mut self, prev: Option<&PaperFactor>, next: &PaperFactor);
    /// A name taken apart: its letter, dots and subscript.
    fn anatomy(&mut self, a: &Anatomy<'_>);
    /// A number literal as written.
    fn number(&mut self, text: &str);
    /// π.
    fn pi(&mut self);
    /// √ of the argument.
    fn sqrt(&mut self, arg: &PaperExpr);
    /// A trig call; `bare` when it may go without parentheses.
    fn call(&mut self, function: Function, arg: &PaperExpr, bare: bool);
    /// An expression in parentheses.
    fn parenthesised(&mut self, e: &PaperExpr);
    /// A power.
    fn power(&mut self, base: &PaperFactor, exponent: &PaperExpr);
}

/// The walk over an expression's layout that LaTeX and MathML share: which term becomes
/// a product, a coefficient or a fraction, which factor a symbol, a call or a power, and
/// the separators between factors.
impl<N> Writer<'_, N>
where
    Self: Typeset,
{
    /// The unsigned term.
    pub fn term(&mut self, t: &PaperTerm) {
        match layout(t) {
            TermLayout::Product(factors) => self.product(factors),
            TermLayout::Coefficient {
                numerator,
                denominator,
                rest,
            } => self.coefficient(numerator, denominator, rest),
            TermLayout::Fraction {
                numerator,
                denominator,
            } => self.fraction(numerator, denominator),
        }
    }

    /// `e` between `open` and `close`.
    pub fn around(&mut self, open: &str, e: &PaperExpr, close: &str) {
        self.out.push_str(open);
        self.expr(e);
        self.out.push_str(close);
    }

    /// The factors with their separators, one after another.
    pub fn factors(&mut self, factors: &[PaperFactor]) {
        let bare = self.style.bare_trig(factors);
        for (i, f) in factors.iter().enumerate() {
            if i > 0 {
                self.separator(factors.get(i - 1), f);
            }
            self.factor(f, bare);
        }
    }

    /// A name as the chain writes it, shown as the naming says.
    pub fn symbol(&mut self, name: &str) {
        let shown = self.naming.display(name);
        self.anatomy(&anatomy(&shown));
    }

    /// One factor; `bare` when a trig call may go without parentheses
    /// ([`MathStyle::bare_trig`] of its product).
    pub fn factor(&mut self, f: &PaperFactor, bare: bool) {
        match f {
            PaperFactor::Symbol(name) => self.symbol(name),
            PaperFactor::Number(text) => self.number(text),
            PaperFactor::Pi => self.pi(),
            PaperFactor::Call(Function::Sqrt, arg) => self.sqrt(arg),
            PaperFactor::Call(function, arg) => self.call(*function, arg, bare),
            PaperFactor::Group(e) => self.parenthesised(e),
            PaperFactor::Power(base, exponent) => self.power(base, exponent),
        }
    }
}
