//! Moving between the cells of a step with the arrow keys.
//!
//! ↑ and ↓ always move to the cell above or below (a one-line field has no lines to
//! move between); ← and → move to the cell on the left or right when the caret is at
//! the start or the end of the text with nothing selected, and move the caret
//! otherwise. Tab and Shift-Tab go through the cells row by row (the document's order).

use crate::steps::Shape;

/// An arrow key's direction.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Direction {
    /// ←
    Left,
    /// →
    Right,
    /// ↑
    Up,
    /// ↓
    Down,
}

impl Direction {
    /// The direction of a `KeyboardEvent.key` (`ArrowLeft`, …).
    #[must_use]
    pub fn from_key(key: &str) -> Option<Self> {
        match key {
            "ArrowLeft" => Some(Self::Left),
            "ArrowRight" => Some(Self::Right),
            "ArrowUp" => Some(Self::Up),
            "ArrowDown" => Some(Self::Down),
            _ => None,
        }
    }
}

/// What an arrow key does in a cell.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Move {
    /// Focus the cell with this index (row by row).
    To(usize),
    /// Leave the key to the field (the caret moves, or nothing happens at the edge).
    Stay,
}

/// What `key` does in cell `index` of an answer of `shape`, whose text is `len` UTF-16
/// units long with the selection `caret` (start, end, as `selectionStart` and
/// `selectionEnd` give them).
///
/// # Examples
/// ```
/// use chainlab::steps::Shape;
/// use chainlab::workbench::{arrow_move, Move};
/// // At the end of "cos(q1)" in row 1, column 1: → goes to column 2.
/// assert_eq!(arrow_move("ArrowRight", Shape::Matrix, 0, (7, 7), 7), Move::To(1));
/// // In the middle, the caret moves.
/// assert_eq!(arrow_move("ArrowRight", Shape::Matrix, 0, (3, 3), 7), Move::Stay);
/// // ↓ from row 1 goes to row 2.
/// assert_eq!(arrow_move("ArrowDown", Shape::Matrix, 2, (0, 0), 7), Move::To(6));
/// ```
#[must_use]
pub fn arrow_move(
    key: &str,
    shape: Shape,
    index: usize,
    caret: (usize, usize),
    len: usize,
) -> Move {
    let Some(direction) = Direction::from_key(key) else {
        return Move::Stay;
    };
    let collapsed = caret.0 == caret.1;
    let allowed = match direction {
        Direction::Up | Direction::Down => true,
        Direction::Left => collapsed && caret.0 == 0,
        Direction::Right => collapsed && caret.1 >= len,
    };
    if !allowed {
        return Move::Stay;
    }
    neighbour(shape, index, direction).map_or(Move::Stay, Move::To)
}

/// The cell next to `index` in `direction`, if there is one (no wrapping).
#[must_use]
pub fn neighbour(shape: Shape, index: usize, direction: Direction) -> Option<usize> {
    let columns = match shape {
        Shape::Matrix => 4,
        Shape::Vector => 1,
    };
    let (row, col) = (index / columns, index % columns);
    let (row, col) = match direction {
        Direction::Left => (row, col.checked_sub(1)?),
        Direction::Right => (row, col + 1),
        Direction::Up => (row.checked_sub(1)?, col),
        Direction::Down => (row + 1, col),
    };
    (row < 4 && col < columns).then_some(row * columns + col)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arrows_stop_at_the_edges_and_respect_the_caret() {
        assert_eq!(neighbour(Shape::Matrix, 3, Direction::Right), None);
        assert_eq!(neighbour(Shape::Matrix, 4, Direction::Left), None);
        assert_eq!(neighbour(Shape::Matrix, 15, Direction::Down), None);
        assert_eq!(neighbour(Shape::Matrix, 1, Direction::Up), None);
        assert_eq!(neighbour(Shape::Vector, 0, Direction::Down), Some(1));
        assert_eq!(neighbour(Shape::Vector, 0, Direction::Right), None);
        assert_eq!(
            arrow_move("ArrowLeft", Shape::Matrix, 5, (0, 0), 3),
            Move::To(4)
        );
        assert_eq!(
            arrow_move("ArrowLeft", Shape::Matrix, 5, (0, 2), 3),
            Move::Stay
        );
        assert_eq!(
            arrow_move("ArrowRight", Shape::Matrix, 5, (0, 0), 0),
            Move::To(6)
        );
        assert_eq!(
            arrow_move("ArrowUp", Shape::Vector, 2, (1, 1), 3),
            Move::To(1)
        );
        assert_eq!(arrow_move("a", Shape::Vector, 2, (1, 1), 3), Move::Stay);
    }
}
