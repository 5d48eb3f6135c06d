"""Member internal loads in a run (issue 14): a nearly rigid boom turned by its hub.

The hub with two booms (data/models/hub-two-booms.yaml) slews 45 degrees about z0 with the hub
torque, the booms made 1e4 times stiffer in bending, full-order first-order equations (no modal
truncation of the static deflection), run to 12 s (the maneuver ends at 10.85 s). A rigid boom along y0 from the root at y = 0.6 m to its
tip mass at 6.6 m, turning about z0 through O with the angular acceleration alpha(t) and rate
w(t) of the maneuver, carries at a cut at y_c (closed forms, rho = 0.814 kg/m, m_tip = 5 kg):
  bending moment about z0:  -alpha * integral_{y_c}^{6.6} (y - y_c) y dm
                            root (y_c = 0.6): -265.4 alpha [N m], mid-span (3.6): -119.5 alpha
  axial force (tension):    w^2 * integral_{y_c}^{6.6} y dm, root: 50.58 w^2 [N]
(the member's local y is z0 here, so the moment about z0 is moment_y; the sign is that of the
loads the part beyond the cut exerts on the root side, docs/results.md).
Tolerances: the stiffened boom still vibrates: the kink of the torque at the switch (its slope
jumps by 2 x actuator_rate x the moment) excites the first in-plane mode (omega_1 about 380
rad/s) with an amplitude of 2 x 5 / 380 = 2.7 % of the quasi-static moment: bound 3 %. The
axial force sees that vibration only through the foreshortening, second order: 1e-3 (measured
9e-5; the moments: 1.4 % at the root, 1.7 % at mid-span).
"""
import csv
import os
import subprocess
import sys

from cli_check import finish

sim, config, work = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(work, exist_ok=True)
out = os.path.join(work, "stiff")
r = subprocess.run([sim, config, "--set", "model.sections.boom.EI=6.09e7", "--set", "simulation.equations=first_order",
                    "--set", "actuation.schemes=[{name: hub_torque, type: reference_body}]", "--set", "output=null",
                    "--set", "output.loads=[{name: root, member: boom_a, at: 0}, {name: mid, member: boom_a, at: 0.5}]",
                    "--set", "simulation.duration=12", "-o", out, "--quiet"],
                   capture_output=True, text=True)
problems = []
if r.returncode:
    problems.append(f"run failed: {r.stderr}")
    sys.exit(finish(problems, work))
rows = list(csv.DictReader(open(os.path.join(out, "history.csv"))))
expected = {  # column prefix: (closed form of (alpha, w), tolerance relative to its peak)
    "root moment_y": (lambda a, w: -265.4 * a, 0.03),
    "mid moment_y": (lambda a, w: -119.5 * a, 0.03),
    "root axial": (lambda a, w: 50.58 * w * w, 1e-3),
}
for prefix, (form, tol) in expected.items():
    col = next(c for c in rows[0] if c.startswith(prefix + " "))
    err = peak = 0.0
    for row in rows:
        e = form(float(row["accel_ref [rad/s^2]"]), float(row["rate_ref [rad/s]"]))
        err = max(err, abs(float(row[col]) - e))
        peak = max(peak, abs(e))
    if not peak > 0 or err > tol * peak:
        problems.append(f"{col}: largest difference from the rigid boom {err:.4g} of a peak {peak:.4g} (allowed {tol})")
sys.exit(finish(problems, work))
