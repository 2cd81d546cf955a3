#![allow(clippy::unwrap_used, clippy::expect_used)]
//! The answer checker: correct answers written in many equivalent ways are accepted (the
//! paper's Fig. 3 text with q1/q2 labels, eqs. 16–19 as printed, the PUMA 560's T_12),
//! each diagnosis is produced by a constructed wrong answer, every diagnosis that is made
//! is independently true, and no input panics.

use crate::support::paper::{EQ17, EQ18, EQ19};
use chainlab::check::*;
use chainlab::expr::parse;
use chainlab::kinematics::Chain;
use chainlab::model::load_builtin;
use chainlab::steps::{find, steps, Shape, Step};
use chainlab::symbolic::{
    equivalent_to_form, CheckOptions, DecidedBy, Form, Naming, SymbolicChain,
};
use proptest::prelude::*;

// ---------------------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------------------

/// A model and its symbolic chain, leaked so checkers can borrow them for the test.
fn model(name: &str) -> &'static (Chain, SymbolicChain) {
    let chain = load_builtin(name).unwrap();
    let symbolic = SymbolicChain::new(&chain).unwrap();
    Box::leak(Box::new((chain, symbolic)))
}

fn checker(name: &str, labels: bool) -> Checker<'static> {
    let (chain, symbolic) = model(name);
    Checker::new(
        chain,
        symbolic,
        CheckerOptions {
            labels,
            ..CheckerOptions::default()
        },
    )
}

fn step(c: &Checker<'_>, name: &str) -> Step {
    c.step(name).unwrap_or_else(|| panic!("no step {name}"))
}

fn matrix(text: &str) -> Answer {
    Answer::from_text(text, Shape::Matrix).unwrap_or_else(|e| panic!("{text}: {e}"))
}

fn vector(text: &str) -> Answer {
    Answer::from_text(text, Shape::Vector).unwrap_or_else(|e| panic!("{text}: {e}"))
}

fn run(c: &Checker<'_>, name: &str, answer: &Answer) -> StepCheck {
    c.check(&step(c, name), answer).unwrap()
}

/// Every entry is correct, decided exactly.
#[track_caller]
fn all_exact(c: &Checker<'_>, name: &str, answer: &Answer) {
    let r = run(c, name, answer);
    for e in &r.entries {
        assert!(
            matches!(
                e.verdict,
                EntryVerdict::Correct {
                    decided_by: DecidedBy::Exact
                }
            ),
            "{name} {}: {} → {}",
            e.position,
            e.text,
            e.verdict.summary()
        );
    }
    assert!(r.diagnoses.is_empty(), "{name}: {:?}", r.diagnoses);
}

/// The verdict of one entry given alone.
fn entry(c: &Checker<'_>, name: &str, position: Position, text: &str) -> EntryVerdict {
    run(c, name, &Answer::scalar(position, text))
        .entries
        .remove(0)
        .verdict
}

#[track_caller]
fn accepted(c: &Checker<'_>, name: &str, position: Position, text: &str) {
    let v = entry(c, name, position, text);
    assert!(
        v.is_correct(),
        "{name} {position}: {text} → {}",
        v.summary()
    );
}

/// The diagnoses of a wrong entry given alone.
#[track_caller]
fn wrong(c: &Checker<'_>, name: &str, position: Position, text: &str) -> Vec<Diagnosis> {
    match entry(c, name, position, text) {
        EntryVerdict::Wrong { diagnoses, .. } => diagnoses,
        other => panic!("{name} {position}: {text} should be wrong: {other:?}"),
    }
}

fn messages(d: &[Diagnosis]) -> Vec<String> {
    d.iter().map(ToString::to_string).collect()
}

const fn m(r: usize, c: usize) -> Position {
    Position::Matrix(r - 1, c - 1)
}

const fn v(r: usize) -> Position {
    Position::Vector(r - 1)
}

// The paper's printed formulas.
const FIG3_T13: &str = "T13 =
[ cos(q1)*cos(q2)-sin(q1)*sin(q2), -cos(q1)*sin(q2)-sin(q1)*cos(q2), 0,
cos(q1)*cos(q2)*l2-sin(q1)*sin(q2)*l2]
[ sin(q1)*cos(q2)+cos(q1)*sin(q2), cos(q1)*cos(q2)-sin(q1)*sin(q2), 0,
sin(q1)*cos(q2)*l2+cos(q1)*sin(q2)*l2]
[ 0, 0, 1, 0]
[ 0, 0, 0, 1]";
const FIG3_X1M: &str = "(cos(q1)*cos(q2)-sin(q1)*sin(q2))*l3+cos(q1)*cos(q2)*l2-sin(q1)*sin(q2)*l2";
const FIG3_Y1M: &str = "(sin(q1)*cos(q2)+cos(q1)*sin(q2))*l3+sin(q1)*cos(q2)*l2+cos(q1)*sin(q2)*l2";

// ---------------------------------------------------------------------------------------
// Correct answers, written in many ways, are accepted
// ---------------------------------------------------------------------------------------

#[test]
fn rr_paper_fig3_text_with_labels_is_accepted() {
    let c = checker("rr-paper", true);
    all_exact(
        &c,
        "T_12",
        &matrix("T12=[cos(q1) -sin(q1) 0 0;sin(q1) cos(q1) 0 0;0 0 1 0;0 0 0 1]"),
    );
    all_exact(
        &c,
        "T_23[1]",
        &matrix("T23r =\n[ cos(q2), -sin(q2), 0, 0]\n[ sin(q2), cos(q2), 0, 0]\n[ 0, 0, 1, 0]\n[ 0, 0, 0, 1]"),
    );
    all_exact(
        &c,
        "T_23[2]",
        &matrix("T23t=[1 0 0 l2;0 1 0 0;0 0 1 0;0 0 0 1]"),
    );
    all_exact(
        &c,
        "T_23",
        &matrix("[ cos(q2), -sin(q2), 0, cos(q2)*l2]\n[ sin(q2), cos(q2), 0, sin(q2)*l2]\n[ 0, 0, 1, 0]\n[ 0, 0, 0, 1]"),
    );
    all_exact(&c, "T_13", &matrix(FIG3_T13));
    all_exact(
        &c,
        "r_1M",
        &vector(&format!("r1M =\n{FIG3_X1M}\n{FIG3_Y1M}\n0\n1")),
    );
    accepted(&c, "r_1M", v(1), FIG3_X1M);
    accepted(&c, "r_1M", v(2), FIG3_Y1M);
    accepted(&c, "r_1M", v(3), "0");
}

#[test]
fn rr_paper_equivalent_writings_are_accepted() {
    for labels in [false, true] {
        let c = checker("rr-paper", labels);
        let (a, b) = if labels {
            ("q1", "q2")
        } else {
            ("phi2", "phi3")
        };
        let w = |t: &str| t.replace("A", a).replace("B", b);
        for text in [
            "(l2+l3)*cos(A+B)",
            "l2*cos(A + B) + l3*cos(A + B)",
            "(cos(A)*cos(B) - sin(A)*sin(B))*(l2 + l3)",
            "cos(B + A)*l3 + l2*cos(A+B)",
            "(l2 + l3)*sin(A + B + pi/2)",
            "(l2 + l3)*cos(-A - B)",
            "l2*cos(A).*cos(B) - l2*sin(A).*sin(B) + l3*cos(A + B)",
            "((l2 + l3)*cos(A + B))*(sin(A)^2 + cos(A)^2)",
            "0.5*(2*l2 + 2*l3)*cos(A + B)",
        ] {
            accepted(&c, "r_1M", v(1), &w(text));
        }
        for text in [
            "(l2+l3)*sin(A+B)",
            "sin(A)*cos(B)*(l2 + l3) + cos(A)*sin(B)*(l3 + l2)",
            "-(l2 + l3)*cos(A + B + pi/2)",
        ] {
            accepted(&c, "r_1M", v(2), &w(text));
        }
        // The folded T_13, pasted in MATLAB syntax with and without commas.
        all_exact(
            &c,
            "T_13",
            &matrix(&w("[cos(A+B) -sin(A+B) 0 l2*cos(A+B); sin(A+B) cos(A+B) 0 l2*sin(A+B); 0 0 1 0; 0 0 0 1]")),
        );
        all_exact(
            &c,
            "T_13",
            &matrix(&w("[cos(A + B), -sin(A + B), 0, l2*cos(A + B)\nsin(A + B), cos(A + B), 0, l2*sin(A + B)\n0, 0, 1, 0\n0, 0, 0, 1]")),
        );
        all_exact(
            &c,
            "v_1M",
            &vector(&w(
                "[-(l2 + l3)*(A_dot + B_dot)*sin(A + B) (l2 + l3)*(A_dot + B_dot)*cos(A + B) 0 0]'",
            )),
        );
        all_exact(
            &c,
            "a_1M",
            &Answer::vector([
                w("-(l2 + l3)*(A_ddot + B_ddot)*sin(A + B) - (l2 + l3)*(A_dot + B_dot)^2*cos(A + B)"),
                w("(l2 + l3)*(A_ddot + B_ddot)*cos(A + B) - (l2 + l3)*(A_dot + B_dot)^2*sin(A + B)"),
                "0".into(),
                "0".into(),
            ]),
        );
    }
    // With labels, the chain's names are still accepted, even mixed with labels.
    let c = checker("rr-paper", true);
    accepted(&c, "r_1M", v(1), "(l2 + l3)*cos(phi2 + q2)");
}

#[test]
fn rtt_paper_eqs_16_to_19_as_printed_are_accepted() {
    let c = checker("rtt-paper", false);
    // Eq. (16): the product T_12·T_23·T_34 before r_4M.
    all_exact(
        &c,
        "T_14",
        &matrix("[cos(phi12) -sin(phi12) 0 eta34*cos(phi12); sin(phi12) cos(phi12) 0 eta34*sin(phi12); 0 0 1 xi23; 0 0 0 1]"),
    );
    all_exact(&c, "r_1M", &Answer::vector(EQ17));
    all_exact(&c, "v_1M", &Answer::vector(EQ18));
    all_exact(&c, "a_1M", &Answer::vector(EQ19));
    // The same with the generalised coordinates q1 = phi12, q2 = xi23, q3 = eta34.
    let c = checker("rtt-paper", true);
    let q = |t: &str| {
        t.replace("phi12", "q1")
            .replace("xi23", "q2")
            .replace("eta34", "q3")
    };
    all_exact(&c, "r_1M", &Answer::vector(EQ17.map(q)));
    all_exact(&c, "v_1M", &Answer::vector(EQ18.map(q)));
    all_exact(&c, "a_1M", &Answer::vector(EQ19.map(q)));
}

#[test]
fn puma560_t12_is_accepted_as_dh_writes_it() {
    let c = checker("puma560", false);
    // T_12 = T_Z6(q1)·T_Z3(0)·T_Z1(0)·T_Z4(pi/2): the standard DH matrix with α = π/2.
    all_exact(
        &c,
        "T_12",
        &matrix("[cos(q1) -sin(q1)*cos(pi/2) sin(q1)*sin(pi/2) 0*cos(q1); sin(q1) cos(q1)*cos(pi/2) -cos(q1)*sin(pi/2) 0*sin(q1); 0 sin(pi/2) cos(pi/2) 0; 0 0 0 1]"),
    );
    all_exact(
        &c,
        "T_12",
        &matrix("[cos(q1) 0 sin(q1) 0; sin(q1) 0 -cos(q1) 0; 0 1 0 0; 0 0 0 1]"),
    );
    all_exact(
        &c,
        "T_12[4]",
        &matrix("[1 0 0 0; 0 cos(pi/2) -sin(pi/2) 0; 0 sin(pi/2) cos(pi/2) 0; 0 0 0 1]"),
    );
    all_exact(
        &c,
        "T_23",
        &matrix("[cos(q2) -sin(q2) 0 0.4318*cos(q2); sin(q2) cos(q2) 0 0.4318*sin(q2); 0 0 1 0; 0 0 0 1]"),
    );
}

#[test]
fn entries_outside_the_exact_class_are_decided_numerically() {
    let c = checker("rr-paper", false);
    match entry(&c, "T_23", m(1, 4), "sqrt(l2^2)*cos(phi3)") {
        EntryVerdict::Correct {
            decided_by: DecidedBy::Numeric { points },
        } => assert!(points >= 8),
        other => panic!("{other:?}"),
    }
    accepted(&c, "T_23", m(2, 4), "tan(phi3)*cos(phi3)*l2");
    // |cos| is not cos: rejected at a point.
    let v = entry(&c, "T_23", m(1, 1), "sqrt(cos(phi3)^2)");
    assert!(
        matches!(
            v,
            EntryVerdict::Wrong {
                decided_by: DecidedBy::Numeric { .. },
                ..
            }
        ),
        "{v:?}"
    );
    // Nowhere finite: neither right nor wrong.
    assert!(matches!(
        entry(&c, "T_23", m(1, 4), "sqrt(-l2 - 1)"),
        EntryVerdict::Undecided { .. }
    ));
}

// ---------------------------------------------------------------------------------------
// Each diagnosis, from a constructed wrong answer
// ---------------------------------------------------------------------------------------

#[test]
fn the_sign_is_reversed() {
    let c = checker("rr-paper", true);
    let d = wrong(&c, "T_23", m(1, 2), "sin(q2)");
    assert!(d.contains(&Diagnosis::SignReversed), "{d:?}");
    assert_eq!(d[0].to_string(), "the sign of this entry is reversed");
    // A sign is never claimed for a correct zero or between unrelated entries.
    let d = wrong(&c, "T_23", m(1, 4), "l2*sin(q2)");
    assert!(!d.contains(&Diagnosis::SignReversed));
}

#[test]
fn a_term_is_missing() {
    let c = checker("rr-paper", true);
    // Canonical: one of the two terms of (l2 + l3)·cos(q1 + q2).
    let d = wrong(&c, "r_1M", v(1), "l3*cos(q1 + q2)");
    assert_eq!(messages(&d), ["missing: l2*cos(q1 + q2)"]);
    // As printed in Fig. 3: a product of single angles left out.
    let d = wrong(
        &c,
        "r_1M",
        v(1),
        "(cos(q1)*cos(q2)-sin(q1)*sin(q2))*l3+cos(q1)*cos(q2)*l2",
    );
    assert_eq!(messages(&d), ["missing: -l2*sin(q1)*sin(q2)"]);
    // Two terms.
    let d = wrong(&c, "r_1M", v(1), "cos(q1)*cos(q2)*(l2 + l3)");
    assert_eq!(
        messages(&d),
        ["missing: -l2*sin(q1)*sin(q2) - l3*sin(q1)*sin(q2)"]
    );
    // Eq. (19) has η̇·φ̇·sin φ twice; the student wrote it once.
    let c = checker("rtt-paper", false);
    let d = wrong(
        &c,
        "a_1M",
        v(1),
        "eta34_ddot*cos(phi12) - eta34_dot*phi12_dot*sin(phi12) - phi12_ddot*(d4 + eta34)*sin(phi12) - phi12_dot^2*(d4 + eta34)*cos(phi12)",
    );
    assert_eq!(messages(&d), ["missing: -eta34_dot*phi12_dot*sin(phi12)"]);
}

#[test]
fn a_term_is_extra() {
    let c = checker("rr-paper", true);
    let d = wrong(&c, "r_1M", v(1), "(l2+l3)*cos(q1+q2) + l2*cos(q1)");
    assert_eq!(messages(&d), ["extra: l2*cos(q1)"]);
    let d = wrong(&c, "T_13", m(1, 3), "l3");
    assert!(
        d.contains(&Diagnosis::Extra { terms: "l3".into() }),
        "{d:?}"
    );
}

#[test]
fn the_sign_of_a_term_is_reversed() {
    let c = checker("rtt-paper", false);
    let d = wrong(
        &c,
        "v_1M",
        v(1),
        "eta34_dot*cos(phi12) + (d4 + eta34)*phi12_dot*sin(phi12)",
    );
    // In v_1M that term is the derivative of cos, so its sign is said too.
    assert_eq!(
        messages(&d),
        [
            "the sign of the term -(d4 + eta34)*phi12_dot*sin(phi12) is reversed",
            "the derivative of cos has the wrong sign (d/dt cos(x) = −ẋ·sin(x), d/dt sin(x) = ẋ·cos(x))"
        ]
    );
    let c = checker("rr-paper", true);
    let d = wrong(&c, "T_13", m(1, 1), "cos(q1)*cos(q2)+sin(q1)*sin(q2)");
    assert!(
        messages(&d).contains(&"the sign of the term -sin(q1)*sin(q2) is reversed".into()),
        "{d:?}"
    );
}

#[test]
fn a_factor_is_missing_or_extra() {
    let c = checker("rr-paper", true);
    let d = wrong(&c, "T_23", m(1, 4), "cos(q2)");
    assert_eq!(messages(&d), ["a factor is missing: l2"]);
    let d = wrong(&c, "T_23", m(2, 4), "l2*l3*sin(q2)");
    assert_eq!(messages(&d), ["an extra factor: l3"]);
}

#[test]
fn two_entries_are_swapped() {
    let c = checker("rr-paper", true);
    let r = run(
        &c,
        "r_1M",
        &Answer::vector(["(l2+l3)*sin(q1+q2)", "(l2+l3)*cos(q1+q2)", "0", "1"]),
    );
    assert_eq!(
        r.entries[0].verdict.diagnoses()[0],
        Diagnosis::Swapped { other: v(2) }
    );
    assert_eq!(
        r.entries[1].verdict.diagnoses()[0].to_string(),
        "this entry and the entry in row 1 are swapped"
    );
    // Alone, an entry can only be said to belong elsewhere.
    let d = wrong(&c, "T_13", m(1, 1), "sin(q1 + q2)");
    assert!(
        d.contains(&Diagnosis::BelongsAt { other: m(2, 1) }),
        "{d:?}"
    );
    // A 0 or a 1 belongs to many entries: never said.
    let d = wrong(&c, "T_13", m(1, 1), "0");
    assert!(d
        .iter()
        .all(|d| !matches!(d, Diagnosis::BelongsAt { .. } | Diagnosis::Swapped { .. })));
}

#[test]
fn the_rotation_block_is_transposed() {
    let c = checker("rr-paper", true);
    let r = run(
        &c,
        "T_13",
        &matrix("[cos(q1+q2) sin(q1+q2) 0 l2*cos(q1+q2); -sin(q1+q2) cos(q1+q2) 0 l2*sin(q1+q2); 0 0 1 0; 0 0 0 1]"),
    );
    assert!(r.diagnoses.contains(&StepDiagnosis::RotationTransposed));
    assert!(messages_of(&r.diagnoses)
        .contains(&"the rotation block is transposed: this is the inverse rotation".into()));
    assert_eq!(r.counts().wrong, 2);
    assert_eq!(
        r.entry(m(1, 2)).unwrap().verdict.diagnoses()[1],
        Diagnosis::Swapped { other: m(2, 1) }
    );
}

fn messages_of(d: &[StepDiagnosis]) -> Vec<String> {
    d.iter().map(ToString::to_string).collect()
}

#[test]
fn the_product_is_in_the_reversed_order() {
    let c = checker("rr-paper", true);
    // T_13 = T_12·T_23 taken as T_23·T_12.
    let r = run(
        &c,
        "T_13",
        &matrix("[cos(q1+q2) -sin(q1+q2) 0 l2*cos(q2); sin(q1+q2) cos(q1+q2) 0 l2*sin(q2); 0 0 1 0; 0 0 0 1]"),
    );
    assert_eq!(
        messages_of(&r.diagnoses),
        ["this is T_23·T_12: the order of the product is reversed"]
    );
    assert_eq!(
        messages(r.entry(m(1, 4)).unwrap().verdict.diagnoses()),
        ["this is T_23·T_12: the order of the product is reversed"]
    );
    // T_23 = T_Z6(phi3)·T_Z1(l2) taken as T_Z1(l2)·T_Z6(phi3).
    let r = run(
        &c,
        "T_23",
        &matrix("[cos(q2) -sin(q2) 0 l2; sin(q2) cos(q2) 0 0; 0 0 1 0; 0 0 0 1]"),
    );
    assert_eq!(
        messages_of(&r.diagnoses),
        ["this is T_Z1(l2)·T_Z6(q2): the order of the product is reversed"]
    );
    // r_1M = T_23·T_12·r_3M.
    let r = run(
        &c,
        "r_1M",
        &Answer::vector([
            "l2*cos(q2) + l3*cos(q1 + q2)",
            "l2*sin(q2) + l3*sin(q1 + q2)",
            "0",
            "1",
        ]),
    );
    assert_eq!(
        messages_of(&r.diagnoses),
        ["this is T_23·T_12·r_3M: the order of the product is reversed"]
    );
    // The R-T-T's T_14 reversed: T_34·T_23·T_12 (and, equally, T_34·T_13).
    let c = checker("rtt-paper", false);
    let r = run(
        &c,
        "T_14",
        &matrix("[cos(phi12) -sin(phi12) 0 eta34; sin(phi12) cos(phi12) 0 0; 0 0 1 xi23; 0 0 0 1]"),
    );
    assert_eq!(
        messages_of(&r.diagnoses),
        [
            "this is T_34·T_23·T_12: the order of the product is reversed",
            "this is T_34·T_13: the order of the product is reversed"
        ]
    );
    // One coincidental entry is not evidence: T_23 with the rotation simply forgotten
    // has the reversed product's l2, but no reversed-order claim is made for it.
    let c = checker("rr-paper", true);
    let r = run(&c, "T_23", &matrix("[1 0 0 l2; 0 1 0 0; 0 0 1 0; 0 0 0 1]"));
    assert!(r
        .entries
        .iter()
        .flat_map(|e| e.verdict.diagnoses())
        .all(|d| !matches!(d, Diagnosis::ReversedOrder { .. })));
    assert_eq!(
        messages_of(&r.diagnoses),
        ["this is T_Z1(l2): T_Z6(q2) is missing from the product"]
    );
}

#[test]
fn a_factor_of_the_product_is_missing() {
    let c = checker("rr-paper", true);
    let r = run(
        &c,
        "r_1M",
        &Answer::vector(["l3*cos(q1)", "l3*sin(q1)", "0", "1"]),
    );
    assert_eq!(
        messages_of(&r.diagnoses),
        ["this is T_12·r_3M: T_23 is missing from the product"]
    );
}

#[test]
fn the_angle_has_the_wrong_direction() {
    let c = checker("rr-paper", true);
    // One angle: φ2 → −φ2 in the whole matrix.
    let r = run(
        &c,
        "T_13",
        &matrix("[cos(q2-q1) -sin(q2-q1) 0 l2*cos(q2-q1); sin(q2-q1) cos(q2-q1) 0 l2*sin(q2-q1); 0 0 1 0; 0 0 0 1]"),
    );
    assert_eq!(
        messages_of(&r.diagnoses),
        ["the angle q1 has the wrong direction: this is the matrix for −q1"]
    );
    assert_eq!(
        messages(r.entry(m(2, 4)).unwrap().verdict.diagnoses()),
        [
            "the angle q1 has the wrong direction: this is the entry for −q1",
            // l2·sin(q2 − q1) = l2·(sin q2 cos q1 − cos q2 sin q1): also true.
            "the sign of the term l2*sin(q1)*cos(q2) is reversed"
        ]
    );
    // Without labels the message names the chain's angle.
    let c = checker("rr-paper", false);
    let d = wrong(&c, "T_13", m(2, 4), "l2*sin(phi3 - phi2)");
    assert!(messages(&d)
        .contains(&"the angle phi2 has the wrong direction: this is the entry for −phi2".into()));
    // cos(phi3 − phi2) is the entry for −phi2 and also for −phi3: no angle is blamed.
    let d = wrong(&c, "T_13", m(1, 4), "l2*cos(phi3 - phi2)");
    assert!(
        d.iter()
            .all(|d| !matches!(d, Diagnosis::AngleReversed { .. })),
        "{d:?}"
    );
    // Velocities: the rates change sign with the angle.
    let c = checker("rtt-paper", false);
    let r = run(
        &c,
        "v_1M",
        &Answer::vector([
            "eta34_dot*cos(phi12) - (d4 + eta34)*phi12_dot*sin(phi12)",
            "-eta34_dot*sin(phi12) - (d4 + eta34)*phi12_dot*cos(phi12)",
            "xi23_dot",
            "0",
        ]),
    );
    assert_eq!(
        messages_of(&r.diagnoses),
        ["the angle phi12 has the wrong direction: this is the vector for −phi12"]
    );
}

#[test]
fn degrees_were_used_for_radians() {
    let c = checker("puma560", false);
    let r = run(
        &c,
        "T_12",
        &matrix("[cos(q1) -sin(q1)*cos(90) sin(q1)*sin(90) 0; sin(q1) cos(q1)*cos(90) -cos(q1)*sin(90) 0; 0 sin(90) cos(90) 0; 0 0 0 1]"),
    );
    assert_eq!(r.counts().wrong, 6);
    for e in r.entries.iter().filter(|e| e.verdict.is_wrong()) {
        assert_eq!(
            messages(e.verdict.diagnoses()),
            ["degrees used: write 90 degrees as pi/2"],
            "{}",
            e.text
        );
    }
    let c = checker("rr-paper", true);
    let d = wrong(&c, "T_13", m(2, 1), "cos(q1 + q2 - 90)");
    assert_eq!(messages(&d), ["degrees used: write 90 degrees as pi/2"]);
    let d = wrong(&c, "T_13", m(1, 1), "-cos(q1 + q2 + 180)");
    assert_eq!(messages(&d), ["degrees used: write 180 degrees as pi"]);
    // A degree-like number that is not the fix: no degree claim.
    let d = wrong(&c, "r_1M", v(1), "(l2+l3)*cos(q1+q2+90)");
    assert!(d.is_empty(), "{d:?}");
}

#[test]
fn sin_and_cos_are_swapped() {
    let c = checker("rr-paper", true);
    let d = wrong(&c, "r_1M", v(2), "(l2+l3)*cos(q1+q2)");
    assert!(d.contains(&Diagnosis::SinCosSwapped), "{d:?}");
    let d = wrong(&c, "T_23", m(2, 4), "cos(q2)*l2");
    assert!(d.contains(&Diagnosis::SinCosSwapped), "{d:?}");
}

#[test]
fn the_rotation_block_is_not_a_rotation() {
    let c = checker("rr-paper", true);
    let r = run(
        &c,
        "T_12",
        &matrix("[cos(q1) sin(q1) 0 0; sin(q1) -cos(q1) 0 0; 0 0 1 0; 0 0 0 1]"),
    );
    assert!(
        r.diagnoses.contains(&StepDiagnosis::Reflection),
        "{:?}",
        r.diagnoses
    );
    let r = run(
        &c,
        "T_12",
        &matrix("[cos(q1) -sin(q1) 0 0; sin(q1) sin(q1) 0 0; 0 0 1 0; 0 0 0 1]"),
    );
    assert_eq!(
        messages_of(&r.diagnoses),
        ["the rotation block is not a rotation: its columns are not orthonormal (RᵀR is not the identity)"]
    );
}

#[test]
fn the_last_row_and_the_last_entry() {
    let c = checker("rr-paper", true);
    let r = run(
        &c,
        "T_12",
        &matrix("[cos(q1) -sin(q1) 0 0; sin(q1) cos(q1) 0 0; 0 0 1 0; 0 0 1 1]"),
    );
    assert_eq!(
        messages_of(&r.diagnoses),
        ["the last row of a transformation matrix is [0 0 0 1]"]
    );
    let r = run(
        &c,
        "r_1M",
        &Answer::vector(["(l2+l3)*cos(q1+q2)", "(l2+l3)*sin(q1+q2)", "0", "0"]),
    );
    assert_eq!(
        messages_of(&r.diagnoses),
        ["the last entry of a position vector is 1"]
    );
    // "missing: 1" would say nothing the verdict does not.
    assert!(r.entries[3].verdict.diagnoses().is_empty());
}

/// An unknown symbol makes the entry unreadable (neither right nor wrong), at its column,
/// with how to write it.
#[track_caller]
fn unreadable(c: &Checker<'_>, step: &str, p: Position, text: &str) -> (usize, String) {
    match entry(c, step, p, text) {
        EntryVerdict::Unreadable { error } => (error.column, error.message.to_string()),
        other => panic!("{text}: {other:?}"),
    }
}

#[test]
fn unknown_symbols_are_named() {
    let c = checker("rr-paper", false);
    assert_eq!(
        unreadable(&c, "T_12", m(1, 1), "cos(q1)"),
        (5, "'q1' is not a symbol of this chain: it is the label of the joint phi2, so write phi2 or answer with labels".into())
    );
    assert_eq!(
        unreadable(&c, "T_23", m(1, 4), "l4*cos(phi3)"),
        (1, "'l4' is not a symbol of this chain (it has l2, l3, phi2 and phi3, and rates such as q_dot and q_ddot)".into())
    );
}

#[test]
fn display_names_are_read_as_the_chains_names() {
    for labels in [false, true] {
        let c = checker("rr-paper", labels);
        for text in ["cos(φ2)", "cos(φ₂)"] {
            assert!(entry(&c, "T_12", m(1, 1), text).is_correct(), "{text}");
        }
        assert!(entry(&c, "T_13", m(1, 4), "l2*cos(φ2 + φ3)").is_correct());
        assert!(entry(&c, "v_1M", v(1), "-(l2+l3)*(φ2_dot+φ3_dot)*sin(φ2+φ3)").is_correct());
        assert!(entry(&c, "T_12", m(1, 1), "cos(φ2 + 2*π)").is_correct());
        // A Greek name the chain does not have is unreadable at its column.
        let (column, message) = unreadable(&c, "T_12", m(1, 1), "cos(ψ2)");
        assert_eq!(column, 5);
        assert!(
            message.starts_with("'ψ2' is not a symbol of this chain"),
            "{message}"
        );
    }
    let c = checker("rtt-paper", true);
    assert!(entry(&c, "T_23", m(3, 4), "ξ23").is_correct());
}

/// One unknown symbol in a matrix: that entry is unreadable, the rest are checked, and
/// nothing is claimed about the rotation block that the unread entry belongs to.
#[test]
fn an_unknown_symbol_makes_no_claim_about_the_step() {
    let c = checker("rr-paper", true);
    let r = run(
        &c,
        "T_12",
        &matrix("[cos(ψ1) -sin(q1) 0 0; sin(q1) cos(q1) 0 0; 0 0 1 0; 0 0 0 1]"),
    );
    assert!(matches!(
        r.entries[0].verdict,
        EntryVerdict::Unreadable { .. }
    ));
    assert_eq!(r.counts().correct, 15);
    assert!(r.diagnoses.is_empty(), "{:?}", r.diagnoses);
    // With a wrong entry beside it, still no claim about the block.
    let r = run(
        &c,
        "T_12",
        &matrix("[cos(ψ1) -sin(q1) 0 0; sin(q1) cos(q2) 0 0; 0 0 1 0; 0 0 0 1]"),
    );
    assert!(
        !r.diagnoses.iter().any(|d| matches!(
            d,
            StepDiagnosis::NotOrthonormal
                | StepDiagnosis::Reflection
                | StepDiagnosis::RotationTransposed
        )),
        "{:?}",
        r.diagnoses
    );
}

#[test]
fn nothing_certain_means_only_not_correct() {
    let c = checker("rr-paper", true);
    let v = entry(&c, "r_1M", v(1), "l2*cos(q1) + l3*sin(q2)");
    assert_eq!(v.diagnoses(), &[]);
    assert_eq!(v.summary(), "this entry is not correct");
}

// ---------------------------------------------------------------------------------------
// Unreadable entries and garbage
// ---------------------------------------------------------------------------------------

#[test]
fn unreadable_entries_keep_the_text_and_say_where() {
    let c = checker("rr-paper", true);
    let r = run(
        &c,
        "r_1M",
        &Answer::vector(["(l2+l3)*cos(q1+q2", "   ", "0", "2q1"]),
    );
    let e = &r.entries[0];
    assert_eq!(e.text, "(l2+l3)*cos(q1+q2");
    match &e.verdict {
        EntryVerdict::Unreadable { error } => {
            assert_eq!(
                (error.column, error.message.to_string().as_str()),
                (12, "missing ')'")
            );
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(
        r.entries[1].verdict.summary(),
        "cannot read this entry: column 1: the entry is empty: write 0 for an entry that is zero"
    );
    assert_eq!(r.entries[1].text, "   ");
    assert!(matches!(
        r.entries[3].verdict,
        EntryVerdict::Unreadable { .. }
    ));
    assert_eq!(r.counts().unreadable, 3);
    assert!(!r.is_correct());
}

#[test]
fn wrong_shapes_are_errors_of_the_caller() {
    let c = checker("rr-paper", true);
    let err = c
        .check(
            &step(&c, "r_1M"),
            &matrix("[1 0 0 0;0 1 0 0;0 0 1 0;0 0 0 1]"),
        )
        .unwrap_err();
    assert_eq!(
        err.to_string(),
        "r_1M is a vector of 4 entries, not a 4×4 matrix"
    );
    assert!(Answer::from_text("[1 2; 3 4]", Shape::Matrix).is_err());
}

/// Checks `text` at every entry of rr-paper's T_13 and as a pasted matrix; asserts the
/// verdicts agree with the exact and numeric checks.
fn exercise(text: &str) {
    let (chain, symbolic) = model_cached();
    for labels in [false, true] {
        let c = Checker::new(
            chain,
            symbolic,
            CheckerOptions {
                labels,
                ..CheckerOptions::default()
            },
        );
        let t13 = find(chain, "T_13").unwrap();
        let reference = &symbolic.partial()[1];
        for p in Position::all(Shape::Matrix) {
            let r = c.check(&t13, &Answer::scalar(p, text)).unwrap();
            let e = &r.entries[0];
            assert_eq!(e.text, text);
            let expected = reference.get(p.row(), p.column().unwrap()).unwrap();
            agrees(&c, text, expected, &e.verdict);
        }
        if let Ok(answer) = Answer::from_text(text, Shape::Matrix) {
            let _ = c.check(&t13, &answer).unwrap();
        }
    }
}

/// Correct ⇒ the exact or numeric check says so too; wrong ⇒ it says different;
/// undecided ⇒ the entry really cannot be evaluated at enough points.
fn agrees(c: &Checker<'_>, text: &str, expected: &Form, verdict: &EntryVerdict) {
    let Ok(e) = parse(
        &text
            .replace(".*", " *")
            .replace("./", " /")
            .replace(".^", " ^"),
    ) else {
        assert!(
            matches!(verdict, EntryVerdict::Unreadable { .. }),
            "{text}: {verdict:?}"
        );
        return;
    };
    let e = c.naming().to_chain(&e);
    match verdict {
        EntryVerdict::Correct {
            decided_by: DecidedBy::Exact,
        } => assert_eq!(&Form::from_expr(&e).unwrap(), expected, "{text}"),
        EntryVerdict::Correct { .. } => {
            assert!(equivalent_to_form(&e, expected, &CheckOptions::default()).is_equivalent())
        }
        EntryVerdict::Wrong { .. } => {
            assert!(equivalent_to_form(&e, expected, &CheckOptions::default()).is_different())
        }
        // Undecided means: outside the exact class, and the entry has no finite value at
        // enough points to be compared. So it has no canonical form, and this file's own
        // arithmetic finds it not finite at some of its points too.
        EntryVerdict::Undecided { .. } => {
            assert!(
                Form::from_expr(&e).is_err(),
                "{text}: undecided in the exact class"
            );
            let finite = points(3)
                .iter()
                .chain(&points(4))
                .filter(|x| eval(&e, &|n| x.get(n).copied()).is_some_and(f64::is_finite))
                .count();
            assert!(
                finite < 16,
                "{text}: undecided, yet finite at each of 16 points"
            );
        }
        // Empty, or a symbol the chain does not have (then neither right nor wrong).
        EntryVerdict::Unreadable { error } => assert!(
            text.trim().is_empty()
                || (error
                    .message
                    .to_string()
                    .contains("is not a symbol of this chain")
                    && e.symbols().iter().any(|(n, _)| !defined(c, n))),
            "{text}: {verdict:?}"
        ),
    }
}

/// Whether the chain defines `name` (in the chain's names): a parameter, a joint or a
/// joint's rate, or t.
fn defined(c: &Checker<'_>, name: &str) -> bool {
    let chain = c.chain();
    let base = chainlab::symbolic::TimeDependence::split_derivative(name).0;
    name == "t"
        || chain.spec().parameters.iter().any(|p| p.name == name)
        || chain.joints().iter().any(|j| j.name == base)
}

fn model_cached() -> &'static (Chain, SymbolicChain) {
    static MODEL: std::sync::OnceLock<&'static (Chain, SymbolicChain)> = std::sync::OnceLock::new();
    MODEL.get_or_init(|| model("rr-paper"))
}

#[test]
fn odd_inputs_never_panic() {
    for text in [
        "",
        " ",
        "[",
        "]",
        "[[1]]",
        "((((",
        "cos(",
        "q1^99999999999",
        "(q1+q2)^1000",
        "cos(q1)^1000*sin(q2)^1000",
        "1/0",
        "0/0*q1",
        "1e308*1e308",
        "cos(1e300*q1)",
        "cos(q1 + 90)^2 + sin(q1+90)^2",
        "sin(90)*cos(180)*tan(270)",
        "q1_dddddot",
        "φ2",
        "-----------------q1",
        "T12 = [a b; c d]",
        "0.000000000000000000000000000000000000000001",
        "99999999999999999999999999999999999999999*q1",
        "q1.*q2./l2.^2",
    ] {
        exercise(text);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn random_text_never_panics(text in "\\PC{0,30}") {
        exercise(&text);
    }

    #[test]
    fn formula_like_text_never_panics(
        text in "(l2|l3|q1|q2|phi2|phi3|q1_dot|[0-9]|90|180|\\.|pi|[-+*/^,; ]|\\(|\\)|\\[|\\]|cos\\(|sin\\(|tan\\(|sqrt\\(){0,25}"
    ) {
        exercise(&text);
    }
}

// ---------------------------------------------------------------------------------------
// Every diagnosis made is true
// ---------------------------------------------------------------------------------------

/// A point of rr-paper's variables, in the chain's names (phi2, phi3, l2, l3, t).
type Point = std::collections::BTreeMap<String, f64>;

/// Evaluates `e` at `x` by its own arithmetic (not the checker's, nor the engine's).
fn eval(e: &chainlab::expr::Expr, x: &dyn Fn(&str) -> Option<f64>) -> Option<f64> {
    use chainlab::expr::{BinaryOp, Expr, Function};
    Some(match e {
        Expr::Number { value, .. } => *value,
        Expr::Pi { .. } => std::f64::consts::PI,
        Expr::Symbol { name, .. } => x(name)?,
        Expr::Neg { arg, .. } => -eval(arg, x)?,
        Expr::Binary(op, a, b) => {
            let (a, b) = (eval(a, x)?, eval(b, x)?);
            match op {
                BinaryOp::Add => a + b,
                BinaryOp::Sub => a - b,
                BinaryOp::Mul => a * b,
                BinaryOp::Div => a / b,
                BinaryOp::Pow => a.powf(b),
            }
        }
        Expr::Call { function, arg, .. } => {
            let a = eval(arg, x)?;
            match function {
                Function::Sin => a.sin(),
                Function::Cos => a.cos(),
                Function::Tan => a.tan(),
                Function::Sqrt => a.sqrt(),
            }
        }
    })
}

/// `text` (as the student writes it) evaluated at `x`: None when it does not parse or
/// names a symbol `x` lacks.
fn value_of(c: &Checker<'_>, text: &str, x: &Point) -> Option<f64> {
    let e = c.naming().to_chain(&parse(text).ok()?);
    eval(&e, &|n| x.get(n).copied())
}

/// rr-paper's T_13 (eq. 7, Fig. 3), typed by hand: a rotation by θ = φ2 + φ3 about z and
/// l2 along the turned x. `theta` is the angle of member 3.
fn t13_entry(p: Position, theta: f64, l2: f64) -> f64 {
    let (s, co) = theta.sin_cos();
    let m = [
        [co, -s, 0.0, l2 * co],
        [s, co, 0.0, l2 * s],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ];
    m[p.row()][p.column().unwrap()]
}

type M4 = [[f64; 4]; 4];

fn mul(a: &M4, b: &M4) -> M4 {
    std::array::from_fn(|r| std::array::from_fn(|k| (0..4).map(|j| a[r][j] * b[j][k]).sum()))
}

fn rot_z(a: f64) -> M4 {
    let (s, c) = a.sin_cos();
    [
        [c, -s, 0.0, 0.0],
        [s, c, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ]
}

fn along_x(d: f64) -> M4 {
    let mut m = rot_z(0.0);
    m[0][3] = d;
    m
}

/// A product as a diagnosis names it (`T_23·T_12`, `T_Z1(l2)·T_Z6(phi3)`), multiplied out
/// from rr-paper's matrices typed by hand (eqs. 4, 5); None for a factor not known here.
fn product_at(c: &Checker<'_>, product: &str, x: &Point) -> Option<M4> {
    let (q1, q2, l2) = (x["phi2"], x["phi3"], x["l2"]);
    let mut out = rot_z(0.0);
    for factor in product.split('·') {
        let f = factor.trim();
        let m = match f {
            "T_12" => rot_z(q1),
            "T_23" => mul(&rot_z(q2), &along_x(l2)),
            "T_13" => mul(&rot_z(q1 + q2), &along_x(l2)),
            "T_23[1]" => rot_z(q2),
            "T_23[2]" => along_x(l2),
            _ => {
                let arg = f
                    .strip_prefix("T_Z6(")
                    .or_else(|| f.strip_prefix("T_Z1("))?;
                let v = value_of(c, arg.strip_suffix(')')?, x)?;
                if f.starts_with("T_Z6") {
                    rot_z(v)
                } else {
                    along_x(v)
                }
            }
        };
        out = mul(&out, &m);
    }
    Some(out)
}

/// `name = value unit` (`l2 = 0.4 m`, `q1 = 0.35*t`, `q1_dot = 0.35`), in the chain's names.
fn substituted_values(c: &Checker<'_>, values: &[String]) -> Option<Vec<(String, String)>> {
    values
        .iter()
        .map(|v| {
            let (name, value) = v.split_once(" = ")?;
            let value = ["m", "mm", "rad", "deg"]
                .iter()
                .find_map(|u| value.strip_suffix(&format!(" {u}")))
                .unwrap_or(value);
            let name = c
                .naming()
                .chain_name(name)
                .unwrap_or_else(|| name.to_string());
            Some((name, value.to_string()))
        })
        .collect()
}

/// Random points of rr-paper's variables (and t), reproducible.
fn points(seed: u64) -> Vec<Point> {
    let mut s = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    let mut next = move || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((s >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    };
    (0..8)
        .map(|_| {
            [
                ("phi2", 3.0 * next()),
                ("phi3", 3.0 * next()),
                ("l2", 0.2 + next().abs()),
                ("l3", 0.2 + next().abs()),
                ("t", 5.0 + 4.0 * next()),
            ]
            .into_iter()
            .map(|(k, v)| (k.to_string(), v))
            .collect()
        })
        .collect()
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * (1.0 + a.abs().max(b.abs()))
}

/// Whether the diagnosis `d` of the entry `text` at `p` of rr-paper's T_13 is true,
/// verified by an independent route: the wrong reference it names is built here from
/// T_13 typed by hand (eq. 7) and evaluated numerically at random points, beside the
/// student's text evaluated by this file's own arithmetic. The checker's canonical forms
/// are not used. A diagnosis this cannot verify is false.
fn true_diagnosis(c: &Checker<'_>, text: &str, p: Position, d: &Diagnosis) -> bool {
    let r = |x: &Point| t13_entry(p, x["phi2"] + x["phi3"], x["l2"]);
    // `wrong(x)`, the named wrong reference, equals the student's entry at every point.
    let holds = |wrong: &dyn Fn(&Point) -> Option<f64>| {
        points(text.len() as u64)
            .iter()
            .all(|x| matches!((value_of(c, text, x), wrong(x)), (Some(s), Some(w)) if close(s, w)))
    };
    // The student's entry, rewritten as the diagnosis says, is the reference.
    let rewritten = |e: chainlab::expr::Expr| {
        points(7).iter().all(|x| {
            eval(&c.naming().to_chain(&e), &|n| x.get(n).copied()).is_some_and(|s| close(s, r(x)))
        })
    };
    let term = |t: &String, x: &Point| value_of(c, t, x);
    match d {
        Diagnosis::SignReversed => holds(&|x| Some(-r(x))),
        Diagnosis::Missing { terms } => holds(&|x| Some(r(x) - term(terms, x)?)),
        Diagnosis::Extra { terms } => holds(&|x| Some(r(x) + term(terms, x)?)),
        Diagnosis::TermSignReversed { terms } => holds(&|x| Some(r(x) - 2.0 * term(terms, x)?)),
        Diagnosis::MissingFactor { factor } => holds(&|x| Some(r(x) / term(factor, x)?)),
        Diagnosis::ExtraFactor { factor } => holds(&|x| Some(r(x) * term(factor, x)?)),
        // Given alone, the entry is the reference's entry at the other position.
        Diagnosis::Swapped { other } | Diagnosis::BelongsAt { other } => {
            holds(&|x| Some(t13_entry(*other, x["phi2"] + x["phi3"], x["l2"])))
        }
        Diagnosis::ReversedOrder { product } => holds(&|x| {
            let m = product_at(c, product, x)?;
            Some(m[p.row()][p.column()?])
        }),
        Diagnosis::FactorMissing { product, .. } => holds(&|x| {
            let m = product_at(c, product, x)?;
            Some(m[p.row()][p.column()?])
        }),
        Diagnosis::AngleReversed { angles } => {
            let names: Vec<String> = angles
                .iter()
                .map(|a| c.naming().chain_name(a).unwrap_or_else(|| a.clone()))
                .collect();
            holds(&|x| {
                let mut y = x.clone();
                for n in &names {
                    *y.get_mut(n)? *= -1.0;
                }
                Some(t13_entry(p, y["phi2"] + y["phi3"], y["l2"]))
            })
        }
        Diagnosis::NotAccumulated { term, sum, .. } => holds(&|x| {
            // the sum is member 3's angle, and the entry has the term in its place
            if !close(value_of(c, sum, x)?, x["phi2"] + x["phi3"]) {
                return None;
            }
            Some(t13_entry(p, value_of(c, term, x)?, x["l2"]))
        }),
        Diagnosis::Degrees { conversions } => parse(text).is_ok_and(|e| {
            rewritten(e.map_leaves(&mut |leaf| {
                match leaf {
                    chainlab::expr::Expr::Number { text, .. } => conversions
                        .iter()
                        .find(|k| k.degrees == *text)
                        .and_then(|k| parse(&format!("({})", k.radians)).ok()),
                    _ => None,
                }
            }))
        }),
        Diagnosis::RadiansAlready { factors } => {
            let mut plain = text.replace(' ', "");
            for f in factors {
                plain = plain.replace(&f.replace(' ', ""), "");
            }
            plain != text.replace(' ', "") && parse(&plain).is_ok_and(rewritten)
        }
        Diagnosis::SinCosSwapped => {
            let swapped = text
                .replace("sin", "\u{1}")
                .replace("cos", "sin")
                .replace('\u{1}', "cos");
            parse(&swapped).is_ok_and(rewritten)
        }
        Diagnosis::Substituted(what) => {
            let Some(values) = substituted_values(c, what.values()) else {
                return false;
            };
            // The reference with the values put in: the laws are functions of t.
            holds(&|x| {
                let mut y = x.clone();
                for (name, value) in &values {
                    let v = value_of(c, value, x)?;
                    y.insert(name.clone(), v);
                }
                Some(t13_entry(p, y["phi2"] + y["phi3"], y["l2"]))
            })
        }
        Diagnosis::Rounded { roundings } => {
            let exact = roundings.iter().fold(text.to_string(), |t, k| {
                t.replacen(&k.decimal, &format!("({})", k.exact), 1)
            });
            parse(&exact).is_ok_and(rewritten)
        }
        // The entry names a symbol rr-paper does not define.
        Diagnosis::UnknownSymbol { name, .. } => {
            parse(text).is_ok_and(|e| e.symbols().iter().any(|(n, _)| *n == name.as_str()))
                && !defined(
                    c,
                    &c.naming().chain_name(name).unwrap_or_else(|| name.clone()),
                )
        }
        // Slips of differentiating are never said of a position's entry (T_13).
        Diagnosis::ChainFactorMissing { .. }
        | Diagnosis::ProductTermMissing { .. }
        | Diagnosis::DerivativeSign { .. }
        | Diagnosis::NotDifferentiated { .. }
        | Diagnosis::VelocityForAcceleration
        | Diagnosis::NotSquared { .. }
        | Diagnosis::SumOfSquares { .. }
        | Diagnosis::RatesConstant { .. } => false,
    }
}

/// Wrong answers built from the reference: a term dropped, a sign flipped, a factor
/// added, a random term added.
fn mutants() -> impl Strategy<Value = (usize, usize, u32)> {
    (0..16usize, 0..6usize, 0..1000u32)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn every_diagnosis_is_true((entry_index, mutation, seed) in mutants()) {
        let c = checker("rr-paper", true);
        let (_, symbolic) = model_cached();
        let p = Position::Matrix(entry_index / 4, entry_index % 4);
        let r = symbolic.partial()[1].get(p.row(), p.column().unwrap()).unwrap();
        let shown = {
            let f = rename_form(r, &|s| match s.name() {
                "phi2" => chainlab::symbolic::Symbol::new("q1"),
                "phi3" => chainlab::symbolic::Symbol::new("q2"),
                _ => s,
            }).unwrap();
            f.to_string()
        };
        let extras = ["l2*cos(q1)", "l3", "sin(q2)", "l2*l3*cos(q1 - q2)", "2", "q1"];
        let extra = extras[seed as usize % extras.len()];
        let text = match mutation {
            0 => format!("-({shown})"),
            1 => format!("{shown} + {extra}"),
            2 => format!("({shown})*{extra}"),
            3 => format!("({shown})*cos(q1)*cos(q1) + ({shown})*sin(q1)^2 - {extra}"),
            4 => format!("cos(q1)*cos(q2)*l2 + {extra}"),
            _ => extra.to_string(),
        };
        let v = entry(&c, "T_13", p, &text);
        agrees(&c, &text, r, &v);
        for d in v.diagnoses() {
            prop_assert!(true_diagnosis(&c, &text, p, d), "{text}: {d}");
        }
    }
}

// ---------------------------------------------------------------------------------------
// Answer files
// ---------------------------------------------------------------------------------------

fn parse_file(text: &str) -> Result<AnswerFile, AnswerFileError> {
    AnswerFile::parse(text, &model_cached().0)
}

#[test]
fn answer_file_errors_name_line_and_key() {
    let err = |text: &str| parse_file(text).unwrap_err();
    let e = err("chainlab-answers = 1\n[answers]\nT_12 = \"1\"\nT_99 = \"1\"\n");
    assert_eq!((e.line, e.key.as_str()), (3, "answers.T_12"));
    assert!(e.message.contains("a 4×4 matrix"), "{e}");
    let e = err("chainlab-answers = 1\n[answers]\nT_99 = \"1\"\n");
    assert_eq!((e.line, e.key.as_str()), (3, "answers.T_99"));
    assert!(
        e.message
            .starts_with("unknown step 'T_99': the steps of rr-paper are T_12, T_23[1]"),
        "{e}"
    );
    let e = err("chainlab-answers = 1\n[answers]\nr_1M = [1, 2, 3]\n");
    assert_eq!(e.line, 3);
    assert!(e.message.contains("3 entries"), "{e}");
    let e =
        err("chainlab-answers = 1\n[answers]\nT_12 = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]\n");
    assert!(e.message.contains("3 rows"), "{e}");
    let e = err("chainlab-answers = 1\n[answers]\nr_1M = [1, 2, true, 4]\n");
    assert!(e.message.contains("not a boolean"), "{e}");
    let e = err("chainlab-answers = 1\n[answers]\n\"T_13(5,1)\" = \"1\"\n");
    assert_eq!(e.key, "answers.T_13(5,1)");
    let e = err("chainlab-answers = 2\n[answers]\nx1M = 1\n");
    assert_eq!(
        e.to_string(),
        "line 1, column 20 (chainlab-answers): this file is format version 2, this Chainlab reads version 1"
    );
    let e = err("[answers]\nx1M = 1\n");
    assert!(e.message.starts_with("not an answer file"), "{e}");
    let e = err("chainlab-answers = 1\nstudent = \"A\"\n");
    assert!(e.message.contains("no answers"), "{e}");
    let e = err("chainlab-answers = 1\ngrade = 5\n[answers]\nx1M = 1\n");
    assert_eq!((e.line, e.key.as_str()), (2, "grade"));
    let e = err("chainlab-answers = 1\nlabels = \"yes\"\n[answers]\nx1M = 1\n");
    assert!(e.message.contains("true or false"), "{e}");
    let e = err("chainlab-answers = 1\n[answers\n");
    assert_eq!(e.line, 2);
}

#[test]
fn answer_files_read_every_kind_of_answer() {
    let f = parse_file(
        r#"chainlab-answers = 1
student = "A. Student"
labels = true
[answers]
r_1M = "[(l2+l3)*cos(q1+q2); (l2+l3)*sin(q1+q2); 0; 1]"
T_12 = [["cos(q1)", "-sin(q1)", 0, 0], ["sin(q1)", "cos(q1)", 0, 0], [0, 0, 1, 0], [0, 0, 0, 0x1]]
"T_13(1,4)" = "l2*cos(q1 + q2)"
"T_23[2]" = "[1 0 0 l2; 0 1 0 0; 0 0 1 0; 0 0 0 1.0]"
z1M = 0
"a_1M(4)" = 0.0
v_1M = "[-(l2+l3)*(q1_dot+q2_dot)*sin(q1+q2) (l2+l3)*(q1_dot+q2_dot)*cos(q1+q2) 0 0"
"#,
    )
    .unwrap();
    assert_eq!(f.student.as_deref(), Some("A. Student"));
    // In the paper's order.
    let keys: Vec<&str> = f.answers.iter().map(|a| a.key.as_str()).collect();
    assert_eq!(
        keys,
        [
            "T_12",
            "T_23[2]",
            "T_13(1,4)",
            "r_1M",
            "z1M",
            "v_1M",
            "a_1M(4)"
        ]
    );
    let (chain, symbolic) = model_cached();
    let result = f.check(chain, symbolic, &CheckOptions::default());
    let statuses: Vec<bool> = result.answers.iter().map(AnswerCheck::is_correct).collect();
    assert_eq!(statuses, [true, true, true, true, true, false, true]);
    // The unclosed bracket of v_1M is an unreadable answer, not a file error.
    assert!(matches!(result.answers[5].outcome, Outcome::Unreadable(_)));
    assert!(!result.all_correct());
    let text = result.to_text("rr-paper");
    assert!(text.starts_with(
        "Answers of A. Student for rr-paper, with joint labels q1 = phi2, q2 = phi3\n"
    ));
    assert!(text.contains("v_1M = dr_1M/dt, the velocity of M (line 11): unreadable\n  ? cannot split the text into entries: column 1: missing ']'\n"), "{text}");
    assert!(
        text.ends_with("Summary: 6 of 7 answers correct; 39 of 40 entries correct, 1 unreadable\n"),
        "{text}"
    );
    let json = result.to_json("rr-paper");
    assert_eq!(json["summary"]["answers_correct"], 6);
    assert_eq!(json["answers"][2]["row"], 1);
    assert_eq!(json["answers"][2]["column"], 4);
    assert_eq!(json["answers"][5]["status"], "unreadable");
}

#[test]
fn the_example_of_the_format_document_is_all_correct() {
    let doc = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/docs/answers-format.md"
    ))
    .unwrap();
    let start = doc.find("```toml\n").unwrap() + "```toml\n".len();
    let example = &doc[start..start + doc[start..].find("```").unwrap()];
    let f = parse_file(example).unwrap();
    assert_eq!(f.student.as_deref(), Some("Jana Nováková"));
    let (chain, symbolic) = model_cached();
    let result = f.check(chain, symbolic, &CheckOptions::default());
    assert!(result.all_correct(), "{}", result.to_text("rr-paper"));
    assert_eq!(result.answers.len(), 10);
}

#[test]
fn labels_and_names_map_both_ways() {
    let (chain, _) = model_cached();
    let n = Naming::labels(chain);
    assert_eq!(n.chain_name("q2_ddot").as_deref(), Some("phi3_ddot"));
    assert_eq!(n.student_name("phi2").as_deref(), Some("q1"));
    assert_eq!(n.display("l2"), "l2");
    assert!(Naming::names().is_identity());
    let pairs: Vec<(&str, &str)> = n.pairs().collect();
    assert_eq!(pairs, [("q1", "phi2"), ("q2", "phi3")]);
}

#[test]
fn every_step_of_every_builtin_accepts_its_own_rendering() {
    for name in chainlab::model::builtin_names() {
        let (chain, symbolic) = model(name);
        let c = Checker::new(chain, symbolic, CheckerOptions::default());
        for s in steps(chain) {
            let reference = c.reference(&s).unwrap();
            let texts: Vec<String> = Position::all(s.shape())
                .into_iter()
                .map(|p| reference.get(p).unwrap().to_string())
                .collect();
            let answer = match s.shape() {
                Shape::Matrix => Answer::from_rows(
                    texts.chunks(4).map(<[String]>::to_vec).collect(),
                    Shape::Matrix,
                ),
                Shape::Vector => Answer::from_rows(vec![texts], Shape::Vector),
            }
            .unwrap();
            let r = c.check(&s, &answer).unwrap();
            assert!(r.is_correct(), "{name} {}", s.name);
        }
    }
}

// Speed is measured by `cargo bench --bench check` (benches/check.rs, BENCHMARKS.md).

#[test]
fn the_textbook_shorthand_is_accepted_when_the_exercise_allows_it() {
    let (chain, symbolic) = model("rr-paper");
    let with = Checker::new(
        chain,
        symbolic,
        CheckerOptions {
            shorthand: true,
            ..CheckerOptions::default()
        },
    );
    // eq. (7)'s T_13 in the textbook's c1 = cos(q1), s12 = sin(q1 + q2)
    all_exact(
        &with,
        "T_13",
        &matrix("[c12 -s12 0 l2*c12; s12 c12 0 l2*s12; 0 0 1 0; 0 0 0 1]"),
    );
    all_exact(
        &with,
        "T_13",
        &matrix("[c1*c2-s1*s2 -c1*s2-s1*c2 0 c1*c2*l2-s1*s2*l2; s1*c2+c1*s2 c1*c2-s1*s2 0 s1*c2*l2+c1*s2*l2; 0 0 1 0; 0 0 0 1]"),
    );
    accepted(&with, "r_1M", Position::Vector(0), "(l2 + l3)*c12");
    // the conventional arm's x is not the paper's
    wrong(&with, "r_1M", Position::Vector(0), "l2*c1 + l3*c12");
    // without the option, c12 is an unknown symbol: never silently accepted
    let without = checker("rr-paper", false);
    assert!(!entry(&without, "r_1M", Position::Vector(0), "(l2 + l3)*c12").is_correct());
    // a parameter named like shorthand stays a parameter: rrtr-basket has `c`, and s34 is a joint
    let (basket, basket_symbolic) = model("rrtr-basket");
    let b = Checker::new(
        basket,
        basket_symbolic,
        CheckerOptions {
            shorthand: true,
            ..CheckerOptions::default()
        },
    );
    let r = b.reference(&step(&b, "T_34")).unwrap();
    let t = r.get(Position::Matrix(0, 3)).unwrap().to_string();
    accepted(&b, "T_34", Position::Matrix(0, 3), &t);
    accepted(&b, "T_34", Position::Matrix(0, 3), "l3 + s34");
}

/// The paper's R-R arm with its labels `q1`, `q2` replaced by `a`, `b`.
fn relabelled_rr(a: &str, b: &str) -> Chain {
    let text = chainlab::model::builtin("rr-paper").unwrap().source;
    chainlab::model::load(
        &text
            .replace("label = \"q1\"", &format!("label = \"{a}\""))
            .replace("label = \"q2\"", &format!("label = \"{b}\"")),
    )
    .unwrap()
}

#[test]
fn a_solution_shown_with_labels_reads_back_as_correct_whatever_the_labels_clash_with() {
    use chainlab::symbolic::{Rendering, SymbolicSteps};
    // Labels that are a parameter, time, another joint's name (kept or swapped), twice
    // the same, and ordinary ones: what the page shows is what the checker reads.
    for (a, b) in [
        ("q1", "q2"),
        ("q1", "l2"),
        ("t", "q2"),
        ("phi3", "l3"),
        ("q1", "phi2"),
        ("phi3", "phi2"),
        ("q", "q"),
    ] {
        let chain = relabelled_rr(a, b);
        let symbolic = SymbolicChain::new(&chain).unwrap();
        let shown = SymbolicSteps::new(&chain).unwrap();
        let c = Checker::new(
            &chain,
            &symbolic,
            CheckerOptions {
                labels: true,
                ..CheckerOptions::default()
            },
        );
        for s in steps(&chain) {
            for r in Rendering::ALL {
                let text = shown.show(&s, r, &Naming::labels(&chain)).unwrap().matlab;
                let answer = Answer::from_text(&text, s.shape()).unwrap();
                let check = c.check(&s, &answer).unwrap();
                assert!(check.is_correct(), "labels {a}, {b}: {} {text}", s.name);
            }
        }
    }
    // Swapped, the labels are used both ways: phi2 is written phi3 and read back.
    let chain = relabelled_rr("phi3", "phi2");
    let symbolic = SymbolicChain::new(&chain).unwrap();
    let shown = SymbolicSteps::new(&chain).unwrap();
    let t12 = find(&chain, "T_12").unwrap();
    let text = shown
        .show(&t12, Rendering::Simplified, &Naming::labels(&chain))
        .unwrap()
        .matlab;
    assert!(
        text.contains("cos(phi3)") && !text.contains("phi2"),
        "{text}"
    );
    let c = Checker::new(
        &chain,
        &symbolic,
        CheckerOptions {
            labels: true,
            ..CheckerOptions::default()
        },
    );
    let wrong = Answer::from_text(&text.replace("phi3", "phi2"), t12.shape()).unwrap();
    assert!(!c.check(&t12, &wrong).unwrap().is_correct());
}

#[test]
fn true_diagnosis_verifies_each_kind_said_and_refuses_a_false_one() {
    // (not-accumulated needs two members' angles in one entry, which no entry of
    // rr-paper's T_13 has; an unknown symbol makes the entry unreadable, not wrong)
    let c = checker("rr-paper", true);
    let mut kinds = std::collections::BTreeSet::new();
    for (p, text) in [
        (m(1, 1), "-cos(q1+q2)"),
        (m(1, 1), "cos(q1)*cos(q2)"),
        (m(1, 1), "cos(q1+q2) + l2"),
        (m(1, 1), "cos(q1)*cos(q2) + sin(q1)*sin(q2)"),
        (m(1, 1), "cos(q1+q2)*l2"),
        (m(1, 4), "cos(q1+q2)"),
        (m(1, 1), "sin(q1+q2)"),
        (m(1, 4), "l2*cos(q2)"),
        (m(2, 1), "-sin(q1+q2)"),
        (m(2, 1), "cos(q1+q2-90)"),
        (m(1, 1), "cos(q1*pi/180 + q2*pi/180)"),
        (m(1, 1), "cos(q2)"),
        (m(1, 4), "0.4*cos(q1+q2)"),
        (m(1, 4), "(l2 + l3)*cos(q1+q2)"),
        (m(1, 4), "0"),
    ] {
        let v = entry(&c, "T_13", p, text);
        for d in v.diagnoses() {
            assert!(true_diagnosis(&c, text, p, d), "{p} {text}: {d}");
            kinds.insert(d.kind());
        }
    }
    for k in [
        "sign-reversed",
        "missing",
        "extra",
        "extra-factor",
        "missing-factor",
        "belongs-at",
        "reversed-order",
        "degrees",
        "radians-already",
        "substituted",
        "sin-cos-swapped",
        "term-sign-reversed",
        "angle-reversed",
        "factor-missing",
    ] {
        assert!(kinds.contains(k), "{k} was not said: {kinds:?}");
    }
    // The verification can fail: each diagnosis, said of an entry it is not true of.
    let t = "cos(q1)*cos(q2)";
    for d in [
        Diagnosis::SignReversed,
        Diagnosis::SinCosSwapped,
        Diagnosis::Extra { terms: "l2".into() },
        Diagnosis::Missing {
            terms: "sin(q1)*sin(q2)".into(),
        },
        Diagnosis::BelongsAt { other: m(2, 2) },
        Diagnosis::ReversedOrder {
            product: "T_23·T_12".into(),
        },
        Diagnosis::AngleReversed {
            angles: vec!["q1".into()],
        },
    ] {
        assert!(!true_diagnosis(&c, t, m(1, 1), &d), "{d} verified of {t}");
    }
}

// ---------------------------------------------------------------------------------------
// Every diagnosis of a velocity or an acceleration is true
// ---------------------------------------------------------------------------------------

/// Random points of rtt-paper's variables, their rates and t (the chain's names).
fn rtt_points(seed: u64) -> Vec<Point> {
    let base = points(seed);
    let extra = points(seed.wrapping_add(1));
    base.iter()
        .zip(&extra)
        .zip(&points(seed.wrapping_add(2)))
        .map(|((a, b), e)| {
            [
                ("phi12", a["phi2"]),
                ("phi12_dot", a["phi3"]),
                ("phi12_ddot", b["phi2"]),
                ("xi23", a["l2"]),
                ("xi23_dot", b["phi3"]),
                ("xi23_ddot", e["phi2"]),
                ("eta34", a["l3"]),
                ("eta34_dot", e["phi3"]),
                ("eta34_ddot", b["l2"]),
                ("d4", b["l3"]),
                ("b", e["l2"]),
                ("t", a["t"]),
            ]
            .into_iter()
            .map(|(k, v)| (k.to_string(), v))
            .collect()
        })
        .collect()
}

/// rtt-paper's x1M and its derivatives typed by hand (eqs. 17-19): ρ = d4 + η34 along
/// the turned x, φ = φ12 with rate w and acceleration α; `slip` picks a wrong one.
fn rtt_x(x: &Point, order: usize, slip: &str) -> f64 {
    let (rho, rd, rdd) = (x["d4"] + x["eta34"], x["eta34_dot"], x["eta34_ddot"]);
    let (w, alpha) = (x["phi12_dot"], x["phi12_ddot"]);
    let (s, c) = x["phi12"].sin_cos();
    match (order, slip) {
        (0, _) => rho * c,
        (1, "") => rd * c - rho * w * s,
        (1, "chain") => rd * c - rho * s,
        (1, "cos-sign") => rd * c + rho * w * s,
        (2, "") => rdd * c - 2.0 * rd * w * s - rho * alpha * s - rho * w * w * c,
        // the chain rule's factor w left out in both derivatives, or in the second only
        (2, "chain") => rdd * c - 2.0 * rd * s - rho * c,
        (2, "chain-last") => rdd * c - rd * s - rd * w * s - rho * alpha * s - rho * w * c,
        (2, "cos-sign") => rdd * c + 2.0 * rd * w * s + rho * alpha * s - rho * w * w * c,
        (2, "not-squared") => rdd * c - 2.0 * rd * w * s - rho * alpha * s - rho * w * c,
        (2, "no-phi12_ddot") => rdd * c - 2.0 * rd * w * s - rho * w * w * c,
        (2, "no-eta34_ddot") => -2.0 * rd * w * s - rho * alpha * s - rho * w * w * c,
        _ => f64::NAN,
    }
}

/// Whether the diagnosis `d` of `text`, the x entry of rtt-paper's v_1M (`order` 1) or
/// a_1M (2), is true: the wrong derivative it names, typed by hand above, equals the
/// student's text at random points (the text evaluated by this file's own arithmetic).
fn true_rate_diagnosis(c: &Checker<'_>, order: usize, text: &str, d: &Diagnosis) -> bool {
    let r = |x: &Point| rtt_x(x, order, "");
    let holds = |wrong: &dyn Fn(&Point) -> Option<f64>| {
        rtt_points(text.len() as u64)
            .iter()
            .all(|x| matches!((value_of(c, text, x), wrong(x)), (Some(s), Some(w)) if close(s, w)))
    };
    let slip = |name: &str| holds(&|x| Some(rtt_x(x, order, name)));
    let term = |t: &String, x: &Point| value_of(c, t, x);
    match d {
        Diagnosis::SignReversed => holds(&|x| Some(-r(x))),
        Diagnosis::Missing { terms } | Diagnosis::ProductTermMissing { terms } => {
            holds(&|x| Some(r(x) - term(terms, x)?))
        }
        Diagnosis::Extra { terms } => holds(&|x| Some(r(x) + term(terms, x)?)),
        Diagnosis::TermSignReversed { terms } => holds(&|x| Some(r(x) - 2.0 * term(terms, x)?)),
        Diagnosis::MissingFactor { factor } => holds(&|x| Some(r(x) / term(factor, x)?)),
        Diagnosis::ExtraFactor { factor } => holds(&|x| Some(r(x) * term(factor, x)?)),
        Diagnosis::ChainFactorMissing { factors } => {
            factors
                .iter()
                .all(|f| f.contains("q1_dot") || f.contains("phi12_dot"))
                && (slip("chain") || slip("chain-last"))
        }
        Diagnosis::DerivativeSign { functions } => {
            functions.iter().any(|f| f == "cos") && slip("cos-sign")
        }
        Diagnosis::NotDifferentiated { step } => match step.as_str() {
            "r_1M" => holds(&|x| Some(rtt_x(x, 0, ""))),
            "v_1M" => order == 2 && holds(&|x| Some(rtt_x(x, 1, ""))),
            _ => false,
        },
        Diagnosis::VelocityForAcceleration => order == 2 && holds(&|x| Some(rtt_x(x, 1, ""))),
        Diagnosis::NotSquared { .. } => order == 2 && slip("not-squared"),
        Diagnosis::RatesConstant { accelerations } => {
            let names: Vec<String> = accelerations
                .iter()
                .map(|a| c.naming().chain_name(a).unwrap_or_else(|| a.clone()))
                .collect();
            order == 2
                && holds(&|x| {
                    let mut y = x.clone();
                    for n in &names {
                        *y.get_mut(n)? = 0.0;
                    }
                    Some(rtt_x(&y, 2, ""))
                })
        }
        Diagnosis::SinCosSwapped => {
            let swapped = text
                .replace("sin", "\u{1}")
                .replace("cos", "sin")
                .replace('\u{1}', "cos");
            parse(&swapped).is_ok_and(|e| {
                let e = c.naming().to_chain(&e);
                rtt_points(5)
                    .iter()
                    .all(|x| eval(&e, &|n| x.get(n).copied()).is_some_and(|s| close(s, r(x))))
            })
        }
        // One angle, one member: a square of a sum of rates, a member's angle summed, a
        // product of matrices are not in an entry of rtt-paper's x1M derivatives; the
        // rest are verified on T_13 (true_diagnosis).
        Diagnosis::SumOfSquares { .. }
        | Diagnosis::NotAccumulated { .. }
        | Diagnosis::ReversedOrder { .. }
        | Diagnosis::FactorMissing { .. }
        | Diagnosis::Swapped { .. }
        | Diagnosis::BelongsAt { .. }
        | Diagnosis::AngleReversed { .. }
        | Diagnosis::Degrees { .. }
        | Diagnosis::RadiansAlready { .. }
        | Diagnosis::Substituted(_)
        | Diagnosis::Rounded { .. }
        | Diagnosis::UnknownSymbol { .. } => false,
    }
}

/// vx1M and ax1M of rtt-paper, right and with the slips of differentiating.
const RTT_VX: [&str; 5] = [
    "q3_dot*cos(q1) - (d4 + q3)*q1_dot*sin(q1)",
    "q3_dot*cos(q1) - (d4 + q3)*sin(q1)",
    "-(d4 + q3)*q1_dot*sin(q1)",
    "q3_dot*cos(q1) + (d4 + q3)*q1_dot*sin(q1)",
    "(d4 + q3)*cos(q1)",
];
const RTT_AX: [&str; 5] = [
    "q3_ddot*cos(q1) - 2*q3_dot*q1_dot*sin(q1) - (d4 + q3)*q1_ddot*sin(q1) - (d4 + q3)*q1_dot^2*cos(q1)",
    "q3_ddot*cos(q1) - 2*q3_dot*q1_dot*sin(q1) - (d4 + q3)*q1_ddot*sin(q1) - (d4 + q3)*q1_dot*cos(q1)",
    "-2*q3_dot*q1_dot*sin(q1) - (d4 + q3)*q1_dot^2*cos(q1)",
    "q3_dot*cos(q1) - (d4 + q3)*q1_dot*sin(q1)",
    "q3_ddot*cos(q1) - 2*q3_dot*sin(q1) - (d4 + q3)*cos(q1)",
];

#[test]
fn the_slips_of_differentiating_said_are_true() {
    let c = checker("rtt-paper", true);
    let mut kinds = std::collections::BTreeSet::new();
    for (step, order, texts) in [("v_1M", 1, RTT_VX), ("a_1M", 2, RTT_AX)] {
        for text in texts {
            let verdict = entry(&c, step, v(1), text);
            for d in verdict.diagnoses() {
                assert!(
                    true_rate_diagnosis(&c, order, text, d),
                    "{step} {text}: {d}"
                );
                kinds.insert(d.kind());
            }
        }
    }
    for k in [
        "chain-factor-missing",
        "product-term-missing",
        "derivative-sign",
        "not-differentiated",
        "velocity-for-acceleration",
        "not-squared",
        "rates-constant",
    ] {
        assert!(kinds.contains(k), "{k} was not said: {kinds:?}");
    }
    // and the verification can fail
    let t = RTT_VX[0];
    for d in [
        Diagnosis::VelocityForAcceleration,
        Diagnosis::NotDifferentiated {
            step: "r_1M".into(),
        },
    ] {
        assert!(!true_rate_diagnosis(&c, 1, t, &d), "{d} verified of {t}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(150))]

    #[test]
    fn every_diagnosis_of_a_rate_is_true(
        (acceleration, base, mutation, seed) in (any::<bool>(), 0..5usize, 0..4usize, 0..1000u32)
    ) {
        let c = checker("rtt-paper", true);
        let (step, order, texts) = if acceleration { ("a_1M", 2, RTT_AX) } else { ("v_1M", 1, RTT_VX) };
        let extras = ["q1_dot", "d4", "q3_dot*sin(q1)", "2", "cos(q1)"];
        let extra = extras[seed as usize % extras.len()];
        let shown = texts[base];
        let text = match mutation {
            0 => shown.to_string(),
            1 => format!("-({shown})"),
            2 => format!("{shown} + {extra}"),
            _ => format!("({shown})*{extra}"),
        };
        let verdict = entry(&c, step, v(1), &text);
        for d in verdict.diagnoses() {
            prop_assert!(true_rate_diagnosis(&c, order, &text, d), "{step} {text}: {d}");
        }
    }
}

/// Found by `cargo fuzz run check` (2026-12-17): the statement's φ2 may be typed with
/// either Unicode phi (φ U+03C6 or ϕ U+03D5), so `φ2 - ϕ2` is phi2 − phi2 = 0, the entry
/// (4, 2) of T_13, exactly.
#[test]
fn both_phis_read_as_the_same_angle() {
    let c = checker("rr-paper", false);
    let v = entry(&c, "T_13", Position::Matrix(3, 1), "φ2-ϕ2");
    assert!(
        matches!(
            v,
            EntryVerdict::Correct {
                decided_by: DecidedBy::Exact
            }
        ),
        "{v:?}"
    );
    let v = entry(&c, "T_13", Position::Matrix(0, 0), "cos(ϕ2 + φ₃)");
    assert!(v.is_correct(), "{v:?}");
}

#[test]
fn one_transforms_matrices_reversed_inside_a_later_product_are_named() {
    // rr-paper's T_23 is T_Z6(φ3)·T_Z1(l2) (eq. 5): member 3 turns, then reaches out.
    // A textbook's R-R translates first, T_Z1(l2)·T_Z6(φ3), and its students write the
    // familiar l2·cos q1 + l3·cos(q1 + q2) for r_1M: that product, named.
    let c = checker("rr-paper", true);
    for (row, text) in [
        (1, "l2*cos(q1) + l3*cos(q1+q2)"),
        (2, "l2*sin(q1) + l3*sin(q1+q2)"),
    ] {
        let said = wrong(&c, "r_1M", v(row), text);
        assert!(
            said.contains(&Diagnosis::ReversedOrder {
                product: "T_12·T_Z1(l2)·T_Z6(q2)·r_3M".into()
            }),
            "r_1M row {row}: {said:?}"
        );
    }
    // The whole r_1M of that product: the step's finding names it too.
    let answer = Answer::vector([
        "l2*cos(q1) + l3*cos(q1+q2)",
        "l2*sin(q1) + l3*sin(q1+q2)",
        "0",
        "1",
    ]);
    let r = run(&c, "r_1M", &answer);
    assert!(
        r.diagnoses.contains(&StepDiagnosis::ReversedOrder {
            product: "T_12·T_Z1(l2)·T_Z6(q2)·r_3M".into()
        }),
        "{:?}",
        r.diagnoses
    );
    // T_13 of that product differs in its last column only, l2·cos q1 for l2·cos(q1 + q2):
    // member 3's angle left unsummed, the more direct reading, is said instead.
    let said = wrong(&c, "T_13", m(1, 4), "l2*cos(q1)");
    assert!(
        said.iter()
            .any(|d| matches!(d, Diagnosis::NotAccumulated { .. }))
            && !said
                .iter()
                .any(|d| matches!(d, Diagnosis::ReversedOrder { .. })),
        "{said:?}"
    );
    for d in &said {
        assert!(true_diagnosis(&c, "l2*cos(q1)", m(1, 4), d), "{d}");
    }
    // The paper's own r_1M, (l2 + l3)·cos(q1 + q2), is correct, and a wrong entry that
    // is no such product is not said to be one.
    accepted(&c, "r_1M", v(1), "(l2 + l3)*cos(q1+q2)");
    assert!(wrong(&c, "r_1M", v(1), "l2*cos(q1) + l3*cos(q2)")
        .iter()
        .all(|d| !matches!(d, Diagnosis::ReversedOrder { .. })));
}
