//! Whose variant the page shows, for an exercise with `[variants]` (issue 12): the LMS's
//! learner id (SCORM), else the address's `?student=`, else the id the student typed
//! once on the page, which the browser remembers. Without one the page asks before the
//! work starts, so nobody works on numbers that are not theirs.

use std::collections::BTreeMap;
use std::sync::Arc;

use leptos::prelude::*;

use super::language::{tr, I18n};
use super::source::{OpenExercise, Student, StudentFrom};
use crate::i18n::{msg, UserMessage};
use crate::workbench::feedback::sentence;
use crate::workbench::{Disclosure, Exercise};

/// Where the browser keeps the id the student typed.
const STUDENT_KEY: &str = "chainlab.student";

fn storage() -> Option<web_sys::Storage> {
    window().local_storage().ok().flatten()
}

/// The id the student typed before on this browser.
fn remembered() -> Option<String> {
    storage()?
        .get_item(STUDENT_KEY)
        .ok()
        .flatten()
        .filter(|id| !id.trim().is_empty())
}

fn remember(id: Option<&str>) {
    if let Some(store) = storage() {
        let _ = match id {
            Some(id) => store.set_item(STUDENT_KEY, id),
            None => store.remove_item(STUDENT_KEY),
        };
    }
}

/// The student the page knows without asking: the LMS's, the link's, or the one typed
/// before, in that order.
#[must_use]
pub fn known(link: Option<&str>) -> Option<Student> {
    if let Some(learner) = super::lms::learner().filter(|l| !l.id.trim().is_empty()) {
        return Some(Student {
            id: learner.id,
            from: StudentFrom::Lms,
        });
    }
    if let Some(id) = link {
        return Some(Student {
            id: id.to_string(),
            from: StudentFrom::Link,
        });
    }
    remembered().map(|id| Student {
        id,
        from: StudentFrom::Typed,
    })
}

/// `exercise` as the page opens it: the known student's variant when it varies (else
/// as it is: the page then asks, [`StudentPrompt`]).
#[must_use]
pub fn resolve(exercise: Arc<OpenExercise>, link: Option<&str>) -> Arc<OpenExercise> {
    if !exercise.needs_student() {
        return exercise;
    }
    match known(link).map(|s| exercise.for_student(s)) {
        Some(Ok(variant)) => Arc::new(variant),
        _ => exercise,
    }
}

/// The question for the student's id, in place of the workbench.
#[component]
pub fn StudentPrompt(
    /// The exercise, as written.
    exercise: Arc<OpenExercise>,
    /// The address's `?student=`, if any.
    link: Option<String>,
    /// Called with the student's variant.
    on_open: Callback<Option<Arc<OpenExercise>>>,
    /// What the rest of the page may show: while the page asks, as little as the
    /// exercise's workbench will let it (no solution of an asked step, no numbers of a
    /// numeric step).
    #[prop(default = None)]
    disclosure: Option<RwSignal<Disclosure>>,
) -> impl IntoView {
    let i18n = I18n::get();
    if let (Some(out), Ok(ex)) = (disclosure, Exercise::from_file_deferred(&exercise.file)) {
        let none = BTreeMap::new();
        out.set(Disclosure::of(&ex, &BTreeMap::new()).with_numbers(&ex, &none));
    }
    let text = RwSignal::new(String::new());
    // A known id that cannot be used (its values make the chain invalid) is said.
    let error = RwSignal::new(known(link.as_deref()).and_then(|s| exercise.for_student(s).err()));
    let submit = move |ev: leptos::ev::SubmitEvent| {
        ev.prevent_default();
        let id = text.get_untracked().trim().to_string();
        let student = Student {
            id: id.clone(),
            from: StudentFrom::Typed,
        };
        match exercise.for_student(student) {
            Ok(variant) => {
                remember(Some(&id));
                super::lms::restore(&variant.key);
                on_open.run(Some(Arc::new(variant)));
            }
            Err(e) => error.set(Some(e)),
        }
    };
    view! {
        <form class="student-ask" data-testid="student-ask" on:submit=submit>
            <p>{tr("variants.student.ask")}</p>
            <p>
                <label for="student-id">{tr("variants.student.label")}</label>
                " "
                <input
                    id="student-id"
                    type="text"
                    data-testid="student-id"
                    autocomplete="off"
                    spellcheck="false"
                    maxlength=crate::exercise::variant::MAX_STUDENT_CHARS
                    prop:value=move || text.get()
                    on:input=move |ev| text.set(event_target_value(&ev))
                />
                " "
                <button type="submit" class="primary" data-testid="student-use">
                    {tr("variants.student.use")}
                </button>
            </p>
            {move || error.get().map(|e| view! {
                <p class="error" role="alert" data-testid="student-error">
                    {move || sentence(&e.message().render(i18n.cat()))}
                </p>
            })}
        </form>
    }
}

/// Whose numbers these are, above the workbench; "Another student" for an id typed on
/// this browser (one shared by two students).
#[component]
pub fn StudentLine(
    /// The exercise open: a student's variant, or one the same for everyone.
    exercise: Arc<OpenExercise>,
    /// Called with the exercise as written, to ask again.
    on_open: Callback<Option<Arc<OpenExercise>>>,
) -> impl IntoView {
    let Some(student) = exercise.student.clone() else {
        return ().into_any();
    };
    let i18n = I18n::get();
    let id = student.id.clone();
    let from = student.from;
    let words = move || {
        let m = match from {
            StudentFrom::Lms => msg("variants.student.from_lms"),
            StudentFrom::Link => msg("variants.student.from_link"),
            StudentFrom::Typed => msg("variants.student.yours"),
        };
        m.with("id", id.clone()).render(i18n.cat())
    };
    let change = (student.from == StudentFrom::Typed).then(|| {
        view! {
            " "
            <button
                type="button"
                data-testid="student-change"
                on:click=move |_| {
                    remember(None);
                    on_open.run(Some(Arc::new(exercise.as_written())));
                }
            >
                {tr("variants.student.change")}
            </button>
        }
    });
    view! {
        <p class="student-line" data-testid="student-line" data-student=student.id.clone()>
            {words}
            {change}
        </p>
    }
    .into_any()
}
