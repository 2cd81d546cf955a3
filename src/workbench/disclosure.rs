//! What the page may show of the steps' symbolic solutions while an exercise is open.
//!
//! An exercise that forbids revealing (`reveal = false`) is homework: a step it asks is
//! shown nowhere on the page (the Symbolic section, the companion's lesson, the exported
//! scripts) until the student has answered it correctly. Numbers at the current time are
//! not solutions and stay, but for the steps asked as numbers (`r_1M@t`): until the
//! student has answered one, the numbers of its step (r_1M) are kept back at every time
//! (the numbers at a time near t would give the answer away), and so are the figures
//! that plot them and the trajectory's CSV (which holds r_1M, v_1M and a_1M at every
//! sample of the grid, the asked time among them). Asking the full product T_1n as
//! numbers keeps r_1M back too: r_1M = T_1n·r_nM is T_1n's last column when M is the
//! last member's origin.

use std::collections::{BTreeMap, BTreeSet};

use super::exercise::Exercise;
use crate::check::{NumericCheck, StepCheck};
use crate::kinematics::member_pair_label;
use crate::plot::FigureSet;

/// The steps whose symbolic solution the page must not show yet.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Disclosure {
    hidden: BTreeSet<String>,
    /// The steps whose numbers are kept back, each with the numeric steps asking them.
    numbers: BTreeMap<String, Vec<String>>,
}

impl Disclosure {
    /// Everything may be shown (free practice, or an exercise that allows revealing).
    #[must_use]
    pub fn everything() -> Self {
        Self::default()
    }

    /// What `exercise` lets the page show, given the last check of each step (`checks`,
    /// by step name): with `reveal = false`, every asked step not checked correct is
    /// hidden; otherwise nothing is (the student may reveal it anyway).
    ///
    /// # Examples
    /// ```
    /// use std::collections::BTreeMap;
    /// use chainlab::workbench::{Disclosure, Exercise};
    /// let text = r#"chainlab-exercise = 1
    /// title = "Homework"
    /// model = "rr-paper"
    /// steps = ["T_13", "r_1M"]
    /// reveal = false
    /// statement = "Find T_13 and r_1M."
    /// "#;
    /// let file = chainlab::exercise::load(text)?;
    /// let shown = Disclosure::of(&Exercise::from_file(&file)?, &BTreeMap::new());
    /// assert!(!shown.may_show("T_13") && !shown.may_show("r_1M"));
    /// assert!(shown.may_show("T_12") && shown.hides_anything());
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    #[must_use]
    pub fn of(exercise: &Exercise, checks: &BTreeMap<String, StepCheck>) -> Self {
        if exercise.reveal_allowed() {
            return Self::everything();
        }
        let hidden = exercise
            .steps()
            .iter()
            .filter(|s| !checks.get(&s.name).is_some_and(StepCheck::is_correct))
            .map(|s| s.name.clone())
            .collect();
        Self {
            hidden,
            numbers: BTreeMap::new(),
        }
    }

    /// This disclosure with the numbers of `exercise`'s numeric steps kept back while
    /// they are not checked correct (`checks`, by step name), when it forbids revealing.
    #[must_use]
    pub fn with_numbers(
        mut self,
        exercise: &Exercise,
        checks: &BTreeMap<String, NumericCheck>,
    ) -> Self {
        if exercise.reveal_allowed() {
            return self;
        }
        let t_1n = member_pair_label("T", 1, exercise.chain().members());
        for asked in exercise.numeric().unanswered(checks) {
            let step = &asked.step.step.name;
            let mut kept = vec![step.clone()];
            if *step == t_1n {
                kept.push("r_1M".to_string());
            }
            for name in kept {
                let list = self.numbers.entry(name).or_default();
                if !list.contains(&asked.name) {
                    list.push(asked.name.clone());
                }
            }
        }
        self
    }

    /// Whether the numbers of some step are kept back: then the trajectory's CSV, which
    /// holds r_1M, v_1M and a_1M at every sample, is not offered.
    #[must_use]
    pub fn withholds_numbers(&self) -> bool {
        !self.numbers.is_empty()
    }

    /// The numeric steps that keep figure `set` back (the position figures plot r_1M,
    /// the velocity figure v_1M, the acceleration figure a_1M), if any.
    #[must_use]
    pub fn figure_withheld(&self, set: FigureSet) -> Option<&[String]> {
        let step = match set {
            FigureSet::Fig4 | FigureSet::Fig7 | FigureSet::Fig8 | FigureSet::Fig11 => "r_1M",
            FigureSet::Velocity => "v_1M",
            FigureSet::Acceleration => "a_1M",
        };
        self.numbers_withheld(step)
    }

    /// The numeric steps that keep the numbers of `step` (`r_1M`) back, if any.
    #[must_use]
    pub fn numbers_withheld(&self, step: &str) -> Option<&[String]> {
        self.numbers.get(step).map(Vec::as_slice)
    }

    /// Whether the symbolic solution of the step called `step` may be shown.
    #[must_use]
    pub fn may_show(&self, step: &str) -> bool {
        !self.hidden.contains(step)
    }

    /// Whether any step is hidden (then exported scripts, which hold every product, are
    /// not offered).
    #[must_use]
    pub fn hides_anything(&self) -> bool {
        !self.hidden.is_empty() || !self.numbers.is_empty()
    }

    /// The hidden steps, by name, in name order.
    pub fn hidden(&self) -> impl Iterator<Item = &str> {
        self.hidden.iter().map(String::as_str)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::symbolic::Rendering;

    fn homework(reveal: bool) -> Exercise {
        let text = format!(
            "chainlab-exercise = 1\ntitle = \"H\"\nmodel = \"rr-paper\"\n\
             steps = [\"T_12\", \"T_13\", \"r_1M\"]\nreveal = {reveal}\nstatement = \"x\"\n"
        );
        Exercise::from_file(&crate::exercise::load(&text).unwrap()).unwrap()
    }

    /// Asserts, for each `(step, by)`, that the numbers of `step` are kept back by the
    /// numeric step `by` alone (`None`: not kept back).
    fn assert_withheld(shown: &Disclosure, expected: &[(&str, Option<&str>)]) {
        for (step, by) in expected {
            let held = shown.numbers_withheld(step);
            let held: Option<Vec<&str>> = held.map(|h| h.iter().map(String::as_str).collect());
            assert_eq!(held, by.map(|b| vec![b]), "{step}");
        }
    }

    #[test]
    fn free_practice_and_revealable_exercises_hide_nothing() {
        let free = Exercise::new(crate::model::load_builtin("rr-paper").unwrap()).unwrap();
        assert_eq!(
            Disclosure::of(&free, &BTreeMap::new()),
            Disclosure::everything()
        );
        let open = Disclosure::of(&homework(true), &BTreeMap::new());
        assert!(!open.hides_anything() && open.may_show("T_13"));
    }

    #[test]
    fn homework_hides_the_asked_steps_until_each_is_checked_correct() {
        let ex = homework(false);
        let mut checks = BTreeMap::new();
        let shown = Disclosure::of(&ex, &checks);
        assert_eq!(shown.hidden().collect::<Vec<_>>(), ["T_12", "T_13", "r_1M"]);
        // Steps the exercise does not ask stay visible.
        assert!(shown.may_show("T_23") && shown.may_show("v_1M"));

        let t13 = ex.step("T_13").unwrap();
        let mut wrong = ex.solution(&t13, Rendering::Expanded, false).unwrap();
        wrong[4] = format!("-({})", wrong[4]);
        checks.insert("T_13".to_string(), ex.check(&t13, &wrong, false).unwrap());
        assert!(!Disclosure::of(&ex, &checks).may_show("T_13"));

        let right = ex.solution(&t13, Rendering::Simplified, false).unwrap();
        checks.insert("T_13".to_string(), ex.check(&t13, &right, false).unwrap());
        let shown = Disclosure::of(&ex, &checks);
        assert!(shown.may_show("T_13"));
        assert!(!shown.may_show("T_12") && !shown.may_show("r_1M"));
        assert!(shown.hides_anything());

        for name in ["T_12", "r_1M"] {
            let step = ex.step(name).unwrap();
            let s = ex.solution(&step, Rendering::Simplified, false).unwrap();
            checks.insert(name.to_string(), ex.check(&step, &s, false).unwrap());
        }
        assert!(!Disclosure::of(&ex, &checks).hides_anything());
    }

    #[test]
    fn unanswered_numeric_steps_keep_their_numbers_back() {
        let file =
            crate::exercise::load(include_str!("../../exercises/rtt-variants.toml")).unwrap();
        let ex = Exercise::from_file(&file).unwrap();
        let mut numeric = BTreeMap::new();
        let shown = Disclosure::of(&ex, &BTreeMap::new()).with_numbers(&ex, &numeric);
        assert_withheld(
            &shown,
            &[
                ("r_1M", Some("r_1M@t")),
                ("v_1M", Some("v_1M@t")),
                ("a_1M", None),
            ],
        );
        // The figures and the CSV hold those numbers at every time: they are kept back.
        assert!(shown.withholds_numbers());
        for set in [
            FigureSet::Fig4,
            FigureSet::Fig7,
            FigureSet::Fig8,
            FigureSet::Fig11,
        ] {
            assert_eq!(
                shown.figure_withheld(set),
                Some(&["r_1M@t".to_string()][..])
            );
        }
        assert_eq!(
            shown.figure_withheld(FigureSet::Velocity),
            Some(&["v_1M@t".to_string()][..])
        );
        assert_eq!(shown.figure_withheld(FigureSet::Acceleration), None);
        let right = ex.numeric().solution("r_1M@t").unwrap();
        let check = ex.numeric().check("r_1M@t", &right).unwrap().unwrap();
        numeric.insert("r_1M@t".to_string(), check);
        let shown = Disclosure::of(&ex, &BTreeMap::new()).with_numbers(&ex, &numeric);
        assert_eq!(shown.numbers_withheld("r_1M"), None);
        assert!(shown.numbers_withheld("v_1M").is_some());
        assert_eq!(shown.figure_withheld(FigureSet::Fig7), None);
        assert!(shown.figure_withheld(FigureSet::Velocity).is_some());
        let right = ex.numeric().solution("v_1M@t").unwrap();
        let check = ex.numeric().check("v_1M@t", &right).unwrap().unwrap();
        numeric.insert("v_1M@t".to_string(), check);
        let shown = Disclosure::of(&ex, &BTreeMap::new()).with_numbers(&ex, &numeric);
        assert!(!shown.withholds_numbers() && shown.figure_withheld(FigureSet::Velocity).is_none());
        // An exercise that allows revealing keeps nothing back.
        let open = homework(true);
        assert!(!Disclosure::of(&open, &BTreeMap::new())
            .with_numbers(&open, &BTreeMap::new())
            .hides_anything());
    }

    #[test]
    fn the_full_product_asked_as_numbers_keeps_r_1m_back_too() {
        let text = "chainlab-exercise = 1\ntitle = \"H\"\nmodel = \"rr-paper\"\n\
                    steps = [\"T_12@1\", \"T_13@2\"]\nreveal = false\nstatement = \"x\"\n";
        let ex = Exercise::from_file(&crate::exercise::load(text).unwrap()).unwrap();
        let shown = Disclosure::of(&ex, &BTreeMap::new()).with_numbers(&ex, &BTreeMap::new());
        // r_1M = T_13·r_3M: T_13's last column when M is member 3's origin.
        assert_withheld(
            &shown,
            &[("T_13", Some("T_13@2")), ("r_1M", Some("T_13@2"))],
        );
        assert!(shown.figure_withheld(FigureSet::Fig4).is_some());
        // T_12 is not the full product: r_1M does not hold it.
        assert_withheld(&shown, &[("T_12", Some("T_12@1")), ("T_23", None)]);
    }
}
