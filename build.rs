//! 1. The catalogue's files (`src/i18n/<code>/<section>.toml`) as records the catalogue
//!    reads without a TOML parser (src/i18n/records.rs), in `$OUT_DIR/i18n/<code>/`:
//!    `src/i18n/catalogue.rs` compiles them in.
//! 2. With the `split` feature, the page (`chainlab-web`, wasm32) is linked with its
//!    relocations kept: the splitter (scripts/build/split.mjs) needs them to move functions
//!    into other modules. As a link argument of that binary only, nothing else is rebuilt.

use std::path::Path;

#[path = "src/i18n/records.rs"]
#[allow(dead_code)]
mod records;

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-changed=src/i18n/records.rs");
    catalogue_records();
    let split = std::env::var_os("CARGO_FEATURE_SPLIT").is_some();
    let wasm = std::env::var("CARGO_CFG_TARGET_ARCH").as_deref() == Ok("wasm32");
    if split && wasm {
        println!("cargo:rustc-link-arg-bin=chainlab-web=--emit-relocs");
    }
}

fn catalogue_records() {
    let out = Path::new(&std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR")).join("i18n");
    for code in ["en", "sk", "uk"] {
        let dir = Path::new("src/i18n").join(code);
        println!("cargo:rerun-if-changed={}", dir.display());
        let into = out.join(code);
        std::fs::create_dir_all(&into).expect("OUT_DIR is writable");
        let mut files: Vec<_> = std::fs::read_dir(&dir)
            .expect("src/i18n/<code>/ is there")
            .filter_map(|e| Some(e.ok()?.path()))
            .filter(|p| p.extension().is_some_and(|e| e == "toml"))
            .collect();
        files.sort();
        for file in files {
            println!("cargo:rerun-if-changed={}", file.display());
            let section = file
                .file_stem()
                .and_then(|s| s.to_str())
                .unwrap_or_default();
            // A file that cannot be read is written as its error: the catalogue's tests
            // report it at the file, as for a fetched one.
            let records = match std::fs::read_to_string(&file) {
                Ok(source) => records::records(section, &source),
                Err(e) => format!("e\t{e}\n"),
            };
            std::fs::write(into.join(format!("{section}.txt")), records)
                .expect("OUT_DIR is writable");
        }
    }
}
