"""Overrides of model keys (--set model.KEY, sweeps over model keys; issue 14).

1. Scaling every stiffness of the minimal boom (EA, EI, GJ) by 4 through --set multiplies every
   flexible frequency by exactly 2 (K -> 4 K, M unchanged: omega ~ sqrt(K/M)); relative 1e-9,
   the eigensolver's accuracy on these well-separated modes, far below any physical change.
2. Doubling the element count through --set model.members[0].elements changes the frequencies
   (the override reaches the mesh) and converges: the change from 4 to 8 elements is larger
   than from 8 to 16.
3. A bad model value is an input error naming the override (exit 1).
4. A sweep over a section's EI and a member's element count (-j 2): one row per case, each
   case keeps model.yaml and a config.yaml naming it, and the case rerun alone from its own
   folder gives the same summary.
"""
import json
import math
import os
import subprocess
import sys

from cli_check import finish

sim, data, work = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(work, exist_ok=True)
space = os.path.abspath(os.path.join(data, "minimal-si-space.yaml"))
problems = []


def run(args, out=None):
    cmd = [sim] + args + (["-o", out, "--quiet"] if out else [])
    return subprocess.run(cmd, capture_output=True, text=True)


def flexible(out):
    f = json.load(open(os.path.join(out, "summary.json")))["modes"]["frequencies_hz"]
    return [x for x in f if x > 1e-3]


base = os.path.join(work, "base")
stiff = os.path.join(work, "stiff")
r0 = run([space], base)
r1 = run([space, "--set", "model.sections.tube.EA=2.8e8", "--set", "model.sections.tube.EI=4.0e4",
          "--set", "model.sections.tube.GJ=3.2e4"], stiff)
if r0.returncode or r1.returncode:
    problems.append(f"runs failed: {r0.stderr} {r1.stderr}")
else:
    f0, f1 = flexible(base), flexible(stiff)
    for a, b in zip(f0, f1):
        if abs(b / (2 * a) - 1) > 1e-9:
            problems.append(f"stiffness x4: frequency {a} -> {b}, expected {2 * a}")
    if not os.path.exists(os.path.join(stiff, "model.yaml")):
        problems.append("a run with model overrides keeps no model.yaml")

first = []
for n in (4, 8, 16):
    out = os.path.join(work, f"el{n}")
    r = run([space, "--set", f"model.members[0].elements={n}"], out)
    if r.returncode:
        problems.append(f"elements={n}: {r.stderr}")
    else:
        first.append(flexible(out)[2])  # the first axial/torsion-free pair is modes 0-1; take the 2nd pair
if len(first) == 3 and not abs(first[0] - first[1]) > abs(first[1] - first[2]) > 0:
    problems.append(f"element count override does not converge: {first}")

bad = run([space, "--set", "model.sections.tube.EI=-1", "--print-config"])
if bad.returncode != 1 or "--set model.sections.tube.EI=-1" not in bad.stderr:
    problems.append(f"bad model override: exit {bad.returncode}, {bad.stderr!r}")

sweep = os.path.join(work, "sweep.yaml")
with open(sweep, "w") as f:
    f.write(f"""base: {space}
parameters:
  - key: model.sections.tube.EI
    values: [5.0e3, 1.0e4]
  - key: model.members[0].elements
    values: [2, 6]
report: ["modes.frequencies_hz[6]"]
""")
sw = os.path.join(work, "sweep")
r = run(["sweep", sweep, "-j", "2"], sw)
rows = open(os.path.join(sw, "sweep.csv")).read().splitlines() if r.returncode == 0 else []
if r.returncode or len(rows) != 5:
    problems.append(f"sweep: exit {r.returncode}, {len(rows)} lines, {r.stderr}")
else:
    values = [float(row.split(",")[4]) for row in rows[1:]]
    if len(set(values)) != 4:
        problems.append(f"sweep cases do not differ: {values}")
    case = os.path.join(sw, "case-0003")
    config = open(os.path.join(case, "config.yaml")).read()
    if "model: model.yaml" not in config or not os.path.exists(os.path.join(case, "model.yaml")):
        problems.append("a sweep case does not keep its resolved model")
    again = os.path.join(work, "again")
    r = run([os.path.join(case, "config.yaml")], again)
    a = json.load(open(os.path.join(case, "summary.json")))["modes"]["frequencies_hz"]
    b = json.load(open(os.path.join(again, "summary.json")))["modes"]["frequencies_hz"] if r.returncode == 0 else []
    if a != b:
        problems.append(f"the case rerun alone differs: {a[6:8]} vs {b[6:8]} {r.stderr}")

sys.exit(finish(problems, work))
