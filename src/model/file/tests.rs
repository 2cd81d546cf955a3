#![allow(clippy::unwrap_used)]
use super::*;

const HEAD: &str = "chainlab = 1\nname = \"x\"\npoint = [\"l\", 0, 0]\n";

fn err(body: &str) -> ModelError {
    load(&format!("{HEAD}{body}")).unwrap_err()
}

#[test]
fn every_builtin_loads() {
    for b in crate::model::BUILTIN {
        let chain = load(b.source).unwrap_or_else(|e| panic!("{}: {e}", b.name));
        assert_eq!(chain.spec().name, b.name);
        assert!(chain.evaluate(chain.grid().time(0)).is_ok());
    }
}

#[test]
fn expression_errors_point_into_the_string() {
    let e = err("[parameters]\nl = 1\n[[joints]]\nname = \"q1\"\nmotion = { law = \"constant\", q0 = 0 }\n[[transforms]]\nops = [\"T_Z6(q1)\", \"T_Z1(l + l4)\"]\n");
    // `ops = ["T_Z6(q1)", "T_Z1(l + l4)"]`: the second string opens at column 20 and
    // `l4` is character 10 of its text.
    assert_eq!((e.line, e.column), (10, 30));
    assert!(
        e.message.starts_with("unknown symbol 'l4'"),
        "{}",
        e.message
    );
}

#[test]
fn structural_errors_name_line_and_field() {
    let e = err("[[transforms]]\nops = [\"T_Z9(1)\"]\n");
    assert_eq!((e.line, e.column), (5, 9));
    assert!(e.message.contains("unknown elementary matrix 'T_Z9'"));
    let e = err("[[transforms]]\nops = [\"T_Z1(1)\"]\nfoo = 3\n");
    assert_eq!(e.line, 6);
    assert!(e.message.contains("foo"), "{}", e.message);
    let e = err("[[transforms]]\n");
    assert!(e.message.contains("exactly one"), "{}", e.message);
    let e = err(
        "[parameters]\nl = { value = 1, unit = \"inch\" }\n[[transforms]]\nops = [\"T_Z1(l)\"]\n",
    );
    assert_eq!((e.line, e.field.as_str()), (5, "parameters.l"));
    let e = err("[time]\nt0 = 0\ndt = 0\nt1 = 1\n[[transforms]]\nops = [\"T_Z1(1)\"]\n");
    assert_eq!(e.field, "time");
    assert!(e.message.contains("dt must be positive"));
    let e = load("chainlab = 2\nname = \"x\"\npoint = [0, 0, 0]\ntransforms = []\n").unwrap_err();
    assert_eq!((e.line, e.field.as_str()), (1, "chainlab"));
    let e =
        load("chainlab = 1\nname = \"x\"\npoint = [0, 0]\n[[transforms]]\nops = []\n").unwrap_err();
    assert_eq!((e.line, e.field.as_str()), (3, "point"));
    let e = load("chainlab = 1\nname = = \"x\"\n").unwrap_err();
    assert_eq!(e.line, 2);
}

#[test]
fn values_of_the_wrong_kind_are_named_where_they_are_written() {
    let e =
        load("chainlab = 1\nname = \"x\"\npoint = [0, true, 0]\ntransforms = []\n").unwrap_err();
    assert_eq!((e.line, e.column, e.field.as_str()), (3, 13, ""));
    assert_eq!(
        e.message,
        "invalid type: boolean `true`, expected a number or an expression (a string)"
    );
    let e =
        err("[parameters]\nl = { value = 1, scale = 2 }\n[[transforms]]\nops = [\"T_Z1(l)\"]\n");
    assert_eq!((e.line, e.column), (5, 18));
    assert_eq!(
        e.message,
        "unknown field `scale`, expected one of `value`, `unit`, `range`"
    );
    let e = err("[parameters]\nl = \"0.4\"\n[[transforms]]\nops = [\"T_Z1(l)\"]\n");
    assert_eq!((e.line, e.column), (5, 5));
    assert!(
        e.message
            .starts_with("invalid type: string \"0.4\", expected a number or a table"),
        "{}",
        e.message
    );
    let joint = |motion: &str| {
        err(&format!("[parameters]\nl = 1\n[[joints]]\nname = \"q\"\nmotion = {motion}\n[[transforms]]\nops = [\"T_Z6(q)\"]\n"))
    };
    let e = joint("{ law = \"spin\", q0 = 0 }");
    assert_eq!((e.line, e.column), (8, 18));
    assert_eq!(
        e.message,
        "unknown variant `spin`, expected one of `constant`, `linear`, `quadratic`, `harmonic`"
    );
    let e = joint("{ law = \"linear\", q0 = 1 }");
    assert_eq!(
        (e.line, e.column, e.message.as_str()),
        (8, 10, "missing field `omega`")
    );
    let e = joint("{ law = \"linear\", omgea = 1 }");
    assert_eq!((e.line, e.column), (8, 28));
    assert_eq!(e.message, "unknown field `omgea`, expected `q0` or `omega`");
    let e = joint("{ q0 = 0 }");
    assert_eq!(e.message, "missing field `law`");
    let e = err("[[transforms]]\nops = [\"T_Z1(1)\"]\n[time]\nt0 = 0\ndt = 0.1\n");
    assert_eq!((e.line, e.message.as_str()), (6, "missing field `t1`"));
    let e = load("chainlab = 1\npoint = [0, 0, 0]\ntransforms = []\n").unwrap_err();
    assert_eq!(
        (e.line, e.column, e.message.as_str()),
        (1, 1, "missing field `name`")
    );
    let e =
        load("chainlab = \"1\"\nname = \"x\"\npoint = [0, 0, 0]\ntransforms = []\n").unwrap_err();
    assert_eq!((e.line, e.column), (1, 12));
    assert_eq!(e.message, "invalid type: string \"1\", expected an integer");
}

#[test]
fn too_many_transforms_are_refused() {
    let body = "[[transforms]]\nops = [\"T_Z1(1)\"]\n".repeat(MAX_TRANSFORMS + 1);
    let e = err(&body);
    assert_eq!(e.field, "transforms");
    assert!(e.message.contains("at most 64"), "{}", e.message);
    assert!(load(&format!(
        "{HEAD}[parameters]\nl = 1\n{}",
        "[[transforms]]\nops = [\"T_Z1(1)\"]\n".repeat(MAX_TRANSFORMS)
    ))
    .is_ok());
}

#[test]
fn units_are_converted_to_si() {
    let chain = load(&format!(
        "{HEAD}[parameters]\nl = {{ value = 300, unit = \"mm\" }}\n[[joints]]\nname = \"q\"\nunit = \"deg\"\nmotion = {{ law = \"linear\", q0 = 90, omega = 180 }}\n[[transforms]]\nops = [\"T_Z6(q)\"]\n"
    ))
    .unwrap();
    let k = chain.evaluate(0.0).unwrap();
    assert!((k.r_1m().y - 0.3).abs() < 1e-15);
    assert!((k.v_1m().x + 0.3 * std::f64::consts::PI).abs() < 1e-12);
}

/// Each `(entry, message)` of `cases`, written into a file by `file`, is refused at
/// `field` (and `line`, when given) with a message that contains `message`.
fn assert_refused(
    cases: &[(&str, &str)],
    file: impl Fn(&str) -> String,
    (field, line): (&str, Option<usize>),
) {
    for (entry, message) in cases {
        let e = load(&file(entry)).unwrap_err();
        assert_eq!(e.field, field, "{entry}");
        if let Some(line) = line {
            assert_eq!(e.line, line, "{entry}");
        }
        assert!(e.message.contains(message), "{entry}: {}", e.message);
    }
}

#[test]
fn joint_ranges_are_read_in_the_joints_unit_and_checked() {
    const ONE: &str = "chainlab = 1\nname = \"x\"\npoint = [1, 0, 0]\n";
    let joint = |range: &str| {
        format!(
            "{ONE}[[joints]]\nname = \"q\"\nunit = \"deg\"\nmotion = {{ law = \"constant\", q0 = 0 }}\n{range}\n[[transforms]]\nops = [\"T_Z6(q)\"]\n"
        )
    };
    let chain = load(&joint("range = [-90, 180]")).unwrap();
    let (a, b) = chain.joints()[0].range.unwrap();
    assert!((a + std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    assert!((b - std::f64::consts::PI).abs() < 1e-15);
    let chain = load(&joint("")).unwrap();
    assert_eq!(chain.joints()[0].range, None);
    let mm = load(&format!(
        "{ONE}[[joints]]\nname = \"s\"\nunit = \"mm\"\nrange = [0, 250]\nmotion = {{ law = \"constant\", q0 = 0 }}\n[[transforms]]\nops = [\"T_Z1(s)\"]\n"
    ))
    .unwrap();
    assert_eq!(mm.joints()[0].range, Some((0.0, 0.25)));
    assert_refused(
        &[
            ("range = [1, 1]", "min 1 must be less than its max 1"),
            ("range = [2, -1]", "must be less than its max"),
            ("range = [0, inf]", "finite"),
            ("range = [nan, 1]", "finite"),
            ("range = [1]", "two numbers"),
            ("range = [0, 1, 2]", "this has 3"),
        ],
        joint,
        ("joints[0].range", Some(8)),
    );
    let e = load(&joint("range = [0, \"pi\"]")).unwrap_err();
    assert_eq!(e.line, 8, "{e}");
}

#[test]
fn parameter_ranges_are_read_in_the_parameters_unit_and_checked() {
    const ONE: &str = "chainlab = 1\nname = \"x\"\npoint = [\"l\", 0, 0]\n";
    let with = |entry: &str| {
        format!("{ONE}[parameters]\nl = {entry}\n[[transforms]]\nops = [\"T_Z1(l)\"]\n")
    };
    let chain = load(&with("{ value = 300, unit = \"mm\", range = [100, 500] }")).unwrap();
    let p = &chain.spec().parameters[0];
    assert!((p.value - 0.3).abs() < 1e-15);
    let (a, b) = p.range.unwrap();
    assert!((a - 0.1).abs() < 1e-15 && (b - 0.5).abs() < 1e-15);
    assert_eq!(load(&with("0.4")).unwrap().spec().parameters[0].range, None);
    assert_refused(
        &[
            ("{ value = 1, range = [2, 1] }", "must be less than its max"),
            ("{ value = 1, range = [0, inf] }", "finite"),
            ("{ value = 1, range = [0] }", "this has 1"),
            ("{ value = 3, range = [0, 2] }", "outside the range [0, 2]"),
        ],
        with,
        ("parameters.l", None),
    );
}

#[test]
fn every_builtin_joint_has_a_range() {
    for b in crate::model::BUILTIN {
        let chain = load(b.source).unwrap();
        for j in chain.joints() {
            let (a, c) = j.range.unwrap_or_else(|| panic!("{} {}", b.name, j.name));
            assert!(a < c, "{} {}", b.name, j.name);
        }
    }
}
