//! One text field of the draft: labelled with its [`Field::label`], marked invalid with
//! its message (and the column, inside an expression) right beside it, never reset.

use leptos::prelude::*;

use super::super::language::I18n;
use super::{focus_testid, Editor};
use crate::i18n::{msg, Message};
use crate::kinematics::ChainError;
use crate::model::draft::{Coefficient, Draft, DraftError, Field, Problem};

/// The message shown beside a field: `column 6: unknown symbol 'l4' (…)`.
pub(super) fn beside_field(e: &DraftError) -> Message {
    match e.column {
        Some(c) => msg("editor.error.column")
            .with("column", c)
            .with_message("message", e.what()),
        None => e.what(),
    }
}

/// The name an expression uses that the chain does not define, if that is the problem.
fn unknown_symbol(e: &DraftError) -> Option<String> {
    match &e.problem {
        Problem::Chain(ChainError::UnknownSymbol { name, .. }) => Some(name.clone()),
        _ => None,
    }
}

/// Adds a joint called `name` (a linear law from 0; its rate still to type, where the
/// focus goes) and keeps everything typed.
fn add_joint(ed: Editor, name: &str) {
    let omega = |joint| Field::Motion {
        joint,
        coefficient: Coefficient::Omega,
    };
    let len = |d: &Draft| d.joints.len();
    add_named(ed, name, len, Draft::add_joint, [Field::JointName, omega]);
}

/// Adds a parameter called `name` (its value still to type, where the focus goes).
fn add_parameter(ed: Editor, name: &str) {
    let len = |d: &Draft| d.parameters.len();
    let fields = [Field::ParameterName, Field::ParameterValue];
    add_named(ed, name, len, Draft::add_parameter, fields);
}

/// Adds a row with `add` to the list of `len` rows, types `name` into its field `named`
/// and moves the focus to its field `next`.
fn add_named(
    ed: Editor,
    name: &str,
    len: fn(&Draft) -> usize,
    add: fn(&mut Draft),
    [named, next]: [fn(usize) -> Field; 2],
) {
    let i = ed.draft.with_untracked(len);
    ed.draft.update(|d| {
        add(d);
        if let Some(text) = d.text_mut(named(i)) {
            *text = name.to_string();
        }
    });
    focus_testid(&format!("ce-{}", next(i)));
}

/// For an unknown symbol: buttons that add it as a joint or as a parameter.
pub(super) fn symbol_fixes(ed: Editor, field: Field) -> impl IntoView {
    let i18n = I18n::get();
    move || {
        let name = ed.error(field).as_ref().and_then(unknown_symbol)?;
        let cat = i18n.cat();
        let fix = |what: &str, words: String, add: fn(Editor, &str)| {
            let symbol = name.clone();
            view! {
                " "
                <button
                    type="button"
                    data-testid=format!("ce-add-{what}-{name}")
                    on:click=move |_| add(ed, &symbol)
                >
                    {words}
                </button>
            }
        };
        let words = [("name", name.as_str())];
        Some(view! {
            <span class="ce-fixes" data-testid=format!("ce-fix-{field}")>
                {fix("joint", cat.fill("author.symbol.add_joint", &words), add_joint)}
                {fix("parameter", cat.fill("author.symbol.add_parameter", &words), add_parameter)}
            </span>
        })
    }
}

/// `members[1].ops[0]` as an id: `members-1-ops-0`.
fn id_of(field: Field) -> String {
    field
        .to_string()
        .chars()
        .filter_map(|c| match c {
            '[' | '.' => Some('-'),
            ']' => None,
            c => Some(c),
        })
        .collect()
}

/// A text input for `field`, showing and changing the draft's text there
/// ([`Draft::text`](crate::model::Draft::text); empty when the item is gone).
/// `data-testid="ce-<path>"`, its message `data-testid="ce-error-<path>"`.
pub(super) fn text_field(ed: Editor, field: Field, size: u32) -> impl IntoView {
    let i18n = I18n::get();
    let path = field.to_string();
    let id = id_of(field);
    let message_id = format!("ce-msg-{id}");
    let error = move || ed.error(field);
    view! {
        <span class=move || if error().is_some() { "ce-field ce-invalid" } else { "ce-field" }>
            <input
                type="text"
                id=format!("ce-in-{id}")
                data-testid=format!("ce-{path}")
                data-field=path.clone()
                aria-label=move || field.label_in(i18n.cat())
                aria-describedby=message_id.clone()
                aria-invalid=move || if error().is_some() { "true" } else { "false" }
                autocomplete="off"
                spellcheck="false"
                size=size
                prop:value=move || ed.draft.with(|d| d.text(field).unwrap_or_default().to_string())
                on:input=move |ev| {
                    let typed = event_target_value(&ev);
                    ed.draft.update(|d| {
                        if let Some(text) = d.text_mut(field) {
                            *text = typed;
                        }
                    });
                }
            />
            <span class="ce-error" id=message_id data-testid=format!("ce-error-{path}")>
                {move || error().map(|e| beside_field(&e).render(i18n.cat()))}
            </span>
            {symbol_fixes(ed, field)}
        </span>
    }
}

/// Three fields side by side with `separator` between them, for a triple of the draft
/// (the point's x, y, z; the grid's t0, dt, t1), each at `field(k)`.
pub(super) fn triple_fields(
    ed: Editor,
    field: fn(usize) -> Field,
    size: u32,
    separator: &'static str,
) -> impl IntoView {
    (0..3)
        .map(|k| {
            view! {
                {(k > 0).then_some(separator)}
                {text_field(ed, field(k), size)}
            }
        })
        .collect_view()
}
