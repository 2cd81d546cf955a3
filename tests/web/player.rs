//! The player (src/ui/time_control.rs) and the 3D view (src/ui/scene.rs).

use super::*;

#[wasm_bindgen_test]
async fn play_moves_the_time_and_everything_follows_pause_stops_it() {
    let page = Page::open().await;
    page.show_panel("chain").await;
    page.pick("rtt-paper").await;
    page.type_time("2").await;
    let marker_before = page.layout("fig7")["charts"][1]["marker"].clone();
    page.click("play").await;
    assert!(page.playing());
    until("the time to pass 2.2", || page.time() > 2.2).await;
    page.click("play").await;
    assert!(!page.playing());
    let t = page.time();
    assert!(t > 2.2 && t < 30.0, "{t}");
    tick().await;
    assert_eq!(page.text("results-t"), fixed(t));
    page.assert_matches_core(&load_builtin("rtt-paper").unwrap(), t);
    until("Fig. 7's marker to move", || {
        page.layout("fig7")["charts"][1]["marker"] != marker_before
    })
    .await;
    animation_frames(10).await;
    assert_eq!(
        page.field().value(),
        t.to_string(),
        "paused: the time stays"
    );
}

#[wasm_bindgen_test]
async fn steps_are_frames_on_the_grid_and_the_speed_scales_them() {
    let page = Page::open().await;
    page.type_time("2").await;
    page.click("step-forward").await;
    assert_eq!(page.field().value(), "2.033");
    page.click("step-back").await;
    page.click("step-back").await;
    assert_eq!(page.field().value(), "1.967");
    let speed: HtmlSelectElement = page.find("#speed");
    speed.set_value("10");
    dispatch(&speed, "change");
    tick().await;
    page.click("step-forward").await;
    assert_eq!(page.field().value(), "2.3");
    page.type_time("1").await;
    page.click("step-back").await;
    assert_eq!(page.field().value(), "1", "the start of the grid is a wall");
}

#[wasm_bindgen_test]
async fn playing_to_the_end_stops_there_or_loops() {
    let page = Page::open().await;
    page.type_time("29.9").await;
    let speed: HtmlSelectElement = page.find("#speed");
    speed.set_value("2");
    dispatch(&speed, "change");
    page.click("play").await;
    until("the player to stop at the end", || !page.playing()).await;
    assert_eq!(page.field().value(), "30");
    // Play at the end starts from the beginning: without a loop the time can only go
    // down by starting over (at ×2, from 1 s, it would need 14 s to come back to 29).
    page.click("play").await;
    until("the player to start again from the beginning", || {
        page.time() < 29.0
    })
    .await;
    page.click("play").await;
    assert!(page.time() < 29.0, "{}", page.time());

    page.type_time("29.9").await;
    let looping: HtmlInputElement = page.find("[data-testid=\"loop\"]");
    looping.set_checked(true);
    dispatch(&looping, "change");
    tick().await;
    page.click("play").await;
    until("the time to loop round", || page.time() < 29.0).await;
    assert!(page.playing(), "looping goes on");
    page.click("play").await;
}

#[wasm_bindgen_test]
async fn a_hidden_tab_stops_the_player() {
    let page = Page::open().await;
    page.click("play").await;
    assert!(page.playing());
    let document = document();
    let hidden = js_sys::Object::new();
    js_sys::Reflect::set(&hidden, &"value".into(), &true.into()).unwrap();
    js_sys::Reflect::set(&hidden, &"configurable".into(), &true.into()).unwrap();
    js_sys::Object::define_property(&document, &"hidden".into(), &hidden);
    dispatch(&document, "visibilitychange");
    tick().await;
    let stopped = !page.playing();
    js_sys::Reflect::delete_property(&document, &"hidden".into()).unwrap();
    assert!(stopped, "still playing in a hidden tab");
    let t = page.field().value();
    animation_frames(10).await;
    assert_eq!(page.field().value(), t);
}

#[wasm_bindgen_test]
async fn another_model_stops_the_player() {
    let page = Page::open().await;
    page.click("play").await;
    page.pick("rtt-paper").await;
    assert!(!page.playing());
    let t = page.field().value();
    animation_frames(10).await;
    assert_eq!(page.field().value(), t);
}

#[wasm_bindgen_test]
async fn the_scene_draws_the_chain_and_turns_to_the_standard_views() {
    let page = Page::open().await;
    page.pick("rtt-paper").await;
    page.type_time("10").await;
    let chain = load_builtin("rtt-paper").unwrap();
    let r = chain.evaluate(10.0).unwrap().r_1m();
    let scene = page.scene();
    assert_eq!(
        scene["origins"].as_array().unwrap().len(),
        4,
        "base and members 2-4"
    );
    assert!(scene["trace"].as_u64().unwrap() > 50);
    let view = |s: &serde_json::Value| [0, 1, 2].map(|i| s["view"][i].as_f64().unwrap());
    let [yaw, pitch, zoom] = view(&scene);
    assert!(
        (yaw - (-127.5f64).to_radians()).abs() < 1e-9
            && (pitch - 30f64.to_radians()).abs() < 1e-9
            && zoom == 1.0
    );
    // In each standard view, M is drawn from the base along the components it shows.
    let m_from_base = |s: &serde_json::Value| {
        let p = |v: &serde_json::Value| (v[0].as_f64().unwrap(), v[1].as_f64().unwrap());
        let (m, o) = (p(&s["m"]), p(&s["origins"][0]));
        (m.0 - o.0, m.1 - o.1)
    };
    for (view_id, (a, b)) in [
        ("top", (r.x, r.y)),
        ("front", (r.x, r.z)),
        ("side", (r.y, r.z)),
    ] {
        page.click(&format!("view-{view_id}")).await;
        let (dx, dy) = m_from_base(&page.scene());
        let scale = dx.hypot(dy) / a.hypot(b);
        assert!(
            (dx - scale * a).abs() < 0.5 && (dy + scale * b).abs() < 0.5,
            "{view_id}: M is drawn at ({dx}, {dy}) from the base, r_1M has ({a}, {b})"
        );
    }
    // Reset comes back to MATLAB's 3D view.
    page.click("view-reset").await;
    assert_eq!(view(&page.scene()), [yaw, pitch, zoom]);
}

#[wasm_bindgen_test]
async fn dragging_orbits_and_the_wheel_zooms() {
    let page = Page::open().await;
    let canvas: HtmlElement = page.find("#scene");
    let pointer = |kind: &str, x: i32, y: i32| {
        let init = web_sys::PointerEventInit::new();
        init.set_bubbles(true);
        init.set_pointer_id(7);
        init.set_client_x(x);
        init.set_client_y(y);
        init.set_is_primary(true);
        let ev = web_sys::PointerEvent::new_with_event_init_dict(kind, &init).unwrap();
        canvas.dispatch_event(&ev).unwrap();
    };
    let before = page.scene()["view"].clone();
    pointer("pointerdown", 100, 100);
    pointer("pointermove", 150, 120);
    pointer("pointerup", 150, 120);
    tick().await;
    let after = page.scene()["view"].clone();
    let yaw = |v: &serde_json::Value, i: usize| v[i].as_f64().unwrap();
    let turned = (yaw(&before, 0) - 50.0 * 0.01).rem_euclid(std::f64::consts::TAU);
    assert!((yaw(&after, 0) - turned).abs() < 1e-9, "{before} → {after}");
    assert!((yaw(&after, 1) - (yaw(&before, 1) + 0.2)).abs() < 1e-9);
    // A move without a pointer down does nothing.
    pointer("pointermove", 300, 300);
    tick().await;
    assert_eq!(page.scene()["view"], after);

    let init = web_sys::WheelEventInit::new();
    init.set_delta_y(-200.0);
    init.set_cancelable(true);
    let wheel = web_sys::WheelEvent::new_with_event_init_dict("wheel", &init).unwrap();
    canvas.dispatch_event(&wheel).unwrap();
    tick().await;
    assert!(wheel.default_prevented(), "the page does not scroll");
    let zoom = yaw(&page.scene()["view"], 2);
    assert!((zoom - 0.3f64.exp()).abs() < 1e-9, "{zoom}");
}
