//! An orbiting camera with an orthographic projection, z up.
//!
//! The camera looks at `target` from the direction `e` given by its azimuth (yaw, about z
//! from x) and elevation (pitch, above the x-y plane):
//! e = (cos pitch cos yaw, cos pitch sin yaw, sin pitch). The screen's right is
//! r = (−sin yaw, cos yaw, 0) and its up u = e × r, so (r, u, e) is orthonormal and
//! right-handed at every angle, the top view included.

use std::f64::consts::FRAC_PI_2;

use glam::{DVec2, DVec3};

use super::bounds::Bounds;
use crate::i18n::Catalogue;

/// The views a button sets.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StandardView {
    /// MATLAB's default 3D view (`view(3)`: azimuth −37.5°, elevation 30°).
    Perspective,
    /// From above: x to the right, y up (the x-y plane).
    Top,
    /// From the front (−y): x to the right, z up (the x-z plane).
    Front,
    /// From the side (+x): y to the right, z up (the y-z plane).
    Side,
}

impl StandardView {
    /// Every view, in the order of the buttons.
    pub const ALL: [Self; 4] = [Self::Perspective, Self::Top, Self::Front, Self::Side];

    /// The button's words in the language of `cat` (`Top (x-y)` in English).
    #[must_use]
    pub fn name_in(self, cat: &'static Catalogue) -> &'static str {
        match self {
            Self::Perspective => cat.text("figures.view.perspective"),
            Self::Top => cat.text("figures.view.top"),
            Self::Front => cat.text("figures.view.front"),
            Self::Side => cat.text("figures.view.side"),
        }
    }

    /// A short identifier: `3d`, `top`, `front`, `side`.
    #[must_use]
    pub fn id(self) -> &'static str {
        match self {
            Self::Perspective => "3d",
            Self::Top => "top",
            Self::Front => "front",
            Self::Side => "side",
        }
    }

    /// (yaw, pitch) of the view, radians.
    #[must_use]
    pub fn angles(self) -> (f64, f64) {
        match self {
            // MATLAB's azimuth is measured from −y: yaw = azimuth − 90°.
            Self::Perspective => ((-37.5f64 - 90.0).to_radians(), 30f64.to_radians()),
            Self::Top => (-FRAC_PI_2, FRAC_PI_2),
            Self::Front => (-FRAC_PI_2, 0.0),
            Self::Side => (0.0, 0.0),
        }
    }
}

/// The screen's axes in the base frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ViewBasis {
    /// To the right on the screen.
    pub right: DVec3,
    /// Up on the screen.
    pub up: DVec3,
    /// Out of the screen, towards the viewer.
    pub toward: DVec3,
}

/// Where the camera is: what it looks at, from which direction, how close.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    /// The point at the centre of the view, metres.
    pub target: DVec3,
    /// Azimuth of the viewing direction about z, from x, radians.
    pub yaw: f64,
    /// Elevation above the x-y plane, radians, in −π/2..=π/2.
    pub pitch: f64,
    /// Magnification: 1 fits the motion's box into the view.
    pub zoom: f64,
}

impl Camera {
    /// The least magnification.
    pub const MIN_ZOOM: f64 = 0.2;
    /// The greatest magnification.
    pub const MAX_ZOOM: f64 = 40.0;
    /// Radians turned per pixel dragged.
    pub const ORBIT_PER_PIXEL: f64 = 0.01;

    /// The `view` of the box `bounds`, fitted.
    #[must_use]
    pub fn new(view: StandardView, bounds: &Bounds) -> Self {
        let (yaw, pitch) = view.angles();
        Self {
            target: bounds.centre(),
            yaw,
            pitch,
            zoom: 1.0,
        }
    }

    /// Turns to a standard view, keeping the target and the zoom.
    pub fn set_view(&mut self, view: StandardView) {
        (self.yaw, self.pitch) = view.angles();
    }

    /// The screen's axes.
    #[must_use]
    pub fn basis(&self) -> ViewBasis {
        let (sy, cy) = self.yaw.sin_cos();
        let (sp, cp) = self.pitch.sin_cos();
        let toward = DVec3::new(cp * cy, cp * sy, sp);
        let right = DVec3::new(-sy, cy, 0.0);
        ViewBasis {
            right,
            up: toward.cross(right),
            toward,
        }
    }

    /// Turns the camera as a drag of (dx, dy) pixels does: right turns the scene left
    /// to right (the camera the other way), down looks from higher up. The elevation stops
    /// at straight above and straight below. Non-finite input is ignored.
    pub fn orbit(&mut self, dx: f64, dy: f64) {
        if !(dx.is_finite() && dy.is_finite()) {
            return;
        }
        self.yaw = (self.yaw - dx * Self::ORBIT_PER_PIXEL).rem_euclid(std::f64::consts::TAU);
        self.pitch = (self.pitch + dy * Self::ORBIT_PER_PIXEL).clamp(-FRAC_PI_2, FRAC_PI_2);
    }

    /// Magnifies by `factor` (> 1 closer), within [`MIN_ZOOM`](Self::MIN_ZOOM) and
    /// [`MAX_ZOOM`](Self::MAX_ZOOM). Non-finite or non-positive factors are ignored.
    pub fn zoom_by(&mut self, factor: f64) {
        if factor.is_finite() && factor > 0.0 {
            self.zoom = (self.zoom * factor).clamp(Self::MIN_ZOOM, Self::MAX_ZOOM);
        }
    }
}

/// The camera applied to a viewport: base-frame points to screen pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Projection {
    basis: ViewBasis,
    target: DVec3,
    centre: DVec2,
    scale: f64,
}

impl Projection {
    /// The projection of `camera` onto a viewport of `size` pixels (width, height) in
    /// which, at zoom 1, a sphere of `radius` metres around the target fills 90 % of the
    /// shorter side.
    #[must_use]
    pub fn new(camera: &Camera, size: (f64, f64), radius: f64) -> Self {
        let (w, h) = size;
        let radius = if radius.is_finite() && radius > 0.0 {
            radius
        } else {
            1.0
        };
        let short = w.min(h).max(1.0);
        Self {
            basis: camera.basis(),
            target: camera.target,
            centre: DVec2::new(0.5 * w, 0.5 * h),
            scale: camera.zoom * 0.45 * short / radius,
        }
    }

    /// Pixels per metre.
    #[must_use]
    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// The pixel `p` is drawn at (x right, y down).
    #[must_use]
    pub fn project(&self, p: DVec3) -> DVec2 {
        let d = p - self.target;
        DVec2::new(
            self.centre.x + self.scale * d.dot(self.basis.right),
            self.centre.y - self.scale * d.dot(self.basis.up),
        )
    }

    /// How far `p` is in front of the target, towards the viewer (for drawing the far
    /// things first), metres.
    #[must_use]
    pub fn depth(&self, p: DVec3) -> f64 {
        (p - self.target).dot(self.basis.toward)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn angles() -> impl Iterator<Item = (f64, f64)> {
        (-8..=8).flat_map(|i| {
            (-4..=4).map(move |j| (0.4 * f64::from(i), FRAC_PI_2 * f64::from(j) / 4.0))
        })
    }

    #[test]
    fn the_view_basis_is_orthonormal_and_right_handed_everywhere() {
        for (yaw, pitch) in angles() {
            let b = Camera {
                target: DVec3::ZERO,
                yaw,
                pitch,
                zoom: 1.0,
            }
            .basis();
            for v in [b.right, b.up, b.toward] {
                assert!((v.length() - 1.0).abs() < 1e-12, "{yaw} {pitch}");
            }
            assert!(b.right.dot(b.up).abs() < 1e-12);
            assert!(b.up.dot(b.toward).abs() < 1e-12);
            assert!(b.toward.dot(b.right).abs() < 1e-12);
            assert!(
                b.right.cross(b.up).abs_diff_eq(b.toward, 1e-12),
                "{yaw} {pitch}"
            );
            if pitch.abs() < FRAC_PI_2 - 1e-9 {
                assert!(b.up.z > 0.0, "z is up on the screen");
            }
        }
    }

    #[test]
    fn a_point_on_the_view_axis_projects_to_the_centre() {
        let target = DVec3::new(0.3, -1.2, 0.5);
        for (yaw, pitch) in angles() {
            let camera = Camera {
                target,
                yaw,
                pitch,
                zoom: 2.5,
            };
            let p = Projection::new(&camera, (640.0, 480.0), 0.8);
            for along in [-3.0, 0.0, 0.7, 10.0] {
                let s = p.project(target + along * camera.basis().toward);
                assert!(
                    s.abs_diff_eq(DVec2::new(320.0, 240.0), 1e-9),
                    "{yaw} {pitch}: {s}"
                );
            }
            assert!(p.depth(target + camera.basis().toward) > 0.0);
        }
    }

    #[test]
    fn standard_views_show_the_planes_they_name() {
        let at = |view: StandardView, v: DVec3| {
            let camera = Camera {
                target: DVec3::ZERO,
                yaw: 0.0,
                pitch: 0.0,
                zoom: 1.0,
            };
            let mut camera = camera;
            camera.set_view(view);
            // 100 px per metre
            let p = Projection::new(&camera, (200.0, 200.0), 0.9);
            p.project(v) - DVec2::new(100.0, 100.0)
        };
        let close = |a: DVec2, b: (f64, f64)| a.abs_diff_eq(DVec2::new(b.0, b.1), 1e-9);
        // Top: x right, y up (screen y down), z towards the viewer.
        assert!(close(at(StandardView::Top, DVec3::X), (100.0, 0.0)));
        assert!(close(at(StandardView::Top, DVec3::Y), (0.0, -100.0)));
        assert!(close(at(StandardView::Top, DVec3::Z), (0.0, 0.0)));
        // Front: x right, z up.
        assert!(close(at(StandardView::Front, DVec3::X), (100.0, 0.0)));
        assert!(close(at(StandardView::Front, DVec3::Z), (0.0, -100.0)));
        assert!(close(at(StandardView::Front, DVec3::Y), (0.0, 0.0)));
        // Side: y right, z up.
        assert!(close(at(StandardView::Side, DVec3::Y), (100.0, 0.0)));
        assert!(close(at(StandardView::Side, DVec3::Z), (0.0, -100.0)));
        assert!(close(at(StandardView::Side, DVec3::X), (0.0, 0.0)));
        // MATLAB's view(3): the eye is on the side of −x and −y, above; x runs away to the
        // upper right, y to the upper left, z straight up.
        let x = at(StandardView::Perspective, DVec3::X);
        let y = at(StandardView::Perspective, DVec3::Y);
        let z = at(StandardView::Perspective, DVec3::Z);
        assert!(x.x > 0.0 && x.y < 0.0 && y.x < 0.0 && y.y < 0.0, "{x} {y}");
        assert!(z.x.abs() < 1e-9 && z.y < 0.0, "{z}");
    }

    #[test]
    fn orbiting_stops_at_the_poles_and_zoom_stays_in_range() {
        let mut c = Camera::new(StandardView::Front, &Bounds::EMPTY);
        c.orbit(0.0, 1e6);
        assert_eq!(c.pitch, FRAC_PI_2);
        c.orbit(0.0, -1e6);
        assert_eq!(c.pitch, -FRAC_PI_2);
        c.orbit(f64::NAN, 1.0);
        assert_eq!(c.pitch, -FRAC_PI_2);
        let yaw = c.yaw;
        c.orbit(100.0, 0.0);
        assert!((c.yaw - (yaw - 1.0).rem_euclid(std::f64::consts::TAU)).abs() < 1e-12);
        c.zoom_by(1e9);
        assert_eq!(c.zoom, Camera::MAX_ZOOM);
        c.zoom_by(1e-9);
        assert_eq!(c.zoom, Camera::MIN_ZOOM);
        c.zoom_by(-2.0);
        c.zoom_by(f64::INFINITY);
        assert_eq!(c.zoom, Camera::MIN_ZOOM);
    }

    #[test]
    fn zoom_one_fits_the_radius_into_the_shorter_side() {
        let c = Camera::new(StandardView::Front, &Bounds::EMPTY);
        let p = Projection::new(&c, (800.0, 400.0), 2.0);
        assert!((p.scale() - 0.45 * 400.0 / 2.0).abs() < 1e-12);
        let bad = Projection::new(&c, (0.0, f64::NAN), f64::NAN);
        assert!(bad.scale().is_finite() && bad.scale() > 0.0);
    }
}
