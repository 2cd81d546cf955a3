//! The page's panels: one tab list (the WAI-ARIA tabs pattern) over parts that stay
//! mounted while hidden, so that what a student typed or chose in one survives a switch.

use leptos::prelude::*;
use wasm_bindgen::JsCast;

use super::language::tr;

/// One of the page's panels.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Panel {
    /// The workbench (with the model and exercise pickers and the statement).
    Work,
    /// The chain: its description, elementary matrices and numbers at the current time.
    Chain,
    /// Every step multiplied out.
    Symbolic,
    /// The workspace M reaches.
    Workspace,
    /// The chain editor.
    Editor,
    /// The MATLAB/Octave and Python scripts.
    Exports,
}

impl Panel {
    /// Its name in ids and test ids (`tab-<id>`, `panel-<id>`).
    #[must_use]
    pub fn id(self) -> &'static str {
        match self {
            Self::Work => "work",
            Self::Chain => "chain",
            Self::Symbolic => "symbolic",
            Self::Workspace => "workspace",
            Self::Editor => "editor",
            Self::Exports => "exports",
        }
    }

    /// Its tab's name, following the language switch.
    fn label(self) -> impl Fn() -> &'static str + Copy + Send + Sync + 'static {
        match self {
            Self::Work => tr("layout.tab.work"),
            Self::Chain => tr("layout.tab.chain"),
            Self::Symbolic => tr("layout.tab.symbolic"),
            Self::Workspace => tr("layout.tab.workspace"),
            Self::Editor => tr("layout.tab.editor"),
            Self::Exports => tr("layout.tab.exports"),
        }
    }

    /// A longer name, shown on hovering the tab.
    fn title(self) -> Option<impl Fn() -> &'static str + Copy + Send + Sync + 'static> {
        match self {
            Self::Editor => Some(tr("page.open_editor")),
            _ => None,
        }
    }
}

/// Where an arrow, Home or End key moves in a tab list of `len` tabs from `at`
/// (wrapping at the ends), or `None` for another key.
#[must_use]
pub fn tab_move(key: &str, at: usize, len: usize) -> Option<usize> {
    if len == 0 {
        return None;
    }
    match key {
        "ArrowRight" | "ArrowDown" => Some((at + 1) % len),
        "ArrowLeft" | "ArrowUp" => Some((at + len - 1) % len),
        "Home" => Some(0),
        "End" => Some(len - 1),
        _ => None,
    }
}

/// The tab list over `panels`; `selected` is the panel shown. Only the selected tab is in
/// the Tab order; the arrow keys, Home and End move between tabs and select them.
#[component]
pub fn PanelTabs(
    /// The panels, in the order of their tabs.
    panels: Vec<Panel>,
    /// The panel shown.
    selected: RwSignal<Panel>,
) -> impl IntoView {
    let all = StoredValue::new(panels.clone());
    let tabs = panels
        .into_iter()
        .enumerate()
        .map(|(i, p)| {
            let on_key = move |ev: leptos::ev::KeyboardEvent| {
                let len = all.with_value(Vec::len);
                let Some(next) = tab_move(&ev.key(), i, len) else {
                    return;
                };
                ev.prevent_default();
                let Some(panel) = all.with_value(|a| a.get(next).copied()) else {
                    return;
                };
                selected.set(panel);
                let tab = document()
                    .get_element_by_id(&format!("tab-{}", panel.id()))
                    .and_then(|e| e.dyn_into::<web_sys::HtmlElement>().ok());
                if let Some(tab) = tab {
                    let _ = tab.focus();
                }
            };
            view! {
                <button
                    type="button"
                    role="tab"
                    id=format!("tab-{}", p.id())
                    data-testid=format!("tab-{}", p.id())
                    aria-controls=format!("panel-{}", p.id())
                    aria-selected=move || (selected.get() == p).to_string()
                    tabindex=move || if selected.get() == p { "0" } else { "-1" }
                    title=p.title()
                    on:click=move |_| selected.set(p)
                    on:keydown=on_key
                >
                    {p.label()}
                </button>
            }
        })
        .collect_view();
    view! {
        <div class="tabs" role="tablist" aria-label=tr("layout.tabs_label")>{tabs}</div>
    }
}

/// The panel `panel`: kept on the page, hidden while another tab is selected.
#[component]
pub fn PanelBox(
    /// Which panel this is.
    panel: Panel,
    /// The panel shown.
    selected: RwSignal<Panel>,
    /// Its contents.
    children: Children,
) -> impl IntoView {
    view! {
        <div
            class="tab-panel"
            role="tabpanel"
            id=format!("panel-{}", panel.id())
            data-testid=format!("panel-{}", panel.id())
            aria-labelledby=format!("tab-{}", panel.id())
            tabindex="0"
            hidden=move || selected.get() != panel
        >
            {children()}
        </div>
    }
}
