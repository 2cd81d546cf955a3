//! The student's names for the chain's symbols: the joints' labels (`q1`, the
//! generalised coordinates of the paper) for their names (`phi2`), rates included
//! (`q1_dot` for `phi2_dot`).

use std::collections::BTreeMap;

use crate::expr::Expr;
use crate::kinematics::Chain;
use crate::symbolic::TimeDependence;

/// How a student's symbols map to the chain's.
///
/// [`Naming::names`] is the identity (answers use the chain's names);
/// [`Naming::labels`] maps each joint's label to its name, and the label's rates
/// (`q1_dot`, `q1_ddot`) to the name's. Every other symbol is kept, so an answer may mix
/// labels with parameter names (`l2*cos(q1)`). The mapping is applied to each symbol once,
/// so labels that are other joints' names swap correctly.
///
/// # Examples
/// ```
/// use chainlab::check::Naming;
/// let chain = chainlab::model::load_builtin("rtt-paper")?;
/// let naming = Naming::labels(&chain);
/// assert_eq!(naming.chain_name("q1").as_deref(), Some("phi12"));
/// assert_eq!(naming.chain_name("q3_dot").as_deref(), Some("eta34_dot"));
/// assert_eq!(naming.chain_name("d4"), None);
/// assert_eq!(naming.student_name("phi12_ddot").as_deref(), Some("q1_ddot"));
/// let e = naming.to_chain(&chainlab::expr::parse("(d4 + q3)*cos(q1)")?);
/// assert_eq!(e.to_string(), "(d4 + eta34)*cos(phi12)");
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Naming {
    /// label → name
    to_chain: BTreeMap<String, String>,
    /// name → label
    to_student: BTreeMap<String, String>,
}

impl Naming {
    /// The identity: answers use the chain's names.
    #[must_use]
    pub fn names() -> Self {
        Self::default()
    }

    /// Answers use the joints' labels where a joint has one.
    #[must_use]
    pub fn labels(chain: &Chain) -> Self {
        let mut n = Self::default();
        for j in chain.joints() {
            if let Some(label) = j.label.as_deref().filter(|l| !l.is_empty()) {
                n.to_chain.insert(label.to_string(), j.name.clone());
                n.to_student.insert(j.name.clone(), label.to_string());
            }
        }
        n
    }

    /// Whether no symbol is renamed.
    #[must_use]
    pub fn is_identity(&self) -> bool {
        self.to_chain.is_empty()
    }

    /// The pairs (label, name), sorted by label.
    pub fn pairs(&self) -> impl Iterator<Item = (&str, &str)> + '_ {
        self.to_chain.iter().map(|(l, n)| (l.as_str(), n.as_str()))
    }

    fn map(table: &BTreeMap<String, String>, symbol: &str) -> Option<String> {
        if let Some(direct) = table.get(symbol) {
            return Some(direct.clone());
        }
        let (base, order) = TimeDependence::split_derivative(symbol);
        if order == 0 {
            return None;
        }
        table
            .get(base)
            .map(|b| TimeDependence::derivative_name(b, order))
    }

    /// The chain's name for a student's symbol, when it is renamed.
    #[must_use]
    pub fn chain_name(&self, symbol: &str) -> Option<String> {
        Self::map(&self.to_chain, symbol)
    }

    /// The student's name for a chain's symbol, when it is renamed.
    #[must_use]
    pub fn student_name(&self, symbol: &str) -> Option<String> {
        Self::map(&self.to_student, symbol)
    }

    /// The student's name for a chain's symbol (the symbol itself when not renamed).
    #[must_use]
    pub fn display(&self, symbol: &str) -> String {
        self.student_name(symbol)
            .unwrap_or_else(|| symbol.to_string())
    }

    /// The expression with the student's symbols renamed to the chain's.
    #[must_use]
    pub fn to_chain(&self, expr: &Expr) -> Expr {
        if self.is_identity() {
            return expr.clone();
        }
        rename_symbols(expr, &|s| self.chain_name(s))
    }

    /// The expression with the chain's symbols renamed to the student's.
    #[must_use]
    pub fn to_student(&self, expr: &Expr) -> Expr {
        if self.is_identity() {
            return expr.clone();
        }
        rename_symbols(expr, &|s| self.student_name(s))
    }
}

/// `expr` with every symbol `s` for which `rename(s)` is `Some(new)` replaced by `new`
/// (columns kept). Each symbol is renamed once, so `rename` may swap names.
///
/// # Examples
/// ```
/// use chainlab::expr::parse;
/// use chainlab::check::rename_symbols;
/// let e = parse("a*cos(b) + c")?;
/// let swapped = rename_symbols(&e, &|s| match s { "a" => Some("b".into()), "b" => Some("a".into()), _ => None });
/// assert_eq!(swapped.to_string(), "b*cos(a) + c");
/// # Ok::<(), chainlab::expr::ParseError>(())
/// ```
#[must_use]
pub fn rename_symbols(expr: &Expr, rename: &dyn Fn(&str) -> Option<String>) -> Expr {
    expr.map_leaves(&mut |leaf| match leaf {
        Expr::Symbol { name, column } => rename(name).map(|name| Expr::Symbol {
            name,
            column: *column,
        }),
        _ => None,
    })
}
