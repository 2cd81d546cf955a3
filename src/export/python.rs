//! The Python script: part 1 is Fig. 2a with sympy (the elementary matrices, the
//! products, r_1M and its simplified form), part 2 is Fig. 2b / Fig. 6 with numpy (the
//! grid `t0:dt:t1` with MATLAB's count of times, the motion laws, x1M, y1M, z1M), and
//! the plots with matplotlib when it is installed. It runs headless without matplotlib.

use std::fmt::Write as _;

use super::code::{float, Dialect};
use super::plan::Plan;
use super::walk::{self, LawSyntax, MatrixSyntax, Target, AXES};
use crate::kinematics::{Elementary, Layout, Plane};
use crate::text::comma_separated;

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

    fn matrix_syntax(&self) -> MatrixSyntax {
        MatrixSyntax {
            trig: "sp.",
            cells: ", ",
            rows: ", ",
            open: "sp.Matrix([",
            close: "])",
        }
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

    fn law_syntax(&self) -> LawSyntax {
        LawSyntax {
            plus: " + ",
            times: " * ",
            half_square: "t**2 / 2",
            sin: "np.sin",
        }
    }

    fn constant_law(&self, q0: f64) -> String {
        format!("np.full_like(t, {})", float(q0))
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
        match kind.layout() {
            Layout::Translation { row } => {
                let x = AXES[row];
                line!(out, "    {x} = {x} + ({a})");
            }
            Layout::Rotation(Plane { u, w }) => {
                let (p, q) = (AXES[u], AXES[w]);
                line!(out, "    u = {a}");
                line!(
                    out,
                    "    {p}, {q} = np.cos(u) * {p} - np.sin(u) * {q}, np.sin(u) * {p} + np.cos(u) * {q}"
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
    out.push_str(
        "    try:
        import matplotlib
        if save:
            matplotlib.use(\"Agg\")
        import matplotlib.pyplot as plt
    except ImportError:
        print(\"matplotlib is not installed (pip install matplotlib): no plots\", file=sys.stderr)
        return
",
    );
    let mut figures = Vec::new();
    for figure in walk::figures(plan.planar) {
        let fig = format!("fig{}", figure.number);
        if let Some(note) = figure.note {
            line!(out, "    # {note}");
        }
        let (width, height) = figure.size;
        line!(
            out,
            "    {fig} = plt.figure(\"{}\", figsize=({width}, {height}))",
            figure.name
        );
        let (rows, columns) = figure.grid;
        for p in &figure.panels {
            let (at, x, y, colour) = (p.at, p.x, p.y, p.colour);
            match p.z {
                Some(z) => {
                    let axes = "projection=\"3d\"";
                    line!(
                        out,
                        "    ax = {fig}.add_subplot({rows}, {columns}, {at}, {axes})"
                    );
                    line!(
                        out,
                        "    ax.plot({x}, {y}, {z}, \"{colour}\", linewidth=1.5)"
                    );
                }
                None => {
                    line!(out, "    ax = {fig}.add_subplot({rows}, {columns}, {at})");
                    line!(out, "    ax.plot({x}, {y}, \"{colour}\", linewidth=1.5)");
                }
            }
            line!(out, "    ax.set_title(\"{}\")", p.title);
            line!(out, "    ax.set_xlabel(\"{}\")", p.x_label);
            line!(out, "    ax.set_ylabel(\"{}\")", p.y_label);
            match p.z_label {
                // mplot3d draws its panes' grid itself.
                Some(z_label) => line!(out, "    ax.set_zlabel(\"{z_label}\")"),
                None => line!(out, "    ax.grid(True)"),
            }
        }
        figures.push(fig);
    }
    line!(out, "    for fig in ({},):", figures.join(", "));
    out.push_str(
        "        fig.tight_layout()
    if save:
        stem, dot, ext = save.rpartition(\".\")
        if not dot:
            stem, ext = save, \"png\"
",
    );
    line!(
        out,
        "        for i, fig in enumerate(({},)):",
        figures.join(", ")
    );
    out.push_str(
        "            fig.savefig(save if i == 0 else f\"{stem}-{i + 1}.{ext}\")
    else:
        plt.show()
",
    );
}

/// The whole Python script.
pub(super) fn script(plan: &Plan, file: &str) -> String {
    let mut out = String::new();
    line!(out, "#!/usr/bin/env python3");
    walk::header(&mut out, plan, file, "#");
    out.push_str(
        "\"\"\"Brát's matrix method as in D. Hroncová, Multibody systems and simulation in MATLAB (2018).

Part 1 is Fig. 2a with sympy: r_1M = T_12*T_23*...*r_nM in symbolic form. Part 2 is
Fig. 2b / Fig. 6 with numpy: the time grid t0:dt:t1 (with MATLAB's count of times, t1
included), the motion laws and x1M, y1M, z1M; then the plots, if matplotlib is
installed. SI units and radians; T_Z1, T_Z2, T_Z3 translate along x, y, z, T_Z4, T_Z5,
T_Z6 rotate about x, y, z.

",
    );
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
    out.push_str(
        "                                    # print part 1's r1M at this point
\"\"\"

import argparse
import sys

import numpy as np

",
    );
    line!(
        out,
        "SYMBOLS = [{}]",
        comma_separated(plan.syms.iter().map(|s| format!("\"{s}\"")))
    );
    out.push_str(
        "

def show(name, m, echo=True):
    \"\"\"Prints a matrix or a column as MATLAB echoes it (Fig. 3).\"\"\"
    if not echo:
        return
    print(f\"{name} =\")
    if m.cols == 1:
        for entry in m:
            print(entry)
    else:
        for i in range(m.rows):
            print(\"[ \" + \", \".join(str(entry) for entry in m.row(i)) + \"]\")


def symbolic_product(echo=True):
    \"\"\"Part 1 (Fig. 2a): r_1M in symbolic form; returns it and the symbols by name.\"\"\"
    import sympy as sp

",
    );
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
    out.push_str(
        "    show(\"r1M\", r1M, echo)
    r1M = sp.simplify(r1M)
    show(\"r1M\", r1M, echo)
    # x1M, y1M, z1M: the position x1M(t), y1M(t), z1M(t)
    if echo:
        for name, entry in zip((\"x1M\", \"y1M\", \"z1M\"), r1M):
            print(f\"{name} =\\n{entry}\")
    return r1M, symbols


def at_point(r1M, symbols, assignments):
    \"\"\"r1M at the point given as NAME=VALUE, every symbol given, in full precision.\"\"\"
    import sympy as sp

    values = {}
    for text in assignments:
        name, _, value = text.partition(\"=\")
        if name not in symbols:
            raise SystemExit(f\"--at {text}: no symbol {name!r} (the symbols: {', '.join(SYMBOLS)})\")
        try:
            values[symbols[name]] = sp.Rational(float(value))
        except ValueError:
            raise SystemExit(f\"--at {text}: {value!r} is not a number\")
    missing = [name for name in SYMBOLS if symbols[name] not in values]
    if missing:
        raise SystemExit(f\"--at: no value for {', '.join(missing)}\")
    for i, entry in enumerate(r1M):
        print(f\"r1M({i + 1}) = {float(sp.N(entry.subs(values), 30)):.17g}\")


",
    );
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
    out.push_str(
        "    return t, x1M, y1M, z1M


def write_csv(path, t, x1M, y1M, z1M):
    \"\"\"t, x1M, y1M, z1M as CSV, every number in full precision ('-': stdout).\"\"\"
    rows = [\"t,x1M,y1M,z1M\"]
    rows += [f\"{a:.17g},{b:.17g},{c:.17g},{d:.17g}\" for a, b, c, d in zip(t, x1M, y1M, z1M)]
    text = \"\\n\".join(rows) + \"\\n\"
    if path == \"-\":
        sys.stdout.write(text)
    else:
        with open(path, \"w\", encoding=\"utf-8\") as out:
            out.write(text)


",
    );
    plots(&mut out, plan);
    out.push_str(
        "

def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(\"--csv\", metavar=\"FILE\", help=\"write t, x1M, y1M, z1M as CSV to FILE ('-': stdout, and nothing else there)\")
    parser.add_argument(\"--at\", metavar=\"NAME=VALUE\", action=\"append\", default=[], help=\"print part 1's r1M at this point (repeat for every symbol)\")
    parser.add_argument(\"--no-symbolic\", action=\"store_true\", help=\"skip part 1\")
    parser.add_argument(\"--no-plot\", action=\"store_true\", help=\"no figures\")
    parser.add_argument(\"--save-plot\", metavar=\"FILE\", help=\"save the figures to FILE (PNG, SVG, ...) instead of showing them\")
    args = parser.parse_args(argv)
    if args.at and args.no_symbolic:
        parser.error(\"--at needs part 1, the symbolic product\")
    echo = args.csv != \"-\"
    if not args.no_symbolic:
        try:
            import sympy  # noqa: F401
        except ImportError:
            raise SystemExit(\"part 1 needs sympy (pip install sympy), or run with --no-symbolic\")
        r1M, symbols = symbolic_product(echo)
        if args.at:
            at_point(r1M, symbols, args.at)
    t, x1M, y1M, z1M = trajectory()
    if args.csv:
        write_csv(args.csv, t, x1M, y1M, z1M)
    if not args.no_plot:
        plots(t, x1M, y1M, z1M, args.save_plot)


if __name__ == \"__main__\":
    main()
",
    );
    out
}
