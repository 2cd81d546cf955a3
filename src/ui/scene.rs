//! The animated 3D view of the chain on a canvas: the base, each member as a link between
//! frame origins, each frame's x/y/z triad, the point M and the trace of its trajectory.
//! Drag to orbit, wheel or pinch to zoom, buttons for the standard views. The camera and
//! the projection are [`crate::scene`]; this file only draws.

use glam::{DVec2, DVec3};
use leptos::html::Canvas;
use leptos::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::CanvasRenderingContext2d;

use super::language::{tr, I18n};
use crate::kinematics::{Chain, Trajectory};
use crate::plot::{dedupe_pixels, nearest_sample, Sampled};
use crate::scene::{Bounds, Camera, Pose, Projection, StandardView};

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

/// What is drawn where, written to the canvas's `data-scene` after each drawing.
#[derive(serde::Serialize)]
struct Drawn {
    view: [f64; 3],
    m: Option<[f64; 2]>,
    origins: Vec<[f64; 2]>,
    trace: usize,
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
) -> impl IntoView {
    let bounds = sampled.with_untracked(|s| Bounds::of_motion(&chain, &s.trajectory, BOUND_POSES));
    let home = Camera::new(StandardView::Perspective, &bounds);
    let camera = RwSignal::new(home);
    let canvas = NodeRef::<Canvas>::new();
    let names: Vec<String> = (1..=chain.members()).map(|k| k.to_string()).collect();

    Effect::new(move |_| {
        let camera = camera.get();
        let pose = pose.get();
        let t = t.get();
        let Some(element) = canvas.get() else {
            return;
        };
        let Some(ctx) = element
            .get_context("2d")
            .ok()
            .flatten()
            .and_then(|c| c.dyn_into::<CanvasRenderingContext2d>().ok())
        else {
            return;
        };
        let projection = Projection::new(
            &camera,
            (f64::from(WIDTH), f64::from(HEIGHT)),
            bounds.radius(),
        );
        let drawn = sampled.with(|s| {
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
            </p>
            <canvas
                node_ref=canvas
                id="scene"
                data-testid="scene"
                width=WIDTH
                height=HEIGHT
                role="img"
                aria-label=tr("figures.scene.label")
                on:pointerdown=on_down
                on:pointermove=on_move
                on:pointerup=on_up
                on:pointercancel=on_up
                on:wheel=on_wheel
            ></canvas>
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

fn polyline(ctx: &CanvasRenderingContext2d, points: &[DVec2]) {
    if points.len() < 2 {
        return;
    }
    ctx.begin_path();
    ctx.move_to(points[0].x, points[0].y);
    for p in &points[1..] {
        ctx.line_to(p.x, p.y);
    }
    ctx.stroke();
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

/// The trace's pixels from sample `from` to `to` (exclusive), consecutive duplicates dropped.
fn trace(projection: &Projection, trajectory: &Trajectory, from: usize, to: usize) -> Vec<DVec2> {
    let to = to.min(trajectory.r.len());
    let from = from.min(to);
    dedupe_pixels(
        to - from,
        |k| projection.project(trajectory.r[from + k]),
        |p| {
            #[allow(clippy::cast_possible_truncation)] // ok: pixel coordinates
            p.is_finite()
                .then(|| (p.x.round() as i32, p.y.round() as i32))
        },
    )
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
            origins: Vec::new(),
            trace: ahead.len() + behind.len(),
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
    // Each frame's triad, labelled x_k, y_k, z_k.
    let length = 0.18 * bounds.radius();
    ctx.set_font("12px sans-serif");
    ctx.set_text_align("center");
    ctx.set_text_baseline("middle");
    for (k, f) in pose.frames.iter().enumerate() {
        let o = projection.project(f.origin);
        let name = names.get(k).map_or("", String::as_str);
        for (axis, (letter, colour)) in f.axes.iter().zip(["x", "y", "z"].into_iter().zip(AXES)) {
            let tip = projection.project(f.origin + length * *axis);
            ctx.set_stroke_style_str(colour);
            ctx.set_line_width(2.0);
            line(ctx, o, tip);
            let d = tip - o;
            let label = tip
                + if d.length() > 1e-6 {
                    d.normalize() * 9.0
                } else {
                    DVec2::new(6.0, -6.0)
                };
            ctx.set_fill_style_str(colour);
            let _ = ctx.fill_text(&format!("{letter}{name}"), label.x, label.y);
        }
    }
    // The point M.
    let m = projection.project(pose.point);
    dot(ctx, m, 5.5, POINT, None);
    ctx.set_fill_style_str(POINT);
    ctx.set_font("bold 13px sans-serif");
    let _ = ctx.fill_text("M", m.x + 12.0, m.y - 10.0);
    Drawn {
        view: [0.0; 3],
        m: Some([m.x, m.y]),
        origins: origins.iter().map(|o| [o.x, o.y]).collect(),
        trace: ahead.len() + behind.len(),
    }
}
