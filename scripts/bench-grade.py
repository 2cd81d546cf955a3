#!/usr/bin/env python3
"""Benchmark of `chainlab grade`: writes N answer files for exercises/rtt-variants.toml
(each student's numbers from `chainlab variant`, a quarter of them with a typical
mistake) and times one `chainlab grade` run over all of them. The goal (issue 12): 500
files in at most 5 s. Usage: scripts/bench-grade.py [N] [CHAINLAB] [OUT_DIR]."""

import json
import math
import os
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXERCISE = os.path.join(ROOT, "exercises", "rtt-variants.toml")

SYMBOLIC = '''T_12 = "[cos(q1) -sin(q1) 0 0; sin(q1) cos(q1) 0 0; 0 0 1 0; 0 0 0 1]"
T_23 = "[1 0 0 0; 0 1 0 0; 0 0 1 q2; 0 0 0 1]"
T_34 = "[1 0 0 q3; 0 1 0 0; 0 0 1 0; 0 0 0 1]"
T_13 = "[cos(q1) -sin(q1) 0 0; sin(q1) cos(q1) 0 0; 0 0 1 q2; 0 0 0 1]"
T_14 = "[cos(q1) -sin(q1) 0 q3*cos(q1); sin(q1) cos(q1) 0 q3*sin(q1); 0 0 1 q2; 0 0 0 1]"
r_1M = "[(d4 + q3)*cos(q1); (d4 + q3)*sin(q1); b + q2; 1]"
'''


def numbers(v, mistake):
    """r_1M and v_1M at t by eqs. (17) and (18), with a typical mistake or none."""
    p, m, t = v["parameters"], v["motion"], v["times"]["r_1M@t"]
    w, v23, v34 = m["phi12"]["omega"], m["xi23"]["omega"], m["eta34"]["omega"]
    q1, q2, q3 = w * t, v23 * t, v34 * t
    cos, sin = math.cos, math.sin
    if mistake == "degrees":
        cos = lambda x: math.cos(math.radians(x))
        sin = lambda x: math.sin(math.radians(x))
    d = p["d4"] + q3
    r = [d * cos(q1), d * sin(q1), p["b"] + q2, 1]
    vel = [v34 * cos(q1) - d * w * sin(q1), v34 * sin(q1) + d * w * cos(q1), v23, 0]
    if mistake == "sign":
        vel[0] = -vel[0]
    return r, vel


def row(xs):
    return "[" + ", ".join(f"{x:.6g}" for x in xs) + "]"


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 500
    chainlab = sys.argv[2] if len(sys.argv) > 2 else os.path.join(ROOT, "target", "release", "chainlab")
    out = sys.argv[3] if len(sys.argv) > 3 else tempfile.mkdtemp(prefix="chainlab-grade-")
    os.makedirs(out, exist_ok=True)
    mistakes = [None, None, "degrees", "sign"]
    files = []
    for i in range(n):
        student = f"s-{i:04d}"
        v = json.loads(subprocess.run(
            [chainlab, "variant", EXERCISE, "--student", student, "--format", "json"],
            check=True, capture_output=True, text=True).stdout)
        r, vel = numbers(v, mistakes[i % len(mistakes)])
        path = os.path.join(out, f"{student}.toml")
        with open(path, "w", encoding="utf-8") as f:
            f.write(f'chainlab-answers = 1\nstudent = "{student}"\nlabels = true\n\n[answers]\n')
            f.write(SYMBOLIC)
            f.write(f'"r_1M@t" = {row(r)}\n"v_1M@t" = {row(vel)}\n')
        files.append(path)
    start = time.perf_counter()
    result = subprocess.run([chainlab, "grade", EXERCISE, *files, "--format", "json"],
                            capture_output=True, text=True)
    elapsed = time.perf_counter() - start
    if result.returncode != 0:
        sys.exit(f"chainlab grade failed ({result.returncode}): {result.stderr}")
    summary = json.loads(result.stdout)["summary"]
    print(f"{n} answer files graded in {elapsed:.2f} s; mean score {summary['mean_score']:.3f}")
    for s in summary["steps"]:
        print(f"  {s['step']:8} {s['correct']}/{s['students']} {s['diagnoses']}")


if __name__ == "__main__":
    main()
