//! The exercise file's shape as serde reads it: every value with its span, to place
//! errors.

use indexmap::IndexMap;
use serde::Deserialize;
use toml::Spanned;

use crate::model::entries::{MotionEntry, ParameterValue};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct File {
    #[serde(rename = "chainlab-exercise")]
    pub(super) version: Spanned<i64>,
    pub(super) title: Spanned<toml::Value>,
    pub(super) statement: Spanned<toml::Value>,
    #[serde(default)]
    pub(super) model: Option<Spanned<String>>,
    #[serde(default)]
    pub(super) chain: Option<Spanned<String>>,
    #[serde(default)]
    pub(super) parameters: IndexMap<String, Spanned<ParameterValue>>,
    #[serde(default)]
    pub(super) motion: IndexMap<String, Spanned<MotionEntry>>,
    #[serde(default)]
    pub(super) steps: Option<Spanned<Vec<Spanned<String>>>>,
    #[serde(default)]
    pub(super) hints: IndexMap<String, Spanned<Vec<Spanned<toml::Value>>>>,
    #[serde(default)]
    pub(super) reveal: Option<bool>,
    #[serde(default)]
    pub(super) shorthand: bool,
    #[serde(default)]
    pub(super) labels: bool,
    #[serde(default)]
    pub(super) tolerance: Option<Spanned<ToleranceEntry>>,
    #[serde(default)]
    pub(super) substituted: Option<Spanned<String>>,
    #[serde(default)]
    pub(super) follow_through: Option<Spanned<toml::Value>>,
    #[serde(default)]
    pub(super) variants: Option<Spanned<VariantsEntry>>,
    #[serde(default)]
    pub(super) tests: Vec<Spanned<TestEntry>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct TestEntry {
    pub(super) name: String,
    #[serde(default)]
    pub(super) student: Option<String>,
    #[serde(default)]
    pub(super) labels: Option<bool>,
    #[serde(default)]
    pub(super) shorthand: Option<bool>,
    pub(super) answers: toml::Table,
    pub(super) expect: IndexMap<String, Spanned<toml::Value>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct VariantsEntry {
    #[serde(default)]
    pub(super) version: Option<Spanned<i64>>,
    #[serde(default)]
    pub(super) seed: Option<Spanned<String>>,
    #[serde(default)]
    pub(super) parameters: IndexMap<String, Spanned<toml::Value>>,
    #[serde(default)]
    pub(super) motion: IndexMap<String, Spanned<IndexMap<String, Spanned<toml::Value>>>>,
    #[serde(default)]
    pub(super) times: IndexMap<String, Spanned<toml::Value>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct ToleranceEntry {
    #[serde(default)]
    pub(super) relative: Option<f64>,
    #[serde(default)]
    pub(super) absolute: Option<f64>,
}
