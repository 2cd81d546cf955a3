"""sympy doing what benches/symbolic.rs times: the symbolic product of the PUMA 560's six
standard DH rows, r_1M, v_1M = dr/dt and a_1M = dv/dt, and their simplified forms
(trigsimp), for BENCHMARKS.md.

    pip install sympy && python3 benches/sympy_reference.py
"""
import time

import sympy as sp


def main():
    t = sp.symbols("t")
    q = [sp.Function(f"q{i}")(t) for i in range(1, 7)]
    a = [0, sp.Rational(4318, 10000), sp.Rational(203, 10000), 0, 0, 0]
    d = [0, 0, sp.Rational(15005, 100000), sp.Rational(4318, 10000), 0, 0]
    alpha = [sp.pi / 2, 0, -sp.pi / 2, sp.pi / 2, -sp.pi / 2, 0]

    def dh(theta, d, a, alpha):
        ct, st, ca, sa = sp.cos(theta), sp.sin(theta), sp.cos(alpha), sp.sin(alpha)
        return sp.Matrix(
            [
                [ct, -st * ca, st * sa, a * ct],
                [st, ct * ca, -ct * sa, a * st],
                [0, sa, ca, d],
                [0, 0, 0, 1],
            ]
        )

    start = time.perf_counter()
    T = sp.eye(4)
    for i in range(6):
        T = T * dh(q[i], d[i], a[i], alpha[i])
    r = T * sp.Matrix([0, 0, 0, 1])
    v = r.diff(t)
    acc = v.diff(t)
    product = time.perf_counter()
    simplified = [sp.trigsimp(e) for e in list(r) + list(v) + list(acc)]
    done = time.perf_counter()
    print(f"sympy {sp.__version__} puma560: product + derivatives {product - start:.2f} s, "
          f"trigsimp {done - product:.2f} s, total {done - start:.2f} s "
          f"({sum(len(str(e)) for e in simplified)} characters)")


if __name__ == "__main__":
    main()
