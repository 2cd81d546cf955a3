//! The invariants of docs/architecture.md that the source itself can show: no import
//! cycle between the crate's top-level modules, the core imports no UI crate, and the
//! numeric core has no text in a language.
//!
//! The graph is read from `src/**/*.rs` (the library; `src/bin/` is a crate of its own)
//! with comments, string and character literals left out: an edge `a → b` is a path
//! `crate::b…` (or `super::…` climbing to the root, or `crate::{b, …}`) in a file of `a`.
//! Items under `#[cfg(test)]` are left out too: a unit test may load a built-in model
//! from any layer, as a dev-dependency may close a cycle between crates.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};

/// The crates of the page: only `ui`, `js_api`, `bench_page`, `src/main.rs` (and the
/// canvas backends of `plot`), all built for wasm32 only, may use them.
const UI_CRATES: [&str; 8] = [
    "leptos",
    "web_sys",
    "js_sys",
    "wasm_bindgen",
    "wasm_bindgen_futures",
    "plotters_canvas",
    "plotters_backend",
    "console_error_panic_hook",
];

/// The top-level modules that are the page (`src/main.rs`, its entry point, is a
/// binary of its own).
const UI_MODULES: [&str; 3] = ["ui", "js_api", "bench_page"];

/// Files of core modules that draw on the page's canvas (through plotters, or a path in one
/// call): declared only for wasm32 (checked below), so the native core never sees them.
const WASM_ONLY_FILES: [&str; 3] = [
    "plot/canvas.rs",
    "plot/hairline_canvas.rs",
    "plot/polyline.rs",
];

#[derive(Debug, Clone, PartialEq, Eq)]
enum Token {
    Ident(String),
    Punct(char),
    /// A string literal's text as written (escapes not resolved).
    Str(String),
}

/// The tokens of Rust source that matter here: identifiers, punctuation and string
/// literals, with comments, character literals, lifetimes and numbers dropped. Each
/// token carries its line.
fn tokens(src: &str) -> Vec<(Token, usize)> {
    let chars: Vec<char> = src.chars().collect();
    let mut out = Vec::new();
    let mut line = 1;
    let mut i = 0;
    let n = chars.len();
    let count_lines = |from: usize, to: usize, line: &mut usize| {
        *line += chars[from..to].iter().filter(|&&c| c == '\n').count();
    };
    while i < n {
        let c = chars[i];
        if c == '\n' {
            line += 1;
            i += 1;
        } else if c.is_whitespace() {
            i += 1;
        } else if c == '/' && chars.get(i + 1) == Some(&'/') {
            while i < n && chars[i] != '\n' {
                i += 1;
            }
        } else if c == '/' && chars.get(i + 1) == Some(&'*') {
            let start = i;
            let mut depth = 0;
            while i < n {
                if chars[i] == '/' && chars.get(i + 1) == Some(&'*') {
                    depth += 1;
                    i += 2;
                } else if chars[i] == '*' && chars.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    i += 1;
                }
            }
            count_lines(start, i.min(n), &mut line);
        } else if c == '"' {
            let start = i;
            let at = line;
            i += 1;
            while i < n && chars[i] != '"' {
                i += if chars[i] == '\\' { 2 } else { 1 };
            }
            i += 1;
            let end = i.min(n);
            count_lines(start, end, &mut line);
            let text: String = chars[start + 1..end.saturating_sub(1).max(start + 1)]
                .iter()
                .collect();
            out.push((Token::Str(text), at));
        } else if (c == 'r' || c == 'b') && raw_string_start(&chars[i..]).is_some() {
            let (prefix, hashes) = raw_string_start(&chars[i..]).unwrap_or((0, 0));
            let start = i;
            let at = line;
            i += prefix;
            let body = i;
            let mut body_end = n;
            while i < n {
                if chars[i] == '"'
                    && chars[i + 1..]
                        .iter()
                        .take(hashes)
                        .filter(|&&h| h == '#')
                        .count()
                        == hashes
                {
                    body_end = i;
                    i += 1 + hashes;
                    break;
                }
                i += 1;
            }
            count_lines(start, i.min(n), &mut line);
            out.push((Token::Str(chars[body..body_end].iter().collect()), at));
        } else if c == 'b' && chars.get(i + 1) == Some(&'"') {
            i += 1; // the string itself on the next turn
        } else if c == '\'' {
            // A character literal ('a', '\n', '\u{7f}', b'x' is handled as ident + this)
            // or a lifetime ('a, 'static).
            if chars.get(i + 1) == Some(&'\\') {
                i += 2;
                while i < n && chars[i] != '\'' {
                    i += 1;
                }
                i += 1;
            } else if chars.get(i + 2) == Some(&'\'') {
                i += 3;
            } else {
                i += 1;
                while i < n && (chars[i].is_alphanumeric() || chars[i] == '_') {
                    i += 1;
                }
            }
        } else if c.is_ascii_digit() {
            while i < n && (chars[i].is_alphanumeric() || chars[i] == '_' || chars[i] == '.') {
                if chars[i] == '.' && !chars.get(i + 1).is_some_and(char::is_ascii_digit) {
                    break;
                }
                i += 1;
            }
        } else if c.is_alphabetic() || c == '_' {
            let start = i;
            while i < n && (chars[i].is_alphanumeric() || chars[i] == '_') {
                i += 1;
            }
            let word: String = chars[start..i].iter().collect();
            // b'x': a byte literal, not the ident `b` and a lifetime.
            if word == "b" && chars.get(i) == Some(&'\'') {
                continue;
            }
            out.push((Token::Ident(word), line));
        } else {
            out.push((Token::Punct(c), line));
            i += 1;
        }
    }
    out
}

/// `r"`, `r#"`, `br##"`, …: the length of the opening and the number of `#`.
fn raw_string_start(chars: &[char]) -> Option<(usize, usize)> {
    let mut i = 0;
    if chars.first() == Some(&'b') {
        i += 1;
    }
    if chars.get(i) != Some(&'r') {
        return None;
    }
    i += 1;
    let mut hashes = 0;
    while chars.get(i) == Some(&'#') {
        hashes += 1;
        i += 1;
    }
    (chars.get(i) == Some(&'"')).then_some((i + 1, hashes))
}

fn is_punct(t: Option<&(Token, usize)>, c: char) -> bool {
    matches!(t, Some((Token::Punct(p), _)) if *p == c)
}

fn ident(t: Option<&(Token, usize)>) -> Option<&str> {
    match t {
        Some((Token::Ident(s), _)) => Some(s),
        _ => None,
    }
}

/// Whether `tokens[i..]` starts with `::`.
fn path_sep(tokens: &[(Token, usize)], i: usize) -> bool {
    is_punct(tokens.get(i), ':') && is_punct(tokens.get(i + 1), ':')
}

/// The attribute starting at `tokens[i]` (`#[…]` or `#![…]`): its tokens inside the
/// brackets and the index after it, or `None` if there is no attribute there.
fn attribute(tokens: &[(Token, usize)], i: usize) -> Option<(Vec<Token>, usize)> {
    if !is_punct(tokens.get(i), '#') {
        return None;
    }
    let open = if is_punct(tokens.get(i + 1), '!') {
        i + 2
    } else {
        i + 1
    };
    if !is_punct(tokens.get(open), '[') {
        return None;
    }
    let mut depth = 0;
    for (j, (t, _)) in tokens.iter().enumerate().skip(open) {
        match t {
            Token::Punct('[') => depth += 1,
            Token::Punct(']') => {
                depth -= 1;
                if depth == 0 {
                    let inside = tokens[open + 1..j].iter().map(|(t, _)| t.clone()).collect();
                    return Some((inside, j + 1));
                }
            }
            _ => {}
        }
    }
    None
}

/// The attribute's tokens as text: `cfg(target_arch="wasm32")`.
fn attribute_text(attr: &[Token]) -> String {
    attr.iter()
        .map(|t| match t {
            Token::Ident(s) => s.clone(),
            Token::Punct(c) => c.to_string(),
            Token::Str(s) => format!("{s:?}"),
        })
        .collect()
}

fn is_cfg_test(attr: &[Token]) -> bool {
    attribute_text(attr) == "cfg(test)"
}

/// The index just after the item starting at `tokens[i]`: at the `;` that ends it, or
/// after its brace group (and a `;` right after it).
fn item_end(tokens: &[(Token, usize)], mut i: usize) -> usize {
    let mut depth = 0i32;
    while i < tokens.len() {
        match &tokens[i].0 {
            Token::Punct('(' | '[') => depth += 1,
            Token::Punct(')' | ']') => depth -= 1,
            Token::Punct('{') => depth += 1,
            Token::Punct('}') => {
                depth -= 1;
                if depth == 0 {
                    if is_punct(tokens.get(i + 1), ';') {
                        return i + 2;
                    }
                    return i + 1;
                }
            }
            Token::Punct(';') if depth == 0 => return i + 1,
            _ => {}
        }
        i += 1;
    }
    i
}

/// A file's tokens with the items under `#[cfg(test)]` removed (`None` when the whole
/// file is, by an inner `#![cfg(test)]`).
fn without_tests(tokens: Vec<(Token, usize)>) -> Option<Vec<(Token, usize)>> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < tokens.len() {
        if let Some((attr, after)) = attribute(&tokens, i) {
            if is_cfg_test(&attr) {
                if is_punct(tokens.get(i + 1), '!') {
                    return None;
                }
                // Skip any further attributes of the same item, then the item.
                let mut j = after;
                while let Some((_, next)) = attribute(&tokens, j) {
                    j = next;
                }
                i = item_end(&tokens, j);
                continue;
            }
            out.extend_from_slice(&tokens[i..after]);
            i = after;
            continue;
        }
        out.push(tokens[i].clone());
        i += 1;
    }
    Some(out)
}

/// A library file: its top-level module and its depth in the module tree
/// (`src/plot/draw.rs` is `plot`, depth 2; `src/plot/mod.rs` is depth 1).
struct SourceFile {
    path: PathBuf,
    /// relative to src/, with `/`
    relative: String,
    top: String,
    depth: usize,
}

/// Every .rs file under `dir`, in a stable order.
fn rust_files(dir: &Path) -> Vec<PathBuf> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        let mut entries: Vec<PathBuf> = fs::read_dir(dir)
            .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
            .map(|e| e.unwrap().path())
            .collect();
        entries.sort();
        for p in entries {
            if p.is_dir() {
                walk(&p, out);
            } else if p.extension().is_some_and(|e| e == "rs") {
                out.push(p);
            }
        }
    }
    let mut paths = Vec::new();
    walk(dir, &mut paths);
    paths
}

fn library_files(src: &Path) -> Vec<SourceFile> {
    rust_files(src)
        .into_iter()
        .filter_map(|path| {
            let relative = path
                .strip_prefix(src)
                .unwrap()
                .to_string_lossy()
                .replace('\\', "/");
            let parts: Vec<&str> = relative.split('/').collect();
            let top = parts[0].trim_end_matches(".rs").to_string();
            // The crate root, and the binaries (crates of their own).
            if top == "lib" || top == "bin" || top == "main" {
                return None;
            }
            let last = *parts.last().unwrap();
            let depth = parts.len() - usize::from(last == "mod.rs" && parts.len() > 1);
            Some(SourceFile {
                path,
                relative,
                top,
                depth,
            })
        })
        .collect()
}

/// One use of another top-level module: where, and which.
#[derive(Debug, Clone)]
struct Use {
    to: String,
    line: usize,
}

/// The top-level modules `tokens` of a file at `depth` refer to.
fn uses(tokens: &[(Token, usize)], depth: usize) -> Vec<Use> {
    let mut out = Vec::new();
    // The depth of inline modules (`mod name { … }`) around each brace.
    let mut braces: Vec<bool> = Vec::new();
    let inline_depth = |braces: &Vec<bool>| braces.iter().filter(|&&m| m).count();
    let mut i = 0;
    while i < tokens.len() {
        match &tokens[i].0 {
            Token::Punct('{') => {
                let is_mod = i >= 2
                    && ident(tokens.get(i - 2)) == Some("mod")
                    && ident(tokens.get(i - 1)).is_some();
                braces.push(is_mod);
            }
            Token::Punct('}') => {
                braces.pop();
            }
            Token::Ident(w) if w == "crate" && path_sep(tokens, i + 1) => {
                let line = tokens[i].1;
                if let Some(name) = ident(tokens.get(i + 3)) {
                    out.push(Use {
                        to: name.to_string(),
                        line,
                    });
                } else if is_punct(tokens.get(i + 3), '{') {
                    // crate::{a, b::c, …}: the first name of each part at this level.
                    let mut j = i + 4;
                    let mut level = 0;
                    let mut at_start = true;
                    while j < tokens.len() {
                        match &tokens[j].0 {
                            Token::Punct('{') => level += 1,
                            Token::Punct('}') if level == 0 => break,
                            Token::Punct('}') => level -= 1,
                            Token::Punct(',') if level == 0 => at_start = true,
                            Token::Ident(name) if level == 0 && at_start => {
                                out.push(Use {
                                    to: name.clone(),
                                    line: tokens[j].1,
                                });
                                at_start = false;
                            }
                            _ => {}
                        }
                        j += 1;
                    }
                }
            }
            Token::Ident(w) if w == "super" && !(i >= 2 && path_sep(tokens, i - 2)) => {
                // super::super::…::name: climbs to the root after `depth` steps.
                let mut climbs = 0;
                let mut j = i;
                while ident(tokens.get(j)) == Some("super") && path_sep(tokens, j + 1) {
                    climbs += 1;
                    j += 3;
                }
                if climbs >= depth + inline_depth(&braces) {
                    if let Some(name) = ident(tokens.get(j)) {
                        out.push(Use {
                            to: name.to_string(),
                            line: tokens[i].1,
                        });
                    }
                }
            }
            _ => {}
        }
        i += 1;
    }
    out
}

/// Whether `tokens` name a UI crate as the start of a path (`leptos::…`, `use web_sys;`,
/// `extern crate leptos`): the first line where, if any.
fn ui_crate_use(tokens: &[(Token, usize)]) -> Option<(String, usize)> {
    for (i, (t, line)) in tokens.iter().enumerate() {
        let Token::Ident(w) = t else { continue };
        if !UI_CRATES.contains(&w.as_str()) {
            continue;
        }
        let after_path = i >= 2 && path_sep(tokens, i - 2);
        let starts_path = path_sep(tokens, i + 1);
        let used = ident(tokens.get(i.wrapping_sub(1))) == Some("use")
            || ident(tokens.get(i.wrapping_sub(1))) == Some("crate");
        if !after_path && (starts_path || used) {
            return Some((w.clone(), *line));
        }
    }
    None
}

struct Crate {
    files: Vec<(SourceFile, Vec<(Token, usize)>)>,
    modules: BTreeSet<String>,
}

fn src_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

fn read_crate() -> Crate {
    let mut files = Vec::new();
    for f in library_files(&src_dir()) {
        let text = fs::read_to_string(&f.path).unwrap_or_else(|e| panic!("{}: {e}", f.relative));
        if let Some(t) = without_tests(tokens(&text)) {
            files.push((f, t));
        }
    }
    let modules = files.iter().map(|(f, _)| f.top.clone()).collect();
    Crate { files, modules }
}

/// Module → module → the first place of the use (file:line).
fn graph(krate: &Crate) -> BTreeMap<String, BTreeMap<String, String>> {
    let mut g: BTreeMap<String, BTreeMap<String, String>> = BTreeMap::new();
    for m in &krate.modules {
        g.entry(m.clone()).or_default();
    }
    for (f, t) in &krate.files {
        for u in uses(t, f.depth) {
            if u.to != f.top && krate.modules.contains(&u.to) {
                g.entry(f.top.clone())
                    .or_default()
                    .entry(u.to)
                    .or_insert_with(|| format!("src/{}:{}", f.relative, u.line));
            }
        }
    }
    g
}

/// A cycle of `g`, as the modules along it (the first repeated at the end), if any.
fn find_cycle(g: &BTreeMap<String, BTreeMap<String, String>>) -> Option<Vec<String>> {
    #[derive(Clone, Copy, PartialEq)]
    enum Mark {
        New,
        Open,
        Done,
    }
    fn visit(
        v: &str,
        g: &BTreeMap<String, BTreeMap<String, String>>,
        marks: &mut BTreeMap<String, Mark>,
        path: &mut Vec<String>,
    ) -> Option<Vec<String>> {
        marks.insert(v.to_string(), Mark::Open);
        path.push(v.to_string());
        for w in g.get(v).into_iter().flat_map(BTreeMap::keys) {
            match marks.get(w).copied().unwrap_or(Mark::New) {
                Mark::Open => {
                    let start = path.iter().position(|p| p == w).unwrap_or(0);
                    let mut cycle = path[start..].to_vec();
                    cycle.push(w.clone());
                    return Some(cycle);
                }
                Mark::New => {
                    if let Some(c) = visit(w, g, marks, path) {
                        return Some(c);
                    }
                }
                Mark::Done => {}
            }
        }
        path.pop();
        marks.insert(v.to_string(), Mark::Done);
        None
    }
    let mut marks = BTreeMap::new();
    for v in g.keys() {
        if marks.get(v).copied().unwrap_or(Mark::New) == Mark::New {
            if let Some(c) = visit(v, g, &mut marks, &mut Vec::new()) {
                return Some(c);
            }
        }
    }
    None
}

fn describe(cycle: &[String], g: &BTreeMap<String, BTreeMap<String, String>>) -> String {
    let mut s = cycle.join(" → ");
    for pair in cycle.windows(2) {
        s.push_str(&format!(
            "\n  {} → {} at {}",
            pair[0], pair[1], g[&pair[0]][&pair[1]]
        ));
    }
    s
}

#[test]
fn no_import_cycle_between_top_level_modules() {
    let krate = read_crate();
    let g = graph(&krate);
    // The graph is read at all: the layers of docs/architecture.md are there.
    for (from, to) in [
        ("kinematics", "expr"),
        ("symbolic", "kinematics"),
        ("symbolic", "steps"),
        ("check", "symbolic"),
        ("check", "steps"),
        ("exercise", "check"),
        ("workbench", "check"),
        ("ui", "workbench"),
    ] {
        assert!(g[from].contains_key(to), "{from} → {to} not found: {g:#?}");
    }
    if let Some(cycle) = find_cycle(&g) {
        panic!("an import cycle between modules: {}", describe(&cycle, &g));
    }
}

/// docs/architecture.md: a file that grows past this is split by job, as `model/draft/`.
const MOST_LINES: usize = 900;

#[test]
fn no_source_file_is_longer_than_the_architecture_allows() {
    // The whole of src/, binaries and tests in it included.
    let paths = rust_files(&src_dir());
    assert!(paths.len() > 200, "src/ read: {} files", paths.len());
    let long: Vec<String> = paths
        .iter()
        .filter_map(|p| {
            let lines = fs::read_to_string(p).unwrap().lines().count();
            (lines > MOST_LINES).then(|| format!("{} ({lines} lines)", p.display()))
        })
        .collect();
    assert!(long.is_empty(), "longer than {MOST_LINES} lines: {long:?}");
}

#[test]
fn the_core_imports_no_ui_crate() {
    let krate = read_crate();
    let mut checked = 0;
    for (f, t) in &krate.files {
        if UI_MODULES.contains(&f.top.as_str()) || WASM_ONLY_FILES.contains(&f.relative.as_str()) {
            continue;
        }
        checked += 1;
        if let Some((name, line)) = ui_crate_use(t) {
            panic!(
                "src/{}:{line} uses {name}, a crate of the page: the core (docs/architecture.md) imports no UI crate",
                f.relative
            );
        }
    }
    assert!(checked > 100, "only {checked} core files read");
    // The page's modules, and the canvas backends of plot, exist only in the wasm32 build.
    for (parent, module) in [
        ("lib.rs", "ui"),
        ("lib.rs", "js_api"),
        ("lib.rs", "bench_page"),
        ("plot/mod.rs", "canvas"),
        ("plot/mod.rs", "hairline_canvas"),
    ] {
        let text = fs::read_to_string(src_dir().join(parent)).unwrap();
        assert!(
            declared_for_wasm_only(&tokens(&text), module),
            "src/{parent} declares `mod {module}` without #[cfg(target_arch = \"wasm32\")]"
        );
    }
}

/// Names in the numeric core that would be words for a reader in a language: a model's
/// title and description in other languages live with the model files (`model::Model`),
/// and the core's messages are catalogue keys, rendered above it.
const LANGUAGE_NAMES: [&str; 4] = ["Language", "Wording", "translations", "Catalogue"];

#[test]
fn the_numeric_core_has_no_text_in_a_language() {
    let krate = read_crate();
    let mut checked = 0;
    for (f, t) in &krate.files {
        if f.top != "kinematics" {
            continue;
        }
        checked += 1;
        for (token, line) in t {
            if let Token::Ident(w) = token {
                assert!(
                    !LANGUAGE_NAMES.contains(&w.as_str()),
                    "src/{}:{line} names {w}: the numeric core (docs/architecture.md) has no text in a language",
                    f.relative
                );
            }
        }
    }
    assert!(checked > 5, "only {checked} files of kinematics read");
}

/// Whether `mod module;` in `tokens` carries `#[cfg(target_arch = "wasm32")]`.
fn declared_for_wasm_only(tokens: &[(Token, usize)], module: &str) -> bool {
    let mut wasm_only = false;
    let mut i = 0;
    while i < tokens.len() {
        if let Some((attr, after)) = attribute(tokens, i) {
            wasm_only |= attribute_text(&attr) == "cfg(target_arch=\"wasm32\")";
            i = after;
            continue;
        }
        let at = if ident(tokens.get(i)) == Some("pub") {
            i + 1
        } else {
            i
        };
        if ident(tokens.get(at)) == Some("mod") && ident(tokens.get(at + 1)) == Some(module) {
            return wasm_only;
        }
        wasm_only = false;
        i += 1;
    }
    false
}

#[test]
fn the_reader_sees_what_it_should() {
    let src = r##"
        use crate::expr::parse; // crate::ui in a comment
        /* crate::ui /* nested */ crate::ui */
        const S: &str = "crate::ui"; const R: &str = r#"crate::ui "quoted""#;
        const C: char = '"'; fn f<'a>(x: &'a str) -> char { 'x' }
        use crate::{kinematics::Chain, model};
        mod inner { use super::super::scene::Pose; }
        #[cfg(test)]
        mod tests { use crate::ui::App; }
        #[cfg(not(test))]
        use crate::report::Report;
        fn g() { leptos::mount(); }
    "##;
    let t = without_tests(tokens(src)).unwrap();
    let used: Vec<String> = uses(&t, 1).into_iter().map(|u| u.to).collect();
    assert_eq!(used, ["expr", "kinematics", "model", "scene", "report"]);
    assert_eq!(ui_crate_use(&t), Some(("leptos".to_string(), 12)));
    assert!(without_tests(tokens("#![cfg(test)]\nuse crate::ui;")).is_none());

    let mut g: BTreeMap<String, BTreeMap<String, String>> = BTreeMap::new();
    for (a, b) in [("a", "b"), ("b", "c"), ("c", "a"), ("c", "d")] {
        g.entry(a.into())
            .or_default()
            .insert(b.into(), format!("src/{a}.rs:1"));
    }
    let cycle = find_cycle(&g).unwrap();
    assert_eq!(cycle, ["a", "b", "c", "a"]);
    assert!(describe(&cycle, &g).contains("c → a at src/c.rs:1"));
    g.get_mut("c").unwrap().remove("a");
    assert_eq!(find_cycle(&g), None);
}
