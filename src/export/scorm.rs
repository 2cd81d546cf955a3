//! A SCORM package of an exercise (issue 12, item 4): the built page, the exercise file
//! beside it and an `imsmanifest.xml` with one SCO, zipped, for an LMS's SCORM activity
//! (Moodle's, say). `docs/lms.md` says what the page reports from inside it.
//!
//! The manifest follows the content packaging of SCORM 1.2 (IMS CP 1.1.2 with ADL's
//! `adlcp_rootv1p2`) or of SCORM 2004 4th Edition (IMS CP 1.1.4, `adlcp_v1p3`, with the
//! sequencing namespace for the item's delivery controls). It names the schemas by
//! `xsi:schemaLocation`, as LMSs expect; the schema files themselves are not shipped
//! (Moodle and SCORM Cloud read the manifest without them).
//!
//! The SCO's resource is `index.html`; the item's `parameters` add
//! `?embed=1&lms=scorm12&exercise=exercise.toml` (or `lms=scorm2004`), which the LMS
//! appends to the launch address. The page then finds the LMS's API (`src/ui/lms.rs`).

use std::fmt;
use std::fmt::Write as _;

use super::zip::{ZipError, ZipWriter};
use crate::exercise::address::fingerprint;
use crate::exercise::ExerciseFile;
pub use crate::lms::ScormVersion;

/// The name the exercise file has in the package, beside `index.html`.
pub const EXERCISE_FILE: &str = "exercise.toml";
/// The page the SCO launches.
pub const LAUNCH_PAGE: &str = "index.html";
/// The list of a built page's files, written beside it by `scripts/postbuild.mjs`
/// (`{"files": ["index.html", …]}`, itself among them): the page packages itself from it.
pub const FILE_LIST: &str = "chainlab-files.json";

/// Whether `name` is a compressed copy (`.br`, `.gz`) of another of `names`: a host
/// sends those by `Accept-Encoding`, an LMS serves files as they are, so a package
/// leaves them out.
fn compressed_copy(name: &str, names: &[&str]) -> bool {
    [".br", ".gz"].iter().any(|suffix| {
        name.strip_suffix(suffix)
            .is_some_and(|base| names.contains(&base))
    })
}

/// The files a package holds of a built page's `names`: all but the compressed copies.
#[must_use]
pub fn packaged<'a>(names: &[&'a str]) -> Vec<&'a str> {
    names
        .iter()
        .copied()
        .filter(|n| !compressed_copy(n, names))
        .collect()
}

/// Reads a [`FILE_LIST`]: the relative paths of the page's files.
///
/// # Errors
/// What is wrong: not the list's JSON, or a name that is not a relative path with `/`
/// between its parts.
pub fn read_file_list(text: &str) -> Result<Vec<String>, String> {
    #[derive(serde::Deserialize)]
    struct List {
        files: Vec<String>,
    }
    let list: List = serde_json::from_str(text).map_err(|e| format!("{FILE_LIST}: {e}"))?;
    for name in &list.files {
        let bad = name.is_empty()
            || name.starts_with('/')
            || name.contains('\\')
            || name
                .split('/')
                .any(|p| p.is_empty() || p == "." || p == "..")
            || name.chars().any(char::is_control);
        if bad {
            return Err(format!(
                "{FILE_LIST}: '{}' is not a relative path of the page's files",
                name.escape_debug()
            ));
        }
    }
    Ok(list.files)
}

/// The name a package of the exercise titled `title` is saved as:
/// `r-t-t-manipulator-scorm12.zip` (letters and digits of the title, at most 40).
#[must_use]
pub fn package_name(title: &str, version: ScormVersion) -> String {
    let mut slug = String::new();
    for c in title.chars().flat_map(char::to_lowercase) {
        if c.is_ascii_alphanumeric() {
            slug.push(c);
        } else if !slug.ends_with('-') && !slug.is_empty() {
            slug.push('-');
        }
        if slug.len() >= 40 {
            break;
        }
    }
    let slug = slug.trim_end_matches('-');
    let slug = if slug.is_empty() { "exercise" } else { slug };
    format!("{slug}-{}.zip", version.parameter())
}

/// The query the LMS appends to the launch page for `version`.
#[must_use]
pub fn launch_query(version: ScormVersion) -> String {
    format!(
        "?embed=1&lms={}&exercise={EXERCISE_FILE}",
        version.parameter()
    )
}

/// Why a package cannot be made.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ScormError {
    /// The page's files have no `index.html` at their top.
    NoLaunchPage,
    /// The page's files already have a file where the package puts its own
    /// (`imsmanifest.xml`, `exercise.toml`).
    Reserved {
        /// the file's name
        name: String,
    },
    /// A file cannot go into the zip.
    Zip(ZipError),
}

impl fmt::Display for ScormError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NoLaunchPage => f.write_str("the page's files have no index.html"),
            Self::Reserved { name } => write!(
                f,
                "the page's files already have an {name}; the package writes its own there"
            ),
            Self::Zip(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for ScormError {}

impl From<ZipError> for ScormError {
    fn from(e: ZipError) -> Self {
        Self::Zip(e)
    }
}

/// `text` escaped for the manifest's text and attribute values.
fn xml_escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    crate::markup::escape_into(&mut out, text, "&apos;");
    out
}

/// The root element's namespaces and schema locations, by edition.
fn manifest_open(version: ScormVersion, identifier: &str) -> String {
    match version {
        ScormVersion::Scorm12 => format!(
            r#"<manifest identifier="{identifier}" version="1.0"
          xmlns="http://www.imsproject.org/xsd/imscp_rootv1p1p2"
          xmlns:adlcp="http://www.adlnet.org/xsd/adlcp_rootv1p2"
          xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
          xsi:schemaLocation="http://www.imsproject.org/xsd/imscp_rootv1p1p2 imscp_rootv1p1p2.xsd http://www.imsglobal.org/xsd/imsmd_rootv1p2p1 imsmd_rootv1p2p1.xsd http://www.adlnet.org/xsd/adlcp_rootv1p2 adlcp_rootv1p2.xsd">
  <metadata>
    <schema>ADL SCORM</schema>
    <schemaversion>1.2</schemaversion>
  </metadata>
"#
        ),
        ScormVersion::Scorm2004 => format!(
            r#"<manifest identifier="{identifier}" version="1"
          xmlns="http://www.imsglobal.org/xsd/imscp_v1p1"
          xmlns:adlcp="http://www.adlnet.org/xsd/adlcp_v1p3"
          xmlns:adlseq="http://www.adlnet.org/xsd/adlseq_v1p3"
          xmlns:adlnav="http://www.adlnet.org/xsd/adlnav_v1p3"
          xmlns:imsss="http://www.imsglobal.org/xsd/imsss"
          xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
          xsi:schemaLocation="http://www.imsglobal.org/xsd/imscp_v1p1 imscp_v1p1.xsd http://www.adlnet.org/xsd/adlcp_v1p3 adlcp_v1p3.xsd http://www.adlnet.org/xsd/adlseq_v1p3 adlseq_v1p3.xsd http://www.adlnet.org/xsd/adlnav_v1p3 adlnav_v1p3.xsd http://www.imsglobal.org/xsd/imsss imsss_v1p0.xsd">
  <metadata>
    <schema>ADL SCORM</schema>
    <schemaversion>2004 4th Edition</schemaversion>
  </metadata>
"#
        ),
    }
}

/// The `imsmanifest.xml` of a package with one SCO titled `title`, whose resource
/// launches [`LAUNCH_PAGE`] and lists `files` (the package's other files, the manifest
/// not among them). `key` makes the identifiers (the exercise text's fingerprint).
///
/// # Examples
/// ```
/// use chainlab::export::{manifest, ScormVersion};
/// let xml = manifest("R-R & co", "0123abcd", ScormVersion::Scorm12, &["index.html", "exercise.toml"]);
/// assert!(xml.contains("<schemaversion>1.2</schemaversion>"));
/// assert!(xml.contains("<title>R-R &amp; co</title>"));
/// assert!(xml.contains(r#"adlcp:scormtype="sco" href="index.html""#));
/// assert!(xml.contains(r#"parameters="?embed=1&amp;lms=scorm12&amp;exercise=exercise.toml""#));
/// ```
#[must_use]
pub fn manifest(title: &str, key: &str, version: ScormVersion, files: &[&str]) -> String {
    let title = xml_escape(title.trim());
    let title = if title.is_empty() {
        "Chainlab exercise".to_string()
    } else {
        title
    };
    let identifier = format!("chainlab-exercise-{key}");
    let mut xml = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    xml.push_str(&manifest_open(version, &identifier));
    let parameters = xml_escape(&launch_query(version));
    let _ = writeln!(xml, r#"  <organizations default="ORG-{key}">"#);
    let _ = writeln!(xml, r#"    <organization identifier="ORG-{key}">"#);
    let _ = writeln!(xml, "      <title>{title}</title>");
    let _ = writeln!(
        xml,
        r#"      <item identifier="ITEM-{key}" identifierref="SCO-{key}" isvisible="true" parameters="{parameters}">"#
    );
    let _ = writeln!(xml, "        <title>{title}</title>");
    if version == ScormVersion::Scorm2004 {
        // The page sets completion and success itself; the LMS must not assume them.
        xml.push_str("        <imsss:sequencing>\n");
        xml.push_str("          <imsss:deliveryControls tracked=\"true\" completionSetByContent=\"true\" objectiveSetByContent=\"true\"/>\n");
        xml.push_str("        </imsss:sequencing>\n");
    }
    xml.push_str("      </item>\n    </organization>\n  </organizations>\n  <resources>\n");
    let scorm_type = match version {
        ScormVersion::Scorm12 => "adlcp:scormtype",
        ScormVersion::Scorm2004 => "adlcp:scormType",
    };
    let _ = writeln!(
        xml,
        r#"    <resource identifier="SCO-{key}" type="webcontent" {scorm_type}="sco" href="{LAUNCH_PAGE}">"#
    );
    for file in files {
        let _ = writeln!(xml, r#"      <file href="{}"/>"#, xml_escape(file));
    }
    xml.push_str("    </resource>\n  </resources>\n</manifest>\n");
    xml
}

/// The SCORM package (a zip's bytes) of `exercise`, whose file's text is
/// `exercise_text`: `site`'s files (the built page: `index.html` and its assets, by
/// their paths relative to it; not their compressed copies, [`packaged`]) in name
/// order, the exercise as [`EXERCISE_FILE`] and the manifest.
///
/// # Errors
/// [`ScormError::NoLaunchPage`] without an `index.html` in `site`,
/// [`ScormError::Reserved`] when `site` has a file of the package's own names, and
/// [`ScormError::Zip`] for a name a zip cannot hold.
pub fn package(
    exercise: &ExerciseFile,
    exercise_text: &str,
    version: ScormVersion,
    site: &[(String, Vec<u8>)],
) -> Result<Vec<u8>, ScormError> {
    if !site.iter().any(|(name, _)| name == LAUNCH_PAGE) {
        return Err(ScormError::NoLaunchPage);
    }
    for reserved in ["imsmanifest.xml", EXERCISE_FILE] {
        if site.iter().any(|(name, _)| name == reserved) {
            return Err(ScormError::Reserved {
                name: reserved.to_string(),
            });
        }
    }
    let names: Vec<&str> = site.iter().map(|(n, _)| n.as_str()).collect();
    let kept = packaged(&names);
    // In name order, whatever order the files come in: the same files, the same bytes.
    let mut files: Vec<&(String, Vec<u8>)> = site
        .iter()
        .filter(|(n, _)| kept.contains(&n.as_str()))
        .collect();
    files.sort_by(|a, b| a.0.cmp(&b.0));
    let mut zip = ZipWriter::new();
    for (name, bytes) in files {
        zip.add(name, bytes)?;
    }
    zip.add(EXERCISE_FILE, exercise_text.as_bytes())?;
    let files: Vec<&str> = zip.names().collect();
    let xml = manifest(
        exercise.title(),
        &fingerprint(exercise_text),
        version,
        &files,
    );
    zip.add("imsmanifest.xml", xml.as_bytes())?;
    Ok(zip.finish()?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn xml_escape_leaves_no_markup() {
        assert_eq!(
            xml_escape("a<b>&\"c'\u{1}"),
            "a&lt;b&gt;&amp;&quot;c&apos; "
        );
    }

    #[test]
    fn a_package_needs_the_launch_page_and_keeps_its_own_names() {
        let ex = crate::exercise::load_builtin_exercise("rr-paper").unwrap();
        let text = crate::exercise::builtin_exercise("rr-paper")
            .unwrap()
            .source;
        let page = |names: &[&str]| -> Vec<(String, Vec<u8>)> {
            names
                .iter()
                .map(|n| (n.to_string(), b"x".to_vec()))
                .collect()
        };
        assert_eq!(
            package(&ex, text, ScormVersion::Scorm12, &page(&["app.js"])),
            Err(ScormError::NoLaunchPage)
        );
        let e = package(
            &ex,
            text,
            ScormVersion::Scorm2004,
            &page(&["index.html", "exercise.toml"]),
        )
        .unwrap_err();
        assert_eq!(
            e.to_string(),
            "the page's files already have an exercise.toml; the package writes its own there"
        );
        let zip = package(&ex, text, ScormVersion::Scorm2004, &page(&["index.html"])).unwrap();
        assert_eq!(&zip[..4], b"PK\x03\x04");
    }

    #[test]
    fn compressed_copies_stay_out_and_the_file_list_is_checked() {
        let names = [
            "index.html",
            "index.html.br",
            "a.js.gz",
            "a.js",
            "b.wasm.br",
            "x.gz",
        ];
        assert_eq!(
            packaged(&names),
            ["index.html", "a.js", "b.wasm.br", "x.gz"]
        );
        assert_eq!(
            read_file_list(r#"{"files": ["index.html", "exercises/rr.toml"]}"#).unwrap(),
            ["index.html", "exercises/rr.toml"]
        );
        for bad in ["/etc/passwd", "../x", "a//b", "", "a\\b"] {
            let text = serde_json::json!({ "files": [bad] }).to_string();
            assert!(read_file_list(&text).is_err(), "{bad}");
        }
        assert!(read_file_list("<html>").is_err());
        assert_eq!(
            package_name("R-T-T manipulator: your own numbers", ScormVersion::Scorm12),
            "r-t-t-manipulator-your-own-numbers-scorm12.zip"
        );
        assert_eq!(
            package_name("Ω", ScormVersion::Scorm2004),
            "exercise-scorm2004.zip"
        );
    }

    #[test]
    fn the_2004_manifest_lets_the_content_set_completion() {
        let xml = manifest("T", "k", ScormVersion::Scorm2004, &["index.html"]);
        assert!(xml.contains("<schemaversion>2004 4th Edition</schemaversion>"));
        assert!(xml.contains(r#"adlcp:scormType="sco""#));
        assert!(xml.contains(r#"completionSetByContent="true""#));
        assert!(xml.contains("lms=scorm2004"));
    }
}
