//! One member T_i,i+1: a row of elementary matrices T_Z1..T_Z6 with their arguments (each
//! picked from a list that says what it is and shows its matrix), or a DH row (θ, d, a, α).
//! Members and matrices are added, removed and moved with buttons (keyboard: the focus
//! follows the item moved).

use leptos::prelude::*;

use super::super::language::{tr, I18n};
use super::caption::{elementary_caption_in, elementary_matrix_text};
use super::field::text_field;
use super::{focus_testid, Editor};
use crate::kinematics::{transform_label, DhConvention, Elementary};
use crate::model::draft::{DhEntry, Field, MemberDraft, MemberKind, OperationDraft};

/// The matrix of `kind` as one line, `[cos(φ) -sin(φ) 0 0; …]`, for a tooltip.
fn matrix_line(kind: Elementary, arg: &str) -> String {
    let rows: Vec<String> = elementary_matrix_text(kind, arg)
        .iter()
        .map(|r| r.join("  "))
        .collect();
    format!("{}({}) = [{}]", kind.name(), arg, rows.join("; "))
}

/// Operation `k` of member `i`: the matrix picked, its argument, its matrix, and buttons.
#[component]
fn OperationRow(
    /// The editor's state.
    ed: Editor,
    /// The member (0 is T_12).
    i: usize,
    /// The operation within it.
    k: usize,
) -> impl IntoView {
    let op = move || {
        ed.draft
            .with(|d| d.members.get(i).and_then(|m| m.ops.get(k)).cloned())
    };
    let i18n = I18n::get();
    let kind = Memo::new(move |_| op().map_or(Elementary::Z1, |o| o.kind));
    let name = Signal::derive(move || {
        let (member, k) = (transform_label(i), (k + 1).to_string());
        let args = [("member", member.as_str()), ("k", &k)];
        i18n.cat().fill("editor.member.matrix_name", &args)
    });
    let testid = format!("ce-op-{i}-{k}");
    let options = Elementary::ALL
        .into_iter()
        .map(|e| {
            view! {
                <option value=e.name() title=matrix_line(e, "") prop:selected=move || kind.get() == e>
                    {move || elementary_caption_in(e, i18n.cat())}
                </option>
            }
        })
        .collect_view();
    let set_kind = move |ev: leptos::ev::Event| {
        if let Some(e) = Elementary::from_name(&event_target_value(&ev)) {
            ed.draft.update(|d| {
                if let Some(o) = d.members.get_mut(i).and_then(|m| m.ops.get_mut(k)) {
                    o.kind = e;
                }
            });
        }
    };
    let preview = move || {
        let o = op().unwrap_or(OperationDraft {
            kind: kind.get(),
            arg: String::new(),
        });
        elementary_matrix_text(o.kind, &o.arg)
            .into_iter()
            .map(|row| {
                let cells = row
                    .into_iter()
                    .map(|c| view! { <td>{c}</td> })
                    .collect_view();
                view! { <tr>{cells}</tr> }
            })
            .collect_view()
    };
    let title = move || {
        op().map(|o| matrix_line(o.kind, &o.arg))
            .unwrap_or_default()
    };
    let count = move || {
        ed.draft
            .with(|d| d.members.get(i).map_or(0, |m| m.ops.len()))
    };
    let move_to = move |to: usize| {
        let mut moved = false;
        ed.draft.update(|d| moved = d.move_operation(i, k, to));
        if let Some(side) = focus_side(moved, (k, to, count()), ["left", "right"]) {
            focus_testid(&format!("ce-op-{i}-{to}-{side}"));
        }
    };
    view! {
        <li class="ce-op" data-testid=testid.clone()>
            <select
                aria-label=name
                data-testid=format!("{testid}-kind")
                title=title
                on:change=set_kind
            >
                {options}
            </select>
            "("
            {text_field(ed, Field::Operation { member: i, op: k }, 12)}
            ")"
            <ItemButtons
                name=name
                prefix=testid.clone()
                index=k
                count=Signal::derive(count)
                ways=["left", "right"]
                arrows=["←", "→"]
                remove=Signal::stored("✕".to_string())
                on_move=Callback::new(move_to)
                on_remove=Callback::new(move |()| ed.draft.update(|d| d.remove_operation(i, k)))
            />
            <table class="ce-preview" aria-hidden="true" title=title>
                {preview}
            </table>
        </li>
    }
}

/// Which of its move buttons (of `ways`, earlier and later) keeps the focus once an item
/// of `count` has `moved` from `from` to `to`: the same button at the item's new place,
/// or the other one at an end, where the same is disabled; none if it did not move.
fn focus_side(
    moved: bool,
    (from, to, count): (usize, usize, usize),
    ways: [&'static str; 2],
) -> Option<&'static str> {
    let earlier = to != 0 && (to < from || to + 1 >= count);
    moved.then_some(if earlier { ways[0] } else { ways[1] })
}

/// Move-earlier, move-later and remove buttons of item `index` of `count` items, named
/// `name` for screen readers ("Move T_23 up"); test ids `<prefix>-<way>` and
/// `<prefix>-remove`.
#[component]
fn ItemButtons(
    /// The item's name in the buttons' labels.
    name: Signal<String>,
    /// The start of the buttons' test ids.
    prefix: String,
    /// The item's place, from 0.
    index: usize,
    /// How many items there are.
    count: Signal<usize>,
    /// The two ways, earlier and later: `left`/`right`, `up`/`down` (in the test ids;
    /// the labels say them in the page's language).
    ways: [&'static str; 2],
    /// Their arrows.
    arrows: [&'static str; 2],
    /// The remove button's text.
    remove: Signal<String>,
    /// Called with the place to move the item to.
    on_move: Callback<usize>,
    /// Called to remove the item.
    on_remove: Callback<()>,
) -> impl IntoView {
    let i18n = I18n::get();
    let label = move |way: &'static str| {
        let cat = i18n.cat();
        let name = name.get();
        let args = [("name", name.as_str())];
        match way {
            "left" => cat.fill("editor.buttons.move_left", &args),
            "right" => cat.fill("editor.buttons.move_right", &args),
            "up" => cat.fill("editor.buttons.move_up", &args),
            _ => cat.fill("editor.buttons.move_down", &args),
        }
    };
    view! {
        <span class="ce-buttons">
            <button
                type="button"
                aria-label=move || label(ways[0])
                data-testid=format!("{prefix}-{}", ways[0])
                disabled=move || index == 0
                on:click=move |_| {
                    if index > 0 {
                        on_move.run(index - 1);
                    }
                }
            >
                {arrows[0]}
            </button>
            <button
                type="button"
                aria-label=move || label(ways[1])
                data-testid=format!("{prefix}-{}", ways[1])
                disabled=move || { index + 1 >= count.get() }
                on:click=move |_| on_move.run(index + 1)
            >
                {arrows[1]}
            </button>
            <button
                type="button"
                aria-label=move || i18n.cat().fill("editor.buttons.remove", &[("name", &name.get())])
                data-testid=format!("{prefix}-remove")
                on:click=move |_| on_remove.run(())
            >
                {remove}
            </button>
        </span>
    }
}

/// How a member's setting is read and set.
type MemberLens<T> = (fn(&MemberDraft) -> T, fn(&mut MemberDraft, T));

/// A choice of member `i` between two `options` (what it sets, its `value`, its words):
/// a `<select>` labelled `label`, test id `testid`, showing what `get` reads from the
/// member; picking one `set`s it on the member (any other value sets the first).
fn member_choice<T, L, W>(
    (ed, i): (Editor, usize),
    label: L,
    testid: String,
    options: [(T, &'static str, W); 2],
    (get, set): MemberLens<T>,
) -> impl IntoView
where
    T: Copy + Default + PartialEq + Send + Sync + 'static,
    L: Fn() -> String + Send + Sync + 'static,
    W: Fn() -> &'static str + Send + Sync + 'static,
{
    let chosen = Memo::new(move |_| {
        ed.draft
            .with(|d| d.members.get(i).map(get).unwrap_or_default())
    });
    let [(first, _, _), (second, second_value, _)] = &options;
    let (first, second, second_value) = (*first, *second, *second_value);
    let on_change = move |ev: leptos::ev::Event| {
        let picked = if event_target_value(&ev) == second_value {
            second
        } else {
            first
        };
        ed.draft.update(|d| {
            if let Some(m) = d.members.get_mut(i) {
                set(m, picked);
            }
        });
    };
    let options = options.map(|(option, value, words)| {
        view! {
            <option value=value prop:selected=move || chosen.get() == option>
                {words}
            </option>
        }
    });
    view! {
        <select aria-label=label data-testid=testid on:change=on_change>
            {options}
        </select>
    }
}

/// The DH row of member `i`: its convention and θ, d, a, α.
#[component]
fn DhRowFields(
    /// The editor's state.
    ed: Editor,
    /// The member (0 is T_12).
    i: usize,
) -> impl IntoView {
    let i18n = I18n::get();
    let label = transform_label(i);
    let entries = DhEntry::ALL
        .into_iter()
        .map(|entry| {
            view! {
                <label class="ce-dh-entry">
                    <span aria-hidden="true">{entry.symbol()}</span>
                    " "
                    {text_field(ed, Field::Dh { member: i, entry }, 8)}
                </label>
            }
        })
        .collect_view();
    view! {
        <div class="ce-dh">
            {member_choice(
                (ed, i),
                move || i18n.cat().fill("editor.dh.convention_label", &[("member", &label)]),
                format!("ce-dh-{i}-convention"),
                [
                    (DhConvention::Standard, "standard", tr("editor.dh.standard")),
                    (DhConvention::Modified, "modified", tr("editor.dh.modified")),
                ],
                (|m| m.dh.convention, |m, c| m.dh.convention = c),
            )}
            {entries}
        </div>
    }
}

/// Member `i` of the draft: T_i,i+1 written as elementary matrices or as a DH row.
#[component]
pub(super) fn MemberRow(
    /// The editor's state.
    ed: Editor,
    /// The member (0 is T_12).
    i: usize,
) -> impl IntoView {
    let i18n = I18n::get();
    let label = transform_label(i);
    let kind = Memo::new(move |_| {
        ed.draft
            .with(|d| d.members.get(i).map(|m| m.kind).unwrap_or_default())
    });
    let members = move || ed.draft.with(|d| d.members.len());
    let ops = move || {
        ed.draft
            .with(|d| d.members.get(i).map_or(0, |m| m.ops.len()))
    };
    let formula = move || {
        let cat = i18n.cat();
        ed.draft.with(|d| {
            d.members.get(i).map_or_else(String::new, |m| match m.kind {
                MemberKind::Operations if m.ops.is_empty() => {
                    cat.text("editor.member.identity").to_string()
                }
                MemberKind::Operations => m
                    .ops
                    .iter()
                    .map(OperationDraft::to_text)
                    .collect::<Vec<_>>()
                    .join("·"),
                MemberKind::Dh => {
                    format!("DH({}, {}, {}, {})", m.dh.theta, m.dh.d, m.dh.a, m.dh.alpha)
                }
            })
        })
    };
    let move_to = move |to: usize| {
        let mut moved = false;
        ed.draft.update(|d| moved = d.move_member(i, to));
        if let Some(side) = focus_side(moved, (i, to, members()), ["up", "down"]) {
            focus_testid(&format!("ce-member-{to}-{side}"));
        }
    };
    let add_op = move |_| {
        let k = ops();
        ed.draft.update(|d| d.add_operation(i));
        focus_testid(&format!("ce-op-{i}-{k}-kind"));
    };
    let body = move || {
        match kind.get() {
        MemberKind::Operations => view! {
            <ol class="ce-ops">
                <For each=move || 0..ops() key=|k| *k let:k>
                    <OperationRow ed=ed i=i k=k/>
                </For>
            </ol>
            <button
                type="button"
                aria-label=move || {
                    i18n.cat().fill("editor.member.add_op_label", &[("member", &transform_label(i))])
                }
                data-testid=format!("ce-member-{i}-add-op")
                on:click=add_op
            >
                {tr("editor.member.add_op")}
            </button>
        }
        .into_any(),
        MemberKind::Dh => view! { <DhRowFields ed=ed i=i/> }.into_any(),
    }
    };
    view! {
        <li class="ce-member" data-testid=format!("ce-member-{i}")>
            <div class="ce-member-head">
                <strong>{label.clone()}</strong>
                " = "
                <code data-testid=format!("ce-member-{i}-formula")>{formula}</code>
                " "
                {member_choice(
                    (ed, i),
                    {
                        let label = label.clone();
                        move || i18n.cat().fill("editor.member.kind_label", &[("member", &label)])
                    },
                    format!("ce-member-{i}-kind"),
                    [
                        (MemberKind::Operations, "ops", tr("editor.member.kind_operations")),
                        (MemberKind::Dh, "dh", tr("editor.member.kind_dh")),
                    ],
                    (|m| m.kind, |m, k| m.kind = k),
                )}
                <ItemButtons
                    name=Signal::stored(label.clone())
                    prefix=format!("ce-member-{i}")
                    index=i
                    count=Signal::derive(members)
                    ways=["up", "down"]
                    arrows=["↑", "↓"]
                    remove=Signal::derive(move || {
                        format!("✕ {}", i18n.cat().text("editor.buttons.remove_word"))
                    })
                    on_move=Callback::new(move_to)
                    on_remove=Callback::new(move |()| ed.draft.update(|d| d.remove_member(i)))
                />
            </div>
            {body}
        </li>
    }
}
