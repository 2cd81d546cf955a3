//! Exercise files and share links: the shipped exercises, overrides, errors with field
//! and line, and links that round-trip and refuse damage without panicking.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use chainlab::exercise::{
    self, base64url, decode, encode, load, load_builtin_exercise, ChainSource, ExerciseError,
    Language, ShareError, EXERCISES, MAX_FILE_BYTES, MAX_STATEMENT_CHARS, SHARE_PREFIX,
};
use chainlab::i18n::english;
use chainlab::steps::steps;
use proptest::prelude::*;

const HEAD: &str = "chainlab-exercise = 1\ntitle = \"T\"\nstatement = \"Find r_1M.\"\n";

fn err(text: &str) -> ExerciseError {
    match load(text) {
        Ok(_) => panic!("expected an error for\n{text}"),
        Err(e) => e,
    }
}

#[test]
fn every_shipped_exercise_loads_multiplies_out_and_its_hints_name_asked_steps() {
    assert!(EXERCISES.len() >= 6);
    for e in EXERCISES {
        let ex = load(e.source).unwrap_or_else(|err| panic!("{}: {err}", e.name));
        assert_eq!(ex.source(), &ChainSource::Builtin(e.name.to_string()));
        // The page multiplies a shipped exercise out only when first needed.
        let workbench = chainlab::workbench::Exercise::from_file(&ex);
        assert!(workbench.is_ok(), "{}: {:?}", e.name, workbench.err());
        assert!(!ex.steps().is_empty(), "{}", e.name);
        let all: Vec<String> = steps(ex.chain()).into_iter().map(|s| s.name).collect();
        for s in ex.steps() {
            assert!(all.contains(&s.name), "{}: {}", e.name, s.name);
        }
        for (step, hints) in ex.all_hints() {
            assert!(
                ex.steps().iter().any(|s| &s.name == step),
                "{}: hint for {step}",
                e.name
            );
            assert!(!hints.is_empty());
        }
        assert!(!ex.statement().text(Language::English).is_empty());
    }
}

#[test]
fn the_paper_exercises_ask_the_papers_steps_in_three_languages() {
    let rr = load_builtin_exercise("rr-paper").unwrap();
    let names: Vec<&str> = rr.steps().iter().map(|s| s.name.as_str()).collect();
    assert_eq!(
        names,
        ["T_12", "T_23[1]", "T_23[2]", "T_23", "T_13", "r_1M"]
    );
    assert!(rr.labels() && rr.checker_options().labels && rr.reveal());
    for name in names {
        assert!(
            !rr.hints(name).is_empty(),
            "rr-paper has no hint for {name}"
        );
    }
    let rtt = load_builtin_exercise("rtt-paper").unwrap();
    let names: Vec<&str> = rtt.steps().iter().map(|s| s.name.as_str()).collect();
    assert_eq!(
        names,
        ["T_12", "T_23", "T_34", "T_13", "T_14", "r_1M", "v_1M", "a_1M"]
    );
    for ex in [&rr, &rtt] {
        assert_eq!(
            ex.statement().languages(),
            [Language::English, Language::Slovak, Language::Ukrainian]
        );
        assert!(ex
            .statement()
            .text(Language::Slovak)
            .contains("koncového bodu M"));
        assert!(ex
            .statement()
            .text(Language::Slovak)
            .contains("transformačných matíc"));
        assert!(ex.statement().text(Language::Ukrainian).contains("матриц"));
        assert!(ex
            .statement()
            .text(Language::Ukrainian)
            .contains("виконавчого пристрою"));
    }
    let puma = load_builtin_exercise("puma560").unwrap();
    let names: Vec<&str> = puma.steps().iter().map(|s| s.name.as_str()).collect();
    assert!(names.contains(&"T_17") && names.contains(&"r_1M"));
    assert!(!names.contains(&"v_1M") && !names.contains(&"a_1M"));
    assert!(load_builtin_exercise("nope").is_err());
}

#[test]
fn without_steps_every_step_is_asked_in_the_papers_order() {
    let ex = load(&format!("{HEAD}model = \"rr-paper\"\n")).unwrap();
    let all: Vec<String> = steps(ex.chain()).into_iter().map(|s| s.name).collect();
    let asked: Vec<String> = ex.steps().iter().map(|s| s.name.clone()).collect();
    assert_eq!(asked, all);
    assert!(ex.reveal() && !ex.shorthand() && !ex.labels());
}

#[test]
fn a_parameter_override_changes_r_1m() {
    let base = load(&format!("{HEAD}model = \"rr-paper\"\n")).unwrap();
    let t = 2.0;
    let r0 = base.chain().evaluate(t).unwrap().r_1m();
    // rr-paper: |r_1M| = l2 + l3 = 0.7 m.
    assert!((r0.truncate().length() - 0.7).abs() < 1e-12);
    let ex = load(&format!(
        "{HEAD}model = \"rr-paper\"\n[parameters]\nl2 = 1.0\nl3 = {{ value = 500, unit = \"mm\" }}\n"
    ))
    .unwrap();
    let r = ex.chain().evaluate(t).unwrap().r_1m();
    assert!((r.truncate().length() - 1.5).abs() < 1e-12, "{r:?}");
    assert!((r.truncate().normalize() - r0.truncate().normalize()).length() < 1e-12);
}

#[test]
fn a_motion_override_changes_the_law() {
    let ex = load(&format!(
        "{HEAD}model = \"rr-paper\"\n[motion]\nphi2 = {{ law = \"constant\", q0 = 0 }}\nq2 = {{ law = \"constant\", q0 = 0 }}\n"
    ))
    .unwrap();
    // Both joints held at 0: M stays at [l2 + l3, 0, 0].
    let r = ex.chain().evaluate(5.0).unwrap().r_1m();
    assert!((r.x - 0.7).abs() < 1e-12 && r.y.abs() < 1e-12, "{r:?}");
    let e = err(&format!(
        "{HEAD}model = \"rr-paper\"\n[motion]\nphi9 = {{ law = \"constant\", q0 = 0 }}\n"
    ));
    assert_eq!((e.line, e.field.as_str()), (6, "motion.phi9"));
    assert!(e.what().render(english()).contains("phi2, phi3"), "{e}");
    let e = err(&format!(
        "{HEAD}model = \"rr-paper\"\n[motion]\nphi2 = {{ law = \"linear\", omgea = 1 }}\n"
    ));
    assert_eq!(e.line, 6, "{e}");
}

#[test]
fn errors_name_field_and_line() {
    let e = err(&format!(
        "{HEAD}model = \"rr-paper\"\nsteps = [\"T_12\",\n  \"T_99\"]\n"
    ));
    assert_eq!((e.line, e.column, e.field.as_str()), (6, 3, "steps[1]"));
    assert!(
        e.what().render(english()).contains("'T_99' is not a step"),
        "{e}"
    );
    assert!(
        e.to_string().starts_with("line 6, column 3 (steps[1])"),
        "{e}"
    );

    let e = err(&format!("{HEAD}model = \"rr-papper\"\n"));
    assert_eq!((e.line, e.field.as_str()), (4, "model"));
    assert!(e.what().render(english()).contains("rr-paper, "), "{e}");

    let e = err(&format!(
        "{HEAD}model = \"rr-paper\"\n[parameters]\nl9 = 1\n"
    ));
    assert_eq!((e.line, e.field.as_str()), (6, "parameters.l9"));
    assert!(e.what().render(english()).contains("l2, l3"), "{e}");
    let e = err(&format!(
        "{HEAD}model = \"rr-paper\"\n[parameters]\nl2 = {{ value = 1, unit = \"inch\" }}\n"
    ));
    assert_eq!((e.line, e.field.as_str()), (6, "parameters.l2"));
    assert!(
        e.what().render(english()).contains("unknown unit 'inch'"),
        "{e}"
    );
    let e = err(&format!(
        "{HEAD}model = \"rr-paper\"\n[parameters]\nl2 = nan\n"
    ));
    assert_eq!((e.line, e.field.as_str()), (6, "parameters.l2"));

    let long = "x".repeat(MAX_STATEMENT_CHARS + 1);
    let e = err(&format!(
        "chainlab-exercise = 1\ntitle = \"T\"\nmodel = \"rr-paper\"\nstatement = \"{long}\"\n"
    ));
    assert_eq!((e.line, e.field.as_str()), (4, "statement"));
    assert!(e.what().render(english()).contains("at most 20000"), "{e}");

    let e = err(&format!("{HEAD}model = = \"rr-paper\"\n"));
    assert_eq!(e.line, 4, "{e}");
    let e = err(&format!("{HEAD}model = \"rr-paper\"\ncolour = 3\n"));
    assert_eq!(e.line, 5, "{e}");
    assert!(e.what().render(english()).contains("colour"), "{e}");
    let e = err("chainlab-exercise = 2\ntitle = \"T\"\nstatement = \"s\"\nmodel = \"rr-paper\"\n");
    assert_eq!((e.line, e.field.as_str()), (1, "chainlab-exercise"));

    let e = err(&format!("{HEAD}model = \"rr-paper\"\n[statement.fr]\n"));
    assert!(e.line > 0, "{e}");
    let e = err("chainlab-exercise = 1\ntitle = \"T\"\nmodel = \"rr-paper\"\n[statement]\nen = \"a\"\nfr = \"b\"\n");
    assert_eq!(e.field, "statement.fr", "{e}");
    assert!(
        e.what().render(english()).contains("use en, sk or uk"),
        "{e}"
    );

    let e = err(&format!(
        "{HEAD}model = \"rr-paper\"\nsteps = [\"T_12\"]\n[hints]\nT_13 = [\"multiply\"]\n"
    ));
    assert_eq!((e.line, e.field.as_str()), (7, "hints.T_13"));
    assert!(
        e.what().render(english()).contains("does not ask it"),
        "{e}"
    );
    let e = err(&format!(
        "{HEAD}model = \"rr-paper\"\n[hints]\nT_99 = [\"multiply\"]\n"
    ));
    assert_eq!((e.line, e.field.as_str()), (6, "hints.T_99"));
    let e = err(&format!(
        "{HEAD}model = \"rr-paper\"\nsteps = [\"T_12\", \"T_12\"]\n"
    ));
    assert!(e.what().render(english()).contains("asked twice"), "{e}");
    let e = err(&format!("{HEAD}model = \"rr-paper\"\nsteps = []\n"));
    assert_eq!(e.field, "steps");
    let e = err(HEAD);
    assert_eq!(e.field, "model");
    let e = err(&format!("{HEAD}model = \"rr-paper\"\nchain = \"x\"\n"));
    assert!(e.what().render(english()).contains("not both"), "{e}");
    let e = err(&format!("{HEAD}title2 = 1\n"));
    assert!(e.line > 0, "{e}");
    let e = err(
        "chainlab-exercise = 1\ntitle = \"a\\u0007b\"\nstatement = \"s\"\nmodel = \"rr-paper\"\n",
    );
    assert_eq!((e.line, e.field.as_str()), (2, "title"));
    assert!(e.what().render(english()).contains("U+0007"), "{e}");
}

#[test]
fn the_file_size_is_bounded() {
    let big = format!(
        "{HEAD}model = \"rr-paper\"\n# {}\n",
        "x".repeat(MAX_FILE_BYTES)
    );
    let e = err(&big);
    assert_eq!(e.line, 0);
    assert!(e.what().render(english()).contains("256 KiB"), "{e}");
    let many: Vec<String> = (0..201).map(|_| "\"T_12\"".to_string()).collect();
    let e = err(&format!(
        "{HEAD}model = \"rr-paper\"\nsteps = [{}]\n",
        many.join(", ")
    ));
    assert!(e.what().render(english()).contains("at most 200"), "{e}");
    let hints: Vec<String> = (0..201).map(|_| "\"h\"".to_string()).collect();
    let e = err(&format!(
        "{HEAD}model = \"rr-paper\"\n[hints]\nT_12 = [{}]\n",
        hints.join(", ")
    ));
    assert!(e.what().render(english()).contains("at most 200"), "{e}");
}

const INLINE: &str = r#"chainlab-exercise = 1
title = "A slider"
statement = "Find r_1M."
chain = """
chainlab = 1
name = "slider"
point = ["l", 0, 0]
[parameters]
l = 0.5
[[joints]]
name = "s"
unit = "m"
motion = { law = "linear", q0 = 0, omega = 0.1 }
[[transforms]]
ops = ["T_Z1(s)"]
"""
steps = ["T_12", "r_1M"]
"#;

#[test]
fn an_inline_chain_loads_and_its_errors_are_on_the_exercises_lines() {
    let ex = load(INLINE).unwrap();
    assert_eq!(ex.source(), &ChainSource::Inline);
    let r = ex.chain().evaluate(2.0).unwrap().r_1m();
    assert!((r.x - 0.7).abs() < 1e-12);
    // Line 15 of the exercise is `ops = ["T_Z1(s)"]`; `s` is column 14.
    let e = err(&INLINE.replace("T_Z1(s)", "T_Z1(s9)"));
    assert_eq!(
        (e.line, e.column, e.field.as_str()),
        (15, 14, "chain.transforms[0].ops[0]"),
        "{e}"
    );
    assert!(
        e.what().render(english()).contains("unknown symbol 's9'"),
        "{e}"
    );
    let e = err(&INLINE.replace("l = 0.5", "l = = 0.5"));
    assert_eq!(e.line, 9, "{e}");
    // Without a line break after the opening quotes, line 1 of the chain is the
    // exercise's line 4 and its columns shift past `chain = """`.
    let same_line = INLINE.replace("chain = \"\"\"\nchainlab = 1", "chain = \"\"\"chainlab = 2");
    let e = err(&same_line);
    assert_eq!(
        (e.line, e.column, e.field.as_str()),
        (4, 23, "chain.chainlab"),
        "{e}"
    );
    let e = err(&INLINE.replace("steps = [\"T_12\", \"r_1M\"]", "steps = [\"T_23\"]"));
    assert_eq!((e.line, e.field.as_str()), (17, "steps[0]"), "{e}");
    // An override of an inline chain.
    let ex = load(&format!("{INLINE}[parameters]\nl = 1.5\n")).unwrap();
    let r = ex.chain().evaluate(0.0).unwrap().r_1m();
    assert!((r.x - 1.5).abs() < 1e-12);
}

#[test]
fn share_links_round_trip_every_shipped_exercise_and_are_short() {
    for e in EXERCISES {
        let link = encode(e.source);
        assert!(link.starts_with(SHARE_PREFIX));
        assert!(link
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.')));
        assert_eq!(decode(&link).unwrap(), e.source, "{}", e.name);
        assert_eq!(decode(&format!("#{link}")).unwrap(), e.source);
        let plain = base64url::encode(e.source.as_bytes());
        assert!(
            link.len() * 10 < plain.len() * 6,
            "{}: {} vs {}",
            e.name,
            link.len(),
            plain.len()
        );
        load(&decode(&link).unwrap()).unwrap();
    }
}

#[test]
fn tampered_and_oversized_links_are_refused() {
    let link = encode(EXERCISES[0].source);
    assert!(matches!(
        decode(&link.replacen("e1.", "e9.", 1)),
        Err(ShareError::UnknownVersion { .. })
    ));
    let mut bad = link.clone();
    bad.insert(10, '*');
    assert!(matches!(
        decode(&bad),
        Err(ShareError::BadBase64 { position: 11, .. })
    ));
    let cut = &link[..link.len() / 2];
    assert!(decode(cut).is_err());
    // Flip characters in the middle: an error or some other text, never a panic.
    for i in (SHARE_PREFIX.len()..link.len()).step_by(7) {
        let mut chars: Vec<char> = link.chars().collect();
        chars[i] = if chars[i] == 'A' { 'B' } else { 'A' };
        let _ = decode(&chars.into_iter().collect::<String>());
    }
    let huge = encode(&"a".repeat(MAX_FILE_BYTES * 4));
    assert_eq!(decode(&huge), Err(ShareError::TooLarge));
    assert!(!ShareError::TooLarge.to_string().is_empty());
}

proptest! {
    #[test]
    fn any_text_round_trips(text in "\\PC{0,400}") {
        prop_assert_eq!(decode(&encode(&text)).unwrap(), text);
    }

    #[test]
    fn random_text_never_panics(text in ".{0,200}") {
        let _ = decode(&text);
        let _ = decode(&format!("e1.{text}"));
    }

    #[test]
    fn random_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        let _ = decode(&format!("e1.{}", base64url::encode(&bytes)));
    }

    #[test]
    fn random_exercise_text_never_panics(text in ".{0,200}") {
        let _ = exercise::load(&text);
        let _ = exercise::load(&format!("{HEAD}{text}"));
    }
}

#[test]
fn every_example_in_the_format_doc_loads() {
    let doc = include_str!("../../docs/exercise-format.md");
    let mut count = 0;
    for block in doc.split("```toml\n").skip(1) {
        let text = block.split("```").next().unwrap();
        if text.starts_with("chainlab-exercise") {
            load(text).unwrap_or_else(|e| panic!("{e}\n{text}"));
            count += 1;
        }
    }
    // The first example, the inline chain, numeric steps, variants and one per built-in
    // model.
    assert_eq!(count, 4 + chainlab::model::BUILTIN.len());
}

#[test]
fn the_documented_errors_are_the_real_ones() {
    let e = err(&format!(
        "{HEAD}model = \"rr-paper\"\nsteps = [\"T_12\",\n  \"T_99\"]\n"
    ));
    assert_eq!(
        e.to_string(),
        "line 6, column 3 (steps[1]): 'T_99' is not a step of this chain (its steps: T_12, T_23[1], T_23[2], T_23, T_13, r_1M, v_1M, a_1M)"
    );
    let e = err(&format!(
        "{HEAD}model = \"rr-paper\"\n[parameters]\nl9 = 1\n"
    ));
    assert_eq!(
        e.to_string(),
        "line 6, column 6 (parameters.l9): the chain has no parameter 'l9' (its parameters: l2, l3)"
    );
    let e = err(&INLINE.replace("T_Z1(s)", "T_Z1(s9)"));
    assert_eq!(
        e.to_string(),
        "line 15, column 14 (chain.transforms[0].ops[0]): unknown symbol 's9' (defined: l, s, t)"
    );
}

#[test]
fn statements_of_the_wrong_shape_and_huge_chains_are_refused() {
    let e = err("chainlab-exercise = 1\ntitle = \"T\"\nmodel = \"rr-paper\"\nstatement = 3\n");
    assert_eq!((e.line, e.field.as_str()), (4, "statement"));
    assert!(
        e.what().render(english()).contains("table of languages"),
        "{e}"
    );
    let e =
        err("chainlab-exercise = 1\ntitle = \"T\"\nmodel = \"rr-paper\"\n[statement]\nen = 1\n");
    assert_eq!(e.field, "statement.en");
    assert!(
        e.what().render(english()).contains("must be a string"),
        "{e}"
    );
    let e = err("chainlab-exercise = 1\ntitle = \"T\"\nmodel = \"rr-paper\"\n[statement]\n");
    assert!(e.what().render(english()).contains("no text"), "{e}");
    let ex = load("chainlab-exercise = 1\ntitle = \"T\"\nmodel = \"rr-paper\"\n[statement]\nuk = \"Знайдіть r_1M.\"\n").unwrap();
    assert_eq!(ex.statement().text(Language::English), "Знайдіть r_1M.");

    let mut chain = String::from("chainlab = 1\nname = \"long\"\npoint = [0, 0, 0]\n");
    for _ in 0..=exercise::MAX_CHAIN_TRANSFORMS {
        chain.push_str("[[transforms]]\nops = [\"T_Z1(1)\"]\n");
    }
    let e = err(&format!("{HEAD}chain = '''\n{chain}'''\n"));
    assert_eq!((e.line, e.field.as_str()), (4, "chain"));
    assert!(
        e.what().render(english()).contains("at most 50 transforms"),
        "{e}"
    );
}

#[test]
fn every_asked_step_has_a_solution_the_checker_accepts() {
    use chainlab::symbolic::Rendering;
    use chainlab::workbench::Exercise;
    for e in EXERCISES {
        let ex = load(e.source).unwrap();
        let bench =
            Exercise::new(ex.chain().clone()).unwrap_or_else(|err| panic!("{}: {err}", e.name));
        for step in ex.steps() {
            let cells = bench
                .solution(step, Rendering::Simplified, ex.labels())
                .unwrap_or_else(|| panic!("{}: no solution for {}", e.name, step.name));
            let check = bench.check(step, &cells, ex.labels()).unwrap();
            assert!(check.is_correct(), "{}: {}", e.name, step.name);
        }
    }
}

/// The shipped exercises carry `[[tests]]` since 2026-12-17, and their titles and hints
/// in three languages since later that day; the students' work on them is kept under the
/// keys it had before (the fingerprints of the files as they were).
#[test]
fn the_shipped_exercises_keep_their_work_keys_from_before_their_tests() {
    for (name, key) in [
        ("planar-3r", "8e4dbfcda74d4c99"),
        ("puma560", "1434ec45a3aff079"),
        ("rr-paper", "81e516abae75d47f"),
        ("rrtr-basket", "43dad01a0223a890"),
        ("rtt-paper", "3c1cd7f7bea4ec44"),
        ("rtt-variants", "386e4fedf056e32d"),
        ("scara", "1c3edec3b0dc13f5"),
    ] {
        let text = std::fs::read_to_string(format!("exercises/{name}.toml")).unwrap();
        assert!(text.contains("[[tests]]"), "{name} carries tests");
        assert_eq!(
            chainlab::exercise::address::work_fingerprint(&text),
            key,
            "{name}"
        );
    }
}
