//! Symbolic results with the motion laws substituted: functions of t, as the paper's
//! scripts write them (`x1M = d4.*cos(omega21.*t) + (v34.*t).*cos(omega21.*t)`).

use super::derivative::TimeDependence;
use super::error::SymbolicError;
use super::form::Form;
use super::render::render;
use crate::expr::{parse, Expr};
use crate::kinematics::{Chain, MotionLaw};

/// An entry with the laws substituted.
#[derive(Debug, Clone, PartialEq)]
pub struct InTime {
    /// The canonical form in t, when the result stays in the exact class (constant and
    /// linear laws inside sin and cos, any polynomial law elsewhere); `None` otherwise
    /// (a harmonic law inside a cosine).
    pub form: Option<Form>,
    /// The substituted expression as text: the rendering of `form` when there is one.
    pub text: String,
}

/// `x` written so that the parser reads it back (negative numbers in parentheses).
fn number(x: f64) -> String {
    if x < 0.0 {
        format!("({x})")
    } else {
        format!("{x}")
    }
}

/// q, q̇ or q̈ (`order` 0, 1, 2) of a law as an expression in t.
fn law_text(law: &MotionLaw, order: usize) -> String {
    let n = number;
    match (*law, order) {
        (MotionLaw::Constant { q0 }, 0) => n(q0),
        (MotionLaw::Linear { q0, omega }, 0) => format!("{} + {}*t", n(q0), n(omega)),
        (MotionLaw::Linear { omega, .. }, 1) => n(omega),
        (MotionLaw::Quadratic { q0, omega, epsilon }, 0) => {
            format!("{} + {}*t + {}*t^2/2", n(q0), n(omega), n(epsilon))
        }
        (MotionLaw::Quadratic { omega, epsilon, .. }, 1) => {
            format!("{} + {}*t", n(omega), n(epsilon))
        }
        (MotionLaw::Quadratic { epsilon, .. }, 2) => n(epsilon),
        (
            MotionLaw::Harmonic {
                centre,
                amplitude,
                frequency,
                phase,
            },
            k,
        ) => {
            let arg = format!("{}*t + {}", n(frequency), n(phase));
            match k % 4 {
                0 if k == 0 => format!("{} + {}*sin({arg})", n(centre), n(amplitude)),
                1 => format!("{}*{}^{k}*cos({arg})", n(amplitude), n(frequency)),
                2 => format!("-{}*{}^{k}*sin({arg})", n(amplitude), n(frequency)),
                3 => format!("-{}*{}^{k}*cos({arg})", n(amplitude), n(frequency)),
                _ => format!("{}*{}^{k}*sin({arg})", n(amplitude), n(frequency)),
            }
        }
        _ => "0".into(),
    }
}

/// `form` (in joint coordinates and their rates) with every joint's motion law put in,
/// and, when `values` is set, every parameter's value too.
///
/// # Errors
/// [`SymbolicError::TooLarge`] if the entry is too long to be read back as an expression
/// (more than [`MAX_OPERATORS`](crate::expr::MAX_OPERATORS) operators).
///
/// # Examples
/// Eq. (18)'s x with the paper's laws φ12 = 0.35 t, η34 = 0.1 t:
/// ```
/// use chainlab::symbolic::{in_time, SymbolicChain};
/// let chain = chainlab::model::load_builtin("rtt-paper")?;
/// let s = SymbolicChain::new(&chain)?;
/// let vx = in_time(&s.v_1m().entries()[0], &chain, false)?;
/// assert_eq!(vx.text, "0.1*cos(7*t/20) - (0.35*d4 + 0.035*t)*sin(7*t/20)");
/// let with_values = in_time(&s.r_1m().entries()[0], &chain, true)?;
/// assert_eq!(with_values.text, "(1/2 + 0.1*t)*cos(7*t/20)"); // the paper's Fig. 6: x1M
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn in_time(form: &Form, chain: &Chain, values: bool) -> Result<InTime, SymbolicError> {
    let expr = parse(&render(form)).map_err(|_| SymbolicError::TooLarge { column: None })?;
    let joints = chain.joints();
    let params = &chain.spec().parameters;
    let with = |name: &str| -> Option<Expr> {
        let (base, order) = TimeDependence::split_derivative(name);
        if let Some(j) = joints.iter().find(|j| j.name == base) {
            return parse(&format!("({})", law_text(&j.motion, order))).ok();
        }
        if values && order == 0 {
            if let Some(p) = params.iter().find(|p| p.name == name) {
                return parse(&number(p.value)).ok();
            }
        }
        None
    };
    let substituted = expr.substitute(&with);
    match Form::from_expr(&substituted) {
        Ok(f) => Ok(InTime {
            text: render(&f),
            form: Some(f),
        }),
        Err(_) => Ok(InTime {
            text: substituted.to_string(),
            form: None,
        }),
    }
}
