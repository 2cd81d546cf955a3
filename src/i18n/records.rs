//! A catalogue file as records, one a line, that the catalogue reads without a TOML
//! parser: build.rs writes every file so (the page compiles English in), and the page's
//! reader of fetched files (a part of the wasm) turns their TOML into the same records.
//! build.rs includes this file by its path: it uses std and toml only.
//!
//! A record's fields are separated by tabs; in a text `\`, a tab and a line break are
//! written `\\`, `\t`, `\n`:
//! - `t key text`: a message;
//! - `c key form text`: one plural form of a counted message (its forms one after
//!   another);
//! - `s key`: a key whose text is rightly the same as the English one;
//! - `e message`: what could not be read of the file (the records before it were read).

use toml::de::{DeTable, DeValue};

/// The plural categories' names, as [`super::Plural::name`] gives them.
pub(crate) const PLURAL_NAMES: [&str; 4] = ["one", "few", "many", "other"];

/// The records of catalogue file `source` of `section`.
pub(crate) fn records(section: &str, source: &str) -> String {
    let mut out = String::with_capacity(source.len());
    if let Err(e) = add_file(&mut out, section, source) {
        push(&mut out, &["e", &e]);
    }
    out
}

fn push(out: &mut String, fields: &[&str]) {
    for (i, field) in fields.iter().enumerate() {
        if i > 0 {
            out.push('\t');
        }
        for c in field.chars() {
            match c {
                '\\' => out.push_str("\\\\"),
                '\t' => out.push_str("\\t"),
                '\n' => out.push_str("\\n"),
                c => out.push(c),
            }
        }
    }
    out.push('\n');
}

fn add_file(out: &mut String, section: &str, source: &str) -> Result<(), String> {
    let table = DeTable::parse(source).map_err(|e| e.to_string())?;
    for (key, value) in table.get_ref() {
        let (key, value): (&str, _) = (key.get_ref(), value.get_ref());
        if key == "same_as_english" {
            let keys = value
                .as_array()
                .ok_or("same_as_english: a list of keys is expected")?;
            for k in keys {
                let k = k
                    .get_ref()
                    .as_str()
                    .ok_or("same_as_english: a list of keys is expected")?;
                push(out, &["s", &format!("{section}.{k}")]);
            }
            continue;
        }
        add_value(out, &format!("{section}.{key}"), value)?;
    }
    Ok(())
}

fn add_value(out: &mut String, key: &str, value: &DeValue<'_>) -> Result<(), String> {
    match value {
        DeValue::String(text) => {
            let text: &str = text;
            push(out, &["t", key, text]);
            Ok(())
        }
        DeValue::Table(table) => {
            let is_counted = table.contains_key("other") || table.contains_key("many");
            if !is_counted {
                for (k, v) in table {
                    add_value(out, &format!("{key}.{}", k.get_ref()), v.get_ref())?;
                }
                return Ok(());
            }
            let mut forms = Vec::new();
            for (k, v) in table {
                let (k, v): (&str, _) = (k.get_ref(), v.get_ref());
                if !PLURAL_NAMES.contains(&k) {
                    return Err(format!(
                        "{key}: '{k}' is not a plural form (one, few, many, other)"
                    ));
                }
                let text = v
                    .as_str()
                    .ok_or_else(|| format!("{key}.{k}: a text is expected"))?;
                forms.push((k, text));
            }
            // A counted message is all there or not at all.
            for (k, text) in forms {
                push(out, &["c", key, k, text]);
            }
            Ok(())
        }
        _ => Err(format!(
            "{key}: a text or a table of plural forms is expected"
        )),
    }
}
