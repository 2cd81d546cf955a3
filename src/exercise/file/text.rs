//! Titles, statements and hints: plain text, bounded, in one language or several.

use std::ops::Range;

use toml::de::DeValue;

use crate::model::walk::Value;

use super::load::Source;
use super::MAX_STATEMENT_CHARS;
use crate::exercise::error::{ExerciseError, Problem, TextField};
use crate::exercise::statement::{Language, Statement};

/// Checks that `text` is plain text of at most `max` characters: no control characters
/// but line breaks and tabs, not empty.
fn plain_text(
    src: &Source<'_>,
    span: Range<usize>,
    field: &str,
    text: &str,
    what: &TextField,
    max: usize,
) -> Result<(), ExerciseError> {
    let length = text.chars().count();
    if length > max {
        return Err(src.error(
            span,
            field,
            Problem::TextTooLong {
                what: what.clone(),
                length,
                max,
            },
        ));
    }
    if text.trim().is_empty() {
        return Err(src.error(span, field, Problem::TextEmpty { what: what.clone() }));
    }
    if let Some(c) = text
        .chars()
        .find(|c| c.is_control() && !matches!(c, '\n' | '\r' | '\t'))
    {
        return Err(src.error(
            span,
            field,
            Problem::ControlCharacter {
                what: what.clone(),
                code: u32::from(c),
            },
        ));
    }
    Ok(())
}

/// A title or a hint: one string, or a table of languages (`en = "…", sk = "…"`), as
/// the statement is.
pub(super) fn translated(
    src: &Source<'_>,
    span: Range<usize>,
    field: &str,
    value: &DeValue<'_>,
    what: &TextField,
    max: usize,
) -> Result<Statement, ExerciseError> {
    match value {
        DeValue::String(text) => {
            plain_text(src, span, field, text, what, max)?;
            Ok(Statement::Plain(text.to_string()))
        }
        DeValue::Table(texts) => {
            if texts.is_empty() {
                let problem = Problem::NoTranslatedText {
                    field: field.to_string(),
                };
                return Err(src.error(span, field, problem));
            }
            let mut out = Vec::new();
            for (code, value) in texts {
                let code: &str = code.get_ref();
                let at = format!("{field}.{code}");
                let Some(language) = Language::from_code(code) else {
                    let problem = Problem::UnknownLanguage {
                        code: code.to_string(),
                    };
                    return Err(src.error(span, at, problem));
                };
                let DeValue::String(text) = value.get_ref() else {
                    let problem = Problem::TranslationNotString {
                        field: at.clone(),
                        found: value.get_ref().type_str().to_string(),
                    };
                    return Err(src.error(span, at, problem));
                };
                plain_text(src, span.clone(), &at, text, what, max)?;
                out.push((language, text.to_string()));
            }
            Ok(Statement::Translated(out))
        }
        other => {
            let problem = Problem::TranslatedShape {
                field: field.to_string(),
                found: other.type_str().to_string(),
            };
            Err(src.error(span, field, problem))
        }
    }
}

pub(super) fn statement(src: &Source<'_>, entry: &Value<'_>) -> Result<Statement, ExerciseError> {
    let span = entry.span();
    match entry.get_ref() {
        DeValue::String(text) => {
            plain_text(
                src,
                span,
                "statement",
                text,
                &TextField::Statement,
                MAX_STATEMENT_CHARS,
            )?;
            Ok(Statement::Plain(text.to_string()))
        }
        DeValue::Table(texts) => {
            if texts.is_empty() {
                return Err(src.error(span, "statement", Problem::NoStatementText));
            }
            let mut out = Vec::new();
            for (code, value) in texts {
                let code: &str = code.get_ref();
                let field = format!("statement.{code}");
                let error = |problem| src.error(span.clone(), &field, problem);
                let Some(language) = Language::from_code(code) else {
                    return Err(error(Problem::UnknownLanguage {
                        code: code.to_string(),
                    }));
                };
                let DeValue::String(text) = value.get_ref() else {
                    return Err(error(Problem::StatementNotString {
                        code: code.to_string(),
                        found: value.get_ref().type_str().to_string(),
                    }));
                };
                plain_text(
                    src,
                    span.clone(),
                    &field,
                    text,
                    &TextField::StatementIn(code.to_string()),
                    MAX_STATEMENT_CHARS,
                )?;
                out.push((language, text.to_string()));
            }
            Ok(Statement::Translated(out))
        }
        other => Err(src.error(
            span,
            "statement",
            Problem::StatementShape {
                found: other.type_str().to_string(),
            },
        )),
    }
}
