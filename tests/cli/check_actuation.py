#!/usr/bin/env python3
"""The paper's qualitative results on actuation (Sec. VIII, Figs. 5-6), from scole-sim runs.

usage: check_actuation.py SCOLE_SIM CONFIG_DIR WORK_DIR

- 30-degree roll (scole-roll30-actuators.yaml): final vibration energy
  distributed < ten actuators < shuttle only, and the peak energies in the same order; Eq. 60
  (distributed) below the former law (--set ...type=distributed_tangential), final and peak
  (its axial density balances the part of the centrifugal load that has a moment about B); the
  boresight's error after the maneuver (summary.json pointing) in the same order.
- The same roll with the nonlinear equations (20 clamped modes as admissible functions, the
  schemes' forces applied open loop along the planned reference): the final energy of each
  scheme equals the quasi-modal one to max(theta^2, 1e-4) relative, theta the largest elastic
  rotation of that run (the size of the terms the first-order equations drop; the floor is the
  difference between the two 20-vector bases, clamped and pre-maneuver modes).
- Translation (scole-translate.yaml): the distributed force m(p) a_0(t) of Eq. 61 excites no
  flexible mode: its energy is round-off (below 1e-12 of the shuttle-only run's peak; the
  quasi-modal state is ~1e-16 of the forcing, squared in the energy).
"""
import json
import os
import shutil
import subprocess
import sys


def run(sim, config, out, extra=()):
    shutil.rmtree(out, ignore_errors=True)
    subprocess.run([sim, config, "-o", out, "--quiet", *extra], check=True)
    with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
        return json.load(f)


def main(argv):
    sim, configs, work = argv[1:]
    problems = []
    roll = run(sim, os.path.join(configs, "scole-roll30-actuators.yaml"), os.path.join(work, "roll30"))
    for kind in ("final", "peak"):
        e = roll["energy"][kind]
        print("30-deg roll, %s energy: shuttle %.4g, ten actuators %.4g, distributed %.4g"
              % (kind, e["shuttle"], e["ten_actuators"], e["distributed"]))
        if not e["distributed"] < e["ten_actuators"] < e["shuttle"]:
            problems.append("30-deg roll: %s energies not ordered distributed < ten_actuators < shuttle: %r" % (kind, e))
    # The boresight (the antenna's normal at its centre H) after the maneuver, ordered as the
    # energies: what the schemes leave shows in the pointing too (docs/results.md, pointing).
    b = {k: v["peak_after_maneuver"] for k, v in roll["pointing"]["boresight"].items()}
    print("30-deg roll, boresight error after the maneuver [rad]: shuttle %.4g, ten actuators %.4g, distributed %.4g"
          % (b["shuttle"], b["ten_actuators"], b["distributed"]))
    if not 0 < b["distributed"] < b["ten_actuators"] < b["shuttle"]:
        problems.append("30-deg roll: boresight errors after the maneuver not ordered: %r" % b)
    # The former law in place of Eq. 60 (no pictures): it leaves more.
    old = run(sim, os.path.join(configs, "scole-roll30-actuators.yaml"), os.path.join(work, "roll30-tangential"),
              ["--set", "actuation.schemes[2].type=distributed_tangential", "--set", "output={plots: false}"])
    for kind in ("final", "peak"):
        e60, eold = roll["energy"][kind]["distributed"], old["energy"][kind]["distributed"]
        print("30-deg roll, %s energy: Eq. 60 %.4g, former law %.4g" % (kind, e60, eold))
        if not e60 < eold:
            problems.append("30-deg roll: %s energy of Eq. 60 (%g) not below the tangential law's (%g)" % (kind, e60, eold))
    # Nonlinear against first order (quasi-modal), same maneuver and schemes, no pictures.
    with open(os.path.join(configs, "scole-roll30-actuators.yaml"), encoding="utf-8") as f:
        text = f.read()
    text = text.split("\noutput:")[0].replace("equations: quasi_modal", "equations: nonlinear")
    text = text.replace("model: ../models/", "model: " + os.path.join(os.path.abspath(configs), "..", "models") + "/")
    os.makedirs(work, exist_ok=True)
    nl_config = os.path.join(work, "roll30-nonlinear.yaml")
    with open(nl_config, "w", encoding="utf-8") as f:
        f.write(text)
    nl = run(sim, nl_config, os.path.join(work, "roll30-nonlinear"))
    for scheme, e_qm in roll["energy"]["final"].items():
        e_nl = nl["energy"]["final"][scheme]
        theta = nl["validity"]["by_scheme"][scheme]["max_rotation_rad"]
        tol = max(theta * theta, 1e-4)
        rel = abs(e_nl - e_qm) / e_qm
        print("30-deg roll, %s: final energy nonlinear %.6g, quasi-modal %.6g (relative %.1e, allowed %.1e)"
              % (scheme, e_nl, e_qm, rel, tol))
        if not rel <= tol:
            problems.append("30-deg roll, %s: nonlinear and first-order energies differ by %.2e > %.2e" % (scheme, rel, tol))
    # The bundled example draws what issue 6 names: a time-lapse per scheme, plots, a series.
    out = os.path.join(work, "roll30")
    for scheme in ("shuttle", "ten_actuators", "distributed"):
        for name in ("timelapse-%s.png" % scheme, "motion-%s.pvd" % scheme):
            if not os.path.isfile(os.path.join(out, name)):
                problems.append("30-deg roll: %s not written" % name)
    for name in ("plot-maneuver.png", "plot-energy.png", "plot-modal-forces.png", "plot-force-distribution.png"):
        if not os.path.isfile(os.path.join(out, name)):
            problems.append("30-deg roll: %s not written" % name)
    tr = run(sim, os.path.join(configs, "scole-translate.yaml"), os.path.join(work, "translate"))
    e = tr["energy"]["peak"]
    print("translation, peak energy: shuttle %.4g, distributed %.4g" % (e["shuttle"], e["distributed"]))
    if not (e["shuttle"] > 0 and e["distributed"] < 1e-12 * e["shuttle"]):
        problems.append("translation: distributed actuation excites the structure: %r" % e)
    for p in problems:
        print("FAIL: " + p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
