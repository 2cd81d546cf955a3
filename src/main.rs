//! The web page's entry point: installs the panic hook and mounts [`chainlab::ui::App`],
//! or the bench page ([`chainlab::bench_page::BenchPage`]) when the URL has `?bench`.
//! Built for wasm32 by Trunk (see `www/index.html` and `Trunk.toml`).
//!
//! A course site that imports the module for its functions (`chainlab.js`,
//! `docs/javascript.md`) gets no page mounted into its own: only a document with
//! `<meta name="chainlab-page">` (Chainlab's `index.html`) is Chainlab's page.

#[cfg(target_arch = "wasm32")]
fn main() {
    chainlab::ui::install_panic_notice();
    let ours = web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.query_selector("meta[name=chainlab-page]").ok().flatten())
        .is_some();
    if !ours {
        return;
    }
    let search = web_sys::window()
        .and_then(|w| w.location().search().ok())
        .unwrap_or_default();
    if search
        .trim_start_matches('?')
        .split('&')
        .any(|p| p == "bench")
    {
        chainlab::bench_page::mount(mounted);
        return;
    }
    // The page opens in its language: English is compiled in, another one is fetched
    // first (the shell says "loading" in that language meanwhile); and on the exercise
    // its address names, with the exercise reader's part of the wasm and the exercise's
    // file fetched first too (www/index.html asked for the file already).
    let language = chainlab::ui::asked_language();
    let exercise = exercise_address();
    if chainlab::i18n::is_available(language)
        && exercise.is_none()
        && !chainlab::ui::lms::wanted(&search)
        && !chainlab::ui::local_store::holds_stored_text()
    {
        leptos::mount::mount_to_body(chainlab::ui::App);
        mounted();
    } else {
        wasm_bindgen_futures::spawn_local(async move {
            if let Some(reference) = exercise {
                chainlab::ui::prefetch_exercise(&reference).await;
            }
            chainlab::ui::load_language(language).await;
            // Inside an LMS: its glue, a part of the wasm (src/ui/lms.rs).
            chainlab::ui::lms::load(&search).await;
            // Work or a draft stored (or an LMS's work to be): their readers, a part of
            // the wasm (src/ui/local_store.rs).
            let lms = chainlab::ui::lms::wanted(&search);
            let _ = chainlab::ui::local_store::load_readers(lms).await;
            leptos::mount::mount_to_body(chainlab::ui::App);
            mounted();
        });
    }
}

/// The exercise the address asks for: a share link's in its fragment, else a file's
/// (`?exercise=`).
#[cfg(target_arch = "wasm32")]
fn exercise_address() -> Option<chainlab::exercise::address::ExerciseRef> {
    let location = web_sys::window()?.location();
    let (address, _) = chainlab::exercise::address::read(
        &location.search().unwrap_or_default(),
        &location.hash().unwrap_or_default(),
    );
    address.exercise
}

/// The static shell of index.html has been painted while the wasm loaded; the page is
/// mounted now (Leptos renders synchronously), so the shell goes.
#[cfg(target_arch = "wasm32")]
fn mounted() {
    if let Some(shell) = web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.get_element_by_id("shell"))
    {
        shell.remove();
    }
}

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    println!(
        "chainlab-web is the web page: build it with `trunk build --release` (output in dist/) \
         or serve it with `trunk serve`; the command-line tool is `chainlab`"
    );
}
