//! The translation catalogues: complete in every language, and every key the code asks
//! for is in them.

use std::collections::BTreeSet;
use std::path::Path;

use chainlab::i18n::{catalogue, english, placeholders, Catalogue, Entry, Language, SECTIONS};

fn read(language: Language) -> Catalogue {
    match Catalogue::read(language) {
        Ok(c) => c,
        Err((_, errors)) => {
            let all: Vec<String> = errors.iter().map(ToString::to_string).collect();
            panic!("{language}: {}", all.join("\n"))
        }
    }
}

fn texts(entry: &Entry) -> Vec<&str> {
    match entry {
        Entry::Text(t) => vec![t.as_str()],
        Entry::Counted(forms) => forms.values().map(String::as_str).collect(),
    }
}

#[test]
fn every_file_is_read_and_every_file_is_a_section() {
    for language in Language::ALL {
        let c = read(language);
        assert!(!c.entries().is_empty(), "{language}: no messages");
        let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("src/i18n")
            .join(language.code());
        let mut files: Vec<String> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        files.sort();
        let mut expected: Vec<String> = SECTIONS.iter().map(|s| format!("{s}.toml")).collect();
        expected.sort();
        assert_eq!(files, expected, "{}: files not compiled in", dir.display());
    }
}

#[test]
fn every_language_has_every_key_and_no_other() {
    let en: BTreeSet<&String> = english().entries().keys().collect();
    for language in [Language::Slovak, Language::Ukrainian] {
        let c = read(language);
        let keys: BTreeSet<&String> = c.entries().keys().collect();
        let missing: Vec<_> = en.difference(&keys).collect();
        let extra: Vec<_> = keys.difference(&en).collect();
        assert!(missing.is_empty(), "{language} lacks {missing:?}");
        assert!(
            extra.is_empty(),
            "{language} has keys English lacks: {extra:?}"
        );
    }
}

#[test]
fn counted_messages_give_exactly_the_forms_of_their_language() {
    for language in Language::ALL {
        let c = read(language);
        for (key, entry) in c.entries() {
            let english_is_counted = matches!(english().entries()[key], Entry::Counted(_));
            match entry {
                Entry::Counted(forms) => {
                    assert!(
                        english_is_counted,
                        "{language} {key}: counted, English is not"
                    );
                    let given: Vec<_> = forms.keys().copied().collect();
                    assert_eq!(given, language.plural_forms(), "{language} {key}");
                }
                Entry::Text(_) => {
                    assert!(!english_is_counted, "{language} {key}: English is counted");
                }
            }
        }
    }
}

#[test]
fn translations_keep_the_placeholders() {
    for language in [Language::Slovak, Language::Ukrainian] {
        let c = read(language);
        for (key, entry) in c.entries() {
            let english_entry = &english().entries()[key];
            let mut allowed: BTreeSet<&str> = texts(english_entry)
                .into_iter()
                .flat_map(placeholders)
                .collect();
            if let Entry::Text(t) = english_entry {
                // A text is filled with exactly its placeholders: none may be lost.
                let wanted: BTreeSet<&str> = placeholders(t).into_iter().collect();
                let given: BTreeSet<&str> =
                    texts(entry).into_iter().flat_map(placeholders).collect();
                assert_eq!(given, wanted, "{language} {key}");
            } else {
                // A counted form may leave out the number ("one step": "jeden krok").
                allowed.insert("n");
                for text in texts(entry) {
                    for p in placeholders(text) {
                        assert!(allowed.contains(p), "{language} {key}: unknown {{{p}}}");
                    }
                }
            }
        }
    }
}

#[test]
fn nothing_is_left_in_english_unless_marked() {
    for language in [Language::Slovak, Language::Ukrainian] {
        let c = read(language);
        for key in c.same_as_english() {
            assert!(
                c.entries().contains_key(key),
                "{language}: same_as_english names no key {key}"
            );
        }
        for (key, entry) in c.entries() {
            if texts(entry) == texts(&english().entries()[key]) {
                assert!(
                    c.same_as_english().contains(key),
                    "{language} {key}: still in English (translate it, or list it in same_as_english)"
                );
            }
        }
    }
}

/// Every string literal the code passes as a catalogue key (`tr("..")`, `msg("..")`, `.text("..")`,
/// `.fill("..", ..)`, `.count("..", ..)`), with the file it is in.
fn keys_in_code() -> Vec<(String, String)> {
    let mut found = Vec::new();
    let mut stack = vec![Path::new(env!("CARGO_MANIFEST_DIR")).join("src")];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                stack.push(path);
                continue;
            }
            if path.extension().is_none_or(|e| e != "rs") {
                continue;
            }
            let source = std::fs::read_to_string(&path).unwrap();
            for call in ["tr(", "msg(", "text(", "fill(", "count("] {
                let mut from = 0;
                while let Some(at) = source[from..].find(call) {
                    let start = from + at;
                    from = start + call.len();
                    let before = source[..start].chars().next_back();
                    // `tr(` and `msg(` must be whole names; `text(`, `fill(`, `count(` a method.
                    let whole = match call {
                        "tr(" | "msg(" => before.is_none_or(|c| !(c.is_alphanumeric() || c == '_')),
                        _ => before == Some('.'),
                    };
                    // The key may be on the next line (rustfmt breaks long calls).
                    let rest = source[from..].trim_start();
                    let Some(literal) = rest.strip_prefix('"') else {
                        continue;
                    };
                    let Some(len) = literal.find('"') else {
                        continue;
                    };
                    let key = &literal[..len];
                    if whole && key.contains('.') && !key.contains(' ') {
                        found.push((key.to_string(), path.display().to_string()));
                    }
                }
            }
        }
    }
    found
}

#[test]
fn every_key_the_code_asks_for_exists_and_every_key_is_asked_for() {
    let used = keys_in_code();
    assert!(used.len() > 50, "the scan found only {} keys", used.len());
    let missing: Vec<_> = used
        .iter()
        .filter(|(k, _)| !english().entries().contains_key(k))
        .collect();
    assert!(
        missing.is_empty(),
        "keys not in the English catalogue: {missing:?}"
    );
    let used: BTreeSet<&str> = used.iter().map(|(k, _)| k.as_str()).collect();
    let unused: Vec<_> = english()
        .entries()
        .keys()
        .filter(|k| !used.contains(k.as_str()))
        .collect();
    assert!(unused.is_empty(), "keys no code asks for: {unused:?}");
}

#[test]
fn slovak_and_ukrainian_plurals_follow_cldr() {
    let sk: Vec<_> = (0..6).map(|n| Language::Slovak.plural(n).name()).collect();
    assert_eq!(sk, ["other", "one", "few", "few", "few", "other"]);
    let uk: Vec<_> = [1, 2, 5, 11, 12, 21, 22, 25, 101, 111]
        .into_iter()
        .map(|n| Language::Ukrainian.plural(n).name())
        .collect();
    assert_eq!(
        uk,
        ["one", "few", "many", "many", "many", "one", "few", "many", "one", "many"]
    );
    assert_eq!(
        catalogue(Language::English).list(&["a".into(), "b".into()]),
        "a and b"
    );
}

#[test]
fn the_static_shell_says_what_the_page_will_say_in_every_language() {
    // www/index.html paints the subtitle before the wasm arrives, in English and, from a
    // small table of its own, in the others: each must be the catalogue's page.subtitle,
    // or the page's header changes its words when it mounts.
    let html =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("www/index.html"))
            .unwrap();
    for language in Language::ALL {
        let subtitle = catalogue(language).text("page.subtitle");
        let found = match language {
            Language::English => html.contains(&format!(">{subtitle}</p>")),
            _ => html.contains(&format!(
                "{}: [\"{}\"",
                language.code(),
                subtitle.replace('"', "\\\"")
            )),
        };
        assert!(
            found,
            "www/index.html's shell has not the {language} page.subtitle: {subtitle}"
        );
    }
}

/// `table`'s messages under `prefix`, as the catalogue files mean them: a text, a table
/// of plural forms (it has `other` or `many`), or a table of more messages.
fn flatten(prefix: &str, table: &toml::Table, into: &mut Vec<(String, Entry)>) {
    for (key, value) in table {
        let key = format!("{prefix}.{key}");
        match value {
            toml::Value::String(text) => into.push((key, Entry::Text(text.clone()))),
            toml::Value::Table(t) if t.contains_key("other") || t.contains_key("many") => {
                let forms = t
                    .iter()
                    .map(|(form, text)| {
                        let plural = chainlab::i18n::Plural::ALL
                            .into_iter()
                            .find(|p| p.name() == form)
                            .unwrap_or_else(|| panic!("{key}: {form}"));
                        (plural, text.as_str().unwrap().to_string())
                    })
                    .collect();
                into.push((key, Entry::Counted(forms)));
            }
            toml::Value::Table(t) => flatten(&key, t, into),
            other => panic!("{key}: {other:?}"),
        }
    }
}

#[test]
fn the_compiled_in_messages_are_the_files_messages() {
    // The catalogue reads build.rs's records of the files: the same messages as the TOML
    // files read by toml's own reader (every language, every key, every form).
    for language in Language::ALL {
        let c = read(language);
        let mut from_files = Vec::new();
        let mut same = Vec::new();
        for section in SECTIONS {
            let path = Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("src/i18n")
                .join(language.code())
                .join(format!("{section}.toml"));
            let mut table: toml::Table =
                toml::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
            if let Some(keys) = table.remove("same_as_english") {
                for k in keys.as_array().unwrap() {
                    same.push(format!("{section}.{}", k.as_str().unwrap()));
                }
            }
            flatten(section, &table, &mut from_files);
        }
        let from_files: std::collections::BTreeMap<String, Entry> =
            from_files.into_iter().collect();
        assert_eq!(c.entries(), &from_files, "{language}");
        assert_eq!(c.same_as_english(), same.as_slice(), "{language}");
    }
}
