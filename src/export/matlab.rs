//! The MATLAB/Octave script: part 1 is Fig. 2a (the `syms` product, echoed as Fig. 3
//! shows it, then simplified), part 2 is Fig. 2b for a planar chain or Fig. 6a and 6b
//! for a spatial one (the grid `t0:dt:t1`, the motion laws, x1M, y1M, z1M and their
//! plots).

use std::fmt::Write as _;

use super::code::{elementary_rows, float, operand, Dialect};
use super::plan::Plan;
use super::walk::{self, Target};
use crate::kinematics::{Elementary, MotionLaw};

/// The rows of `kind(arg)` with `a` the argument's code, in MATLAB's literal syntax.
/// Each row is bracketed (`[[…];[…]]`): Octave's symbolic package cannot stack a row of
/// plain numbers under a symbolic row, and MATLAB reads both the same.
fn elementary(kind: Elementary, a: &str) -> String {
    let (c, s, ms) = (
        format!("cos({a})"),
        format!("sin({a})"),
        format!("-sin({a})"),
    );
    let rows = elementary_rows(kind, a, &c, &s, &ms);
    let rows: Vec<String> = rows.iter().map(|r| format!("[{}]", r.join(" "))).collect();
    format!("[{}]", rows.join(";"))
}

/// The code of a motion law on the grid `t`.
fn law(l: &MotionLaw) -> String {
    match *l {
        MotionLaw::Constant { q0 } => format!("{}*ones(size(t))", operand(q0)),
        MotionLaw::Linear { q0, omega } => format!("{}+{}.*t", float(q0), operand(omega)),
        MotionLaw::Quadratic { q0, omega, epsilon } => format!(
            "{}+{}.*t+{}.*t.^2/2",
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
            "{}+{}.*sin({}.*t+{})",
            float(centre),
            operand(amplitude),
            operand(frequency),
            operand(phase)
        ),
    }
}

/// The MATLAB/Octave m-file as a [`Target`] of the walk over the plan.
pub(super) struct Matlab;

impl Target for Matlab {
    fn symbolic(&self) -> Dialect {
        Dialect::MatlabSym
    }

    fn numeric(&self) -> Dialect {
        Dialect::MatlabNumeric
    }

    fn comment(&self, out: &mut String, text: &str) {
        line!(out, "% {text}");
    }

    fn elementary(&self, kind: Elementary, a: &str) -> String {
        elementary(kind, a)
    }

    fn matrix(&self, out: &mut String, var: &str, matrix: &str, written: Option<&str>) {
        match written {
            Some(w) => line!(out, "{var}={matrix} % {w}"),
            None => line!(out, "{var}={matrix}"),
        }
    }

    fn product(&self, out: &mut String, var: &str, factors: &[&str]) {
        line!(out, "{var}={}", factors.join("*"));
    }

    fn identity(&self, out: &mut String, var: &str) {
        line!(out, "{var}=sym(eye(4))");
    }

    fn point(&self, out: &mut String, var: &str, [x, y, z]: [String; 3]) {
        line!(out, "{var}=[{x};{y};{z};1]");
    }

    fn assign(&self, out: &mut String, id: &str, code: &str, comment: Option<&str>) {
        match comment {
            Some(c) => line!(out, "{id}={code}; % {c}"),
            None => line!(out, "{id}={code};"),
        }
    }

    fn law(&self, l: &MotionLaw) -> String {
        law(l)
    }

    fn constant_on_grid(&self, code: &str) -> String {
        if code == "0" {
            "zeros(size(t))".into()
        } else {
            format!("({code})*ones(size(t))")
        }
    }

    fn product_intro(&self, out: &mut String, t_1n: &str, r_nm: &str) {
        line!(
            out,
            "% r_1M = {t_1n}*{r_nm}: each elementary matrix applied to the point, the last first,"
        );
        line!(out, "% every time at once");
    }

    fn product_start(&self, out: &mut String, [x, y, z]: [String; 3], r_nm: &str) {
        line!(
            out,
            "x={x}+zeros(size(t)); y={y}+zeros(size(t)); z={z}+zeros(size(t)); % {r_nm}"
        );
    }

    fn apply(&self, out: &mut String, kind: Elementary, a: &str, var: &str, written: &str) {
        let code = match kind {
            Elementary::Z1 => format!("x=x+({a});"),
            Elementary::Z2 => format!("y=y+({a});"),
            Elementary::Z3 => format!("z=z+({a});"),
            Elementary::Z4 => {
                format!("u={a}; [y,z]=deal(cos(u).*y-sin(u).*z, sin(u).*y+cos(u).*z);")
            }
            Elementary::Z5 => {
                format!("u={a}; [z,x]=deal(cos(u).*z-sin(u).*x, sin(u).*z+cos(u).*x);")
            }
            Elementary::Z6 => {
                format!("u={a}; [x,y]=deal(cos(u).*x-sin(u).*y, sin(u).*x+cos(u).*y);")
            }
        };
        line!(out, "{code} % {var} = {written}");
    }

    fn product_end(&self, out: &mut String) {
        line!(out, "x1M=x; y1M=y; z1M=z;");
    }
}

fn plots(out: &mut String, plan: &Plan) {
    let style = |out: &mut String, title: &str, x: &str, y: &str| {
        line!(out, "title('{title}');");
        line!(out, "xlabel('{x}');");
        line!(out, "ylabel('{y}');");
        line!(out, "grid on");
    };
    line!(out, "if chainlab_plot");
    if plan.planar {
        line!(out, "figure(4)");
        line!(
            out,
            "set(4,'Name','Trajectory y1M=f(x1M) of M, position x1M=x1M(t), y1M=y1M(t)')"
        );
        line!(out, "subplot(1,3,1)");
        line!(out, "plot(x1M,y1M,'k','LineWidth',1.5);");
        style(out, "Trajectory y1M=y1M(x1M)", "x1M [m]", "y1M [m]");
        line!(out, "hold on");
        line!(out, "subplot(1,3,2)");
        line!(out, "plot(t,x1M,'b','LineWidth',1.5);");
        style(out, "x1M=x1M(t)", "Time [sec]", "x1M [m]");
        line!(out, "subplot(1,3,3)");
        line!(out, "plot(t,y1M,'g','LineWidth',1.5);");
        style(out, "y1M=y1M(t)", "Time [sec]", "y1M [m]");
    } else {
        let trajectory = |out: &mut String| {
            line!(out, "subplot(2,2,1)");
            line!(out, "plot3(x1M,y1M,z1M,'k','LineWidth',1.5);");
            line!(out, "title('Trajectory of point M');");
            line!(out, "xlabel('x1M [m]');");
            line!(out, "ylabel('y1M [m]');");
            line!(out, "zlabel('z1M [m]');");
            line!(out, "grid on");
            line!(out, "hold on");
        };
        line!(out, "% Fig. 6a: the trajectory and x1M(t), y1M(t), z1M(t)");
        line!(out, "figure(5)");
        line!(
            out,
            "set(5,'Name','Position x1M=x1M(t), y1M=y1M(t), z1M=z1M(t)')"
        );
        trajectory(out);
        for (k, (v, colour)) in [("x1M", "c"), ("y1M", "m"), ("z1M", "g")]
            .iter()
            .enumerate()
        {
            line!(out, "subplot(2,2,{})", k + 2);
            line!(out, "plot(t,{v},'{colour}','LineWidth',1.5);");
            style(
                out,
                &format!("Position {v}={v}(t)"),
                "t [s]",
                &format!("{v} [m]"),
            );
        }
        line!(
            out,
            "% Fig. 6b: the trajectory and its projections y1M(x1M), z1M(x1M), z1M(y1M)"
        );
        line!(out, "figure(6)");
        line!(
            out,
            "set(6,'Name','Trajectory and position y1M=y1M(x1M), z1M=z1M(x1M), z1M=z1M(y1M)')"
        );
        trajectory(out);
        for (k, (x, y, colour)) in [
            ("x1M", "y1M", "c"),
            ("x1M", "z1M", "m"),
            ("y1M", "z1M", "g"),
        ]
        .iter()
        .enumerate()
        {
            line!(out, "subplot(2,2,{})", k + 2);
            line!(out, "plot({x},{y},'{colour}','LineWidth',1.5);");
            style(
                out,
                &format!(" {y}={y}({x})"),
                &format!("{x} [m]"),
                &format!("{y} [m]"),
            );
        }
    }
    line!(out, "end");
}

/// The whole m-file.
pub(super) fn script(plan: &Plan, file: &str) -> String {
    let mut out = String::new();
    line!(
        out,
        "% {file}: exported by Chainlab {}",
        env!("CARGO_PKG_VERSION")
    );
    for l in &plan.header {
        if l.is_empty() {
            line!(out, "%");
        } else {
            line!(out, "% {l}");
        }
    }
    line!(out, "%");
    line!(
        out,
        "% Brát's matrix method as in D. Hroncová, Multibody systems and simulation in MATLAB"
    );
    line!(
        out,
        "% (2018). Part 1 is Fig. 2a: r_1M = T_12*T_23*...*r_nM in symbolic form (MATLAB's"
    );
    line!(
        out,
        "% Symbolic Math Toolbox, or Octave's symbolic package: pkg install -forge symbolic)."
    );
    line!(
        out,
        "% Part 2 is Fig. 2b / Fig. 6: the time grid t0:dt:t1, the motion laws, x1M, y1M, z1M"
    );
    line!(
        out,
        "% and their plots. SI units and radians; T_Z1, T_Z2, T_Z3 translate along x, y, z,"
    );
    line!(out, "% T_Z4, T_Z5, T_Z6 rotate about x, y, z.");
    line!(out, "%");
    line!(out, "% Set before running, if wanted:");
    line!(out, "%   chainlab_symbolic = false;  % skip part 1");
    line!(out, "%   chainlab_plot = false;      % no figures");
    line!(
        out,
        "%   chainlab_csv = 'M.csv';     % write t, x1M, y1M, z1M to this file"
    );
    let example: Vec<String> = plan.syms.iter().map(|s| format!("'{s}', 0.1")).collect();
    line!(out, "%   chainlab_point = struct({});", example.join(", "));
    line!(
        out,
        "%                               % print part 1's r1M at this point"
    );
    line!(out);
    line!(
        out,
        "if ~exist('chainlab_symbolic', 'var'), chainlab_symbolic = true; end"
    );
    line!(
        out,
        "if ~exist('chainlab_plot', 'var'), chainlab_plot = true; end"
    );
    line!(out, "if chainlab_plot && exist('OCTAVE_VERSION', 'builtin') && isempty(available_graphics_toolkits())");
    line!(
        out,
        "  disp('Octave has no graphics toolkit here (octave-cli, or no gnuplot): no figures.')"
    );
    line!(out, "  chainlab_plot = false;");
    line!(out, "end");
    line!(
        out,
        "if chainlab_symbolic && exist('OCTAVE_VERSION', 'builtin')"
    );
    line!(out, "  try");
    line!(out, "    pkg load symbolic");
    line!(out, "    sympref display flat");
    line!(out, "  catch");
    line!(out, "    disp('Octave''s symbolic package is not installed (pkg install -forge symbolic): part 1 is skipped.')");
    line!(out, "    chainlab_symbolic = false;");
    line!(out, "  end");
    line!(out, "end");
    line!(out);
    line!(
        out,
        "%% Part 1 (Fig. 2a): the position vector r_1M in symbolic form"
    );
    line!(out, "if chainlab_symbolic");
    if !plan.syms.is_empty() {
        line!(out, "syms {}", plan.syms.join(" "));
    }
    walk::products(&mut out, plan, &Matlab);
    line!(out, "% r1M: the position vector of M");
    line!(out, "r1M={}*{}", plan.t_1n, plan.r_nm);
    line!(out, "r1M=simplify(r1M)");
    line!(out, "% x1M, y1M, z1M: the position x1M(t), y1M(t), z1M(t)");
    line!(out, "x1M=r1M(1,1)");
    line!(out, "y1M=r1M(2,1)");
    line!(out, "z1M=r1M(3,1)");
    line!(out, "if exist('chainlab_point', 'var')");
    if plan.syms.is_empty() {
        line!(out, "  chainlab_r = double(r1M);");
    } else {
        let quoted: Vec<String> = plan.syms.iter().map(|s| format!("'{s}'")).collect();
        line!(out, "  chainlab_names = {{{}}};", quoted.join(", "));
        line!(out, "  chainlab_syms = {{{}}};", plan.syms.join(", "));
        line!(out, "  chainlab_values = cell(size(chainlab_names));");
        line!(out, "  for chainlab_k = 1:numel(chainlab_names)");
        line!(
            out,
            "    if ~isfield(chainlab_point, chainlab_names{{chainlab_k}})"
        );
        line!(
            out,
            "      error('chainlab_point has no value for %s', chainlab_names{{chainlab_k}});"
        );
        line!(out, "    end");
        line!(out, "    chainlab_values{{chainlab_k}} = sym(chainlab_point.(chainlab_names{{chainlab_k}}), 'f');");
        line!(out, "  end");
        line!(
            out,
            "  chainlab_r = double(subs(r1M, chainlab_syms, chainlab_values));"
        );
    }
    line!(
        out,
        "  fprintf('r1M(%d) = %.17g\\n', [1:4; chainlab_r(:).']);"
    );
    line!(out, "end");
    line!(out, "end");
    line!(out);
    let figure = if plan.planar { "Fig. 2b" } else { "Fig. 6" };
    line!(out, "%% Part 2 ({figure}): the trajectory of M");
    walk::parameters(&mut out, plan, &Matlab);
    let (t0, dt, t1, n, _) = plan.grid;
    line!(
        out,
        "t=({}:{}:{}); % s: {n} times, t1 included when the steps reach it",
        float(t0),
        float(dt),
        float(t1)
    );
    line!(
        out,
        "if numel(t) ~= {n}, warning('t has %d times, Chainlab''s grid {n}', numel(t)); end"
    );
    walk::laws(&mut out, plan, &Matlab);
    walk::position(&mut out, plan, &Matlab);
    line!(out);
    plots(&mut out, plan);
    line!(out);
    line!(
        out,
        "if exist('chainlab_csv', 'var') && ~isempty(chainlab_csv)"
    );
    line!(out, "  chainlab_file = fopen(chainlab_csv, 'w');");
    line!(
        out,
        "  if chainlab_file < 0, error('cannot write %s', chainlab_csv); end"
    );
    line!(out, "  fprintf(chainlab_file, 't,x1M,y1M,z1M\\n');");
    line!(
        out,
        "  fprintf(chainlab_file, '%.17g,%.17g,%.17g,%.17g\\n', [t; x1M; y1M; z1M]);"
    );
    line!(out, "  fclose(chainlab_file);");
    line!(out, "end");
    out
}
