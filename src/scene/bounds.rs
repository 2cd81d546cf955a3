//! The box a chain moves in: where the camera looks and how far it zooms out.

use glam::DVec3;

use super::pose::Pose;
use crate::kinematics::{Chain, Trajectory};

/// An axis-aligned box in the base frame, metres. Empty until a point is added.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds {
    /// The smallest x, y, z.
    pub min: DVec3,
    /// The largest x, y, z.
    pub max: DVec3,
}

impl Default for Bounds {
    fn default() -> Self {
        Self::EMPTY
    }
}

impl Bounds {
    /// No points.
    pub const EMPTY: Self = Self {
        min: DVec3::splat(f64::INFINITY),
        max: DVec3::splat(f64::NEG_INFINITY),
    };

    /// Whether no finite point was added.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.min.x > self.max.x
    }

    /// Adds `p` (ignored unless finite).
    pub fn include(&mut self, p: DVec3) {
        if p.is_finite() {
            self.min = self.min.min(p);
            self.max = self.max.max(p);
        }
    }

    /// The middle of the box (the origin when empty).
    #[must_use]
    pub fn centre(&self) -> DVec3 {
        if self.is_empty() {
            DVec3::ZERO
        } else {
            0.5 * (self.min + self.max)
        }
    }

    /// Half the diagonal: every point of the box is this close to the centre. At least
    /// 1 mm, so that a scale can always be computed from it.
    #[must_use]
    pub fn radius(&self) -> f64 {
        if self.is_empty() {
            return 1.0;
        }
        (0.5 * (self.max - self.min).length()).max(1e-3)
    }

    /// A round spacing for a floor grid under the box: 1, 2 or 5 × 10^k metres, about a
    /// quarter of the [`radius`](Self::radius).
    #[must_use]
    pub fn grid_step(&self) -> f64 {
        let rough = self.radius() / 4.0;
        let power = 10f64.powf(rough.log10().floor());
        let m = rough / power;
        let nice = if m < 1.5 {
            1.0
        } else if m < 3.5 {
            2.0
        } else if m < 7.5 {
            5.0
        } else {
            10.0
        };
        nice * power
    }

    /// The box of a chain's motion: the base, M's trajectory and every frame origin and M
    /// at `poses` evenly spread instants of the chain's grid.
    #[must_use]
    pub fn of_motion(chain: &Chain, trajectory: &Trajectory, poses: usize) -> Self {
        let mut b = Self::EMPTY;
        b.include(DVec3::ZERO);
        for r in &trajectory.r {
            b.include(*r);
        }
        let grid = chain.grid();
        let n = grid.len();
        let poses = poses.clamp(1, n);
        for i in 0..poses {
            let k = if poses == 1 {
                0
            } else {
                i * (n - 1) / (poses - 1)
            };
            if let Ok(kin) = chain.evaluate(grid.time(k)) {
                let pose = Pose::from_kinematics(&kin);
                for f in &pose.frames {
                    b.include(f.origin);
                }
                b.include(pose.point);
            }
        }
        b
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use crate::model::load_builtin;

    #[test]
    fn the_box_of_the_paper_rr_holds_its_circle() {
        let chain = load_builtin("rr-paper").unwrap();
        let trajectory = chain.sample(&chain.grid()).unwrap();
        let b = Bounds::of_motion(&chain, &trajectory, 16);
        assert!(
            (b.max.x - 0.7).abs() < 1e-6 && (b.min.y + 0.7).abs() < 1e-6,
            "{b:?}"
        );
        assert!(b.centre().length() < 1e-3);
        assert!((b.radius() - 0.7 * 2f64.sqrt()).abs() < 1e-3);
    }

    #[test]
    fn floor_grids_have_round_steps() {
        let boxed = |r: f64| Bounds {
            min: DVec3::ZERO,
            max: DVec3::new(2.0 * r, 0.0, 0.0),
        };
        for (r, step) in [
            (0.7, 0.2),
            (1.0, 0.2),
            (3.0, 1.0),
            (0.05, 0.01),
            (20.0, 5.0),
        ] {
            let got = boxed(r).grid_step();
            assert!((got - step).abs() < 1e-12, "radius {r}: {got}");
        }
    }

    #[test]
    fn empty_and_bad_points_give_a_usable_box() {
        let mut b = Bounds::EMPTY;
        assert!(b.is_empty());
        assert_eq!(b.centre(), DVec3::ZERO);
        assert_eq!(b.radius(), 1.0);
        b.include(DVec3::new(f64::NAN, 0.0, 0.0));
        assert!(b.is_empty());
        b.include(DVec3::ONE);
        assert_eq!(b.centre(), DVec3::ONE);
        assert_eq!(b.radius(), 1e-3);
    }
}
