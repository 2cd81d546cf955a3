use std::fmt;
use std::ops::{Add, Div, Mul, Sub};

/// A parsed expression. Every node keeps the column (1-based, in characters) where it
/// starts, so that errors found later (an unknown symbol, say) can point at it.
#[derive(Debug, Clone, PartialEq)]
pub enum Expr {
    /// A decimal literal, kept as written (`0.35`) so an exact reading stays possible.
    Number {
        /// The value as an `f64`.
        value: f64,
        /// The literal exactly as typed.
        text: String,
        /// Column of the first character.
        column: usize,
    },
    /// The constant π, written `pi`.
    Pi {
        /// Column of the first character.
        column: usize,
    },
    /// A name: a parameter, a joint coordinate, or `t`.
    Symbol {
        /// The name as typed.
        name: String,
        /// Column of the first character.
        column: usize,
    },
    /// Unary minus.
    Neg {
        /// The negated expression.
        arg: Box<Expr>,
        /// Column of the minus sign.
        column: usize,
    },
    /// A binary operation.
    Binary(BinaryOp, Box<Expr>, Box<Expr>),
    /// A call of one of the known functions.
    Call {
        /// Which function.
        function: Function,
        /// Its single argument.
        arg: Box<Expr>,
        /// Column of the function's name.
        column: usize,
    },
}

/// The binary operators, in the usual precedence: `+ -` < `* /` < `^`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BinaryOp {
    /// `a + b`
    Add,
    /// `a - b`
    Sub,
    /// `a * b`
    Mul,
    /// `a / b`
    Div,
    /// `a ^ b` (right-associative)
    Pow,
}

impl BinaryOp {
    /// The operation on two numbers.
    #[must_use]
    pub fn apply(self, a: f64, b: f64) -> f64 {
        self.apply_with(a, b, f64::powf)
    }

    /// The operation on two values of a number type whose power is `pow`.
    #[must_use]
    pub fn apply_with<V>(self, a: V, b: V, pow: impl FnOnce(V, V) -> V) -> V
    where
        V: Add<Output = V> + Sub<Output = V> + Mul<Output = V> + Div<Output = V>,
    {
        match self {
            Self::Add => a + b,
            Self::Sub => a - b,
            Self::Mul => a * b,
            Self::Div => a / b,
            Self::Pow => pow(a, b),
        }
    }
}

/// The functions an expression may call.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Function {
    /// `sin(x)`, radians
    Sin,
    /// `cos(x)`, radians
    Cos,
    /// `tan(x)`, radians
    Tan,
    /// `sqrt(x)`
    Sqrt,
}

impl Function {
    /// The function named `name`, if there is one.
    #[must_use]
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "sin" => Some(Self::Sin),
            "cos" => Some(Self::Cos),
            "tan" => Some(Self::Tan),
            "sqrt" => Some(Self::Sqrt),
            _ => None,
        }
    }

    /// The name as written in an expression.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Sin => "sin",
            Self::Cos => "cos",
            Self::Tan => "tan",
            Self::Sqrt => "sqrt",
        }
    }
}

/// Where an operand stands in its expression, for [`Expr::map_operands`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Operand {
    /// Under a unary minus.
    Negated,
    /// The argument of a call of this function.
    Argument(Function),
    /// A side of this binary operation.
    Side(BinaryOp),
}

impl Expr {
    /// The expression with each of its operands `e` replaced by `f(e, where it stands)`,
    /// the left side before the right; a number, `pi` or a name, which have none, as
    /// they are. The walks that rewrite an expression are written with it.
    ///
    /// # Examples
    /// The names inside a call's argument, found by a walk that rebuilds the expression:
    /// ```
    /// use chainlab::expr::{parse, Expr, Operand};
    /// fn names_in_calls(e: &Expr, inside: bool, out: &mut Vec<String>) -> Expr {
    ///     if let (Expr::Symbol { name, .. }, true) = (e, inside) {
    ///         out.push(name.clone());
    ///     }
    ///     e.map_operands(|operand, at| {
    ///         let inside = inside || matches!(at, Operand::Argument(_));
    ///         names_in_calls(operand, inside, out)
    ///     })
    /// }
    /// let e = parse("l2*cos(q1 + q2) + l3")?;
    /// let mut names = Vec::new();
    /// assert_eq!(names_in_calls(&e, false, &mut names), e);
    /// assert_eq!(names, ["q1", "q2"]);
    /// # Ok::<(), chainlab::expr::ParseError>(())
    /// ```
    #[must_use]
    pub fn map_operands(&self, mut f: impl FnMut(&Expr, Operand) -> Expr) -> Expr {
        match self {
            Self::Number { .. } | Self::Pi { .. } | Self::Symbol { .. } => self.clone(),
            Self::Neg { arg, column } => Self::Neg {
                arg: Box::new(f(arg, Operand::Negated)),
                column: *column,
            },
            Self::Call {
                function,
                arg,
                column,
            } => Self::Call {
                function: *function,
                arg: Box::new(f(arg, Operand::Argument(*function))),
                column: *column,
            },
            Self::Binary(op, a, b) => {
                let a = f(a, Operand::Side(*op));
                Self::Binary(*op, Box::new(a), Box::new(f(b, Operand::Side(*op))))
            }
        }
    }

    /// The column (1-based) where this expression starts.
    #[must_use]
    pub fn column(&self) -> usize {
        match self {
            Self::Number { column, .. }
            | Self::Pi { column }
            | Self::Symbol { column, .. }
            | Self::Call { column, .. }
            | Self::Neg { column, .. } => *column,
            Self::Binary(_, a, _) => a.column(),
        }
    }

    /// Moves every column by `by`, for an expression parsed out of a longer text.
    pub fn shift_columns(&mut self, by: usize) {
        match self {
            Self::Number { column, .. } | Self::Pi { column } | Self::Symbol { column, .. } => {
                *column += by
            }
            Self::Call { column, arg, .. } | Self::Neg { column, arg } => {
                *column += by;
                arg.shift_columns(by);
            }
            Self::Binary(_, a, b) => {
                a.shift_columns(by);
                b.shift_columns(by);
            }
        }
    }

    /// The expression with every symbol for which `with` gives an expression replaced by
    /// it (parenthesisation follows from the tree).
    #[must_use]
    pub fn substitute(&self, with: &dyn Fn(&str) -> Option<Expr>) -> Expr {
        self.map_leaves(&mut |leaf| match leaf {
            Self::Symbol { name, .. } => with(name),
            _ => None,
        })
    }

    /// The expression with every leaf (symbol, number, pi) for which `with` gives an
    /// expression replaced by it; the operators and their columns are kept.
    #[must_use]
    pub fn map_leaves(&self, with: &mut dyn FnMut(&Expr) -> Option<Expr>) -> Expr {
        match self {
            Self::Symbol { .. } | Self::Number { .. } | Self::Pi { .. } => {
                with(self).unwrap_or_else(|| self.clone())
            }
            _ => self.map_operands(|operand, _| operand.map_leaves(with)),
        }
    }

    /// Every symbol the expression mentions, with its column, in order of appearance.
    #[must_use]
    pub fn symbols(&self) -> Vec<(&str, usize)> {
        let mut out = Vec::new();
        self.collect_symbols(&mut out);
        out
    }

    fn collect_symbols<'a>(&'a self, out: &mut Vec<(&'a str, usize)>) {
        match self {
            Self::Number { .. } | Self::Pi { .. } => {}
            Self::Symbol { name, column } => out.push((name, *column)),
            Self::Neg { arg: e, .. } | Self::Call { arg: e, .. } => e.collect_symbols(out),
            Self::Binary(_, a, b) => {
                a.collect_symbols(out);
                b.collect_symbols(out);
            }
        }
    }

    fn precedence(&self) -> u8 {
        match self {
            Self::Binary(BinaryOp::Add | BinaryOp::Sub, ..) => 1,
            Self::Neg { .. } => 2,
            Self::Binary(BinaryOp::Mul | BinaryOp::Div, ..) => 3,
            Self::Binary(BinaryOp::Pow, ..) => 4,
            _ => 5,
        }
    }
}

/// Prints the expression in the input syntax, with only the parentheses it needs, so that
/// `parse(&e.to_string())` gives back the same tree (columns aside).
impl fmt::Display for Expr {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Number { text, .. } => f.write_str(text),
            Self::Pi { .. } => f.write_str("pi"),
            Self::Symbol { name, .. } => f.write_str(name),
            Self::Neg { arg: e, .. } => {
                // `--x` and `-x^2` need no parentheses; `-(a + b)` and `-(a*b)` do.
                if matches!(e.precedence(), 1 | 3) {
                    write!(f, "-({e})")
                } else {
                    write!(f, "-{e}")
                }
            }
            Self::Call { function, arg, .. } => write!(f, "{}({arg})", function.name()),
            Self::Binary(op, a, b) => {
                let p = self.precedence();
                let (sym, left_paren, right_paren) = match op {
                    BinaryOp::Add => ("+", a.precedence() < p, b.precedence() <= p),
                    BinaryOp::Sub => (" - ", a.precedence() < p, b.precedence() <= p),
                    BinaryOp::Mul => ("*", a.precedence() < p, b.precedence() <= p),
                    BinaryOp::Div => ("/", a.precedence() < p, b.precedence() <= p),
                    BinaryOp::Pow => ("^", a.precedence() <= p, b.precedence() < p),
                };
                let sym = if *op == BinaryOp::Add { " + " } else { sym };
                // A negation reads back the same without parentheses anywhere but as the
                // base of a power (`a*-b`, `-a*b`, `a^-b`): adding them would make the
                // printed form nest deeper than what was typed.
                let is_neg = |e: &Expr| matches!(e, Expr::Neg { .. });
                let left_paren = left_paren && !(is_neg(a) && *op != BinaryOp::Pow);
                let right_paren = right_paren && !is_neg(b);
                let wrap = |f: &mut fmt::Formatter<'_>, e: &Expr, paren: bool| {
                    if paren {
                        write!(f, "({e})")
                    } else {
                        write!(f, "{e}")
                    }
                };
                wrap(f, a, left_paren)?;
                f.write_str(sym)?;
                wrap(f, b, right_paren)
            }
        }
    }
}
