//! The animated 3D view of the chain on a canvas: the base, each member as a link between
//! frame origins, each frame's x/y/z triad, the point M and the trace of its trajectory.
//! Drag to orbit, wheel or pinch to zoom, buttons for the standard views. The camera and
//! the projection are [`crate::scene`]; this file only draws.

use glam::{DMat4, DVec2, DVec3};
use leptos::html::Canvas;
use leptos::prelude::*;
use web_sys::CanvasRenderingContext2d;

use std::sync::Arc;

use super::canvas::{canvas_2d, ImageCanvas};
use super::checkbox::Checkbox;
use super::language::{tr, I18n};
use crate::check::Position;
use crate::i18n::UserMessage;
use crate::kinematics::{Chain, Kinematics, TimeGrid, Trajectory};
use crate::plot::{
    dedupe_pixels, nearest_sample, stroke_polyline, thin_by_distance, Sampled, StudentCurve, Vector,
};
use crate::scene::{declutter, AxisLabel, Bounds, Camera, Pose, Projection, StandardView};
use crate::steps::{Step, StepKind};
use crate::symbolic::Naming;
use crate::workbench::drawn::Scratch;
use crate::workbench::{curve_points, ghost_frame, DrawnAnswer, NotDrawn, TypedStep};

/// The canvas's size in pixels.
const WIDTH: u32 = 720;
const HEIGHT: u32 = 480;
/// How many instants of the grid the box the camera fits is taken from.
const BOUND_POSES: usize = 64;

const LINK: &str = "#1f4e79";
const TRACE: &str = "#ff7f0e";
const GRID: &str = "#e3e7ec";
const AXES: [&str; 3] = ["#d62728", "#2ca02c", "#1f5fd6"];
const POINT: &str = "#111111";
/// The student's answer: as the dashed curves of the figures (`plot::STUDENT`).
const STUDENT: &str = "#7b1fa2";

/// The student's answer drawn in the 3D view: the frame their matrix places, labelled
/// ("your T_13"), and the path their r_1M gives M.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SceneAnswer {
    /// The label and the frame (in the base frame) of a matrix answer.
    pub frame: Option<(String, DMat4)>,
    /// r_1M over the time grid (NaN: a gap).
    pub trace: Option<Arc<[DVec3]>>,
}

/// The student's answer as the view draws it, from the step they are on and what they
/// typed (all handles: `Copy`).
#[derive(Clone, Copy)]
pub struct DrawnAnswerView {
    /// Whether it is drawn (the student's toggle).
    pub show: RwSignal<bool>,
    /// The step and its entries compiled against the chain drawn (`None`: no step).
    compiled: Memo<Option<(Step, DrawnAnswer)>>,
    /// r_1M, v_1M or a_1M over the grid, for the figures.
    pub curve: Signal<Option<StudentCurve>>,
    /// The frame or path in the 3D view.
    scene: Signal<Option<SceneAnswer>>,
}

impl DrawnAnswerView {
    /// The view of `typed` (what the workbench holds) on `chain` (the chain drawn) over
    /// `grid`, at the instant of `now`; `shorthand`: whether `c1`, `s12` are read.
    #[must_use]
    pub fn new(
        typed: RwSignal<Option<TypedStep>>,
        show: RwSignal<bool>,
        chain: Signal<Option<Chain>>,
        grid: Signal<Option<TimeGrid>>,
        now: Signal<Option<Kinematics>>,
        shorthand: Signal<bool>,
    ) -> Self {
        let compiled = Memo::new(move |_| {
            let shorthand = shorthand.get();
            typed.with(|t| {
                let t = t.as_ref()?;
                chain.with(|c| {
                    let c = c.as_ref()?;
                    // The labels (q1) are read as well as the names (phi2): what the
                    // student means is drawn, whichever they wrote.
                    let naming = Naming::labels(c);
                    let answer = DrawnAnswer::compile(c, &t.texts, &naming, shorthand);
                    Some((t.step.clone(), answer))
                })
            })
        });
        let curve_memo = Memo::new(move |_| {
            compiled.with(|a| {
                let (step, answer) = a.as_ref()?;
                let vector = match step.kind {
                    StepKind::Position => Vector::Position,
                    StepKind::Velocity => Vector::Velocity,
                    StepKind::Acceleration => Vector::Acceleration,
                    _ => return None,
                };
                let grid = grid.get()?;
                chain.with(|c| {
                    let (points, _) = curve_points(&answer.sample_vector(c.as_ref()?, &grid));
                    points.iter().any(|p| p.is_finite()).then(|| StudentCurve {
                        vector,
                        points: Arc::from(points),
                    })
                })
            })
        });
        let curve = Signal::derive(move || if show.get() { curve_memo.get() } else { None });
        let i18n = I18n::get();
        let scene = Signal::derive(move || {
            if !show.get() {
                return None;
            }
            let frame = compiled.with(|a| {
                let (step, answer) = a.as_ref()?;
                now.with(|k| {
                    let k = k.as_ref()?;
                    let m = answer.matrix_in(k, &mut Scratch::default())?;
                    let label = i18n.cat().fill("view.answer.your", &[("step", &step.name)]);
                    Some((label, ghost_frame(step, m, k)?))
                })
            });
            let trace = curve_memo.with(|c| {
                c.as_ref()
                    .filter(|c| c.vector == Vector::Position)
                    .map(|c| c.points.clone())
            });
            (frame.is_some() || trace.is_some()).then_some(SceneAnswer { frame, trace })
        });
        Self {
            show,
            compiled,
            curve,
            scene,
        }
    }

    /// What is said about the answer drawn: why it is not (or not all) drawn, or `None`.
    fn note(self, cat: &'static crate::i18n::Catalogue) -> Option<String> {
        if !self.show.get() {
            return None;
        }
        self.compiled.with(|a| {
            let (step, answer) = a.as_ref()?;
            let (matrix, used) = match step.kind {
                StepKind::Transform(_) | StepKind::Partial(_) => (true, 16),
                StepKind::Position | StepKind::Velocity | StepKind::Acceleration => (false, 3),
                StepKind::Elementary { .. } => return None,
            };
            let name = step.name.as_str();
            if answer.is_blank(used) {
                return None;
            }
            let problem = answer.not_drawn(used).or_else(|| {
                let drawn = if matrix {
                    self.scene
                        .with(|s| s.as_ref().is_some_and(|s| s.frame.is_some()))
                } else {
                    self.curve.with(Option::is_some)
                };
                (!drawn).then_some(NotDrawn::NotANumber)
            })?;
            Some(match problem {
                NotDrawn::Unreadable(list) => {
                    let at = |i: usize| {
                        if matrix {
                            Position::Matrix(i / 4, i % 4)
                        } else {
                            Position::Vector(i)
                        }
                    };
                    let places: Vec<String> = list
                        .into_iter()
                        .map(|i| at(i).message().render(cat))
                        .collect();
                    cat.fill(
                        "view.answer.unreadable",
                        &[("step", name), ("places", &places.join("; "))],
                    )
                }
                NotDrawn::Incomplete => cat.fill("view.answer.incomplete", &[("step", name)]),
                NotDrawn::NotANumber => cat.fill("view.answer.not_a_number", &[("step", name)]),
            })
        })
    }
}

/// What is drawn where, written to the canvas's `data-scene` after each drawing.
#[derive(serde::Serialize)]
struct Drawn {
    view: [f64; 3],
    m: Option<[f64; 2]>,
    /// The axis labels drawn and where (their centres).
    labels: Vec<(String, [f64; 2])>,
    origins: Vec<[f64; 2]>,
    trace: usize,
    /// Where the origin of the student's frame is drawn.
    ghost: Option<[f64; 2]>,
    /// How many points of the student's r_1M are drawn.
    student_trace: usize,
}

/// The chain in 3D at the current pose, with its view controls.
#[component]
pub fn Scene(
    /// The chain shown (its members and its motion's box).
    chain: Chain,
    /// Its trajectory on its default grid (the trace of M).
    #[prop(into)]
    sampled: Signal<Sampled>,
    /// The pose drawn (`None` when it cannot be computed).
    #[prop(into)]
    pose: Signal<Option<Pose>>,
    /// The current time (the trace is darker up to it).
    #[prop(into)]
    t: Signal<f64>,
    /// The student's answer, drawn over the chain, with its toggle.
    #[prop(optional)]
    answer: Option<DrawnAnswerView>,
) -> impl IntoView {
    let scene_answer = answer.map(|a| a.scene);
    let bounds = sampled.with_untracked(|s| Bounds::of_motion(&chain, &s.trajectory, BOUND_POSES));
    let home = Camera::new(StandardView::Perspective, &bounds);
    let camera = RwSignal::new(home);
    let canvas = NodeRef::<Canvas>::new();
    let names: Vec<String> = (1..=chain.members()).map(|k| k.to_string()).collect();

    Effect::new(move |_| {
        let camera = camera.get();
        let pose = pose.get();
        let t = t.get();
        let Some((element, ctx)) = canvas_2d(canvas) else {
            return;
        };
        let projection = Projection::new(
            &camera,
            (f64::from(WIDTH), f64::from(HEIGHT)),
            bounds.radius(),
        );
        let mut drawn = sampled.with(|s| {
            draw(
                &ctx,
                &projection,
                &bounds,
                &s.trajectory,
                pose.as_ref(),
                t,
                &names,
            )
        });
        if let Some(answer) = scene_answer {
            answer.with(|a| {
                if let Some(a) = a {
                    draw_answer(&ctx, &projection, &bounds, a, &mut drawn);
                }
            });
        }
        let drawn = Drawn {
            view: [camera.yaw, camera.pitch, camera.zoom],
            ..drawn
        };
        if let Ok(json) = serde_json::to_string(&drawn) {
            let _ = element.set_attribute("data-scene", &json);
        }
    });

    // Pointers down on the canvas: one orbits, two pinch-zoom.
    let pointers = StoredValue::new(Vec::<(i32, f64, f64)>::new());
    let spread = |p: &[(i32, f64, f64)]| match p {
        [a, b, ..] => (a.1 - b.1).hypot(a.2 - b.2),
        _ => 0.0,
    };
    let on_down = move |ev: leptos::ev::PointerEvent| {
        if let Some(el) = canvas.get_untracked() {
            let _ = el.set_pointer_capture(ev.pointer_id());
        }
        let p = (
            ev.pointer_id(),
            f64::from(ev.client_x()),
            f64::from(ev.client_y()),
        );
        pointers.update_value(|list| {
            list.retain(|q| q.0 != p.0);
            list.push(p);
        });
    };
    let on_move = move |ev: leptos::ev::PointerEvent| {
        let (id, x, y) = (
            ev.pointer_id(),
            f64::from(ev.client_x()),
            f64::from(ev.client_y()),
        );
        let mut change = None;
        pointers.update_value(|list| {
            let before = spread(list);
            let Some(i) = list.iter().position(|q| q.0 == id) else {
                return;
            };
            let (dx, dy) = (x - list[i].1, y - list[i].2);
            list[i] = (id, x, y);
            change = Some(if list.len() == 1 {
                (dx, dy, 1.0)
            } else {
                let after = spread(list);
                (0.0, 0.0, if before > 0.0 { after / before } else { 1.0 })
            });
        });
        if let Some((dx, dy, factor)) = change {
            camera.update(|c| {
                c.orbit(dx, dy);
                c.zoom_by(factor);
            });
        }
    };
    let on_up = move |ev: leptos::ev::PointerEvent| {
        let id = ev.pointer_id();
        pointers.update_value(|list| list.retain(|q| q.0 != id));
    };
    let on_wheel = move |ev: leptos::ev::WheelEvent| {
        ev.prevent_default();
        let factor = (-ev.delta_y() * 0.0015).clamp(-1.0, 1.0).exp();
        camera.update(|c| c.zoom_by(factor));
    };
    let i18n = I18n::get();
    let views = StandardView::ALL
        .into_iter()
        .map(|v| {
            view! {
                <button
                    type="button"
                    data-testid=format!("view-{}", v.id())
                    on:click=move |_| camera.update(|c| c.set_view(v))
                >
                    {move || v.name_in(i18n.cat())}
                </button>
                " "
            }
        })
        .collect_view();
    view! {
        <section class="scene">
            <h2>{tr("figures.scene.heading")}</h2>
            <p class="scene-controls">
                {views}
                <button type="button" data-testid="view-reset" on:click=move |_| camera.set(home)>
                    {tr("figures.scene.reset")}
                </button>
                {answer.map(|a| view! {
                    <Checkbox checked=a.show testid="show-answer" {..} class="answer-toggle" title=tr("view.answer.show_title")>
                        {tr("view.answer.show")}
                    </Checkbox>
                    <span class="answer-note" data-testid="answer-note" role="status">
                        {move || a.note(i18n.cat())}
                    </span>
                })}
            </p>
            <ImageCanvas canvas=canvas testid="scene" size=(WIDTH, HEIGHT) label=tr("figures.scene.label") {..}
                id="scene"
                on:pointerdown=on_down
                on:pointermove=on_move
                on:pointerup=on_up
                on:pointercancel=on_up
                on:wheel=on_wheel
            />
            <p class="grid-note">
                {tr("figures.scene.help")}
                <span class="axis-x">{tr("figures.scene.x_red")}</span>", "<span class="axis-y">{tr("figures.scene.y_green")}</span>", "
                <span class="axis-z">{tr("figures.scene.z_blue")}</span>
                {tr("figures.scene.help_end")}
            </p>
        </section>
    }
}

fn line(ctx: &CanvasRenderingContext2d, a: DVec2, b: DVec2) {
    ctx.begin_path();
    ctx.move_to(a.x, a.y);
    ctx.line_to(b.x, b.y);
    ctx.stroke();
}

/// Strokes the path through `points` (in one call into the browser: the trace has
/// thousands of them).
fn polyline(ctx: &CanvasRenderingContext2d, points: &[DVec2]) {
    if points.len() < 2 {
        return;
    }
    let xy: Vec<f64> = points.iter().flat_map(|p| [p.x, p.y]).collect();
    stroke_polyline(ctx, &xy, &[]);
}

fn dot(ctx: &CanvasRenderingContext2d, at: DVec2, radius: f64, fill: &str, stroke: Option<&str>) {
    ctx.begin_path();
    let _ = ctx.arc(at.x, at.y, radius, 0.0, std::f64::consts::TAU);
    ctx.set_fill_style_str(fill);
    ctx.fill();
    if let Some(s) = stroke {
        ctx.set_stroke_style_str(s);
        ctx.set_line_width(1.5);
        ctx.stroke();
    }
}

/// The trace keeps points at least this many pixels apart: a 2 px line with round joins
/// through them looks the same as through every pixel (off the curve by under 0.1 px
/// where it bends round 5 px), and each vertex costs the browser a round join.
const TRACE_STEP: f64 = 2.0;

thread_local! {
    /// Whether the trace keeps every pixel it passes ([`trace_every_pixel`]).
    static EVERY_PIXEL: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// From now on the trace keeps a point in every pixel it passes, as before it kept them
/// [`TRACE_STEP`] apart (`false`: the page's way): for the bench page's "before".
pub fn trace_every_pixel(on: bool) {
    EVERY_PIXEL.with(|e| e.set(on));
}

/// The trace's points from sample `from` to `to` (exclusive), [`TRACE_STEP`] pixels apart
/// (the first and the last kept).
fn trace(projection: &Projection, trajectory: &Trajectory, from: usize, to: usize) -> Vec<DVec2> {
    let to = to.min(trajectory.r.len());
    let from = from.min(to);
    let point = |k| projection.project(trajectory.r[from + k]);
    let pixel = |p: &DVec2| {
        #[allow(clippy::cast_possible_truncation)] // ok: pixel coordinates
        p.is_finite()
            .then(|| (p.x.round() as i32, p.y.round() as i32))
    };
    if EVERY_PIXEL.with(std::cell::Cell::get) {
        dedupe_pixels(to - from, point, pixel)
    } else {
        thin_by_distance(to - from, point, pixel, TRACE_STEP)
    }
}

/// Draws the 3D view of a chain at `pose` onto `ctx` (a canvas of the scene's size) as
/// the page does, seen by `camera`: for the bench page, which times a frame.
pub fn draw_scene(
    ctx: &CanvasRenderingContext2d,
    camera: &Camera,
    bounds: &Bounds,
    trajectory: &Trajectory,
    pose: Option<&Pose>,
    t: f64,
    names: &[String],
) {
    let projection = Projection::new(
        camera,
        (f64::from(WIDTH), f64::from(HEIGHT)),
        bounds.radius(),
    );
    let _ = draw(ctx, &projection, bounds, trajectory, pose, t, names);
}

/// The scene canvas's size in pixels (width, height).
pub const SCENE_SIZE: (u32, u32) = (WIDTH, HEIGHT);

/// Draws the scene and says where M and the origins went.
fn draw(
    ctx: &CanvasRenderingContext2d,
    projection: &Projection,
    bounds: &Bounds,
    trajectory: &Trajectory,
    pose: Option<&Pose>,
    t: f64,
    names: &[String],
) -> Drawn {
    let (w, h) = (f64::from(WIDTH), f64::from(HEIGHT));
    ctx.set_fill_style_str("#ffffff");
    ctx.fill_rect(0.0, 0.0, w, h);
    ctx.set_line_cap("round");
    ctx.set_line_join("round");

    // The floor: a grid in the base's x-y plane.
    let step = bounds.grid_step();
    let lo = (bounds.min / step).floor() * step;
    let hi = (bounds.max / step).ceil() * step;
    ctx.set_stroke_style_str(GRID);
    ctx.set_line_width(1.0);
    let lines = |from: f64, to: f64| {
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // ok: ≤ 40 lines
        let n = (((to - from) / step).round().max(0.0) as usize).min(40);
        (0..=n).map(move |i| from + i as f64 * step)
    };
    for x in lines(lo.x, hi.x) {
        line(
            ctx,
            projection.project(DVec3::new(x, lo.y, 0.0)),
            projection.project(DVec3::new(x, hi.y, 0.0)),
        );
    }
    for y in lines(lo.y, hi.y) {
        line(
            ctx,
            projection.project(DVec3::new(lo.x, y, 0.0)),
            projection.project(DVec3::new(hi.x, y, 0.0)),
        );
    }

    // The trace of M: faint ahead of the current time, darker behind it.
    let now = nearest_sample(&trajectory.t, t).map_or(0, |k| k + 1);
    ctx.set_stroke_style_str(TRACE);
    ctx.set_global_alpha(0.35);
    ctx.set_line_width(1.5);
    let ahead = trace(
        projection,
        trajectory,
        now.saturating_sub(1),
        trajectory.len(),
    );
    polyline(ctx, &ahead);
    ctx.set_global_alpha(1.0);
    ctx.set_line_width(2.0);
    let behind = trace(projection, trajectory, 0, now);
    polyline(ctx, &behind);

    // The base: a ground symbol under O_1.
    let o1 = projection.project(DVec3::ZERO);
    ctx.set_fill_style_str("#5b6470");
    ctx.begin_path();
    ctx.move_to(o1.x, o1.y);
    ctx.line_to(o1.x - 14.0, o1.y + 18.0);
    ctx.line_to(o1.x + 14.0, o1.y + 18.0);
    ctx.close_path();
    ctx.fill();
    ctx.set_stroke_style_str("#5b6470");
    ctx.set_line_width(2.0);
    line(
        ctx,
        DVec2::new(o1.x - 20.0, o1.y + 19.0),
        DVec2::new(o1.x + 20.0, o1.y + 19.0),
    );

    let Some(pose) = pose else {
        return Drawn {
            view: [0.0; 3],
            m: None,
            labels: Vec::new(),
            origins: Vec::new(),
            trace: ahead.len() + behind.len(),
            ghost: None,
            student_trace: 0,
        };
    };
    // The links, then the joints at the origins.
    ctx.set_stroke_style_str(LINK);
    ctx.set_line_width(6.0);
    for (a, b) in pose.links() {
        line(ctx, projection.project(a), projection.project(b));
    }
    let origins: Vec<DVec2> = pose
        .frames
        .iter()
        .map(|f| projection.project(f.origin))
        .collect();
    for o in &origins {
        dot(ctx, *o, 5.0, "#ffffff", Some(LINK));
    }
    // Each frame's triad, labelled x_k, y_k, z_k: labels of frames on one origin merged
    // (z3,4), the others kept off each other and off M's.
    let length = 0.18 * bounds.radius();
    let m = projection.project(pose.point);
    let mut labels = Vec::new();
    for (k, f) in pose.frames.iter().enumerate() {
        let o = projection.project(f.origin);
        let name = names.get(k).cloned().unwrap_or_default();
        for (axis, (a, colour)) in f.axes.iter().zip(AXES).enumerate() {
            let tip = projection.project(f.origin + length * *a);
            ctx.set_stroke_style_str(colour);
            ctx.set_line_width(2.0);
            line(ctx, o, tip);
            let d = tip - o;
            let at = tip
                + if d.length() > 1e-6 {
                    d.normalize() * 9.0
                } else {
                    DVec2::new(6.0, -6.0)
                };
            labels.push(AxisLabel {
                axis,
                names: vec![name.clone()],
                at,
            });
        }
    }
    ctx.set_font("12px sans-serif");
    ctx.set_text_align("center");
    ctx.set_text_baseline("middle");
    let m_label = [m.x + 2.0, m.y - 18.0, m.x + 22.0, m.y - 2.0];
    let placed = declutter(labels, 7.0, 12.0, &[m_label]);
    for label in &placed {
        ctx.set_fill_style_str(AXES[label.axis.min(2)]);
        let _ = ctx.fill_text(&label.text(), label.at.x, label.at.y);
    }
    // The point M.
    dot(ctx, m, 5.5, POINT, None);
    ctx.set_fill_style_str(POINT);
    ctx.set_font("bold 13px sans-serif");
    let _ = ctx.fill_text("M", m.x + 12.0, m.y - 10.0);
    Drawn {
        view: [0.0; 3],
        labels: placed
            .iter()
            .map(|l| (l.text(), [l.at.x, l.at.y]))
            .collect(),
        m: Some([m.x, m.y]),
        origins: origins.iter().map(|o| [o.x, o.y]).collect(),
        trace: ahead.len() + behind.len(),
        ghost: None,
        student_trace: 0,
    }
}

/// Draws the student's answer over the scene: their r_1M as a dashed path, their frame
/// as a dashed triad ringed and labelled in the student's colour.
fn draw_answer(
    ctx: &CanvasRenderingContext2d,
    projection: &Projection,
    bounds: &Bounds,
    answer: &SceneAnswer,
    drawn: &mut Drawn,
) {
    let dash = js_sys::Array::of2(&7.0.into(), &5.0.into());
    let _ = ctx.set_line_dash(&dash);
    if let Some(points) = &answer.trace {
        ctx.set_stroke_style_str(STUDENT);
        ctx.set_line_width(2.0);
        let mut run: Vec<DVec2> = Vec::new();
        let mut count = 0;
        for p in points
            .iter()
            .map(|p| p.is_finite().then(|| projection.project(*p)))
        {
            match p {
                Some(p) if p.is_finite() => {
                    if run.last().is_none_or(|q| q.distance(p) >= 1.0) {
                        run.push(p);
                    }
                }
                _ => {
                    count += run.len();
                    polyline(ctx, &run);
                    run.clear();
                }
            }
        }
        count += run.len();
        polyline(ctx, &run);
        drawn.student_trace = count;
    }
    if let Some((label, m)) = &answer.frame {
        let origin = m.w_axis.truncate();
        let o = projection.project(origin);
        if o.is_finite() {
            let length = 0.18 * bounds.radius();
            for (axis, colour) in [m.x_axis, m.y_axis, m.z_axis].iter().zip(AXES) {
                let tip = projection.project(origin + length * axis.truncate());
                if tip.is_finite() {
                    ctx.set_stroke_style_str(colour);
                    ctx.set_line_width(2.5);
                    line(ctx, o, tip);
                }
            }
            let _ = ctx.set_line_dash(&js_sys::Array::new());
            dot(ctx, o, 6.0, "#ffffff", Some(STUDENT));
            ctx.set_fill_style_str(STUDENT);
            ctx.set_font("bold 12px sans-serif");
            ctx.set_text_align("left");
            let _ = ctx.fill_text(label, o.x + 9.0, o.y + 14.0);
            drawn.ghost = Some([o.x, o.y]);
        }
    }
    let _ = ctx.set_line_dash(&js_sys::Array::new());
}
