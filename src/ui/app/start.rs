//! The page's start in steps: the first screen (the workbench, its first cell taking
//! input) is built at once; what can wait (the 3D view, the figures, the sliders, the
//! panels behind their tabs) is built after the browser has painted it, one step per
//! task, so that a key pressed meanwhile is handled between two steps (nothing typed is
//! lost: the workbench is not built again). `main.app` is `aria-busy` until the last step.

use std::cell::Cell;
use std::rc::Rc;
use std::time::Duration;

use leptos::prelude::*;

/// What a step builds, in the order the steps run (then in the order they were asked).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Step {
    /// The workbench's exercise multiplied out (its checks and solutions).
    Exercise,
    /// The time control and the 3D view.
    View,
    /// The figures.
    Figures,
    /// The joint and parameter sliders.
    Sliders,
    /// A panel behind its tab, or a part behind a closed disclosure.
    Panel,
}

type Queued = Vec<(Step, Box<dyn FnOnce()>)>;
/// A call to make once, from whichever of two callbacks comes first.
type Once = Rc<Cell<Option<Box<dyn FnOnce()>>>>;

/// The steps still to run (a handle: `Copy`), given to the page's parts as a context.
#[derive(Clone, Copy)]
pub struct Start {
    queue: StoredValue<Queued, LocalStorage>,
    /// Whether the steps have been set going (after the first paint).
    going: StoredValue<bool>,
    /// Whether steps are left (`aria-busy` of `main.app`).
    busy: RwSignal<bool>,
}

impl Start {
    /// A start, busy until the steps asked for while the first screen is built have run
    /// after it is painted (at once then, if none was asked for).
    pub fn new() -> Self {
        let start = Self {
            queue: StoredValue::new_local(Vec::new()),
            going: StoredValue::new(true),
            busy: RwSignal::new(true),
        };
        after_paint(move || start.run_next());
        start
    }

    /// Calls `f` once, when the page is built: the steps have run.
    pub fn when_built(self, f: impl FnOnce() + 'static) {
        let f = StoredValue::new_local(Some(f));
        Effect::new(move |_| {
            if self.busy.get() {
                return;
            }
            if let Some(f) = f.try_update_value(Option::take).flatten() {
                f();
            }
        });
    }

    /// The page's start, if the part is in [`App`](super::App) (a part mounted alone, in
    /// the tests, has none).
    pub fn get() -> Option<Self> {
        use_context::<Self>()
    }

    /// Runs `step` later: after the first screen is painted, in a task of its own.
    pub fn later(self, which: Step, step: impl FnOnce() + 'static) {
        let queued = self.queue.try_update_value(|q| {
            let at = q.partition_point(|(s, _)| *s <= which);
            q.insert(at, (which, Box::new(step)));
        });
        if queued.is_some() && self.going.try_get_value() == Some(false) {
            self.going.set_value(true);
            self.busy.try_set(true);
            after_paint(move || self.run_next());
        }
    }

    /// Whether steps are left (tracked).
    pub fn busy(self) -> Signal<bool> {
        self.busy.into()
    }

    fn run_next(self) {
        // `try_`: the page may be gone by then (a test unmounts it).
        let Some(next) = self
            .queue
            .try_update_value(|q| (!q.is_empty()).then(|| q.remove(0)))
            .flatten()
        else {
            self.going.try_update_value(|g| *g = false);
            self.busy.try_set(false);
            return;
        };
        (next.1)();
        set_timeout(move || self.run_next(), Duration::ZERO);
    }
}

/// `f`, as a pointer the optimisers cannot see through: for code that a closure of the
/// first screen calls only later (a step's part). wasm-opt inlines a function that has
/// one caller whatever its size (`#[inline(never)]` is only LLVM's), and V8 compiles a
/// wasm function whole at its first call, so the part's code would be compiled with the
/// closure, before the first input.
pub fn out_of_line<F: Copy>(f: F) -> F {
    std::hint::black_box(f)
}

/// Calls `f` once the browser has painted the frame with what is in the document now
/// (an animation frame, then a task), or after 100 ms where no frame comes (a hidden
/// tab, a frame out of view in its host page).
fn after_paint(f: impl FnOnce() + 'static) {
    let once: Once = Rc::new(Cell::new(Some(Box::new(f))));
    let run = |once: Once| {
        if let Some(f) = once.take() {
            f();
        }
    };
    let again = Rc::clone(&once);
    request_animation_frame(move || set_timeout(move || run(again), Duration::ZERO));
    set_timeout(move || run(once), Duration::from_millis(100));
}
