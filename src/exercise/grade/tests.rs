use super::*;

#[test]
fn a_revealed_step_is_never_counted_correct() {
    let exercise =
        crate::exercise::load(include_str!("../../../exercises/rtt-variants.toml")).unwrap();
    let key = answer_key(&exercise.for_student("ana").unwrap().exercise).unwrap();
    let numbers = |k: usize| {
        let v: Vec<String> = key[k].1.iter().map(|x| format!("{x}")).collect();
        format!("[{}]", v.join(", "))
    };
    let file = |revealed: &str| {
        format!(
            "chainlab-answers = 1\nstudent = \"ana\"\n{revealed}\n[answers]\n\"r_1M@t\" = {}\n\"v_1M@t\" = {}\n",
            numbers(0),
            numbers(1)
        )
    };
    let files = vec![
        ("plain.toml".to_string(), file("")),
        ("shown.toml".to_string(), file("revealed = [\"r_1M@t\"]")),
    ];
    let class = grade_class(&exercise, &files).unwrap();
    let [plain, shown] = &class.students[..] else {
        panic!("{class:?}")
    };
    let status =
        |s: &StudentGrade, step: &str| s.steps.iter().find(|g| g.step == step).map(|g| g.status);
    assert_eq!(status(plain, "r_1M@t"), Some(StepStatus::Correct));
    assert_eq!(status(shown, "r_1M@t"), Some(StepStatus::Revealed));
    assert_eq!(status(shown, "v_1M@t"), Some(StepStatus::Correct));
    assert!((plain.score - 2.0 / 8.0).abs() < 1e-12, "{}", plain.score);
    assert!((shown.score - 1.0 / 8.0).abs() < 1e-12, "{}", shown.score);
    let summary = class.summary();
    assert_eq!(summary[6].statuses.get("revealed"), Some(&1));
    assert!(class.to_csv().contains(",revealed,"));

    let bad = vec![("bad.toml".to_string(), file("revealed = \"r_1M@t\""))];
    let class = grade_class(&exercise, &bad).unwrap();
    assert!(class.students.is_empty());
    assert!(
        class.problems[0]
            .message
            .contains("revealed is a list of step names"),
        "{:?}",
        class.problems
    );
}

/// The text says a transposed rotation once, as the page: the step's finding, not
/// again for each of the six entries it explains (the CSV and JSON keep every kind).
#[test]
fn the_text_says_the_steps_finding_and_not_each_entry_it_explains() {
    let exercise = crate::exercise::load(
        "chainlab-exercise = 1\ntitle = \"t\"\nstatement = \"s\"\nmodel = \"rr-conventional\"\nsteps = [\"T_12\", \"r_1M\"]\n",
    )
    .unwrap();
    let files = vec![(
        "bob.toml".to_string(),
        "chainlab-answers = 1\nstudent = \"bob\"\nlabels = true\n[answers]\nT_12 = \"[cos(q1) sin(q1) 0 0; -sin(q1) cos(q1) 0 0; 0 0 1 0; 0 0 0 1]\"\nr_1M = \"[l2*cos(q1)+l3*cos(q2); l2*sin(q1)+l3*sin(q1+q2); 0; 1]\"\n"
            .to_string(),
    )];
    let class = grade_class(&exercise, &files).unwrap();
    let t12 = &class.students[0].steps[0];
    assert_eq!(t12.step, "T_12");
    assert!(
        t12.said.iter().any(|m| m.contains("transposed")),
        "{:?}",
        t12.said
    );
    assert!(
        !t12.said.iter().any(|m| m.contains("sign of this entry")),
        "the entries the transposed block explains are said again: {:?}",
        t12.said
    );
    assert!(t12.kinds().contains(&"sign-reversed"), "{:?}", t12.kinds());
    // Where no finding of the step explains an entry, the entry's own best one is said.
    let r = &class.students[0].steps[1];
    assert_eq!(r.said.len(), 1, "{:?}", r.said);
    assert!(r.said[0].contains("q2 alone"), "{:?}", r.said);
    let text = class.to_text("t");
    assert!(
        text.contains("transposed") && !text.contains("sign of this entry"),
        "{text}"
    );
}
