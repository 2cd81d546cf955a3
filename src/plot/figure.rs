//! The figures of the paper as data: which charts a figure has, what each chart plots,
//! its title, axis labels (with units) and colour.
//!
//! Labels follow the paper's MATLAB scripts (Figs. 2b and 6): `x1M [m]`, `t [s]`.

use glam::DVec3;

use crate::i18n::{english, Catalogue};
use crate::kinematics::{Chain, Trajectory, Unit};

/// A colour as 8-bit red, green, blue.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Rgb(pub u8, pub u8, pub u8);

impl Rgb {
    /// MATLAB's `'k'`.
    pub const BLACK: Self = Self(0, 0, 0);
    /// MATLAB's `'b'`.
    pub const BLUE: Self = Self(0, 0, 255);
    /// MATLAB's `'g'`, darkened so that it reads on white.
    pub const GREEN: Self = Self(0, 160, 0);
    /// MATLAB's `'c'`, darkened so that it reads on white.
    pub const CYAN: Self = Self(0, 180, 200);
    /// MATLAB's `'m'`, darkened so that it reads on white.
    pub const MAGENTA: Self = Self(200, 0, 200);
    /// The marker at the current time (no curve uses it).
    pub const MARKER: Self = Self(230, 0, 0);

    /// `#rrggbb`.
    #[must_use]
    pub fn to_hex(self) -> String {
        format!("#{:02x}{:02x}{:02x}", self.0, self.1, self.2)
    }
}

/// Which vector of the point M: r_1M, v_1M or a_1M.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Vector {
    /// r_1M, metres.
    Position,
    /// v_1M, metres per second.
    Velocity,
    /// a_1M, metres per second squared.
    Acceleration,
}

impl Vector {
    /// `m`, `m/s`, `m/s²`.
    #[must_use]
    pub fn unit(self) -> &'static str {
        match self {
            Self::Position => Unit::Metre.symbol(),
            Self::Velocity => "m/s",
            Self::Acceleration => "m/s²",
        }
    }

    /// The vector's value at sample `k` (zero past the end).
    #[must_use]
    #[inline(always)]
    pub fn at(self, trajectory: &Trajectory, k: usize) -> DVec3 {
        let list = match self {
            Self::Position => &trajectory.r,
            Self::Velocity => &trajectory.v,
            Self::Acceleration => &trajectory.a,
        };
        list.get(k).copied().unwrap_or_default()
    }
}

/// A component of a vector, or its magnitude.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    /// The x component (base frame).
    X,
    /// The y component.
    Y,
    /// The z component.
    Z,
    /// The length of the vector.
    Magnitude,
}

/// One plotted quantity: a part of r_1M, v_1M or a_1M.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Quantity {
    /// Which vector.
    pub vector: Vector,
    /// Which part of it.
    pub part: Part,
}

impl Quantity {
    /// A part of r_1M.
    #[must_use]
    pub const fn position(part: Part) -> Self {
        Self {
            vector: Vector::Position,
            part,
        }
    }

    /// The quantity's name as the paper writes it: `x1M`, `|r1M|`, `vx1M`, `|a1M|`.
    #[must_use]
    pub fn symbol(self) -> String {
        let letter = match self.vector {
            Vector::Position => "r",
            Vector::Velocity => "v",
            Vector::Acceleration => "a",
        };
        let axis = match self.part {
            Part::X => "x",
            Part::Y => "y",
            Part::Z => "z",
            Part::Magnitude => return format!("|{letter}1M|"),
        };
        match self.vector {
            Vector::Position => format!("{axis}1M"),
            _ => format!("{letter}{axis}1M"),
        }
    }

    /// The axis label: `x1M [m]`.
    #[must_use]
    pub fn label(self) -> String {
        format!("{} [{}]", self.symbol(), self.vector.unit())
    }

    /// The quantity picked out of a vector.
    #[must_use]
    #[inline(always)]
    pub fn of(self, v: DVec3) -> f64 {
        match self.part {
            Part::X => v.x,
            Part::Y => v.y,
            Part::Z => v.z,
            Part::Magnitude => v.length(),
        }
    }

    /// The quantity at sample `k` of a trajectory.
    #[must_use]
    #[inline(always)]
    pub fn at(self, trajectory: &Trajectory, k: usize) -> f64 {
        self.of(self.vector.at(trajectory, k))
    }
}

/// The axis label of time.
pub const TIME_LABEL: &str = "t [s]";

/// What a chart shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ChartKind {
    /// A quantity against time, e.g. x1M = x1M(t).
    Time(Quantity),
    /// One quantity against another, e.g. the trajectory y1M = y1M(x1M).
    Plane {
        /// horizontal axis
        x: Quantity,
        /// vertical axis
        y: Quantity,
    },
    /// The trajectory of M in space (MATLAB's `plot3(x1M, y1M, z1M)`), z up.
    Space,
}

/// One chart of a figure.
#[derive(Debug, Clone, PartialEq)]
pub struct ChartSpec {
    /// The title above it.
    pub title: String,
    /// What it plots.
    pub kind: ChartKind,
    /// The curve's colour.
    pub colour: Rgb,
}

impl ChartSpec {
    fn time(title: &str, quantity: Quantity, colour: Rgb) -> Self {
        Self {
            title: title.replace("{q}", &quantity.symbol()),
            kind: ChartKind::Time(quantity),
            colour,
        }
    }

    fn plane(title: &str, x: Quantity, y: Quantity, colour: Rgb) -> Self {
        Self {
            title: title.to_string(),
            kind: ChartKind::Plane { x, y },
            colour,
        }
    }

    /// The horizontal axis label.
    #[must_use]
    pub fn x_label(&self) -> String {
        match self.kind {
            ChartKind::Time(_) => TIME_LABEL.to_string(),
            ChartKind::Plane { x, .. } => x.label(),
            ChartKind::Space => Quantity::position(Part::X).label(),
        }
    }

    /// The vertical axis label (for [`ChartKind::Space`], the label of y; z is up).
    #[must_use]
    pub fn y_label(&self) -> String {
        match self.kind {
            ChartKind::Time(q) | ChartKind::Plane { y: q, .. } => q.label(),
            ChartKind::Space => Quantity::position(Part::Y).label(),
        }
    }
}

/// A figure: a set of charts drawn together, like a MATLAB figure with subplots.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum FigureSet {
    /// The paper's Fig. 4 (R-R): the trajectory y1M(x1M), x1M(t), y1M(t).
    Fig4,
    /// The paper's Fig. 7 (R-T-T): the trajectory in space, x1M(t), y1M(t), z1M(t).
    Fig7,
    /// The paper's Fig. 8 (R-T-T): the projections y1M(x1M), z1M(x1M), z1M(y1M).
    Fig8,
    /// The paper's Fig. 11 (Adams postprocessor): x, y, z of M and |r1M| against t.
    Fig11,
    /// v_1M: its components and magnitude against t.
    Velocity,
    /// a_1M: its components and magnitude against t.
    Acceleration,
}

const X: Quantity = Quantity::position(Part::X);
const Y: Quantity = Quantity::position(Part::Y);
const Z: Quantity = Quantity::position(Part::Z);

impl FigureSet {
    /// Every figure, in the order the page shows them.
    pub const ALL: [Self; 6] = [
        Self::Fig4,
        Self::Fig7,
        Self::Fig8,
        Self::Fig11,
        Self::Velocity,
        Self::Acceleration,
    ];

    /// A short identifier for ids and file names: `fig4`, `velocity`.
    #[must_use]
    pub fn id(self) -> &'static str {
        match self {
            Self::Fig4 => "fig4",
            Self::Fig7 => "fig7",
            Self::Fig8 => "fig8",
            Self::Fig11 => "fig11",
            Self::Velocity => "velocity",
            Self::Acceleration => "acceleration",
        }
    }

    /// The name on its checkbox in the language of `cat`: `Fig. 4`, `Velocity` in English.
    #[must_use]
    pub fn name_in(self, cat: &'static Catalogue) -> &'static str {
        match self {
            Self::Fig4 => cat.text("figures.fig4.name"),
            Self::Fig7 => cat.text("figures.fig7.name"),
            Self::Fig8 => cat.text("figures.fig8.name"),
            Self::Fig11 => cat.text("figures.fig11.name"),
            Self::Velocity => cat.text("figures.velocity.name"),
            Self::Acceleration => cat.text("figures.acceleration.name"),
        }
    }

    /// What it shows, in a sentence naming the model shown (`model`: its title), in the
    /// language of `cat`.
    #[must_use]
    pub fn caption_in(self, cat: &'static Catalogue, model: &str) -> String {
        let model = [("model", model)];
        match self {
            Self::Fig4 => cat.fill("figures.fig4.caption", &model),
            Self::Fig7 => cat.fill("figures.fig7.caption", &model),
            Self::Fig8 => cat.fill("figures.fig8.caption", &model),
            Self::Fig11 => cat.fill("figures.fig11.caption", &model),
            Self::Velocity => cat.fill("figures.velocity.caption", &model),
            Self::Acceleration => cat.fill("figures.acceleration.caption", &model),
        }
    }

    /// Rows and columns of its charts (MATLAB's `subplot(rows, columns, k)`).
    #[must_use]
    pub fn grid(self) -> (usize, usize) {
        match self {
            Self::Fig4 | Self::Fig8 => (1, 3),
            _ => (2, 2),
        }
    }

    /// Its size in pixels (width, height) on the page and in the exports.
    #[must_use]
    pub fn size(self) -> (u32, u32) {
        let (rows, _) = self.grid();
        if rows == 1 {
            (960, 340)
        } else {
            (960, 640)
        }
    }

    /// The file its export is saved as: `rr-paper-fig4.svg`.
    #[must_use]
    pub fn file_name(self, model: &str, extension: &str) -> String {
        format!("{model}-{}.{extension}", self.id())
    }

    /// Its charts, row by row, titled in English.
    #[must_use]
    pub fn charts(self) -> Vec<ChartSpec> {
        self.charts_in(english())
    }

    /// Its charts, row by row, titled in the language of `cat`.
    #[must_use]
    pub fn charts_in(self, cat: &'static Catalogue) -> Vec<ChartSpec> {
        match self {
            Self::Fig4 => vec![
                ChartSpec::plane(cat.text("figures.chart.trajectory_plane"), X, Y, Rgb::BLACK),
                ChartSpec::time("{q} = {q}(t)", X, Rgb::BLUE),
                ChartSpec::time("{q} = {q}(t)", Y, Rgb::GREEN),
            ],
            Self::Fig7 => vec![
                ChartSpec {
                    title: cat.text("figures.chart.trajectory_space").into(),
                    kind: ChartKind::Space,
                    colour: Rgb::BLACK,
                },
                ChartSpec::time(cat.text("figures.chart.position_law"), X, Rgb::CYAN),
                ChartSpec::time(cat.text("figures.chart.position_law"), Y, Rgb::MAGENTA),
                ChartSpec::time(cat.text("figures.chart.position_law"), Z, Rgb::GREEN),
            ],
            Self::Fig8 => vec![
                ChartSpec::plane("y1M = y1M(x1M)", X, Y, Rgb::CYAN),
                ChartSpec::plane("z1M = z1M(x1M)", X, Z, Rgb::MAGENTA),
                ChartSpec::plane("z1M = z1M(y1M)", Y, Z, Rgb::GREEN),
            ],
            Self::Fig11 => parts(
                Vector::Position,
                cat.text("figures.chart.position"),
                cat.text("figures.chart.magnitude"),
            ),
            Self::Velocity => parts(
                Vector::Velocity,
                cat.text("figures.chart.velocity"),
                cat.text("figures.chart.speed"),
            ),
            Self::Acceleration => parts(
                Vector::Acceleration,
                cat.text("figures.chart.acceleration"),
                cat.text("figures.chart.magnitude"),
            ),
        }
    }

    /// The figures shown when a model is opened: Fig. 4 for an R-R arm (two revolute
    /// joints), Fig. 7 for every other chain.
    #[must_use]
    pub fn defaults(chain: &Chain) -> Vec<Self> {
        let rr = chain.joints().len() == 2 && chain.joints().iter().all(|j| j.unit.is_angle());
        vec![if rr { Self::Fig4 } else { Self::Fig7 }]
    }
}

/// x, y, z and the magnitude of `vector` against time.
fn parts(vector: Vector, component: &str, magnitude: &str) -> Vec<ChartSpec> {
    [
        (Part::X, Rgb::BLUE),
        (Part::Y, Rgb::GREEN),
        (Part::Z, Rgb::MAGENTA),
        (Part::Magnitude, Rgb::BLACK),
    ]
    .into_iter()
    .map(|(part, colour)| {
        let title = if part == Part::Magnitude {
            magnitude
        } else {
            component
        };
        ChartSpec::time(title, Quantity { vector, part }, colour)
    })
    .collect()
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use crate::model::load_builtin;

    #[test]
    fn labels_carry_units() {
        assert_eq!(X.label(), "x1M [m]");
        assert_eq!(Quantity::position(Part::Magnitude).label(), "|r1M| [m]");
        let vz = Quantity {
            vector: Vector::Velocity,
            part: Part::Z,
        };
        assert_eq!(vz.label(), "vz1M [m/s]");
        let a = Quantity {
            vector: Vector::Acceleration,
            part: Part::Magnitude,
        };
        assert_eq!(a.label(), "|a1M| [m/s²]");
    }

    #[test]
    fn figures_are_the_papers() {
        let fig4 = FigureSet::Fig4.charts();
        assert_eq!(fig4.len(), 3);
        assert_eq!(fig4[0].title, "Trajectory y1M = y1M(x1M)");
        assert_eq!(fig4[1].title, "x1M = x1M(t)");
        assert_eq!(fig4[1].x_label(), "t [s]");
        assert_eq!(fig4[2].y_label(), "y1M [m]");
        let fig7 = FigureSet::Fig7.charts();
        assert_eq!(fig7[0].kind, ChartKind::Space);
        assert_eq!(fig7[3].title, "Position z1M = z1M(t)");
        let fig8 = FigureSet::Fig8.charts();
        assert_eq!(fig8[2].kind, ChartKind::Plane { x: Y, y: Z });
        assert_eq!(fig8[2].x_label(), "y1M [m]");
        for set in FigureSet::ALL {
            let (rows, columns) = set.grid();
            assert!(set.charts().len() <= rows * columns, "{set:?}");
            for c in set.charts() {
                assert_ne!(c.colour, Rgb::MARKER);
                assert!(c.x_label().contains('['), "{}", c.title);
                assert!(c.y_label().contains('['), "{}", c.title);
            }
        }
        assert_eq!(
            FigureSet::Fig4.file_name("rr-paper", "svg"),
            "rr-paper-fig4.svg"
        );
    }

    #[test]
    fn rr_models_open_with_fig4_the_others_with_fig7() {
        for (name, expected) in [
            ("rr-paper", FigureSet::Fig4),
            ("rr-conventional", FigureSet::Fig4),
            ("rtt-paper", FigureSet::Fig7),
            ("planar-3r", FigureSet::Fig7),
            ("puma560", FigureSet::Fig7),
            ("rrtr-basket", FigureSet::Fig7),
        ] {
            let chain = load_builtin(name).unwrap();
            assert_eq!(FigureSet::defaults(&chain), vec![expected], "{name}");
        }
    }

    #[test]
    fn quantities_pick_components_and_magnitudes() {
        let v = DVec3::new(3.0, -4.0, 12.0);
        assert_eq!(X.of(v), 3.0);
        assert_eq!(Y.of(v), -4.0);
        assert_eq!(Z.of(v), 12.0);
        assert_eq!(Quantity::position(Part::Magnitude).of(v), 13.0);
    }
}
