#!/usr/bin/env python3
"""Peer for bench/bench_sim.sh: the four-wheel car's sigma-process closed loop in plain Python.

The same loop as nhgen's generated simulator runs in its sigma phase, written the way a
Python user would write it (one pure-Python loop, the math module, no JIT):

  plant (l = 1):  x' = cos(theta) u1, y' = sin(theta) u1, theta' = tan(phi)/l u1, phi' = u2
  chained:        z = (x, tan(phi)/(l cos^3 theta), tan(theta), y)
  sigma law:      v1 = -k z1,  xi = (z2, z3/z1, z4/z1^2),  v2 = -K . xi
  inputs:         u1 = v1/cos(theta)
                  u2 = -(3/l) sin(theta) sin^2(phi)/cos^2(theta) v1 + l cos^3(theta) cos^2(phi) v2
  integration:    classical RK4 of step h, the input computed at the start of the step and
                  held over it (zero-order hold), as nhgen's `sim bench` / `sim run` do.

Only the sigma phase is run (start with |x| large enough that nhgen's supervisor enters the
sigma phase at once; no pre-phase, no hold latch, no domain or singularity monitoring).

usage: peer_car_closed_loop.py [--x0 X Y THETA PHI] [--steps N] [--dt H] [--k K]
                               [--K K1 K2 K3] [--repeat R] [--at STEP] [--numpy-batch B]
Prints one JSON object: steps/s of the pure-Python loop (hand-inlined, median of --repeat
timed runs: the fastest plain style, so the conservative peer), the state after --at steps
and after --steps steps; "generic": the same loop once in textbook style (law(), rhs(),
list arithmetic in a generic RK4 step), for information; with --numpy-batch B > 0 (and numpy
importable) also the same loop vectorised over B copies of the start (information only:
trajectory-steps/s of a batch, what a Python sweep would do).
"""
import argparse
import json
import math
import statistics
import sys
import time

# K of nhgen's generated controller for examples/four_wheel_car.yaml (mode "sigma":
# v2 = -229*xi1_1/25 + 23128*xi1_2/625 - 38784*xi1_3/625); the bench passes the
# values it reads from `nhgen synthesize --json` instead.
K_DEFAULT = (229 / 25, -23128 / 625, 38784 / 625)
L = 1.0


def simulate(x0, steps, h, k, K, at):
    """Pure-Python RK4 with held input; returns (state after `at` steps, final state)."""
    sin, cos, tan = math.sin, math.cos, math.tan
    K1, K2, K3 = K
    x, y, th, ph = x0
    h2, h6 = 0.5 * h, h / 6.0
    mid = None
    for n in range(steps):
        if n == at:
            mid = [x, y, th, ph]
        # --- the law at the start of the step ---
        ct, st, cp, sp_ = cos(th), sin(th), cos(ph), sin(ph)
        ct2 = ct * ct
        ct3 = ct2 * ct
        z1, z2, z3, z4 = x, sp_ / (L * ct3 * cp), st / ct, y
        v1 = -k * z1
        v2 = -(K1 * z2 + K2 * z3 / z1 + K3 * z4 / (z1 * z1))
        u1 = v1 / ct
        u2 = -(3.0 / L) * st * sp_ * sp_ / ct2 * v1 + L * ct3 * cp * cp * v2
        # --- RK4, u held ---
        a = u1 / L
        k1x, k1y, k1t = cos(th) * u1, sin(th) * u1, tan(ph) * a
        k1p = u2
        t_, p_ = th + h2 * k1t, ph + h2 * k1p
        k2x, k2y, k2t = cos(t_) * u1, sin(t_) * u1, tan(p_) * a
        t_, p_ = th + h2 * k2t, ph + h2 * k1p
        k3x, k3y, k3t = cos(t_) * u1, sin(t_) * u1, tan(p_) * a
        t_, p_ = th + h * k3t, ph + h * k1p
        k4x, k4y, k4t = cos(t_) * u1, sin(t_) * u1, tan(p_) * a
        x += h6 * (k1x + 2.0 * (k2x + k3x) + k4x)
        y += h6 * (k1y + 2.0 * (k2y + k3y) + k4y)
        th += h6 * (k1t + 2.0 * (k2t + k3t) + k4t)
        ph += h * u2  # phi' = u2 is constant over the step: RK4 is exact
    if mid is None:
        mid = [x, y, th, ph]
    return mid, [x, y, th, ph]


def law(s, k, K):
    """u = u(x) of the sigma phase (generic style)."""
    x, y, th, ph = s
    ct, st, cp, sp_ = math.cos(th), math.sin(th), math.cos(ph), math.sin(ph)
    z = [x, sp_ / (L * ct ** 3 * cp), st / ct, y]
    xi = [z[1], z[2] / z[0], z[3] / z[0] ** 2]
    v1 = -k * z[0]
    v2 = -sum(Ki * xii for Ki, xii in zip(K, xi))
    return [v1 / ct, -(3.0 / L) * st * sp_ ** 2 / ct ** 2 * v1 + L * ct ** 3 * cp ** 2 * v2]


def rhs(s, u):
    x, y, th, ph = s
    return [math.cos(th) * u[0], math.sin(th) * u[0], math.tan(ph) / L * u[0], u[1]]


def simulate_generic(x0, steps, h, k, K):
    """Textbook style: a law(), an rhs(), list arithmetic in a generic RK4 step."""
    s = list(x0)
    for _ in range(steps):
        u = law(s, k, K)
        k1 = rhs(s, u)
        k2 = rhs([a + 0.5 * h * b for a, b in zip(s, k1)], u)
        k3 = rhs([a + 0.5 * h * b for a, b in zip(s, k2)], u)
        k4 = rhs([a + h * b for a, b in zip(s, k3)], u)
        s = [a + h / 6.0 * (b + 2.0 * c + 2.0 * d + e) for a, b, c, d, e in zip(s, k1, k2, k3, k4)]
    return s


def simulate_numpy(np, x0, batch, steps, h, k, K):
    """The same loop on arrays of `batch` copies of x0 (seconds, final state of copy 0)."""
    K1, K2, K3 = K
    x, y, th, ph = (np.full(batch, float(v)) for v in x0)
    h2, h6 = 0.5 * h, h / 6.0
    t0 = time.perf_counter()
    for _ in range(steps):
        ct, st, cp, sp_ = np.cos(th), np.sin(th), np.cos(ph), np.sin(ph)
        ct2 = ct * ct
        ct3 = ct2 * ct
        z2, z3 = sp_ / (L * ct3 * cp), st / ct
        v1 = -k * x
        v2 = -(K1 * z2 + K2 * z3 / x + K3 * y / (x * x))
        u1 = v1 / ct
        u2 = -(3.0 / L) * st * sp_ * sp_ / ct2 * v1 + L * ct3 * cp * cp * v2
        a = u1 / L
        k1x, k1y, k1t = np.cos(th) * u1, np.sin(th) * u1, np.tan(ph) * a
        t_, p_ = th + h2 * k1t, ph + h2 * u2
        k2x, k2y, k2t = np.cos(t_) * u1, np.sin(t_) * u1, np.tan(p_) * a
        t_ = th + h2 * k2t
        k3x, k3y, k3t = np.cos(t_) * u1, np.sin(t_) * u1, np.tan(p_) * a
        t_, p_ = th + h * k3t, ph + h * u2
        k4x, k4y, k4t = np.cos(t_) * u1, np.sin(t_) * u1, np.tan(p_) * a
        x = x + h6 * (k1x + 2.0 * (k2x + k3x) + k4x)
        y = y + h6 * (k1y + 2.0 * (k2y + k3y) + k4y)
        th = th + h6 * (k1t + 2.0 * (k2t + k3t) + k4t)
        ph = ph + h * u2
    return time.perf_counter() - t0, [float(x[0]), float(y[0]), float(th[0]), float(ph[0])]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--x0", nargs=4, type=float, default=[2.5, -1.0, 0.3, -0.2],
                    metavar=("X", "Y", "THETA", "PHI"))
    ap.add_argument("--steps", type=int, default=20000)
    ap.add_argument("--dt", type=float, default=1e-3)
    ap.add_argument("--k", type=float, default=1.0)
    ap.add_argument("--K", nargs=3, type=float, default=list(K_DEFAULT), metavar=("K1", "K2", "K3"))
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--at", type=int, default=10000, help="also report the state after this many steps")
    ap.add_argument("--numpy-batch", type=int, default=0)
    a = ap.parse_args()
    if a.steps < 1 or a.repeat < 1 or a.dt <= 0:
        ap.error("--steps and --repeat must be >= 1, --dt > 0")
    if abs(a.x0[0]) < 1e-12:
        ap.error("the sigma phase needs x0[0] != 0")

    times = []
    for _ in range(a.repeat):
        t0 = time.perf_counter()
        mid, end = simulate(a.x0, a.steps, a.dt, a.k, a.K, a.at)
        times.append(time.perf_counter() - t0)
    secs = statistics.median(times)
    out = {
        "peer": "pure Python (math module)",
        "python": sys.version.split()[0],
        "x0": a.x0, "dt": a.dt, "steps": a.steps, "k": a.k, "K": a.K,
        "seconds": secs, "seconds_all": times,
        "steps_per_s": a.steps / secs,
        "at": min(a.at, a.steps), "state_at": mid, "final_state": end,
        "final_norm": math.sqrt(sum(v * v for v in end)),
    }
    t0 = time.perf_counter()
    gen_end = simulate_generic(a.x0, a.steps, a.dt, a.k, a.K)
    g = time.perf_counter() - t0
    out["generic"] = {"seconds": g, "steps_per_s": a.steps / g, "final_state": gen_end}
    if a.numpy_batch > 0:
        try:
            import numpy as np
        except ImportError:
            out["numpy"] = None
        else:
            s, st0 = simulate_numpy(np, a.x0, a.numpy_batch, a.steps, a.dt, a.k, a.K)
            out["numpy"] = {"version": np.__version__, "batch": a.numpy_batch, "seconds": s,
                            "trajectory_steps_per_s": a.numpy_batch * a.steps / s,
                            "final_state_copy0": st0}
    print(json.dumps(out))


if __name__ == "__main__":
    main()
