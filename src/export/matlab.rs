//! The MATLAB/Octave script: part 1 is Fig. 2a (the `syms` product, echoed as Fig. 3
//! shows it, then simplified), part 2 is Fig. 2b for a planar chain or Fig. 6a and 6b
//! for a spatial one (the grid `t0:dt:t1`, the motion laws, x1M, y1M, z1M and their
//! plots).

use std::fmt::Write as _;

use super::code::{float, operand, Dialect};
use super::plan::Plan;
use super::walk::{self, LawSyntax, MatrixSyntax, Target, AXES};
use crate::kinematics::{Elementary, Layout, Plane};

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

    /// Each row bracketed (`[[…];[…]]`): Octave's symbolic package cannot stack a row of
    /// plain numbers under a symbolic row, and MATLAB reads both the same.
    fn matrix_syntax(&self) -> MatrixSyntax {
        MatrixSyntax {
            trig: "",
            cells: " ",
            rows: ";",
            open: "[",
            close: "]",
        }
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

    fn law_syntax(&self) -> LawSyntax {
        LawSyntax {
            plus: "+",
            times: ".*",
            half_square: "t.^2/2",
            sin: "sin",
        }
    }

    fn constant_law(&self, q0: f64) -> String {
        format!("{}*ones(size(t))", operand(q0))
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
        let code = match kind.layout() {
            Layout::Translation { row } => {
                let x = AXES[row];
                format!("{x}={x}+({a});")
            }
            Layout::Rotation(Plane { u, w }) => {
                let (p, q) = (AXES[u], AXES[w]);
                format!("u={a}; [{p},{q}]=deal(cos(u).*{p}-sin(u).*{q}, sin(u).*{p}+cos(u).*{q});")
            }
        };
        line!(out, "{code} % {var} = {written}");
    }

    fn product_end(&self, out: &mut String) {
        line!(out, "x1M=x; y1M=y; z1M=z;");
    }
}

/// Part 2's figures, drawn when `chainlab_plot`.
fn plots(out: &mut String, plan: &Plan) {
    line!(out, "if chainlab_plot");
    for figure in walk::figures(plan.planar) {
        let n = figure.number;
        if let Some(note) = figure.note {
            let projections: Vec<String> = figure
                .panels
                .iter()
                .filter(|p| p.projection)
                .map(|p| format!("{}({})", p.y, p.x))
                .collect();
            match projections.as_slice() {
                [] => line!(out, "% {note}"),
                named => line!(out, "% {note} {}", named.join(", ")),
            }
        }
        line!(out, "figure({n})");
        line!(out, "set({n},'Name','{}')", figure.name);
        let (rows, columns) = figure.grid;
        for (k, p) in figure.panels.iter().enumerate() {
            line!(out, "subplot({rows},{columns},{})", p.at);
            let (x, y, colour) = (p.x, p.y, p.colour);
            match p.z {
                Some(z) => line!(out, "plot3({x},{y},{z},'{colour}','LineWidth',1.5);"),
                None => line!(out, "plot({x},{y},'{colour}','LineWidth',1.5);"),
            }
            // The paper's scripts title a projection with a space before it.
            let space = if p.projection { " " } else { "" };
            line!(out, "title('{space}{}');", p.title);
            line!(out, "xlabel('{}');", p.x_label);
            line!(out, "ylabel('{}');", p.y_label);
            if let Some(z_label) = p.z_label {
                line!(out, "zlabel('{z_label}');");
            }
            line!(out, "grid on");
            if k == 0 {
                line!(out, "hold on");
            }
        }
    }
    line!(out, "end");
}

/// The whole m-file.
pub(super) fn script(plan: &Plan, file: &str) -> String {
    let mut out = String::new();
    walk::header(&mut out, plan, file, "%");
    out.push_str(
        "%
% Brát's matrix method as in D. Hroncová, Multibody systems and simulation in MATLAB
% (2018). Part 1 is Fig. 2a: r_1M = T_12*T_23*...*r_nM in symbolic form (MATLAB's
% Symbolic Math Toolbox, or Octave's symbolic package: pkg install -forge symbolic).
% Part 2 is Fig. 2b / Fig. 6: the time grid t0:dt:t1, the motion laws, x1M, y1M, z1M
% and their plots. SI units and radians; T_Z1, T_Z2, T_Z3 translate along x, y, z,
% T_Z4, T_Z5, T_Z6 rotate about x, y, z.
%
% Set before running, if wanted:
%   chainlab_symbolic = false;  % skip part 1
%   chainlab_plot = false;      % no figures
%   chainlab_csv = 'M.csv';     % write t, x1M, y1M, z1M to this file
",
    );
    let example: Vec<String> = plan.syms.iter().map(|s| format!("'{s}', 0.1")).collect();
    line!(out, "%   chainlab_point = struct({});", example.join(", "));
    out.push_str(
        "%                               % print part 1's r1M at this point

if ~exist('chainlab_symbolic', 'var'), chainlab_symbolic = true; end
if ~exist('chainlab_plot', 'var'), chainlab_plot = true; end
if chainlab_plot && exist('OCTAVE_VERSION', 'builtin') && isempty(available_graphics_toolkits())
  disp('Octave has no graphics toolkit here (octave-cli, or no gnuplot): no figures.')
  chainlab_plot = false;
end
if chainlab_symbolic && exist('OCTAVE_VERSION', 'builtin')
  try
    pkg load symbolic
    sympref display flat
  catch
    disp('Octave''s symbolic package is not installed (pkg install -forge symbolic): part 1 is skipped.')
    chainlab_symbolic = false;
  end
end

%% Part 1 (Fig. 2a): the position vector r_1M in symbolic form
if chainlab_symbolic
",
    );
    if !plan.syms.is_empty() {
        line!(out, "syms {}", plan.syms.join(" "));
    }
    walk::products(&mut out, plan, &Matlab);
    line!(out, "% r1M: the position vector of M");
    line!(out, "r1M={}*{}", plan.t_1n, plan.r_nm);
    out.push_str(
        "r1M=simplify(r1M)
% x1M, y1M, z1M: the position x1M(t), y1M(t), z1M(t)
x1M=r1M(1,1)
y1M=r1M(2,1)
z1M=r1M(3,1)
if exist('chainlab_point', 'var')
",
    );
    if plan.syms.is_empty() {
        line!(out, "  chainlab_r = double(r1M);");
    } else {
        let quoted: Vec<String> = plan.syms.iter().map(|s| format!("'{s}'")).collect();
        line!(out, "  chainlab_names = {{{}}};", quoted.join(", "));
        line!(out, "  chainlab_syms = {{{}}};", plan.syms.join(", "));
        out.push_str(
            "  chainlab_values = cell(size(chainlab_names));
  for chainlab_k = 1:numel(chainlab_names)
    if ~isfield(chainlab_point, chainlab_names{chainlab_k})
      error('chainlab_point has no value for %s', chainlab_names{chainlab_k});
    end
    chainlab_values{chainlab_k} = sym(chainlab_point.(chainlab_names{chainlab_k}), 'f');
  end
  chainlab_r = double(subs(r1M, chainlab_syms, chainlab_values));
",
        );
    }
    out.push_str(
        "  fprintf('r1M(%d) = %.17g\\n', [1:4; chainlab_r(:).']);
end
end

",
    );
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
    out.push_str(
        "
if exist('chainlab_csv', 'var') && ~isempty(chainlab_csv)
  chainlab_file = fopen(chainlab_csv, 'w');
  if chainlab_file < 0, error('cannot write %s', chainlab_csv); end
  fprintf(chainlab_file, 't,x1M,y1M,z1M\\n');
  fprintf(chainlab_file, '%.17g,%.17g,%.17g,%.17g\\n', [t; x1M; y1M; z1M]);
  fclose(chainlab_file);
end
",
    );
    out
}
