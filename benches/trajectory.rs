//! Trajectory sampling (r_1M, v_1M, a_1M) for the paper's models and the PUMA 560.
//! Results and the machine they ran on: BENCHMARKS.md.

use std::hint::black_box;

use chainlab::kinematics::TimeGrid;
use chainlab::model::load_builtin;
use criterion::{criterion_group, criterion_main, Criterion};

fn sampling(c: &mut Criterion) {
    let paper = TimeGrid::new(1.0, 0.001, 30.0).ok();
    let million = TimeGrid::new(0.0, 0.00003, 29.99997).ok();
    let mut group = c.benchmark_group("trajectory");
    group.sample_size(30);
    for model in ["rr-paper", "rtt-paper", "puma560"] {
        let Ok(chain) = load_builtin(model) else {
            continue;
        };
        for (label, grid) in [("29001", paper), ("1000000", million)] {
            let Some(grid) = grid else { continue };
            if model == "puma560" && label == "1000000" {
                continue;
            }
            group.bench_function(format!("{model}/{label}"), |b| {
                b.iter(|| black_box(chain.sample(black_box(&grid))));
            });
            let mut out = chainlab::kinematics::Trajectory::default();
            group.bench_function(format!("{model}/{label}/reused-buffers"), |b| {
                b.iter(|| black_box(chain.sample_into(black_box(&grid), &mut out)));
            });
        }
    }
    group.finish();
    let mut single = c.benchmark_group("evaluate");
    for model in ["rr-paper", "puma560"] {
        let Ok(chain) = load_builtin(model) else {
            continue;
        };
        single.bench_function(model, |b| {
            b.iter(|| black_box(chain.evaluate(black_box(2.5))))
        });
    }
    single.finish();
}

criterion_group!(benches, sampling);
criterion_main!(benches);
