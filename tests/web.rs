//! Browser tests of the page: mount into a fresh element, act as a student would (pick a
//! model, type a time, drag the slider), await a tick, then assert on what is shown.
//!
//! Run with `cargo test --target wasm32-unknown-unknown --test web` (the runner in
//! `.cargo/config.toml` drives headless Chromium through `/usr/bin/chromedriver`).
#![cfg(target_arch = "wasm32")]

use chainlab::kinematics::{member_pair_label, transform_label, Chain};
use chainlab::model::{load_builtin, BUILTIN};
use chainlab::ui::format::fixed;
use chainlab::ui::time_input::{clamp_text, parse_time, TimeError};
use chainlab::ui::{App, ColumnVector, Matrix};
use glam::{DMat4, DVec3, DVec4};
use leptos::mount::mount_to;
use leptos::prelude::*;
use wasm_bindgen::JsCast;
use wasm_bindgen_test::*;
use web_sys::{Event, EventInit, HtmlElement, HtmlInputElement, HtmlSelectElement};

wasm_bindgen_test_configure!(run_in_browser);

/// The page rounds to 6 decimals: a shown number is within this of the exact value.
const SHOWN_TOL: f64 = 1e-6;

/// Lets Leptos run its effects (they are scheduled, not synchronous): a resolved
/// `setTimeout(0)` promise comes after every queued microtask.
async fn tick() {
    let promise = js_sys::Promise::new(&mut |resolve, _reject| {
        web_sys::window()
            .unwrap()
            .set_timeout_with_callback_and_timeout_and_arguments_0(&resolve, 0)
            .unwrap();
    });
    wasm_bindgen_futures::JsFuture::from(promise).await.unwrap();
}

/// A fresh element appended to the body, to mount into.
fn fresh_root() -> HtmlElement {
    let document = document();
    let root = document.create_element("div").unwrap();
    document.body().unwrap().append_child(&root).unwrap();
    root.unchecked_into()
}

/// The page, mounted into a fresh element; unmounted and removed when dropped.
struct Page {
    root: HtmlElement,
    _handle: Box<dyn std::any::Any>,
}

impl Page {
    async fn open() -> Self {
        let root = fresh_root();
        let handle = mount_to(root.clone(), App);
        tick().await;
        Self {
            root,
            _handle: Box::new(handle),
        }
    }

    fn find<T: JsCast>(&self, selector: &str) -> T {
        self.root
            .query_selector(selector)
            .unwrap()
            .unwrap_or_else(|| panic!("nothing matches {selector}"))
            .unchecked_into()
    }

    fn exists(&self, selector: &str) -> bool {
        self.root.query_selector(selector).unwrap().is_some()
    }

    /// The text of the element with this `data-testid`.
    fn text(&self, testid: &str) -> String {
        self.find::<HtmlElement>(&format!("[data-testid=\"{testid}\"]"))
            .text_content()
            .unwrap_or_default()
            .trim()
            .to_string()
    }

    /// The number shown in the element with this `data-testid`.
    fn number(&self, testid: &str) -> f64 {
        let text = self.text(testid);
        text.parse()
            .unwrap_or_else(|_| panic!("{testid} shows {text:?}, not a number"))
    }

    fn select(&self) -> HtmlSelectElement {
        self.find("#model")
    }

    fn field(&self) -> HtmlInputElement {
        self.find("#t")
    }

    fn slider(&self) -> HtmlInputElement {
        self.find("#t-range")
    }

    async fn pick(&self, model: &str) {
        let select = self.select();
        select.set_value(model);
        assert_eq!(select.value(), model, "the select has no option {model}");
        dispatch(&select, "change");
        tick().await;
    }

    async fn type_time(&self, text: &str) {
        let field = self.field();
        field.set_value(text);
        dispatch(&field, "input");
        tick().await;
    }

    async fn slide_to(&self, value: &str) {
        let slider = self.slider();
        slider.set_value(value);
        dispatch(&slider, "input");
        tick().await;
    }

    fn page_text(&self) -> String {
        self.root.text_content().unwrap_or_default()
    }

    /// Every shown component of the vector `label` (r_1M, v_1M, ...) is what the core
    /// computes, printed with 6 decimals.
    fn assert_vector(&self, label: &str, expected: DVec4) {
        for i in 0..4 {
            assert_eq!(
                self.text(&format!("{label}-{i}")),
                fixed(expected[i]),
                "{label}[{i}]"
            );
        }
    }

    fn assert_matrix(&self, label: &str, expected: DMat4) {
        for r in 0..4 {
            for c in 0..4 {
                assert_eq!(
                    self.text(&format!("{label}-{r}-{c}")),
                    fixed(expected.col(c)[r]),
                    "{label}[{r}][{c}]"
                );
            }
        }
    }

    /// Everything shown at the current time is exactly what `Chain::evaluate` returns.
    fn assert_matches_core(&self, chain: &Chain, t: f64) {
        let k = chain.evaluate(t).unwrap();
        assert_eq!(self.text("results-t"), fixed(t));
        for (i, q) in k.joints.iter().enumerate() {
            assert_eq!(self.text(&format!("q-{i}")), fixed(q.value), "q{i}");
            assert_eq!(self.text(&format!("qd-{i}")), fixed(q.d1), "q̇{i}");
            assert_eq!(self.text(&format!("qdd-{i}")), fixed(q.d2), "q̈{i}");
        }
        for (i, m) in k.transforms.iter().enumerate() {
            self.assert_matrix(&transform_label(i), m.m);
        }
        for (i, m) in k.partial.iter().enumerate().skip(1) {
            self.assert_matrix(&member_pair_label("T", 1, i + 2), m.m);
        }
        self.assert_vector(&format!("r_{}M", chain.members()), k.r_nm());
        self.assert_vector("r_1M", k.r_1m());
        self.assert_vector("v_1M", k.v_1m());
        self.assert_vector("a_1M", k.a_1m());
    }
}

impl Drop for Page {
    fn drop(&mut self) {
        self.root.remove();
    }
}

fn dispatch(target: &web_sys::EventTarget, kind: &str) {
    let init = EventInit::new();
    init.set_bubbles(true);
    let event = Event::new_with_event_init_dict(kind, &init).unwrap();
    target.dispatch_event(&event).unwrap();
}

fn assert_close(shown: f64, expected: f64, what: &str) {
    assert!(
        (shown - expected).abs() <= SHOWN_TOL,
        "{what}: shown {shown}, expected {expected}"
    );
}

/// The paper's R-T-T manipulator at time t, eqs. (17)-(19): d4 = 0.5, b = 0.3,
/// φ12 = 0.35 t, ξ23 = η34 = 0.1 t; returns (r, v, a).
fn rtt_paper(t: f64) -> ([f64; 3], [f64; 3], [f64; 3]) {
    let (d4, b, omega, v) = (0.5, 0.3, 0.35, 0.1);
    let (phi, eta, xi) = (omega * t, v * t, v * t);
    let (s, c) = phi.sin_cos();
    let r = [(d4 + eta) * c, (d4 + eta) * s, b + xi];
    let vel = [
        v * c - (d4 + eta) * omega * s,
        v * s + (d4 + eta) * omega * c,
        v,
    ];
    // eq. (19) with η̈ = φ̈ = ξ̈ = 0
    let acc = [
        -2.0 * v * omega * s - (d4 + eta) * omega * omega * c,
        2.0 * v * omega * c - (d4 + eta) * omega * omega * s,
        0.0,
    ];
    (r, vel, acc)
}

#[wasm_bindgen_test]
async fn opens_with_the_paper_rr_arm_at_the_start_of_its_grid() {
    let page = Page::open().await;
    let select = page.select();
    assert_eq!(select.value(), "rr-paper");
    assert_eq!(select.length() as usize, BUILTIN.len());
    let options = select.options();
    for (i, b) in BUILTIN.iter().enumerate() {
        let option: web_sys::HtmlOptionElement = options.item(i as u32).unwrap().unchecked_into();
        let chain = load_builtin(b.name).unwrap();
        assert_eq!(option.value(), b.name);
        assert!(
            option.text().contains(&chain.spec().title),
            "option {}",
            b.name
        );
    }
    let label: HtmlElement = page.find("label[for=model]");
    assert_eq!(label.text_content().unwrap(), "Model");

    let chain = load_builtin("rr-paper").unwrap();
    assert_eq!(page.text("model-title"), chain.spec().title);
    assert_eq!(page.text("model-description"), chain.spec().description);
    let (t0, _, t1) = chain.grid().bounds();
    assert_eq!(page.field().value(), "1");
    assert_eq!(page.slider().min(), "1");
    assert_eq!(page.slider().max(), "30");
    assert_eq!((t0, t1), (1.0, 30.0));
    assert_eq!(page.text("t-message"), "");
    page.assert_matches_core(&chain, t0);

    // eq. (5) rotates before it translates: one straight link l2 + l3 at φ2 + φ3 = 0.7 t.
    let angle = 0.7 * t0;
    assert_close(page.number("r_1M-0"), 0.7 * angle.cos(), "x_1M");
    assert_close(page.number("r_1M-1"), 0.7 * angle.sin(), "y_1M");
    assert_close(page.number("r_1M-2"), 0.0, "z_1M");
    assert_eq!(page.text("r_1M-3"), "1.000000");
}

#[wasm_bindgen_test]
async fn picking_rtt_paper_shows_its_parameters_laws_and_operations() {
    let page = Page::open().await;
    page.pick("rtt-paper").await;
    let chain = load_builtin("rtt-paper").unwrap();
    assert_eq!(page.text("model-title"), chain.spec().title);
    assert_eq!(page.text("param-d4"), "0.5 m");
    assert_eq!(page.text("param-b"), "0.3 m");
    assert_eq!(page.text("law-0"), "phi12(t) = 0 + 0.35·t");
    assert_eq!(page.text("law-1"), "xi23(t) = 0 + 0.1·t");
    assert_eq!(page.text("law-2"), "eta34(t) = 0 + 0.1·t");
    assert_eq!(page.text("ops-T_12"), "T_12 = T_Z6(phi12)");
    assert_eq!(page.text("ops-T_23"), "T_23 = T_Z3(xi23)");
    assert_eq!(page.text("ops-T_34"), "T_34 = T_Z1(eta34)");
    for label in ["T_12", "T_23", "T_34", "T_13", "T_14"] {
        assert!(
            page.exists(&format!("table[data-testid={label}]")),
            "no matrix {label}"
        );
    }
    assert!(!page.exists("table[data-testid=T_15]"));
    assert_eq!(page.text("product"), "r_1M = T_12 · T_23 · T_34 · r_4M");
    page.assert_matches_core(&chain, 1.0);
}

#[wasm_bindgen_test]
async fn typing_a_time_shows_the_paper_r_v_a_and_moves_the_slider() {
    let page = Page::open().await;
    page.pick("rtt-paper").await;
    let chain = load_builtin("rtt-paper").unwrap();
    for (text, t) in [("2.5", 2.5), ("17", 17.0), (" 4.125 ", 4.125)] {
        page.type_time(text).await;
        assert_eq!(page.field().value(), text, "the field keeps what was typed");
        assert_eq!(page.slider().value_as_number(), t);
        assert_eq!(page.text("t-message"), "");
        assert_eq!(
            page.field().get_attribute("aria-invalid").as_deref(),
            Some("false")
        );
        let (r, v, a) = rtt_paper(t);
        for i in 0..3 {
            assert_close(page.number(&format!("r_1M-{i}")), r[i], "r_1M, eq. (17)");
            assert_close(page.number(&format!("v_1M-{i}")), v[i], "v_1M, eq. (18)");
            assert_close(page.number(&format!("a_1M-{i}")), a[i], "a_1M, eq. (19)");
        }
        assert_eq!(page.text("v_1M-3"), "0.000000");
        page.assert_matches_core(&chain, t);
    }
}

#[wasm_bindgen_test]
async fn the_slider_writes_the_field() {
    let page = Page::open().await;
    page.pick("rtt-paper").await;
    page.slide_to("7.25").await;
    assert_eq!(page.field().value(), "7.25");
    assert_eq!(page.text("results-t"), "7.250000");
    page.assert_matches_core(&load_builtin("rtt-paper").unwrap(), 7.25);
}

#[wasm_bindgen_test]
async fn invalid_text_stays_with_a_message_and_the_last_results() {
    let page = Page::open().await;
    page.pick("rtt-paper").await;
    let chain = load_builtin("rtt-paper").unwrap();
    page.type_time("3").await;

    page.type_time("abc").await;
    tick().await;
    assert_eq!(
        page.field().value(),
        "abc",
        "the typed text is never replaced"
    );
    assert!(
        page.text("t-message").contains("'abc' is not a number"),
        "{}",
        page.text("t-message")
    );
    assert_eq!(
        page.field().get_attribute("aria-invalid").as_deref(),
        Some("true")
    );
    page.assert_matches_core(&chain, 3.0);
    assert_eq!(page.slider().value_as_number(), 3.0);

    page.type_time("99").await;
    assert_eq!(page.field().value(), "99");
    assert!(
        page.text("t-message")
            .contains("outside the model's time grid"),
        "{}",
        page.text("t-message")
    );
    assert!(
        page.text("t-message").contains("from 1 s to 30 s"),
        "{}",
        page.text("t-message")
    );
    page.assert_matches_core(&chain, 3.0);

    page.type_time("").await;
    assert_eq!(page.field().value(), "");
    assert!(page.text("t-message").contains("enter a time"));

    page.type_time("2,5").await;
    assert_eq!(page.field().value(), "2,5");
    assert_eq!(page.text("t-message"), "");
    page.assert_matches_core(&chain, 2.5);
}

#[wasm_bindgen_test]
async fn another_model_keeps_invalid_text_and_clamps_a_time_outside_its_grid() {
    let page = Page::open().await;
    page.type_time("abc").await;
    page.pick("rtt-paper").await;
    assert_eq!(page.field().value(), "abc");
    assert!(page.text("t-message").contains("not a number"));
    assert_eq!(
        page.text("model-title"),
        load_builtin("rtt-paper").unwrap().spec().title
    );

    page.type_time("25").await;
    page.pick("puma560").await; // its grid is 0:0.01:10
    assert_eq!(page.field().value(), "10");
    assert_eq!(page.text("t-message"), "");
    page.assert_matches_core(&load_builtin("puma560").unwrap(), 10.0);
}

#[wasm_bindgen_test]
async fn every_builtin_model_renders_without_errors_or_negative_zeros() {
    let page = Page::open().await;
    for b in BUILTIN {
        page.pick(b.name).await;
        let chain = load_builtin(b.name).unwrap();
        let (t0, _, t1) = chain.grid().bounds();
        for t in [t0, 0.5 * (t0 + t1), t1] {
            page.type_time(&t.to_string()).await;
            assert!(!page.exists(".error"), "{}: an error is shown", b.name);
            assert!(
                !page.page_text().contains("-0.000000"),
                "{}: -0.000000 at t = {t}",
                b.name
            );
            let n = chain.transforms().len();
            assert_eq!(
                page.root
                    .query_selector_all("table.matrix")
                    .unwrap()
                    .length() as usize,
                2 * n - 1,
                "{}: T_i,i+1 and T_13..T_1n",
                b.name
            );
            page.assert_matches_core(&chain, t);
        }
    }
}

#[wasm_bindgen_test]
async fn matrix_cells_are_row_then_column() {
    let root = fresh_root();
    let (value, set_value) = signal(Some(DMat4::from_translation(DVec3::new(1.0, -2.0, 3.5))));
    let _handle = mount_to(root.clone(), move || {
        view! { <Matrix label="T_x".to_string() value=value/> }
    });
    tick().await;
    let cell = |r: usize, c: usize| {
        root.query_selector(&format!("[data-testid=\"T_x-{r}-{c}\"]"))
            .unwrap()
            .unwrap()
            .text_content()
            .unwrap()
    };
    assert_eq!(
        root.query_selector("caption")
            .unwrap()
            .unwrap()
            .text_content()
            .unwrap(),
        "T_x"
    );
    assert_eq!(cell(0, 3), "1.000000");
    assert_eq!(cell(1, 3), "-2.000000");
    assert_eq!(cell(2, 3), "3.500000");
    assert_eq!(cell(3, 0), "0.000000");
    assert_eq!(cell(3, 3), "1.000000");
    set_value.set(None);
    tick().await;
    assert_eq!(cell(0, 0), "—");
    root.remove();
}

#[wasm_bindgen_test]
async fn column_vector_cells_have_stable_ids() {
    let root = fresh_root();
    let _handle = mount_to(root.clone(), move || {
        view! { <ColumnVector label="r_1M".to_string() value=Signal::derive(|| Some(DVec4::new(-1e-9, 0.25, -0.5, 1.0)))/> }
    });
    tick().await;
    let cell = |i: usize| {
        root.query_selector(&format!("[data-testid=\"r_1M-{i}\"]"))
            .unwrap()
            .unwrap()
            .text_content()
            .unwrap()
    };
    assert_eq!(
        [cell(0), cell(1), cell(2), cell(3)],
        ["0.000000", "0.250000", "-0.500000", "1.000000"]
    );
    root.remove();
}

#[wasm_bindgen_test]
fn fixed_prints_six_decimals_and_never_negative_zero() {
    assert_eq!(fixed(0.25), "0.250000");
    assert_eq!(fixed(1.0 / 3.0), "0.333333");
    assert_eq!(fixed(-0.5), "-0.500000");
    assert_eq!(fixed(-0.0), "0.000000");
    assert_eq!(fixed(-4e-7), "0.000000");
    assert_eq!(fixed(-6e-7), "-0.000001");
    assert_eq!(fixed(-123.0), "-123.000000");
    assert_eq!(fixed(f64::NAN), "NaN");
}

#[wasm_bindgen_test]
fn times_are_read_strictly_and_checked_against_the_grid() {
    let grid = (1.0, 0.001, 30.0);
    assert_eq!(parse_time("2.5", grid), Ok(2.5));
    assert_eq!(parse_time(" 2,5 ", grid), Ok(2.5));
    assert_eq!(parse_time("1e1", grid), Ok(10.0));
    assert_eq!(parse_time("30", grid), Ok(30.0));
    assert_eq!(parse_time("", grid), Err(TimeError::Empty));
    assert_eq!(parse_time("  ", grid), Err(TimeError::Empty));
    assert!(matches!(
        parse_time("abc", grid),
        Err(TimeError::NotANumber { .. })
    ));
    assert!(matches!(
        parse_time("inf", grid),
        Err(TimeError::NotANumber { .. })
    ));
    assert!(matches!(
        parse_time("NaN", grid),
        Err(TimeError::NotANumber { .. })
    ));
    assert!(matches!(
        parse_time("1,000.5", grid),
        Err(TimeError::NotANumber { .. })
    ));
    assert_eq!(
        parse_time("0.5", grid),
        Err(TimeError::OutOfRange {
            t: 0.5,
            t0: 1.0,
            t1: 30.0
        })
    );
    assert_eq!(clamp_text("25", (0.0, 0.01, 10.0)).as_deref(), Some("10"));
    assert_eq!(clamp_text("-3", (0.0, 0.01, 10.0)).as_deref(), Some("0"));
    assert_eq!(clamp_text("5", (0.0, 0.01, 10.0)), None);
    assert_eq!(clamp_text("abc", (0.0, 0.01, 10.0)), None);
}
