//! Matrices as students paste them: MATLAB syntax (`[cos(q1) -sin(q1) 0 0; ...]`) or rows
//! of text, one row a line. Splits the text into cells, each with its column, following
//! MATLAB's rule for spaces: inside brackets a space separates entries, except around a
//! binary operator (`a - b` is one entry, `a -b` two) and inside parentheses.

use super::parse::ParseError;
use crate::i18n::{msg, Message};

/// One cell of a pasted matrix: its text and the column (1-based, in characters, in the
/// whole pasted text's line) where it starts, with the line (1-based).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Cell {
    /// The cell's text, trimmed.
    pub text: String,
    /// The line it is on (1-based).
    pub line: usize,
    /// The column where it starts (1-based).
    pub column: usize,
}

/// Splits a pasted matrix into rows of cells.
///
/// # Errors
/// A [`ParseError`] (column counted in the whole text, lines included, as one long line
/// would be awkward: the column is within its line and the message names the line) for
/// unbalanced brackets or parentheses, an empty text, or rows of different lengths.
///
/// # Examples
/// ```
/// let rows = chainlab::expr::split_matrix("[cos(q1) -sin(q1); sin(q1) cos(q1)]")?;
/// let texts: Vec<Vec<&str>> = rows.iter().map(|r| r.iter().map(|c| c.text.as_str()).collect()).collect();
/// assert_eq!(texts, [["cos(q1)", "-sin(q1)"], ["sin(q1)", "cos(q1)"]]);
/// let rows = chainlab::expr::split_matrix("[a - b, c]")?;
/// assert_eq!(rows[0][0].text, "a - b");
/// # Ok::<(), chainlab::expr::ParseError>(())
/// ```
pub fn split_matrix(text: &str) -> Result<Vec<Vec<Cell>>, ParseError> {
    let chars: Vec<char> = text.chars().collect();
    // Positions (line, column) of each char.
    let mut pos = Vec::with_capacity(chars.len());
    let (mut line, mut col) = (1, 1);
    for &c in &chars {
        pos.push((line, col));
        if c == '\n' {
            line += 1;
            col = 1;
        } else {
            col += 1;
        }
    }
    let err = |i: usize, message: Message| {
        let (line, column) = pos.get(i).copied().unwrap_or((line, col));
        ParseError {
            column,
            message: if line > 1 || text.contains('\n') {
                msg("check.paste.at_line")
                    .with("line", line)
                    .with_message("message", message)
            } else {
                message
            },
        }
    };
    // Strip one pair of outer brackets, if present.
    let first = chars.iter().position(|c| !c.is_whitespace());
    let last = chars.iter().rposition(|c| !c.is_whitespace());
    let (Some(first), Some(last)) = (first, last) else {
        return Err(err(0, msg("check.paste.nothing")));
    };
    let (start, end) = match (chars[first], chars[last]) {
        ('[', ']') if last > first => (first + 1, last),
        ('[', _) => return Err(err(first, msg("check.paste.missing_bracket"))),
        (_, ']') => return Err(err(last, msg("check.paste.unopened_bracket"))),
        _ => (first, last + 1),
    };
    let mut rows: Vec<Vec<Cell>> = vec![Vec::new()];
    let mut cell = String::new();
    let mut cell_start: Option<usize> = None;
    let mut depth = 0usize;
    let mut open_at = Vec::new();
    let flush = |rows: &mut Vec<Vec<Cell>>, cell: &mut String, cell_start: &mut Option<usize>| {
        let t = cell.trim();
        if let Some(i) = *cell_start {
            if !t.is_empty() {
                let (line, column) = pos[i];
                if let Some(row) = rows.last_mut() {
                    row.push(Cell {
                        text: t.to_string(),
                        line,
                        column,
                    });
                }
            }
        }
        cell.clear();
        *cell_start = None;
    };
    let ends_operand = |c: char| c.is_alphanumeric() || c == ')' || c == '_' || c == '.';
    let starts_operand = |c: char| c.is_alphanumeric() || c == '(' || c == '_' || c == '.';
    let mut i = start;
    while i < end {
        let c = chars[i];
        match c {
            '(' => {
                depth += 1;
                open_at.push(i);
            }
            ')' => {
                if depth == 0 {
                    return Err(err(i, msg("check.paste.unopened_parenthesis")));
                }
                depth -= 1;
                open_at.pop();
            }
            '[' | ']' if depth == 0 => {
                return Err(err(i, msg("check.paste.nested").with("bracket", c)))
            }
            _ => {}
        }
        if depth == 0 && (c == ';' || c == '\n') {
            flush(&mut rows, &mut cell, &mut cell_start);
            if rows.last().is_some_and(|r| !r.is_empty()) {
                rows.push(Vec::new());
            }
            i += 1;
            continue;
        }
        if depth == 0 && (c == ',' || c == '\t') {
            flush(&mut rows, &mut cell, &mut cell_start);
            i += 1;
            continue;
        }
        if depth == 0 && c.is_whitespace() {
            // A run of spaces separates entries when an operand ends before it and one
            // starts after it; a sign glued to what follows starts a new entry.
            let mut j = i;
            while j < end && chars[j].is_whitespace() && chars[j] != '\n' {
                j += 1;
            }
            let before = cell.trim_end().chars().last();
            let after = chars.get(j).copied().filter(|_| j < end);
            let separates = match (before, after) {
                (Some(b), Some(a)) if ends_operand(b) => {
                    starts_operand(a)
                        || ((a == '-' || a == '+')
                            && chars.get(j + 1).is_some_and(|n| !n.is_whitespace())
                            && j + 1 < end)
                }
                _ => false,
            };
            if separates {
                flush(&mut rows, &mut cell, &mut cell_start);
            } else {
                cell.push(' ');
            }
            i = j;
            continue;
        }
        if cell_start.is_none() {
            cell_start = Some(i);
        }
        cell.push(c);
        i += 1;
    }
    if let Some(&open) = open_at.last() {
        return Err(err(open, msg("check.expr.missing_close")));
    }
    flush(&mut rows, &mut cell, &mut cell_start);
    if rows.last().is_some_and(Vec::is_empty) {
        rows.pop();
    }
    if rows.is_empty() {
        return Err(err(first, msg("check.paste.empty")));
    }
    let width = rows[0].len();
    for (r, row) in rows.iter().enumerate().skip(1) {
        if row.len() != width {
            let at = row.first().map_or((1, 1), |c| (c.line, c.column));
            let message = msg("check.paste.row_length")
                .with("row", r + 1)
                .with("entries", row.len())
                .with("width", width);
            return Err(ParseError {
                column: at.1,
                message: if text.contains('\n') {
                    msg("check.paste.at_line")
                        .with("line", at.0)
                        .with_message("message", message)
                } else {
                    message
                },
            });
        }
    }
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn texts(text: &str) -> Vec<Vec<String>> {
        split_matrix(text)
            .unwrap()
            .into_iter()
            .map(|r| r.into_iter().map(|c| c.text).collect())
            .collect()
    }

    #[test]
    fn matlab_spacing_rules() {
        assert_eq!(texts("[1 -2]"), [["1", "-2"]]);
        assert_eq!(texts("[1 - 2]"), [["1 - 2"]]);
        assert_eq!(texts("[1 -  2]"), [["1 -  2".replace("  ", " ")]]);
        assert_eq!(texts("[a*b c]"), [["a*b", "c"]]);
        assert_eq!(texts("[a * b c]"), [["a * b", "c"]]);
        assert_eq!(
            texts("[cos(q1 + q2) -sin(q1 + q2) 0]"),
            [["cos(q1 + q2)", "-sin(q1 + q2)", "0"]]
        );
        assert_eq!(texts("[ (a) (b) ]"), [["(a)", "(b)"]]);
    }

    #[test]
    fn the_paper_t12_in_matlab_syntax() {
        let m = texts(
            "T12=[cos(q1) -sin(q1) 0 0;sin(q1) cos(q1) 0 0;0 0 1 0;0 0 0 1]"
                .trim_start_matches("T12="),
        );
        assert_eq!(m.len(), 4);
        assert_eq!(m[0], ["cos(q1)", "-sin(q1)", "0", "0"]);
        assert_eq!(m[3], ["0", "0", "0", "1"]);
    }

    #[test]
    fn rows_of_text_and_columns() {
        let rows = split_matrix("cos(q1)\t-sin(q1)\nsin(q1), cos(q1)\n").unwrap();
        assert_eq!(rows.len(), 2);
        assert_eq!(
            (rows[1][1].line, rows[1][1].column, rows[1][1].text.as_str()),
            (2, 10, "cos(q1)")
        );
        let rows = split_matrix("[a b;\n c d]").unwrap();
        assert_eq!(rows.len(), 2);
        assert_eq!((rows[1][0].line, rows[1][0].column), (2, 2));
    }

    #[test]
    fn errors() {
        assert_eq!(
            split_matrix("   ").unwrap_err().message,
            "nothing to read: paste a matrix like [a b; c d]"
        );
        assert_eq!(split_matrix("[a b").unwrap_err().message, "missing ']'");
        let e = split_matrix("[a b; c]").unwrap_err();
        assert_eq!(
            (e.column, e.message.to_string().as_str()),
            (7, "row 2 has 1 entries, row 1 has 2")
        );
        assert_eq!(
            split_matrix("[cos(a b]").unwrap_err().message,
            "missing ')'"
        );
        assert_eq!(
            split_matrix("[a) b]").unwrap_err().message,
            "')' without '('"
        );
        assert!(split_matrix("[[a]]").is_err());
        assert_eq!(
            split_matrix("[]").unwrap_err().message,
            "the matrix is empty"
        );
    }
}
