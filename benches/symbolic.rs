//! The exact symbolic product of the PUMA 560 (six standard DH rows): every matrix,
//! r_1M, v_1M, a_1M, and their readable renderings. Goal: under 20 ms natively.
//! Results: BENCHMARKS.md; sympy's time for the same work: benches/sympy_reference.py.

use std::hint::black_box;

use chainlab::model::load_builtin;
use chainlab::symbolic::SymbolicChain;
use criterion::{criterion_group, criterion_main, Criterion};

fn symbolic(c: &mut Criterion) {
    let mut group = c.benchmark_group("symbolic");
    for model in ["rr-paper", "rtt-paper", "puma560"] {
        let Ok(chain) = load_builtin(model) else {
            continue;
        };
        group.bench_function(format!("{model}/chain+r,v,a+render"), |b| {
            b.iter(|| {
                let Ok(s) = SymbolicChain::new(black_box(&chain)) else {
                    return 0;
                };
                let mut chars = 0;
                for v in [s.r_1m(), s.v_1m(), s.a_1m()] {
                    for e in v.entries() {
                        chars += e.to_string().len();
                    }
                }
                black_box(chars)
            });
        });
    }
    group.finish();
}

criterion_group!(benches, symbolic);
criterion_main!(benches);
