"""Package.InstallAndConsume, step 4: the generated Python module of the car.

- simulate(x0) gives the trajectory of `nhgen run` (its run_0.csv, same
  runtime code): states and inputs within 1e-9 (relative to max(1, |value|),
  the CSV's 10 digits) at every sample;
- Plant.rhs and Transform.to_chained equal the car's equations written here by
  hand (x' = u1 cos(theta), y' = u1 sin(theta), theta' = u1 tan(phi) / l,
  phi' = u2; z = (x, tan(phi) / (l cos^3(theta)), tan(theta), y), l = 1);
- physical_inputs inverts chained_inputs;
- Controller.step from the start is simulate's first input;
- the C++ and C loops of the consumer end where simulate ends (1e-9).
"""
import argparse
import csv
import math
import subprocess
import sys

import numpy as np

import four_wheel_car as car

ap = argparse.ArgumentParser()
ap.add_argument("--nhgen", required=True)
ap.add_argument("--spec", required=True)
ap.add_argument("--out", required=True)
ap.add_argument("--loops", nargs="*", default=[])
a = ap.parse_args()


def fail(msg):
    print("FAIL:", msg, file=sys.stderr)
    sys.exit(1)


subprocess.run([a.nhgen, "run", a.spec, "--out", a.out, "--quiet"], check=True, stdout=subprocess.DEVNULL)
with open(a.out + "/run_0.csv") as f:
    rows = list(csv.reader(f))
head, data = rows[0], np.array([[float(v) for v in r] for r in rows[1:]])
col = {n: i for i, n in enumerate(head)}

x0 = np.array([1.0, -2.0, math.pi / 6, -math.pi / 4])
r = car.simulate(x0)
if r["x"].shape != (len(data), 4):
    fail(f"simulate gave {r['x'].shape} samples, nhgen run {len(data)}")
# the CSV keeps 10 significant digits (%.10g): errors relative to max(1, |value|)
def err(a, b):
    return np.max(np.abs(a - b) / np.maximum(1.0, np.abs(b)))
dt_err = err(r["t"], data[:, col["t"]])
x_err = max(err(r["x"][:, i], data[:, col[n]]) for i, n in enumerate(car.state_names))
u_err = max(err(r["u"][:-1, i], data[:-1, col[n]]) for i, n in enumerate(car.input_names))
print(f"simulate vs nhgen run: {len(data)} samples, max |dt| {dt_err:.2e}, |dx| {x_err:.2e}, |du| {u_err:.2e}")
if max(dt_err, x_err, u_err) > 1e-9:
    fail("simulate differs from nhgen run by more than 1e-9")
if not r["converged"]:
    fail("simulate did not converge")

rng = np.random.default_rng(7)
for _ in range(20):
    x = rng.uniform([-2, -2, -1.2, -1.2], [2, 2, 1.2, 1.2])
    u = rng.uniform(-3, 3, 2)
    th, ph = x[2], x[3]
    want = [u[0] * math.cos(th), u[0] * math.sin(th), u[0] * math.tan(ph), u[1]]
    if np.max(np.abs(car.Plant.rhs(0.0, x, u) - want)) > 1e-12:
        fail(f"Plant.rhs at {x}")
    z = [x[0], math.tan(ph) / math.cos(th) ** 3, math.tan(th), x[1]]
    if np.max(np.abs(car.Transform.to_chained(x) - z)) > 1e-9 * (1 + np.max(np.abs(z))):
        fail(f"Transform.to_chained at {x}")
    back = car.Transform.physical_inputs(x, car.Transform.chained_inputs(x, u))
    if np.max(np.abs(back - u)) > 1e-9:
        fail(f"physical_inputs does not invert chained_inputs at {x}")

c = car.Controller()
c.reset(x0)
if np.max(np.abs(c.step(0.0, x0) - r["u"][0])) > 0:
    fail("Controller.step differs from simulate's first input")
try:
    c.step(0.0, np.zeros(3))
    fail("a state of the wrong length was accepted")
except ValueError:
    pass

for path in a.loops:
    line = open(path).read().split("\n")[0]
    xf = np.array([float(v) for v in line.split("=")[1].split()])
    err = np.max(np.abs(xf - r["x"][-1]))
    print(f"{path.split('/')[-1]}: x(t_final) within {err:.2e} of simulate's")
    if err > 1e-9:
        fail(f"the consumer loop {path} ends {err} away from simulate")
print("python: simulate, Plant, Transform and Controller as expected")
