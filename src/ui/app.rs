//! The whole page: which model, which time, and what the core computes there.

use std::sync::Arc;

use leptos::prelude::*;

use super::embed;
use super::format::shortest;
use super::language::{
    remember_language, remembered_language, set_document_language, tr, I18n, LanguageSwitch,
};
use super::panels::{Panel, PanelBox, PanelTabs};
use super::source::{open_reference, OpenError, OpenExercise, Source};
use super::time_input::{clamp_text, parse_time, TimeError};
use super::{
    ChainEditor, ChainOperations, CompanionNote, ExercisePanel, ExportScripts, GridControl,
    JointSliders, ModelInfo, ModelPicker, ParameterSliders, Plots, Results, Scene, SymbolicView,
    TimeControl, Workbench, WorkspaceView,
};
use crate::exercise::address::read;
use crate::kinematics::{Jet, Kinematics, NotFiniteError, TimeGrid};
use crate::model::load_builtin;
use crate::plot::{FigureSet, Instant, Sampled};
use crate::scene::{parameter_values, parse_grid, with_parameters, Pose};
use crate::workbench::{Disclosure, HostMessage, TypedStep};

/// The model shown when the page opens: the paper's R-R manipulator.
pub const DEFAULT_MODEL: &str = "rr-paper";
/// The "Model" select's value for the chain built in the editor.
pub const OWN_CHAIN: &str = "(own)";

/// The page. Its state is where the chain comes from ([`Source`]: a model, the student's
/// own chain, an exercise) and the text typed for the time; every number on it comes from
/// [`Chain::evaluate`](crate::kinematics::Chain::evaluate).
#[component]
pub fn App() -> impl IntoView {
    let location = window().location();
    let (address, address_errors) = read(
        &location.search().unwrap_or_default(),
        &location.hash().unwrap_or_default(),
    );
    let embedded = address.embed;
    // The student whose variant an exercise with `[variants]` shows (src/ui/student.rs).
    let link_student = address.student.clone();
    // SCORM: inside an LMS (`?lms=scorm12`, `scorm2004`) the page also reports there and
    // keeps the work there (src/ui/lms.rs). Before the exercise opens.
    let scorm = super::lms::connect(&location.search().unwrap_or_default());
    let language = RwSignal::new(address.language.unwrap_or_else(remembered_language));
    Effect::new(move |_| remember_language(language.get()));
    provide_context::<Signal<crate::i18n::Language>>(language.into());
    let i18n = I18n::get();
    Effect::new(move |_| set_document_language(language.get()));
    let exercise_error: RwSignal<Option<OpenError>> =
        RwSignal::new((!address_errors.is_empty()).then_some(OpenError::Address(address_errors)));

    // The page opens where the student left it: on their own chain if they were on it
    // (and no exercise is asked for), else on the default model.
    let restored = (!embedded && address.exercise.is_none())
        .then(restore_own_chain)
        .flatten();
    let source = RwSignal::new(match &restored {
        Some(chain) => Source::Own(Box::new(chain.clone())),
        None => Source::Model(
            (!embedded && address.exercise.is_none())
                .then(super::model_picker::remembered_model)
                .flatten()
                .unwrap_or_else(|| DEFAULT_MODEL.to_string()),
        ),
    });
    // The last chain built in the editor, to go back to.
    let own = RwSignal::new(restored);
    if !embedded {
        Effect::new(move |_| {
            source.with(|s| match s {
                Source::Own(chain) => remember_own_chain(Some(chain)),
                Source::Model(name) => {
                    remember_own_chain(None);
                    super::model_picker::remember_model(name);
                }
                Source::Exercise(_) => remember_own_chain(None),
            });
        });
    }
    let chain = Memo::new(move |_| {
        source.with(|s| match s {
            Source::Model(name) => load_builtin(name),
            Source::Own(chain) => Ok((**chain).clone()),
            Source::Exercise(ex) => Ok(ex.file.chain().clone()),
        })
    });
    let open_exercise = Memo::new(move |_| {
        source.with(|s| match s {
            Source::Exercise(ex) => Some(ex.clone()),
            _ => None,
        })
    });
    let model = Signal::derive(move || {
        source.with(|s| match s {
            Source::Model(name) => name.clone(),
            Source::Own(_) => OWN_CHAIN.to_string(),
            Source::Exercise(ex) => ex.file.chain().spec().name.clone(),
        })
    });
    // The parameters set by hand (SI units), and the chain drawn with them: the 3D view,
    // the figures and the numbers follow it; the workbench keeps the source's chain.
    let parameters = RwSignal::new(
        chain.with_untracked(|c| c.as_ref().map(parameter_values).unwrap_or_default()),
    );
    let drawn = Memo::new(move |_| {
        chain.with(|c| {
            c.as_ref().ok().map(|c| {
                parameters.with(|v| {
                    let own = c.spec().parameters.iter().map(|p| p.value);
                    if v.len() != c.spec().parameters.len() || v.iter().copied().eq(own) {
                        c.clone()
                    } else {
                        with_parameters(c, v).unwrap_or_else(|_| c.clone())
                    }
                })
            })
        })
    });
    // The model's own grid, and the one typed into the t0, dt, t1 fields (the last valid
    // one while the typed texts are not a grid).
    let model_bounds =
        Memo::new(move |_| chain.with(|c| c.as_ref().ok().map(|c| c.grid().bounds())));
    let grid_texts: [RwSignal<String>; 3] = std::array::from_fn(|k| {
        let b = model_bounds.get_untracked().unwrap_or((0.0, 0.01, 10.0));
        RwSignal::new(shortest([b.0, b.1, b.2][k]))
    });
    let grid_input = Memo::new(move |_| {
        let [a, d, b] = grid_texts.map(|t| t.get());
        parse_grid(&a, &d, &b)
    });
    let grid: Memo<Option<TimeGrid>> = Memo::new(move |previous: Option<&Option<TimeGrid>>| {
        let fallback = || chain.with(|c| c.as_ref().ok().map(|c| c.grid()));
        match grid_input.get() {
            Ok(g) => Some(g),
            Err(_) => previous.copied().flatten().or_else(fallback),
        }
    });
    let bounds = Memo::new(move |_| grid.get().map(|g| g.bounds()));

    let start = bounds.get_untracked().map_or(0.0, |(t0, _, _)| t0);
    let t_text = RwSignal::new(shortest(start));
    let t_input: Memo<Result<f64, TimeError>> = Memo::new(move |_| {
        let text = t_text.get();
        match bounds.get() {
            Some(b) => parse_time(&text, b),
            None => Err(TimeError::Empty),
        }
    });
    // The time shown: the typed one when it is valid, otherwise the last valid one (kept
    // inside the grid), so the results never disappear while the student types.
    let t = Memo::new(move |previous: Option<&f64>| {
        let b = bounds.get();
        match t_input.get() {
            Ok(t) => t,
            Err(_) => {
                let fallback = previous.copied().unwrap_or(start);
                b.map_or(fallback, |(t0, _, t1)| fallback.clamp(t0, t1))
            }
        }
    });
    // Joint values set by hand (`None`: the motion laws), the chain then held still.
    let manual: RwSignal<Option<Vec<f64>>> = RwSignal::new(None);
    let kinematics: Memo<Option<Result<Kinematics, NotFiniteError>>> = Memo::new(move |_| {
        let t = t.get();
        manual.with(|m| {
            drawn.with(|c| {
                c.as_ref().map(|c| match m {
                    Some(q) => {
                        c.evaluate_with_joints(t, q.iter().map(|&q| Jet::constant(q)).collect())
                    }
                    None => c.evaluate(t),
                })
            })
        })
    });

    // The trajectory on the model's grid, for the figures: sampled into the same buffers
    // each time the model changes, and only then (the time moves the markers only).
    let sampled = Memo::new_owning(move |old: Option<Sampled>| {
        let mut s = old.unwrap_or_default();
        drawn.with(|c| match (c, grid.get()) {
            (Some(c), Some(g)) => s.resample_on(c, &g),
            _ => s.clear(),
        });
        (s, true)
    });
    let at = Signal::derive(move || {
        if manual.with(Option::is_some) {
            return None;
        }
        kinematics.with(|k| match k {
            Some(Ok(k)) => Some(Instant {
                t: k.t,
                point: k.end,
            }),
            _ => None,
        })
    });
    let pose = Signal::derive(move || {
        kinematics.with(|k| match k {
            Some(Ok(k)) => Some(Pose::from_kinematics(k)),
            _ => None,
        })
    });
    // A memo: the clone is made once per change of time or joints, not per reader.
    let now = Memo::new(move |_| {
        kinematics.with(|k| match k {
            Some(Ok(k)) => Some(k.clone()),
            _ => None,
        })
    });
    // The step the student is on and what they typed there (the workbench keeps it up to
    // date), drawn in the view beside the truth unless the student hides it.
    let typed = RwSignal::new(None::<TypedStep>);
    let show_answer = RwSignal::new(true);
    let shorthand = Signal::derive(move || {
        open_exercise.with(|e| e.as_ref().is_some_and(|e| e.file.shorthand()))
    });
    let drawn_answer = super::scene::DrawnAnswerView::new(
        typed,
        show_answer,
        drawn.into(),
        grid.into(),
        now.into(),
        shorthand,
    );
    let default_figures =
        move || chain.with_untracked(|c| c.as_ref().map(FigureSet::defaults).unwrap_or_default());
    let figures = RwSignal::new(default_figures());
    let playing = RwSignal::new(false);
    // Playing follows the motion laws again.
    Effect::new(move |_| {
        if playing.get() && manual.with_untracked(Option::is_some) {
            manual.set(None);
        }
    });

    let show = move |next: Source| {
        playing.set(false);
        manual.set(None);
        source.set(next);
        parameters
            .set(chain.with_untracked(|c| c.as_ref().map(parameter_values).unwrap_or_default()));
        figures.set(default_figures());
        if let Some((t0, dt, t1)) = model_bounds.get_untracked() {
            for (text, v) in grid_texts.into_iter().zip([t0, dt, t1]) {
                text.set(shortest(v));
            }
        }
        if let Some(b) = bounds.get_untracked() {
            if let Some(text) = clamp_text(&t_text.get_untracked(), b) {
                t_text.set(text);
            }
        }
    };
    let on_select = Callback::new(move |name: String| {
        if name == OWN_CHAIN {
            if let Some(chain) = own.get_untracked() {
                show(Source::Own(Box::new(chain)));
            }
        } else {
            show(Source::Model(name));
        }
    });
    let link = link_student.clone();
    let on_open = Callback::new(move |ex: Option<Arc<OpenExercise>>| {
        exercise_error.set(None);
        match ex {
            Some(ex) => show(Source::Exercise(super::student::resolve(
                ex,
                link.as_deref(),
            ))),
            None => {
                let name = chain.with_untracked(|c| {
                    c.as_ref()
                        .ok()
                        .map(|c| c.spec().name.clone())
                        .filter(|n| load_builtin(n).is_ok())
                });
                show(Source::Model(
                    name.unwrap_or_else(|| DEFAULT_MODEL.to_string()),
                ));
            }
        }
    });
    let on_exercise_error = Callback::new(move |e: OpenError| exercise_error.set(Some(e)));
    // While the exercise the address names is being fetched, the host hears nothing.
    let pending = RwSignal::new(address.exercise.is_some());
    if let Some(reference) = address.exercise {
        open_reference(
            reference,
            move |ex| {
                pending.set(false);
                let ex = super::student::resolve(Arc::new(ex), link_student.as_deref());
                if !ex.needs_student() {
                    super::lms::restore(&ex.key); // SCORM: the LMS's copy of the work first
                }
                on_open.run(Some(ex));
            },
            move |e| {
                pending.set(false);
                exercise_error.set(Some(e));
            },
        );
    }
    let on_use = Callback::new(move |chain: crate::kinematics::Chain| {
        own.set(Some(chain.clone()));
        show(Source::Own(Box::new(chain)));
    });
    // The picker names the student's chain by its title, else by its name.
    let own_title = Signal::derive(move || {
        own.with(|c| {
            c.as_ref().map(|c| {
                let spec = c.spec();
                if spec.title.trim().is_empty() {
                    spec.name.clone()
                } else {
                    spec.title.clone()
                }
            })
        })
    });
    let on_event = (embedded || scorm).then(|| {
        Callback::new(move |m: HostMessage| {
            if embedded {
                embed::post(&m);
            }
            super::lms::report(&m); // SCORM
        })
    });
    if embedded {
        embed::report_height();
    }

    // A time outside a newly typed grid moves to its nearest end.
    Effect::new(move |_| {
        if let Some(b) = bounds.get() {
            if let Some(text) = clamp_text(&t_text.get_untracked(), b) {
                t_text.set(text);
            }
        }
    });
    let bounds_or_model = Signal::derive(move || {
        bounds
            .get()
            .or_else(|| model_bounds.get())
            .unwrap_or((0.0, 0.01, 10.0))
    });

    // What the page may show of the steps' solutions: the workbench keeps it up to date
    // (an exercise that forbids revealing hides its steps until each is answered).
    let disclosure = RwSignal::new(Disclosure::everything());
    let hides = Signal::derive(move || disclosure.with(Disclosure::hides_anything));
    let r_1m_shown = Signal::derive(move || disclosure.with(|d| d.may_show("r_1M")));
    // The panel shown beside the view (the workbench first), and whether the view is
    // open on a narrow screen.
    let panel = RwSignal::new(Panel::Work);
    let view_open = RwSignal::new(true);
    // An embedded page shows the statement, the workbench and the view, and the parts its
    // host adds (`&show=numbers,symbolic,…`).
    let parts = if embedded {
        embed::EmbedParts::from_query(&location.search().unwrap_or_default())
    } else {
        embed::EmbedParts::all()
    };
    let panels: Vec<Panel> = [
        (Panel::Work, true),
        (Panel::Chain, parts.numbers),
        (Panel::Symbolic, parts.symbolic),
        (Panel::Workspace, parts.workspace),
        (Panel::Editor, !embedded),
        (Panel::Exports, parts.scripts),
    ]
    .into_iter()
    .filter_map(|(p, shown)| shown.then_some(p))
    .collect();
    let has = |p: Panel| panels.contains(&p);
    let tabs =
        (panels.len() > 1).then(|| view! { <PanelTabs panels=panels.clone() selected=panel/> });
    // Each part is made again when the chain changes (as the time control and the grid
    // fields, which start from the chain's grid); the pickers and the tabs stay (and keep
    // their focus).
    let shown_chain = move || chain.get().ok();
    let asking_link = address.student.clone();
    let work = move || {
        match (chain.get(), open_exercise.get()) {
        (Ok(_), Some(ex)) if ex.needs_student() => view! {
            <super::student::StudentPrompt exercise=ex link=asking_link.clone() on_open=on_open disclosure=Some(disclosure)/>
        }
        .into_any(),
        (Ok(chain), exercise) => {
            if let Some(on_event) = on_event.filter(|_| !pending.get()) {
                on_event.run(ready_message(&chain, exercise.as_deref()));
            }
            // The student's own chain keeps its work apart from a model of the same name.
            let work_key = source.with_untracked(|s| match s {
                Source::Own(c) => Some(format!("own:{}", c.spec().name)),
                _ => None,
            });
            let whose = exercise
                .clone()
                .map(|ex| view! { <super::student::StudentLine exercise=ex on_open=on_open/> });
            view! {
                {whose}
                <Workbench
                    chain=chain
                    exercise=exercise
                    work_key=work_key
                    on_event=on_event
                    now=Some(now.into())
                    disclosure=Some(disclosure)
                    typed=Some(typed)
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
    };
    // Parameter sliders where the answers are symbolic: not in an exercise that asks
    // numbers (its answer key is the file's values) or gives each student their own.
    let sliders_allowed = move || {
        open_exercise.with_untracked(|ex| {
            ex.as_ref().is_none_or(|ex| {
                ex.file.numeric_steps().is_empty() && ex.file.variants().is_empty()
            })
        })
    };
    let scene = move || {
        shown_chain().map(|chain| {
            view! {
                <TimeControl bounds=bounds_or_model text=t_text status=t_input t=t playing=playing/>
                <Scene chain=chain.clone() sampled=sampled pose=pose t=t answer=drawn_answer/>
                <Plots chain=chain.clone() sampled=sampled at=at figures=figures picker=parts.figures student=drawn_answer.curve withheld=Signal::from(disclosure)/>
                {parts.joints.then(|| view! { <JointSliders chain=chain.clone() t=t manual=manual playing=playing/> })}
                {(parts.joints && sliders_allowed()).then(|| view! { <ParameterSliders chain=chain values=parameters/> })}
            }
        })
    };
    let chain_panel = move || {
        shown_chain().map(|chain| {
            view! {
                <ModelInfo spec=chain.spec().clone() description_shown=Signal::derive(move || !hides.get())/>
                <CompanionNote model=chain.spec().name.clone() t=t on_select=on_select lesson_shown=r_1m_shown numbers_shown=Signal::derive(move || disclosure.with(|d| d.numbers_withheld("r_1M").is_none()))/>
                <ChainOperations chain=chain.clone()/>
                <Results chain=chain t=t kinematics=kinematics withheld=Signal::from(disclosure)/>
                <GridControl texts=grid_texts status=grid_input grid=grid defaults=model_bounds/>
            }
        })
    };
    let symbolic =
        move || shown_chain().map(|chain| view! { <SymbolicView chain=chain shown=disclosure/> });
    let workspace = move || shown_chain().map(|chain| view! { <WorkspaceView chain=chain/> });
    let editor =
        move || shown_chain().map(|chain| view! { <ChainEditor start=chain on_use=on_use/> });
    let exports =
        move || shown_chain().map(|chain| view! { <ExportScripts chain=chain withheld=hides/> });

    let header = (!embedded).then(|| {
        view! {
            <header>
                <h1>"Chainlab"</h1>
                <p class="subtitle">{tr("page.subtitle")}</p>
                <LanguageSwitch language=language/>
            </header>
        }
    });
    view! {
        {header}
        <main class="app" class:embedded=embedded>
            <div class="app-work">
                {embedded.then(|| view! {
                    <div class="embed-language">
                        <LanguageSwitch language=language/>
                    </div>
                })}
                {tabs}
                <PanelBox panel=Panel::Work selected=panel>
                    <super::lms::LmsStatus/>
                    {(!embedded).then(|| view! { <ModelPicker selected=model own=own_title on_select=on_select/> })}
                    <ExercisePanel
                        open=open_exercise
                        error=exercise_error
                        language=language
                        on_open=on_open
                        on_error=on_exercise_error
                    />
                    {work}
                </PanelBox>
                {has(Panel::Chain).then(|| view! {
                    <PanelBox panel=Panel::Chain selected=panel>
                        {chain_panel}
                    </PanelBox>
                })}
                {has(Panel::Symbolic).then(|| view! { <PanelBox panel=Panel::Symbolic selected=panel>{symbolic}</PanelBox> })}
                {has(Panel::Workspace).then(|| view! { <PanelBox panel=Panel::Workspace selected=panel>{workspace}</PanelBox> })}
                {has(Panel::Editor).then(|| view! { <PanelBox panel=Panel::Editor selected=panel>{editor}</PanelBox> })}
                {has(Panel::Exports).then(|| view! { <PanelBox panel=Panel::Exports selected=panel>{exports}</PanelBox> })}
            </div>
            <section class="app-view" aria-labelledby="view-heading">
                <h2 class="view-heading">
                    <button
                        type="button"
                        id="view-heading"
                        class="view-toggle"
                        data-testid="view-toggle"
                        aria-expanded=move || view_open.get().to_string()
                        aria-controls="view-body"
                        on:click=move |_| view_open.update(|o| *o = !*o)
                    >
                        {tr("layout.view.heading")}
                    </button>
                </h2>
                <div id="view-body" class="view-body" class:collapsed=move || !view_open.get()>
                    {scene}
                </div>
            </section>
        </main>
    }
}

/// Where the page keeps the student's own chain (as a chain file) while it is on it.
const OWN_CHAIN_KEY: &str = "chainlab.page.own-chain";

fn local_storage() -> Option<web_sys::Storage> {
    window().local_storage().ok().flatten()
}

/// The student's own chain, if the page was on it when last left.
fn restore_own_chain() -> Option<crate::kinematics::Chain> {
    let text = local_storage()?.get_item(OWN_CHAIN_KEY).ok().flatten()?;
    crate::model::load(&text).ok()
}

/// Keeps `chain` as the chain to reopen on (`None`: reopen on a model).
fn remember_own_chain(chain: Option<&crate::kinematics::Chain>) {
    let Some(store) = local_storage() else {
        return;
    };
    let text = chain.and_then(|c| crate::model::draft::Draft::from_chain(c).to_toml().ok());
    let _ = match text {
        Some(text) => store.set_item(OWN_CHAIN_KEY, &text),
        None => store.remove_item(OWN_CHAIN_KEY),
    };
}

/// The embed mode's first message for the chain and exercise shown.
fn ready_message(chain: &crate::kinematics::Chain, exercise: Option<&OpenExercise>) -> HostMessage {
    match exercise {
        Some(ex) => HostMessage::Ready {
            title: ex.file.title().to_string(),
            exercise: ex.key.clone(),
            steps: ex.file.asked().len(),
        },
        None => HostMessage::Ready {
            title: chain.spec().title.clone(),
            exercise: chain.spec().name.clone(),
            steps: crate::steps::steps(chain).len(),
        },
    }
}
