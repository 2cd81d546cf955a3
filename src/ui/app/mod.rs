//! The whole page: the address it was opened with, its model ([`Page`], `model.rs`) and
//! side effects (`effects.rs`, `storage.rs`), and its two columns: the workbench and the
//! other panels in tabs (`work_column.rs`), the 3D view with the player and the
//! trajectory (`view_column.rs`), built after the first screen (`start.rs`). What the
//! state does is decided by the pure [`PageState`](super::page::PageState).

mod effects;
mod model;
mod start;
mod storage;
mod view_column;
mod work_column;

use std::sync::Arc;

use leptos::prelude::*;

use super::embed;
use super::language::{
    remember_language, remembered_language, set_document_language, shown_language, tr, I18n,
    LanguageSwitch,
};
use super::page::{EmbedParts, Opening, Panel};
pub use super::page::{DEFAULT_MODEL, OWN_CHAIN};
use super::source::{open_reference, OpenError, OpenExercise};
use crate::exercise::address::read;
use crate::model::Model;
use crate::workbench::HostMessage;
use model::Page;
pub(super) use start::{Start, Step};
use view_column::ViewColumn;
use work_column::WorkColumn;

/// What the page does when the student picks, opens or builds something (all `Copy`).
#[derive(Clone, Copy)]
struct Actions {
    /// A model picked in the "Model" select.
    select: Callback<String>,
    /// An exercise opened (`None`: left).
    open: Callback<Option<Arc<OpenExercise>>>,
    /// A shipped exercise that cannot be read.
    exercise_error: Callback<OpenError>,
    /// The editor's "Use this chain".
    use_chain: Callback<Model>,
    /// "Try again" for the address's exercise (`None`: the address names none).
    retry_exercise: Option<Callback<()>>,
    /// Where the workbench's messages go: the embedding host, the LMS (`None`: nowhere).
    on_event: Option<Callback<HostMessage>>,
}

/// How the page was opened (the address, read once).
#[derive(Clone)]
struct Opened {
    /// `?embed=1`: the compact page inside a course page.
    embedded: bool,
    /// The panels the page has, in the order of their tabs.
    panels: Vec<Panel>,
    /// The student the address names (`?student=`), for an exercise with `[variants]`.
    student: Option<String>,
}

/// The page. Its state is where the chain comes from ([`Source`](super::Source): a model,
/// the student's own chain, an exercise), the time and grid typed, the player and what is
/// set by hand; every number on it comes from
/// [`Chain::evaluate`](crate::kinematics::Chain::evaluate).
#[component]
pub fn App() -> impl IntoView {
    let location = window().location();
    let search = location.search().unwrap_or_default();
    let (address, address_errors) = read(&search, &location.hash().unwrap_or_default());
    let embedded = address.embed;
    // SCORM: inside an LMS (`?lms=scorm12`, `scorm2004`) the page also reports there and
    // keeps the work there (src/ui/lms.rs). Before the exercise opens.
    let scorm = super::lms::connect(&search);
    let language = RwSignal::new(address.language.unwrap_or_else(remembered_language));
    Effect::new(move |_| remember_language(language.get()));
    // What the page shows: the chosen language once its messages are fetched.
    provide_context::<Signal<crate::i18n::Language>>(shown_language(language));
    let shown = I18n::get();
    Effect::new(move |_| set_document_language(shown.language()));
    // The first screen now, the rest in steps after it.
    let start = Start::new();
    provide_context(start);
    // The service worker that keeps the build for offline use, once the page is built:
    // its install fetches every file of the build, which would compete with the first
    // screen.
    start.when_built(super::register_offline);

    let parts = if embedded {
        EmbedParts::from_query(&search)
    } else {
        EmbedParts::all()
    };
    let panels = Panel::shown(embedded, parts);
    // The page opens where the student left it (their own chain, the model and the panel
    // chosen), unless it is embedded or opened for an exercise (then on its workbench).
    let reopens = !embedded && address.exercise.is_none();
    // A chain link (`#c1.…`, "Share this chain") opens its chain in the editor and here.
    let hash = location.hash().unwrap_or_default();
    let chain_link = crate::exercise::author::is_chain_link(&hash);
    let opening = Opening::choose(
        reopens,
        || super::chain_editor::open_link(&hash).or_else(storage::restore_own_chain),
        super::model_picker::remembered_model,
    );
    let panel = if reopens && chain_link && panels.contains(&Panel::Editor) {
        Panel::Editor
    } else if reopens {
        Panel::opening(storage::remembered_panel().as_deref(), &panels)
    } else {
        Panel::Work
    };
    let error = (!address_errors.is_empty()).then_some(OpenError::Address(address_errors));
    let link = StoredValue::new(address.student.clone());
    // The exercise as the page opens it: the student's variant, the LMS's copy of the
    // work first (SCORM).
    let prepare = move |ex: OpenExercise| {
        let ex = link.with_value(|l| super::student::resolve(Arc::new(ex), l.as_deref()));
        if !ex.needs_student() {
            super::lms::restore(&ex.key);
        }
        ex
    };
    // The address's exercise: at once when it is at hand (a share link, or the file
    // src/main.rs fetched before the page mounted), so that the page is built on it and
    // reads no model it would leave; else when it is fetched.
    let arrived = RwSignal::new_local(None::<Result<OpenExercise, OpenError>>);
    let open_address = move |reference| {
        open_reference(
            reference,
            move |ex| arrived.set(Some(Ok(ex))),
            move |e| arrived.set(Some(Err(e))),
        );
    };
    let asked = address.exercise.clone();
    if let Some(reference) = address.exercise {
        open_address(reference);
    }
    let (exercise, pending, error) = match arrived.try_update_untracked(Option::take).flatten() {
        // Opening it clears what the address got wrong, as `page.open` does.
        Some(Ok(ex)) => (Some(prepare(ex)), false, None),
        Some(Err(e)) => (None, false, Some(e)),
        None => (None, asked.is_some(), error),
    };
    let page = Page::new(opening, exercise, pending, error, panel);
    // When the address's exercise or the page's reader could not be fetched, "Try again"
    // opens it anew.
    let retry_exercise = asked.clone().map(|reference| {
        let reference = StoredValue::new(reference);
        let shown = page.shown;
        Callback::new(move |()| {
            shown.exercise_error.set(None);
            shown.pending.set(true);
            open_address(reference.get_value());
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
    let actions = Actions {
        select: Callback::new(move |name| page.select(name)),
        open: Callback::new(move |ex| link.with_value(|l| page.open(ex, l.as_deref()))),
        exercise_error: Callback::new(move |e| page.shown.exercise_error.set(Some(e))),
        use_chain: Callback::new(move |chain| page.use_chain(chain)),
        retry_exercise,
        on_event,
    };

    if !embedded {
        effects::remember(page, reopens);
    }
    effects::keep_state(page);
    if let Some(on_event) = on_event {
        effects::announce(page, on_event);
    }
    if embedded {
        embed::report_height();
    }
    if asked.is_some() {
        let shown = page.shown;
        Effect::new(move |_| {
            match arrived
                .with(Option::is_some)
                .then(|| arrived.try_update_untracked(Option::take).flatten())
                .flatten()
            {
                Some(Ok(ex)) => {
                    shown.pending.set(false);
                    actions.open.run(Some(prepare(ex)));
                }
                Some(Err(e)) => {
                    shown.pending.set(false);
                    shown.exercise_error.set(Some(e));
                }
                None => {}
            }
        });
    }

    let opened = Opened {
        embedded,
        panels,
        student: address.student,
    };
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
        <main class="app" class:embedded=embedded aria-busy=move || start.busy().get().to_string()>
            <WorkColumn page=page actions=actions opened=opened language=language/>
            <ViewColumn page=page parts=parts/>
        </main>
    }
}
