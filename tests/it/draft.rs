//! The chain editor's state (`chainlab::model::draft`): the paper's R-R built from
//! nothing is the built-in `rr-paper`; drafts round-trip through chains, chain files and
//! stored JSON; every invalid field gives its error at that field; units are converted.

use std::f64::consts::PI;

use chainlab::i18n::english;
use chainlab::kinematics::{DhConvention, Elementary, MotionLaw, TransformSpec, Unit};
use chainlab::model::draft::{
    restore, Coefficient, DhEntry, Draft, Field, Law, MemberKind, StoredProblem,
    DRAFT_FORMAT_VERSION,
};
use chainlab::model::{load, load_builtin, load_builtin_model, load_model, BUILTIN};
use chainlab::ui::chain_editor::caption::{elementary_caption_in, elementary_matrix_text};

/// The paper's R-R (eqs. 4–6), built field by field from an empty chain, as a student
/// does in the editor.
fn rr_from_nothing() -> Draft {
    let mut d = Draft::empty();
    d.name = "rr-paper".into();
    d.add_member(MemberKind::Operations);
    d.members[0].ops[0].kind = Elementary::Z6;
    d.members[0].ops[0].arg = "phi2".into();
    d.add_member(MemberKind::Operations);
    d.members[1].ops[0].kind = Elementary::Z6;
    d.members[1].ops[0].arg = "phi3".into();
    d.add_operation(1);
    d.members[1].ops[1].kind = Elementary::Z1;
    d.members[1].ops[1].arg = "l2".into();
    d.point = ["l3".into(), "0".into(), "0".into()];
    for (name, value) in [("l2", "0.4"), ("l3", "0.3")] {
        d.add_parameter();
        let p = d.parameters.last_mut().unwrap();
        p.name = name.into();
        p.value = value.into();
    }
    for (name, label) in [("phi2", "q1"), ("phi3", "q2")] {
        d.add_joint();
        let j = d.joints.last_mut().unwrap();
        j.name = name.into();
        j.label = label.into();
        j.motion.law = Law::Linear;
        j.motion.q0 = "0".into();
        j.motion.omega = "0.35".into();
        j.range = ["-3.141592653589793".into(), "3.141592653589793".into()];
    }
    d.time = ["1".into(), "0.001".into(), "30".into()];
    d
}

#[test]
fn the_paper_rr_built_from_nothing_is_the_builtin_rr_paper() {
    let built = rr_from_nothing().build().unwrap();
    let paper = load_builtin("rr-paper").unwrap();
    let (mut a, b) = (built.spec().clone(), paper.spec().clone());
    a.title.clone_from(&b.title);
    a.description.clone_from(&b.description);
    assert_eq!(a, b);
    for t in [1.0, 2.5, 17.0, 30.0] {
        let (x, y) = (built.evaluate(t).unwrap(), paper.evaluate(t).unwrap());
        assert!(x.r_1m().abs_diff_eq(y.r_1m(), 0.0), "t = {t}");
        assert!(x.v_1m().abs_diff_eq(y.v_1m(), 0.0), "t = {t}");
        assert!(x.a_1m().abs_diff_eq(y.a_1m(), 0.0), "t = {t}");
        // eq. (8): one straight link l2 + l3 at φ2 + φ3.
        let angle = 0.7 * t;
        assert!((x.r_1m().x - 0.7 * angle.cos()).abs() < 1e-12);
        assert!((x.r_1m().y - 0.7 * angle.sin()).abs() < 1e-12);
    }
}

#[test]
fn an_empty_draft_says_it_needs_a_member() {
    let errors = Draft::empty().build().unwrap_err();
    assert_eq!(errors.len(), 1);
    assert_eq!(errors[0].field, Field::Members);
    assert!(errors[0]
        .what()
        .render(english())
        .contains("at least one transform"));
}

#[test]
fn every_builtin_round_trips_through_a_draft_and_its_chain_file() {
    for b in BUILTIN {
        let model = load_builtin_model(b.name).unwrap();
        let chain = model.chain();
        let draft = Draft::from_model(&model);
        let rebuilt = draft
            .build_model()
            .unwrap_or_else(|e| panic!("{}: {e:?}", b.name));
        assert_eq!(rebuilt.chain().spec(), chain.spec(), "{}: draft", b.name);
        assert_eq!(rebuilt.translations(), model.translations(), "{}", b.name);
        let text = draft.to_toml().unwrap();
        let loaded = load_model(&text).unwrap_or_else(|e| panic!("{}: {e}\n{text}", b.name));
        assert_eq!(
            loaded.chain().spec(),
            chain.spec(),
            "{}: chain file\n{text}",
            b.name
        );
        // The title and description in every language, as the file gave them.
        assert_eq!(loaded.translations(), model.translations(), "{}", b.name);
        // The file is read back into the same draft (numbers shown as they were).
        assert_eq!(Draft::from_model(&loaded), draft, "{}", b.name);
        // And the stored JSON.
        assert_eq!(
            Draft::from_json(&draft.to_json()).unwrap(),
            draft,
            "{}",
            b.name
        );
    }
}

#[test]
fn the_chain_file_keeps_units_labels_dh_rows_and_odd_names() {
    let mut d = rr_from_nothing();
    d.name = "my \"arm\"".into();
    d.title = "A test".into();
    d.parameters[0].name = "φ_len".into();
    d.parameters[0].value = "400".into();
    d.parameters[0].unit = Unit::Millimetre;
    d.members[1].ops[1].arg = "φ_len".into();
    d.joints[1].unit = Unit::Degree;
    d.joints[1].motion.omega = "20".into();
    d.joints[1].range = ["-180".into(), "180".into()];
    d.add_member(MemberKind::Dh);
    d.members[2].dh.theta = "pi/2".into();
    d.members[2].dh.convention = DhConvention::Modified;
    let text = d.to_toml().unwrap();
    assert!(
        text.contains("\"φ_len\" = { value = 400.0, unit = \"mm\" }"),
        "{text}"
    );
    assert!(text.contains("name = \"my \\\"arm\\\"\""), "{text}");
    assert!(text.contains("unit = \"deg\""), "{text}");
    assert!(text.contains("convention = \"modified\""), "{text}");
    let loaded = load(&text).unwrap();
    assert_eq!(loaded.spec(), d.build().unwrap().spec());
    // Read back: the same numbers in the same units, and the same file again.
    let back = Draft::from_chain(&loaded);
    assert_eq!((&back.parameters, &back.joints), (&d.parameters, &d.joints));
    assert_eq!(back.to_toml().unwrap(), text);
}

#[test]
fn millimetres_and_degrees_are_stored_in_si_and_shown_as_typed() {
    let mut d = rr_from_nothing();
    d.parameters[0].value = "400".into();
    d.parameters[0].unit = Unit::Millimetre;
    d.joints[0].unit = Unit::Degree;
    d.joints[0].motion.q0 = "90".into();
    d.joints[0].motion.omega = "20".into();
    d.joints[0].range = ["-180".into(), "180".into()];
    let chain = d.build().unwrap();
    let spec = chain.spec();
    assert_eq!(spec.parameters[0].value, 0.4);
    assert_eq!(spec.parameters[0].unit, Unit::Millimetre);
    let j = &spec.joints[0];
    match j.motion {
        MotionLaw::Linear { q0, omega } => {
            assert!((q0 - PI / 2.0).abs() < 1e-15);
            assert!((omega - 20.0 * PI / 180.0).abs() < 1e-15);
        }
        other => panic!("{other:?}"),
    }
    let (a, b) = j.range.unwrap();
    assert!((a + PI).abs() < 1e-15 && (b - PI).abs() < 1e-15);
    // Shown as entered: 400 mm, 90°, not 0.4 or 1.5707963267948966.
    let back = Draft::from_chain(&chain);
    assert_eq!(back.parameters[0].value, "400");
    assert_eq!(back.joints[0].motion.q0, "90");
    assert_eq!(back.joints[0].motion.omega, "20");
    assert_eq!(back.joints[0].range, ["-180".to_string(), "180".into()]);
    // At t = 0 the arm points up (φ2 = 90°): M at (0, 0.4 + 0.3).
    let r = chain.evaluate(0.0).unwrap().r_1m();
    assert!(r.x.abs() < 1e-12 && (r.y - 0.7).abs() < 1e-12, "{r}");
}

/// `d` changed by `edit` gives exactly one error, at `field`, whose message contains
/// `message` (and, for an expression, at `column`).
fn one_error(edit: impl FnOnce(&mut Draft), field: Field, message: &str, column: Option<usize>) {
    let mut d = rr_from_nothing();
    edit(&mut d);
    let before = d.clone();
    let errors = d.build().unwrap_err();
    assert_eq!(d, before, "building changes nothing typed");
    // The first error is at the field; after a bad name only the uses of that name
    // may follow (they are undefined now).
    let e = &errors[0];
    for later in &errors[1..] {
        assert!(
            matches!(field, Field::ParameterName(_) | Field::JointName(_))
                && later.what().render(english()).starts_with("unknown symbol"),
            "{field}: {errors:?}"
        );
        assert!(
            !later.what().render(english()).contains("stand_in"),
            "{later}"
        );
    }
    assert_eq!(e.field, field, "{e}");
    assert!(
        e.what().render(english()).contains(message),
        "{field}: {}",
        e.what().render(english())
    );
    assert_eq!(e.column, column, "{field}: {e}");
    assert_eq!(Field::from_path(&field.to_string()), Some(field), "{field}");
}

#[test]
fn every_invalid_field_gives_its_error_at_that_field() {
    one_error(|d| d.name = " ".into(), Field::Name, "needs a name", None);
    one_error(
        |d| d.members[1].ops[1].arg = "l2 + l4".into(),
        Field::Operation { member: 1, op: 1 },
        "unknown symbol 'l4'",
        Some(6),
    );
    one_error(
        |d| d.members[0].ops[0].arg = "phi2 +".into(),
        Field::Operation { member: 0, op: 0 },
        "after '+'",
        Some(7),
    );
    one_error(
        |d| d.members[0].ops[0].arg = String::new(),
        Field::Operation { member: 0, op: 0 },
        "",
        Some(1),
    );
    one_error(
        |d| {
            d.members[0].kind = MemberKind::Dh;
            d.members[0].dh.theta = "phi2".into();
            d.members[0].dh.a = "2 l2".into();
        },
        Field::Dh {
            member: 0,
            entry: DhEntry::A,
        },
        "",
        Some(3),
    );
    one_error(
        |d| d.point[2] = "b".into(),
        Field::Point(2),
        "unknown symbol 'b'",
        Some(1),
    );
    one_error(
        |d| d.parameters[1].value = "0,3".into(),
        Field::ParameterValue(1),
        "not a number",
        None,
    );
    one_error(
        |d| d.parameters[0].value = "inf".into(),
        Field::ParameterValue(0),
        "finite",
        None,
    );
    one_error(
        |d| d.parameters[1].name = "t".into(),
        Field::ParameterName(1),
        "reserved",
        None,
    );
    one_error(
        |d| d.parameters[1].name = "l2".into(),
        Field::ParameterName(1),
        "defined twice",
        None,
    );
    one_error(
        |d| d.joints[0].name = "2x".into(),
        Field::JointName(0),
        "starts with a letter",
        None,
    );
    one_error(
        |d| d.joints[1].motion.omega = String::new(),
        Field::Motion {
            joint: 1,
            coefficient: Coefficient::Omega,
        },
        "enter a number",
        None,
    );
    one_error(
        |d| {
            d.joints[0].motion.law = Law::Harmonic;
            d.joints[0].motion.amplitude = "1".into();
            d.joints[0].motion.frequency = "x".into();
        },
        Field::Motion {
            joint: 0,
            coefficient: Coefficient::Frequency,
        },
        "not a number",
        None,
    );
    one_error(
        |d| d.joints[0].range[0] = "4".into(),
        Field::Range { joint: 0, end: 1 },
        "must be less than its max",
        None,
    );
    one_error(
        |d| d.joints[0].range[1] = String::new(),
        Field::Range { joint: 0, end: 1 },
        "enter a number",
        None,
    );
    one_error(
        |d| d.time[1] = "0".into(),
        Field::Time(1),
        "dt must be positive",
        None,
    );
    one_error(
        |d| d.time[2] = "0".into(),
        Field::Time(2),
        "before the start",
        None,
    );
    one_error(
        |d| d.time[0] = "one".into(),
        Field::Time(0),
        "not a number",
        None,
    );
}

#[test]
fn every_bad_expression_is_reported_at_once() {
    let mut d = rr_from_nothing();
    d.members[0].ops[0].arg = "phi9".into();
    d.members[1].ops[1].arg = "(l2".into();
    d.point[1] = "q".into();
    let fields: Vec<Field> = d.build().unwrap_err().iter().map(|e| e.field).collect();
    assert_eq!(
        fields,
        [
            Field::Operation { member: 0, op: 0 },
            Field::Operation { member: 1, op: 1 },
            Field::Point(1),
        ]
    );
    // Names too, with the expressions after them.
    let mut d = rr_from_nothing();
    d.parameters[0].name = String::new();
    d.joints[1].name = "l3".into();
    d.members[0].ops[0].arg = "phi2 *".into();
    let fields: Vec<Field> = d.build().unwrap_err().iter().map(|e| e.field).collect();
    assert_eq!(
        fields,
        [
            Field::ParameterName(0),
            Field::JointName(1),
            Field::Operation { member: 0, op: 0 },
            // l2 and phi3 are gone with their names.
            Field::Operation { member: 1, op: 0 },
            Field::Operation { member: 1, op: 1 },
        ]
    );
    // Numbers: every bad one at once too.
    let mut d = rr_from_nothing();
    d.parameters[0].value = "a".into();
    d.time[1] = String::new();
    assert_eq!(d.build().unwrap_err().len(), 2);
}

#[test]
fn optional_law_numbers_default_to_zero_and_switching_the_law_keeps_what_was_typed() {
    let mut d = rr_from_nothing();
    d.joints[0].motion.q0 = String::new();
    d.joints[0].motion.law = Law::Quadratic;
    d.joints[0].motion.epsilon = "0.2".into();
    let chain = d.build().unwrap();
    assert_eq!(
        chain.joints()[0].motion,
        MotionLaw::Quadratic {
            q0: 0.0,
            omega: 0.35,
            epsilon: 0.2
        }
    );
    d.joints[0].motion.law = Law::Constant;
    let errors = d.build().unwrap_err();
    assert_eq!(
        errors[0].field,
        Field::Motion {
            joint: 0,
            coefficient: Coefficient::Q0
        }
    );
    d.joints[0].motion.law = Law::Quadratic;
    assert_eq!(d.joints[0].motion.omega, "0.35");
    assert!(d.build().is_ok());
    // A member switched to a DH row and back keeps its matrices.
    let before = d.members[1].ops.clone();
    let r_before = d.build().unwrap().evaluate(2.0).unwrap().r_1m();
    d.members[1].kind = MemberKind::Dh;
    d.members[1].kind = MemberKind::Operations;
    assert_eq!(d.members[1].ops, before);
    let r_after = d.build().unwrap().evaluate(2.0).unwrap().r_1m();
    assert_eq!(r_before, r_after);
}

#[test]
fn members_and_operations_are_added_removed_and_reordered() {
    let mut d = rr_from_nothing();
    // T_23 = T_Z1(l2)·T_Z6(phi3): the conventional arm.
    assert!(d.move_operation(1, 1, 0));
    assert!(!d.move_operation(1, 1, 5));
    let spec = d.to_spec().unwrap();
    assert_eq!(
        spec.transforms[1],
        TransformSpec::Operations(vec!["T_Z1(l2)".into(), "T_Z6(phi3)".into()])
    );
    let conventional = load_builtin("rr-conventional").unwrap();
    let r = d.build().unwrap().evaluate(3.0).unwrap().r_1m();
    assert!(r.abs_diff_eq(conventional.evaluate(3.0).unwrap().r_1m(), 1e-15));
    assert!(d.move_member(0, 1));
    assert_eq!(d.members[1].ops[0].arg, "phi2");
    d.remove_member(0);
    assert_eq!(d.members.len(), 1);
    d.remove_member(7);
    d.remove_operation(0, 0);
    assert!(d.members[0].ops.is_empty());
    // An empty product is the identity: T_12 = I, so r_1M is r_2M = [l3, 0, 0].
    let chain = d.build().unwrap();
    let k = chain.evaluate(1.0).unwrap();
    assert_eq!(k.r_1m(), glam::DVec4::new(0.3, 0.0, 0.0, 1.0));
    d.remove_parameter(1);
    let e = d.build().unwrap_err();
    assert_eq!(e[0].field, Field::Point(0), "l3 is gone");
    d.add_joint();
    assert!(d.move_joint(2, 0));
    assert_eq!(d.joints[0].name, "");
    d.remove_joint(0);
    assert_eq!(d.joints.len(), 2);
}

#[test]
fn stored_drafts_have_a_version_and_unreadable_ones_are_refused() {
    let d = rr_from_nothing();
    let json = d.to_json();
    assert!(
        json.contains(&format!("\"version\":{DRAFT_FORMAT_VERSION}")),
        "{json}"
    );
    assert!(json.contains("\"kind\":\"T_Z6\""), "{json}");
    assert_eq!(restore(Some(&json)).draft, Some(d));
    assert_eq!(restore(None).draft, None);
    let r = restore(Some("{\"version\": 1, \"members\": 7"));
    assert!(matches!(
        r.error.map(|e| e.problem),
        Some(StoredProblem::NotJson { .. })
    ));
    assert_eq!(
        restore(Some("{\"version\": 9}")).error.map(|e| e.problem),
        Some(StoredProblem::UnsupportedVersion { found: 9 })
    );
    assert_eq!(
        restore(Some("{}")).error.map(|e| e.problem),
        Some(StoredProblem::NoVersion)
    );
    let bad = json.replace("\"T_Z6\"", "\"T_Z9\"");
    let r = restore(Some(&bad));
    assert!(
        matches!(&r.error, Some(e) if matches!(&e.problem, StoredProblem::Invalid { message } if message.contains("T_Z9"))),
        "{r:?}"
    );
}

#[test]
fn the_list_of_matrices_shows_what_each_one_is() {
    let captions: Vec<String> = Elementary::ALL
        .into_iter()
        .map(|e| elementary_caption_in(e, english()))
        .collect();
    assert_eq!(
        captions,
        [
            "T_Z1 translate x",
            "T_Z2 translate y",
            "T_Z3 translate z",
            "T_Z4 rotate x",
            "T_Z5 rotate y",
            "T_Z6 rotate z"
        ]
    );
    let m = elementary_matrix_text(Elementary::Z6, "phi2");
    assert_eq!(m[0], ["cos(phi2)", "-sin(phi2)", "0", "0"]);
    assert_eq!(m[1], ["sin(phi2)", "cos(phi2)", "0", "0"]);
    assert_eq!(m[2], ["0", "0", "1", "0"]);
    let m = elementary_matrix_text(Elementary::Z1, "d4 + eta34");
    assert_eq!(m[0], ["1", "0", "0", "(d4 + eta34)"]);
    let m = elementary_matrix_text(Elementary::Z5, "");
    assert_eq!(m[0], ["cos(φ)", "0", "sin(φ)", "0"]);
    assert_eq!(m[2], ["-sin(φ)", "0", "cos(φ)", "0"]);
    let m = elementary_matrix_text(Elementary::Z4, "a");
    assert_eq!(m[1], ["0", "cos(a)", "-sin(a)", "0"]);
    assert_eq!(m[2], ["0", "sin(a)", "cos(a)", "0"]);
    // Each preview is the matrix the core multiplies (checked numerically).
    for kind in Elementary::ALL {
        let x = 0.7_f64;
        let text = elementary_matrix_text(kind, "x");
        let m = kind.matrix(x);
        for (i, row) in text.iter().enumerate() {
            for (j, cell) in row.iter().enumerate() {
                let v = match cell.as_str() {
                    "0" => 0.0,
                    "1" => 1.0,
                    "x" => x,
                    "cos(x)" => x.cos(),
                    "sin(x)" => x.sin(),
                    "-sin(x)" => -x.sin(),
                    other => panic!("{other}"),
                };
                assert!((m.col(j)[i] - v).abs() < 1e-15, "{kind:?} [{i}][{j}]");
            }
        }
    }
}

#[test]
fn field_paths_read_back() {
    for f in [
        Field::Name,
        Field::Members,
        Field::Operation { member: 3, op: 12 },
        Field::Dh {
            member: 0,
            entry: DhEntry::Alpha,
        },
        Field::Point(1),
        Field::ParameterName(2),
        Field::ParameterValue(0),
        Field::JointName(4),
        Field::Motion {
            joint: 1,
            coefficient: Coefficient::Phase,
        },
        Field::Range { joint: 2, end: 1 },
        Field::Time(0),
    ] {
        assert_eq!(Field::from_path(&f.to_string()), Some(f), "{f}");
    }
    for bad in [
        "",
        "members[",
        "members[x].ops[0]",
        "point[3]",
        "time.t2",
        "joints[0].range[2]",
    ] {
        assert_eq!(Field::from_path(bad), None, "{bad}");
    }
}

#[cfg(not(target_arch = "wasm32"))]
mod properties {
    use super::*;
    use proptest::prelude::*;

    /// Whether `field` names something the draft has.
    fn exists(d: &Draft, field: Field) -> bool {
        match field {
            Field::Name | Field::Members | Field::Time(0..=2) | Field::Point(0..=2) => true,
            Field::Operation { member, op } => d
                .members
                .get(member)
                .is_some_and(|m| m.kind == MemberKind::Operations && op < m.ops.len()),
            Field::Dh { member, .. } => d
                .members
                .get(member)
                .is_some_and(|m| m.kind == MemberKind::Dh),
            Field::ParameterName(i) | Field::ParameterValue(i) => i < d.parameters.len(),
            Field::JointName(i)
            | Field::Motion { joint: i, .. }
            | Field::Range { joint: i, .. } => i < d.joints.len(),
            Field::Time(_) | Field::Point(_) => false,
        }
    }

    proptest! {
        /// Whatever is typed into any field, building never panics, changes nothing
        /// typed, and every problem is at a field the draft has.
        #[test]
        fn any_text_anywhere_gives_problems_at_existing_fields(
            texts in prop::collection::vec("[ -~φ]{0,12}", 12),
            dh in any::<bool>(),
        ) {
            let mut d = rr_from_nothing();
            if dh {
                d.members[0].kind = MemberKind::Dh;
            }
            let t = |k: usize| texts[k].clone();
            d.members[0].ops[0].arg = t(0);
            d.members[0].dh.theta = t(1);
            d.members[1].ops[1].arg = t(2);
            d.point[1] = t(3);
            d.parameters[0].name = t(4);
            d.parameters[1].value = t(5);
            d.joints[0].name = t(6);
            d.joints[1].motion.omega = t(7);
            d.joints[0].range[1] = t(8);
            d.time[1] = t(9);
            d.name = t(10);
            d.joints[1].label = t(11);
            let before = d.clone();
            if let Err(errors) = d.build() {
                prop_assert!(!errors.is_empty());
                for e in &errors {
                    prop_assert!(exists(&d, e.field), "{e}");
                    prop_assert!(!e.what().render(english()).is_empty());
                    prop_assert_eq!(Field::from_path(&e.field.to_string()), Some(e.field));
                }
            }
            prop_assert_eq!(&d, &before);
            prop_assert_eq!(Draft::from_json(&d.to_json()).unwrap(), d);
        }

        /// Any draft of elementary operations with numeric arguments round-trips through
        /// its chain file and its JSON.
        #[test]
        fn numeric_chains_round_trip(
            rows in prop::collection::vec(prop::collection::vec((0usize..6, -10.0f64..10.0), 0..4), 1..5),
            point in prop::array::uniform3(-5.0f64..5.0),
        ) {
            let mut d = Draft::empty();
            for (i, row) in rows.iter().enumerate() {
                d.add_member(MemberKind::Operations);
                d.members[i].ops.clear();
                for &(k, x) in row {
                    d.add_operation(i);
                    let op = d.members[i].ops.last_mut().unwrap();
                    op.kind = Elementary::ALL[k];
                    op.arg = format!("{x}");
                }
            }
            d.point = point.map(|x| format!("{x}"));
            let chain = d.build().unwrap();
            let loaded = load(&d.to_toml().unwrap()).unwrap();
            prop_assert_eq!(loaded.spec(), chain.spec());
            prop_assert_eq!(Draft::from_json(&d.to_json()).unwrap(), d);
        }
    }
}

#[test]
fn a_chain_with_problems_in_several_fields_has_each_at_its_field() {
    let mut d = rr_from_nothing();
    d.members[0].ops[0].arg = "phi2 +".into();
    d.point[1] = "l9".into();
    let errors = d.build().unwrap_err();
    let fields: Vec<Field> = errors.iter().map(|e| e.field).collect();
    assert_eq!(
        fields,
        [Field::Operation { member: 0, op: 0 }, Field::Point(1)],
        "{errors:?}"
    );
    assert_eq!(errors[0].column, Some(7));
    assert!(
        errors[1].what().to_string().contains("unknown symbol 'l9'"),
        "{}",
        errors[1]
    );
    // Without any member the chain has no transform, and the point is still wrong.
    d.members.clear();
    let errors = d.build().unwrap_err();
    let fields: Vec<Field> = errors.iter().map(|e| e.field).collect();
    assert_eq!(fields, [Field::Members, Field::Point(1)], "{errors:?}");
}
