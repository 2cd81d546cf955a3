//! The exercise's own `[[tests]]`: answers (kept as an answer file's text) and the
//! verdicts their author expects.

use super::entries::File;
use super::load::Source;
use super::ExerciseTest;
use crate::exercise::error::{ExerciseError, Problem};
use crate::model::line_column;

/// A key as TOML: quoted.
fn toml_key(key: &str) -> String {
    serde_json::to_string(key).unwrap_or_default()
}

/// A value as TOML text (inline), for the answer file of a test.
fn toml_text(value: &toml::Value) -> String {
    match value {
        toml::Value::String(s) => toml_key(s),
        toml::Value::Integer(i) => i.to_string(),
        toml::Value::Float(x) if x.is_nan() => "nan".into(),
        toml::Value::Float(x) => format!("{x:?}"),
        toml::Value::Boolean(b) => b.to_string(),
        toml::Value::Datetime(d) => d.to_string(),
        toml::Value::Array(items) => format!(
            "[{}]",
            items.iter().map(toml_text).collect::<Vec<_>>().join(", ")
        ),
        toml::Value::Table(t) => format!(
            "{{ {} }}",
            t.iter()
                .map(|(k, v)| format!("{} = {}", toml_key(k), toml_text(v)))
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

pub(super) fn tests(
    src: &Source<'_>,
    file: &File,
    asked: &[String],
) -> Result<Vec<ExerciseTest>, ExerciseError> {
    use crate::exercise::grade::StepStatus;
    let mut out = Vec::new();
    for (k, entry) in file.tests.iter().enumerate() {
        let t = entry.get_ref();
        let (line, _) = line_column(src.text, entry.span().start);
        let mut head = toml::Table::new();
        head.insert("chainlab-answers".into(), toml::Value::Integer(1));
        if let Some(s) = &t.student {
            head.insert("student".into(), toml::Value::String(s.clone()));
        }
        head.insert(
            "labels".into(),
            toml::Value::Boolean(t.labels.unwrap_or(file.labels)),
        );
        head.insert(
            "shorthand".into(),
            toml::Value::Boolean(t.shorthand.unwrap_or(file.shorthand)),
        );
        head.insert("answers".into(), toml::Value::Table(t.answers.clone()));
        let answers: String = head
            .iter()
            .map(|(key, value)| format!("{} = {}\n", toml_key(key), toml_text(value)))
            .collect();
        let mut expect = Vec::new();
        for (step, value) in &t.expect {
            let field = format!("tests[{k}].expect.{step}");
            if !asked.iter().any(|a| a == step) {
                return Err(src.error(
                    value.span(),
                    field,
                    Problem::NotAStep {
                        step: step.clone(),
                        known: asked.to_vec(),
                    },
                ));
            }
            let bad = |what: &str| {
                src.error(
                    value.span(),
                    field.clone(),
                    Problem::Text(format!(
                        "{what}: expect a status (\"correct\", \"wrong\", \"unreadable\", \"incomplete\", \"missing\") or {{ status = \"wrong\", diagnoses = [\"degrees\"] }}"
                    )),
                )
            };
            let (status, diagnoses) = match value.get_ref() {
                toml::Value::String(s) => (s.clone(), None),
                toml::Value::Table(table) => {
                    if table.keys().any(|k| k != "status" && k != "diagnoses") {
                        return Err(bad("unknown key"));
                    }
                    let status = table
                        .get("status")
                        .and_then(toml::Value::as_str)
                        .ok_or_else(|| bad("no status"))?
                        .to_string();
                    let diagnoses = match table.get("diagnoses") {
                        None => None,
                        Some(toml::Value::Array(items)) => Some(
                            items
                                .iter()
                                .map(|d| d.as_str().map(ToString::to_string))
                                .collect::<Option<Vec<_>>>()
                                .ok_or_else(|| bad("a diagnosis is a kind's name"))?,
                        ),
                        Some(_) => return Err(bad("diagnoses is a list")),
                    };
                    (status, diagnoses)
                }
                _ => return Err(bad("not a status")),
            };
            let Some(status) = StepStatus::from_name(&status) else {
                return Err(bad(&format!("'{status}' is not a status")));
            };
            expect.push((step.clone(), status, diagnoses));
        }
        out.push(ExerciseTest {
            name: t.name.clone(),
            line,
            student: t.student.clone(),
            answers,
            expect,
        });
    }
    Ok(out)
}
