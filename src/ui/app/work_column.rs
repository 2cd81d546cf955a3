//! The page's first column: the tabs over its panels, the workbench first (with the model
//! and exercise pickers and the statement), then the chain and its numbers, Symbolic, the
//! workspace, the chain editor and the scripts. Each panel is made again when the chain
//! changes (as the time control and the grid fields, which start from the chain's grid);
//! the pickers and the tabs stay (and keep their focus).

use leptos::prelude::*;

use super::super::chain_editor::{editor_part, EditorInputs};
use super::super::export_scripts::exports_part;
use super::super::language::{I18n, LanguageSwitch};
use super::super::lazy::LazyPart;
use super::super::page::{own_title, own_work_key, Panel};
use super::super::panels::{PanelBox, PanelTabs};
use super::super::source::Source;
use super::super::symbolic_view::symbolic_part;
use super::super::workspace::workspace_part;
use super::super::{
    ChainOperations, CompanionNote, ExercisePanel, GridControl, ModelInfo, ModelPicker, Results,
    Workbench,
};
use super::model::Page;
use super::{Actions, Opened};
use crate::i18n::Language;
use crate::workbench::Disclosure;

/// The tabs and the panels.
#[component]
pub fn WorkColumn(
    /// The page's model.
    page: Page,
    /// What picking, opening and building do.
    actions: Actions,
    /// How the page was opened.
    opened: Opened,
    /// The page's language.
    language: RwSignal<Language>,
) -> impl IntoView {
    let Opened {
        embedded, panels, ..
    } = opened.clone();
    let has = |p: Panel| panels.contains(&p);
    let selected = page.panel;
    let tabs =
        (panels.len() > 1).then(|| view! { <PanelTabs panels=panels.clone() selected=selected/> });
    let chain = page.shown;
    let disclosure = page.reported.disclosure;
    let hides = Signal::derive(move || disclosure.with(Disclosure::hides_anything));
    // Symbolic, the workspace, the editor and the scripts are loaded when their panel is
    // first shown (super::super::lazy).
    let loaded = Signal::derive(move || chain.loaded());
    let shown = move |p: Panel| Signal::derive(move || selected.get() == p);
    let symbolic = move || {
        let inputs = (loaded, Signal::from(disclosure));
        view! { <LazyPart load=|| Box::pin(symbolic_part()) inputs=inputs wanted=shown(Panel::Symbolic)/> }
    };
    let workspace = move || {
        view! { <LazyPart load=|| Box::pin(workspace_part()) inputs=loaded wanted=shown(Panel::Workspace)/> }
    };
    // Built once: the editor's status line and focus survive "Use this chain"; it follows
    // the page's chain through `page`.
    let editor = move || {
        untrack(|| chain.loaded_model()).map(|start| {
            let inputs = EditorInputs {
                start,
                on_use: actions.use_chain,
                page: Signal::derive(move || chain.loaded_model()),
            };
            view! { <LazyPart load=|| Box::pin(editor_part()) inputs=inputs wanted=shown(Panel::Editor)/> }
        })
    };
    let exports = move || {
        view! { <LazyPart load=|| Box::pin(exports_part()) inputs=(loaded, hides) wanted=shown(Panel::Exports)/> }
    };
    view! {
        <div class="app-work">
            {embedded.then(|| view! {
                <div class="embed-language">
                    <LanguageSwitch language=language/>
                </div>
            })}
            {tabs}
            <PanelBox panel=Panel::Work selected=selected>
                <WorkPanel page=page actions=actions opened=opened language=language/>
            </PanelBox>
            {has(Panel::Chain).then(|| view! { <PanelBox panel=Panel::Chain selected=selected><LazyPart load=|| Box::pin(chain_part()) inputs=(page, actions) wanted=shown(Panel::Chain)/></PanelBox> })}
            {has(Panel::Symbolic).then(|| view! { <PanelBox panel=Panel::Symbolic selected=selected>{symbolic}</PanelBox> })}
            {has(Panel::Workspace).then(|| view! { <PanelBox panel=Panel::Workspace selected=selected>{workspace}</PanelBox> })}
            {has(Panel::Editor).then(|| view! { <PanelBox panel=Panel::Editor selected=selected>{editor}</PanelBox> })}
            {has(Panel::Exports).then(|| view! { <PanelBox panel=Panel::Exports selected=selected>{exports}</PanelBox> })}
        </div>
    }
}

/// The workbench's panel: the pickers (not in the embed, where the host fixes the chain
/// and the exercise), the exercise's statement, and the student's work.
#[component]
fn WorkPanel(
    /// The page's model.
    page: Page,
    /// What picking, opening and building do.
    actions: Actions,
    /// How the page was opened.
    opened: Opened,
    /// The page's language.
    language: RwSignal<Language>,
) -> impl IntoView {
    let shown = page.shown;
    let picker = (!opened.embedded).then(|| {
        let own = shown.own;
        let own_title =
            Signal::derive(move || own.with(|m| m.as_ref().map(|m| own_title(m.chain()))));
        view! { <ModelPicker selected=shown.model_name() own=own_title on_select=actions.select/> }
    });
    view! {
        <super::super::lms::LmsStatus/>
        {picker}
        <ExercisePanel
            open=shown.exercise
            error=shown.exercise_error
            language=language
            on_open=actions.open
            on_error=actions.exercise_error
            retry=actions.retry_exercise
            fixed=opened.embedded
        />
        <WorkArea page=page actions=actions student=opened.student/>
    }
}

/// The student's work on the chain shown: the workbench, or first the question whose
/// numbers they work on (an exercise with `[variants]`), or why the chain cannot load.
#[component]
fn WorkArea(
    /// The page's model.
    page: Page,
    /// What picking, opening and building do.
    actions: Actions,
    /// The student the address names.
    student: Option<String>,
) -> impl IntoView {
    let i18n = I18n::get();
    let shown = page.shown;
    let reported = page.reported;
    let disclosure = reported.disclosure;
    let now = page.motion.now;
    move || {
        match (shown.chain.get(), shown.exercise.get()) {
        (Ok(_), Some(ex)) if ex.needs_student() => view! {
            <super::super::student::StudentPrompt exercise=ex link=student.clone() on_open=actions.open disclosure=Some(disclosure)/>
        }
        .into_any(),
        (Ok(chain), exercise) => {
            let work_key = shown.source.with_untracked(|s| match s {
                Source::Own(m) => Some(own_work_key(m.chain())),
                _ => None,
            });
            let whose = exercise.clone().map(
                |ex| view! { <super::super::student::StudentLine exercise=ex on_open=actions.open/> },
            );
            view! {
                {whose}
                <Workbench
                    chain=chain
                    exercise=exercise
                    work_key=work_key
                    on_event=actions.on_event
                    now=Some(now.into())
                    disclosure=Some(disclosure)
                    typed=Some(reported.typed)
                />
            }
            .into_any()
        }
        (Err(e), _) => view! {
            <p class="error" role="alert">
                {move || i18n.cat().fill("page.model_not_loaded", &[("error", &e.to_string())])}
            </p>
        }
        .into_any(),
    }
    }
}

super::super::lazy::lazy_part!(
    /// The chain and its numbers (a part of the wasm with the `split` feature).
    fn chain_part -> super::super::lazy::Make<(Page, Actions)> = chain_view;
);

fn chain_view((page, actions): (Page, Actions)) -> AnyView {
    view! { <ChainPanel page=page actions=actions/> }.into_any()
}

/// The chain and its numbers: its description (not where the exercise hides derived
/// formulas), the lesson of the paper's R-R, its elementary matrices, everything at the
/// time shown, and the time grid.
#[component]
fn ChainPanel(
    /// The page's model.
    page: Page,
    /// What picking, opening and building do.
    actions: Actions,
) -> impl IntoView {
    let motion = page.motion;
    let disclosure = page.reported.disclosure;
    let hides = Signal::derive(move || disclosure.with(Disclosure::hides_anything));
    let r_1m_shown = Signal::derive(move || disclosure.with(|d| d.may_show("r_1M")));
    move || {
        page.shown.loaded_model().map(|model| {
            let chain = model.chain().clone();
            view! {
                <ModelInfo model=model description_shown=Signal::derive(move || !hides.get())/>
                <CompanionNote model=chain.spec().name.clone() t=motion.t on_select=actions.select lesson_shown=r_1m_shown numbers_shown=Signal::derive(move || disclosure.with(|d| d.numbers_withheld("r_1M").is_none()))/>
                <ChainOperations chain=chain.clone()/>
                <Results chain=chain t=motion.t kinematics=motion.kinematics withheld=Signal::from(disclosure)/>
                <GridControl texts=motion.grid_texts status=motion.grid_input grid=motion.grid defaults=motion.model_bounds/>
            }
        })
    }
}
