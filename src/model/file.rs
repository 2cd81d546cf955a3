//! Reading chain files (TOML). Every error names the line, the column and the field.

use std::ops::Range;

use indexmap::IndexMap;
use toml::de::DeValue;
use toml::Spanned;

use super::entries::{MotionEntry, ParameterValue};
use super::walk::{self, spanned, Bad, Table};

use super::wording::{Model, Wording};
use crate::i18n::{Language, Message, UserMessage};
use crate::kinematics::{
    Chain, ChainError, ChainSpec, DhConvention, DhRow, Joint, Parameter, Place, TransformSpec, Unit,
};

/// The most transforms a chain file may have: a file may come from anyone, and the steps
/// of the method grow with the square of this.
pub const MAX_TRANSFORMS: usize = 64;

/// The version of the chain file format this build reads (`chainlab = 1`).
pub const FORMAT_VERSION: i64 = 1;

/// A problem in a chain file, and where it is.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ModelError {
    /// 1-based line in the file (0 when the problem is not in a file).
    pub line: usize,
    /// 1-based column in that line.
    pub column: usize,
    /// The field, as a path: `transforms[2].ops[1]`, `parameters.l2`.
    pub field: String,
    /// What is wrong.
    pub message: String,
}

/// The problem with where it is (the line, column and field in the reader's words; what
/// is wrong is the reader's own text).
impl UserMessage for ModelError {
    fn message(&self) -> Message {
        let what = Message::plain(&self.message);
        super::located(self.line, self.column, &self.field, what)
    }
}

crate::display_in_english!(ModelError);

impl std::error::Error for ModelError {}

struct File {
    chainlab: Spanned<i64>,
    name: Spanned<String>,
    title: Option<Spanned<Worded>>,
    description: Option<Spanned<Worded>>,
    point: Spanned<Vec<Spanned<Value>>>,
    parameters: IndexMap<String, Spanned<ParameterValue>>,
    joints: Vec<Spanned<JointEntry>>,
    transforms: Spanned<Vec<Spanned<TransformEntry>>>,
    time: Option<Spanned<TimeEntry>>,
}

impl File {
    fn read(text: &str) -> Result<Self, Bad> {
        let document = walk::parse(text)?;
        let t = Table::root(&document);
        t.only(&[
            "chainlab",
            "name",
            "title",
            "description",
            "point",
            "parameters",
            "joints",
            "transforms",
            "time",
        ])?;
        Ok(Self {
            chainlab: spanned(t.required("chainlab")?, walk::integer)?,
            name: spanned(t.required("name")?, |v| walk::string(v).map(str::to_string))?,
            title: t.optional("title", |v| spanned(v, Worded::read))?,
            description: t.optional("description", |v| spanned(v, Worded::read))?,
            point: spanned(t.required("point")?, |v| {
                walk::array_of(v, |x| spanned(x, Value::read))
            })?,
            parameters: t
                .optional("parameters", |v| {
                    walk::by_key(v, |x| spanned(x, ParameterValue::read))
                })?
                .unwrap_or_default(),
            joints: t
                .optional("joints", |v| {
                    walk::array_of(v, |x| spanned(x, JointEntry::read))
                })?
                .unwrap_or_default(),
            transforms: spanned(t.required("transforms")?, |v| {
                walk::array_of(v, |x| spanned(x, TransformEntry::read))
            })?,
            time: t.optional("time", |v| spanned(v, TimeEntry::read))?,
        })
    }
}

/// A title or description: one text, or one per language (`{ en = "…", sk = "…" }`).
enum Worded {
    One(String),
    Languages(IndexMap<String, String>),
}

impl Worded {
    fn read(value: &walk::Value<'_>) -> Result<Self, Bad> {
        match value.get_ref() {
            DeValue::String(s) => Ok(Self::One(s.to_string())),
            DeValue::Table(_) => {
                walk::by_key(value, |v| walk::string(v).map(str::to_string)).map(Self::Languages)
            }
            _ => Err(walk::invalid(
                value,
                "a text, or a table of texts by language (en = \"…\", sk = \"…\")",
            )),
        }
    }
}

/// The English text of `worded` and its other languages; a table must give `en` (the
/// file's own text, what the command line shows) and only languages the page speaks.
fn worded(
    src: &Source<'_>,
    worded: Option<&Spanned<Worded>>,
    field: &str,
) -> Result<(String, Vec<(Language, String)>), ModelError> {
    let Some(w) = worded else {
        return Ok((String::new(), Vec::new()));
    };
    match w.get_ref() {
        Worded::One(text) => Ok((text.clone(), Vec::new())),
        Worded::Languages(texts) => {
            let mut english = None;
            let mut others = Vec::new();
            for (code, text) in texts {
                match Language::from_code(code) {
                    Some(Language::English) => english = Some(text.clone()),
                    Some(l) => others.push((l, text.clone())),
                    None => {
                        return Err(src.error(
                            w.span(),
                            format!("{field}.{code}"),
                            format!("'{code}' is not a language of Chainlab: use en, sk or uk"),
                        ))
                    }
                }
            }
            let english = english.ok_or_else(|| {
                src.error(w.span(), field, "give the English text too (en = \"…\")")
            })?;
            Ok((english, others))
        }
    }
}

/// A number or an expression.
enum Value {
    Number(f64),
    Text(String),
}

impl Value {
    fn read(value: &walk::Value<'_>) -> Result<Self, Bad> {
        if let Some(x) = walk::as_number(value) {
            return x.map(Self::Number);
        }
        match value.get_ref() {
            DeValue::String(s) => Ok(Self::Text(s.to_string())),
            _ => Err(walk::invalid(value, "a number or an expression (a string)")),
        }
    }

    fn to_text(&self) -> String {
        match self {
            Self::Number(x) => format!("{x}"),
            Self::Text(s) => s.clone(),
        }
    }
}

struct JointEntry {
    name: String,
    label: Option<String>,
    unit: Option<Spanned<String>>,
    motion: Spanned<MotionEntry>,
    range: Option<Spanned<Vec<Spanned<f64>>>>,
}

impl JointEntry {
    fn read(value: &walk::Value<'_>) -> Result<Self, Bad> {
        let t = Table::of(value)?;
        t.only(&["name", "label", "unit", "motion", "range"])?;
        let text = |v: &walk::Value<'_>| walk::string(v).map(str::to_string);
        Ok(Self {
            name: text(t.required("name")?)?,
            label: t.optional("label", text)?,
            unit: t.optional("unit", |v| spanned(v, text))?,
            motion: spanned(t.required("motion")?, MotionEntry::read)?,
            range: t.optional("range", |v| {
                spanned(v, |v| walk::array_of(v, |x| spanned(x, walk::number)))
            })?,
        })
    }
}

struct TransformEntry {
    ops: Option<Vec<Spanned<String>>>,
    dh: Option<Spanned<DhEntry>>,
}

impl TransformEntry {
    fn read(value: &walk::Value<'_>) -> Result<Self, Bad> {
        let t = Table::of(value)?;
        t.only(&["ops", "dh"])?;
        Ok(Self {
            ops: t.optional("ops", |v| {
                walk::array_of(v, |x| spanned(x, |x| walk::string(x).map(str::to_string)))
            })?,
            dh: t.optional("dh", |v| spanned(v, DhEntry::read))?,
        })
    }
}

struct DhEntry {
    convention: Option<String>,
    theta: Spanned<Value>,
    d: Spanned<Value>,
    a: Spanned<Value>,
    alpha: Spanned<Value>,
}

impl DhEntry {
    fn read(value: &walk::Value<'_>) -> Result<Self, Bad> {
        let t = Table::of(value)?;
        t.only(&["convention", "theta", "d", "a", "alpha"])?;
        let entry = |key: &str| spanned(t.required(key)?, Value::read);
        Ok(Self {
            convention: t.optional("convention", |v| walk::string(v).map(str::to_string))?,
            theta: entry("theta")?,
            d: entry("d")?,
            a: entry("a")?,
            alpha: entry("alpha")?,
        })
    }
}

struct TimeEntry {
    t0: f64,
    dt: f64,
    t1: f64,
}

impl TimeEntry {
    fn read(value: &walk::Value<'_>) -> Result<Self, Bad> {
        let t = Table::of(value)?;
        t.only(&["t0", "dt", "t1"])?;
        Ok(Self {
            t0: walk::number(t.required("t0")?)?,
            dt: walk::number(t.required("dt")?)?,
            t1: walk::number(t.required("t1")?)?,
        })
    }
}

/// Maps byte offsets of the file to lines and columns.
struct Source<'a> {
    text: &'a str,
}

/// The 1-based line and column (in characters) of byte `offset` in `text`.
pub(crate) fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(text.len());
    let before = text.get(..offset).unwrap_or("");
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let column = text
        .get(line_start..offset)
        .map_or(1, |s| s.chars().count() + 1);
    (line, column)
}

impl Source<'_> {
    fn position(&self, offset: usize) -> (usize, usize) {
        line_column(self.text, offset)
    }

    fn error(
        &self,
        span: Range<usize>,
        field: impl Into<String>,
        message: impl Into<String>,
    ) -> ModelError {
        let (line, column) = self.position(span.start);
        ModelError {
            line,
            column,
            field: field.into(),
            message: message.into(),
        }
    }
}

fn unit(
    src: &Source<'_>,
    s: &Spanned<String>,
    field: String,
    angle: Option<bool>,
) -> Result<Unit, ModelError> {
    let Some(u) = Unit::from_symbol(s.get_ref()) else {
        return Err(src.error(
            s.span(),
            field,
            format!("unknown unit '{}': use m, mm, rad or deg", s.get_ref()),
        ));
    };
    Ok(match angle {
        Some(want) if want != u.is_angle() => {
            return Err(src.error(
                s.span(),
                field,
                format!(
                    "'{}' is not a unit of {}",
                    u.symbol(),
                    if want { "angle" } else { "length" }
                ),
            ))
        }
        _ => u,
    })
}

/// `range = [min, max]` of joint `i`, in its unit `u`: two finite numbers, min < max,
/// returned in SI units.
fn joint_range(
    src: &Source<'_>,
    r: &Spanned<Vec<Spanned<f64>>>,
    i: usize,
    u: Unit,
) -> Result<(f64, f64), ModelError> {
    let field = format!("joints[{i}].range");
    let [min, max] = r.get_ref().as_slice() else {
        return Err(src.error(
            r.span(),
            field,
            format!(
                "a range is [min, max], two numbers in the joint's unit; this has {}",
                r.get_ref().len()
            ),
        ));
    };
    for v in [min, max] {
        if !v.get_ref().is_finite() {
            return Err(src.error(v.span(), field, "the range must be finite numbers"));
        }
    }
    let (a, b) = (*min.get_ref(), *max.get_ref());
    if a >= b {
        return Err(src.error(
            r.span(),
            field,
            format!("the range's min {a} must be less than its max {b}"),
        ));
    }
    Ok((u.to_si(a), u.to_si(b)))
}

/// `range = [min, max]` of a parameter whose value is `value` (SI) and unit `u`: two
/// finite numbers in its unit, min < max, holding the value; returned in SI units.
fn parameter_range(
    src: &Source<'_>,
    span: Range<usize>,
    field: &str,
    r: &[f64],
    value: f64,
    u: Unit,
) -> Result<(f64, f64), ModelError> {
    let fail = |message: String| Err(src.error(span.clone(), field.to_string(), message));
    let &[a, b] = r else {
        return fail(format!(
            "a range is [min, max], two numbers in the parameter's unit; this has {}",
            r.len()
        ));
    };
    if !a.is_finite() || !b.is_finite() {
        return fail("the range must be finite numbers".to_string());
    }
    if a >= b {
        return fail(format!("the range's min {a} must be less than its max {b}"));
    }
    let (lo, hi) = (u.to_si(a), u.to_si(b));
    if value < lo || value > hi {
        let shown = u.from_si(value);
        return fail(format!("the value {shown} is outside the range [{a}, {b}]"));
    }
    Ok((lo, hi))
}

/// Reads a chain file into a [`ChainSpec`] without compiling its expressions, with the
/// spans needed to place later errors.
///
/// # Errors
/// A [`ModelError`] with line, column and field.
pub fn parse_spec(text: &str) -> Result<ChainSpec, ModelError> {
    parse_with_spans(text).map(|(spec, _, _)| spec)
}

/// Where, in the file, each [`Place`] of the chain was written.
struct Spans {
    parameters: Vec<(Range<usize>, String)>,
    joints: Vec<Range<usize>>,
    ops: Vec<Vec<Range<usize>>>,
    dh: Vec<Option<[Range<usize>; 4]>>,
    point: Vec<Range<usize>>,
    time: Range<usize>,
    transforms: Range<usize>,
}

fn parse_with_spans(text: &str) -> Result<(ChainSpec, Vec<Wording>, Spans), ModelError> {
    let src = Source { text };
    let file = File::read(text).map_err(|e| src.error(e.span, "", e.message))?;
    if *file.chainlab.get_ref() != FORMAT_VERSION {
        return Err(src.error(
            file.chainlab.span(),
            "chainlab",
            format!(
                "this file is format version {}, this Chainlab reads version {FORMAT_VERSION}",
                file.chainlab.get_ref()
            ),
        ));
    }
    let mut spans = Spans {
        parameters: Vec::new(),
        joints: Vec::new(),
        ops: Vec::new(),
        dh: Vec::new(),
        point: Vec::new(),
        time: file.time.as_ref().map_or(0..0, Spanned::span),
        transforms: file.transforms.span(),
    };

    let mut parameters = Vec::new();
    for (name, value) in &file.parameters {
        let field = format!("parameters.{name}");
        let (v, u) = value.get_ref().to_si(Unit::Metre).map_err(|s| {
            src.error(
                value.span(),
                field.clone(),
                format!("unknown unit '{s}': use m, mm, rad or deg"),
            )
        })?;
        let range = match value.get_ref().range() {
            None => None,
            Some(r) => Some(parameter_range(&src, value.span(), &field, r, v, u)?),
        };
        spans.parameters.push((value.span(), field));
        parameters.push(Parameter {
            name: name.clone(),
            value: v,
            unit: u,
            range,
        });
    }

    let mut joints = Vec::new();
    for (i, j) in file.joints.iter().enumerate() {
        let entry = j.get_ref();
        let u = match &entry.unit {
            None => Unit::Radian,
            Some(s) => unit(&src, s, format!("joints[{i}].unit"), None)?,
        };
        let motion = entry.motion.get_ref().to_si(u);
        let range = match &entry.range {
            None => None,
            Some(r) => Some(joint_range(&src, r, i, u)?),
        };
        spans.joints.push(j.span());
        joints.push(Joint {
            name: entry.name.clone(),
            label: entry.label.clone(),
            unit: u,
            motion,
            range,
        });
    }

    if file.transforms.get_ref().len() > MAX_TRANSFORMS {
        return Err(src.error(
            file.transforms.span(),
            "transforms",
            format!(
                "{} transforms: a chain may have at most {MAX_TRANSFORMS}",
                file.transforms.get_ref().len()
            ),
        ));
    }
    let mut transforms = Vec::new();
    for (i, t) in file.transforms.get_ref().iter().enumerate() {
        let field = format!("transforms[{i}]");
        match (&t.get_ref().ops, &t.get_ref().dh) {
            (Some(ops), None) => {
                spans.ops.push(ops.iter().map(Spanned::span).collect());
                spans.dh.push(None);
                transforms.push(TransformSpec::Operations(
                    ops.iter().map(|o| o.get_ref().clone()).collect(),
                ));
            }
            (None, Some(dh)) => {
                let d = dh.get_ref();
                let convention = match d.convention.as_deref() {
                    None | Some("standard") => DhConvention::Standard,
                    Some("modified") => DhConvention::Modified,
                    Some(other) => {
                        return Err(src.error(
                            dh.span(),
                            format!("{field}.dh.convention"),
                            format!("unknown DH convention '{other}': use standard or modified"),
                        ))
                    }
                };
                spans.ops.push(Vec::new());
                spans.dh.push(Some([
                    d.theta.span(),
                    d.d.span(),
                    d.a.span(),
                    d.alpha.span(),
                ]));
                transforms.push(TransformSpec::Dh(DhRow {
                    convention,
                    theta: d.theta.get_ref().to_text(),
                    d: d.d.get_ref().to_text(),
                    a: d.a.get_ref().to_text(),
                    alpha: d.alpha.get_ref().to_text(),
                }));
            }
            _ => {
                return Err(src.error(
                    t.span(),
                    field,
                    "a transform has either ops = [...] or dh = { ... }, exactly one of them",
                ))
            }
        }
    }

    let point_entries = file.point.get_ref();
    if point_entries.len() != 3 {
        return Err(src.error(
            file.point.span(),
            "point",
            format!(
                "the point M needs 3 coordinates [x, y, z], this has {}",
                point_entries.len()
            ),
        ));
    }
    spans.point = point_entries.iter().map(Spanned::span).collect();
    let point = [0, 1, 2].map(|k| point_entries[k].get_ref().to_text());

    let time = file.time.as_ref().map_or((0.0, 0.01, 10.0), |t| {
        let t = t.get_ref();
        (t.t0, t.dt, t.t1)
    });
    if let Err(e) = crate::kinematics::TimeGrid::new(time.0, time.1, time.2) {
        return Err(src.error(spans.time.clone(), "time", e.to_string()));
    }

    let (title, titles) = worded(&src, file.title.as_ref(), "title")?;
    let (description, descriptions) = worded(&src, file.description.as_ref(), "description")?;
    let translations = Language::ALL
        .into_iter()
        .filter_map(|language| {
            let find = |list: &[(Language, String)]| {
                list.iter()
                    .find(|(l, _)| *l == language)
                    .map(|(_, t)| t.clone())
            };
            let (t, d) = (find(&titles), find(&descriptions));
            (t.is_some() || d.is_some()).then(|| Wording {
                language,
                title: t.unwrap_or_else(|| title.clone()),
                description: d.unwrap_or_else(|| description.clone()),
            })
        })
        .collect();
    Ok((
        ChainSpec {
            name: file.name.get_ref().clone(),
            title,
            description,
            parameters,
            joints,
            transforms,
            point,
            time,
        },
        translations,
        spans,
    ))
}

/// Reads and validates a chain file.
///
/// # Errors
/// A [`ModelError`] with the line, column and field of the first problem; inside an
/// expression the column points at the offending character.
///
/// # Examples
/// ```
/// let err = chainlab::model::load("chainlab = 1\nname = \"x\"\npoint = [0, 0, 0]\n[[transforms]]\nops = [\"T_Z6(q9)\"]\n").unwrap_err();
/// assert_eq!(err.line, 5);
/// assert_eq!(err.field, "transforms[0].ops[0]");
/// assert!(err.message.contains("unknown symbol 'q9'"));
/// ```
pub fn load(text: &str) -> Result<Chain, ModelError> {
    load_model(text).map(Model::into_chain)
}

/// Reads and validates a chain file, with its title and description in every language
/// it gives them.
///
/// # Errors
/// As [`load`].
pub fn load_model(text: &str) -> Result<Model, ModelError> {
    let (spec, translations, spans) = parse_with_spans(text)?;
    let src = Source { text };
    let chain = Chain::new(spec).map_err(|e| chain_error(&src, &spans, &e))?;
    Ok(Model::new(chain, translations))
}

fn chain_error(src: &Source<'_>, spans: &Spans, e: &ChainError) -> ModelError {
    let (span, field) = match e.place() {
        Place::Parameter(i) => spans
            .parameters
            .get(i)
            .cloned()
            .unwrap_or((0..0, "parameters".into())),
        Place::Joint(i) => (
            spans.joints.get(i).cloned().unwrap_or(0..0),
            format!("joints[{i}]"),
        ),
        Place::Operation { transform, op } => (
            spans
                .ops
                .get(transform)
                .and_then(|o| o.get(op))
                .cloned()
                .unwrap_or(0..0),
            format!("transforms[{transform}].ops[{op}]"),
        ),
        Place::Dh { transform, field } => {
            let k = field.index();
            (
                spans
                    .dh
                    .get(transform)
                    .and_then(|d| d.as_ref())
                    .map_or(0..0, |d| d[k].clone()),
                format!("transforms[{transform}].dh.{}", field.name()),
            )
        }
        Place::Point(c) => (
            spans.point.get(c).cloned().unwrap_or(0..0),
            format!("point[{c}]"),
        ),
        Place::Time => (spans.time.clone(), "time".into()),
        Place::Chain => (spans.transforms.clone(), "transforms".into()),
    };
    let mut err = src.error(span.clone(), field, e.what().to_string());
    // Point into the string: past the opening quote, then to the column in the expression.
    if let Some(col) = e.column() {
        if src.text.get(span.start..span.start + 1) == Some("\"") {
            err.column += col;
        }
    }
    err
}

#[cfg(test)]
mod tests;
