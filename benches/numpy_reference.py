"""numpy's vectorised closed forms for the paper's models, timed beside Chainlab's
criterion benchmarks (see BENCHMARKS.md). Computes r_1M, v_1M and a_1M on the paper's
grid t = 1:0.001:30 (29,001 samples), as the paper's MATLAB script does for r_1M.

    pip install numpy && python3 benches/numpy_reference.py
"""
import timeit

import numpy as np


def rr_paper(t):
    # eq. (8) with phi2 = phi3 = 0.35 t, l2 = 0.4, l3 = 0.3, and its time derivatives
    l2, l3, w = 0.4, 0.3, 0.35
    p2, p3 = w * t, w * t
    c2, s2, c3, s3 = np.cos(p2), np.sin(p2), np.cos(p3), np.sin(p3)
    x = (c2 * c3 - s2 * s3) * l3 + c2 * c3 * l2 - s2 * s3 * l2
    y = (s2 * c3 + c2 * s3) * l3 + s2 * c3 * l2 + c2 * s3 * l2
    z = np.zeros_like(t)
    # M turns at 2w on a circle of radius l2 + l3
    vx, vy = -2 * w * y, 2 * w * x
    ax, ay = -4 * w * w * x, -4 * w * w * y
    return np.stack([x, y, z, vx, vy, z, ax, ay, z])


def rtt_paper(t):
    # eqs. (17)-(19) with phi12 = 0.35 t, xi23 = eta34 = 0.1 t, d4 = 0.5, b = 0.3
    d4, b, w, v = 0.5, 0.3, 0.35, 0.1
    phi, eta, xi = w * t, v * t, v * t
    c, s = np.cos(phi), np.sin(phi)
    rho = d4 + eta
    x, y, z = rho * c, rho * s, b + xi
    vx = v * c - rho * w * s
    vy = v * s + rho * w * c
    vz = np.full_like(t, v)
    ax = -v * w * s - (w * v) * s - w * w * rho * c
    ay = v * w * c + (w * v) * c - w * w * rho * s
    az = np.zeros_like(t)
    return np.stack([x, y, z, vx, vy, vz, ax, ay, az])


def main():
    t = np.arange(1, 30.0005, 0.001)
    assert t.size == 29_001
    for name, f in [("rr-paper", rr_paper), ("rtt-paper", rtt_paper)]:
        runs = timeit.repeat(lambda: f(t), number=20, repeat=7)
        print(f"numpy {name}/29001: best {min(runs) / 20 * 1e3:.3f} ms, median {sorted(runs)[3] / 20 * 1e3:.3f} ms")
    t = np.linspace(0.0, 29.99997, 1_000_000)
    for name, f in [("rr-paper", rr_paper), ("rtt-paper", rtt_paper)]:
        runs = timeit.repeat(lambda: f(t), number=3, repeat=5)
        print(f"numpy {name}/1000000: best {min(runs) / 3 * 1e3:.1f} ms")


if __name__ == "__main__":
    main()
