//! The Python script: part 1 is Fig. 2a with sympy (the elementary matrices, the
//! products, r_1M and its simplified form), part 2 is Fig. 2b / Fig. 6 with numpy (the
//! grid `t0:dt:t1` with MATLAB's count of times, the motion laws, x1M, y1M, z1M), and
//! the plots with matplotlib when it is installed. It runs headless without matplotlib.

use std::fmt::Write as _;

use super::code::{elementary_rows, float, operand, Dialect};
use super::plan::Plan;
use super::walk::{self, Target};
use crate::kinematics::{Elementary, MotionLaw};

/// `kind(arg)` as a sympy matrix, `a` the argument's code.
fn elementary(kind: Elementary, a: &str) -> String {
    let (c, s, ms) = (
        format!("sp.cos({a})"),
        format!("sp.sin({a})"),
        format!("-sp.sin({a})"),
    );
    let rows = elementary_rows(kind, a, &c, &s, &ms);
    let rows: Vec<String> = rows.iter().map(|r| format!("[{}]", r.join(", "))).collect();
    format!("sp.Matrix([{}])", rows.join(", "))
}

/// A motion law on the grid `t`.
fn law(l: &MotionLaw) -> String {
    match *l {
        MotionLaw::Constant { q0 } => format!("np.full_like(t, {})", float(q0)),
        MotionLaw::Linear { q0, omega } => format!("{} + {} * t", float(q0), operand(omega)),
        MotionLaw::Quadratic { q0, omega, epsilon } => format!(
            "{} + {} * t + {} * t**2 / 2",
            float(q0),
            operand(omega),
            operand(epsilon)
        ),
        MotionLaw::Harmonic {
            centre,
            amplitude,
            frequency,
            phase,
        } => format!(
            "{} + {} * np.sin({} * t + {})",
            float(centre),
            operand(amplitude),
            operand(frequency),
            operand(phase)
        ),
    }
}

/// The Python script as a [`Target`] of the walk over the plan: its items inside the
/// functions `symbolic_product` and `trajectory`, indented by four spaces.
pub(super) struct Python;

impl Target for Python {
    fn symbolic(&self) -> Dialect {
        Dialect::Sympy
    }

    fn numeric(&self) -> Dialect {
        Dialect::Numpy
    }

    fn comment(&self, out: &mut String, text: &str) {
        line!(out, "    # {text}");
    }

    fn elementary(&self, kind: Elementary, a: &str) -> String {
        elementary(kind, a)
    }

    fn matrix(&self, out: &mut String, var: &str, matrix: &str, written: Option<&str>) {
        if let Some(w) = written {
            line!(out, "    # {w}");
        }
        line!(out, "    {var} = {matrix}");
        line!(out, "    show(\"{var}\", {var}, echo)");
    }

    fn product(&self, out: &mut String, var: &str, factors: &[&str]) {
        line!(out, "    {var} = {}", factors.join(" * "));
        line!(out, "    show(\"{var}\", {var}, echo)");
    }

    fn identity(&self, out: &mut String, var: &str) {
        line!(out, "    {var} = sp.eye(4)");
    }

    fn point(&self, out: &mut String, var: &str, [x, y, z]: [String; 3]) {
        line!(out, "    {var} = sp.Matrix([{x}, {y}, {z}, 1])");
        line!(out, "    show(\"{var}\", {var}, echo)");
    }

    fn assign(&self, out: &mut String, id: &str, code: &str, comment: Option<&str>) {
        match comment {
            Some(c) => line!(out, "    {id} = {code}  # {c}"),
            None => line!(out, "    {id} = {code}"),
        }
    }

    fn law(&self, l: &MotionLaw) -> String {
        law(l)
    }

    fn constant_on_grid(&self, code: &str) -> String {
        if code == "0" {
            "np.zeros_like(t)".into()
        } else {
            format!("np.full_like(t, {code})")
        }
    }

    fn product_intro(&self, out: &mut String, t_1n: &str, r_nm: &str) {
        line!(
            out,
            "    # r_1M = {t_1n}*{r_nm}: each elementary matrix applied to the point, the last"
        );
        line!(out, "    # first, every time at once");
    }

    fn product_start(&self, out: &mut String, [x, y, z]: [String; 3], r_nm: &str) {
        line!(out, "    x = {x} + np.zeros_like(t)  # {r_nm}");
        line!(out, "    y = {y} + np.zeros_like(t)");
        line!(out, "    z = {z} + np.zeros_like(t)");
    }

    fn apply(&self, out: &mut String, kind: Elementary, a: &str, var: &str, written: &str) {
        line!(out, "    # {var} = {written}");
        match kind {
            Elementary::Z1 => line!(out, "    x = x + ({a})"),
            Elementary::Z2 => line!(out, "    y = y + ({a})"),
            Elementary::Z3 => line!(out, "    z = z + ({a})"),
            Elementary::Z4 => {
                line!(out, "    u = {a}");
                line!(
                    out,
                    "    y, z = np.cos(u) * y - np.sin(u) * z, np.sin(u) * y + np.cos(u) * z"
                );
            }
            Elementary::Z5 => {
                line!(out, "    u = {a}");
                line!(
                    out,
                    "    z, x = np.cos(u) * z - np.sin(u) * x, np.sin(u) * z + np.cos(u) * x"
                );
            }
            Elementary::Z6 => {
                line!(out, "    u = {a}");
                line!(
                    out,
                    "    x, y = np.cos(u) * x - np.sin(u) * y, np.sin(u) * x + np.cos(u) * y"
                );
            }
        }
    }

    fn product_end(&self, out: &mut String) {
        line!(out, "    x1M, y1M, z1M = x, y, z");
    }
}

fn plots(out: &mut String, plan: &Plan) {
    line!(out, "def plots(t, x1M, y1M, z1M, save=None):");
    let figure = if plan.planar { "Fig. 2b" } else { "Fig. 6" };
    line!(
        out,
        "    \"\"\"The figures of {figure}, if matplotlib is installed.\"\"\""
    );
    line!(out, "    try:");
    line!(out, "        import matplotlib");
    line!(out, "        if save:");
    line!(out, "            matplotlib.use(\"Agg\")");
    line!(out, "        import matplotlib.pyplot as plt");
    line!(out, "    except ImportError:");
    line!(out, "        print(\"matplotlib is not installed (pip install matplotlib): no plots\", file=sys.stderr)");
    line!(out, "        return");
    let panel = |out: &mut String,
                 fig: &str,
                 at: &str,
                 x: &str,
                 y: &str,
                 colour: &str,
                 title: &str,
                 xl: &str,
                 yl: &str| {
        line!(out, "    ax = {fig}.add_subplot({at})");
        line!(out, "    ax.plot({x}, {y}, \"{colour}\", linewidth=1.5)");
        line!(out, "    ax.set_title(\"{title}\")");
        line!(out, "    ax.set_xlabel(\"{xl}\")");
        line!(out, "    ax.set_ylabel(\"{yl}\")");
        line!(out, "    ax.grid(True)");
    };
    let mut figures = Vec::new();
    if plan.planar {
        line!(out, "    fig4 = plt.figure(\"Trajectory y1M=f(x1M) of M, position x1M=x1M(t), y1M=y1M(t)\", figsize=(15, 5))");
        panel(
            out,
            "fig4",
            "1, 3, 1",
            "x1M",
            "y1M",
            "k",
            "Trajectory y1M=y1M(x1M)",
            "x1M [m]",
            "y1M [m]",
        );
        panel(
            out,
            "fig4",
            "1, 3, 2",
            "t",
            "x1M",
            "b",
            "x1M=x1M(t)",
            "Time [sec]",
            "x1M [m]",
        );
        panel(
            out,
            "fig4",
            "1, 3, 3",
            "t",
            "y1M",
            "g",
            "y1M=y1M(t)",
            "Time [sec]",
            "y1M [m]",
        );
        figures.push("fig4");
    } else {
        let trajectory = |out: &mut String, fig: &str| {
            line!(
                out,
                "    ax = {fig}.add_subplot(2, 2, 1, projection=\"3d\")"
            );
            line!(out, "    ax.plot(x1M, y1M, z1M, \"k\", linewidth=1.5)");
            line!(out, "    ax.set_title(\"Trajectory of point M\")");
            line!(out, "    ax.set_xlabel(\"x1M [m]\")");
            line!(out, "    ax.set_ylabel(\"y1M [m]\")");
            line!(out, "    ax.set_zlabel(\"z1M [m]\")");
        };
        line!(
            out,
            "    # Fig. 6a: the trajectory and x1M(t), y1M(t), z1M(t)"
        );
        line!(out, "    fig5 = plt.figure(\"Position x1M=x1M(t), y1M=y1M(t), z1M=z1M(t)\", figsize=(10, 8))");
        trajectory(out, "fig5");
        for (k, (v, colour)) in [("x1M", "c"), ("y1M", "m"), ("z1M", "g")]
            .iter()
            .enumerate()
        {
            let at = format!("2, 2, {}", k + 2);
            panel(
                out,
                "fig5",
                &at,
                "t",
                v,
                colour,
                &format!("Position {v}={v}(t)"),
                "t [s]",
                &format!("{v} [m]"),
            );
        }
        line!(out, "    # Fig. 6b: the trajectory and its projections");
        line!(out, "    fig6 = plt.figure(\"Trajectory and position y1M=y1M(x1M), z1M=z1M(x1M), z1M=z1M(y1M)\", figsize=(10, 8))");
        trajectory(out, "fig6");
        for (k, (x, y, colour)) in [
            ("x1M", "y1M", "c"),
            ("x1M", "z1M", "m"),
            ("y1M", "z1M", "g"),
        ]
        .iter()
        .enumerate()
        {
            let at = format!("2, 2, {}", k + 2);
            panel(
                out,
                "fig6",
                &at,
                x,
                y,
                colour,
                &format!("{y}={y}({x})"),
                &format!("{x} [m]"),
                &format!("{y} [m]"),
            );
        }
        figures.push("fig5");
        figures.push("fig6");
    }
    line!(out, "    for fig in ({},):", figures.join(", "));
    line!(out, "        fig.tight_layout()");
    line!(out, "    if save:");
    line!(out, "        stem, dot, ext = save.rpartition(\".\")");
    line!(out, "        if not dot:");
    line!(out, "            stem, ext = save, \"png\"");
    line!(
        out,
        "        for i, fig in enumerate(({},)):",
        figures.join(", ")
    );
    line!(
        out,
        "            fig.savefig(save if i == 0 else f\"{{stem}}-{{i + 1}}.{{ext}}\")"
    );
    line!(out, "    else:");
    line!(out, "        plt.show()");
}

/// The whole Python script.
pub(super) fn script(plan: &Plan, file: &str) -> String {
    let mut out = String::new();
    line!(out, "#!/usr/bin/env python3");
    line!(
        out,
        "# {file}: exported by Chainlab {}",
        env!("CARGO_PKG_VERSION")
    );
    for l in &plan.header {
        if l.is_empty() {
            line!(out, "#");
        } else {
            line!(out, "# {l}");
        }
    }
    line!(out, "\"\"\"Brát's matrix method as in D. Hroncová, Multibody systems and simulation in MATLAB (2018).");
    line!(out);
    line!(
        out,
        "Part 1 is Fig. 2a with sympy: r_1M = T_12*T_23*...*r_nM in symbolic form. Part 2 is"
    );
    line!(
        out,
        "Fig. 2b / Fig. 6 with numpy: the time grid t0:dt:t1 (with MATLAB's count of times, t1"
    );
    line!(
        out,
        "included), the motion laws and x1M, y1M, z1M; then the plots, if matplotlib is"
    );
    line!(
        out,
        "installed. SI units and radians; T_Z1, T_Z2, T_Z3 translate along x, y, z, T_Z4, T_Z5,"
    );
    line!(out, "T_Z6 rotate about x, y, z.");
    line!(out);
    line!(
        out,
        "    python3 {file}                  # both parts and the plots",
    );
    line!(
        out,
        "    python3 {file} --csv M.csv      # also write t, x1M, y1M, z1M ('-': stdout only)"
    );
    line!(
        out,
        "    python3 {file} --no-symbolic --no-plot --save-plot M.png"
    );
    let example: Vec<String> = plan.syms.iter().map(|s| format!("--at {s}=0.1")).collect();
    line!(
        out,
        "    python3 {file} {}",
        if example.is_empty() {
            "--at".to_string()
        } else {
            example.join(" ")
        }
    );
    line!(
        out,
        "                                    # print part 1's r1M at this point"
    );
    line!(out, "\"\"\"");
    line!(out);
    line!(out, "import argparse");
    line!(out, "import sys");
    line!(out);
    line!(out, "import numpy as np");
    line!(out);
    line!(
        out,
        "SYMBOLS = [{}]",
        plan.syms
            .iter()
            .map(|s| format!("\"{s}\""))
            .collect::<Vec<_>>()
            .join(", ")
    );
    line!(out);
    line!(out);
    line!(out, "def show(name, m, echo=True):");
    line!(
        out,
        "    \"\"\"Prints a matrix or a column as MATLAB echoes it (Fig. 3).\"\"\""
    );
    line!(out, "    if not echo:");
    line!(out, "        return");
    line!(out, "    print(f\"{{name}} =\")");
    line!(out, "    if m.cols == 1:");
    line!(out, "        for entry in m:");
    line!(out, "            print(entry)");
    line!(out, "    else:");
    line!(out, "        for i in range(m.rows):");
    line!(
        out,
        "            print(\"[ \" + \", \".join(str(entry) for entry in m.row(i)) + \"]\")"
    );
    line!(out);
    line!(out);
    line!(out, "def symbolic_product(echo=True):");
    line!(out, "    \"\"\"Part 1 (Fig. 2a): r_1M in symbolic form; returns it and the symbols by name.\"\"\"");
    line!(out, "    import sympy as sp");
    line!(out);
    if plan.syms.is_empty() {
        line!(out, "    symbols = {{}}");
    } else {
        line!(
            out,
            "    ({},) = sp.symbols(SYMBOLS, real=True)",
            plan.syms.join(", ")
        );
        let pairs: Vec<String> = plan.syms.iter().map(|s| format!("\"{s}\": {s}")).collect();
        line!(out, "    symbols = {{{}}}", pairs.join(", "));
    }
    walk::products(&mut out, plan, &Python);
    line!(out, "    # r1M: the position vector of M");
    line!(out, "    r1M = {} * {}", plan.t_1n, plan.r_nm);
    line!(out, "    show(\"r1M\", r1M, echo)");
    line!(out, "    r1M = sp.simplify(r1M)");
    line!(out, "    show(\"r1M\", r1M, echo)");
    line!(
        out,
        "    # x1M, y1M, z1M: the position x1M(t), y1M(t), z1M(t)"
    );
    line!(out, "    if echo:");
    line!(
        out,
        "        for name, entry in zip((\"x1M\", \"y1M\", \"z1M\"), r1M):"
    );
    line!(out, "            print(f\"{{name}} =\\n{{entry}}\")");
    line!(out, "    return r1M, symbols");
    line!(out);
    line!(out);
    line!(out, "def at_point(r1M, symbols, assignments):");
    line!(out, "    \"\"\"r1M at the point given as NAME=VALUE, every symbol given, in full precision.\"\"\"");
    line!(out, "    import sympy as sp");
    line!(out);
    line!(out, "    values = {{}}");
    line!(out, "    for text in assignments:");
    line!(out, "        name, _, value = text.partition(\"=\")");
    line!(out, "        if name not in symbols:");
    line!(out, "            raise SystemExit(f\"--at {{text}}: no symbol {{name!r}} (the symbols: {{', '.join(SYMBOLS)}})\")");
    line!(out, "        try:");
    line!(
        out,
        "            values[symbols[name]] = sp.Rational(float(value))"
    );
    line!(out, "        except ValueError:");
    line!(
        out,
        "            raise SystemExit(f\"--at {{text}}: {{value!r}} is not a number\")"
    );
    line!(
        out,
        "    missing = [name for name in SYMBOLS if symbols[name] not in values]"
    );
    line!(out, "    if missing:");
    line!(
        out,
        "        raise SystemExit(f\"--at: no value for {{', '.join(missing)}}\")"
    );
    line!(out, "    for i, entry in enumerate(r1M):");
    line!(
        out,
        "        print(f\"r1M({{i + 1}}) = {{float(sp.N(entry.subs(values), 30)):.17g}}\")"
    );
    line!(out);
    line!(out);
    let figure = if plan.planar { "Fig. 2b" } else { "Fig. 6" };
    line!(out, "def trajectory():");
    line!(
        out,
        "    \"\"\"Part 2 ({figure}): t, x1M, y1M, z1M on the time grid.\"\"\""
    );
    walk::parameters(&mut out, plan, &Python);
    let (t0, dt, t1, n, last) = plan.grid;
    line!(
        out,
        "    # t = {}:{}:{} as MATLAB's colon makes it: {n} times, t1 included when the steps",
        float(t0),
        float(dt),
        float(t1)
    );
    line!(
        out,
        "    # reach it; the first half counted up from t0, the second down from the last time"
    );
    line!(out, "    n = {n}");
    line!(out, "    k = np.arange(n)");
    line!(
        out,
        "    t = np.where(k < n // 2, {} + k * {}, {} - (n - 1 - k) * {})",
        float(t0),
        float(dt),
        float(last),
        float(dt)
    );
    walk::laws(&mut out, plan, &Python);
    walk::position(&mut out, plan, &Python);
    line!(out, "    return t, x1M, y1M, z1M");
    line!(out);
    line!(out);
    line!(out, "def write_csv(path, t, x1M, y1M, z1M):");
    line!(
        out,
        "    \"\"\"t, x1M, y1M, z1M as CSV, every number in full precision ('-': stdout).\"\"\""
    );
    line!(out, "    rows = [\"t,x1M,y1M,z1M\"]");
    line!(out, "    rows += [f\"{{a:.17g}},{{b:.17g}},{{c:.17g}},{{d:.17g}}\" for a, b, c, d in zip(t, x1M, y1M, z1M)]");
    line!(out, "    text = \"\\n\".join(rows) + \"\\n\"");
    line!(out, "    if path == \"-\":");
    line!(out, "        sys.stdout.write(text)");
    line!(out, "    else:");
    line!(
        out,
        "        with open(path, \"w\", encoding=\"utf-8\") as out:"
    );
    line!(out, "            out.write(text)");
    line!(out);
    line!(out);
    plots(&mut out, plan);
    line!(out);
    line!(out);
    line!(out, "def main(argv=None):");
    line!(
        out,
        "    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])"
    );
    line!(out, "    parser.add_argument(\"--csv\", metavar=\"FILE\", help=\"write t, x1M, y1M, z1M as CSV to FILE ('-': stdout, and nothing else there)\")");
    line!(out, "    parser.add_argument(\"--at\", metavar=\"NAME=VALUE\", action=\"append\", default=[], help=\"print part 1's r1M at this point (repeat for every symbol)\")");
    line!(
        out,
        "    parser.add_argument(\"--no-symbolic\", action=\"store_true\", help=\"skip part 1\")"
    );
    line!(
        out,
        "    parser.add_argument(\"--no-plot\", action=\"store_true\", help=\"no figures\")"
    );
    line!(out, "    parser.add_argument(\"--save-plot\", metavar=\"FILE\", help=\"save the figures to FILE (PNG, SVG, ...) instead of showing them\")");
    line!(out, "    args = parser.parse_args(argv)");
    line!(out, "    if args.at and args.no_symbolic:");
    line!(
        out,
        "        parser.error(\"--at needs part 1, the symbolic product\")"
    );
    line!(out, "    echo = args.csv != \"-\"");
    line!(out, "    if not args.no_symbolic:");
    line!(out, "        try:");
    line!(out, "            import sympy  # noqa: F401");
    line!(out, "        except ImportError:");
    line!(out, "            raise SystemExit(\"part 1 needs sympy (pip install sympy), or run with --no-symbolic\")");
    line!(out, "        r1M, symbols = symbolic_product(echo)");
    line!(out, "        if args.at:");
    line!(out, "            at_point(r1M, symbols, args.at)");
    line!(out, "    t, x1M, y1M, z1M = trajectory()");
    line!(out, "    if args.csv:");
    line!(out, "        write_csv(args.csv, t, x1M, y1M, z1M)");
    line!(out, "    if not args.no_plot:");
    line!(out, "        plots(t, x1M, y1M, z1M, args.save_plot)");
    line!(out);
    line!(out);
    line!(out, "if __name__ == \"__main__\":");
    line!(out, "    main()");
    out
}
