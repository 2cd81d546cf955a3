//! How a shown name is typeset: base letter, subscript, dots (which name a symbol is
//! shown with is [`Naming`](crate::symbolic::Naming)'s).

use crate::symbolic::TimeDependence;

/// A Greek letter's name, its LaTeX macro and its character (`phi` is `\varphi`, φ, as
/// the paper prints it).
const GREEK: [(&str, &str, char); 39] = [
    ("alpha", "\\alpha", 'α'),
    ("beta", "\\beta", 'β'),
    ("gamma", "\\gamma", 'γ'),
    ("delta", "\\delta", 'δ'),
    ("epsilon", "\\varepsilon", 'ε'),
    ("varepsilon", "\\varepsilon", 'ε'),
    ("zeta", "\\zeta", 'ζ'),
    ("eta", "\\eta", 'η'),
    ("theta", "\\theta", 'θ'),
    ("vartheta", "\\vartheta", 'ϑ'),
    ("iota", "\\iota", 'ι'),
    ("kappa", "\\kappa", 'κ'),
    ("lambda", "\\lambda", 'λ'),
    ("mu", "\\mu", 'μ'),
    ("nu", "\\nu", 'ν'),
    ("xi", "\\xi", 'ξ'),
    ("pi", "\\pi", 'π'),
    ("varpi", "\\varpi", 'ϖ'),
    ("rho", "\\rho", 'ρ'),
    ("varrho", "\\varrho", 'ϱ'),
    ("sigma", "\\sigma", 'σ'),
    ("varsigma", "\\varsigma", 'ς'),
    ("tau", "\\tau", 'τ'),
    ("upsilon", "\\upsilon", 'υ'),
    ("phi", "\\varphi", 'φ'),
    ("varphi", "\\varphi", 'φ'),
    ("chi", "\\chi", 'χ'),
    ("psi", "\\psi", 'ψ'),
    ("omega", "\\omega", 'ω'),
    ("Gamma", "\\Gamma", 'Γ'),
    ("Delta", "\\Delta", 'Δ'),
    ("Theta", "\\Theta", 'Θ'),
    ("Lambda", "\\Lambda", 'Λ'),
    ("Xi", "\\Xi", 'Ξ'),
    ("Pi", "\\Pi", 'Π'),
    ("Sigma", "\\Sigma", 'Σ'),
    ("Phi", "\\Phi", 'Φ'),
    ("Psi", "\\Psi", 'Ψ'),
    ("Omega", "\\Omega", 'Ω'),
];

/// How a base name is typeset.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Letter<'a> {
    /// A Greek letter: its LaTeX macro and its character.
    Greek(&'static str, char),
    /// One letter (`l`, `q`): italic.
    Single(&'a str),
    /// A longer name (`tool`): one italic word.
    Word(&'a str),
}

/// What a subscript is.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) enum Subscript<'a> {
    /// Digits (`12` of `phi12`): a number.
    Digits(&'a str),
    /// A name (`arm` of `l_arm`), itself typeset.
    Name(Box<Anatomy<'a>>),
}

/// A shown name taken apart for typesetting: `phi12_dot` is the letter φ, the
/// subscript 12 and one dot.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct Anatomy<'a> {
    /// The base letter or word.
    pub letter: Letter<'a>,
    /// The subscript, if any.
    pub subscript: Option<Subscript<'a>>,
    /// How many time derivatives (`_dot` 1, `_ddot` 2, …).
    pub dots: usize,
}

fn letter(base: &str) -> Letter<'_> {
    if let Some(&(_, tex, c)) = GREEK.iter().find(|(name, _, _)| *name == base) {
        return Letter::Greek(tex, c);
    }
    let mut chars = base.chars();
    match (chars.next(), chars.next()) {
        (Some(c), None) => match GREEK.iter().find(|(_, _, g)| *g == c) {
            Some(&(_, tex, g)) => Letter::Greek(tex, g),
            None => Letter::Single(base),
        },
        _ => Letter::Word(base),
    }
}

/// Takes a name apart without looking for derivatives: `l_arm` is l with the
/// subscript `arm`, `phi12` is φ with 12, `tool` is a word.
fn parts(name: &str) -> Anatomy<'_> {
    if let Some(p) = name.find('_') {
        let (base, rest) = (&name[..p], &name[p + 1..]);
        if !base.is_empty() && !rest.is_empty() {
            let subscript = if rest.chars().all(|c| c.is_ascii_digit()) {
                Subscript::Digits(rest)
            } else {
                Subscript::Name(Box::new(parts(rest)))
            };
            return Anatomy {
                letter: letter(base),
                subscript: Some(subscript),
                dots: 0,
            };
        }
    }
    let base = name.trim_end_matches(|c: char| c.is_ascii_digit());
    if !base.is_empty() && base.len() < name.len() {
        return Anatomy {
            letter: letter(base),
            subscript: Some(Subscript::Digits(&name[base.len()..])),
            dots: 0,
        };
    }
    Anatomy {
        letter: letter(name),
        subscript: None,
        dots: 0,
    }
}

/// Takes a shown name apart: `phi12_dot` is φ, subscript 12, one dot.
pub(crate) fn anatomy(name: &str) -> Anatomy<'_> {
    let (base, dots) = TimeDependence::split_derivative(name);
    Anatomy {
        dots,
        ..parts(base)
    }
}
