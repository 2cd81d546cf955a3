//! Any text as a student's entry of rr-paper's T_13 (the first byte picks the entry, and
//! whether the answer uses joint labels), and the same text pasted as a whole matrix:
//! the checker never panics, keeps the text as typed, and says "correct" only when the
//! exact check (or, outside the exact class, the numeric check) agrees.
#![no_main]

use std::sync::OnceLock;

use chainlab::check::{Answer, Checker, CheckerOptions, EntryVerdict, Position};
use chainlab::expr::parse;
use chainlab::kinematics::Chain;
use chainlab::steps::{find, Shape};
use chainlab::symbolic::{equivalent_to_form, CheckOptions, DecidedBy, Form, SymbolicChain};
use libfuzzer_sys::fuzz_target;

fn fixture() -> &'static (Chain, SymbolicChain) {
    static FIXTURE: OnceLock<(Chain, SymbolicChain)> = OnceLock::new();
    FIXTURE.get_or_init(|| {
        let chain = chainlab::model::load_builtin("rr-paper").expect("rr-paper is built in");
        let symbolic = SymbolicChain::new(&chain).expect("rr-paper is in the exact class");
        (chain, symbolic)
    })
}

fuzz_target!(|data: &[u8]| {
    let Some((&selector, rest)) = data.split_first() else {
        return;
    };
    let Ok(text) = std::str::from_utf8(rest) else {
        return;
    };
    let (chain, symbolic) = fixture();
    let labels = selector & 0x80 != 0;
    let checker = Checker::new(
        chain,
        symbolic,
        CheckerOptions {
            labels,
            ..CheckerOptions::default()
        },
    );
    let t13 = find(chain, "T_13").expect("rr-paper has T_13");
    let (row, col) = (usize::from((selector >> 2) & 3), usize::from(selector & 3));
    let result = checker
        .check(&t13, &Answer::scalar(Position::Matrix(row, col), text))
        .expect("one entry of T_13 is an answer to T_13");
    let entry = &result.entries[0];
    assert_eq!(entry.text, text);
    let reference = symbolic.partial()[1].get(row, col).expect("a 4×4 matrix");

    // What the checker read: MATLAB's .* ./ .^ as * / ^, the statement's display names
    // (φ2 or ϕ2 with either phi, φ₂, π) in ASCII, labels renamed. An entry whose names
    // the chain does not know is unreadable, so spelling out the letters in the text is
    // enough for every entry judged right or wrong.
    let mut read = text
        .replace(".*", " *")
        .replace("./", " /")
        .replace(".^", " ^")
        .replace(['φ', 'ϕ'], "phi")
        .replace('π', "pi");
    for (i, sub) in ('₀'..='₉').enumerate() {
        read = read.replace(sub, &i.to_string());
    }
    match (&entry.verdict, parse(&read)) {
        (EntryVerdict::Unreadable { error }, _) => {
            assert!(error.column >= 1 && error.column <= text.chars().count() + 1);
        }
        (verdict, Ok(e)) => {
            let e = checker.naming().to_chain(&e);
            let numeric = || equivalent_to_form(&e, reference, &CheckOptions::default());
            match verdict {
                EntryVerdict::Correct {
                    decided_by: DecidedBy::Exact,
                } => {
                    assert_eq!(Form::from_expr(&e).as_ref(), Ok(reference), "{text}");
                }
                EntryVerdict::Correct { .. } => assert!(numeric().is_equivalent(), "{text}"),
                EntryVerdict::Wrong { .. } => assert!(numeric().is_different(), "{text}"),
                _ => {}
            }
        }
        (verdict, Err(_)) => panic!("{text}: unparseable text was judged {verdict:?}"),
    }

    if selector & 0x40 != 0 {
        if let Ok(answer) = Answer::from_text(text, Shape::Matrix) {
            let whole = checker.check(&t13, &answer).expect("a 4×4 answer to T_13");
            assert_eq!(whole.entries.len(), 16);
        }
    }
});
