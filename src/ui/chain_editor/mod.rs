//! The chain editor: a student defines a chain on the page, as a [`Draft`] (its members
//! as rows of elementary matrices or DH rows, the point M, parameters with units, joints
//! with motion laws and ranges, the time grid), built through the core on every edit. An
//! invalid entry is marked at its field with the message; nothing typed is reset; the
//! draft is kept in `localStorage`. A live sketch shows the last valid chain; "Use this
//! chain" hands it to the page, "Download as chain file" saves it as TOML.
//!
//! A thin layer over [`crate::model::draft`]. One file per part: [`ChainEditor`] (here:
//! the state, the start, the status and the actions), `member_row.rs` (a member and its
//! matrices), `parameters.rs`, `joints.rs`, `point.rs`, `time_grid.rs`, `field.rs` (one
//! labelled text field with its message), `sketch.rs`, `storage.rs`, and `caption.rs`
//! (the elementary matrices' captions and matrix text, plain Rust, built natively too).

pub mod caption;
mod exercise_maker;
mod field;
mod joints;
mod member_row;
mod parameters;
mod point;
mod share;
mod sketch;
mod storage;
mod time_grid;
mod urdf_open;

use std::time::Duration;

use leptos::prelude::*;
use wasm_bindgen::JsCast;

use super::download::download_text;
use super::language::{tr, I18n};
use crate::exercise::author::chain_link;
use crate::i18n::{msg, Message, UserMessage};
use crate::kinematics::{transform_label, Chain};
use crate::model::draft::{Draft, DraftError, Field, MemberKind};
use crate::model::{load_builtin_model, Model, MAX_TRANSFORMS};
use exercise_maker::ExerciseMaker;
use field::beside_field;
use joints::Joints;
use member_row::MemberRow;
use parameters::Parameters;
use point::PointFields;
use sketch::Sketch;
use time_grid::TimeGridFields;
use urdf_open::UrdfOpen;

pub use share::open_link;
pub use storage::STORAGE_KEY;

/// The editor's state, shared by its parts (all handles: `Copy`).
#[derive(Clone, Copy)]
pub(super) struct Editor {
    /// Everything typed.
    draft: RwSignal<Draft>,
    /// The chain the draft builds, or its problems at their fields.
    built: Memo<Result<Chain, Vec<DraftError>>>,
}

impl Editor {
    /// The problem at `field`, if any (tracked).
    fn error(self, field: Field) -> Option<DraftError> {
        self.built.with(|b| {
            b.as_ref()
                .err()
                .and_then(|errors| errors.iter().find(|e| e.field == field).cloned())
        })
    }
}

/// Moves the keyboard focus to the element with this `data-testid`, once the page has
/// drawn what the last change added.
pub(super) fn focus_testid(testid: &str) {
    let selector = format!("[data-testid=\"{testid}\"]");
    set_timeout(
        move || {
            // The first one shown: another editor's (in a hidden tab, say) cannot take
            // the focus, and would keep it from this one.
            let Ok(found) = document().query_selector_all(&selector) else {
                return;
            };
            let shown = (0..found.length())
                .filter_map(|i| found.item(i))
                .filter_map(|n| n.dyn_into::<web_sys::HtmlElement>().ok())
                .find(|e| e.closest("[hidden]").ok().flatten().is_none());
            if let Some(el) = shown {
                let _ = el.focus();
            }
        },
        Duration::ZERO,
    );
}

/// A list of the draft's rows: how many there are (`len` of the draft, tracked), and a
/// button's handler that adds one (`add`) and moves the focus to its `first` field.
pub(super) fn row_list(
    ed: Editor,
    len: fn(&Draft) -> usize,
    add: fn(&mut Draft),
    first: fn(usize) -> Field,
) -> (
    impl Fn() -> usize + Copy + Send + Sync + 'static,
    impl Fn(leptos::ev::MouseEvent) + Copy + 'static,
) {
    let count = move || ed.draft.with(len);
    let add = move |_| {
        let i = count();
        ed.draft.update(add);
        focus_testid(&format!("ce-{}", first(i)));
    };
    (count, add)
}

/// The draft's rows as a numbered list in a fieldset titled `legend`: `count` rows, row
/// `i` made by `row`, then `children` (what adds a row; the members' error above it).
#[component]
pub(super) fn RowList<L, C, R, V>(
    /// The fieldset's class (`ce-joints`).
    class: &'static str,
    /// Its legend, in the reader's language.
    legend: L,
    /// How many rows there are (tracked).
    count: C,
    /// Row `i`.
    row: R,
    /// What follows the rows.
    children: Children,
) -> impl IntoView
where
    L: Fn() -> &'static str + Send + Sync + 'static,
    C: Fn() -> usize + Send + Sync + 'static,
    R: Fn(usize) -> V + Clone + Send + Sync + 'static,
    V: IntoView + 'static,
{
    view! {
        <fieldset class=class>
            <legend>{legend}</legend>
            <ol>
                <For each=move || 0..count() key=|i| *i children=row/>
            </ol>
            {children()}
        </fieldset>
    }
}

/// What the editor tells the student above the form.
#[derive(Clone, Debug, PartialEq)]
enum Notice {
    /// A sentence of the browser storage.
    Stored(Message),
    /// There is no built-in chain of this name.
    NoBuiltin(String),
    /// The file could not be saved, and why.
    CannotSave(String),
    /// The draft has problems: nothing is saved as a file.
    FixFirst,
    /// What opening a chain link did.
    Link(share::Opened),
    /// The draft a chain link replaced is back.
    Back,
}

impl UserMessage for Notice {
    fn message(&self) -> Message {
        match self {
            Self::Stored(m) => m.clone(),
            Self::NoBuiltin(name) => msg("editor.notice.no_builtin").with("name", name),
            Self::CannotSave(e) => msg("editor.notice.cannot_save").with("error", e),
            Self::FixFirst => msg("editor.notice.fix_first"),
            Self::Link(opened) => opened.message(),
            Self::Back => msg("author.link.back_done"),
        }
    }
}

/// Where a new draft may start from.
const START_EMPTY: &str = "empty";
const START_PAGE: &str = "page";
/// "Start from"'s value while the form holds a chain of none of the others.
const START_EDITED: &str = "edited";

/// What the form holds, as "Start from" names it: the page's chain, a built-in model, an
/// empty chain, or (none of them) the student's own edits.
fn origin(draft: &Draft, page: Option<&Draft>, builtins: &[(&'static str, Draft)]) -> String {
    if page == Some(draft) {
        return START_PAGE.to_string();
    }
    if let Some((name, _)) = builtins.iter().find(|(_, d)| d == draft) {
        return (*name).to_string();
    }
    if *draft == Draft::empty() {
        return START_EMPTY.to_string();
    }
    START_EDITED.to_string()
}

/// The chain editor, starting from the stored draft, else from `start`.
#[component]
pub fn ChainEditor(
    /// The page's current chain: the draft starts from it when nothing is stored, and
    /// "Start from" offers it.
    #[prop(into)]
    start: Model,
    /// Called with the built chain (and the translations the draft carries) when the
    /// student presses "Use this chain".
    on_use: Callback<Model>,
    /// Where the draft is stored (default [`STORAGE_KEY`]; tests use their own).
    #[prop(optional, into)]
    storage_key: Option<String>,
    /// The page's chain as it changes (default: `start` throughout), for "Start from".
    #[prop(optional, into)]
    page: Option<Signal<Option<Model>>>,
) -> impl IntoView {
    let i18n = I18n::get();
    let key = storage_key.unwrap_or_else(|| STORAGE_KEY.to_string());
    let loaded = storage::load(&key);
    let draft = RwSignal::new(loaded.value.unwrap_or_else(|| Draft::from_model(&start)));
    let built = Memo::new(move |_| draft.with(Draft::build));
    let ed = Editor { draft, built };
    let opened = share::take_opened();
    let notice = RwSignal::new(
        opened
            .clone()
            .map(Notice::Link)
            .or(loaded.notice.map(Notice::Stored)),
    );
    // The draft a chain link replaced, to go back to.
    let before_link = RwSignal::new(
        opened
            .is_some_and(|o| matches!(o, share::Opened::Chain { kept: true, .. }))
            .then(share::before_link)
            .flatten(),
    );
    let back = move |_| {
        if let Some(previous) = before_link.get_untracked() {
            draft.set(previous);
            before_link.set(None);
            share::forget_before_link();
            notice.set(Some(Notice::Back));
        }
    };
    let can_save = loaded.can_save;
    // Stored on every change (not before the first: until the student edits, the editor
    // follows the page's chain).
    Effect::new(move |first_done: Option<()>| {
        draft.with(|d| {
            if can_save && first_done.is_some() {
                if let Err(e) = storage::save(&key, d) {
                    notice.set(Some(Notice::Stored(e)));
                }
            }
        });
    });
    // The last chain the draft built, for the sketch.
    let last_valid: Memo<Option<Chain>> = Memo::new(move |previous: Option<&Option<Chain>>| {
        built.with(|b| match b {
            Ok(c) => Some(c.clone()),
            Err(_) => previous.cloned().flatten(),
        })
    });
    let stale = Signal::derive(move || built.with(Result::is_err));

    // Start from the page's chain, nothing, or a built-in model (asking first). The select
    // shows what the form holds until another start is picked.
    let start_chain = start.clone();
    let page = page.unwrap_or_else(move || Signal::stored(Some(start_chain)));
    let page_draft = Memo::new(move |_| page.with(|m| m.as_ref().map(Draft::from_model)));
    let page_name = move || {
        page.with(|m| m.as_ref().map(|m| m.chain().spec().name.clone()))
            .unwrap_or_default()
    };
    let builtins = StoredValue::new(
        crate::model::BUILTIN
            .iter()
            .filter_map(|b| Some((b.name, Draft::from_model(&load_builtin_model(b.name).ok()?))))
            .collect::<Vec<_>>(),
    );
    let holds = Memo::new(move |_| {
        draft.with(|d| page_draft.with(|p| builtins.with_value(|b| origin(d, p.as_ref(), b))))
    });
    let start_choice = RwSignal::new(holds.get_untracked());
    Effect::new(move |_| start_choice.set(holds.get()));
    // Until the student edits it, the draft follows the page's chain.
    Effect::new(move |previous: Option<Option<Draft>>| {
        let now = page_draft.get();
        if let (Some(Some(before)), Some(now)) = (&previous, &now) {
            if before != now && draft.with_untracked(|d| d == before) {
                draft.set(now.clone());
            }
        }
        now
    });
    let builtin_options = crate::model::BUILTIN
        .iter()
        .map(|b| {
            let name = b.name;
            view! {
                <option value=name prop:selected=move || start_choice.get() == name>
                    {move || i18n.cat().fill("editor.start.builtin", &[("name", name)])}
                </option>
            }
        })
        .collect_view();
    let start_over = move |_| {
        let choice = start_choice.get_untracked();
        let next = match choice.as_str() {
            START_EMPTY => Some(Draft::empty()),
            START_PAGE => page_draft.get_untracked(),
            START_EDITED => return,
            name => load_builtin_model(name).ok().map(|m| Draft::from_model(&m)),
        };
        let Some(next) = next else {
            notice.set(Some(Notice::NoBuiltin(choice)));
            return;
        };
        let unchanged = draft.with_untracked(|d| *d == next || *d == Draft::empty());
        let yes = unchanged
            || window()
                .confirm_with_message(i18n.cat().text("editor.start.confirm"))
                .unwrap_or(false);
        if yes {
            draft.set(next);
            notice.set(None);
        }
    };

    let members = move || draft.with(|d| d.members.len());
    let add_member = move |kind: MemberKind| {
        let i = members();
        if i < MAX_TRANSFORMS {
            draft.update(|d| d.add_member(kind));
            let target = match kind {
                MemberKind::Operations => format!("ce-op-{i}-0-kind"),
                MemberKind::Dh => format!("ce-members[{i}].dh.theta"),
            };
            focus_testid(&target);
        }
    };
    let add_button = move |kind: MemberKind| {
        let (testid, label) = match kind {
            MemberKind::Operations => ("ce-add-member", tr("editor.members.add_operations")),
            MemberKind::Dh => ("ce-add-dh-member", tr("editor.members.add_dh")),
        };
        view! {
            <button
                type="button"
                data-testid=testid
                disabled=move || { members() >= MAX_TRANSFORMS }
                on:click=move |_| add_member(kind)
            >
                {label}
            </button>
        }
    };
    let members_error = move || {
        ed.error(Field::Members)
            .map(|e| beside_field(&e).render(i18n.cat()))
    };

    let status = move || {
        let cat = i18n.cat();
        built.with(|b| match b {
            Ok(c) => {
                let members = cat.count("editor.status.members", c.members() as u64, &[]);
                let joints = cat.count("editor.status.joints", c.joints().len() as u64, &[]);
                let labels = (0..c.transforms().len())
                    .map(transform_label)
                    .collect::<Vec<_>>()
                    .join(", ");
                let args = [
                    ("members", members.as_str()),
                    ("labels", &labels),
                    ("joints", &joints),
                ];
                cat.fill("editor.status.valid", &args)
            }
            Err(errors) => cat.count("editor.status.problems", errors.len() as u64, &[]),
        })
    };
    let problems = move || {
        let cat = i18n.cat();
        built.with(|b| {
            b.as_ref().err().map(|errors| {
                errors
                    .iter()
                    .map(|e| {
                        let target = format!("ce-{}", e.field);
                        view! {
                            <li>
                                <button
                                    type="button"
                                    class="ce-goto"
                                    on:click=move |_| focus_testid(&target)
                                >
                                    {e.field.label_in(cat)}
                                </button>
                                ": "
                                {beside_field(e).render(cat)}
                            </li>
                        }
                    })
                    .collect_view()
            })
        })
    };
    let used = RwSignal::new(None::<String>);
    let use_chain = move |_| {
        if let Ok(chain) = built.get_untracked() {
            let name = chain.spec().name.clone();
            let translations = draft.with_untracked(Draft::to_translations);
            on_use.run(Model::new(chain, translations));
            used.set(Some(name));
        }
    };
    let download = move |_| {
        let result = draft.with_untracked(|d| d.to_toml().map(|t| (d.name.trim().to_string(), t)));
        match result {
            Ok((name, text)) => {
                let file = format!("{}.toml", if name.is_empty() { "chain" } else { &name });
                if let Err(e) = download_text(&file, "application/toml", &text) {
                    notice.set(Some(Notice::CannotSave(e.to_string())));
                }
            }
            Err(_) => notice.set(Some(Notice::FixFirst)),
        }
    };
    let invalid = move || built.with(Result::is_err);
    // "Share this chain": a link that opens it, shown to copy (and copied when allowed).
    let shared = RwSignal::new(None::<String>);
    let copied = RwSignal::new(None::<bool>);
    let share_chain = move |_| {
        let Ok(text) = draft.with_untracked(Draft::to_toml) else {
            notice.set(Some(Notice::FixFirst));
            return;
        };
        let link = share::link_to(&chain_link(&text));
        let promise = window().navigator().clipboard().write_text(&link);
        shared.set(Some(link));
        copied.set(Some(true));
        leptos::task::spawn_local(async move {
            if wasm_bindgen_futures::JsFuture::from(promise).await.is_err() {
                copied.set(Some(false));
            }
        });
    };
    // A link shown is the chain as it was: an edit makes it old.
    Effect::new(move |first: Option<()>| {
        draft.track();
        if first.is_some() {
            shared.set(None);
            copied.set(None);
        }
    });

    view! {
        <section class="chain-editor" data-testid="chain-editor" aria-labelledby="ce-heading">
            <h2 id="ce-heading">{tr("editor.heading")}</h2>
            <p class="ce-start">
                <label for="ce-start-from">{tr("editor.start.label")}</label>
                " "
                <select
                    id="ce-start-from"
                    data-testid="ce-start-from"
                    on:change=move |ev| start_choice.set(event_target_value(&ev))
                >
                    <option value=START_EMPTY prop:selected=move || start_choice.get() == START_EMPTY>
                        {tr("editor.start.empty")}
                    </option>
                    <option value=START_PAGE prop:selected=move || start_choice.get() == START_PAGE>
                        {move || i18n.cat().fill("editor.start.page", &[("name", &page_name())])}
                    </option>
                    {builtin_options}
                    <option
                        value=START_EDITED
                        disabled
                        hidden=move || holds.get() != START_EDITED
                        prop:selected=move || start_choice.get() == START_EDITED
                    >
                        {tr("author.start.edited")}
                    </option>
                </select>
                " "
                <button type="button" data-testid="ce-start" on:click=start_over>
                    {tr("editor.start.button")}
                </button>
            </p>
            <UrdfOpen draft=draft/>
            <p class="notice" role="status" data-testid="ce-notice">{move || notice.with(|n| n.as_ref().map(|n| n.message().render(i18n.cat())))}
                {move || before_link.with(Option::is_some).then(|| view! {
                    " "
                    <button type="button" data-testid="ce-back" on:click=back>{tr("author.link.back")}</button>
                })}
            </p>
            <div class="ce-layout">
                <div class="ce-form">
                    <p class="ce-name">
                        <span aria-hidden="true">{tr("editor.name")}</span>
                        {field::text_field(ed, Field::Name, 16)}
                        <span aria-hidden="true">{tr("editor.title")}</span>
                        <input
                            type="text"
                            aria-label=tr("editor.title_label")
                            data-testid="ce-title"
                            placeholder=tr("editor.title_placeholder")
                            size="28"
                            prop:value=move || draft.with(|d| d.title.clone())
                            on:input=move |ev| {
                                let v = event_target_value(&ev);
                                draft.update(|d| d.title = v);
                            }
                        />
                    </p>
                    <RowList class="ce-members" legend=tr("editor.members.legend") count=members row=move |i| view! { <MemberRow ed=ed i=i/> }>
                        <p class="ce-error" data-testid="ce-error-members">{members_error}</p>
                        {add_button(MemberKind::Operations)}
                        " "
                        {add_button(MemberKind::Dh)}
                    </RowList>
                    <PointFields ed=ed/>
                    <Parameters ed=ed/>
                    <Joints ed=ed/>
                    <TimeGridFields ed=ed/>
                </div>
                <Sketch chain=last_valid stale=stale/>
            </div>
            <div class="ce-status" role="status" aria-live="polite">
                <p data-testid="ce-status" class=move || if invalid() { "ce-bad" } else { "ce-good" }>
                    {status}
                </p>
                <ul data-testid="ce-problems">{problems}</ul>
            </div>
            <p class="ce-actions">
                <button type="button" data-testid="ce-use" disabled=invalid on:click=use_chain>
                    {tr("editor.use")}
                </button>
                " "
                <button type="button" data-testid="ce-download" disabled=invalid on:click=download>
                    {tr("editor.download")}
                </button>
                " "
                " "
                <button type="button" data-testid="ce-share" disabled=invalid on:click=share_chain>
                    {tr("author.share.button")}
                </button>
                " "
                <span role="status" aria-live="polite" data-testid="ce-used">{move || {
                        used.with(|u| {
                            u.as_ref()
                                .map(|name| i18n.cat().fill("editor.used", &[("name", name)]))
                        })
                    }}
                </span>
            </p>
            {move || shared.get().map(|link| view! {
                <p class="ce-share">
                    <label>
                        {tr("author.share.link")}
                        " "
                        <input type="text" readonly size="40" data-testid="ce-share-link" prop:value=link/>
                    </label>
                    " "
                    <span role="status" data-testid="ce-share-said">
                        {move || copied.get().map(|ok| {
                            let cat = i18n.cat();
                            if ok { cat.text("author.share.copied") } else { cat.text("author.share.copy_refused") }
                        })}
                    </span>
                </p>
            })}
            <ExerciseMaker ed=ed/>
        </section>
    }
}

/// What the page gives the chain editor (src/ui/app/work_column.rs).
#[derive(Clone)]
pub struct EditorInputs {
    /// The page's model when the editor is made: see [`ChainEditor`]'s `start`.
    pub start: Model,
    /// Called with the built chain and its translations on "Use this chain".
    pub on_use: Callback<Model>,
    /// The page's model as it changes.
    pub page: Signal<Option<Model>>,
}

/// The chain editor's panel (a part loaded when first shown, [`super::lazy`]).
fn editor_panel(inputs: EditorInputs) -> AnyView {
    view! { <ChainEditor start=inputs.start on_use=inputs.on_use page=inputs.page/> }.into_any()
}

super::lazy::lazy_part!(
    /// Loads the chain editor's code (with the URDF import and the exercise maker).
    pub fn editor_part -> super::lazy::Make<EditorInputs> = editor_panel;
);
