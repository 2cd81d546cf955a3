//! What the page holds besides where its chain comes from: the texts typed for the time
//! grid and the time, the player, the joints set by hand, the parameter values and the
//! figures shown; and the numbers they give, each kept while what is typed is not valid.

use crate::kinematics::{Chain, Jet, Kinematics, NotFiniteError, TimeGrid};
use crate::plot::FigureSet;
use crate::scene::{parameter_values, parse_grid, with_parameters, GridInputError};

use super::super::format::shortest;
use super::super::time_input::{clamp_text, parse_time, TimeError};

/// The grid shown when there is no chain to take one from: 0 to 10 s by 10 ms.
pub const FALLBACK_BOUNDS: (f64, f64, f64) = (0.0, 0.01, 10.0);

/// The page's state for the chain shown. Texts stay as typed (a student's half-typed
/// `2.` is not replaced); the numbers come from [`grid_or`] and [`time_or`].
#[derive(Debug, Clone, PartialEq)]
pub struct PageState {
    /// The t0, dt, t1 fields of the time grid the figures are sampled on.
    pub grid_texts: [String; 3],
    /// The "t [s]" field.
    pub t_text: String,
    /// Whether the player runs.
    pub playing: bool,
    /// Joint values set by hand (`None`: the motion laws), the chain then held still.
    pub manual: Option<Vec<f64>>,
    /// The parameters set by hand, in SI units, in the chain's order.
    pub parameters: Vec<f64>,
    /// The figures shown.
    pub figures: Vec<FigureSet>,
}

impl PageState {
    /// The state a page opens with on `chain` (`None`: a chain that cannot be loaded):
    /// the chain's own grid, the time at its start, its parameters, its default figures,
    /// the motion laws followed and the player stopped.
    #[must_use]
    pub fn new(chain: Option<&Chain>) -> Self {
        let (t0, dt, t1) = chain.map_or(FALLBACK_BOUNDS, |c| c.grid().bounds());
        Self {
            grid_texts: [t0, dt, t1].map(shortest),
            t_text: shortest(t0),
            playing: false,
            manual: None,
            parameters: chain.map(parameter_values).unwrap_or_default(),
            figures: chain.map(FigureSet::defaults).unwrap_or_default(),
        }
    }

    /// Another chain is shown: the player stops, the motion laws are followed again, and
    /// the chain's parameters, figures and grid come back. The typed time is kept, moved
    /// to the nearest end of the new grid when it lies outside.
    pub fn show(&mut self, chain: Option<&Chain>) {
        let t_text = std::mem::take(&mut self.t_text);
        *self = Self::new(chain);
        self.t_text = t_text;
        if let Some(bounds) = chain.map(|c| c.grid().bounds()) {
            self.keep_time_in(bounds);
        }
    }

    /// A number typed for the time outside `bounds` (a grid's `(t0, dt, t1)`) moves to
    /// its nearest end; text that is not a number stays as typed, with its message.
    /// Whether the text changed.
    pub fn keep_time_in(&mut self, bounds: (f64, f64, f64)) -> bool {
        match clamp_text(&self.t_text, bounds) {
            Some(text) => {
                self.t_text = text;
                true
            }
            None => false,
        }
    }

    /// Starts or stops the player. Playing follows the motion laws again.
    pub fn set_playing(&mut self, on: bool) {
        self.playing = on;
        if on {
            self.manual = None;
        }
    }

    /// The grid typed into the three fields, or what is wrong with it.
    ///
    /// # Errors
    /// The field that is wrong and why.
    pub fn typed_grid(&self) -> Result<TimeGrid, GridInputError> {
        let [t0, dt, t1] = &self.grid_texts;
        parse_grid(t0, dt, t1)
    }

    /// The time typed, read against the grid `bounds` (`None`: no grid, no time).
    ///
    /// # Errors
    /// Why the text is not a time of the grid.
    pub fn typed_time(&self, bounds: Option<(f64, f64, f64)>) -> Result<f64, TimeError> {
        match bounds {
            Some(b) => parse_time(&self.t_text, b),
            None => Err(TimeError::Empty),
        }
    }
}

/// The grid the figures are sampled on: the one typed when it is a grid, else the last
/// valid one (`previous`), else the chain's own (`chain_grid`).
#[must_use]
pub fn grid_or(
    typed: Result<TimeGrid, GridInputError>,
    previous: Option<TimeGrid>,
    chain_grid: Option<TimeGrid>,
) -> Option<TimeGrid> {
    match typed {
        Ok(g) => Some(g),
        Err(_) => previous.or(chain_grid),
    }
}

/// The time shown: the one typed when it is valid, else the last valid one (`previous`,
/// at first `start`) kept inside the grid `bounds`, so the numbers never disappear while
/// the student types.
#[must_use]
pub fn time_or(
    typed: Result<f64, TimeError>,
    previous: Option<f64>,
    start: f64,
    bounds: Option<(f64, f64, f64)>,
) -> f64 {
    match typed {
        Ok(t) => t,
        Err(_) => {
            let fallback = previous.unwrap_or(start);
            bounds.map_or(fallback, |(t0, _, t1)| fallback.clamp(t0, t1))
        }
    }
}

/// `chain` drawn with the parameter values set by hand. The chain itself when the values
/// are its own, when their number is not the chain's (a chain just switched to), or when
/// they make it invalid (the sliders keep values in their ranges; this is the fallback).
#[must_use]
pub fn drawn_chain(chain: &Chain, parameters: &[f64]) -> Chain {
    let own = chain.spec().parameters.iter().map(|p| p.value);
    if parameters.len() != chain.spec().parameters.len() || parameters.iter().copied().eq(own) {
        chain.clone()
    } else {
        with_parameters(chain, parameters).unwrap_or_else(|_| chain.clone())
    }
}

/// Everything at time `t`: by the motion laws, or with the joints held at `manual`.
///
/// # Errors
/// A value that is not finite, named.
pub fn evaluate(
    chain: &Chain,
    t: f64,
    manual: Option<&[f64]>,
) -> Result<Kinematics, NotFiniteError> {
    match manual {
        Some(q) => chain.evaluate_with_joints(t, q.iter().map(|&q| Jet::constant(q)).collect()),
        None => chain.evaluate(t),
    }
}
