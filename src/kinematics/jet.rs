//! Second-order jets: a quantity with its exact first and second time derivatives.
//!
//! Arithmetic on jets applies the product, quotient and chain rules, so evaluating an
//! expression on jets yields its value, velocity and acceleration exactly (to rounding),
//! never by finite differences.

use std::ops::{Add, Div, Mul, Neg, Sub};

/// A value `x(t)` with `ẋ(t)` and `ẍ(t)`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Jet {
    /// x
    pub value: f64,
    /// dx/dt
    pub d1: f64,
    /// d²x/dt²
    pub d2: f64,
}

impl Jet {
    /// A quantity that does not change with time.
    #[must_use]
    pub const fn constant(value: f64) -> Self {
        Self {
            value,
            d1: 0.0,
            d2: 0.0,
        }
    }

    /// A quantity with the given value and derivatives.
    #[must_use]
    pub const fn new(value: f64, d1: f64, d2: f64) -> Self {
        Self { value, d1, d2 }
    }

    /// Applies a function `f` given `f(x)`, `f'(x)` and `f''(x)` at `x = self.value`.
    #[must_use]
    pub fn chain(self, f: f64, df: f64, ddf: f64) -> Self {
        Self {
            value: f,
            d1: df * self.d1,
            d2: ddf * self.d1 * self.d1 + df * self.d2,
        }
    }

    /// sin of the jet.
    #[must_use]
    pub fn sin(self) -> Self {
        let (s, c) = super::trig::sin_cos(self.value);
        self.chain(s, c, -s)
    }

    /// cos of the jet.
    #[must_use]
    pub fn cos(self) -> Self {
        let (s, c) = super::trig::sin_cos(self.value);
        self.chain(c, -s, -c)
    }

    /// tan of the jet.
    #[must_use]
    pub fn tan(self) -> Self {
        let t = self.value.tan();
        let sec2 = 1.0 + t * t;
        self.chain(t, sec2, 2.0 * t * sec2)
    }

    /// Square root of the jet.
    #[must_use]
    pub fn sqrt(self) -> Self {
        let r = self.value.sqrt();
        self.chain(r, 0.5 / r, -0.25 / (r * self.value))
    }

    /// The jet raised to a constant power.
    #[must_use]
    pub fn powf(self, n: f64) -> Self {
        if n == 0.0 {
            return Self::constant(1.0);
        }
        let x = self.value;
        let f = x.powf(n);
        let df = n * x.powf(n - 1.0);
        let ddf = if n == 1.0 {
            0.0
        } else {
            n * (n - 1.0) * x.powf(n - 2.0)
        };
        self.chain(f, df, ddf)
    }

    /// The jet raised to a time-varying power (`exp(b·ln a)`).
    #[must_use]
    pub fn pow(self, exponent: Self) -> Self {
        if exponent.d1 == 0.0 && exponent.d2 == 0.0 {
            return self.powf(exponent.value);
        }
        let ln = self.chain(
            self.value.ln(),
            1.0 / self.value,
            -1.0 / (self.value * self.value),
        );
        let e = (exponent * ln).value.exp();
        (exponent * ln).chain(e, e, e)
    }

    /// Whether value and derivatives are all finite.
    #[must_use]
    pub fn is_finite(self) -> bool {
        self.value.is_finite() && self.d1.is_finite() && self.d2.is_finite()
    }
}

impl Add for Jet {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Self::new(self.value + o.value, self.d1 + o.d1, self.d2 + o.d2)
    }
}

impl Sub for Jet {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        Self::new(self.value - o.value, self.d1 - o.d1, self.d2 - o.d2)
    }
}

impl Neg for Jet {
    type Output = Self;
    fn neg(self) -> Self {
        Self::new(-self.value, -self.d1, -self.d2)
    }
}

impl Mul for Jet {
    type Output = Self;
    fn mul(self, o: Self) -> Self {
        Self::new(
            self.value * o.value,
            self.d1 * o.value + self.value * o.d1,
            self.d2 * o.value + 2.0 * self.d1 * o.d1 + self.value * o.d2,
        )
    }
}

impl Div for Jet {
    type Output = Self;
    fn div(self, o: Self) -> Self {
        let inv = o.chain(
            1.0 / o.value,
            -1.0 / (o.value * o.value),
            2.0 / (o.value * o.value * o.value),
        );
        self * inv
    }
}
