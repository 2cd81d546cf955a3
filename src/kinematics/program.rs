//! Expressions compiled against a chain's names, evaluated on jets.

use std::collections::HashMap;
use std::ops::{Add, Div, Mul, Neg, Sub};

use super::jet::Jet;
use crate::expr::{BinaryOp, Expr, Function};

/// What a name in an expression stands for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Binding {
    /// A parameter: a constant with this value.
    Constant(f64),
    /// The joint coordinate with this index.
    Joint(usize),
    /// Time.
    Time,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Instr {
    Const(Jet),
    Joint(usize),
    Time,
    Neg,
    Binary(BinaryOp),
    Call(Function),
}

/// An expression in postfix form with constants folded. A single-instruction program
/// (a bare joint, a number) is the common case and skips the stack.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Program {
    code: Vec<Instr>,
}

/// A name the bindings do not know, with its column.
pub(crate) struct Unknown<'a> {
    pub name: &'a str,
    pub column: usize,
}

impl Program {
    pub fn compile<'a>(
        expr: &'a Expr,
        names: &HashMap<String, Binding>,
    ) -> Result<Self, Unknown<'a>> {
        let mut code = Vec::new();
        emit(expr, names, &mut code)?;
        Ok(Self { code })
    }

    /// The joint's index when the program is that joint coordinate alone.
    pub fn as_joint(&self) -> Option<usize> {
        match self.code.as_slice() {
            [Instr::Joint(j)] => Some(*j),
            _ => None,
        }
    }

    /// Whether the value cannot change with time.
    pub fn is_constant(&self) -> bool {
        !self
            .code
            .iter()
            .any(|i| matches!(i, Instr::Joint(_) | Instr::Time))
    }

    #[inline]
    pub fn eval(&self, joints: &[Jet], t: f64, stack: &mut Vec<Jet>) -> Jet {
        self.run(joints, t, stack)
    }

    /// The value alone, on plain numbers (`values[j]` for joint slot `j`): a third of the
    /// work of [`Program::eval`], for drawing a typed answer over a whole time grid.
    /// A power is `powf` (what [`Jet::pow`] gives for a constant exponent).
    pub fn eval_value(&self, values: &[f64], t: f64, stack: &mut Vec<f64>) -> f64 {
        self.run(values, t, stack)
    }

    #[inline]
    fn run<V: Value>(&self, joints: &[V], t: f64, stack: &mut Vec<V>) -> V {
        if let [only] = self.code.as_slice() {
            return leaf(*only, joints, t);
        }
        stack.clear();
        for &instr in &self.code {
            match instr {
                Instr::Const(_) | Instr::Joint(_) | Instr::Time => {
                    stack.push(leaf(instr, joints, t))
                }
                Instr::Neg | Instr::Call(_) => {
                    let x = stack.pop().unwrap_or_default();
                    stack.push(unary(instr, x));
                }
                _ => {
                    let b = stack.pop().unwrap_or_default();
                    let a = stack.pop().unwrap_or_default();
                    stack.push(binary(instr, a, b));
                }
            }
        }
        stack.pop().unwrap_or_default()
    }
}

/// What a program computes on: jets (value and derivatives) or plain values.
trait Value:
    Copy
    + Default
    + Neg<Output = Self>
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
{
    fn constant(c: Jet) -> Self;
    fn time(t: f64) -> Self;
    fn sin(self) -> Self;
    fn cos(self) -> Self;
    fn tan(self) -> Self;
    fn sqrt(self) -> Self;
    fn pow(self, exponent: Self) -> Self;
}

/// The functions of [`Value`], each the type's own method of that name.
macro_rules! own_functions {
    ($($f:ident),*) => {
        $(fn $f(self) -> Self {
            Self::$f(self)
        })*
    };
}

impl Value for Jet {
    fn constant(c: Jet) -> Self {
        c
    }
    fn time(t: f64) -> Self {
        Jet::new(t, 1.0, 0.0)
    }
    own_functions!(sin, cos, tan, sqrt);
    fn pow(self, exponent: Self) -> Self {
        Jet::pow(self, exponent)
    }
}

impl Value for f64 {
    fn constant(c: Jet) -> Self {
        c.value
    }
    fn time(t: f64) -> Self {
        t
    }
    own_functions!(sin, cos, tan, sqrt);
    fn pow(self, exponent: Self) -> Self {
        self.powf(exponent)
    }
}

fn leaf<V: Value>(instr: Instr, joints: &[V], t: f64) -> V {
    match instr {
        Instr::Const(c) => V::constant(c),
        Instr::Joint(j) => joints.get(j).copied().unwrap_or_default(),
        Instr::Time => V::time(t),
        _ => V::default(),
    }
}

fn unary<V: Value>(instr: Instr, x: V) -> V {
    match instr {
        Instr::Neg => -x,
        Instr::Call(Function::Sin) => x.sin(),
        Instr::Call(Function::Cos) => x.cos(),
        Instr::Call(Function::Tan) => x.tan(),
        Instr::Call(Function::Sqrt) => x.sqrt(),
        _ => x,
    }
}

fn binary<V: Value>(instr: Instr, a: V, b: V) -> V {
    match instr {
        Instr::Binary(op) => op.apply_with(a, b, V::pow),
        _ => a,
    }
}

fn emit<'a>(
    expr: &'a Expr,
    names: &HashMap<String, Binding>,
    code: &mut Vec<Instr>,
) -> Result<(), Unknown<'a>> {
    match expr {
        Expr::Number { value, .. } => code.push(Instr::Const(Jet::constant(*value))),
        Expr::Pi { .. } => code.push(Instr::Const(Jet::constant(std::f64::consts::PI))),
        Expr::Symbol { name, column } => code.push(match names.get(name) {
            Some(Binding::Constant(v)) => Instr::Const(Jet::constant(*v)),
            Some(Binding::Joint(j)) => Instr::Joint(*j),
            Some(Binding::Time) => Instr::Time,
            None => {
                return Err(Unknown {
                    name,
                    column: *column,
                })
            }
        }),
        Expr::Neg { arg: e, .. } => {
            emit(e, names, code)?;
            push_folded(code, Instr::Neg, 1);
        }
        Expr::Call { function, arg, .. } => {
            emit(arg, names, code)?;
            push_folded(code, Instr::Call(*function), 1);
        }
        Expr::Binary(op, a, b) => {
            emit(a, names, code)?;
            emit(b, names, code)?;
            push_folded(code, Instr::Binary(*op), 2);
        }
    }
    Ok(())
}

/// Pushes an operator, or, when its `arity` operands are constants, their result.
fn push_folded(code: &mut Vec<Instr>, instr: Instr, arity: usize) {
    let n = code.len();
    if n >= arity {
        match (arity, &code[n - arity..]) {
            (1, [Instr::Const(x)]) => {
                let r = unary(instr, *x);
                code[n - 1] = Instr::Const(r);
                return;
            }
            (2, [Instr::Const(a), Instr::Const(b)]) => {
                let r = binary(instr, *a, *b);
                code.truncate(n - 2);
                code.push(Instr::Const(r));
                return;
            }
            _ => {}
        }
    }
    code.push(instr);
}
