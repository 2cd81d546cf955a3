//! The trajectory sampler: r_1M, v_1M and a_1M over a whole time grid.
//!
//! Samples are processed in blocks, one elementary matrix at a time over the whole block
//! (structure of arrays), so that a translation touches one coordinate and a rotation two,
//! and the inner loops are free of branches and bounds checks. Natively the compiler
//! vectorises those loops over f64 arrays; the page, built for size, computes two samples
//! per SIMD128 instruction instead ([`F2`]), by the same source. The numbers are those of
//! [`Elementary::apply`] applied sample by sample (tested), and the same bits for pairs.

// The loops index several arrays in step (structure of arrays): iterators would hide that.
#![allow(clippy::needless_range_loop)]

use glam::DVec3;

use super::chain::{Applied, Chain, NotFiniteError, Trajectory};
use super::elementary::{Axis, Elementary};
use super::grid::TimeGrid;
use super::jet::Jet;
use super::matjet::PointJet;
use super::motion::MotionLaw;
#[cfg(any(test, all(target_arch = "wasm32", target_feature = "simd128")))]
use super::pair::F2;
use super::pair::{Lane, BLOCK};
use super::trig::sin_cos_lanes;

/// What a value of the blocks holds: two samples in the page built with SIMD128, one
/// elsewhere.
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
type Native = F2;
#[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
type Native = f64;

/// Values, first and second derivatives of one quantity over a block, `V::WIDTH` samples
/// per value. When a block ends inside a value, the lanes past its end hold whatever was
/// there: they are computed with and never read.
#[derive(Clone, Copy)]
struct Lanes<V: Lane> {
    value: V::Block,
    d1: V::Block,
    d2: V::Block,
}

impl<V: Lane> Lanes<V> {
    fn zero() -> Self {
        Self {
            value: V::block(0.0),
            d1: V::block(0.0),
            d2: V::block(0.0),
        }
    }

    /// Coordinate `axis` of the constant point `p` in the first `len` values.
    #[cfg_attr(target_arch = "x86_64", inline(always))]
    fn fill(&mut self, p: &PointJet, axis: usize, len: usize) {
        let len = len.min(self.value.as_ref().len());
        self.value.as_mut()[..len].fill(V::splat(p.r[axis]));
        self.d1.as_mut()[..len].fill(V::splat(p.v[axis]));
        self.d2.as_mut()[..len].fill(V::splat(p.a[axis]));
    }

    fn get(&self, k: usize) -> Jet {
        let (p, l) = (k / V::WIDTH, k % V::WIDTH);
        Jet::new(
            self.value.as_ref()[p].lane(l),
            self.d1.as_ref()[p].lane(l),
            self.d2.as_ref()[p].lane(l),
        )
    }

    fn set(&mut self, k: usize, j: Jet) {
        let (p, l) = (k / V::WIDTH, k % V::WIDTH);
        let v = &mut self.value.as_mut()[p];
        *v = v.with_lane(l, j.value);
        let v = &mut self.d1.as_mut()[p];
        *v = v.with_lane(l, j.d1);
        let v = &mut self.d2.as_mut()[p];
        *v = v.with_lane(l, j.d2);
    }
}

/// The point over a block: `p[axis]` holds r, v and a of that coordinate.
struct Point<V: Lane> {
    p: [Lanes<V>; 3],
}

/// The coordinates (u, w) a rotation about `axis` turns and the axis's own.
fn plane_axes(axis: Axis) -> (usize, usize, usize) {
    match axis {
        Axis::X => (1, 2, 0),
        Axis::Y => (2, 0, 1),
        Axis::Z => (0, 1, 2),
    }
}

impl<V: Lane> Point<V> {
    /// The constant point `p` in the first `len` values of every coordinate.
    #[cfg_attr(target_arch = "x86_64", inline(always))]
    fn fill(&mut self, p: &PointJet, len: usize) {
        for (axis, lanes) in self.p.iter_mut().enumerate() {
            lanes.fill(p, axis, len);
        }
    }

    /// The two coordinates (u, w) of the plane a rotation about `axis` turns, ordered so
    /// that (u, w, axis) is right-handed.
    fn plane(&mut self, axis: Axis) -> (&mut Lanes<V>, &mut Lanes<V>) {
        let [x, y, z] = &mut self.p;
        match axis {
            Axis::X => (y, z),
            Axis::Y => (z, x),
            Axis::Z => (x, y),
        }
    }
}

/// Reusable scratch space.
struct Scratch<V: Lane> {
    times: V::Block,
    joints: Vec<Lanes<V>>,
    /// Whether `joints[j]` holds this block's q, q̇, q̈ (computed when first needed).
    ready: Vec<bool>,
    arg: Lanes<V>,
    sin: V::Block,
    cos: V::Block,
    point: Point<V>,
    jets: Vec<Jet>,
    stack: Vec<Jet>,
    /// The block's samples as `Trajectory` holds them, copied there at once (extending
    /// four vectors sample by sample costs more).
    out: Staged,
}

struct Staged {
    t: [f64; BLOCK],
    r: [DVec3; BLOCK],
    v: [DVec3; BLOCK],
    a: [DVec3; BLOCK],
}

impl<V: Lane> Scratch<V> {
    fn new(joints: usize) -> Box<Self> {
        Box::new(Self {
            times: V::block(0.0),
            joints: vec![Lanes::zero(); joints],
            ready: vec![false; joints],
            arg: Lanes::zero(),
            sin: V::block(0.0),
            cos: V::block(0.0),
            point: Point {
                p: [Lanes::zero(), Lanes::zero(), Lanes::zero()],
            },
            jets: Vec::new(),
            stack: Vec::new(),
            out: Staged {
                t: [0.0; BLOCK],
                r: [DVec3::ZERO; BLOCK],
                v: [DVec3::ZERO; BLOCK],
                a: [DVec3::ZERO; BLOCK],
            },
        })
    }

    /// The time of sample `k` of the block.
    fn time(&self, k: usize) -> f64 {
        self.times.as_ref()[k / V::WIDTH].lane(k % V::WIDTH)
    }

    /// Joint `j`'s lanes for this block of `n` samples, by its law.
    #[cfg_attr(target_arch = "x86_64", inline(always))]
    fn joint(&mut self, j: usize, law: &MotionLaw, n: usize) -> &Lanes<V> {
        if !self.ready[j] {
            motion(law, self.times.as_ref(), &mut self.joints[j], n);
            self.ready[j] = true;
        }
        &self.joints[j]
    }

    /// Every joint's lanes for this block of `n` samples.
    #[cfg_attr(target_arch = "x86_64", inline(always))]
    fn all_joints(&mut self, joints: &[super::chain::Joint], n: usize) {
        for (j, joint) in joints.iter().enumerate() {
            self.joint(j, &joint.motion, n);
        }
    }

    /// The joints' q, q̇, q̈ at sample `k` of the block, in `jets`.
    fn joint_jets(&mut self, k: usize) {
        self.jets.clear();
        self.jets.extend(self.joints.iter().map(|l| l.get(k)));
    }
}

/// The times of a grid, a block at a time, as [`TimeGrid::time`] computes them (the first
/// half up from t0, the second down from the last sample): the sample numbers are exact
/// in f64, so the products and sums are the same operations on the same numbers.
struct Clock<V: Lane> {
    t0: f64,
    dt: f64,
    last: f64,
    half: usize,
    len: usize,
    /// 0, 1, 2, … for the samples of a block.
    iota: V::Block,
}

impl<V: Lane> Clock<V> {
    fn new(grid: &TimeGrid) -> Self {
        let (t0, dt, _) = grid.bounds();
        let len = grid.len();
        let mut iota = V::block(0.0);
        for (p, k) in iota.as_mut().iter_mut().enumerate() {
            *k = V::iota() + V::splat((p * V::WIDTH) as f64);
        }
        Self {
            t0,
            dt,
            last: grid.time(len - 1),
            half: len / 2,
            len,
            iota,
        }
    }

    /// The times of the `n` samples from `start` on into `out`.
    #[cfg_attr(target_arch = "x86_64", inline(always))]
    fn fill(&self, start: usize, out: &mut [V], n: usize) {
        let w = V::WIDTH;
        let iota = self.iota.as_ref();
        let len = n.div_ceil(w).min(out.len()).min(iota.len());
        let (t0, dt, last) = (V::splat(self.t0), V::splat(self.dt), V::splat(self.last));
        let from = V::splat(start as f64);
        let back = V::splat(self.len.saturating_sub(start + 1) as f64);
        // Samples before `up` count from t0, the others back from the last one.
        let up = self.half.saturating_sub(start);
        let up_len = (up / w).min(len);
        for p in 0..up_len {
            out[p] = t0 + (from + iota[p]) * dt;
        }
        let mut p = up_len;
        if !up.is_multiple_of(w) && p < len {
            // The value holding the last sample counted up and the first counted down.
            let k = iota[p];
            let (a, mut b) = (t0 + (from + k) * dt, last - (back - k) * dt);
            for l in 0..up % w {
                b = b.with_lane(l, a.lane(l));
            }
            out[p] = b;
            p += 1;
        }
        for p in p..len {
            out[p] = last - (back - iota[p]) * dt;
        }
    }
}

#[cfg_attr(target_arch = "x86_64", inline(always))]
fn motion<V: Lane>(law: &MotionLaw, t: &[V], out: &mut Lanes<V>, n: usize) {
    let (value, d1, d2) = (out.value.as_mut(), out.d1.as_mut(), out.d2.as_mut());
    let len = n.div_ceil(V::WIDTH).min(value.len()).min(t.len());
    match *law {
        MotionLaw::Linear { q0, omega } => {
            let (q0, omega) = (V::splat(q0), V::splat(omega));
            for p in 0..len {
                value[p] = q0 + omega * t[p];
            }
            d1[..len].fill(omega);
            d2[..len].fill(V::splat(0.0));
        }
        _ => {
            for k in 0..n {
                out.set(k, law.at(t[k / V::WIDTH].lane(k % V::WIDTH)));
            }
        }
    }
}

/// The sum of the linear laws `laws` over the block into `out`: the same operations in
/// the same order as their lanes by [`motion`] added one after the other by [`add`].
#[cfg_attr(target_arch = "x86_64", inline(always))]
fn linear_sum<V: Lane>(
    laws: impl Iterator<Item = MotionLaw>,
    t: &[V],
    out: &mut Lanes<V>,
    n: usize,
) {
    let (value, d1, d2) = (out.value.as_mut(), out.d1.as_mut(), out.d2.as_mut());
    let len = n.div_ceil(V::WIDTH).min(value.len()).min(t.len());
    let mut rate = None;
    for law in laws {
        let MotionLaw::Linear { q0, omega } = law else {
            continue;
        };
        let (q0v, omegav) = (V::splat(q0), V::splat(omega));
        if let Some(r) = rate {
            for p in 0..len {
                value[p] = value[p] + (q0v + omegav * t[p]);
            }
            rate = Some(r + omega);
        } else {
            for p in 0..len {
                value[p] = q0v + omegav * t[p];
            }
            rate = Some(omega);
        }
    }
    d1[..len].fill(V::splat(rate.unwrap_or(0.0)));
    d2[..len].fill(V::splat(0.0));
}

/// `sum += x` on the first `len` values (a translation along an axis by the argument
/// `x`, or two arguments of matrices of one kind added).
#[cfg_attr(target_arch = "x86_64", inline(always))]
fn add<V: Lane>(sum: &mut Lanes<V>, x: &Lanes<V>, len: usize) {
    let (sv, s1, s2) = (sum.value.as_mut(), sum.d1.as_mut(), sum.d2.as_mut());
    let (xv, x1, x2) = (x.value.as_ref(), x.d1.as_ref(), x.d2.as_ref());
    let len = len.min(sv.len()).min(xv.len());
    for p in 0..len {
        sv[p] = sv[p] + xv[p];
        s1[p] = s1[p] + x1[p];
        s2[p] = s2[p] + x2[p];
    }
}

/// The rotation of (u, w) with sin `s`, cos `c`, θ̇ = `w1` and θ̈ = `w2` of
/// [pu, pw, vu, vw, au, aw] (r, v and a of u and w):
/// r = R p; ṙ = R (ṗ + θ̇ K p); r̈ = R (p̈ + 2θ̇ K ṗ + θ̈ K p − θ̇² p), K (u, w) = (−w, u).
#[inline(always)]
fn turn<V: Lane>(s: V, c: V, w1: V, w2: V, [pu, pw, vu, vw, au, aw]: [V; 6]) -> [V; 6] {
    let two = V::splat(2.0);
    let (vu2, vw2) = (vu - w1 * pw, vw + w1 * pu);
    let au2 = au - two * w1 * vw - w2 * pw - w1 * w1 * pu;
    let aw2 = aw + two * w1 * vu + w2 * pu - w1 * w1 * pw;
    [
        c * pu - s * pw,
        s * pu + c * pw,
        c * vu2 - s * vw2,
        s * vu2 + c * vw2,
        c * au2 - s * aw2,
        s * au2 + c * aw2,
    ]
}

/// Rotation in the (u, w) plane by the argument lanes `x`, with sin and cos given; `fresh`
/// is the point's [pu, pw, vu, vw, au, aw] when it is the same at every sample (read as
/// constants, not from the lanes).
#[cfg_attr(target_arch = "x86_64", inline(always))]
fn rotate<V: Lane>(
    u: &mut Lanes<V>,
    w: &mut Lanes<V>,
    x: &Lanes<V>,
    sc: (&[V], &[V]),
    fresh: Option<[f64; 6]>,
    len: usize,
) {
    let (uv, ud1, ud2) = (u.value.as_mut(), u.d1.as_mut(), u.d2.as_mut());
    let (wv, wd1, wd2) = (w.value.as_mut(), w.d1.as_mut(), w.d2.as_mut());
    let (x1, x2) = (x.d1.as_ref(), x.d2.as_ref());
    let (sin, cos) = sc;
    let len = len.min(uv.len()).min(wv.len()).min(x1.len());
    let len = len.min(sin.len()).min(cos.len());
    if let Some(p) = fresh {
        let p = p.map(V::splat);
        for k in 0..len {
            [uv[k], wv[k], ud1[k], wd1[k], ud2[k], wd2[k]] = turn(sin[k], cos[k], x1[k], x2[k], p);
        }
    } else {
        for k in 0..len {
            let p = [uv[k], wv[k], ud1[k], wd1[k], ud2[k], wd2[k]];
            [uv[k], wv[k], ud1[k], wd1[k], ud2[k], wd2[k]] = turn(sin[k], cos[k], x1[k], x2[k], p);
        }
    }
}

/// The matrix `kind` by the argument `x` on the point, with `sc` for sin and cos. `fresh`:
/// the point when it is the same at every sample and not yet in the lanes.
#[cfg_attr(target_arch = "x86_64", inline(always))]
fn apply<V: Lane>(
    kind: Elementary,
    x: &Lanes<V>,
    sc: (&mut V::Block, &mut V::Block),
    point: &mut Point<V>,
    fresh: Option<PointJet>,
    n: usize,
) {
    let len = n.div_ceil(V::WIDTH);
    if kind.is_rotation() {
        let (sin, cos) = sc;
        sin_cos_lanes(x.value.as_ref(), sin.as_mut(), cos.as_mut(), n);
        let (iu, iw, axis) = plane_axes(kind.axis());
        let fresh = fresh.map(|p| {
            point.p[axis].fill(&p, axis, len);
            [p.r[iu], p.r[iw], p.v[iu], p.v[iw], p.a[iu], p.a[iw]]
        });
        let (u, w) = point.plane(kind.axis());
        rotate(u, w, x, (sin.as_ref(), cos.as_ref()), fresh, len);
    } else {
        if let Some(p) = fresh {
            point.fill(&p, len);
        }
        add(&mut point.p[axis_index(kind.axis())], x, len);
    }
}

/// Rotation in the (u, w) plane by a constant angle: r, v and a all simply turn.
#[cfg_attr(target_arch = "x86_64", inline(always))]
fn rotate_fixed<V: Lane>(u: &mut Lanes<V>, w: &mut Lanes<V>, (s, c): (f64, f64), len: usize) {
    let (s, c) = (V::splat(s), V::splat(c));
    for (a, b) in [
        (&mut u.value, &mut w.value),
        (&mut u.d1, &mut w.d1),
        (&mut u.d2, &mut w.d2),
    ] {
        let (a, b) = (a.as_mut(), b.as_mut());
        let len = len.min(a.len()).min(b.len());
        for p in 0..len {
            let (pu, pw) = (a[p], b[p]);
            a[p] = c * pu - s * pw;
            b[p] = s * pu + c * pw;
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
    /// The block of `n` samples whose times are in `s.times`, into `s.point`.
    #[cfg_attr(target_arch = "x86_64", inline(always))]
    fn sample_block<V: Lane>(&self, n: usize, s: &mut Scratch<V>) {
        let len = n.div_ceil(V::WIDTH);
        let joints = &self.spec().joints;
        s.ready.fill(false);
        let mut ops = self.applied();
        // The point, when it is the same at every sample, until it is in the lanes: a
        // rotation next reads it as constants.
        let mut fresh = None;
        // The point in the last member's frame.
        if let Some(mut p) = self.point_fixed() {
            // The constant matrices next to a constant point move it once for all samples.
            while let Some((Applied::Fixed { kind, arg, sin_cos }, rest)) = ops.split_first() {
                p = kind.apply_with(*arg, *sin_cos, p);
                ops = rest;
            }
            fresh = Some(p);
        } else {
            s.all_joints(joints, n);
            for k in 0..n {
                s.joint_jets(k);
                let p = self.point_jet(&s.jets, s.time(k), &mut s.stack);
                for (axis, lanes) in s.point.p.iter_mut().enumerate() {
                    lanes.set(k, Jet::new(p.r[axis], p.v[axis], p.a[axis]));
                }
            }
        }
        while let Some((op, rest)) = ops.split_first() {
            ops = rest;
            match op {
                Applied::Fixed { kind, arg, sin_cos } => {
                    if let Some(p) = fresh.take() {
                        s.point.fill(&p, len);
                    }
                    if kind.is_rotation() {
                        let (u, w) = s.point.plane(kind.axis());
                        rotate_fixed(u, w, *sin_cos, len);
                    } else {
                        let coord = s.point.p[axis_index(kind.axis())].value.as_mut();
                        let x = V::splat(arg.value);
                        let len = len.min(coord.len());
                        for p in 0..len {
                            coord[p] = coord[p] + x;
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
                        let merged = ops[..more].iter().filter_map(|next| match next {
                            Applied::Moving { program, .. } => program.as_joint(),
                            Applied::Fixed { .. } => None,
                        });
                        let x = if more == 0 {
                            s.joint(j, &joints[j].motion, n);
                            &s.joints[j]
                        } else if std::iter::once(j).chain(merged.clone()).all(|m| {
                            matches!(
                                joints.get(m).map(|j| j.motion),
                                Some(MotionLaw::Linear { .. })
                            )
                        }) {
                            // The sum of linear laws, as the joints' lanes would add up.
                            let laws = std::iter::once(j).chain(merged).map(|m| joints[m].motion);
                            linear_sum(laws, s.times.as_ref(), &mut s.arg, n);
                            ops = &ops[more..];
                            &s.arg
                        } else {
                            s.arg = *s.joint(j, &joints[j].motion, n);
                            for m in merged {
                                let x = *s.joint(m, &joints[m].motion, n);
                                add(&mut s.arg, &x, len);
                            }
                            ops = &ops[more..];
                            &s.arg
                        };
                        let sc = (&mut s.sin, &mut s.cos);
                        apply(*kind, x, sc, &mut s.point, fresh.take(), n);
                    } else {
                        s.all_joints(joints, n);
                        for k in 0..n {
                            s.joint_jets(k);
                            let x = program.eval(&s.jets, s.time(k), &mut s.stack);
                            s.arg.set(k, x);
                        }
                        let sc = (&mut s.sin, &mut s.cos);
                        apply(*kind, &s.arg, sc, &mut s.point, fresh.take(), n);
                    }
                }
            }
        }
        if let Some(p) = fresh {
            s.point.fill(&p, len);
        }
    }

    /// Like [`sample`](Self::sample), reusing the buffers of `out` (what a slider that
    /// re-samples on every move wants).
    ///
    /// # Errors
    /// [`NotFiniteError`] at the first time where a result is NaN or infinite; `out` then
    /// holds the samples before it.
    pub fn sample_into(&self, grid: &TimeGrid, out: &mut Trajectory) -> Result<(), NotFiniteError> {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: `sample_avx2` only needs AVX2, which this processor was just found
            // to have.
            return unsafe { self.sample_avx2(grid, out) };
        }
        self.sample_lanes::<Native>(grid, out)
    }

    /// [`sample_lanes`](Self::sample_lanes) over single samples, compiled for AVX2: its
    /// loops (inlined here) vectorise four samples per instruction instead of SSE2's two.
    /// AVX2 alone, not FMA: the same IEEE operations in the same order, so the same bits
    /// as the SSE2 path and the page's wasm (tested).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn sample_avx2(&self, grid: &TimeGrid, out: &mut Trajectory) -> Result<(), NotFiniteError> {
        self.sample_lanes::<f64>(grid, out)
    }

    #[cfg_attr(target_arch = "x86_64", inline(always))]
    fn sample_lanes<V: Lane>(
        &self,
        grid: &TimeGrid,
        out: &mut Trajectory,
    ) -> Result<(), NotFiniteError> {
        let total = grid.len();
        out.t.clear();
        out.r.clear();
        out.v.clear();
        out.a.clear();
        out.t.reserve(total);
        out.r.reserve(total);
        out.v.reserve(total);
        out.a.reserve(total);
        let clock = Clock::<V>::new(grid);
        let mut s = Scratch::<V>::new(self.spec().joints.len());
        let mut start = 0;
        while start < total {
            let n = BLOCK.min(total - start);
            clock.fill(start, s.times.as_mut(), n);
            self.sample_block(n, &mut s);
            if let Some(k) = write_block(&mut s, n, out) {
                return Err(NotFiniteError { t: s.time(k) });
            }
            start += n;
        }
        Ok(())
    }
}

/// r + v + a of one coordinate.
#[inline(always)]
fn sum<V: Lane>(r: V, v: V, a: V) -> V {
    r + v + a
}

/// Appends the block's `n` samples to `out`, checking in the same pass that each sample's
/// r + v + a is finite; at the first that is not, only the samples before it are appended
/// and its number in the block returned.
#[cfg_attr(target_arch = "x86_64", inline(always))]
fn write_block<V: Lane>(s: &mut Scratch<V>, n: usize, out: &mut Trajectory) -> Option<usize> {
    let w = V::WIDTH;
    let n = n.min(BLOCK);
    let Staged { t, r, v, a } = &mut s.out;
    let [x, y, z] = &s.point.p;
    let (xr, xv, xa) = (x.value.as_ref(), x.d1.as_ref(), x.d2.as_ref());
    let (yr, yv, ya) = (y.value.as_ref(), y.d1.as_ref(), y.d2.as_ref());
    let (zr, zv, za) = (z.value.as_ref(), z.d1.as_ref(), z.d2.as_ref());
    let times = s.times.as_ref();
    let full = (n / w).min(xr.len());
    // A NaN or infinity in a sample's r + v + a makes `e` one (when e overflowed without
    // one, the samples are looked at one by one below).
    let mut finite = true;
    for p in 0..full {
        let e = sum(xr[p], xv[p], xa[p]) + sum(yr[p], yv[p], ya[p]) + sum(zr[p], zv[p], za[p]);
        finite &= e.abs_below(f64::INFINITY);
        for l in 0..w {
            let k = (p * w + l) % BLOCK;
            t[k] = times[p].lane(l);
            r[k] = DVec3::new(xr[p].lane(l), yr[p].lane(l), zr[p].lane(l));
            v[k] = DVec3::new(xv[p].lane(l), yv[p].lane(l), zv[p].lane(l));
            a[k] = DVec3::new(xa[p].lane(l), ya[p].lane(l), za[p].lane(l));
        }
    }
    for k in full * w..n {
        let (jx, jy, jz) = (x.get(k), y.get(k), z.get(k));
        t[k] = times[k / w].lane(k % w);
        r[k] = DVec3::new(jx.value, jy.value, jz.value);
        v[k] = DVec3::new(jx.d1, jy.d1, jz.d1);
        a[k] = DVec3::new(jx.d2, jy.d2, jz.d2);
        finite &= (r[k] + v[k] + a[k]).element_sum().is_finite();
    }
    let good = if finite {
        None
    } else {
        (0..n).find(|&k| !(r[k] + v[k] + a[k]).is_finite())
    };
    let m = good.unwrap_or(n);
    out.t.extend_from_slice(&t[..m]);
    out.r.extend_from_slice(&r[..m]);
    out.v.extend_from_slice(&v[..m]);
    out.a.extend_from_slice(&a[..m]);
    good
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{load, BUILTIN};

    /// Two samples per value (as the page computes) give the same bits as one, and so
    /// does the AVX2 build of the loops where the processor has it (compiled with
    /// optimisations, as `cargo test --release`, its loops are vectorised four wide).
    fn assert_pairs_equal_singles(chain: &Chain, grid: &TimeGrid) {
        let mut one = Trajectory::default();
        let stop = chain.sample_lanes::<f64>(grid, &mut one).err();
        let same = |path: &str, other_stop: Option<NotFiniteError>, other: &Trajectory| {
            let bits = |v: DVec3| v.to_array().map(f64::to_bits);
            let t = |e: &Option<NotFiniteError>| e.as_ref().map(|e| e.t.to_bits());
            assert_eq!(t(&stop), t(&other_stop), "{path}");
            assert_eq!(one.len(), other.len(), "{path}");
            for k in 0..one.len() {
                assert_eq!(one.t[k].to_bits(), other.t[k].to_bits(), "{path} {k}");
                assert_eq!(bits(one.r[k]), bits(other.r[k]), "{path} {k}");
                assert_eq!(bits(one.v[k]), bits(other.v[k]), "{path} {k}");
                assert_eq!(bits(one.a[k]), bits(other.a[k]), "{path} {k}");
            }
        };
        let mut pairs = Trajectory::default();
        same(
            "pairs",
            chain.sample_lanes::<F2>(grid, &mut pairs).err(),
            &pairs,
        );
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            let mut avx2 = Trajectory::default();
            // SAFETY: the processor has AVX2 (checked above).
            let stop = unsafe { chain.sample_avx2(grid, &mut avx2) }.err();
            same("avx2", stop, &avx2);
        }
    }

    fn assert_matches_point_by_point(chain: &Chain, grid: &TimeGrid) {
        assert_pairs_equal_singles(chain, grid);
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
    fn times_are_the_grids_exactly_at_every_block_and_half() {
        // Lengths whose halves fall at even and odd places of a block, short grids, and
        // a single instant.
        let chain = load(BUILTIN[0].source).unwrap();
        let mut out = Trajectory::default();
        for m in [0, 1, 2, 126, 127, 128, 255, 256, 257, 302, 303, 1000, 1001] {
            let grid = TimeGrid::new(1.0, 0.001, 1.0 + f64::from(m) * 0.001).unwrap();
            for grid in [grid, TimeGrid::single(2.5)] {
                assert_pairs_equal_singles(&chain, &grid);
                chain.sample_into(&grid, &mut out).unwrap();
                assert_eq!(out.len(), grid.len());
                for k in 0..grid.len() {
                    assert_eq!(out.t[k].to_bits(), grid.time(k).to_bits(), "{m}: {k}");
                }
            }
        }
    }

    #[test]
    fn a_non_finite_sample_in_a_later_block_stops_there() {
        // sqrt of a negative number from t = 1.31 on: sample 131, the second lane of a
        // pair in the second block.
        let chain = one_joint("[1, 0, 0]", (1.305, -1.0), r#""Rz(q)", "Tx(sqrt(q))""#);
        let grid = TimeGrid::new(0.0, 0.01, 3.0).unwrap();
        let (t, out) = stops(&chain, &grid);
        assert_eq!(t, grid.time(131));
        assert_eq!(out.len(), 131);
        let (mut joints, mut stack) = (Vec::new(), Vec::new());
        let p = chain.point_at(grid.time(130), &mut joints, &mut stack);
        assert!(out.r[130].abs_diff_eq(p.r, 1e-12), "{} {}", out.r[130], p.r);
    }

    #[test]
    fn huge_finite_coordinates_are_not_taken_for_an_overflow() {
        // x + y overflows, each coordinate does not: every sample is kept.
        let chain = one_joint("[1.5e308, 1.5e308, 0]", (0.0, 1.0), r#""Tz(q)""#);
        let grid = TimeGrid::new(0.0, 0.25, 2.0).unwrap();
        let traj = chain.sample(&grid).unwrap();
        assert_eq!(traj.len(), grid.len());
        assert_eq!(traj.r[8].x, 1.5e308);
        assert_eq!(traj.r[8].z, 2.0);
    }

    #[test]
    fn a_non_finite_sample_stops_with_its_time() {
        let chain = one_joint("[1, 0, 0]", (-1.0, 1.0), r#""Tx(1/q)""#);
        let (t, out) = stops(&chain, &TimeGrid::new(0.0, 0.25, 2.0).unwrap());
        assert_eq!(t, 1.0);
        assert_eq!(out.len(), 4);
    }

    /// A chain with the point M at `point` and one joint `q = q0 + omega·t`, its one
    /// transform's operations `ops`.
    fn one_joint(point: &str, (q0, omega): (f64, f64), ops: &str) -> Chain {
        load(&format!(
            "chainlab = 1\nname = \"x\"\npoint = {point}\n[[joints]]\nname = \"q\"\n\
             motion = {{ law = \"linear\", q0 = {q0}, omega = {omega} }}\n[[transforms]]\nops = [{ops}]\n"
        ))
        .unwrap()
    }

    /// The time sampling `grid` stops at (pairs of lanes and single samples agreeing),
    /// and the samples kept before it.
    fn stops(chain: &Chain, grid: &TimeGrid) -> (f64, Trajectory) {
        assert_pairs_equal_singles(chain, grid);
        let mut out = Trajectory::default();
        let err = chain.sample_into(grid, &mut out).unwrap_err();
        (err.t, out)
    }
}
