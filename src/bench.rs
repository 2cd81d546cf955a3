//! The cases of the in-browser bench page (and of any other harness): each is a piece of
//! work a student's action triggers, with the goal it has to meet. The page times them
//! with `performance.now()`; `benches/` times the same work natively with criterion.

use std::hint::black_box;

use crate::kinematics::{TimeGrid, Trajectory};
use crate::model::load_builtin;
use crate::symbolic::SymbolicChain;

/// One piece of work to time.
pub struct Case {
    /// What is timed, e.g. `trajectory rr-paper 29001 samples`.
    pub name: String,
    /// The goal in milliseconds, if the issue sets one.
    pub goal_ms: Option<f64>,
    run: Box<dyn FnMut()>,
}

impl Case {
    /// A case that times `run`.
    #[must_use]
    pub fn new(name: impl Into<String>, goal_ms: Option<f64>, run: Box<dyn FnMut()>) -> Self {
        Self {
            name: name.into(),
            goal_ms,
            run,
        }
    }

    /// Runs the work once.
    pub fn run(&mut self) {
        (self.run)();
    }
}

/// Timings of one case.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Stats {
    /// The case's name.
    pub name: String,
    /// The median run, in milliseconds.
    pub median_ms: f64,
    /// The fastest run, in milliseconds.
    pub min_ms: f64,
    /// How many runs were timed.
    pub runs: usize,
    /// The goal, if any.
    pub goal_ms: Option<f64>,
}

/// Every case. Models that fail to load (which the tests rule out) are left out.
#[must_use]
pub fn cases() -> Vec<Case> {
    let mut out = Vec::new();
    let paper_grid = TimeGrid::new(1.0, 0.001, 30.0).ok();
    for model in ["rr-paper", "rtt-paper"] {
        if let (Ok(chain), Some(grid)) = (load_builtin(model), paper_grid) {
            let mut buffer = Trajectory::default();
            out.push(Case {
                name: format!("trajectory {model}, 29,001 samples, r v a (reused buffers)"),
                goal_ms: (model == "rr-paper").then_some(1.0),
                run: Box::new(move || {
                    let _ = black_box(chain.sample_into(&grid, &mut buffer));
                }),
            });
        }
    }
    if let (Ok(chain), Some(grid)) = (load_builtin("rr-paper"), paper_grid) {
        // The student's own r_1M (conventional arm for the paper's one) drawn as a curve.
        let typed: Vec<String> = [
            "l2*cos(q1) + l3*cos(q1+q2)",
            "l2*sin(q1) + l3*sin(q1+q2)",
            "0",
            "1",
        ]
        .map(String::from)
        .to_vec();
        let naming = crate::symbolic::Naming::labels(&chain);
        let answer = crate::workbench::DrawnAnswer::compile(&chain, &typed, &naming, false);
        out.push(Case {
            name: "student's r_1M drawn: 29,001 samples of 3 typed entries".into(),
            goal_ms: Some(5.0),
            run: Box::new(move || {
                black_box(answer.sample_vector(&chain, &grid));
            }),
        });
    }
    if let Ok(chain) = load_builtin("rr-paper") {
        out.push(Case {
            name: "evaluate rr-paper at one time (every matrix, r v a)".into(),
            goal_ms: None,
            run: Box::new(move || {
                let _ = black_box(chain.evaluate(black_box(2.5)));
            }),
        });
    }
    if let Ok(chain) = load_builtin("puma560") {
        out.push(Case {
            name: "symbolic puma560: chain, r v a, simplified text".into(),
            goal_ms: Some(50.0),
            run: Box::new(move || {
                if let Ok(s) = SymbolicChain::new(&chain) {
                    let mut chars = 0;
                    for v in [s.r_1m(), s.v_1m(), s.a_1m()] {
                        for e in v.entries() {
                            chars += e.to_string().len();
                        }
                    }
                    black_box(chars);
                }
            }),
        });
    }
    out
}

/// Times `case` with the clock `now` (milliseconds). Runs are batched so that one timed
/// batch lasts at least 2 ms (browsers coarsen `performance.now()` to 0.1 ms); then
/// batches are timed until both `min_runs` batches and `min_total_ms` have passed (at
/// most 10,000 batches). The statistics are per run.
pub fn measure(
    case: &mut Case,
    now: &dyn Fn() -> f64,
    min_runs: usize,
    min_total_ms: f64,
) -> Stats {
    let mut reps = 1usize;
    loop {
        let t0 = now();
        for _ in 0..reps {
            case.run();
        }
        if now() - t0 >= 2.0 || reps >= 1 << 20 {
            break;
        }
        reps *= 2;
    }
    let mut times = Vec::new();
    let start = now();
    while times.len() < 10_000 && (times.len() < min_runs || now() - start < min_total_ms) {
        let t0 = now();
        for _ in 0..reps {
            case.run();
        }
        #[allow(clippy::cast_precision_loss)] // ok: reps ≤ 2^20
        times.push((now() - t0) / reps as f64);
    }
    times.sort_by(f64::total_cmp);
    Stats {
        name: case.name.clone(),
        median_ms: times.get(times.len() / 2).copied().unwrap_or(f64::NAN),
        min_ms: times.first().copied().unwrap_or(f64::NAN),
        runs: times.len() * reps,
        goal_ms: case.goal_ms,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_case_runs_and_is_timed() {
        let clock = std::time::Instant::now();
        let now = move || clock.elapsed().as_secs_f64() * 1e3;
        let mut all = cases();
        assert_eq!(all.len(), 5);
        for case in &mut all {
            let s = measure(case, &now, 3, 0.0);
            assert!(s.runs >= 3, "{s:?}");
            assert!(s.min_ms <= s.median_ms && s.median_ms.is_finite(), "{s:?}");
        }
    }
}
