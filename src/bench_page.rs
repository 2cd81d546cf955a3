//! The bench page, `index.html?bench`: times [`crate::bench::cases`] in the browser with
//! `performance.now()` and shows the results, as a table and as JSON in
//! `<pre id="bench-json">` for `scripts/bench-browser.mjs` to read.

use leptos::prelude::*;

use crate::bench::{cases, measure, Stats};

/// Runs every case once the page is shown, then lists the medians against the goals.
#[component]
pub fn BenchPage() -> impl IntoView {
    let results = RwSignal::new(None::<Vec<Stats>>);
    // Let the "running" text paint before the (blocking) runs.
    set_timeout(
        move || {
            let performance = web_sys::window().and_then(|w| w.performance());
            let now = move || performance.as_ref().map_or(0.0, web_sys::Performance::now);
            let stats = cases()
                .iter_mut()
                .map(|case| measure(case, &now, 15, 1000.0))
                .collect();
            results.set(Some(stats));
        },
        std::time::Duration::from_millis(50),
    );
    let rows = move || {
        results.get().map(|all| {
            all.into_iter()
                .map(|s| {
                    let verdict = match s.goal_ms {
                        Some(g) if s.median_ms <= g => format!("≤ {g} ms ✓"),
                        Some(g) => format!("≤ {g} ms ✗"),
                        None => String::new(),
                    };
                    view! {
                        <tr>
                            <td>{s.name.clone()}</td>
                            <td>{format!("{:.3}", s.median_ms)}</td>
                            <td>{format!("{:.3}", s.min_ms)}</td>
                            <td>{s.runs}</td>
                            <td>{verdict}</td>
                        </tr>
                    }
                })
                .collect_view()
        })
    };
    let json = move || {
        results
            .get()
            .map(|all| serde_json::to_string_pretty(&all).unwrap_or_default())
    };
    view! {
        <main>
            <h1>"Chainlab bench"</h1>
            <p>{move || if results.with(Option::is_some) { "Done." } else { "Running…" }}</p>
            <table class="bench">
                <thead>
                    <tr><th>"case"</th><th>"median [ms]"</th><th>"min [ms]"</th><th>"runs"</th><th>"goal"</th></tr>
                </thead>
                <tbody>{rows}</tbody>
            </table>
            <pre id="bench-json">{json}</pre>
        </main>
    }
}
