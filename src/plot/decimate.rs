//! Fewer points, the same picture: a curve of 29,001 samples drawn into a few hundred
//! pixel columns needs only the samples that change what is drawn.
//!
//! - [`min_max_per_column`] for a series against time (x increasing): in each pixel
//!   column it keeps the sample with the smallest and the one with the largest value, in
//!   their order, plus the first and last samples, so every extreme stays visible.
//! - [`dedupe_pixels`] for a parametric curve (y against x, or a projected 3D curve): it
//!   drops each point that falls in the same pixel as the last point kept.
//!
//! Samples that are not finite are skipped.

/// The points of the series `(x(k), y(k))`, `k < n`, that a chart `columns` pixels wide
/// over `x_range` needs: per pixel column the minimum and the maximum of y (in the order
/// they occur), and the first and the last finite sample. Never more than 2 points per
/// column plus the 2 endpoints. x is expected to increase with k (time); a sample outside
/// `x_range` counts in the nearest column.
///
/// # Examples
/// ```
/// use chainlab::plot::min_max_per_column;
/// let t: Vec<f64> = (0..=1000).map(|k| k as f64 / 1000.0).collect();
/// let y: Vec<f64> = t.iter().map(|t| (20.0 * t).sin()).collect();
/// let kept = min_max_per_column(t.len(), |k| t[k], |k| y[k], (0.0, 1.0), 100);
/// assert!(kept.len() <= 2 * 100 + 2);
/// ```
#[must_use]
pub fn min_max_per_column(
    n: usize,
    x: impl Fn(usize) -> f64,
    y: impl Fn(usize) -> f64,
    x_range: (f64, f64),
    columns: u32,
) -> Vec<(f64, f64)> {
    let columns = Columns::new(x_range, columns);
    let column_of = |x: f64| columns.of(x);

    let mut kept: Vec<usize> = Vec::new();
    let push = |kept: &mut Vec<usize>, k: usize| {
        if kept.last() != Some(&k) {
            kept.push(k);
        }
    };
    // The column and its extremes so far: (column, (k, y) of the minimum, of the maximum).
    let mut current: Option<(u32, Sample, Sample)> = None;
    let flush = |kept: &mut Vec<usize>, c: Option<(u32, Sample, Sample)>| {
        if let Some((_, (a, _), (b, _))) = c {
            push(kept, a.min(b));
            push(kept, a.max(b));
        }
    };
    let mut last = None;
    for k in 0..n {
        let (xk, yk) = (x(k), y(k));
        if !(xk.is_finite() && yk.is_finite()) {
            continue;
        }
        if last.is_none() {
            push(&mut kept, k);
        }
        last = Some(k);
        let col = column_of(xk);
        match &mut current {
            Some((c, min, max)) if *c == col => {
                if yk < min.1 {
                    *min = (k, yk);
                }
                if yk > max.1 {
                    *max = (k, yk);
                }
            }
            _ => {
                flush(&mut kept, current);
                current = Some((col, (k, yk), (k, yk)));
            }
        }
    }
    flush(&mut kept, current);
    if let Some(k) = last {
        push(&mut kept, k);
    }
    kept.into_iter().map(|k| (x(k), y(k))).collect()
}

/// [`min_max_per_column`] of `P` series against the same `x` at once: one pass over the
/// samples (the column of each sample found once) instead of `P`, the same points for
/// each series as `min_max_per_column` gives it alone.
///
/// # Examples
/// ```
/// use chainlab::plot::{min_max_per_column, min_max_per_column_parts};
/// let t: Vec<f64> = (0..=1000).map(|k| k as f64 / 1000.0).collect();
/// let [s, c] = min_max_per_column_parts(t.len(), |k| t[k], |k| [t[k].sin(), t[k].cos()], (0.0, 1.0), 50);
/// assert_eq!(c, min_max_per_column(t.len(), |k| t[k], |k| t[k].cos(), (0.0, 1.0), 50));
/// # let _ = s;
/// ```
#[must_use]
pub fn min_max_per_column_parts<const P: usize>(
    n: usize,
    x: impl Fn(usize) -> f64,
    y: impl Fn(usize) -> [f64; P],
    x_range: (f64, f64),
    columns: u32,
) -> [Vec<(f64, f64)>; P] {
    /// One series: the samples kept, its column and extremes so far, its last finite
    /// sample.
    struct Series {
        kept: Vec<usize>,
        current: Option<(u32, Sample, Sample)>,
        last: Option<usize>,
    }
    let push = |kept: &mut Vec<usize>, k: usize| {
        if kept.last() != Some(&k) {
            kept.push(k);
        }
    };
    let flush = |kept: &mut Vec<usize>, c: Option<(u32, Sample, Sample)>| {
        if let Some((_, (a, _), (b, _))) = c {
            push(kept, a.min(b));
            push(kept, a.max(b));
        }
    };
    let columns = Columns::new(x_range, columns);
    let mut series: [Series; P] = std::array::from_fn(|_| Series {
        kept: Vec::new(),
        current: None,
        last: None,
    });
    for k in 0..n {
        let xk = x(k);
        if !xk.is_finite() {
            continue;
        }
        let col = columns.of(xk);
        for (s, yk) in series.iter_mut().zip(y(k)) {
            if !yk.is_finite() {
                continue;
            }
            if s.last.is_none() {
                push(&mut s.kept, k);
            }
            s.last = Some(k);
            match &mut s.current {
                Some((c, min, max)) if *c == col => {
                    if yk < min.1 {
                        *min = (k, yk);
                    }
                    if yk > max.1 {
                        *max = (k, yk);
                    }
                }
                _ => {
                    flush(&mut s.kept, s.current);
                    s.current = Some((col, (k, yk), (k, yk)));
                }
            }
        }
    }
    let mut part = 0;
    series.map(|mut s| {
        flush(&mut s.kept, s.current);
        if let Some(k) = s.last {
            push(&mut s.kept, k);
        }
        let p = part;
        part += 1;
        s.kept.into_iter().map(|k| (x(k), y(k)[p])).collect()
    })
}

/// [`min_max_per_column_parts`] of x, y, z and the length of the vectors `list` against
/// the times `t` (a list shorter than the times reads as zeros past its end): the same
/// points, by a loop over the slices that takes a pixel column's run of samples at a
/// time. A trajectory's samples are finite (sampling stops at the first that is not);
/// if any is not, the general [`min_max_per_column_parts`] gives the points.
///
/// # Examples
/// ```
/// use chainlab::plot::{min_max_per_column_parts, min_max_per_column_vectors};
/// use glam::DVec3;
/// let t: Vec<f64> = (0..=1000).map(|k| k as f64 / 1000.0).collect();
/// let r: Vec<DVec3> = t.iter().map(|&t| DVec3::new(t.sin(), t.cos(), 0.0)).collect();
/// let value = |k: usize| { let v = r[k]; [v.x, v.y, v.z, v.length()] };
/// assert_eq!(
///     min_max_per_column_vectors(&t, &r, (0.0, 1.0), 50),
///     min_max_per_column_parts(t.len(), |k| t[k], value, (0.0, 1.0), 50),
/// );
/// ```
#[must_use]
pub fn min_max_per_column_vectors(
    t: &[f64],
    list: &[glam::DVec3],
    x_range: (f64, f64),
    columns: u32,
) -> [Vec<(f64, f64)>; 4] {
    let general = || {
        min_max_per_column_parts(
            t.len(),
            |k| t[k],
            |k| {
                let v = list.get(k).copied().unwrap_or_default();
                [v.x, v.y, v.z, v.length()]
            },
            x_range,
            columns,
        )
    };
    let n = t.len();
    if n == 0 || list.len() < n {
        return general();
    }
    let (t, list) = (&t[..n], &list[..n]);
    #[inline(always)]
    fn parts(v: glam::DVec3) -> [f64; 4] {
        [v.x, v.y, v.z, v.length()]
    }
    let finite = |x: f64, v: &[f64; 4]| {
        x.is_finite()
            && v[0].is_finite()
            && v[1].is_finite()
            && v[2].is_finite()
            && v[3].is_finite()
    };
    let grid = Columns::new(x_range, columns);
    let capacity = 2 * grid.count as usize + 2;
    let mut kept: [Vec<usize>; 4] = std::array::from_fn(|_| Vec::with_capacity(capacity));
    for kept in &mut kept {
        kept.push(0);
    }
    let mut k = 0;
    while k < n {
        let first = parts(list[k]);
        if !finite(t[k], &first) {
            return general();
        }
        let column = grid.of(t[k]);
        let (mut lo, mut hi) = (first, first);
        let (mut at_lo, mut at_hi) = ([k; 4], [k; 4]);
        k += 1;
        while k < n {
            let x = t[k];
            let v = parts(list[k]);
            if !finite(x, &v) {
                return general();
            }
            if grid.of(x) != column {
                break;
            }
            for p in 0..4 {
                if v[p] < lo[p] {
                    lo[p] = v[p];
                    at_lo[p] = k;
                }
                if v[p] > hi[p] {
                    hi[p] = v[p];
                    at_hi[p] = k;
                }
            }
            k += 1;
        }
        for (p, kept) in kept.iter_mut().enumerate() {
            for j in [at_lo[p].min(at_hi[p]), at_lo[p].max(at_hi[p])] {
                if kept.last() != Some(&j) {
                    kept.push(j);
                }
            }
        }
    }
    let mut part = 0;
    kept.map(|kept| {
        let p = part;
        part += 1;
        let mut points = Vec::with_capacity(kept.len() + 1);
        points.extend(kept.iter().map(|&j| (t[j], parts(list[j])[p])));
        if kept.last() != Some(&(n - 1)) {
            points.push((t[n - 1], parts(list[n - 1])[p]));
        }
        points
    })
}

/// A sample's index and value.
type Sample = (usize, f64);

/// Pixel columns over an x range: which column a value falls in.
#[derive(Debug, Clone, Copy)]
struct Columns {
    lo: f64,
    scale: f64,
    count: u32,
}

impl Columns {
    fn new((lo, hi): (f64, f64), count: u32) -> Self {
        let count = count.max(1);
        let width = hi - lo;
        let scale = if width.is_finite() && width > 0.0 {
            f64::from(count) / width
        } else {
            0.0
        };
        Self { lo, scale, count }
    }

    /// The column of `x`: 0 for NaN or left of the range, the last for right of it.
    #[inline(always)]
    fn of(self, x: f64) -> u32 {
        let c = ((x - self.lo) * self.scale).floor();
        if c.is_nan() || c < 0.0 {
            0
        } else if c >= f64::from(self.count) {
            self.count - 1
        } else {
            #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // ok: 0 ≤ c < count
            let c = c as u32;
            c
        }
    }
}

/// The points `point(k)`, `k < n`, without those that fall in the same pixel as the last
/// point kept; the last point is always kept. `to_pixel` gives a point's pixel, or `None`
/// for a point that cannot be drawn (it is skipped).
///
/// # Examples
/// ```
/// use chainlab::plot::dedupe_pixels;
/// let xs = [0.0_f64, 0.1, 0.2, 1.0, 1.4, 2.0];
/// let kept = dedupe_pixels(xs.len(), |k| xs[k], |x: &f64| Some((x.floor() as i32, 0)));
/// assert_eq!(kept, vec![0.0, 1.0, 2.0]);
/// ```
#[must_use]
pub fn dedupe_pixels<P: Copy>(
    n: usize,
    point: impl Fn(usize) -> P,
    to_pixel: impl Fn(&P) -> Option<(i32, i32)>,
) -> Vec<P> {
    thin_by(n, point, to_pixel, |last, pixel| last == pixel)
}

/// Like [`dedupe_pixels`] with a coarser test: a point is kept only when it is at least
/// `min_distance` pixels from the last point kept (the last point is always kept). For
/// curves whose pixels jitter by one, such as plotters' 3D projection, which rounds to
/// whole pixels before it projects.
#[must_use]
pub fn thin_by_distance<P: Copy>(
    n: usize,
    point: impl Fn(usize) -> P,
    to_pixel: impl Fn(&P) -> Option<(i32, i32)>,
    min_distance: f64,
) -> Vec<P> {
    // Squared: whole pixels square exactly (no `hypot` per sample).
    thin_by(n, point, to_pixel, |(x, y), pixel| {
        let (dx, dy) = (f64::from(pixel.0 - x), f64::from(pixel.1 - y));
        min_distance > 0.0 && dx * dx + dy * dy < min_distance * min_distance
    })
}

/// The points `point(k)`, `k < n`, without those whose pixel is `near` the last kept
/// point's pixel (`near(last, pixel)`); the last point is always kept, and a point whose
/// `to_pixel` is `None` is skipped.
fn thin_by<P: Copy>(
    n: usize,
    point: impl Fn(usize) -> P,
    to_pixel: impl Fn(&P) -> Option<(i32, i32)>,
    near: impl Fn((i32, i32), (i32, i32)) -> bool,
) -> Vec<P> {
    let mut kept = Vec::new();
    let mut last: Option<(i32, i32)> = None;
    let mut pending = None;
    for k in 0..n {
        let p = point(k);
        let Some(pixel) = to_pixel(&p) else {
            continue;
        };
        if last.is_some_and(|last| near(last, pixel)) {
            pending = Some(p);
        } else {
            kept.push(p);
            last = Some(pixel);
            pending = None;
        }
    }
    if let Some(p) = pending {
        kept.push(p);
    }
    kept
}

/// The points whose pixel no earlier point has, in their order: for a cloud of points
/// in no particular order (a workspace), one point per pixel of the rectangle `rect`
/// (left, top, right, bottom; right and bottom exclusive). Points outside it, or whose
/// `to_pixel` is `None`, are skipped. Never more points than the rectangle has pixels.
///
/// # Examples
/// ```
/// use chainlab::plot::unique_pixels;
/// let cloud = [(0.2, 0.2), (5.5, 1.0), (0.7, 0.9), (20.0, 0.0)];
/// let kept = unique_pixels(cloud, |p: &(f64, f64)| Some((p.0 as i32, p.1 as i32)), [0, 0, 10, 10]);
/// assert_eq!(kept, vec![(0.2, 0.2), (5.5, 1.0)]);
/// ```
#[must_use]
pub fn unique_pixels<P: Copy>(
    points: impl IntoIterator<Item = P>,
    to_pixel: impl Fn(&P) -> Option<(i32, i32)>,
    [left, top, right, bottom]: [i32; 4],
) -> Vec<P> {
    let width = usize::try_from(right - left).unwrap_or(0);
    let height = usize::try_from(bottom - top).unwrap_or(0);
    let mut seen = vec![false; width * height];
    let mut kept = Vec::new();
    for p in points {
        let Some((x, y)) = to_pixel(&p) else {
            continue;
        };
        let (Ok(x), Ok(y)) = (usize::try_from(x - left), usize::try_from(y - top)) else {
            continue;
        };
        if x >= width || y >= height {
            continue;
        }
        let cell = &mut seen[y * width + x];
        if !*cell {
            *cell = true;
            kept.push(p);
        }
    }
    kept
}

/// The index of the sample nearest to `t` in the increasing times `times`, or `None` if
/// there are none or `t` is not finite.
#[must_use]
pub fn nearest_sample(times: &[f64], t: f64) -> Option<usize> {
    if times.is_empty() || !t.is_finite() {
        return None;
    }
    let i = times.partition_point(|&s| s < t);
    if i == 0 {
        return Some(0);
    }
    if i == times.len() {
        return Some(times.len() - 1);
    }
    Some(if times[i] - t < t - times[i - 1] {
        i
    } else {
        i - 1
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn column(x: f64, range: (f64, f64), columns: u32) -> i64 {
        i64::from(Columns::new(range, columns).of(x))
    }

    /// A noisy, fast signal: many samples per column, extremes everywhere.
    fn signal(n: usize) -> (Vec<f64>, Vec<f64>) {
        let t: Vec<f64> = (0..n).map(|k| 1.0 + k as f64 * 0.001).collect();
        let y = t
            .iter()
            .enumerate()
            .map(|(k, t)| {
                (7.0 * t).sin() + 0.3 * (173.0 * t).sin() + if k % 997 == 0 { 2.0 } else { 0.0 }
            })
            .collect();
        (t, y)
    }

    #[test]
    fn keeps_the_min_and_max_of_every_column() {
        let (t, y) = signal(29_001);
        let range = (1.0, 30.0);
        for columns in [1, 7, 100, 283, 1000] {
            let kept = min_max_per_column(t.len(), |k| t[k], |k| y[k], range, columns);
            for c in 0..i64::from(columns) {
                let inside: Vec<usize> = (0..t.len())
                    .filter(|&k| column(t[k], range, columns) == c)
                    .collect();
                if inside.is_empty() {
                    continue;
                }
                let min = inside.iter().map(|&k| y[k]).fold(f64::INFINITY, f64::min);
                let max = inside
                    .iter()
                    .map(|&k| y[k])
                    .fold(f64::NEG_INFINITY, f64::max);
                let here: Vec<f64> = kept
                    .iter()
                    .filter(|p| column(p.0, range, columns) == c)
                    .map(|p| p.1)
                    .collect();
                assert!(
                    here.contains(&min),
                    "column {c} of {columns}: min {min} lost"
                );
                assert!(
                    here.contains(&max),
                    "column {c} of {columns}: max {max} lost"
                );
            }
        }
    }

    #[test]
    fn several_series_at_once_keep_what_each_keeps_alone() {
        let (t, y) = signal(29_001);
        // A series with holes (not finite) and one that starts late.
        let holes: Vec<f64> = y
            .iter()
            .enumerate()
            .map(|(k, v)| if k % 101 < 3 { f64::NAN } else { v * 2.0 })
            .collect();
        let late: Vec<f64> = (0..t.len())
            .map(|k| {
                if k < 5000 {
                    f64::INFINITY
                } else {
                    (k as f64).sqrt()
                }
            })
            .collect();
        for columns in [1, 283, 1000] {
            let range = (1.0, 30.0);
            let [a, b, c] = min_max_per_column_parts(
                t.len(),
                |k| t[k],
                |k| [y[k], holes[k], late[k]],
                range,
                columns,
            );
            for (got, series) in [(a, &y), (b, &holes), (c, &late)] {
                let alone = min_max_per_column(t.len(), |k| t[k], |k| series[k], range, columns);
                assert_eq!(got, alone, "{columns} columns");
            }
        }
    }

    #[test]
    fn vectors_thinned_together_keep_what_each_part_keeps_alone() {
        use glam::DVec3;
        let (t, y) = signal(29_001);
        let list: Vec<DVec3> = (0..t.len())
            .map(|k| {
                DVec3::new(
                    y[k],
                    (3.0 * t[k]).cos(),
                    if k % 3 == 0 { 0.0 } else { -0.0 },
                )
            })
            .collect();
        let parts = |list: &[DVec3], k: usize| {
            let v = list.get(k).copied().unwrap_or_default();
            [v.x, v.y, v.z, v.length()]
        };
        let mut with_holes = list.clone();
        with_holes[7_000].y = f64::NAN;
        let mut late = t.clone();
        late[0] = f64::NAN;
        for columns in [0, 1, 283, 392, 1000, 40_000] {
            for range in [(1.0, 30.0), (0.0, 31.0), (5.0, 20.0), (2.0, 2.0)] {
                for (t, list) in [
                    (&t, &list),
                    (&t, &with_holes),
                    (&late, &list),
                    (&t, &list[..100].to_vec()),
                ] {
                    let got = min_max_per_column_vectors(t, list, range, columns);
                    let alone = min_max_per_column_parts(
                        t.len(),
                        |k| t[k],
                        |k| parts(list, k),
                        range,
                        columns,
                    );
                    assert_eq!(got, alone, "{columns} columns over {range:?}");
                }
            }
        }
        let none = min_max_per_column_vectors(&[], &[], (0.0, 1.0), 10);
        assert!(none.iter().all(Vec::is_empty));
    }

    #[test]
    fn at_most_two_points_per_column_plus_the_endpoints() {
        let (t, y) = signal(29_001);
        let range = (1.0, 30.0);
        for columns in [1, 2, 50, 283, 640, 5000] {
            let kept = min_max_per_column(t.len(), |k| t[k], |k| y[k], range, columns);
            assert!(
                kept.len() <= 2 * columns as usize + 2,
                "{columns}: {}",
                kept.len()
            );
            let mut per_column = std::collections::HashMap::new();
            for p in &kept[1..kept.len() - 1] {
                *per_column.entry(column(p.0, range, columns)).or_insert(0) += 1;
            }
            // the first and the last point may add one to their columns
            assert!(per_column.values().all(|&n| n <= 2), "{columns}");
            assert_eq!(kept.first(), Some(&(t[0], y[0])));
            assert_eq!(kept.last(), Some(&(t[t.len() - 1], y[y.len() - 1])));
            assert!(kept.windows(2).all(|w| w[0].0 <= w[1].0), "order kept");
        }
    }

    #[test]
    fn fewer_samples_than_columns_are_all_kept() {
        let t = [0.0, 1.0, 2.0, 3.0];
        let y = [0.0, -1.0, 5.0, 2.0];
        let kept = min_max_per_column(4, |k| t[k], |k| y[k], (0.0, 3.0), 600);
        assert_eq!(kept, vec![(0.0, 0.0), (1.0, -1.0), (2.0, 5.0), (3.0, 2.0)]);
    }

    #[test]
    fn bad_input_gives_no_panic() {
        assert!(min_max_per_column(0, |_| 0.0, |_| 0.0, (0.0, 1.0), 10).is_empty());
        let y = [f64::NAN, 1.0, f64::INFINITY, 2.0];
        let kept = min_max_per_column(4, |k| k as f64, |k| y[k], (0.0, 3.0), 0);
        assert_eq!(kept, vec![(1.0, 1.0), (3.0, 2.0)]);
        let kept = min_max_per_column(4, |k| k as f64, |k| y[k], (f64::NAN, 3.0), 10);
        assert_eq!(kept.len(), 2);
        let kept = min_max_per_column(4, |k| k as f64, |k| y[k], (2.0, 2.0), 10);
        assert_eq!(kept.len(), 2);
    }

    #[test]
    fn dedupe_keeps_the_shape_of_a_circle() {
        // The paper's R-R: a circle of radius 0.7 m traced several times, 29,001 samples.
        let n = 29_001;
        let point = |k: usize| {
            let t = 1.0 + k as f64 * 0.001;
            let a = 0.7 * t;
            (0.7 * a.cos(), 0.7 * a.sin())
        };
        // 300 × 300 pixels over [-0.8, 0.8]²
        let to_pixel = |p: &(f64, f64)| -> Option<(i32, i32)> {
            #[allow(clippy::cast_possible_truncation)]
            let px = ((p.0 + 0.8) / 1.6 * 300.0).floor() as i32;
            #[allow(clippy::cast_possible_truncation)]
            let py = ((0.8 - p.1) / 1.6 * 300.0).floor() as i32;
            Some((px, py))
        };
        let kept = dedupe_pixels(n, point, to_pixel);
        assert!(kept.len() < n / 5, "{} points kept", kept.len());
        assert_eq!(kept[0], point(0));
        assert_eq!(*kept.last().unwrap_or(&(0.0, 0.0)), point(n - 1));
        // Every sample lies in the pixel of the last point kept before it (or is kept):
        // the drawn polyline passes through every pixel the curve does.
        let mut j = 0;
        for k in 0..n {
            let p = point(k);
            if j + 1 < kept.len() && kept[j + 1] == p {
                j += 1;
            }
            assert_eq!(to_pixel(&p), to_pixel(&kept[j]), "sample {k}");
        }
        // No two consecutive kept points share a pixel, except the final one.
        assert!(kept[..kept.len() - 1]
            .windows(2)
            .all(|w| to_pixel(&w[0]) != to_pixel(&w[1])));
    }

    #[test]
    fn dedupe_skips_points_that_cannot_be_drawn() {
        let xs = [f64::NAN, 0.5, 0.6, f64::NAN, 3.0];
        let kept = dedupe_pixels(
            xs.len(),
            |k| xs[k],
            |x| {
                #[allow(clippy::cast_possible_truncation)]
                x.is_finite().then(|| (x.floor() as i32, 0))
            },
        );
        assert_eq!(kept, vec![0.5, 3.0]);
        assert!(dedupe_pixels(0, |_| 0.0, |_| Some((0, 0))).is_empty());
    }

    #[test]
    fn thinning_by_distance_keeps_points_apart_and_the_ends() {
        let xs: Vec<i32> = vec![0, 1, 0, 1, 2, 3, 2, 5, 6, 9];
        let kept = thin_by_distance(xs.len(), |k| xs[k], |&x| Some((x, 0)), 2.5);
        assert_eq!(kept, vec![0, 3, 6, 9]);
        let one = thin_by_distance(1, |_| 4, |&x| Some((x, 0)), 2.5);
        assert_eq!(one, vec![4]);
    }

    #[test]
    fn nearest_sample_by_bisection() {
        let t = [1.0, 1.5, 2.0, 2.5];
        assert_eq!(nearest_sample(&t, 0.0), Some(0));
        assert_eq!(nearest_sample(&t, 1.2), Some(0));
        assert_eq!(nearest_sample(&t, 1.3), Some(1));
        assert_eq!(nearest_sample(&t, 2.0), Some(2));
        assert_eq!(nearest_sample(&t, 9.0), Some(3));
        assert_eq!(nearest_sample(&t, f64::NAN), None);
        assert_eq!(nearest_sample(&[], 1.0), None);
    }
}
