//! The typesetting choices LaTeX and MathML share: when `cos` takes parentheses, what
//! separates the factors of a product, and how a division becomes a fraction.

use super::text::is_atom;
use super::tree::{PaperExpr, PaperFactor, PaperTerm};
use crate::expr::Function;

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
