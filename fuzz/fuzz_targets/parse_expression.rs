//! Any text: the expression parser returns an expression or an error with a column
//! inside the text, never panics; a parsed expression prints and parses back to the same
//! text, and evaluates in a chain without panicking.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    match chainlab::expr::parse(text) {
        Ok(e) => {
            let shown = e.to_string();
            let again = chainlab::expr::parse(&shown).expect("printed form parses");
            assert_eq!(again.to_string(), shown);
            let _ = chainlab::kinematics::parse_operation(&format!("T_Z6({text})"));
        }
        Err(err) => assert!(err.column >= 1 && err.column <= text.chars().count() + 1),
    }
});
