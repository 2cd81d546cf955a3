//! The exercises shipped with Chainlab: [`SHIPPED`], their names and titles (the page's
//! "Work on" select), and, except on the page, [`EXERCISES`], their text compiled in from
//! `exercises/*.toml` (the CLI, the tests). The page fetches a shipped exercise's file
//! from `exercises/` beside it when it is picked, and knows it by [`fingerprint`].

#[cfg(any(test, not(target_arch = "wasm32")))]
use super::error::{ExerciseError, Problem};
#[cfg(any(test, not(target_arch = "wasm32")))]
use super::file::{load, ExerciseFile};
use super::statement::{Language, Statement};
#[cfg(any(test, not(target_arch = "wasm32")))]
use crate::model::walk::{self, Table};

/// A shipped exercise as the page lists it, without its text: its name, its title in
/// each language and the [`fingerprint`] of its file. A native test checks every entry
/// against the file (`every_shipped_entry_is_its_files`).
///
/// [`fingerprint`]: super::address::fingerprint
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ShippedExercise {
    /// Its name, also its file's under `exercises/` (`rr-paper`).
    pub name: &'static str,
    /// Its title in each language the file gives it.
    pub titles: &'static [(Language, &'static str)],
    /// [`fingerprint`](super::address::fingerprint) of the file's text.
    pub fingerprint: &'static str,
}

impl ShippedExercise {
    /// Its title, as [`ExerciseFile::titles`] of its file gives it.
    #[must_use]
    pub fn title(&self) -> Statement {
        Statement::Translated(
            self.titles
                .iter()
                .map(|(language, text)| (*language, (*text).to_string()))
                .collect(),
        )
    }

    /// The file's address relative to the page.
    #[must_use]
    pub fn path(&self) -> String {
        format!("exercises/{}.toml", self.name)
    }
}

/// Every shipped exercise, in the order the page lists them (that of [`EXERCISES`]).
pub const SHIPPED: &[ShippedExercise] = &[
    ShippedExercise {
        name: "rr-paper",
        titles: &[
            (
                Language::English,
                "R-R manipulator: the position of M by the matrix method",
            ),
            (
                Language::Slovak,
                "Manipulátor R-R: poloha bodu M maticovou metódou",
            ),
            (
                Language::Ukrainian,
                "Маніпулятор R-R: положення точки M матричним методом",
            ),
        ],
        fingerprint: "0a10fd02889e1d2b",
    },
    ShippedExercise {
        name: "rtt-paper",
        titles: &[
            (
                Language::English,
                "R-T-T manipulator: position, velocity and acceleration of M",
            ),
            (
                Language::Slovak,
                "Manipulátor R-T-T: poloha, rýchlosť a zrýchlenie bodu M",
            ),
            (
                Language::Ukrainian,
                "Маніпулятор R-T-T: положення, швидкість і прискорення точки M",
            ),
        ],
        fingerprint: "d76220fcd9bef5b4",
    },
    ShippedExercise {
        name: "planar-3r",
        titles: &[
            (Language::English, "Planar 3R arm: the position of M"),
            (Language::Slovak, "Rovinné rameno 3R: poloha bodu M"),
            (
                Language::Ukrainian,
                "Плоский маніпулятор 3R: положення точки M",
            ),
        ],
        fingerprint: "d12ec5aa08fbd233",
    },
    ShippedExercise {
        name: "scara",
        titles: &[
            (
                Language::English,
                "SCARA (R-R-T-R): position, velocity and acceleration of the tool tip",
            ),
            (
                Language::Slovak,
                "SCARA (R-R-T-R): poloha, rýchlosť a zrýchlenie hrotu nástroja",
            ),
            (
                Language::Ukrainian,
                "SCARA (R-R-T-R): положення, швидкість і прискорення кінця інструмента",
            ),
        ],
        fingerprint: "948a945078b1657e",
    },
    ShippedExercise {
        name: "rrtr-basket",
        titles: &[
            (
                Language::English,
                "R-R-T-R manipulator with a basket: the position of the basket floor",
            ),
            (
                Language::Slovak,
                "Manipulátor R-R-T-R s košom: poloha podlahy koša",
            ),
            (
                Language::Ukrainian,
                "Маніпулятор R-R-T-R з кошиком: положення підлоги кошика",
            ),
        ],
        fingerprint: "fe3a1de3134bd571",
    },
    ShippedExercise {
        name: "puma560",
        titles: &[
            (
                Language::English,
                "PUMA 560: the transformation matrices and the flange position",
            ),
            (
                Language::Slovak,
                "PUMA 560: transformačné matice a poloha príruby",
            ),
            (
                Language::Ukrainian,
                "PUMA 560: матриці перетворення і положення фланця",
            ),
        ],
        fingerprint: "c47365254546f85e",
    },
];

/// An exercise shipped with Chainlab, with its text.
#[cfg(any(test, not(target_arch = "wasm32")))]
#[derive(Debug, Clone, Copy)]
pub struct BuiltinExercise {
    /// Its name, also its file name (`rr-paper`); the same as its model's.
    pub name: &'static str,
    /// The file's text.
    pub source: &'static str,
}

/// Every shipped exercise, in the order the page lists them.
#[cfg(any(test, not(target_arch = "wasm32")))]
pub const EXERCISES: &[BuiltinExercise] = shipped_files!(
    BuiltinExercise,
    "exercises",
    "rr-paper",
    "rtt-paper",
    "planar-3r",
    "scara",
    "rrtr-basket",
    "puma560",
);

#[cfg(any(test, not(target_arch = "wasm32")))]
impl BuiltinExercise {
    /// Its title, as [`ExerciseFile::titles`] gives it, read from the file's first lines
    /// alone: the page's "Work on" select names every shipped exercise, and reading each
    /// whole file (its chain, steps and tests) for its title held up the page's start.
    /// `None` where those lines do not say it plainly (then read the file).
    ///
    /// # Examples
    /// ```
    /// use chainlab::exercise::{builtin_exercise, Language};
    /// let title = builtin_exercise("rr-paper").unwrap().title().unwrap();
    /// assert_eq!(title.text(Language::Slovak), "Manipulátor R-R: poloha bodu M maticovou metódou");
    /// ```
    #[must_use]
    pub fn title(&self) -> Option<Statement> {
        crate::model::with_head(self.source, &["title"], |head| {
            let value = head.get("title")?;
            if let Ok(text) = walk::string(value) {
                return Some(Statement::Plain(text.to_string()));
            }
            let texts = Table::of(value).ok()?;
            let texts = texts
                .entries()
                .map(|(code, _, text)| {
                    Some((
                        Language::from_code(code)?,
                        walk::string(text).ok()?.to_string(),
                    ))
                })
                .collect::<Option<Vec<_>>>()?;
            (!texts.is_empty()).then_some(Statement::Translated(texts))
        })
    }
}

/// The shipped exercise called `name`.
#[cfg(any(test, not(target_arch = "wasm32")))]
#[must_use]
pub fn builtin_exercise(name: &str) -> Option<&'static BuiltinExercise> {
    EXERCISES.iter().find(|e| e.name == name)
}

/// Loads the shipped exercise called `name`.
///
/// # Errors
/// An [`ExerciseError`] if there is no such exercise (or, which the tests rule out, if
/// its file is invalid).
///
/// # Examples
/// ```
/// let exercise = chainlab::exercise::load_builtin_exercise("rtt-paper")?;
/// assert!(exercise.steps().iter().any(|s| s.name == "a_1M"));
/// # Ok::<(), chainlab::exercise::ExerciseError>(())
/// ```
#[cfg(any(test, not(target_arch = "wasm32")))]
pub fn load_builtin_exercise(name: &str) -> Result<ExerciseFile, ExerciseError> {
    match builtin_exercise(name) {
        Some(e) => load(e.source),
        None => Err(ExerciseError::problem_of_file(Problem::NoShippedExercise {
            name: name.to_string(),
            known: EXERCISES.iter().map(|e| e.name.to_string()).collect(),
        })),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_title_read_from_the_first_lines_is_the_files_own() {
        for e in EXERCISES {
            let file = load(e.source).unwrap();
            assert_eq!(e.title().as_ref(), Some(file.titles()), "{}", e.name);
        }
    }

    /// An entry of [`SHIPPED`] as Rust.
    fn entry(name: &str, titles: &[(Language, &str)], fingerprint: &str) -> String {
        let titles: String = titles
            .iter()
            .map(|(l, t)| format!("            (Language::{l:?}, {t:?}),\n"))
            .collect();
        format!(
            "    ShippedExercise {{\n        name: {name:?},\n        titles: &[\n{titles}        ],\n        fingerprint: {fingerprint:?},\n    }},\n"
        )
    }

    #[test]
    fn every_shipped_entry_is_its_files() {
        let listed: Vec<String> = SHIPPED
            .iter()
            .map(|s| entry(s.name, s.titles, s.fingerprint))
            .collect();
        let files: Vec<String> = EXERCISES
            .iter()
            .map(|e| {
                let file = load(e.source).unwrap();
                let titles: Vec<(Language, &str)> = Language::ALL
                    .into_iter()
                    .filter(|l| file.titles().languages().contains(l))
                    .map(|l| (l, file.titles().text(l)))
                    .collect();
                entry(
                    e.name,
                    &titles,
                    &super::super::address::fingerprint(e.source),
                )
            })
            .collect();
        assert!(
            listed == files,
            "SHIPPED in src/exercise/builtin.rs is not what exercises/*.toml say; it should be:\n{}",
            files.concat()
        );
        for (s, e) in SHIPPED.iter().zip(EXERCISES) {
            assert_eq!(Some(s.title()), e.title(), "{}", e.name);
        }
    }
}
