//! The player's clock: how the time moves while playing, what one step is, and how the
//! time is written into the "t [s]" field.
//!
//! Times are kept on the model's grid `t0:dt:t1` when written, so that the field shows
//! `3.456`, not `3.4560000000000004`.

/// The speeds offered, × real time.
pub const SPEEDS: [f64; 7] = [0.1, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0];

/// One step of the "step" buttons is one frame of an animation at this many frames per
/// second (at the chosen speed).
pub const STEP_FRAME_RATE: f64 = 30.0;

/// The longest time one animation frame may account for, seconds: a frame that comes late
/// (a busy or hidden tab) does not make the time jump.
pub const MAX_FRAME_GAP: f64 = 0.25;

/// Where the time is after `elapsed` seconds of playing at `speed` from `t` on the grid
/// `(t0, dt, t1)`, and whether playing goes on: at the end it stops at t1, or with
/// `looping` starts again from t0.
///
/// # Examples
/// ```
/// use chainlab::scene::playback::advance;
/// assert_eq!(advance(2.0, 0.1, 10.0, false, (1.0, 0.001, 30.0)), (3.0, true));
/// assert_eq!(advance(29.5, 0.1, 10.0, false, (1.0, 0.001, 30.0)), (30.0, false));
/// let (t, playing) = advance(29.5, 0.1, 10.0, true, (1.0, 0.001, 30.0));
/// assert!((t - 1.5).abs() < 1e-9 && playing);
/// ```
#[must_use]
pub fn advance(
    t: f64,
    elapsed: f64,
    speed: f64,
    looping: bool,
    (t0, _, t1): (f64, f64, f64),
) -> (f64, bool) {
    let span = t1 - t0;
    if !(span.is_finite() && span > 0.0) {
        return (t0, false);
    }
    let t = if t.is_finite() { t.clamp(t0, t1) } else { t0 };
    let elapsed = if elapsed.is_finite() {
        elapsed.clamp(0.0, MAX_FRAME_GAP)
    } else {
        0.0
    };
    let speed = if speed.is_finite() {
        speed.clamp(0.0, 1e3)
    } else {
        1.0
    };
    let next = t + elapsed * speed;
    if next <= t1 {
        (next, true)
    } else if looping {
        (t0 + (next - t0).rem_euclid(span), true)
    } else {
        (t1, false)
    }
}

/// Where playing starts from `t`: t itself, or t0 when t is already at the end.
#[must_use]
pub fn start(t: f64, (t0, dt, t1): (f64, f64, f64)) -> f64 {
    if !t.is_finite() || t >= t1 - 0.5 * dt {
        t0
    } else {
        t
    }
}

/// The time `frames` steps (negative: back) from `t` at `speed`: each step is
/// 1/[`STEP_FRAME_RATE`] s of animation, at least one sample of the grid; the result is
/// on the grid and inside it.
///
/// # Examples
/// ```
/// use chainlab::scene::playback::step;
/// let grid = (1.0, 0.001, 30.0);
/// assert_eq!(step(2.0, 1, 3.0, grid), 2.1);
/// assert_eq!(step(2.0, -1, 0.01, grid), 1.999);
/// assert_eq!(step(1.0, -1, 1.0, grid), 1.0);
/// ```
#[must_use]
pub fn step(t: f64, frames: i32, speed: f64, grid: (f64, f64, f64)) -> f64 {
    let (t0, dt, t1) = grid;
    let speed = if speed.is_finite() && speed > 0.0 {
        speed
    } else {
        1.0
    };
    let samples = (speed / STEP_FRAME_RATE / dt).round().max(1.0);
    let t = if t.is_finite() { t } else { t0 };
    snap(t + f64::from(frames) * samples * dt, grid).clamp(t0, t1)
}

/// The time of the grid sample nearest to `t` (inside the grid).
#[must_use]
pub fn snap(t: f64, (t0, dt, t1): (f64, f64, f64)) -> f64 {
    if !(t.is_finite() && dt.is_finite() && dt > 0.0) {
        return t0;
    }
    let k = ((t.clamp(t0, t1) - t0) / dt).round();
    (t0 + k * dt).clamp(t0, t1)
}

/// The number of decimals a grid's times need: those of t0 and dt (at most 9).
fn decimals((t0, dt, _): (f64, f64, f64)) -> usize {
    let count = |x: f64| {
        let s = format!("{x}");
        s.split_once('.').map_or(0, |(_, f)| f.len())
    };
    count(t0).max(count(dt)).min(9)
}

/// `t` snapped to the grid and written with the grid's decimals, trailing zeros dropped:
/// `3.456`, `10`, `2.5`.
///
/// # Examples
/// ```
/// use chainlab::scene::playback::time_text;
/// assert_eq!(time_text(3.4560000000000004, (1.0, 0.001, 30.0)), "3.456");
/// assert_eq!(time_text(10.0, (1.0, 0.001, 30.0)), "10");
/// ```
#[must_use]
pub fn time_text(t: f64, grid: (f64, f64, f64)) -> String {
    let t = snap(t, grid);
    let d = decimals(grid);
    let s = format!("{t:.d$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    if s == "-0" {
        "0".into()
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const PAPER: (f64, f64, f64) = (1.0, 0.001, 30.0);

    #[test]
    fn playing_moves_at_the_speed_and_stops_or_loops_at_the_end() {
        for speed in SPEEDS {
            let (t, on) = advance(5.0, 0.1, speed, false, PAPER);
            assert!((t - (5.0 + 0.1 * speed)).abs() < 1e-12 && on);
        }
        assert_eq!(advance(29.99, 0.1, 1.0, false, PAPER), (30.0, false));
        let (t, on) = advance(29.99, 0.1, 1.0, true, PAPER);
        assert!((t - 1.09).abs() < 1e-9 && on, "{t}");
        // A late frame does not jump; bad input does not panic.
        assert_eq!(
            advance(5.0, 100.0, 1.0, false, PAPER).0,
            5.0 + MAX_FRAME_GAP
        );
        assert_eq!(advance(5.0, f64::NAN, 1.0, false, PAPER), (5.0, true));
        assert_eq!(advance(f64::NAN, 0.1, 1.0, false, PAPER).0, 1.1);
        assert_eq!(advance(2.0, 0.1, 1.0, true, (2.0, 1.0, 2.0)), (2.0, false));
        assert_eq!(start(30.0, PAPER), 1.0);
        assert_eq!(start(12.0, PAPER), 12.0);
    }

    #[test]
    fn steps_are_frames_on_the_grid() {
        assert_eq!(step(2.0, 1, 1.0, PAPER), 2.033);
        assert_eq!(step(2.0, 3, 1.0, PAPER), 2.099);
        assert_eq!(step(2.0, 1, 10.0, PAPER), 2.333);
        assert_eq!(step(29.99, 1, 10.0, PAPER), 30.0);
        assert_eq!(step(2.0, 1, f64::NAN, PAPER), 2.033);
        assert_eq!(step(0.0, 1, 1.0, (0.0, 0.01, 10.0)), 0.03);
        assert_eq!(time_text(step(3.456, -1, 0.1, PAPER), PAPER), "3.453");
    }

    #[test]
    fn times_are_written_on_the_grid() {
        assert_eq!(time_text(1.0 + 2456.0 * 0.001, PAPER), "3.456");
        assert_eq!(time_text(30.0000001, PAPER), "30");
        assert_eq!(time_text(0.123456, (0.0, 0.01, 10.0)), "0.12");
        assert_eq!(time_text(f64::NAN, (0.0, 0.01, 10.0)), "0");
        assert_eq!(time_text(2.5, (0.5, 1.0, 9.5)), "2.5");
        for k in 0..29_001 {
            let t = 1.0 + f64::from(k) * 0.001;
            let text = time_text(t, PAPER);
            let back: f64 = text.parse().unwrap_or(f64::NAN);
            assert!((back - t).abs() < 1e-9, "{t} → {text}");
        }
    }
}
