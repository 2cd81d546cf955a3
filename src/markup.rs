//! Text written into markup: the page's MathML and a SCORM package's manifest escape it
//! the same way.

/// Appends `text` to `out` with XML's five special characters escaped, for text and
/// attribute values. `apostrophe` is how `'` is written: `&apos;`, XML's own name, or
/// `&#39;`, which HTML 4 reads too. Control characters other than tab and newline are not
/// XML: each becomes a space.
pub(crate) fn escape_into(out: &mut String, text: &str, apostrophe: &str) {
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str(apostrophe),
            c if c.is_control() && c != '\t' && c != '\n' => out.push(' '),
            c => out.push(c),
        }
    }
}
