//! The frames' axis labels in the 3D view laid out so that none covers another: labels of
//! one axis at (nearly) one place are merged (`z3,4` for two frames on one origin), the
//! others moved a little or, where there is no room, left out.

use glam::DVec2;

/// An axis label: which axis (0 x, 1 y, 2 z), the frames' names, and where its centre is.
#[derive(Debug, Clone, PartialEq)]
pub struct AxisLabel {
    /// 0 for x, 1 for y, 2 for z.
    pub axis: usize,
    /// The members whose frame it labels (`1`, `2`, …).
    pub names: Vec<String>,
    /// Its centre, in pixels.
    pub at: DVec2,
}

impl AxisLabel {
    /// The text drawn: the axis letter and the members' names, `x1` or `z3,4`.
    #[must_use]
    pub fn text(&self) -> String {
        let letter = ["x", "y", "z"].get(self.axis).copied().unwrap_or("?");
        format!("{letter}{}", self.names.join(","))
    }

    /// Its box (left, top, right, bottom) for text `char_width` pixels a character and
    /// `height` high, centred on `at`.
    fn bounds(&self, char_width: f64, height: f64) -> [f64; 4] {
        #[allow(clippy::cast_precision_loss)] // ok: a few characters
        let half = 0.5 * char_width * self.text().chars().count() as f64 + 1.0;
        let h = 0.5 * height + 1.0;
        [
            self.at.x - half,
            self.at.y - h,
            self.at.x + half,
            self.at.y + h,
        ]
    }
}

/// Labels closer than this (pixels) of one axis are one label.
const SAME_PLACE: f64 = 6.0;

fn overlap(a: [f64; 4], b: [f64; 4]) -> bool {
    a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3]
}

/// `labels` merged and placed so that no two boxes overlap (text `char_width` pixels a
/// character, `height` high; `keep_clear`: boxes to stay off, such as M's label). In the
/// order given, each label is put where it is, else nudged up, down, right or left by a
/// line; a label with no free place is left out.
#[must_use]
pub fn declutter(
    labels: Vec<AxisLabel>,
    char_width: f64,
    height: f64,
    keep_clear: &[[f64; 4]],
) -> Vec<AxisLabel> {
    let mut merged: Vec<AxisLabel> = Vec::new();
    for label in labels {
        match merged
            .iter_mut()
            .find(|m| m.axis == label.axis && m.at.distance(label.at) < SAME_PLACE)
        {
            Some(m) => m.names.extend(label.names),
            None => merged.push(label),
        }
    }
    let step = height + 2.0;
    let nudges = [
        DVec2::ZERO,
        DVec2::new(0.0, -step),
        DVec2::new(0.0, step),
        DVec2::new(2.0 * step, 0.0),
        DVec2::new(-2.0 * step, 0.0),
    ];
    let mut placed: Vec<AxisLabel> = Vec::new();
    let mut taken: Vec<[f64; 4]> = keep_clear.to_vec();
    for label in merged {
        let free = nudges.iter().find_map(|d| {
            let moved = AxisLabel {
                at: label.at + *d,
                ..label.clone()
            };
            let b = moved.bounds(char_width, height);
            (!taken.iter().any(|t| overlap(*t, b))).then_some((moved, b))
        });
        if let Some((moved, b)) = free {
            taken.push(b);
            placed.push(moved);
        }
    }
    placed
}

#[cfg(test)]
mod tests {
    use super::*;

    fn label(axis: usize, name: &str, x: f64, y: f64) -> AxisLabel {
        AxisLabel {
            axis,
            names: vec![name.to_string()],
            at: DVec2::new(x, y),
        }
    }

    #[test]
    fn labels_on_one_place_are_merged_and_none_overlaps() {
        let labels = vec![
            label(2, "3", 100.0, 100.0),
            label(2, "4", 101.0, 100.0),
            label(0, "4", 104.0, 102.0),
            label(0, "5", 300.0, 50.0),
        ];
        let out = declutter(labels, 7.0, 12.0, &[]);
        let texts: Vec<String> = out.iter().map(AxisLabel::text).collect();
        assert_eq!(texts, ["z3,4", "x4", "x5"]);
        for (i, a) in out.iter().enumerate() {
            for b in &out[i + 1..] {
                assert!(
                    !overlap(a.bounds(7.0, 12.0), b.bounds(7.0, 12.0)),
                    "{a:?} {b:?}"
                );
            }
        }
        // x4 was nudged off z3,4; x5 stayed where it was.
        assert_ne!(out[1].at, DVec2::new(104.0, 102.0));
        assert_eq!(out[2].at, DVec2::new(300.0, 50.0));
    }

    #[test]
    fn a_label_with_no_room_is_left_out() {
        let clear = [[0.0, 0.0, 1000.0, 1000.0]];
        assert!(declutter(vec![label(1, "1", 50.0, 50.0)], 7.0, 12.0, &clear).is_empty());
    }
}
