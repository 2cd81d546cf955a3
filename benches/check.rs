//! One answer check of a whole 4×4 matrix (issue 3's goal: under 1 ms), for typical
//! student answers, and the worst case: the PUMA 560's whole T_17 with one wrong entry.
//! Results: BENCHMARKS.md.

use std::hint::black_box;

use chainlab::check::{Answer, Checker, CheckerOptions};
use chainlab::model::load_builtin;
use chainlab::steps::Shape;
use chainlab::symbolic::SymbolicChain;
use criterion::{criterion_group, criterion_main, Criterion};

const FIG3_T13: &str = "T13 =
[ cos(q1)*cos(q2)-sin(q1)*sin(q2), -cos(q1)*sin(q2)-sin(q1)*cos(q2), 0,
cos(q1)*cos(q2)*l2-sin(q1)*sin(q2)*l2]
[ sin(q1)*cos(q2)+cos(q1)*sin(q2), cos(q1)*cos(q2)-sin(q1)*sin(q2), 0,
sin(q1)*cos(q2)*l2+cos(q1)*sin(q2)*l2]
[ 0, 0, 1, 0]
[ 0, 0, 0, 1]";

fn check(c: &mut Criterion) {
    let mut group = c.benchmark_group("check");
    let cases = [
        ("rr-paper", true, "T_13", "fig3-correct", FIG3_T13.to_string()),
        (
            "rr-paper",
            true,
            "T_13",
            "reversed-order",
            "[cos(q1+q2) -sin(q1+q2) 0 l2*cos(q2); sin(q1+q2) cos(q1+q2) 0 l2*sin(q2); 0 0 1 0; 0 0 0 1]".to_string(),
        ),
        (
            "puma560",
            false,
            "T_12",
            "correct",
            "[cos(q1) 0 sin(q1) 0; sin(q1) 0 -cos(q1) 0; 0 1 0 0; 0 0 0 1]".to_string(),
        ),
        (
            "puma560",
            false,
            "T_12",
            "degrees",
            "[cos(q1) -sin(q1)*cos(90) sin(q1)*sin(90) 0; sin(q1) cos(q1)*cos(90) -cos(q1)*sin(90) 0; 0 sin(90) cos(90) 0; 0 0 0 1]".to_string(),
        ),
        // The slips in differentiating, looked for in every wrong entry.
        (
            "rr-paper",
            true,
            "v_1M",
            "chain-factor-missing",
            "[-(l2+l3)*sin(q1+q2); (l2+l3)*cos(q1+q2); 0; 0]".to_string(),
        ),
        (
            "rtt-paper",
            true,
            "a_1M",
            "rates-constant",
            "[(-(d4 + q3)*q1_dot^2)*cos(q1) - 2*q3_dot*q1_dot*sin(q1); 2*q3_dot*q1_dot*cos(q1) - (d4 + q3)*q1_dot^2*sin(q1); 0; 0]".to_string(),
        ),
        (
            "rr-paper",
            true,
            "r_1M",
            "substituted",
            "[0.7*cos(q1+q2); 0.7*sin(q1+q2); 0; 1]".to_string(),
        ),
    ];
    for (model, labels, step_name, what, text) in cases {
        let Ok(chain) = load_builtin(model) else {
            continue;
        };
        let Ok(symbolic) = SymbolicChain::new(&chain) else {
            continue;
        };
        let checker = Checker::new(
            &chain,
            &symbolic,
            CheckerOptions {
                labels,
                ..CheckerOptions::default()
            },
        );
        let Some(step) = checker.step(step_name) else {
            continue;
        };
        let Ok(answer) = Answer::from_text(&text, step.shape()) else {
            continue;
        };
        group.bench_function(format!("{model}/{step_name}/{what}"), |b| {
            b.iter(|| black_box(checker.check(&step, black_box(&answer))));
        });
    }
    // The worst case: every entry of the PUMA's T_17 (8 KB of text), one sign wrong.
    if let Ok(chain) = load_builtin("puma560") {
        if let Ok(symbolic) = SymbolicChain::new(&chain) {
            let checker = Checker::new(&chain, &symbolic, CheckerOptions::default());
            if let Some(step) = checker.step("T_17") {
                if let Some(reference) = symbolic.partial().last() {
                    let mut rows: Vec<Vec<String>> = reference
                        .rows()
                        .iter()
                        .map(|r| r.iter().map(ToString::to_string).collect())
                        .collect();
                    rows[0][3] = format!("-({})", rows[0][3]);
                    let text = rows
                        .iter()
                        .map(|r| r.join(", "))
                        .collect::<Vec<_>>()
                        .join("\n");
                    if let Ok(answer) = Answer::from_text(&text, Shape::Matrix) {
                        group.sample_size(20);
                        group.bench_function("puma560/T_17/one-sign-wrong", |b| {
                            b.iter(|| black_box(checker.check(&step, black_box(&answer))));
                        });
                    }
                }
            }
        }
    }
    group.finish();
}

criterion_group!(benches, check);
criterion_main!(benches);
