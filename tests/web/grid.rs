//! The time grid (src/ui/grid_control.rs).

use super::*;

impl Page {
    pub(crate) fn grid_field(&self, name: &str) -> HtmlInputElement {
        self.find(&format!("#grid-{name}"))
    }

    pub(crate) async fn type_grid(&self, name: &str, text: &str) {
        let field = self.grid_field(name);
        field.set_value(text);
        dispatch(&field, "input");
        tick().await;
        tick().await;
    }
}

#[wasm_bindgen_test]
async fn the_grid_fields_start_from_the_model_and_resample_the_figures() {
    let page = Page::open().await;
    page.show_panel("chain").await;
    for (name, value) in [("t0", "1"), ("dt", "0.001"), ("t1", "30")] {
        assert_eq!(page.grid_field(name).value(), value, "{name}");
    }
    assert!(page.text("trajectory-summary").starts_with("29001 samples"));
    let before = page.layout("fig4");
    page.type_grid("dt", "0.01").await;
    assert!(
        page.text("trajectory-summary")
            .starts_with("2901 samples from t = 1 s to 30 s"),
        "{}",
        page.text("trajectory-summary")
    );
    page.type_grid("t1", "10").await;
    assert!(
        page.text("trajectory-summary")
            .starts_with("901 samples from t = 1 s to 10 s"),
        "{}",
        page.text("trajectory-summary")
    );
    until("Fig. 4 drawn over the new grid", || {
        page.layout("fig4")["charts"][1]["x_range"] != before["charts"][1]["x_range"]
    })
    .await;
    // The time control follows the grid.
    assert_eq!(page.slider().max(), "10");
    page.type_time("20").await;
    assert!(page.text("t-message").contains("from 1 s to 10 s"));
    // Another model puts its own grid back.
    page.pick("planar-3r").await;
    for (name, value) in [("t0", "0"), ("dt", "0.01"), ("t1", "20")] {
        assert_eq!(page.grid_field(name).value(), value, "{name}");
    }
    assert!(page.text("trajectory-summary").starts_with("2001 samples"));
}

#[wasm_bindgen_test]
async fn an_invalid_grid_shows_its_message_at_the_field_and_keeps_the_last_trajectory() {
    let page = Page::open().await;
    page.show_panel("chain").await;
    let layout = page.layout("fig4");
    let summary = page.text("trajectory-summary");
    for (name, text, message) in [
        (
            "t1",
            "0.5",
            "the end time t1 = 0.5 is before the start time t0 = 1",
        ),
        ("dt", "0", "the time step dt must be positive"),
        ("dt", "0.000000001", "at most 10000000 are allowed"),
        ("t0", "abc", "'abc' is not a number of seconds"),
    ] {
        // Start from the model's grid each time.
        page.click("grid-reset").await;
        tick().await;
        page.type_grid(name, text).await;
        assert_eq!(page.grid_field(name).value(), text, "the typed text stays");
        let shown = page.text(&format!("grid-{name}-message"));
        assert!(shown.contains(message), "{name} = {text}: {shown:?}");
        assert_eq!(
            page.grid_field(name)
                .get_attribute("aria-invalid")
                .as_deref(),
            Some("true")
        );
        for other in ["t0", "dt", "t1"].into_iter().filter(|o| *o != name) {
            assert_eq!(page.text(&format!("grid-{other}-message")), "", "{other}");
        }
        assert_eq!(page.text("trajectory-summary"), summary, "{name} = {text}");
        assert_eq!(page.layout("fig4")["charts"], layout["charts"]);
    }
    // A billion samples: the message came at once (nothing was sampled), the figures
    // still show the paper's 29,001.
    page.click("grid-reset").await;
    tick().await;
    assert_eq!(page.text("grid-dt-message"), "");
    assert_eq!(page.text("trajectory-summary"), summary);
}
