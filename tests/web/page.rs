//! The page opens, a model is picked, a time typed: what is shown is what the core computes.

use super::*;

#[wasm_bindgen_test]
async fn opens_with_the_paper_rr_arm_at_the_start_of_its_grid() {
    let page = Page::open().await;
    page.show_panel("chain").await;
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
    page.show_panel("chain").await;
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
    page.show_panel("chain").await;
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
    page.show_panel("chain").await;
    page.pick("rtt-paper").await;
    page.slide_to("7.25").await;
    assert_eq!(page.field().value(), "7.25");
    assert_eq!(page.text("results-t"), "7.250000");
    page.assert_matches_core(&load_builtin("rtt-paper").unwrap(), 7.25);
}

#[wasm_bindgen_test]
async fn invalid_text_stays_with_a_message_and_the_last_results() {
    let page = Page::open().await;
    page.show_panel("chain").await;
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
    page.show_panel("chain").await;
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
    page.show_panel("chain").await;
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
async fn the_first_cell_takes_input_before_the_view_is_built_and_keeps_it() {
    for key in [
        "chainlab.page.model",
        "chainlab.page.panel",
        chainlab::ui::WORKBENCH_STORAGE_KEY,
    ] {
        if let Some(store) = web_sys::window().and_then(|w| w.local_storage().ok().flatten()) {
            let _ = store.remove_item(key);
        }
    }
    let root = fresh_root();
    let _handle = mount_to(root.clone(), App);
    // At once, in the task that mounted it: the workbench, its cells enabled; the view
    // (the time field, the 3D view) and the panels behind their tabs come after.
    let find = |selector: &str| root.query_selector(selector).unwrap();
    let cells: Vec<HtmlInputElement> = (0..16)
        .map(|i| {
            let cell = find(&format!("section.workbench input[data-cell=\"{i}\"]"));
            cell.unwrap_or_else(|| panic!("no cell {i} at the mount"))
                .unchecked_into()
        })
        .collect();
    assert!(cells.iter().all(|c| !c.disabled()));
    assert!(
        find("#t").is_none(),
        "the view is built after the first screen"
    );
    assert!(find("main[aria-busy=\"true\"]").is_some());
    // The student types the paper's T_12 before the rest is there (in free practice the
    // joints go by their names: phi2).
    let t12 = super::workbench::T12.map(|t| t.replace("q1", "phi2"));
    for (cell, text) in cells.iter().zip(&t12) {
        cell.set_value(text);
        dispatch(cell, "input");
    }
    until("the page to be built", || {
        find("main[aria-busy=\"false\"]").is_some()
    })
    .await;
    assert!(find("#t").is_some() && find(".scene canvas").is_some());
    // The chain's panel is there, its part not asked for until the panel is shown.
    assert!(find("[data-testid=\"panel-chain\"] .lazy-idle").is_some());
    assert!(find("[data-testid=\"model-title\"]").is_none());
    // Nothing typed was lost (the same cells, not made again), and Check reads it.
    for (i, (cell, text)) in cells.iter().zip(&t12).enumerate() {
        assert!(cell.is_connected(), "cell {i} was made again");
        assert_eq!(&cell.value(), text, "cell {i}");
    }
    let check: HtmlElement = find("[data-testid=\"wb-check\"]").unwrap().unchecked_into();
    check.click();
    tick().await;
    for i in 0..16 {
        let class = find(&format!("[data-testid=\"wb-cell-{i}\"]"))
            .unwrap()
            .class_name();
        assert!(class.contains("wb-correct"), "cell {i}: {class}");
    }
    root.remove();
    // The other tests open the page without this work (a correct T_12 shows its numbers).
    if let Some(store) = web_sys::window().and_then(|w| w.local_storage().ok().flatten()) {
        let _ = store.remove_item(chainlab::ui::WORKBENCH_STORAGE_KEY);
    }
}
