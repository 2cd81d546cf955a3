//! Plain text that reports, messages and exported files write.

use std::fmt::{Display, Write};

/// The items written one after another with ", " between them: `2 gazebo, 1 transmission`,
/// `q1 = phi1, q2 = phi2`. As `items.collect::<Vec<String>>().join(", ")`, without the
/// vector.
pub(crate) fn comma_separated<T: Display>(items: impl IntoIterator<Item = T>) -> String {
    let mut out = String::new();
    for (i, item) in items.into_iter().enumerate() {
        if i > 0 {
            out.push_str(", ");
        }
        // Writing to a String cannot fail.
        let _ = write!(out, "{item}");
    }
    out
}

#[cfg(test)]
mod tests {
    use super::comma_separated;

    #[test]
    fn separates_the_items_and_writes_nothing_for_none() {
        assert_eq!(comma_separated(["a", "b", "c"]), "a, b, c");
        assert_eq!(comma_separated([1]), "1");
        assert_eq!(comma_separated(Vec::<String>::new()), "");
    }
}
