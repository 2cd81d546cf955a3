#![allow(clippy::unwrap_used, clippy::expect_used)]
//! Every step of every shipped exercise against answers computed outside Chainlab: sympy
//! multiplied out each arm's geometry typed by hand (scripts/fixtures.py; the files under
//! tests/fixtures/answers/ are its output, committed). Each correct file is accepted by
//! `chainlab check`, by `chainlab grade` and by the checker the page uses
//! (`workbench::Exercise`); each named mistake the script built from its wrong reference
//! (the product in the reversed order, the angle in the other direction, the calculator
//! in degrees, ...) is wrong there with that diagnosis. An exercise whose steps change
//! without new fixtures fails here: run `python3 scripts/fixtures.py`.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use chainlab::exercise::{load, ExerciseFile};
use chainlab::workbench::Exercise;
use serde_json::Value;

use crate::support;
use support::chainlab;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Every shipped exercise: its name (`rr-paper`), its path and the file loaded.
fn exercises() -> Vec<(String, PathBuf, ExerciseFile)> {
    let mut out: Vec<_> = std::fs::read_dir(root().join("exercises"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .map(|p| {
            let name = p.file_stem().unwrap().to_str().unwrap().to_string();
            let file = load(&std::fs::read_to_string(&p).unwrap())
                .unwrap_or_else(|e| panic!("{name}: {e}"));
            (name, p, file)
        })
        .collect();
    out.sort_by(|a, b| a.0.cmp(&b.0));
    assert!(out.len() >= 7, "only {} shipped exercises", out.len());
    out
}

fn fixture(name: &str, file: &str) -> PathBuf {
    root().join("tests/fixtures/answers").join(name).join(file)
}

fn read_toml(path: &Path) -> toml::Table {
    let text = std::fs::read_to_string(path)
        .unwrap_or_else(|e| panic!("{}: {e} (run python3 scripts/fixtures.py)", path.display()));
    text.parse()
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The `[answers]` of an answer file, each as the cells the page has, row by row.
fn answers(path: &Path) -> Vec<(String, Vec<String>)> {
    let table = read_toml(path);
    let answers = table["answers"].as_table().unwrap();
    answers
        .iter()
        .map(|(k, v)| {
            let cell = |v: &toml::Value| v.as_str().expect("fixtures write strings").to_string();
            let rows = v.as_array().unwrap();
            let cells = if rows[0].is_array() {
                rows.iter()
                    .flat_map(|r| r.as_array().unwrap().iter().map(cell))
                    .collect()
            } else {
                rows.iter().map(cell).collect()
            };
            (k.clone(), cells)
        })
        .collect()
}

/// The diagnosis kinds each mistake is, by step: `wrong.expect.toml`.
fn expected(path: &Path) -> Vec<(String, Vec<String>)> {
    read_toml(path)
        .iter()
        .map(|(step, t)| {
            let kinds = t["diagnoses"]
                .as_array()
                .unwrap()
                .iter()
                .map(|k| k.as_str().unwrap().to_string())
                .collect();
            (step.clone(), kinds)
        })
        .collect()
}

fn students(name: &str) -> Vec<String> {
    let dir = root().join("tests/fixtures/answers").join(name);
    let mut out: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| {
            let n = e.unwrap().file_name().into_string().unwrap();
            n.strip_prefix("student-")?
                .strip_suffix(".toml")
                .map(String::from)
        })
        .collect();
    out.sort();
    out
}

fn model_of(file: &ExerciseFile) -> String {
    file.chain().spec().name.clone()
}

fn symbolic_asked(file: &ExerciseFile) -> Vec<String> {
    file.asked()
        .iter()
        .filter(|s| !s.contains('@'))
        .cloned()
        .collect()
}

fn numeric_asked(file: &ExerciseFile) -> Vec<String> {
    file.asked()
        .iter()
        .filter(|s| s.contains('@'))
        .cloned()
        .collect()
}

fn json_of(args: &[&str], code: i32) -> Value {
    let o = chainlab(args);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(code), "{args:?}: {err}");
    serde_json::from_slice(&o.stdout).unwrap_or_else(|e| panic!("{args:?}: {e}"))
}

/// `chainlab grade EXERCISE FILE --format json`: each step's status and diagnosis kinds.
fn graded(exercise: &Path, file: &Path) -> Vec<(String, String, Vec<String>)> {
    let json = json_of(
        &[
            "grade",
            exercise.to_str().unwrap(),
            file.to_str().unwrap(),
            "--format",
            "json",
        ],
        0,
    );
    json["students"][0]["steps"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| {
            (
                s["step"].as_str().unwrap().to_string(),
                s["status"].as_str().unwrap().to_string(),
                kinds_json(&s["diagnoses"]),
            )
        })
        .collect()
}

fn kinds_json(v: &Value) -> Vec<String> {
    v.as_array()
        .map(|a| {
            a.iter()
                .map(|d| d["kind"].as_str().unwrap().to_string())
                .collect()
        })
        .unwrap_or_default()
}

/// The kinds said about a symbolic step on the page: of the whole step and of its entries.
fn page_kinds(check: &chainlab::check::StepCheck) -> BTreeSet<String> {
    check
        .diagnoses
        .iter()
        .map(|d| d.kind().to_string())
        .chain(
            check
                .entries
                .iter()
                .flat_map(|e| e.verdict.diagnoses().iter().map(|d| d.kind().to_string())),
        )
        .collect()
}

#[test]
fn every_step_every_shipped_exercise_asks_has_a_fixture() {
    for (name, _, file) in exercises() {
        let symbolic = symbolic_asked(&file);
        for form in ["correct.toml", "simplified.toml"] {
            let keys: Vec<String> = answers(&fixture(&name, form))
                .into_iter()
                .map(|(k, _)| k)
                .collect();
            assert_eq!(
                keys, symbolic,
                "{name}/{form}: not the steps the exercise asks"
            );
        }
        assert!(
            !expected(&fixture(&name, "wrong.expect.toml")).is_empty(),
            "{name}: no mistake"
        );
        let numeric = numeric_asked(&file);
        let ids = students(&name);
        assert_eq!(
            ids.is_empty(),
            numeric.is_empty(),
            "{name}: numeric steps {numeric:?}, fixtures for {ids:?}"
        );
        for id in ids {
            let keys: Vec<String> = answers(&fixture(&name, &format!("student-{id}.toml")))
                .into_iter()
                .map(|(k, _)| k)
                .collect();
            assert_eq!(keys, numeric, "{name}/student-{id}.toml");
        }
    }
}

#[test]
fn chainlab_check_accepts_every_correct_fixture() {
    for (name, _, file) in exercises() {
        let model = model_of(&file);
        for form in ["correct.toml", "simplified.toml"] {
            let path = fixture(&name, form);
            let json = json_of(
                &["check", &model, path.to_str().unwrap(), "--format", "json"],
                0,
            );
            assert_eq!(json["correct"], true, "{name}/{form}: {json:#}");
            let n = symbolic_asked(&file).len();
            assert_eq!(json["summary"]["answers_correct"], n, "{name}/{form}");
            for a in json["answers"].as_array().unwrap() {
                for e in a["entries"].as_array().unwrap() {
                    assert_eq!(e["verdict"], "correct", "{name}/{form} {}: {e}", a["key"]);
                }
            }
        }
    }
}

#[test]
fn chainlab_grade_accepts_every_correct_fixture_with_the_exercises_options() {
    for (name, path, _) in exercises() {
        for form in ["correct.toml", "simplified.toml"] {
            let steps = graded(&path, &fixture(&name, form));
            for (step, status, kinds) in steps {
                let want = if step.contains('@') {
                    "missing"
                } else {
                    "correct"
                };
                assert_eq!(status, want, "{name}/{form} {step}: {kinds:?}");
            }
        }
        for id in students(&name) {
            let steps = graded(&path, &fixture(&name, &format!("student-{id}.toml")));
            for (step, status, kinds) in steps {
                let want = if step.contains('@') {
                    "correct"
                } else {
                    "missing"
                };
                assert_eq!(status, want, "{name}/student-{id} {step}: {kinds:?}");
            }
        }
    }
}

#[test]
fn the_pages_checker_accepts_every_correct_fixture() {
    for (name, _, file) in exercises() {
        let bench = Exercise::from_file(&file).unwrap();
        for form in ["correct.toml", "simplified.toml"] {
            for (key, cells) in answers(&fixture(&name, form)) {
                let step = bench.step(&key).unwrap();
                let check = bench.check(&step, &cells, file.labels()).unwrap();
                let wrong: Vec<String> = check
                    .entries
                    .iter()
                    .filter(|e| !e.verdict.is_correct())
                    .map(|e| format!("{}: {} → {}", e.position, e.text, e.verdict.summary()))
                    .collect();
                assert!(wrong.is_empty(), "{name}/{form} {key}: {wrong:#?}");
            }
        }
        for id in students(&name) {
            let variant = file.for_student(&id).unwrap();
            let bench = Exercise::from_file(&variant.exercise).unwrap();
            for (key, cells) in answers(&fixture(&name, &format!("student-{id}.toml"))) {
                let check = bench.numeric().check(&key, &cells).unwrap().unwrap();
                assert!(check.is_correct(), "{name}/student-{id} {key}: {check:?}");
            }
        }
    }
}

#[test]
fn one_students_numbers_are_wrong_for_another_student() {
    // The variants' values matter: the fixtures were computed with each student's own.
    for (name, _, file) in exercises() {
        let ids = students(&name);
        if ids.len() < 2 {
            continue;
        }
        let other = Exercise::from_file(&file.for_student(&ids[1]).unwrap().exercise).unwrap();
        for (key, cells) in answers(&fixture(&name, &format!("student-{}.toml", ids[0]))) {
            let check = other.numeric().check(&key, &cells).unwrap().unwrap();
            assert!(
                !check.is_correct(),
                "{name}: {}'s {key} is right for {}",
                ids[0],
                ids[1]
            );
        }
    }
}

/// Asserts `status` is wrong and `said` names every kind the mistake is.
#[track_caller]
fn names_the_mistake(what: &str, correct: bool, said: &BTreeSet<String>, kinds: &[String]) {
    assert!(!correct, "{what}: a mistake checked correct");
    for k in kinds {
        assert!(
            said.contains(k),
            "{what}: the mistake {k} is not said, only {said:?}"
        );
    }
}

#[test]
fn every_built_mistake_is_wrong_with_its_diagnosis_in_chainlab_check_and_grade() {
    for (name, path, file) in exercises() {
        let model = model_of(&file);
        let wrong = fixture(&name, "wrong.toml");
        let json = json_of(
            &["check", &model, wrong.to_str().unwrap(), "--format", "json"],
            1,
        );
        let by_grade = graded(&path, &wrong);
        for (step, kinds) in expected(&fixture(&name, "wrong.expect.toml")) {
            let a = json["answers"]
                .as_array()
                .unwrap()
                .iter()
                .find(|a| a["key"] == step.as_str())
                .unwrap_or_else(|| panic!("{name}: check reports no {step}"));
            let said: BTreeSet<String> = kinds_json(&a["diagnoses"])
                .into_iter()
                .chain(
                    a["entries"]
                        .as_array()
                        .unwrap()
                        .iter()
                        .flat_map(|e| kinds_json(&e["diagnoses"])),
                )
                .collect();
            names_the_mistake(
                &format!("chainlab check {name} {step}"),
                a["status"] == "correct",
                &said,
                &kinds,
            );
            let (_, status, said) = by_grade.iter().find(|(s, _, _)| *s == step).unwrap();
            names_the_mistake(
                &format!("chainlab grade {name} {step}"),
                status != "wrong",
                &said.iter().cloned().collect(),
                &kinds,
            );
        }
        for id in students(&name) {
            let wrong = fixture(&name, &format!("wrong-{id}.toml"));
            let by_grade = graded(&path, &wrong);
            for (step, kinds) in expected(&fixture(&name, &format!("wrong-{id}.expect.toml"))) {
                let (_, status, said) = by_grade.iter().find(|(s, _, _)| *s == step).unwrap();
                names_the_mistake(
                    &format!("chainlab grade {name} {id} {step}"),
                    status != "wrong",
                    &said.iter().cloned().collect(),
                    &kinds,
                );
            }
        }
    }
}

#[test]
fn every_built_mistake_is_wrong_with_its_diagnosis_on_the_page() {
    for (name, _, file) in exercises() {
        let bench = Exercise::from_file(&file).unwrap();
        let wrong = answers(&fixture(&name, "wrong.toml"));
        for (step, kinds) in expected(&fixture(&name, "wrong.expect.toml")) {
            let cells = &wrong.iter().find(|(k, _)| *k == step).unwrap().1;
            let s = bench.step(&step).unwrap();
            let check = bench.check(&s, cells, file.labels()).unwrap();
            names_the_mistake(
                &format!("page {name} {step}"),
                check.is_correct(),
                &page_kinds(&check),
                &kinds,
            );
        }
        for id in students(&name) {
            let variant = file.for_student(&id).unwrap();
            let bench = Exercise::from_file(&variant.exercise).unwrap();
            let wrong = answers(&fixture(&name, &format!("wrong-{id}.toml")));
            for (step, kinds) in expected(&fixture(&name, &format!("wrong-{id}.expect.toml"))) {
                let cells = &wrong.iter().find(|(k, _)| *k == step).unwrap().1;
                let check = bench.numeric().check(&step, cells).unwrap().unwrap();
                let said = check.kinds().into_iter().map(String::from).collect();
                names_the_mistake(
                    &format!("page {name} {id} {step}"),
                    check.is_correct(),
                    &said,
                    &kinds,
                );
            }
        }
    }
}
