//! The joint coordinates: name, label (q1), unit, motion law with its numbers (only those
//! of the law picked are shown; the others are kept), and the range.

use leptos::prelude::*;

use super::super::language::{tr, I18n};
use super::field::text_field;
use super::parameters::unit_select;
use super::{row_list, Editor, RowList};
use crate::kinematics::Unit;
use crate::model::draft::{Draft, Field, Law};

/// A motion law as the list offers it: its name in the reader's language and q(t).
fn law_option(law: Law, cat: &'static crate::i18n::Catalogue) -> String {
    let args = [("formula", law.formula())];
    match law {
        Law::Constant => cat.fill("author.law.constant", &args),
        Law::Linear => cat.fill("author.law.linear", &args),
        Law::Quadratic => cat.fill("author.law.quadratic", &args),
        Law::Harmonic => cat.fill("author.law.harmonic", &args),
    }
}

/// Joint `i`.
#[component]
fn JointRow(
    /// The editor's state.
    ed: Editor,
    /// The joint.
    i: usize,
) -> impl IntoView {
    let i18n = I18n::get();
    let n = StoredValue::new((i + 1).to_string());
    let unit = Memo::new(move |_| {
        ed.draft
            .with(|d| d.joints.get(i).map_or(Unit::Radian, |j| j.unit))
    });
    let law = Memo::new(move |_| {
        ed.draft
            .with(|d| d.joints.get(i).map(|j| j.motion.law).unwrap_or_default())
    });
    let label_id = format!("ce-joint-{i}-label");
    let law_options = Law::ALL
        .into_iter()
        .map(|l| {
            view! {
                <option value=l.name() prop:selected=move || law.get() == l>
                    {move || law_option(l, i18n.cat())}
                </option>
            }
        })
        .collect_view();
    let coefficients = move || {
        law.get()
            .coefficients()
            .iter()
            .map(|&(c, required)| {
                let u = unit.get().symbol();
                let per = match c.name() {
                    "omega" => format!("{u}/s"),
                    "epsilon" => format!("{u}/s²"),
                    "frequency" => "rad/s".to_string(),
                    "phase" => "rad".to_string(),
                    _ => u.to_string(),
                };
                let hint = move || {
                    if required {
                        String::new()
                    } else {
                        format!(" {}", i18n.cat().text("editor.joints.optional"))
                    }
                };
                view! {
                    <span class="ce-coefficient">
                        <span aria-hidden="true">{c.symbol()}" ="</span>
                        {text_field(ed, Field::Motion { joint: i, coefficient: c }, 6)}
                        <span class="ce-unit">{move || format!("{per}{}", hint())}</span>
                    </span>
                }
            })
            .collect_view()
    };
    view! {
        <li class="ce-joint" data-testid=format!("ce-joint-{i}")>
            <span class="ce-joint-head">
                <strong>
                    {move || n.with_value(|n| i18n.cat().fill("editor.joints.heading", &[("i", n)]))}
                </strong>
                " "
                {text_field(ed, Field::JointName(i), 7)}
                <label for=label_id.clone()>{tr("editor.joints.label")}</label>
                " "
                <input
                    type="text"
                    id=label_id
                    data-testid=format!("ce-joints[{i}].label")
                    aria-label=move || {
                        n.with_value(|n| i18n.cat().fill("editor.joints.label_label", &[("i", n)]))
                    }
                    size="4"
                    autocomplete="off"
                    spellcheck="false"
                    placeholder="q1"
                    prop:value=move || ed.draft.with(|d| d.joints.get(i).map(|j| j.label.clone()).unwrap_or_default())
                    on:input=move |ev| {
                        let v = event_target_value(&ev);
                        ed.draft.update(|d| {
                            if let Some(j) = d.joints.get_mut(i) {
                                j.label = v;
                            }
                        });
                    }
                />
                " "
                {tr("editor.joints.unit")}
                " "
                {unit_select(
                    move || n.with_value(|n| i18n.cat().fill("editor.joints.unit_label", &[("i", n)])),
                    format!("ce-joints[{i}].unit"),
                    move || unit.get(),
                    (ed, i, |d, i| d.joints.get_mut(i).map(|j| &mut j.unit)),
                )}
                <button
                    type="button"
                    aria-label=move || {
                        n.with_value(|n| i18n.cat().fill("editor.joints.remove_label", &[("i", n)]))
                    }
                    data-testid=format!("ce-joint-{i}-remove")
                    on:click=move |_| ed.draft.update(|d| d.remove_joint(i))
                >
                    "✕"
                </button>
            </span>
            <span class="ce-motion">
                "q(t) = "
                <select
                    aria-label=move || {
                        n.with_value(|n| i18n.cat().fill("editor.joints.law_label", &[("i", n)]))
                    }
                    data-testid=format!("ce-joints[{i}].law")
                    on:change=move |ev| {
                        if let Some(l) = Law::from_name(&event_target_value(&ev)) {
                            ed.draft.update(|d| {
                                if let Some(j) = d.joints.get_mut(i) {
                                    j.motion.law = l;
                                }
                            });
                        }
                    }
                >
                    {law_options}
                </select>
                " "
                {coefficients}
            </span>
            <span class="ce-range">
                {tr("editor.joints.range")}
                " "
                {(0..2)
                    .map(|end| {
                        text_field(ed, Field::Range { joint: i, end }, 12)
                    })
                    .collect_view()}
                <span class="ce-unit">{move || {
                    i18n.cat()
                        .fill("editor.joints.range_unit", &[("unit", unit.get().symbol())])
                }}</span>
            </span>
        </li>
    }
}

/// The list of joints and its "+ joint" button.
#[component]
pub(super) fn Joints(
    /// The editor's state.
    ed: Editor,
) -> impl IntoView {
    let (count, add) = row_list(ed, |d| d.joints.len(), Draft::add_joint, Field::JointName);
    view! {
        <RowList class="ce-joints" legend=tr("editor.joints.legend") count=count row=move |i| view! { <JointRow ed=ed i=i/> }>
            <button type="button" data-testid="ce-add-joint" on:click=add>
                {tr("editor.joints.add")}
            </button>
        </RowList>
    }
}
