#![allow(clippy::unwrap_used)]
//! The renderings of symbolic results: the paper's expanded form (Fig. 3 character for
//! character, eq. (16)), its equivalence with the canonical form for every entry of every
//! built-in model, LaTeX (eqs. (16), (18), (19)), MathML (well-formed and escaped) and
//! MATLAB text that reads back cell by cell.

// Only the chain builders: the assertion macros are for the numeric tests.
use crate::support;

use chainlab::expr::{parse, split_matrix};
use chainlab::kinematics::{Chain, Elementary, Place, Unit};
use chainlab::model::{load_builtin, BUILTIN};
use chainlab::symbolic::*;
use proptest::prelude::*;
use support::{build, joint, linear, ops, param, spec};

// ---------------------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------------------

fn form(text: &str) -> Form {
    Form::from_expr(&parse(text).unwrap_or_else(|e| panic!("{text}: {e}")))
        .unwrap_or_else(|e| panic!("{text}: {e}"))
}

fn paper(text: &str) -> PaperExpr {
    PaperExpr::from_expr(&parse(text).unwrap_or_else(|e| panic!("{text}: {e}")))
}

fn chains() -> Vec<(&'static str, Chain, SymbolicChain, PaperChain)> {
    BUILTIN
        .iter()
        .map(|b| {
            let chain = load_builtin(b.name).unwrap();
            let s = SymbolicChain::new(&chain).unwrap();
            let p = PaperChain::new(&chain).unwrap();
            (b.name, chain, s, p)
        })
        .collect()
}

/// Every matrix of a chain in both forms, with a name for messages.
fn matrix_pairs<'a>(
    s: &'a SymbolicChain,
    p: &'a PaperChain,
) -> Vec<(String, &'a Matrix4, &'a PaperMatrix)> {
    let mut out = Vec::new();
    for (i, (ms, mp)) in s.elementary().iter().zip(p.elementary()).enumerate() {
        assert_eq!(ms.len(), mp.len());
        for (j, (a, b)) in ms.iter().zip(mp).enumerate() {
            out.push((format!("T_{}{}[{}]", i + 1, i + 2, j + 1), a, b));
        }
    }
    for (i, (a, b)) in s.transforms().iter().zip(p.transforms()).enumerate() {
        out.push((format!("T_{}{}", i + 1, i + 2), a, b));
    }
    for (i, (a, b)) in s.partial().iter().zip(p.partial()).enumerate() {
        out.push((format!("T_1{}", i + 2), a, b));
    }
    assert_eq!(s.partial().len(), p.partial().len());
    out
}

/// The paper's LaTeX writes one-character subscripts without braces (`d_4`).
fn paper_braces(tex: &str) -> String {
    let mut out = String::new();
    let chars: Vec<char> = tex.chars().collect();
    let mut i = 0;
    while i < chars.len() {
        if chars[i] == '_' && chars.get(i + 1) == Some(&'{') && chars.get(i + 3) == Some(&'}') {
            out.push('_');
            out.push(chars[i + 2]);
            i += 4;
        } else {
            out.push(chars[i]);
            i += 1;
        }
    }
    out
}

/// Checks that `markup` is one well-formed `<math>` element of known presentation-MathML
/// elements: tags balanced, attributes quoted, text free of `<` and `>`, every `&` an
/// entity. Returns the text content.
fn well_formed_mathml(markup: &str) -> Result<String, String> {
    const ELEMENTS: [&str; 15] = [
        "math", "mrow", "mi", "mn", "mo", "msub", "msup", "msubsup", "mover", "mfrac", "msqrt",
        "mtable", "mtr", "mtd", "mspace",
    ];
    let check_text = |t: &str| -> Result<(), String> {
        if t.contains('>') {
            return Err(format!("'>' in text {t:?}"));
        }
        let mut rest = t;
        while let Some(p) = rest.find('&') {
            let after = &rest[p + 1..];
            let end = after
                .find(';')
                .ok_or(format!("unterminated entity in {t:?}"))?;
            let name = &after[..end];
            let ok = ["amp", "lt", "gt", "quot", "#39"].contains(&name)
                || (name.starts_with("#x") && name[2..].chars().all(|c| c.is_ascii_hexdigit()));
            if !ok {
                return Err(format!("unknown entity &{name}; in {t:?}"));
            }
            rest = &after[end + 1..];
        }
        Ok(())
    };
    let mut stack: Vec<String> = Vec::new();
    let mut text = String::new();
    let mut rest = markup;
    let mut roots = 0;
    while !rest.is_empty() {
        let Some(open) = rest.find('<') else {
            return Err(format!("text after the root: {rest:?}"));
        };
        let before = &rest[..open];
        check_text(before)?;
        if stack.is_empty() && !before.is_empty() {
            return Err(format!("text outside the root: {before:?}"));
        }
        text.push_str(before);
        let close = rest[open..]
            .find('>')
            .ok_or("unterminated tag".to_string())?
            + open;
        let tag = &rest[open + 1..close];
        rest = &rest[close + 1..];
        if let Some(name) = tag.strip_prefix('/') {
            match stack.pop() {
                Some(top) if top == name => {}
                other => return Err(format!("</{name}> closes {other:?}")),
            }
            continue;
        }
        let self_closing = tag.ends_with('/');
        let tag = tag.trim_end_matches('/');
        let mut parts = tag.splitn(2, ' ');
        let name = parts.next().unwrap_or_default();
        if !ELEMENTS.contains(&name) {
            return Err(format!("unknown element <{name}>"));
        }
        if let Some(attrs) = parts.next() {
            let mut a = attrs.trim();
            while !a.is_empty() {
                let eq = a.find("=\"").ok_or(format!("bad attribute in <{tag}>"))?;
                let key = &a[..eq];
                if !key.chars().all(|c| c.is_ascii_alphabetic()) {
                    return Err(format!("bad attribute name {key:?}"));
                }
                let value_end = a[eq + 2..]
                    .find('"')
                    .ok_or(format!("unterminated value in <{tag}>"))?;
                check_text(&a[eq + 2..eq + 2 + value_end])?;
                a = a[eq + 2 + value_end + 1..].trim_start();
            }
        }
        if stack.is_empty() {
            roots += 1;
            if name != "math" {
                return Err(format!("root is <{name}>"));
            }
        }
        if !self_closing {
            stack.push(name.to_string());
        }
    }
    if !stack.is_empty() {
        return Err(format!("unclosed {stack:?}"));
    }
    if roots != 1 {
        return Err(format!("{roots} roots"));
    }
    Ok(text)
}

#[track_caller]
fn assert_mathml(markup: &str) -> String {
    well_formed_mathml(markup).unwrap_or_else(|e| panic!("{e}\n{markup}"))
}

// ---------------------------------------------------------------------------------------
// Fig. 3: the R-R in MATLAB, character for character
// ---------------------------------------------------------------------------------------

/// Fig. 3 of the paper as printed (the rows of T13 wrapped by MATLAB's 80 columns).
const FIG_3: &str = "T12 =
[ cos(q1), -sin(q1), 0, 0]
[ sin(q1), cos(q1), 0, 0]
[ 0, 0, 1, 0]
[ 0, 0, 0, 1]
T23r =
[ cos(q2), -sin(q2), 0, 0]
[ sin(q2), cos(q2), 0, 0]
[ 0, 0, 1, 0]
[ 0, 0, 0, 1]
T23t =
[ 1, 0, 0, l2]
[ 0, 1, 0, 0]
[ 0, 0, 1, 0]
[ 0, 0, 0, 1]
T23 =
[ cos(q2), -sin(q2), 0, cos(q2)*l2]
[ sin(q2), cos(q2), 0, sin(q2)*l2]
[ 0, 0, 1, 0]
[ 0, 0, 0, 1]
T13 =
[ cos(q1)*cos(q2)-sin(q1)*sin(q2), -cos(q1)*sin(q2)-sin(q1)*cos(q2), 0,
cos(q1)*cos(q2)*l2-sin(q1)*sin(q2)*l2]
[ sin(q1)*cos(q2)+cos(q1)*sin(q2), cos(q1)*cos(q2)-sin(q1)*sin(q2), 0,
sin(q1)*cos(q2)*l2+cos(q1)*sin(q2)*l2]
[ 0, 0, 1, 0]
[ 0, 0, 0, 1]
r3M =
l3
0
0
1
r1M =
position vector of M
r1M =
(cos(q1)*cos(q2)-sin(q1)*sin(q2))*l3+cos(q1)*cos(q2)*l2-sin(q1)*sin(q2)*l2
(sin(q1)*cos(q2)+cos(q1)*sin(q2))*l3+sin(q1)*cos(q2)*l2+cos(q1)*sin(q2)*l2
0
1

x1M_y1M_z1M =
position x1M(t),y1M(t),z1M(t)
x1M =
(cos(q1)*cos(q2)-sin(q1)*sin(q2))*l3+cos(q1)*cos(q2)*l2-sin(q1)*sin(q2)*l2
y1M =
(sin(q1)*cos(q2)+cos(q1)*sin(q2))*l3+sin(q1)*cos(q2)*l2+cos(q1)*sin(q2)*l2
z1M =
0
";

fn rr() -> (Chain, PaperChain, Naming) {
    let chain = load_builtin("rr-paper").unwrap();
    let p = PaperChain::new(&chain).unwrap();
    let labels = Naming::labels(&chain);
    (chain, p, labels)
}

fn compact_rows(m: &PaperMatrix, naming: &Naming) -> Vec<Vec<String>> {
    m.rows()
        .iter()
        .map(|r| {
            r.iter()
                .map(|e| render_paper(e, naming, Spacing::Compact))
                .collect()
        })
        .collect()
}

#[test]
fn fig_3_entry_by_entry() {
    let (_, p, l) = rr();
    let rows = |m: &PaperMatrix| compact_rows(m, &l);
    let last = [["0", "0", "1", "0"], ["0", "0", "0", "1"]];
    assert_eq!(
        rows(&p.transforms()[0]),
        [
            ["cos(q1)", "-sin(q1)", "0", "0"],
            ["sin(q1)", "cos(q1)", "0", "0"],
            last[0],
            last[1]
        ]
    );
    assert_eq!(p.elementary()[0], [p.transforms()[0].clone()]);
    assert_eq!(
        rows(&p.elementary()[1][0]),
        [
            ["cos(q2)", "-sin(q2)", "0", "0"],
            ["sin(q2)", "cos(q2)", "0", "0"],
            last[0],
            last[1]
        ]
    );
    assert_eq!(
        rows(&p.elementary()[1][1]),
        [
            ["1", "0", "0", "l2"],
            ["0", "1", "0", "0"],
            last[0],
            last[1]
        ]
    );
    assert_eq!(
        rows(&p.transforms()[1]),
        [
            ["cos(q2)", "-sin(q2)", "0", "cos(q2)*l2"],
            ["sin(q2)", "cos(q2)", "0", "sin(q2)*l2"],
            last[0],
            last[1]
        ]
    );
    let t13 = p.t_1n().unwrap();
    assert_eq!(t13, &p.partial()[1]);
    assert_eq!(
        rows(t13),
        [
            [
                "cos(q1)*cos(q2)-sin(q1)*sin(q2)",
                "-cos(q1)*sin(q2)-sin(q1)*cos(q2)",
                "0",
                "cos(q1)*cos(q2)*l2-sin(q1)*sin(q2)*l2"
            ],
            [
                "sin(q1)*cos(q2)+cos(q1)*sin(q2)",
                "cos(q1)*cos(q2)-sin(q1)*sin(q2)",
                "0",
                "sin(q1)*cos(q2)*l2+cos(q1)*sin(q2)*l2"
            ],
            last[0],
            last[1]
        ]
    );
    let r = |e: &PaperExpr| render_paper(e, &l, Spacing::Compact);
    let r3m: Vec<String> = p.r_nm().entries().iter().map(r).collect();
    assert_eq!(r3m, ["l3", "0", "0", "1"]);
    let [x1m, y1m, z1m, w] = p.r_1m().entries();
    assert_eq!(
        r(x1m),
        "(cos(q1)*cos(q2)-sin(q1)*sin(q2))*l3+cos(q1)*cos(q2)*l2-sin(q1)*sin(q2)*l2"
    );
    assert_eq!(
        r(y1m),
        "(sin(q1)*cos(q2)+cos(q1)*sin(q2))*l3+sin(q1)*cos(q2)*l2+cos(q1)*sin(q2)*l2"
    );
    assert_eq!((r(z1m).as_str(), r(w).as_str()), ("0", "1"));
}

#[test]
fn fig_3_as_matlab_echoes_it() {
    let (_, p, l) = rr();
    let c = Spacing::Compact;
    let [x1m, y1m, z1m, _] = p.r_1m().entries();
    let echoed = [
        matlab_display_matrix("T12", &p.transforms()[0], &l, c),
        matlab_display_matrix("T23r", &p.elementary()[1][0], &l, c),
        matlab_display_matrix("T23t", &p.elementary()[1][1], &l, c),
        matlab_display_matrix("T23", &p.transforms()[1], &l, c),
        matlab_display_matrix("T13", &p.partial()[1], &l, c),
        matlab_display_vector("r3M", p.r_nm(), &l, c),
        // Two strings the script assigns, echoed as they are.
        "r1M =\nposition vector of M\n".to_string(),
        matlab_display_vector("r1M", p.r_1m(), &l, c),
        "\nx1M_y1M_z1M =\nposition x1M(t),y1M(t),z1M(t)\n".to_string(),
        matlab_display_scalar("x1M", x1m, &l, c),
        matlab_display_scalar("y1M", y1m, &l, c),
        matlab_display_scalar("z1M", z1m, &l, c),
    ]
    .concat();
    assert_eq!(echoed, FIG_3);
}

#[test]
fn fig_3_with_names_and_spaces() {
    let (_, p, _) = rr();
    let x = &p.r_1m().entries()[0];
    assert_eq!(
        render_paper(x, &Naming::names(), Spacing::Spaced),
        "(cos(phi2)*cos(phi3) - sin(phi2)*sin(phi3))*l3 + cos(phi2)*cos(phi3)*l2 - sin(phi2)*sin(phi3)*l2"
    );
    assert_eq!(
        x.to_string(),
        render_paper(x, &Naming::names(), Spacing::Spaced)
    );
    assert_eq!(
        render_paper(x, &Naming::names(), Spacing::Compact),
        "(cos(phi2)*cos(phi3)-sin(phi2)*sin(phi3))*l3+cos(phi2)*cos(phi3)*l2-sin(phi2)*sin(phi3)*l2"
    );
    // The simplified form of the same entry, eq. (8) after simplification.
    let chain = load_builtin("rr-paper").unwrap();
    let s = SymbolicChain::new(&chain).unwrap();
    let labels = Naming::labels(&chain);
    let xs = &s.r_1m().entries()[0];
    assert_eq!(
        render_simplified(xs, &labels, Spacing::Compact),
        "(l2+l3)*cos(q1+q2)"
    );
    assert_eq!(
        render_simplified(xs, &Naming::names(), Spacing::Spaced),
        "(l2 + l3)*cos(phi2 + phi3)"
    );
}

#[test]
fn fig_3_reads_back_to_eq_8() {
    let (_, p, l) = rr();
    // The labels are just other names: read with them, eq. (8) in q1, q2.
    let x = render_paper(&p.r_1m().entries()[0], &l, Spacing::Compact);
    assert_eq!(form(&x), form("(l2 + l3)*cos(q1 + q2)"));
}

// ---------------------------------------------------------------------------------------
// Eq. (16): the R-T-T
// ---------------------------------------------------------------------------------------

#[test]
fn eq_16_t14_and_r1m_in_paper_form() {
    let chain = load_builtin("rtt-paper").unwrap();
    let p = PaperChain::new(&chain).unwrap();
    let n = Naming::names();
    let spaced = |m: &PaperMatrix| -> Vec<Vec<String>> {
        m.rows()
            .iter()
            .map(|r| {
                r.iter()
                    .map(|e| render_paper(e, &n, Spacing::Spaced))
                    .collect()
            })
            .collect()
    };
    // As MATLAB multiplies: the left factor first.
    assert_eq!(
        spaced(p.t_1n().unwrap()),
        [
            ["cos(phi12)", "-sin(phi12)", "0", "cos(phi12)*eta34"],
            ["sin(phi12)", "cos(phi12)", "0", "sin(phi12)*eta34"],
            ["0", "0", "1", "xi23"],
            ["0", "0", "0", "1"]
        ]
    );
    // As eq. (16) is typeset: symbols before functions.
    let q = p.reordered(FactorOrder::SymbolsFirst);
    assert_eq!(
        spaced(q.t_1n().unwrap()),
        [
            ["cos(phi12)", "-sin(phi12)", "0", "eta34*cos(phi12)"],
            ["sin(phi12)", "cos(phi12)", "0", "eta34*sin(phi12)"],
            ["0", "0", "1", "xi23"],
            ["0", "0", "0", "1"]
        ]
    );
    let r1m: Vec<String> = q
        .r_1m()
        .entries()
        .iter()
        .map(|e| render_paper(e, &n, Spacing::Spaced))
        .collect();
    assert_eq!(
        r1m,
        [
            "d4*cos(phi12) + eta34*cos(phi12)",
            "d4*sin(phi12) + eta34*sin(phi12)",
            "b + xi23",
            "1"
        ]
    );
    // T_13 = T_12·T_23 on the way.
    assert_eq!(
        spaced(&p.partial()[1])[2],
        ["0", "0", "1", "xi23"].map(String::from)
    );

    // The LaTeX of eq. (16), with the paper's parentheses, character for character.
    let style = MathStyle {
        trig_parentheses: TrigParentheses::Always,
        ..MathStyle::default()
    };
    let t14 = Notation::Latex(style).paper_matrix(q.t_1n().unwrap(), &n);
    assert_eq!(
        paper_braces(&t14),
        r"\begin{bmatrix} \cos(\varphi_{12}) & -\sin(\varphi_{12}) & 0 & \eta_{34} \cos(\varphi_{12}) \\ \sin(\varphi_{12}) & \cos(\varphi_{12}) & 0 & \eta_{34} \sin(\varphi_{12}) \\ 0 & 0 & 1 & \xi_{23} \\ 0 & 0 & 0 & 1 \end{bmatrix}"
    );
    let r = Notation::Latex(style).paper_vector(q.r_1m(), &n);
    assert_eq!(
        paper_braces(&r),
        r"\begin{bmatrix} d_4 \cos(\varphi_{12}) + \eta_{34} \cos(\varphi_{12}) \\ d_4 \sin(\varphi_{12}) + \eta_{34} \sin(\varphi_{12}) \\ b + \xi_{23} \\ 1 \end{bmatrix}"
    );
    // The elementary matrices of eq. (16): T_Z3(xi23) and T_Z1(eta34).
    assert_eq!(
        Notation::Latex(style).paper_matrix(&p.transforms()[1], &n),
        r"\begin{bmatrix} 1 & 0 & 0 & 0 \\ 0 & 1 & 0 & 0 \\ 0 & 0 & 1 & \xi_{23} \\ 0 & 0 & 0 & 1 \end{bmatrix}"
    );
}

// ---------------------------------------------------------------------------------------
// Every paper-form entry equals its canonical form
// ---------------------------------------------------------------------------------------

#[test]
fn every_paper_entry_reads_back_to_the_canonical_form() {
    let names = Naming::names();
    let mut checked = 0;
    for (name, _, s, p) in chains() {
        let reordered = p.reordered(FactorOrder::SymbolsFirst);
        let mut pairs: Vec<(String, &Form, &PaperExpr)> = Vec::new();
        for (label, ms, mp) in matrix_pairs(&s, &p) {
            for i in 0..4 {
                for j in 0..4 {
                    pairs.push((
                        format!("{label}({i},{j})"),
                        &ms.rows()[i][j],
                        &mp.rows()[i][j],
                    ));
                }
            }
        }
        for (label, vs, vp) in [("r_nM", s.r_nm(), p.r_nm()), ("r_1M", s.r_1m(), p.r_1m())] {
            for i in 0..4 {
                pairs.push((format!("{label}({i})"), &vs.entries()[i], &vp.entries()[i]));
            }
        }
        let t = reordered.t_1n().unwrap();
        let st = s.t_1n().unwrap();
        for i in 0..4 {
            for j in 0..4 {
                pairs.push((
                    format!("T_1n({i},{j}) reordered"),
                    &st.rows()[i][j],
                    &t.rows()[i][j],
                ));
            }
            pairs.push((
                format!("r_1M({i}) reordered"),
                &s.r_1m().entries()[i],
                &reordered.r_1m().entries()[i],
            ));
        }
        for (label, expected, entry) in pairs {
            for spacing in [Spacing::Compact, Spacing::Spaced] {
                let text = render_paper(entry, &names, spacing);
                let back = Form::from_expr(
                    &parse(&text).unwrap_or_else(|e| panic!("{name} {label}: {text}: {e}")),
                )
                .unwrap_or_else(|e| panic!("{name} {label}: {text}: {e}"));
                assert_eq!(&back, expected, "{name} {label}: {text}");
            }
            assert_eq!(
                &Form::from_expr(&entry.to_expr()).unwrap(),
                expected,
                "{name} {label}: to_expr"
            );
            checked += 1;
        }
    }
    assert!(checked > 7 * 16 * 3, "{checked}");
}

#[test]
fn simplified_text_is_render_and_reads_back() {
    for (name, chain, s, _) in chains() {
        let labels = Naming::labels(&chain);
        let mut forms: Vec<&Form> = Vec::new();
        for m in s.transforms().iter().chain(s.partial()) {
            forms.extend(m.rows().iter().flatten());
        }
        for v in [s.r_nm(), s.r_1m(), s.v_1m(), s.a_1m()] {
            forms.extend(v.entries());
        }
        for f in forms {
            let spaced = render_simplified(f, &Naming::names(), Spacing::Spaced);
            assert_eq!(spaced, render(f), "{name}");
            let compact = render_simplified(f, &Naming::names(), Spacing::Compact);
            assert_eq!(&form(&compact), f, "{name}: {compact}");
            assert!(!compact.contains(' '), "{name}: {compact}");
            // With labels only the names change: the same text with every joint renamed.
            let labelled = render_simplified(f, &labels, Spacing::Spaced);
            assert_eq!(labelled.matches('*').count(), spaced.matches('*').count());
        }
    }
}

#[test]
fn velocity_and_acceleration_have_only_the_simplified_form() {
    let chain = load_builtin("rtt-paper").unwrap();
    let s = SymbolicChain::new(&chain).unwrap();
    let v = PaperVector::from_vector(s.v_1m());
    let texts: Vec<String> = v.entries().iter().map(ToString::to_string).collect();
    assert_eq!(
        texts,
        [
            "eta34_dot*cos(phi12) - (d4 + eta34)*phi12_dot*sin(phi12)",
            "(d4 + eta34)*phi12_dot*cos(phi12) + eta34_dot*sin(phi12)",
            "xi23_dot",
            "0"
        ]
    );
}

// ---------------------------------------------------------------------------------------
// The tree's rules
// ---------------------------------------------------------------------------------------

#[test]
fn expressions_as_written() {
    let cases = [
        ("-(a + b)*c", "-(a + b)*c"),
        ("a - (b + c)", "a - b - c"),
        ("a - (b - c)", "a - b + c"),
        ("a*(-b)", "-a*b"),
        ("(a*b)*c", "a*b*c"),
        ("1*a*1", "a"),
        ("0*a + b", "b"),
        ("a*0", "0"),
        ("x^2", "x^2"),
        ("(a + b)^2", "(a + b)^2"),
        ("(x^2)^3", "(x^2)^3"),
        ("(-x)^2", "(-x)^2"),
        ("2^(-2)*x", "2^(-2)*x"),
        ("x^(a + 1)", "x^(a + 1)"),
        ("a/(b/c)", "a*c/b"),
        ("a/(b + c)", "a/(b + c)"),
        ("(a + b)/1", "a + b"),
        ("(a + b)/(-1)", "-a - b"),
        ("-1/2", "-1/2"),
        ("cos(q1 + pi/2)", "cos(q1 + pi/2)"),
        ("sqrt(a)*tan(b)", "sqrt(a)*tan(b)"),
        ("2*q1 - q2/2", "2*q1 - q2/2"),
        ("(a - b)*(c + d)", "(a - b)*(c + d)"),
        ("-(a - b)", "-(a - b)"),
    ];
    for (text, expected) in cases {
        let e = paper(text);
        assert_eq!(e.to_string(), expected, "{text}");
        match Form::from_expr(&parse(text).unwrap()) {
            Ok(f) => assert_eq!(form(&e.to_string()), f, "{text}"),
            // Outside the exact class: the same tree.
            Err(_) => assert_eq!(parse(&e.to_string()).unwrap().to_string(), expected),
        }
    }
}

#[test]
fn products_follow_matlab() {
    let (c1, s1, l3) = (paper("cos(q1)"), paper("sin(q1)"), paper("l3"));
    assert_eq!(c1.times(&PaperExpr::one()), c1);
    assert_eq!(
        PaperExpr::one().negated().times(&s1).to_string(),
        "-sin(q1)"
    );
    assert!(c1.times(&PaperExpr::zero()).is_zero());
    let sum = paper("a - b");
    // A sum times a factor stays a parenthesised factor, on either side.
    assert_eq!(sum.times(&l3).to_string(), "(a - b)*l3");
    assert_eq!(l3.times(&sum).to_string(), "l3*(a - b)");
    // A sum times ±1 stays a sum.
    assert_eq!(sum.times(&PaperExpr::one()), sum);
    assert_eq!(sum.times(&PaperExpr::one().negated()).to_string(), "-a + b");
    // Signs multiply and go to the front.
    assert_eq!(
        s1.negated().times(&s1.negated()).to_string(),
        "sin(q1)*sin(q1)"
    );
    // Positive terms first, each kind in the order produced.
    let e = paper("-a + b - c + d").positive_first();
    assert_eq!(e.to_string(), "b + d - a - c");
    // The elementary matrices.
    let r = paper_elementary(Elementary::Z4, &parse("pi/2").unwrap());
    let rows: Vec<Vec<String>> = r
        .rows()
        .iter()
        .map(|row| row.iter().map(ToString::to_string).collect())
        .collect();
    assert_eq!(
        rows,
        [
            ["1", "0", "0", "0"],
            ["0", "0", "-1", "0"],
            ["0", "1", "0", "0"],
            ["0", "0", "0", "1"]
        ]
    );
    let r = paper_elementary(Elementary::Z5, &parse("-theta23").unwrap());
    assert_eq!(r.rows()[0][2].to_string(), "sin(-theta23)");
    assert_eq!(r.rows()[2][0].to_string(), "-sin(-theta23)");
    let r = paper_elementary(Elementary::Z4, &parse("pi/3").unwrap());
    assert_eq!(r.rows()[1][1].to_string(), "1/2");
    // As syms computes it (3^(1/2)/2): exact in Q(√2, √3).
    assert_eq!(r.rows()[2][1].to_string(), "sqrt(3)/2");
    let t = paper_elementary(Elementary::Z2, &parse("l3 + s34").unwrap());
    assert_eq!(t.rows()[1][3].to_string(), "l3 + s34");
    let t = paper_elementary(Elementary::Z3, &parse("0").unwrap());
    assert_eq!(t, PaperMatrix::identity());
}

#[test]
fn long_chains_are_refused_not_exhausting() {
    // Twelve general links: the expanded text would grow about fourfold per member.
    let n = 12;
    let parameters: Vec<_> = (1..=n)
        .flat_map(|i| [param(&format!("a{i}"), 0.1), param(&format!("l{i}"), 0.2)])
        .collect();
    let joints: Vec<_> = (1..=n)
        .map(|i| {
            joint(
                &format!("th{i}"),
                &format!("q{i}"),
                Unit::Radian,
                linear(0.1),
            )
        })
        .collect();
    let transforms: Vec<_> = (1..=n)
        .map(|i| {
            ops(&[
                &format!("T_Z6(th{i})"),
                &format!("T_Z4(a{i})"),
                &format!("T_Z1(l{i})"),
            ])
        })
        .collect();
    let chain = build(spec(
        "long",
        parameters,
        joints,
        transforms,
        ["0", "0", "0"],
        (0.0, 0.1, 1.0),
    ));
    let start = std::time::Instant::now();
    let err = PaperChain::new(&chain).unwrap_err();
    match &err {
        SymbolicError::InChain { place, error } => {
            assert!(matches!(**error, SymbolicError::TooLarge { .. }), "{err}");
            assert!(matches!(place, Place::Operation { .. }), "{err}");
        }
        other => panic!("{other}"),
    }
    assert!(err.to_string().contains("too many terms"), "{err}");
    // Not a benchmark: only that refusing does not take minutes.
    assert!(start.elapsed().as_secs() < 60);
}

#[test]
fn a_form_too_long_for_the_parser_is_laid_out_term_by_term() {
    let f = form("(q1 + q2 + q3 + q4 + q5 + q6 + q7 + q8)^4");
    assert!(parse(&render(&f)).is_err(), "the test needs a long form");
    let e = PaperExpr::from_form(&f);
    assert_eq!(Form::from_expr(&e.to_expr()).unwrap(), f);
    assert!(Notation::LATEX
        .form(&f, &Naming::names())
        .contains(r"q_{1}^{4}"));
    assert_mathml(&Notation::MATHML.form(&f, &Naming::names()));
}

// ---------------------------------------------------------------------------------------
// Names
// ---------------------------------------------------------------------------------------

#[test]
fn labels_follow_the_chain() {
    let chain = load_builtin("rtt-paper").unwrap();
    let l = Naming::labels(&chain);
    assert_eq!(l.display("phi12"), "q1");
    assert_eq!(l.display("xi23_dot"), "q2_dot");
    assert_eq!(l.display("eta34_ddot"), "q3_ddot");
    assert_eq!(l.display("d4"), "d4");
    // PUMA's joints have no labels: their names are already q1..q6.
    let puma = load_builtin("puma560").unwrap();
    assert_eq!(Naming::labels(&puma), Naming::names());
    // A label that is another symbol's name would be ambiguous: the joint keeps its name.
    let chain = build(spec(
        "clash",
        vec![param("q2", 0.3)],
        vec![
            joint("phi2", "q1", Unit::Radian, linear(0.1)),
            joint("phi3", "q2", Unit::Radian, linear(0.1)),
            joint("phi4", "q1", Unit::Radian, linear(0.1)),
        ],
        vec![ops(&["T_Z6(phi2)", "T_Z6(phi3)", "T_Z6(phi4)", "T_Z1(q2)"])],
        ["0", "0", "0"],
        (0.0, 0.1, 1.0),
    ));
    let l = Naming::labels(&chain);
    assert_eq!(
        (l.display("phi2"), l.display("phi3"), l.display("phi4")),
        ("q1".into(), "phi3".into(), "phi4".into())
    );
}

// ---------------------------------------------------------------------------------------
// LaTeX
// ---------------------------------------------------------------------------------------

#[test]
fn latex_names() {
    let n = Naming::names();
    let cases = [
        ("phi12", r"\varphi_{12}"),
        ("l2", r"l_{2}"),
        ("d4", r"d_{4}"),
        ("phi12_dot", r"\dot{\varphi}_{12}"),
        ("theta23_ddot", r"\ddot{\theta}_{23}"),
        ("xi23", r"\xi_{23}"),
        ("eta34", r"\eta_{34}"),
        ("psi45", r"\psi_{45}"),
        ("alpha", r"\alpha"),
        ("Omega1", r"\Omega_{1}"),
        ("b", "b"),
        ("tool", r"\mathit{tool}"),
        ("l_arm", r"l_{\mathit{arm}}"),
        ("x_2", r"x_{2}"),
        ("q_dddot", r"\dddot{q}"),
        ("q_ddddot", r"q^{(4)}"),
        ("φ2", r"\varphi_{2}"),
        ("_x", r"\mathit{\_x}"),
    ];
    for (name, tex) in cases {
        assert_eq!(
            Notation::LATEX.expr(&PaperExpr::symbol(name), &n),
            tex,
            "{name}"
        );
    }
}

#[test]
fn latex_operators_fractions_and_parentheses() {
    let n = Naming::names();
    let cases = [
        (
            "l2*cos(q1 - q2)/2",
            r"\frac{1}{2} l_{2} \cos(q_{1} - q_{2})",
        ),
        ("3*a/2", r"\frac{3 a}{2}"),
        ("cos(q1 + pi/2)", r"\cos(q_{1} + \frac{\pi}{2})"),
        ("cos(q1)*l2", r"\cos(q_{1})\,l_{2}"),
        ("l2*cos(q1)", r"l_{2} \cos q_{1}"),
        ("cos(q1)^2", r"\cos(q_{1})^{2}"),
        ("2*a*b", r"2 a\,b"),
        ("a*2", r"a \cdot 2"),
        ("1.5e-3*x", r"1.5 \times 10^{-3} x"),
        ("a/b", r"\frac{a}{b}"),
        ("-(a + b)*c", r"-(a + b)\,c"),
        ("sqrt(x)", r"\sqrt{x}"),
        ("x^(a + 1)", r"x^{a + 1}"),
        ("0", "0"),
    ];
    for (text, tex) in cases {
        assert_eq!(Notation::LATEX.expr(&paper(text), &n), tex, "{text}");
    }
    let juxtaposed = MathStyle {
        multiplication: Multiplication::Juxtaposition,
        ..MathStyle::default()
    };
    assert_eq!(
        Notation::Latex(juxtaposed).expr(&paper("a*b*cos(q)"), &n),
        r"a b \cos q"
    );
}

#[test]
fn latex_eq_18() {
    let chain = load_builtin("rtt-paper").unwrap();
    let s = SymbolicChain::new(&chain).unwrap();
    let n = Naming::names();
    let v = s.v_1m().entries();
    let tex: Vec<String> = v.iter().map(|f| Notation::LATEX.form(f, &n)).collect();
    assert_eq!(
        tex,
        [
            r"\dot{\eta}_{34} \cos \varphi_{12} - (d_{4} + \eta_{34})\,\dot{\varphi}_{12} \sin \varphi_{12}",
            r"(d_{4} + \eta_{34})\,\dot{\varphi}_{12} \cos \varphi_{12} + \dot{\eta}_{34} \sin \varphi_{12}",
            r"\dot{\xi}_{23}",
            "0",
        ]
    );
    // In the paper's style: every trig argument in parentheses, products with \cdot. The
    // x component is eq. (18)'s character for character; y lists the same two terms with
    // the cosine first (the canonical order).
    let paper_style = MathStyle {
        trig_parentheses: TrigParentheses::Always,
        multiplication: Multiplication::Cdot,
    };
    assert_eq!(
        paper_braces(&Notation::Latex(paper_style).form(&v[0], &n)),
        r"\dot{\eta}_{34} \cdot \cos(\varphi_{12}) - (d_4 + \eta_{34}) \cdot \dot{\varphi}_{12} \cdot \sin(\varphi_{12})"
    );
    assert_eq!(
        paper_braces(&Notation::Latex(paper_style).form(&v[1], &n)),
        r"(d_4 + \eta_{34}) \cdot \dot{\varphi}_{12} \cdot \cos(\varphi_{12}) + \dot{\eta}_{34} \cdot \sin(\varphi_{12})"
    );
    assert_eq!(
        Notation::LATEX.vector(s.v_1m(), &n),
        format!(
            r"\begin{{bmatrix}} {} \\ {} \\ \dot{{\xi}}_{{23}} \\ 0 \end{{bmatrix}}",
            tex[0], tex[1]
        )
    );
    // With the labels.
    assert_eq!(
        Notation::LATEX.form(&v[0], &Naming::labels(&chain)),
        r"\dot{q}_{3} \cos q_{1} - (d_{4} + q_{3})\,\dot{q}_{1} \sin q_{1}"
    );
}

#[test]
fn latex_eq_19() {
    let chain = load_builtin("rtt-paper").unwrap();
    let s = SymbolicChain::new(&chain).unwrap();
    let a = s.a_1m().entries();
    assert_eq!(
        Notation::LATEX.form(&a[0], &Naming::names()),
        r"(\ddot{\eta}_{34} - (d_{4} + \eta_{34})\,\dot{\varphi}_{12}^{2}) \cos \varphi_{12} - ((d_{4} + \eta_{34})\,\ddot{\varphi}_{12} + 2 \dot{\eta}_{34}\,\dot{\varphi}_{12}) \sin \varphi_{12}"
    );
    assert_eq!(
        Notation::LATEX.form(&a[2], &Naming::names()),
        r"\ddot{\xi}_{23}"
    );
}

#[test]
fn latex_matrices() {
    let chain = load_builtin("rr-paper").unwrap();
    let s = SymbolicChain::new(&chain).unwrap();
    let p = PaperChain::new(&chain).unwrap();
    let l = Naming::labels(&chain);
    assert_eq!(
        Notation::LATEX.paper_matrix(&p.transforms()[1], &l),
        r"\begin{bmatrix} \cos q_{2} & -\sin q_{2} & 0 & \cos(q_{2})\,l_{2} \\ \sin q_{2} & \cos q_{2} & 0 & \sin(q_{2})\,l_{2} \\ 0 & 0 & 1 & 0 \\ 0 & 0 & 0 & 1 \end{bmatrix}"
    );
    assert_eq!(
        Notation::LATEX.matrix(s.t_1n().unwrap(), &l),
        r"\begin{bmatrix} \cos(q_{1} + q_{2}) & -\sin(q_{1} + q_{2}) & 0 & l_{2} \cos(q_{1} + q_{2}) \\ \sin(q_{1} + q_{2}) & \cos(q_{1} + q_{2}) & 0 & l_{2} \sin(q_{1} + q_{2}) \\ 0 & 0 & 1 & 0 \\ 0 & 0 & 0 & 1 \end{bmatrix}"
    );
    assert_eq!(
        Notation::LATEX.paper_vector(p.r_1m(), &l),
        r"\begin{bmatrix} (\cos(q_{1}) \cos(q_{2}) - \sin(q_{1}) \sin(q_{2}))\,l_{3} + \cos(q_{1}) \cos(q_{2})\,l_{2} - \sin(q_{1}) \sin(q_{2})\,l_{2} \\ (\sin(q_{1}) \cos(q_{2}) + \cos(q_{1}) \sin(q_{2}))\,l_{3} + \sin(q_{1}) \cos(q_{2})\,l_{2} + \cos(q_{1}) \sin(q_{2})\,l_{2} \\ 0 \\ 1 \end{bmatrix}"
    );
}

// ---------------------------------------------------------------------------------------
// MathML
// ---------------------------------------------------------------------------------------

#[test]
fn mathml_is_well_formed_for_every_result() {
    for (name, chain, s, p) in chains() {
        for naming in [Naming::names(), Naming::labels(&chain)] {
            for style in [
                MathStyle::default(),
                MathStyle {
                    trig_parentheses: TrigParentheses::Always,
                    multiplication: Multiplication::Cdot,
                },
            ] {
                for (label, ms, mp) in matrix_pairs(&s, &p) {
                    let text = assert_mathml(&Notation::MathMl(style).matrix(ms, &naming));
                    assert!(!text.is_empty(), "{name} {label}");
                    assert_mathml(&Notation::MathMl(style).paper_matrix(mp, &naming));
                }
                for v in [s.r_nm(), s.r_1m(), s.v_1m(), s.a_1m()] {
                    assert_mathml(&Notation::MathMl(style).vector(v, &naming));
                    for f in v.entries() {
                        assert_mathml(&Notation::MathMl(style).form(f, &naming));
                    }
                }
                for v in [p.r_nm(), p.r_1m()] {
                    assert_mathml(&Notation::MathMl(style).paper_vector(v, &naming));
                    for e in v.entries() {
                        assert_mathml(&Notation::MathMl(style).expr(e, &naming));
                    }
                }
            }
        }
    }
}

#[test]
fn mathml_typesetting() {
    let n = Naming::names();
    let m = |text: &str| Notation::MATHML.expr(&paper(text), &n);
    let open = r#"<math xmlns="http://www.w3.org/1998/Math/MathML">"#;
    assert_eq!(
        m("phi12_dot"),
        format!(
            r#"{open}<msub><mover accent="true"><mi>φ</mi><mo>˙</mo></mover><mn>12</mn></msub></math>"#
        )
    );
    assert_eq!(
        m("eta34_ddot"),
        format!(
            r#"{open}<msub><mover accent="true"><mi>η</mi><mo>¨</mo></mover><mn>34</mn></msub></math>"#
        )
    );
    assert_eq!(
        m("phi12_dot^2"),
        format!(
            r#"{open}<msubsup><mover accent="true"><mi>φ</mi><mo>˙</mo></mover><mn>12</mn><mn>2</mn></msubsup></math>"#
        )
    );
    assert_eq!(
        m("a - b"),
        format!("{open}<mrow><mi>a</mi><mo>\u{2212}</mo><mi>b</mi></mrow></math>")
    );
    assert_eq!(
        m("q/2"),
        format!("{open}<mfrac><mi>q</mi><mn>2</mn></mfrac></math>")
    );
    assert_eq!(
        m("cos(q1)"),
        format!("{open}<mrow><mi>cos</mi><mo>\u{2061}</mo><msub><mi>q</mi><mn>1</mn></msub></mrow></math>")
    );
    assert_eq!(m("tool"), format!("{open}<mi>tool</mi></math>"));
    let chain = load_builtin("rr-paper").unwrap();
    let p = PaperChain::new(&chain).unwrap();
    let t12 = Notation::MATHML.paper_matrix(&p.transforms()[0], &Naming::labels(&chain));
    assert!(t12.starts_with(&format!("{open}<mrow><mo>[</mo><mtable><mtr><mtd>")));
    assert!(t12.ends_with("</mtd></mtr></mtable><mo>]</mo></mrow></math>"));
    assert_eq!(t12.matches("<mtr>").count(), 4);
    assert_eq!(t12.matches("<mtd>").count(), 16);
    assert_mathml(&t12);
}

#[test]
fn mathml_escapes_names() {
    let n = Naming::names();
    let nasty = PaperExpr::symbol("a<b>&c\"d'");
    let markup = Notation::MATHML.expr(&nasty, &n);
    let text = assert_mathml(&markup);
    assert!(markup.contains("a&lt;b&gt;&amp;c&quot;d&#39;"), "{markup}");
    assert!(text.contains("&lt;"));
    // Through a label.
    let chain = load_builtin("rr-paper").unwrap();
    let p = PaperChain::new(&chain).unwrap();
    let evil = Naming::names().with("phi2", "<script>alert(1)</script>");
    let markup = Notation::MATHML.paper_vector(p.r_1m(), &evil);
    assert_mathml(&markup);
    assert!(!markup.contains("<script"), "{markup}");
    // Through a form whose symbol is not an identifier (laid out term by term).
    let f = Form::symbol(Symbol::new("x<y&z"));
    let markup = Notation::MATHML.form(&f, &n);
    assert_mathml(&markup);
    assert!(markup.contains("x&lt;y&amp;z"), "{markup}");
    // LaTeX escapes its own specials.
    assert_eq!(
        Notation::LATEX.expr(&PaperExpr::symbol("x&y"), &n),
        r"\mathit{x\&y}"
    );
    // The checker itself rejects what it should.
    for bad in [
        "<math><mi>a</mi>",
        "<math><mi>a</mo></math>",
        "<math><mi>a<b</mi></math>",
        "<math><mi>a&b</mi></math>",
        "<math><script>x</script></math>",
        "<mi>a</mi>",
        "<math></math><math></math>",
    ] {
        assert!(well_formed_mathml(bad).is_err(), "{bad}");
    }
}

// ---------------------------------------------------------------------------------------
// MATLAB text
// ---------------------------------------------------------------------------------------

/// Splits MATLAB text and reads each cell back to a form.
fn read_matlab(text: &str) -> Vec<Vec<Form>> {
    split_matrix(text)
        .unwrap_or_else(|e| panic!("{text}: {e}"))
        .into_iter()
        .map(|row| row.into_iter().map(|cell| form(&cell.text)).collect())
        .collect()
}

#[test]
fn matlab_text_round_trips() {
    let names = Naming::names();
    for (name, _, s, p) in chains() {
        for (label, ms, mp) in matrix_pairs(&s, &p) {
            let expected: Vec<Vec<Form>> = ms.rows().iter().map(|r| r.to_vec()).collect();
            for spacing in [Spacing::Compact, Spacing::Spaced] {
                let paper_text = Notation::Matlab(spacing).paper_matrix(mp, &names);
                assert_eq!(
                    read_matlab(&paper_text),
                    expected,
                    "{name} {label}: {paper_text}"
                );
                let simple_text = Notation::Matlab(spacing).matrix(ms, &names);
                assert_eq!(
                    read_matlab(&simple_text),
                    expected,
                    "{name} {label}: {simple_text}"
                );
            }
        }
        for (vs, vp) in [(s.r_nm(), p.r_nm()), (s.r_1m(), p.r_1m())] {
            let expected: Vec<Vec<Form>> = vs.entries().iter().map(|f| vec![f.clone()]).collect();
            for spacing in [Spacing::Compact, Spacing::Spaced] {
                assert_eq!(
                    read_matlab(&Notation::Matlab(spacing).paper_vector(vp, &names)),
                    expected
                );
                assert_eq!(
                    read_matlab(&Notation::Matlab(spacing).vector(vs, &names)),
                    expected
                );
            }
        }
        for v in [s.v_1m(), s.a_1m()] {
            let expected: Vec<Vec<Form>> = v.entries().iter().map(|f| vec![f.clone()]).collect();
            assert_eq!(
                read_matlab(&Notation::Matlab(Spacing::Spaced).vector(v, &names)),
                expected,
                "{name}"
            );
        }
    }
}

#[test]
fn matlab_text_of_the_rr() {
    let (_, p, l) = rr();
    assert_eq!(
        Notation::Matlab(Spacing::Compact).paper_matrix(&p.transforms()[1], &l),
        "[cos(q2), -sin(q2), 0, cos(q2)*l2; sin(q2), cos(q2), 0, sin(q2)*l2; 0, 0, 1, 0; 0, 0, 0, 1]"
    );
    assert_eq!(
        Notation::Matlab(Spacing::Compact).paper_vector(p.r_nm(), &l),
        "[l3; 0; 0; 1]"
    );
    let chain = load_builtin("rr-paper").unwrap();
    let s = SymbolicChain::new(&chain).unwrap();
    assert_eq!(
        Notation::Matlab(Spacing::Spaced).vector(s.r_1m(), &l),
        "[(l2 + l3)*cos(q1 + q2); (l2 + l3)*sin(q1 + q2); 0; 1]"
    );
    // MATLAB's own syntax from Fig. 2a reads back to the same matrix.
    let fig_2a = "[cos(q1) -sin(q1) 0 0;sin(q1) cos(q1) 0 0;0 0 1 0;0 0 0 1]";
    let t12 = Notation::Matlab(Spacing::Compact).paper_matrix(&p.transforms()[0], &l);
    assert_eq!(read_matlab(fig_2a), read_matlab(&t12));
}

// ---------------------------------------------------------------------------------------
// Properties
// ---------------------------------------------------------------------------------------

/// Random expressions inside the exact class, as text.
fn in_class() -> impl Strategy<Value = String> {
    let angle = (
        -2..=2i32,
        -2..=2i32,
        prop_oneof![Just(1), Just(2)],
        -4..=4i32,
    )
        .prop_map(|(a, b, d, quarter)| format!("({a}*q1 + {b}*q2)/{d} + {quarter}*pi/2"));
    let leaf = prop_oneof![
        Just("l".to_string()),
        Just("phi12".to_string()),
        Just("q2_dot".to_string()),
        Just("q1_ddot".to_string()),
        (-3..=3i32).prop_map(|k| format!("({k})")),
        Just("0.35".to_string()),
        Just("1".to_string()),
        angle.clone().prop_map(|a| format!("cos({a})")),
        angle.prop_map(|a| format!("sin({a})")),
    ];
    leaf.prop_recursive(4, 24, 2, |inner| {
        prop_oneof![
            (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("{a} + {b}")),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("{a} - ({b})")),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("({a})*({b})")),
            inner.clone().prop_map(|a| format!("-({a})")),
            (inner.clone(), 0..=3u32).prop_map(|(a, k)| format!("({a})^{k}")),
            inner.prop_map(|a| format!("({a})/4")),
        ]
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn as_written_text_reads_back_to_the_same_value(text in in_class()) {
        let expected = form(&text);
        let e = paper(&text);
        for spacing in [Spacing::Compact, Spacing::Spaced] {
            let written = render_paper(&e, &Naming::names(), spacing);
            prop_assert_eq!(&form(&written), &expected, "{} -> {}", text, written);
        }
        prop_assert_eq!(&Form::from_expr(&e.to_expr()).unwrap(), &expected);
        let reordered = e.reordered(FactorOrder::SymbolsFirst);
        prop_assert_eq!(&Form::from_expr(&reordered.to_expr()).unwrap(), &expected);
    }

    #[test]
    fn products_are_products(a in in_class(), b in in_class()) {
        let (pa, pb) = (paper(&a), paper(&b));
        let expected = form(&a).checked_mul(&form(&b)).unwrap();
        let product = pa.times(&pb);
        prop_assert_eq!(Form::from_expr(&product.to_expr()).unwrap(), expected.clone());
        let quotient = product.divided_by(&paper("4"));
        prop_assert_eq!(
            Form::from_expr(&quotient.to_expr()).unwrap(),
            expected.divided_by(Rational::from_i64(4)).unwrap()
        );
        let sum = pa.plus(&pb).positive_first();
        prop_assert_eq!(
            Form::from_expr(&sum.to_expr()).unwrap(),
            form(&a).checked_add(&form(&b)).unwrap()
        );
    }

    #[test]
    fn typesetting_never_breaks(text in in_class()) {
        let f = form(&text);
        // A power of a power of a sum can expand past what the parser reads back (its
        // documented limit, `MAX_OPERATORS`); any other refusal is a failure below.
        prop_assume!(!matches!(
            parse(&render(&f)),
            Err(e) if e.message.key() == "check.expr.too_long"
        ));
        // The same layout as `render` (whose parentheses around a leading sum the parser
        // does not keep: compare as parsed).
        let ours = render_simplified(&f, &Naming::names(), Spacing::Spaced);
        prop_assert_eq!(parse(&ours).unwrap().to_string(), parse(&render(&f)).unwrap().to_string());
        for style in [
            MathStyle::default(),
            MathStyle { trig_parentheses: TrigParentheses::Always, multiplication: Multiplication::Cdot },
        ] {
            for markup in [Notation::MathMl(style).form(&f, &Naming::names()), Notation::MathMl(style).expr(&paper(&text), &Naming::names())] {
                prop_assert!(well_formed_mathml(&markup).is_ok(), "{}: {}", text, markup);
            }
            let tex = Notation::Latex(style).expr(&paper(&text), &Naming::names());
            prop_assert_eq!(tex.matches('{').count(), tex.matches('}').count());
            prop_assert_eq!(tex.matches('(').count(), tex.matches(')').count());
        }
    }
}
