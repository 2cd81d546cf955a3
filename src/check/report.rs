//! A checked answer file as text for people (one block per answer, every entry marked
//! ✓ correct, ✗ wrong, ? unreadable or undecided) and as JSON for programs (the same
//! data).

use serde_json::{json, Value};

use super::answer::Position;
use super::diagnosis::StepDiagnosis;
use super::file::{AnswerCheck, FileCheck, Outcome, ANSWERS_FORMAT_VERSION};
use super::numeric::{NumericCheck, NumericEntry, NumericVerdict};
use super::verdict::{Counts, EntryCheck, EntryVerdict, StepCheck};
use crate::symbolic::DecidedBy;
use crate::text::comma_separated;

fn mark(v: &EntryVerdict) -> char {
    match v {
        EntryVerdict::Correct { .. } => '✓',
        EntryVerdict::Wrong { .. } => '✗',
        EntryVerdict::Unreadable { .. } | EntryVerdict::Undecided { .. } => '?',
    }
}

fn verdict_name(v: &EntryVerdict) -> &'static str {
    match v {
        EntryVerdict::Correct { .. } => "correct",
        EntryVerdict::Wrong { .. } => "wrong",
        EntryVerdict::Unreadable { .. } => "unreadable",
        EntryVerdict::Undecided { .. } => "undecided",
    }
}

fn plural(n: usize, one: &str, many: &str) -> String {
    format!("{n} {}", if n == 1 { one } else { many })
}

/// `correct`, `wrong`, or `2 of 16 entries wrong, 1 unreadable`.
fn status(c: Counts) -> String {
    let total = c.total();
    if c.correct == total {
        return "correct".into();
    }
    let parts: Vec<String> = [
        (c.wrong, "wrong"),
        (c.unreadable, "unreadable"),
        (c.undecided, "undecided"),
    ]
    .iter()
    .filter(|(n, _)| *n > 0)
    .map(|(n, what)| format!("{n} {what}"))
    .collect();
    if total == 1 {
        // One entry: `wrong`, not `1 wrong`.
        return parts
            .first()
            .map_or_else(String::new, |p| p.trim_start_matches("1 ").to_string());
    }
    let mut out = String::new();
    for (i, p) in parts.iter().enumerate() {
        if i == 0 {
            // `2 wrong` → `2 of 16 entries wrong`
            let (n, what) = p.split_once(' ').unwrap_or((p, ""));
            out.push_str(&format!("{n} of {total} entries {what}"));
        } else {
            out.push_str(", ");
            out.push_str(p);
        }
    }
    out
}

/// What an answer is about: `T_13 = T_12·T_23`, `x1M (row 1 of r_1M)`.
fn heading(a: &AnswerCheck) -> String {
    if let Some((_, t)) = &a.time {
        return match a.position {
            Some(p) => format!("{} ({p} of {} at t = {t} s)", a.key, a.step.name),
            None => format!("{} ({} at t = {t} s, numbers)", a.key, a.step.name),
        };
    }
    match a.position {
        Some(p) => format!("{} ({p} of {})", a.key, a.step.name),
        None => {
            let title = a.step.title.to_string();
            if title.starts_with(&a.step.name) {
                title
            } else {
                format!("{}: {title}", a.step.name)
            }
        }
    }
}

fn entry_lines(out: &mut String, e: &EntryCheck, scalar: bool, note: Option<String>) {
    let message = note.unwrap_or_else(|| e.verdict.summary());
    if scalar {
        out.push_str(&format!("  {} {message}\n", mark(&e.verdict)));
    } else {
        out.push_str(&format!(
            "  {} {}: {message}\n",
            mark(&e.verdict),
            e.position
        ));
    }
    if e.verdict.is_correct() {
        return;
    }
    out.push_str(&format!("      {}\n", e.text));
    if let EntryVerdict::Unreadable { error } = &e.verdict {
        if !e.text.contains('\n') && error.column >= 1 {
            out.push_str(&format!("      {}^\n", " ".repeat(error.column - 1)));
        }
    }
}

/// "correct with l2 = 0.4 m substituted", for an entry accepted so.
fn substituted_note(c: &StepCheck, e: &EntryCheck) -> Option<String> {
    c.substituted
        .iter()
        .find(|(p, _)| *p == e.position)
        .map(|(_, s)| s.accepted().to_string())
}

fn step_lines(out: &mut String, c: &StepCheck, scalar: bool) {
    for e in &c.entries {
        entry_lines(out, e, scalar, substituted_note(c, e));
    }
    for d in &c.diagnoses {
        let mark = match d {
            StepDiagnosis::CarriedForward { .. } => '~',
            _ => '✗',
        };
        out.push_str(&format!("  {mark} {d}\n"));
    }
}

fn numeric_entry_message(e: &NumericEntry) -> String {
    match &e.verdict {
        NumericVerdict::Correct => "correct".into(),
        NumericVerdict::Wrong(d) if d.is_empty() => "this number is not correct".into(),
        NumericVerdict::Wrong(d) => d
            .iter()
            .map(ToString::to_string)
            .collect::<Vec<_>>()
            .join("; "),
        NumericVerdict::Unreadable { message, .. } => format!("unreadable: {message}"),
    }
}

fn numeric_lines(out: &mut String, c: &NumericCheck, scalar: bool) {
    for e in &c.entries {
        let mark = match e.verdict {
            NumericVerdict::Correct => '✓',
            NumericVerdict::Wrong(_) => '✗',
            NumericVerdict::Unreadable { .. } => '?',
        };
        let message = numeric_entry_message(e);
        if scalar {
            out.push_str(&format!("  {mark} {message}\n"));
        } else {
            out.push_str(&format!("  {mark} {}: {message}\n", e.position));
        }
        if e.verdict != NumericVerdict::Correct {
            out.push_str(&format!("      {}\n", e.text));
            if let NumericVerdict::Unreadable { column, .. } = e.verdict {
                if column >= 1 {
                    out.push_str(&format!("      {}^\n", " ".repeat(column - 1)));
                }
            }
        }
    }
    for d in &c.diagnoses {
        out.push_str(&format!("  ✗ {d}\n"));
    }
}

/// A numeric entry as JSON: its row, column, text, value, the right value, the verdict.
fn numeric_entry_json(e: &NumericEntry) -> Value {
    let (row, column) = position_json(e.position);
    let mut v = json!({
        "row": row,
        "column": column,
        "text": e.text,
        "value": e.value,
        "expected": e.expected,
        "verdict": match e.verdict {
            NumericVerdict::Correct => "correct",
            NumericVerdict::Wrong(_) => "wrong",
            NumericVerdict::Unreadable { .. } => "unreadable",
        },
        "message": numeric_entry_message(e),
        "decided_by": "numeric",
    });
    let diagnoses = match &e.verdict {
        NumericVerdict::Wrong(d) => d
            .iter()
            .map(|d| json!({ "kind": d.kind(), "message": d.to_string() }))
            .collect(),
        NumericVerdict::Unreadable { column, message } => {
            v["error"] = json!({ "column": column, "message": message });
            Vec::new()
        }
        NumericVerdict::Correct => Vec::new(),
    };
    v["diagnoses"] = Value::Array(diagnoses);
    v
}

fn decided_json(d: &DecidedBy) -> (Value, Value) {
    match d {
        DecidedBy::Exact => (json!("exact"), Value::Null),
        DecidedBy::Numeric { points } => (json!("numeric"), json!(points)),
        DecidedBy::Undecided { finite_points } => (json!("undecided"), json!(finite_points)),
    }
}

fn position_json(p: Position) -> (Value, Value) {
    (
        json!(p.row() + 1),
        p.column().map_or(Value::Null, |c| json!(c + 1)),
    )
}

fn entry_json(c: &StepCheck, e: &EntryCheck) -> Value {
    let (row, column) = position_json(e.position);
    let note = substituted_note(c, e);
    let mut v = json!({
        "row": row,
        "column": column,
        "text": e.text,
        "verdict": verdict_name(&e.verdict),
        "message": note.clone().unwrap_or_else(|| e.verdict.summary()),
    });
    if let Some(note) = note {
        v["substituted"] = json!(note);
    }
    match &e.verdict {
        EntryVerdict::Correct { decided_by } | EntryVerdict::Wrong { decided_by, .. } => {
            let (how, points) = decided_json(decided_by);
            v["decided_by"] = how;
            v["points"] = points;
        }
        EntryVerdict::Unreadable { error } => {
            v["error"] = json!({ "column": error.column, "message": error.message.to_string() });
        }
        EntryVerdict::Undecided { finite_points } => {
            v["finite_points"] = json!(finite_points);
        }
    }
    v["diagnoses"] = Value::Array(
        e.verdict
            .diagnoses()
            .iter()
            .map(|d| json!({ "kind": d.kind(), "message": d.to_string() }))
            .collect(),
    );
    v
}

/// A step's diagnoses, each as its kind and its message.
fn diagnoses_json<'a>(diagnoses: impl Iterator<Item = (&'a str, String)>) -> Value {
    diagnoses
        .map(|(kind, message)| json!({ "kind": kind, "message": message }))
        .collect()
}

fn counts_json(c: Counts) -> Value {
    json!({
        "entries": c.total(),
        "correct": c.correct,
        "wrong": c.wrong,
        "unreadable": c.unreadable,
        "undecided": c.undecided,
    })
}

impl FileCheck {
    /// The report as text: a heading, one block per answer (its step, its line in the
    /// file, every entry marked ✓, ✗ or ? with its row and column and the message, the
    /// student's text under every entry that is not correct), findings about a whole
    /// matrix, and a summary line.
    #[must_use]
    pub fn to_text(&self, model: &str) -> String {
        let mut out = String::new();
        match &self.student {
            Some(s) => out.push_str(&format!("Answers of {s} for {model}")),
            None => out.push_str(&format!("Answers for {model}")),
        }
        if !self.naming.is_empty() {
            let pairs = comma_separated(self.naming.iter().map(|(l, n)| format!("{l} = {n}")));
            out.push_str(&format!(", with joint labels {pairs}"));
        }
        out.push('\n');
        for a in &self.answers {
            out.push('\n');
            // The answer's heading line: its step, its line in the file, how it went.
            let head = |out: &mut String, how: &str| {
                out.push_str(&format!("{} (line {}): {how}\n", heading(a), a.line));
            };
            let counts = a.counts();
            match &a.outcome {
                Outcome::Checked(c) => {
                    let consistent = c
                        .diagnoses
                        .iter()
                        .find_map(StepDiagnosis::consistent)
                        .map(|m| format!(" ({m})"))
                        .unwrap_or_default();
                    head(&mut out, &format!("{}{consistent}", status(counts)));
                    step_lines(&mut out, c, a.position.is_some());
                }
                Outcome::Unreadable(e) => {
                    head(&mut out, "unreadable");
                    out.push_str(&format!("  ? cannot split the text into entries: {e}\n"));
                }
                Outcome::Numeric(c) => {
                    head(&mut out, &status(counts));
                    numeric_lines(&mut out, c, a.position.is_some());
                }
                Outcome::NoNumbers(why) => {
                    head(&mut out, "not checked");
                    out.push_str(&format!("  ? {why}\n"));
                }
            }
        }
        let total = self.counts();
        let correct_answers = self.answers.iter().filter(|a| a.is_correct()).count();
        let mut summary = format!(
            "\nSummary: {correct_answers} of {} correct; {} of {} correct",
            plural(self.answers.len(), "answer", "answers"),
            total.correct,
            plural(total.total(), "entry", "entries"),
        );
        for (n, what) in [
            (total.wrong, "wrong"),
            (total.unreadable, "unreadable"),
            (total.undecided, "undecided"),
        ] {
            if n > 0 {
                summary.push_str(&format!(", {n} {what}"));
            }
        }
        out.push_str(&summary);
        out.push('\n');
        out
    }

    /// The report as JSON: the same data as [`to_text`](Self::to_text), for programs
    /// (the layout is in `docs/answers-format.md`).
    #[must_use]
    pub fn to_json(&self, model: &str) -> Value {
        let answers: Vec<Value> = self
            .answers
            .iter()
            .map(|a| {
                let (row, column) = a.position.map_or((Value::Null, Value::Null), position_json);
                let carried =
                    matches!(&a.outcome, Outcome::Checked(c) if c.carried_forward().is_some());
                let status = if a.is_correct() {
                    "correct"
                } else if carried {
                    "carried-forward"
                } else if a.counts().wrong > 0 {
                    "wrong"
                } else {
                    "unreadable"
                };
                let mut v = json!({
                    "key": a.key,
                    "line": a.line,
                    "step": a.step.name,
                    "title": a.step.title.to_string(),
                    "row": row,
                    "column": column,
                    "status": status,
                    "counts": counts_json(a.counts()),
                });
                match &a.outcome {
                    Outcome::Checked(c) => {
                        v["entries"] =
                            Value::Array(c.entries.iter().map(|e| entry_json(c, e)).collect());
                        v["diagnoses"] =
                            diagnoses_json(c.diagnoses.iter().map(|d| (d.kind(), d.to_string())));
                    }
                    Outcome::Unreadable(e) => {
                        v["error"] =
                            json!({ "column": e.column, "message": e.message.to_string() });
                        v["entries"] = json!([]);
                        v["diagnoses"] = json!([]);
                    }
                    Outcome::Numeric(c) => {
                        v["entries"] =
                            Value::Array(c.entries.iter().map(numeric_entry_json).collect());
                        v["diagnoses"] =
                            diagnoses_json(c.diagnoses.iter().map(|d| (d.kind(), d.to_string())));
                    }
                    Outcome::NoNumbers(why) => {
                        v["error"] = json!({ "column": 1, "message": why });
                        v["entries"] = json!([]);
                        v["diagnoses"] = json!([]);
                    }
                }
                if let Some((_, t)) = &a.time {
                    v["t"] = json!(t);
                }
                v
            })
            .collect();
        json!({
            "chainlab-answers": ANSWERS_FORMAT_VERSION,
            "model": model,
            "student": self.student,
            "labels": self.labels,
            "naming": self.naming.iter().map(|(l, n)| json!({ "label": l, "name": n })).collect::<Vec<_>>(),
            "correct": self.all_correct(),
            "summary": {
                "answers": self.answers.len(),
                "answers_correct": self.answers.iter().filter(|a| a.is_correct()).count(),
                "entries": counts_json(self.counts()),
            },
            "answers": answers,
        })
    }
}
