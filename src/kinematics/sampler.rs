//! The trajectory sampler: r_1M, v_1M and a_1M over a whole time grid.
//!
//! Samples are processed in blocks, one elementary matrix at a time over the whole block
//! (structure of arrays), so that a translation touches one coordinate and a rotation two,
//! and the inner loops are free of branches the compiler cannot vectorise. The numbers
//! are those of [`Elementary::apply`] applied sample by sample (tested).

// The loops index several arrays in step (structure of arrays): iterators would hide that.
#![allow(clippy::needless_range_loop)]

use glam::DVec3;

use super::chain::{Applied, Chain, NotFiniteError, Trajectory};
use super::elementary::{Axis, Elementary};
use super::grid::TimeGrid;
use super::jet::Jet;
use super::motion::MotionLaw;
use super::trig::sin_cos_slice;

const BLOCK: usize = 128;

/// Values, first and second derivatives of one quantity over a block.
#[derive(Clone)]
struct Lanes {
    value: [f64; BLOCK],
    d1: [f64; BLOCK],
    d2: [f64; BLOCK],
}

impl Lanes {
    const ZERO: Self = Self {
        value: [0.0; BLOCK],
        d1: [0.0; BLOCK],
        d2: [0.0; BLOCK],
    };
}

/// The point over a block: `p[axis]` holds r, v and a of that coordinate.
struct Point {
    p: [Lanes; 3],
}

impl Point {
    /// The two coordinates (u, w) of the plane a rotation about `axis` turns, ordered so
    /// that (u, w, axis) is right-handed.
    fn plane(&mut self, axis: Axis) -> (&mut Lanes, &mut Lanes) {
        let [x, y, z] = &mut self.p;
        match axis {
            Axis::X => (y, z),
            Axis::Y => (z, x),
            Axis::Z => (x, y),
        }
    }
}

/// Reusable scratch space.
pub(super) struct Scratch {
    joints: Vec<Lanes>,
    arg: Lanes,
    sin: [f64; BLOCK],
    cos: [f64; BLOCK],
    point: Point,
    jets: Vec<Jet>,
    stack: Vec<Jet>,
}

impl Scratch {
    fn new(joints: usize) -> Box<Self> {
        Box::new(Self {
            joints: vec![Lanes::ZERO; joints],
            arg: Lanes::ZERO,
            sin: [0.0; BLOCK],
            cos: [0.0; BLOCK],
            point: Point {
                p: [Lanes::ZERO, Lanes::ZERO, Lanes::ZERO],
            },
            jets: Vec::new(),
            stack: Vec::new(),
        })
    }
}

fn motion(law: &MotionLaw, t: &[f64], out: &mut Lanes) {
    // `n ≤ BLOCK` known to the compiler: no bounds checks in the loops, which vectorise.
    let n = t.len().min(BLOCK);
    match *law {
        MotionLaw::Linear { q0, omega } => {
            for k in 0..n {
                out.value[k] = q0 + omega * t[k];
            }
            out.d1[..n].fill(omega);
            out.d2[..n].fill(0.0);
        }
        _ => {
            for k in 0..n {
                let j = law.at(t[k]);
                (out.value[k], out.d1[k], out.d2[k]) = (j.value, j.d1, j.d2);
            }
        }
    }
}

/// `sum += x` on the first n samples of the lanes.
fn add(sum: &mut Lanes, x: &Lanes, n: usize) {
    let n = n.min(BLOCK);
    for k in 0..n {
        sum.value[k] += x.value[k];
        sum.d1[k] += x.d1[k];
        sum.d2[k] += x.d2[k];
    }
}

/// Translation along an axis by the argument lanes `x` (n samples).
fn translate(coord: &mut Lanes, x: &Lanes, n: usize) {
    let n = n.min(BLOCK);
    for k in 0..n {
        coord.value[k] += x.value[k];
        coord.d1[k] += x.d1[k];
        coord.d2[k] += x.d2[k];
    }
}

/// Rotation in the (u, w) plane by the argument lanes `x`, with sin and cos given.
/// r = R p; ṙ = R (ṗ + θ̇ K p); r̈ = R (p̈ + 2θ̇ K ṗ + θ̈ K p − θ̇² p), K (u, w) = (−w, u).
fn rotate(
    u: &mut Lanes,
    w: &mut Lanes,
    x: &Lanes,
    sin: &[f64; BLOCK],
    cos: &[f64; BLOCK],
    n: usize,
) {
    let n = n.min(BLOCK);
    for k in 0..n {
        let (s, c) = (sin[k], cos[k]);
        let (w1, w2) = (x.d1[k], x.d2[k]);
        let (pu, pw) = (u.value[k], w.value[k]);
        let (vu, vw) = (u.d1[k], w.d1[k]);
        let (au, aw) = (u.d2[k], w.d2[k]);
        let (vu2, vw2) = (vu - w1 * pw, vw + w1 * pu);
        let au2 = au - 2.0 * w1 * vw - w2 * pw - w1 * w1 * pu;
        let aw2 = aw + 2.0 * w1 * vu + w2 * pu - w1 * w1 * pw;
        u.value[k] = c * pu - s * pw;
        w.value[k] = s * pu + c * pw;
        u.d1[k] = c * vu2 - s * vw2;
        w.d1[k] = s * vu2 + c * vw2;
        u.d2[k] = c * au2 - s * aw2;
        w.d2[k] = s * au2 + c * aw2;
    }
}

fn apply(
    kind: Elementary,
    x: &Lanes,
    sin: &mut [f64; BLOCK],
    cos: &mut [f64; BLOCK],
    point: &mut Point,
    n: usize,
) {
    if kind.is_rotation() {
        sin_cos_slice(&x.value[..n], sin, cos);
        let (u, w) = point.plane(kind.axis());
        rotate(u, w, x, sin, cos, n);
    } else {
        translate(&mut point.p[axis_index(kind.axis())], x, n);
    }
}

/// Rotation in the (u, w) plane by a constant angle: r, v and a all simply turn.
fn rotate_fixed(u: &mut Lanes, w: &mut Lanes, (s, c): (f64, f64), n: usize) {
    let n = n.min(BLOCK);
    for (a, b) in [
        (&mut u.value, &mut w.value),
        (&mut u.d1, &mut w.d1),
        (&mut u.d2, &mut w.d2),
    ] {
        for k in 0..n {
            let (pu, pw) = (a[k], b[k]);
            a[k] = c * pu - s * pw;
            b[k] = s * pu + c * pw;
        }
    }
}

fn axis_index(axis: Axis) -> usize {
    match axis {
        Axis::X => 0,
        Axis::Y => 1,
        Axis::Z => 2,
    }
}

impl Chain {
    fn sample_block(&self, t: &[f64], s: &mut Scratch) {
        let n = t.len();
        for (law, lanes) in self.spec().joints.iter().zip(&mut s.joints) {
            motion(&law.motion, t, lanes);
        }
        let mut ops = self.applied();
        // The point in the last member's frame.
        if let Some(mut p) = self.point_fixed() {
            // The constant matrices next to a constant point move it once for all samples.
            while let Some((Applied::Fixed { kind, arg, sin_cos }, rest)) = ops.split_first() {
                p = kind.apply_with(*arg, *sin_cos, p);
                ops = rest;
            }
            for (axis, lanes) in s.point.p.iter_mut().enumerate() {
                lanes.value[..n].fill(p.r[axis]);
                lanes.d1[..n].fill(p.v[axis]);
                lanes.d2[..n].fill(p.a[axis]);
            }
        } else {
            for k in 0..n {
                s.jets.clear();
                s.jets.extend(
                    s.joints
                        .iter()
                        .map(|l| Jet::new(l.value[k], l.d1[k], l.d2[k])),
                );
                let p = self.point_jet(&s.jets, t[k], &mut s.stack);
                for (axis, lanes) in s.point.p.iter_mut().enumerate() {
                    (lanes.value[k], lanes.d1[k], lanes.d2[k]) = (p.r[axis], p.v[axis], p.a[axis]);
                }
            }
        }
        while let Some((op, rest)) = ops.split_first() {
            ops = rest;
            match op {
                Applied::Fixed { kind, arg, sin_cos } => {
                    if kind.is_rotation() {
                        let (u, w) = s.point.plane(kind.axis());
                        rotate_fixed(u, w, *sin_cos, n);
                    } else {
                        let coord = &mut s.point.p[axis_index(kind.axis())];
                        for x in &mut coord.value[..n] {
                            *x += arg.value;
                        }
                    }
                }
                Applied::Moving { kind, program } => {
                    if let Some(j) = program.as_joint() {
                        // Matrices of the same kind by joint values, one after the other,
                        // are one by their sum (T_Z6(a)·T_Z6(b) = T_Z6(a + b)): one sine
                        // and cosine instead of two, as for the paper's R-R.
                        let more = ops
                            .iter()
                            .take_while(|next| {
                                matches!(next, Applied::Moving { kind: k, program: p }
                                    if k == kind && p.as_joint().is_some())
                            })
                            .count();
                        if more == 0 {
                            let x = &s.joints[j];
                            apply(*kind, x, &mut s.sin, &mut s.cos, &mut s.point, n);
                        } else {
                            s.arg.clone_from(&s.joints[j]);
                            for next in &ops[..more] {
                                if let Applied::Moving { program, .. } = next {
                                    if let Some(j) = program.as_joint() {
                                        add(&mut s.arg, &s.joints[j], n);
                                    }
                                }
                            }
                            ops = &ops[more..];
                            apply(*kind, &s.arg, &mut s.sin, &mut s.cos, &mut s.point, n);
                        }
                    } else {
                        for k in 0..n {
                            s.jets.clear();
                            s.jets.extend(
                                s.joints
                                    .iter()
                                    .map(|l| Jet::new(l.value[k], l.d1[k], l.d2[k])),
                            );
                            let x = program.eval(&s.jets, t[k], &mut s.stack);
                            (s.arg.value[k], s.arg.d1[k], s.arg.d2[k]) = (x.value, x.d1, x.d2);
                        }
                        apply(*kind, &s.arg, &mut s.sin, &mut s.cos, &mut s.point, n);
                    }
                }
            }
        }
    }

    /// Like [`sample`](Self::sample), reusing the buffers of `out` (what a slider that
    /// re-samples on every move wants).
    ///
    /// # Errors
    /// [`NotFiniteError`] at the first time where a result is NaN or infinite; `out` then
    /// holds the samples before it.
    pub fn sample_into(&self, grid: &TimeGrid, out: &mut Trajectory) -> Result<(), NotFiniteError> {
        let total = grid.len();
        // Filled by extending, not resized first: a second pass over fresh memory would
        // cost as much as the sampling.
        out.t.clear();
        out.r.clear();
        out.v.clear();
        out.a.clear();
        out.t.reserve(total);
        out.r.reserve(total);
        out.v.reserve(total);
        out.a.reserve(total);
        let mut s = Scratch::new(self.spec().joints.len());
        let mut times = [0.0; BLOCK];
        let mut start = 0;
        while start < total {
            let n = BLOCK.min(total - start);
            for (k, t) in times[..n].iter_mut().enumerate() {
                *t = grid.time(start + k);
            }
            self.sample_block(&times[..n], &mut s);
            let [x, y, z] = &s.point.p;
            // `(r + v + a).is_finite()` of each sample, read from the block while it is in
            // the cache rather than from the output: a NaN or infinity in one of the three
            // sums makes their sum one too, so that is checked (when it overflowed without
            // one, the samples are looked at one by one below).
            let finite = (0..n).fold(true, |all, k| {
                all & ((x.value[k] + x.d1[k] + x.d2[k])
                    + (y.value[k] + y.d1[k] + y.d2[k])
                    + (z.value[k] + z.d1[k] + z.d2[k]))
                    .is_finite()
            });
            let n_good = if finite {
                n
            } else {
                (0..n)
                    .find(|&k| {
                        !(DVec3::new(x.value[k], y.value[k], z.value[k])
                            + DVec3::new(x.d1[k], y.d1[k], z.d1[k])
                            + DVec3::new(x.d2[k], y.d2[k], z.d2[k]))
                        .is_finite()
                    })
                    .unwrap_or(n)
            };
            out.t.extend_from_slice(&times[..n_good]);
            out.r
                .extend((0..n_good).map(|k| DVec3::new(x.value[k], y.value[k], z.value[k])));
            out.v
                .extend((0..n_good).map(|k| DVec3::new(x.d1[k], y.d1[k], z.d1[k])));
            out.a
                .extend((0..n_good).map(|k| DVec3::new(x.d2[k], y.d2[k], z.d2[k])));
            if n_good < n {
                return Err(NotFiniteError { t: times[n_good] });
            }
            start += n;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{load, BUILTIN};

    fn assert_matches_point_by_point(chain: &Chain, grid: &TimeGrid) {
        let traj = chain.sample(grid).unwrap();
        assert_eq!(traj.len(), grid.len());
        let (mut joints, mut stack) = (Vec::new(), Vec::new());
        for k in 0..grid.len() {
            let p = chain.point_at(grid.time(k), &mut joints, &mut stack);
            assert_eq!(traj.t[k], grid.time(k));
            for (a, b) in [(traj.r[k], p.r), (traj.v[k], p.v), (traj.a[k], p.a)] {
                assert!(
                    a.abs_diff_eq(b, 1e-12 * (1.0 + b.length())),
                    "{} t={}: {a} vs {b}",
                    chain.spec().name,
                    grid.time(k)
                );
            }
        }
    }

    #[test]
    fn blocks_equal_the_sample_by_sample_path() {
        for b in BUILTIN {
            let chain = load(b.source).unwrap();
            // 301 samples: two full blocks and a partial one.
            assert_matches_point_by_point(&chain, &TimeGrid::new(-1.0, 0.05, 14.0).unwrap());
        }
    }

    #[test]
    fn general_arguments_and_a_moving_point() {
        let chain = load(
            "chainlab = 1\nname = \"x\"\npoint = [\"0.1*t\", \"sin(q)\", \"l\"]\n[parameters]\nl = 0.2\n\
             [[joints]]\nname = \"q\"\nmotion = { law = \"quadratic\", q0 = 0.1, omega = 0.2, epsilon = 0.3 }\n\
             [[transforms]]\nops = [\"Rx(q^2/2 - pi/4)\", \"Ty(l*q)\", \"Ry(-q)\", \"Tz(t)\"]\n",
        )
        .unwrap();
        assert_matches_point_by_point(&chain, &TimeGrid::new(0.0, 0.01, 3.0).unwrap());
    }

    #[test]
    fn matrices_of_one_kind_in_a_row_and_constants_at_the_point() {
        // Three rotations about z by joints in a row (one by their sum), a constant
        // rotation and translations next to the constant point (moved once), two
        // translations along y by joints, and a rotation by a joint between constants.
        let chain = load(
            "chainlab = 1\nname = \"x\"\npoint = [0.3, 0.1, -0.2]\n[parameters]\nl = 0.4\n\
             [[joints]]\nname = \"a\"\nmotion = { law = \"quadratic\", q0 = 0.1, omega = 0.2, epsilon = 0.3 }\n\
             [[joints]]\nname = \"b\"\nmotion = { law = \"linear\", q0 = -2, omega = 1.5 }\n\
             [[transforms]]\nops = [\"Rz(a)\", \"Rz(b)\", \"Rz(a)\", \"Tx(l)\", \"Ty(a)\", \"Ty(b)\"]\n\
             [[transforms]]\nops = [\"Tz(l)\", \"Ry(b)\", \"Rx(0.7)\", \"Tx(l)\"]\n",
        )
        .unwrap();
        assert_matches_point_by_point(&chain, &TimeGrid::new(0.0, 0.01, 3.0).unwrap());
    }

    #[test]
    fn huge_finite_coordinates_are_not_taken_for_an_overflow() {
        // x + y overflows, each coordinate does not: every sample is kept.
        let chain = load(
            "chainlab = 1\nname = \"x\"\npoint = [1.5e308, 1.5e308, 0]\n[[joints]]\nname = \"q\"\nmotion = { law = \"linear\", q0 = 0, omega = 1 }\n\
             [[transforms]]\nops = [\"Tz(q)\"]\n",
        )
        .unwrap();
        let grid = TimeGrid::new(0.0, 0.25, 2.0).unwrap();
        let traj = chain.sample(&grid).unwrap();
        assert_eq!(traj.len(), grid.len());
        assert_eq!(traj.r[8].x, 1.5e308);
        assert_eq!(traj.r[8].z, 2.0);
    }

    #[test]
    fn a_non_finite_sample_stops_with_its_time() {
        let chain = load(
            "chainlab = 1\nname = \"x\"\npoint = [1, 0, 0]\n[[joints]]\nname = \"q\"\nmotion = { law = \"linear\", q0 = -1, omega = 1 }\n\
             [[transforms]]\nops = [\"Tx(1/q)\"]\n",
        )
        .unwrap();
        let grid = TimeGrid::new(0.0, 0.25, 2.0).unwrap();
        let mut out = Trajectory::default();
        let err = chain.sample_into(&grid, &mut out).unwrap_err();
        assert_eq!(err.t, 1.0);
        assert_eq!(out.len(), 4);
    }
}
