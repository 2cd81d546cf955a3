//! The time control: a slider and a text field for t, kept in sync, and the player that
//! moves t (play, pause, step a frame, speed, loop).

use leptos::prelude::*;

use super::checkbox::Checkbox;
use super::format::{fixed_in, shortest, shortest_in};
use super::language::{tr, I18n};
use super::time_input::TimeError;
use crate::i18n::UserMessage;
use crate::scene::playback::{self, SPEEDS};

/// The signals the animation loop reads and writes (all `Copy`).
#[derive(Clone, Copy)]
struct Player {
    bounds: Signal<(f64, f64, f64)>,
    text: RwSignal<String>,
    t: Signal<f64>,
    playing: RwSignal<bool>,
    speed: RwSignal<f64>,
    looping: RwSignal<bool>,
    /// Bumped at each start, so that an old loop still waiting for a frame ends.
    run: StoredValue<u32>,
}

fn now_ms() -> Option<f64> {
    window().performance().map(|p| p.now())
}

impl Player {
    fn play(self) {
        let Some(run) = self.run.try_update_value(|r| {
            *r = r.wrapping_add(1);
            *r
        }) else {
            return;
        };
        let bounds = self.bounds.get_untracked();
        let start = playback::start(self.t.get_untracked(), bounds);
        self.text.set(playback::time_text(start, bounds));
        self.playing.set(true);
        self.frame(run, start, now_ms());
    }

    fn pause(self) {
        let _ = self.playing.try_set(false);
    }

    fn step(self, frames: i32) {
        self.pause();
        let (Some(t), Some(speed), Some(bounds)) = (
            self.t.try_get_untracked(),
            self.speed.try_get_untracked(),
            self.bounds.try_get_untracked(),
        ) else {
            return;
        };
        let next = playback::step(t, frames, speed, bounds);
        self.text.set(playback::time_text(next, bounds));
    }

    /// One animation frame of run `run`; `exact` is the time before snapping to the grid
    /// (kept so that slow speeds are not rounded away), `last` the previous frame's clock.
    fn frame(self, run: u32, exact: f64, last: Option<f64>) {
        request_animation_frame(move || {
            // Everything may be gone (another model, the page unmounted): then stop.
            let (Some(true), Some(current)) =
                (self.playing.try_get_untracked(), self.run.try_get_value())
            else {
                return;
            };
            if current != run {
                return;
            }
            if document().hidden() {
                self.pause();
                return;
            }
            let (Some(shown), Some(speed), Some(looping), Some(bounds)) = (
                self.t.try_get_untracked(),
                self.speed.try_get_untracked(),
                self.looping.try_get_untracked(),
                self.bounds.try_get_untracked(),
            ) else {
                return;
            };
            // A time typed or slid while playing is taken over.
            let from = if (playback::snap(exact, bounds) - shown).abs() > 1e-9 {
                shown
            } else {
                exact
            };
            let now = now_ms();
            let elapsed = match (now, last) {
                (Some(a), Some(b)) => (a - b) / 1000.0,
                _ => 0.0,
            };
            let (next, going) = playback::advance(from, elapsed, speed, looping, bounds);
            self.text.set(playback::time_text(next, bounds));
            if going {
                self.frame(run, next, now);
            } else {
                self.pause();
            }
        });
    }
}

/// A range slider over the model's time grid and a field labelled "t [s]". Both write the
/// same text; the slider follows the field while the field holds a valid time. Text that
/// is not a valid time stays in the field, with a message beside it.
///
/// The player below writes the same text: "Play" moves t at the chosen speed (×0.1 to
/// ×10 real time) until the end of the grid, or round again with "Loop"; "Pause" stops it,
/// as does hiding the tab; the step buttons move one frame (1/30 s at the speed) back or
/// forward.
#[component]
pub fn TimeControl(
    /// The time grid as `(t0, dt, t1)`, in seconds (the model's, or the one typed).
    #[prop(into)]
    bounds: Signal<(f64, f64, f64)>,
    /// The text in the field: the one source of the time, written by both controls.
    text: RwSignal<String>,
    /// The text, read as a time in the grid, or why it is not one.
    #[prop(into)]
    status: Signal<Result<f64, TimeError>>,
    /// The time the results are shown for (the last valid one).
    #[prop(into)]
    t: Signal<f64>,
    /// Whether the player is playing (the joint sliders wait while it is).
    playing: RwSignal<bool>,
) -> impl IntoView {
    let player = Player {
        bounds,
        text,
        t,
        playing,
        speed: RwSignal::new(1.0),
        looping: RwSignal::new(false),
        run: StoredValue::new(0),
    };
    let i18n = I18n::get();
    // A hidden tab stops the player (requestAnimationFrame stops anyway; this makes it
    // show "Play" again rather than jump when the tab comes back).
    let hidden = window_event_listener_untyped("visibilitychange", move |_| {
        if document().hidden() {
            player.pause();
        }
    });
    on_cleanup(move || hidden.remove());
    let speeds = SPEEDS
        .into_iter()
        .map(|s| {
            view! {
                <option value=shortest(s) prop:selected=move || player.speed.get() == s>
                    {move || format!("×{}", shortest_in(s, i18n.language()))}
                </option>
            }
        })
        .collect_view();
    let on_speed = move |ev| {
        if let Ok(s) = event_target_value(&ev).parse::<f64>() {
            player.speed.set(s);
        }
    };
    let message = move || {
        status.with(|s| {
            s.as_ref()
                .err()
                .map(|e| e.message().render(i18n.cat()))
                .unwrap_or_default()
        })
    };
    let invalid = move || status.with(|s| if s.is_err() { "true" } else { "false" });
    view! {
        <section class="time-control">
            <h2>{tr("time.heading")}</h2>
            <p class="time-row">
                <label for="t-range" class="visually-hidden">{tr("time.slider")}</label>
                <input
                    id="t-range"
                    type="range"
                    min=move || shortest(bounds.get().0)
                    max=move || shortest(bounds.get().2)
                    step=move || shortest(bounds.get().1)
                    prop:value=move || shortest(t.get())
                    on:input=move |ev| text.set(event_target_value(&ev))
                />
                " "
                <label for="t">"t [s]"</label>
                " "
                <input
                    id="t"
                    type="text"
                    inputmode="decimal"
                    autocomplete="off"
                    spellcheck="false"
                    size="10"
                    aria-describedby="t-message"
                    aria-invalid=invalid
                    prop:value=move || text.get()
                    on:input=move |ev| text.set(event_target_value(&ev))
                />
                " "
                <span id="t-message" class="message" role="status" data-testid="t-message">
                    {message}
                </span>
            </p>
            <p class="player">
                <button
                    type="button"
                    data-testid="play"
                    aria-pressed=move || if playing.get() { "true" } else { "false" }
                    on:click=move |_| if playing.get_untracked() { player.pause() } else { player.play() }
                >
                    {move || if playing.get() { i18n.cat().text("time.pause.label") } else { i18n.cat().text("time.play.label") }}
                </button>
                " "
                <button type="button" data-testid="step-back" title=tr("time.step_back.title") on:click=move |_| player.step(-1)>
                    {tr("time.step_back.label")}
                </button>
                " "
                <button type="button" data-testid="step-forward" title=tr("time.step_forward.title") on:click=move |_| player.step(1)>
                    {tr("time.step_forward.label")}
                </button>
                " "
                <label for="speed">{tr("time.speed")}</label>
                " "
                <select id="speed" data-testid="speed" on:change=on_speed>
                    {speeds}
                </select>
                " "
                <Checkbox checked=player.looping testid="loop" {..} class="loop">
                    {tr("time.loop")}
                </Checkbox>
            </p>
            <p class="grid-note">
                {move || {
                    let (t0, dt, t1) = bounds.get();
                    let (t0, dt, t1) = (shortest(t0), shortest(dt), shortest(t1));
                    let args = [("t0", t0.as_str()), ("dt", &dt), ("t1", &t1)];
                    i18n.cat().fill("time.grid_note", &args)
                }}
                <output data-testid="t-shown">{move || fixed_in(t.get(), i18n.language())}</output>
                {tr("time.grid_note_end")}
            </p>
        </section>
    }
}
