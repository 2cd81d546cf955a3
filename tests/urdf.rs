#![cfg(not(target_arch = "wasm32"))]
#![allow(clippy::unwrap_used, clippy::expect_used)]
//! Constant angles in the checker (answers written with sqrt(3)/2, cos(pi/6), 3^(1/2)/2;
//! decimals that round a root diagnosed), and URDF robot descriptions imported as chains.

use chainlab::kinematics::Chain;
use chainlab::symbolic::check::*;
use chainlab::symbolic::SymbolicChain;

/// A chain tilted by 30° and 45°, leaked so a checker can borrow it.
fn tilted() -> &'static (Chain, SymbolicChain) {
    let chain = chainlab::model::load(
        r#"chainlab = 1
name = "tilted"
point = ["l2", 0, 0]
[parameters]
l2 = 0.4
[[joints]]
name = "q1"
motion = { law = "linear", omega = 0.5 }
[[transforms]]
ops = ["T_Z4(pi/6)", "T_Z6(q1)"]
[[transforms]]
ops = ["T_Z5(pi/4)", "T_Z1(l2)"]
"#,
    )
    .unwrap();
    let symbolic = SymbolicChain::new(&chain).unwrap();
    Box::leak(Box::new((chain, symbolic)))
}

fn checker() -> Checker<'static> {
    let (chain, symbolic) = tilted();
    Checker::new(chain, symbolic, CheckerOptions::default())
}

fn verdict(c: &Checker<'_>, step: &str, position: Position, text: &str) -> EntryVerdict {
    let step = c.step(step).unwrap();
    c.check(&step, &Answer::scalar(position, text))
        .unwrap()
        .entries
        .remove(0)
        .verdict
}

#[test]
fn exact_roots_are_accepted_however_written() {
    let c = checker();
    // T_12 = T_Z4(pi/6)·T_Z6(q1): row 2 is (0, cos(pi/6)·cos(q1)... ) — entry (2, 2).
    for text in [
        "sqrt(3)*cos(q1)/2",
        "cos(pi/6)*cos(q1)",
        "3^(1/2)/2*cos(q1)",
        "cos(q1)*sqrt(0.75)",
        "cos(q1)/(2/sqrt(3))",
        "cos(30*pi/180)*cos(q1)",
    ] {
        let v = verdict(&c, "T_12", Position::Matrix(1, 1), text);
        assert!(v.is_correct(), "{text}: {}", v.message());
    }
    let v = verdict(&c, "T_12", Position::Matrix(2, 2), "sqrt(3)/2");
    assert!(v.is_correct(), "{}", v.message());
    let v = verdict(&c, "T_23", Position::Matrix(0, 2), "1/sqrt(2)");
    assert!(v.is_correct(), "{}", v.message());
}

#[test]
fn a_decimal_for_a_root_is_wrong_and_said_rounded() {
    let c = checker();
    for (text, message) in [
        ("0.866", "rounded: write sqrt(3)/2 for 0.866"),
        ("0.8660254", "rounded: write sqrt(3)/2 for 0.8660254"),
    ] {
        let v = verdict(&c, "T_12", Position::Matrix(2, 2), text);
        let EntryVerdict::Wrong { diagnoses, .. } = &v else {
            panic!("{text}: {v:?}")
        };
        let said: Vec<String> = diagnoses.iter().map(ToString::to_string).collect();
        assert_eq!(said, [message], "{text}");
        assert_eq!(diagnoses[0].kind(), "rounded");
    }
    let v = verdict(&c, "T_12", Position::Matrix(1, 1), "0.866*cos(q1)");
    assert!(
        matches!(&v, EntryVerdict::Wrong { diagnoses, .. } if diagnoses.iter().any(|d| d.kind() == "rounded")),
        "{v:?}"
    );
    // A wrong decimal that rounds no root is not called rounded.
    let v = verdict(&c, "T_12", Position::Matrix(2, 2), "0.5");
    assert!(
        matches!(&v, EntryVerdict::Wrong { diagnoses, .. } if diagnoses.iter().all(|d| d.kind() != "rounded")),
        "{v:?}"
    );
    // The Slovak and Ukrainian words exist.
    for language in [
        chainlab::i18n::Language::Slovak,
        chainlab::i18n::Language::Ukrainian,
    ] {
        let d = Diagnosis::Rounded {
            roundings: vec![Rounding {
                decimal: "0.866".into(),
                exact: "sqrt(3)/2".into(),
            }],
        };
        let text = d.message().render(chainlab::i18n::catalogue(language));
        assert!(
            text.contains("sqrt(3)/2") && !text.contains("urdf."),
            "{text}"
        );
    }
}
