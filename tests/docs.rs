#![cfg(not(target_arch = "wasm32"))]
//! The teacher's docs run: every file of `docs/teaching.md` is written, every command of
//! its `sh` blocks (and of the `variant`, `grade` and `test` sections of `docs/cli.md`)
//! runs and succeeds in a fresh directory holding a copy of `exercises/`, and every
//! line of a `text` block that follows a command block is in that block's output. The
//! numeric example of `docs/answers-format.md` is checked and correct.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::{Path, PathBuf};
use std::process::Command;

/// The fenced blocks of a Markdown text: (info string, the line before, the body).
fn blocks(doc: &str) -> Vec<(String, String, String)> {
    let mut out = Vec::new();
    let mut lines = doc.lines().peekable();
    let mut before = String::new();
    while let Some(line) = lines.next() {
        if let Some(info) = line.strip_prefix("```") {
            let mut body = String::new();
            for l in lines.by_ref() {
                if l.starts_with("```") {
                    break;
                }
                body.push_str(l);
                body.push('\n');
            }
            out.push((info.to_string(), before.clone(), body));
            before.clear();
        } else if !line.trim().is_empty() {
            before = line.to_string();
        }
    }
    out
}

struct Dir(PathBuf);

impl Drop for Dir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for entry in std::fs::read_dir(from).unwrap() {
        let entry = entry.unwrap();
        std::fs::copy(entry.path(), to.join(entry.file_name())).unwrap();
    }
}

/// Runs one shell command line in `dir` with the chainlab binary on PATH.
fn run(dir: &Path, line: &str) -> String {
    let bin = Path::new(env!("CARGO_BIN_EXE_chainlab")).parent().unwrap();
    let path = format!(
        "{}:{}",
        bin.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let o = Command::new("sh")
        .arg("-c")
        .arg(line)
        .current_dir(dir)
        .env("PATH", path)
        .output()
        .unwrap();
    let out = String::from_utf8(o.stdout).unwrap();
    assert!(
        o.status.success(),
        "`{line}` failed ({:?}): {}{out}",
        o.status.code(),
        String::from_utf8_lossy(&o.stderr)
    );
    out
}

/// Runs the `sh` blocks of `doc` (those `choose` keeps) and checks the `text` blocks
/// after them (right after them, unless `across` text); returns how many commands ran.
fn run_doc(dir: &Path, doc: &str, choose: &dyn Fn(&str) -> bool, across: bool) -> usize {
    let mut last_output: Option<String> = None;
    let mut commands = 0;
    for (info, before, body) in blocks(doc) {
        match info.as_str() {
            "toml" => {
                if let Some(name) = before
                    .strip_prefix("<!-- file: ")
                    .and_then(|s| s.strip_suffix(" -->"))
                {
                    let path = dir.join(name);
                    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
                    std::fs::write(path, &body).unwrap();
                }
            }
            "sh" if choose(&body) => {
                let mut output = String::new();
                for line in body
                    .lines()
                    .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
                {
                    output.push_str(&run(dir, line));
                    commands += 1;
                }
                last_output = Some(output);
            }
            "text" if !across && !before.is_empty() => last_output = None,
            "text" => {
                if let Some(output) = last_output.take() {
                    for line in body.lines() {
                        let line = line.trim_end();
                        if line.is_empty() || line.trim() == "..." {
                            continue;
                        }
                        assert!(
                            output.lines().any(|l| l.trim_end() == line),
                            "not in the output: {line}\n--- output ---\n{output}"
                        );
                    }
                }
            }
            _ => last_output = None,
        }
    }
    commands
}

#[test]
fn every_file_and_command_of_the_teaching_walkthrough_runs() {
    let dir = Dir(std::env::temp_dir().join(format!("chainlab-docs-{}", std::process::id())));
    let _ = std::fs::remove_dir_all(&dir.0);
    copy_dir(Path::new("exercises"), &dir.0.join("exercises"));
    let teaching = std::fs::read_to_string("docs/teaching.md").unwrap();
    let commands = run_doc(&dir.0, &teaching, &|_| true, true);
    assert!(commands >= 6, "only {commands} commands");
    assert!(dir.0.join("grades.csv").is_file());
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.0.join("grades.json")).unwrap()).unwrap();
    assert_eq!(json["students"].as_array().unwrap().len(), 3);
    // The variant, grade and test sections of cli.md, in the same directory.
    let cli = std::fs::read_to_string("docs/cli.md").unwrap();
    std::fs::create_dir_all(dir.0.join("handed-in")).unwrap();
    let commands = run_doc(
        &dir.0,
        &cli,
        &|body| {
            ["chainlab variant", "chainlab grade", "chainlab test"]
                .iter()
                .any(|c| body.contains(c))
        },
        false,
    );
    assert!(commands >= 4, "only {commands} commands of cli.md");
}

#[test]
fn the_numeric_example_of_the_answers_format_is_correct() {
    let doc = std::fs::read_to_string("docs/answers-format.md").unwrap();
    let example = blocks(&doc)
        .into_iter()
        .map(|(_, _, body)| body)
        .find(|b| b.starts_with("chainlab-answers") && b.contains("@"))
        .unwrap();
    let chain = chainlab::model::load_builtin("rtt-paper").unwrap();
    let symbolic = chainlab::symbolic::SymbolicChain::new(&chain).unwrap();
    let file = chainlab::symbolic::check::AnswerFile::parse(&example, &chain).unwrap();
    let result = file.check(
        &chain,
        &symbolic,
        &chainlab::symbolic::CheckOptions::default(),
    );
    assert_eq!(result.answers.len(), 3);
    assert!(result.all_correct(), "{}", result.to_text("rtt-paper"));
}
