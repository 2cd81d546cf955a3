#![allow(clippy::unwrap_used, clippy::expect_used)]
//! The checker's deeper diagnoses, one battery each: the diagnosis is said of its
//! mistake, never of a correct answer (equivalent rewritings, proptest with a pinned
//! seed) and never of a different mistake.

use chainlab::check::*;
use chainlab::i18n::UserMessage;
use chainlab::kinematics::Chain;
use chainlab::model::load_builtin;
use chainlab::steps::{Shape, Step};
use chainlab::symbolic::SymbolicChain;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};

fn model(name: &str) -> &'static (Chain, SymbolicChain) {
    let chain = load_builtin(name).unwrap();
    let symbolic = SymbolicChain::new(&chain).unwrap();
    Box::leak(Box::new((chain, symbolic)))
}

fn checker(name: &str) -> Checker<'static> {
    let (chain, symbolic) = model(name);
    Checker::new(
        chain,
        symbolic,
        CheckerOptions {
            labels: true,
            ..CheckerOptions::default()
        },
    )
}

fn step(c: &Checker<'_>, name: &str) -> Step {
    c.step(name).unwrap_or_else(|| panic!("no step {name}"))
}

/// The verdict of one entry of `step` (row from 1) given alone.
fn entry(c: &Checker<'_>, name: &str, row: usize, text: &str) -> EntryVerdict {
    c.check(
        &step(c, name),
        &Answer::scalar(Position::Vector(row - 1), text),
    )
    .unwrap()
    .entries
    .remove(0)
    .verdict
}

fn kinds(v: &EntryVerdict) -> Vec<&'static str> {
    v.diagnoses().iter().map(Diagnosis::kind).collect()
}

/// The kinds every slip diagnosis can have: none of them may be said unless it is the
/// mistake made.
const SLIPS: &[&str] = &[
    "chain-factor-missing",
    "product-term-missing",
    "derivative-sign",
    "not-differentiated",
    "velocity-for-acceleration",
    "not-squared",
    "sum-of-squares",
    "rates-constant",
];

/// `text` for entry `row` of `step` is wrong with exactly the slips `expected` (and
/// possibly diagnoses that are not slips), and the first of them says `says`.
#[track_caller]
fn slip(model: &str, name: &str, row: usize, text: &str, expected: &[&str], says: &str) {
    let c = checker(model);
    let v = entry(&c, name, row, text);
    assert!(v.is_wrong(), "{text}: {}", v.summary());
    let found: Vec<&str> = kinds(&v)
        .into_iter()
        .filter(|k| SLIPS.contains(k))
        .collect();
    assert_eq!(found, expected, "{model} {name} {text}: {}", v.summary());
    let first = v
        .diagnoses()
        .iter()
        .find(|d| d.kind() == expected[0])
        .unwrap();
    assert_eq!(first.to_string(), says, "{text}");
}

#[test]
fn the_chain_rules_factor_missing_is_named() {
    slip(
        "rr-paper",
        "v_1M",
        1,
        "-(l2+l3)*sin(q1+q2)",
        &["chain-factor-missing"],
        "the factor (q1_dot + q2_dot) of the chain rule is missing",
    );
    slip(
        "rtt-paper",
        "v_1M",
        1,
        "q3_dot*cos(q1) - (d4 + q3)*sin(q1)",
        &["chain-factor-missing"],
        "the factor q1_dot of the chain rule is missing",
    );
    // The SCARA: left out for one angle only, or for both.
    slip(
        "scara",
        "v_1M",
        1,
        "-a1*q1_dot*sin(q1) - a2*sin(q1 + q2)",
        &["chain-factor-missing"],
        "the factor (q1_dot + q2_dot) of the chain rule is missing",
    );
    slip(
        "scara",
        "v_1M",
        2,
        "a1*cos(q1) + a2*cos(q1 + q2)",
        &["chain-factor-missing"],
        "the factors q1_dot and (q1_dot + q2_dot) of the chain rule are missing",
    );
}

#[test]
fn a_product_rule_term_missing_is_named() {
    slip(
        "rtt-paper",
        "v_1M",
        1,
        "-(d4 + q3)*q1_dot*sin(q1)",
        &["product-term-missing"],
        "a term of the product rule is missing: q3_dot*cos(q1)",
    );
    slip(
        "rtt-paper",
        "v_1M",
        2,
        "q3_dot*sin(q1)",
        &["product-term-missing"],
        "a term of the product rule is missing: (d4 + q3)*q1_dot*cos(q1)",
    );
    // The plain "missing" that says the same is not repeated.
    let c = checker("rtt-paper");
    let v = entry(&c, "v_1M", 1, "-(d4 + q3)*q1_dot*sin(q1)");
    assert!(!kinds(&v).contains(&"missing"), "{}", v.summary());
}

#[test]
fn the_derivatives_sign_is_said() {
    slip(
        "rtt-paper",
        "v_1M",
        1,
        "q3_dot*cos(q1) + (d4 + q3)*q1_dot*sin(q1)",
        &["derivative-sign"],
        "the derivative of cos has the wrong sign (d/dt cos(x) = −ẋ·sin(x), d/dt sin(x) = ẋ·cos(x))",
    );
    slip(
        "rtt-paper",
        "v_1M",
        2,
        "-(d4 + q3)*q1_dot*cos(q1) + q3_dot*sin(q1)",
        &["derivative-sign"],
        "the derivative of sin has the wrong sign (d/dt cos(x) = −ẋ·sin(x), d/dt sin(x) = ẋ·cos(x))",
    );
}

#[test]
fn an_entry_not_differentiated_is_recognised() {
    slip(
        "rr-paper",
        "v_1M",
        1,
        "(l2 + l3)*cos(q1 + q2)",
        &["not-differentiated"],
        "this is the entry of r_1M: it is not differentiated",
    );
    slip(
        "rr-paper",
        "a_1M",
        2,
        "(l2 + l3)*sin(q1 + q2)",
        &["not-differentiated"],
        "this is the entry of r_1M: it is not differentiated",
    );
    slip(
        "rr-paper",
        "a_1M",
        1,
        "-(l2 + l3)*(q1_dot + q2_dot)*sin(q1 + q2)",
        &["velocity-for-acceleration"],
        "this is the entry of v_1M: the velocity is given for the acceleration",
    );
}

#[test]
fn the_centripetal_terms_slips_are_said() {
    slip(
        "rr-paper",
        "a_1M",
        1,
        "-(l2+l3)*(q1_ddot+q2_ddot)*sin(q1+q2) - (l2+l3)*(q1_dot+q2_dot)*cos(q1+q2)",
        &["not-squared"],
        "the rate (q1_dot + q2_dot) is not squared in the centripetal term",
    );
    // The example: not squared, and the q̈ terms dropped.
    slip(
        "rr-paper",
        "a_1M",
        1,
        "-(l2+l3)*(q1_dot+q2_dot)*cos(q1+q2)",
        &["rates-constant", "not-squared"],
        "the terms with q1_ddot and q2_ddot are missing: the rates are treated as constant",
    );
    slip(
        "rr-paper",
        "a_1M",
        1,
        "-(l2+l3)*(q1_dot+q2_dot)^2*cos(q1+q2)",
        &["rates-constant"],
        "the terms with q1_ddot and q2_ddot are missing: the rates are treated as constant",
    );
    slip(
        "rr-paper",
        "a_1M",
        1,
        "-(l2+l3)*((q1_ddot+q2_ddot)*sin(q1+q2) + (q1_dot^2+q2_dot^2)*cos(q1+q2))",
        &["sum-of-squares"],
        "(q1_dot + q2_dot)^2 is written as q1_dot^2 + q2_dot^2: (a + b)² = a² + 2ab + b²",
    );
    slip(
        "rtt-paper",
        "a_1M",
        1,
        "(-(d4 + q3)*q1_dot^2)*cos(q1) - 2*q3_dot*q1_dot*sin(q1)",
        &["rates-constant"],
        "the terms with q1_ddot and q3_ddot are missing: the rates are treated as constant",
    );
}

#[test]
fn a_slip_made_throughout_the_vector_is_said_of_the_vector() {
    let c = checker("rr-paper");
    let answer = Answer::from_text(
        "[-(l2+l3)*sin(q1+q2); (l2+l3)*cos(q1+q2); 0; 0]",
        Shape::Vector,
    )
    .unwrap();
    let r = c.check(&step(&c, "v_1M"), &answer).unwrap();
    let kinds: Vec<&str> = r.diagnoses.iter().map(StepDiagnosis::kind).collect();
    assert_eq!(kinds, ["chain-factor-missing"], "{:?}", r.diagnoses);
    assert_eq!(
        r.diagnoses[0].to_string(),
        "the factor (q1_dot + q2_dot) of the chain rule is missing"
    );
    // One entry wrong: said of the entry, not of the vector.
    let answer = Answer::from_text(
        "[-(l2+l3)*sin(q1+q2); (l2+l3)*(q1_dot+q2_dot)*cos(q1+q2); 0; 0]",
        Shape::Vector,
    )
    .unwrap();
    let r = c.check(&step(&c, "v_1M"), &answer).unwrap();
    assert!(r.diagnoses.is_empty(), "{:?}", r.diagnoses);
    assert_eq!(kinds_of(&r.entries[0].verdict), ["chain-factor-missing"]);
}

fn kinds_of(v: &EntryVerdict) -> Vec<&'static str> {
    kinds(v)
}

#[test]
fn the_slips_are_said_in_slovak_and_ukrainian() {
    use chainlab::i18n::{catalogue, Language};
    let d = Diagnosis::ChainFactorMissing {
        factors: vec!["(q1_dot + q2_dot)".into()],
    };
    assert_eq!(
        d.message().render(catalogue(Language::Slovak)),
        "chýba činiteľ (q1_dot + q2_dot) z derivácie zloženej funkcie"
    );
    assert_eq!(
        d.message().render(catalogue(Language::Ukrainian)),
        "бракує множника (q1_dot + q2_dot) з правила диференціювання складеної функції"
    );
}

/// Other mistakes (of the matrices' kind, or wrong in another way) get no slip.
#[test]
fn other_mistakes_get_no_slip() {
    for (model, name, row, text) in [
        ("rr-paper", "v_1M", 1, "-(l2+l3)*(q1_dot+q2_dot)*sin(q1-q2)"),
        ("rr-paper", "v_1M", 1, "-l2*(q1_dot+q2_dot)*sin(q1+q2)"),
        ("rr-paper", "v_1M", 1, "(l2+l3)*(q1_dot+q2_dot)*sin(q1+q2)"),
        (
            "rr-paper",
            "a_1M",
            1,
            "-(l2+l3)*(q1_ddot+q2_ddot)*cos(q1+q2)",
        ),
        ("rtt-paper", "v_1M", 3, "q2"),
        ("scara", "v_1M", 1, "-a1*q1_dot*sin(q1) - a2*q2_dot*sin(q2)"),
        ("rr-paper", "v_1M", 1, "0"),
    ] {
        let c = checker(model);
        let v = entry(&c, name, row, text);
        let slips: Vec<&str> = kinds(&v)
            .into_iter()
            .filter(|k| SLIPS.contains(k))
            .collect();
        if text == "(l2+l3)*(q1_dot+q2_dot)*sin(q1+q2)" {
            // −(−x) is a sign reversal, and also exactly the derivative of cos with the
            // wrong sign: both are true.
            assert_eq!(slips, ["derivative-sign"], "{text}: {}", v.summary());
            continue;
        }
        assert!(slips.is_empty(), "{model} {text}: {}", v.summary());
    }
}

/// Correct entries written in other ways than the reference.
fn rewritings() -> impl Strategy<Value = (usize, usize, usize)> {
    (0..3usize, 0..4usize, 0..6usize)
}

fn rewrite(text: &str, how: usize) -> String {
    match how {
        0 => text.to_string(),
        1 => format!("({text})*(cos(q1)^2 + sin(q1)^2)"),
        2 => format!("0 + {text} - 0*q1_dot"),
        3 => format!("-(-({text}))"),
        4 => format!("2*({text}) - ({text})"),
        _ => format!("({text})*1 + q2_dot - q2_dot"),
    }
}

proptest! {
    #![proptest_config(Config { cases: 120, rng_seed: RngSeed::Fixed(1313), failure_persistence: None, ..Config::default() })]

    #[test]
    fn correct_velocities_and_accelerations_get_no_diagnosis((m, row, how) in rewritings()) {
        let (name, texts) = [
            ("rr-paper", [
                "-(l2 + l3)*(q1_dot + q2_dot)*sin(q1 + q2)",
                "(l2 + l3)*(q1_dot + q2_dot)*cos(q1 + q2)",
                "-(l2 + l3)*((q1_ddot + q2_ddot)*sin(q1 + q2) + (q1_dot + q2_dot)^2*cos(q1 + q2))",
                "(l2 + l3)*((q1_ddot + q2_ddot)*cos(q1 + q2) - (q1_dot + q2_dot)^2*sin(q1 + q2))",
            ]),
            ("rtt-paper", [
                "q3_dot*cos(q1) - (d4 + q3)*q1_dot*sin(q1)",
                "(d4 + q3)*q1_dot*cos(q1) + q3_dot*sin(q1)",
                "(q3_ddot - (d4 + q3)*q1_dot^2)*cos(q1) - ((d4 + q3)*q1_ddot + 2*q3_dot*q1_dot)*sin(q1)",
                "((d4 + q3)*q1_ddot + 2*q3_dot*q1_dot)*cos(q1) + (q3_ddot - (d4 + q3)*q1_dot^2)*sin(q1)",
            ]),
            ("scara", [
                "-a1*q1_dot*sin(q1) - a2*(q1_dot + q2_dot)*(sin(q1)*cos(q2) + cos(q1)*sin(q2))",
                "a1*q1_dot*cos(q1) + a2*(q1_dot + q2_dot)*cos(q1 + q2)",
                "-a1*q1_dot^2*cos(q1) - a1*q1_ddot*sin(q1) - a2*(q1_dot + q2_dot)^2*cos(q1 + q2) - a2*(q1_ddot + q2_ddot)*sin(q1 + q2)",
                "a1*q1_ddot*cos(q1) - a1*q1_dot^2*sin(q1) + a2*(q1_ddot + q2_ddot)*cos(q1 + q2) - a2*(q1_dot + q2_dot)^2*sin(q1 + q2)",
            ]),
        ][m];
        let c = checker(name);
        let (step_name, r) = if row < 2 { ("v_1M", row + 1) } else { ("a_1M", row - 1) };
        let text = rewrite(texts[row], how);
        let v = entry(&c, step_name, r, &text);
        prop_assert!(v.is_correct(), "{name} {step_name} {text}: {}", v.summary());
    }

    /// A slip in one entry, with the entry rewritten: the same slip is said.
    #[test]
    fn a_slip_is_said_however_it_is_written(how in 0..6usize) {
        let c = checker("rr-paper");
        let v = entry(&c, "v_1M", 1, &rewrite("-(l2+l3)*sin(q1+q2)", how));
        prop_assert_eq!(kinds(&v).iter().filter(|k| SLIPS.contains(k)).count(), 1);
        prop_assert!(kinds(&v).contains(&"chain-factor-missing"), "{}", v.summary());
    }
}

/// The diagnoses (kinds) of entry `row` of `step` given alone, which must be wrong.
fn said(model: &str, name: &str, row: usize, text: &str) -> Vec<String> {
    let c = checker(model);
    let v = entry(&c, name, row, text);
    assert!(v.is_wrong(), "{text}: {}", v.summary());
    v.diagnoses().iter().map(ToString::to_string).collect()
}

#[test]
fn degree_conversion_factors_are_recognised() {
    for (model, name, row, text) in [
        ("rr-paper", "r_1M", 1, "(l2+l3)*cos(q1*pi/180 + q2*pi/180)"),
        ("rr-paper", "r_1M", 2, "(l2+l3)*sin(pi/180*(q1 + q2))"),
        ("rtt-paper", "r_1M", 1, "(d4 + q3)*cos(57.29578*q1)"),
        ("rtt-paper", "r_1M", 2, "(d4 + q3)*sin(q1*180/pi)"),
    ] {
        let d = said(model, name, row, text);
        assert!(
            d.iter()
                .any(|m| m.starts_with("the angles are already in radians: drop *")),
            "{text}: {d:?}"
        );
    }
    // A factor that is not a conversion, and a conversion that does not explain the
    // entry, are not called one.
    for text in ["(l2+l3)*cos(2*(q1 + q2))", "l2*cos(q1*pi/180 + q2*pi/180)"] {
        let d = said("rr-paper", "r_1M", 1, text);
        assert!(!d.iter().any(|m| m.contains("radians")), "{text}: {d:?}");
    }
    // A correct entry with a factor that cancels is correct.
    let c = checker("rr-paper");
    assert!(entry(&c, "r_1M", 1, "(l2+l3)*cos((q1+q2)*pi/180*180/pi)").is_correct());
}

#[test]
fn a_member_angle_not_accumulated_is_said() {
    let says = "this uses q2 alone: member 3's angle from x1 is q1 + q2";
    for (name, row, text) in [
        ("r_1M", 1, "a1*cos(q1)+a2*cos(q2)"),
        ("r_1M", 2, "a1*sin(q1)+a2*sin(q2)"),
        ("v_1M", 1, "-a1*q1_dot*sin(q1) - a2*q2_dot*sin(q2)"),
        (
            "a_1M",
            2,
            "a1*q1_ddot*cos(q1) - a1*q1_dot^2*sin(q1) + a2*q2_ddot*cos(q2) - a2*q2_dot^2*sin(q2)",
        ),
    ] {
        let d = said("scara", name, row, text);
        assert!(d.contains(&says.to_string()), "{name} {text}: {d:?}");
    }
    let d = said("scara", "r_1M", 1, "a1*cos(q1)+a2*cos(q1)");
    assert!(
        d.contains(&"this uses q1 alone: member 3's angle from x1 is q1 + q2".to_string()),
        "{d:?}"
    );
    // Another mistake in the same place is not this one.
    for text in [
        "a1*cos(q1)+a2*cos(q1-q2)",
        "a1*cos(q1)+a2*sin(q1+q2)",
        "a1*cos(q2)",
    ] {
        let d = said("scara", "r_1M", 1, text);
        assert!(!d.iter().any(|m| m.contains("alone")), "{text}: {d:?}");
    }
}

fn checker_with(model_name: &str, options: CheckerOptions) -> Checker<'static> {
    let (chain, symbolic) = model(model_name);
    Checker::new(chain, symbolic, options)
}

#[test]
fn values_substituted_are_said_and_which() {
    let said = |text: &str| said("rr-paper", "r_1M", 1, text);
    assert_eq!(
        said("0.7*cos(q1+q2)"),
        ["correct with l2 = 0.4 m and l3 = 0.3 m substituted; this exercise asks for the symbols"]
    );
    assert_eq!(
        said("(0.4 + l3)*cos(q1+q2)"),
        ["correct with l2 = 0.4 m substituted; this exercise asks for the symbols"]
    );
    assert_eq!(
        said("(l2 + l3)*cos(0.7*t)"),
        ["correct with the motion laws substituted (q1 = 0.35*t and q2 = 0.35*t); this exercise asks for the symbols"]
    );
    // The joints' values at the page's time, only when the checker knows that time.
    let at = checker_with(
        "rr-paper",
        CheckerOptions {
            labels: true,
            at: Some(2.0),
            ..CheckerOptions::default()
        },
    );
    let v = entry(&at, "v_1M", 1, "-0.7*0.7*sin(1.4)");
    assert_eq!(
        v.diagnoses()[0].to_string(),
        "correct with the joint values at t = 2 s substituted (q1 = 0.7, q1_dot = 0.35, q2 = 0.7, q2_dot = 0.35, l2 = 0.4 m and l3 = 0.3 m); this exercise asks for the symbols"
    );
    let c = checker("rr-paper");
    let v = entry(&c, "v_1M", 1, "-0.7*0.7*sin(1.4)");
    assert!(!kinds(&v).contains(&"substituted"), "{}", v.summary());
    // Wrong values, or values in a wrong entry, are not "substituted".
    for text in [
        "0.4*cos(q1+q2)",
        "0.7*sin(q1+q2)",
        "0.7*cos(q1-q2)",
        "(l2 + l3)*cos(0.35*t)",
        "cos(q1+q2)",
    ] {
        let d = said(text);
        assert!(
            !d.iter().any(|m| m.contains("substituted")),
            "{text}: {d:?}"
        );
    }
    assert!(entry(&c, "r_1M", 1, "(l2+l3)*cos(q1+q2)").is_correct());
}

#[test]
fn an_exercise_may_accept_values_substituted() {
    let c = checker_with(
        "rr-paper",
        CheckerOptions {
            labels: true,
            substituted: Substituted::Accept,
            ..CheckerOptions::default()
        },
    );
    let answer =
        Answer::from_text("[0.7*cos(q1+q2); (l2+l3)*sin(q1+q2); 0; 1]", Shape::Vector).unwrap();
    let r = c.check(&step(&c, "r_1M"), &answer).unwrap();
    assert!(r.is_correct());
    assert_eq!(r.substituted.len(), 1);
    assert_eq!(r.substituted[0].0, Position::Vector(0));
    assert_eq!(
        r.substituted[0].1.accepted().to_string(),
        "correct with l2 = 0.4 m and l3 = 0.3 m substituted"
    );
    // A wrong entry stays wrong.
    let v = entry(&c, "r_1M", 1, "0.4*cos(q1+q2)");
    assert!(v.is_wrong());
}

#[test]
fn the_exercise_options_are_read_and_checked() {
    use chainlab::exercise::load;
    let head =
        "chainlab-exercise = 1\ntitle = \"T\"\nstatement = \"Find r_1M.\"\nmodel = \"rr-paper\"\n";
    let e = load(head).unwrap();
    assert_eq!(e.substituted(), Substituted::Reject);
    assert_eq!(e.follow_through(), None);
    let e = load(&format!(
        "{head}substituted = \"accept\"\nfollow_through = 0.5\n"
    ))
    .unwrap();
    assert_eq!(e.substituted(), Substituted::Accept);
    assert_eq!(e.checker_options().substituted, Substituted::Accept);
    assert_eq!(e.follow_through(), Some(0.5));
    assert_eq!(
        load(&format!("{head}follow_through = 1\n"))
            .unwrap()
            .follow_through(),
        Some(1.0)
    );
    let bad = load(&format!("{head}substituted = \"yes\"\n")).unwrap_err();
    assert_eq!(
        bad.to_string(),
        "line 5, column 15 (substituted): substituted is \"accept\" or \"reject\", not \"yes\""
    );
    let bad = load(&format!("{head}follow_through = 2\n")).unwrap_err();
    assert!(
        bad.to_string()
            .starts_with("line 5, column 18 (follow_through): follow_through is"),
        "{bad}"
    );
}

/// The measurement, re-run: 26 typical mistakes typed as single entries (rr-paper,
/// rtt-paper, scara), each with the diagnosis it should now get. Before this work 17 got
/// a specific diagnosis; the nine after the matrices got only "this entry is not
/// correct".
#[test]
fn twenty_six_typical_mistakes_each_get_a_specific_diagnosis() {
    let mistakes: [(&str, &str, Position, &str, &str); 26] = [
        // The matrices (specific before).
        (
            "rr-paper",
            "T_12",
            Position::Matrix(0, 1),
            "sin(q1)",
            "sign-reversed",
        ),
        ("rr-paper", "T_23", Position::Matrix(1, 3), "0", "missing"),
        (
            "rr-paper",
            "T_13",
            Position::Matrix(0, 3),
            "cos(q1)*cos(q2)*l2",
            "missing",
        ),
        (
            "rr-paper",
            "T_13",
            Position::Matrix(1, 0),
            "cos(q1+q2-90)",
            "degrees",
        ),
        (
            "rr-paper",
            "T_13",
            Position::Matrix(0, 0),
            "cos(q1)*cos(q2)+sin(q1)*sin(q2)",
            "term-sign-reversed",
        ),
        (
            "rr-paper",
            "T_13",
            Position::Matrix(0, 3),
            "l2*cos(q2)",
            "reversed-order",
        ),
        (
            "rr-paper",
            "T_13",
            Position::Matrix(0, 0),
            "sin(q1+q2)",
            "sin-cos-swapped",
        ),
        (
            "rr-paper",
            "T_13",
            Position::Matrix(0, 1),
            "-sin(q1-q2)",
            "angle-reversed",
        ),
        (
            "rr-paper",
            "r_1M",
            Position::Vector(1),
            "-(l2 + l3)*sin(q1 + q2)",
            "sign-reversed",
        ),
        (
            "rr-paper",
            "r_1M",
            Position::Vector(0),
            "(l2 + l3)*sin(q1 + q2)",
            "belongs-at",
        ),
        (
            "rr-paper",
            "r_1M",
            Position::Vector(0),
            "l2*cos(q1+q2)",
            "missing",
        ),
        (
            "rr-paper",
            "r_1M",
            Position::Vector(0),
            "(l2+l3)*cos(q1+q2)*l2",
            "extra-factor",
        ),
        (
            "rtt-paper",
            "T_12",
            Position::Matrix(0, 1),
            "sin(q1)",
            "sign-reversed",
        ),
        (
            "rtt-paper",
            "r_1M",
            Position::Vector(0),
            "(d4 + q3)*cos(q1) + b",
            "extra",
        ),
        (
            "rtt-paper",
            "v_1M",
            Position::Vector(0),
            "q3_dot*cos(q1) + (d4 + q3)*q1_dot*sin(q1)",
            "term-sign-reversed",
        ),
        (
            "rr-paper",
            "v_1M",
            Position::Vector(0),
            "-(l2 + l3)*q1_dot*sin(q1 + q2)",
            "missing",
        ),
        (
            "scara",
            "r_1M",
            Position::Vector(0),
            "a1*sin(q1)+a2*sin(q1+q2)",
            "belongs-at",
        ),
        // After the matrices (only "not correct" before).
        (
            "rr-paper",
            "v_1M",
            Position::Vector(0),
            "-(l2+l3)*sin(q1+q2)",
            "chain-factor-missing",
        ),
        (
            "rr-paper",
            "v_1M",
            Position::Vector(0),
            "(l2+l3)*cos(q1+q2)",
            "not-differentiated",
        ),
        (
            "rr-paper",
            "a_1M",
            Position::Vector(0),
            "-(l2+l3)*(q1_dot+q2_dot)*sin(q1+q2)",
            "velocity-for-acceleration",
        ),
        (
            "rr-paper",
            "a_1M",
            Position::Vector(0),
            "-(l2+l3)*(q1_dot+q2_dot)*cos(q1+q2)",
            "not-squared",
        ),
        (
            "rtt-paper",
            "a_1M",
            Position::Vector(0),
            "(-(d4 + q3)*q1_dot^2)*cos(q1) - 2*q3_dot*q1_dot*sin(q1)",
            "rates-constant",
        ),
        (
            "rr-paper",
            "r_1M",
            Position::Vector(0),
            "0.7*cos(q1+q2)",
            "substituted",
        ),
        (
            "rr-paper",
            "r_1M",
            Position::Vector(0),
            "(l2+l3)*cos(q1*pi/180 + q2*pi/180)",
            "radians-already",
        ),
        (
            "rtt-paper",
            "r_1M",
            Position::Vector(0),
            "(d4 + q3)*cos(57.29578*q1)",
            "radians-already",
        ),
        (
            "scara",
            "r_1M",
            Position::Vector(0),
            "a1*cos(q1)+a2*cos(q2)",
            "not-accumulated",
        ),
    ];
    let mut specific = 0;
    for (model_name, name, p, text, kind) in mistakes {
        let c = checker(model_name);
        let v = c
            .check(&step(&c, name), &Answer::scalar(p, text))
            .unwrap()
            .entries
            .remove(0)
            .verdict;
        assert!(v.is_wrong(), "{model_name} {name} {text}: {}", v.summary());
        assert!(
            kinds(&v).contains(&kind),
            "{model_name} {name} {text}: expected {kind}, got {}",
            v.summary()
        );
        specific += 1;
    }
    println!("{specific} of 26 typical mistakes get a specific diagnosis");
    assert_eq!(specific, 26);
}
