#!/usr/bin/env python3
"""The solver never steps over the maneuver, and run sizes are checked before the run (issue 15,
class 1): tested by physics, not by examples.

  - a free-space roll run 1e4 times longer than its maneuver with a coarse output step (20
    rows) leaves the same residual vibration (`residual.energy`, the free-free flexible energy,
    constant once the maneuver is over) as the short run with fine output, at the maneuver's
    end (the long run's history extrapolated back over the solver's own dissipation) and at
    the end within that dissipation's bound;
  - a maneuver far shorter than the output step (a 1-degree roll of 0.05 s, rows 1 s apart) is
    still integrated: the same residual vibration as with rows 1 ms apart, and not zero;
  - the laboratory's tabulated inputs (the shuttle moment of the nonlinear run, the linearised
    matrices of the first-order run) resolve the maneuver whatever the output step: one row
    at the end gives the vibration energy the fine run has there;
  - `--set simulation.duration=1e8` (1e10 rows) is refused before the run: exit 1, the limit,
    the key's line and what is allowed, no result written; so is a maneuver whose time scale
    would need more than 1e8 bounded steps (a table with rows 1e-9 s apart).

Tolerances: every run integrates with rtol 1e-8 (the bundled scenarios'). While the maneuver
acts both runs of a pair take steps of at most 0.1 of its time scale and stop at the same
breakpoints, so they differ only by the solver's local errors there, a few hundred steps of
at most rtol each: ~1e-6 of the state, 2e-6 of an energy. After it, the long run's free
response drifts by the local error per step times the steps (~1e6 steps at rtol 1e-8 in the
undamped quasi-modal oscillators: 2 % after 2.3e6 steps, below the bound 2 rtol per step).
The short-maneuver and laboratory pairs are held to 1e-3 relative (measured: 1e-5 and below),
far below the factor of 1 a skipped maneuver gives (zero energy) or the 15 % and 92 % the
laboratory's tabulations missed the maneuver by before (issue 15).

usage: check_step_bounds.py SCOLE_SIM CONFIGS_DIR WORK
"""
import csv
import math
import os
import subprocess
import sys

from cli_check import finish, start, summary


def run(sim, config, out, sets, rc=0):
    args = [sim, config, "-q", "-o", out]
    for s in sets:
        args += ["--set", s]
    p = subprocess.run(args, capture_output=True, text=True, timeout=900)
    if p.returncode != rc:
        sys.exit(f"{' '.join(args)}: exit {p.returncode}, expected {rc}\n{p.stdout}\n{p.stderr}")
    return p


def last_row(out, column):
    with open(os.path.join(out, "history.csv"), encoding="utf-8", newline="") as f:
        rows = list(csv.DictReader(f))
    return float(rows[-1]["time [s]"]), float(rows[-1][column])


def rel(a, b):
    return abs(a - b) / max(abs(a), abs(b), 1e-300)


def check_long_run(sim, configs, work, problems):
    config = os.path.join(configs, "scole-roll30.yaml")
    short = os.path.join(work, "roll30-short")
    run(sim, config, short, ["simulation.modes=8"])
    s = summary(short)
    t_f = s["maneuver"]["final_time"]
    e_short = s["residual"]["energy"]["shuttle"]
    duration = 1e4 * t_f
    long = os.path.join(work, "roll30-long")
    run(sim, config, long, ["simulation.modes=8", f"simulation.duration={duration!r}",
                            f"simulation.output_step={duration / 20!r}"])
    sl = summary(long)
    e_long, steps, rtol = sl["residual"]["energy"]["shuttle"], sl["simulation"]["steps"], 1e-8
    # The free response's numerical dissipation: the same small fraction per step, so ln E is
    # linear in t over the 20 rows after the maneuver; extrapolated back to t_f it is the
    # energy the maneuver left, which must be the short run's (within 1e-4: the forced stretch
    # differs by ~1e-6, the fit's curvature adds less).
    with open(os.path.join(long, "history.csv"), encoding="utf-8", newline="") as f:
        rows = list(csv.DictReader(f))
    column = next(k for k in rows[0] if k.startswith("free-free flexible energy"))
    pts = [(float(r["time [s]"]), math.log(float(r[column]))) for r in rows if float(r["time [s]"]) > t_f]
    n = len(pts)
    mt, ml = sum(t for t, _ in pts) / n, sum(v for _, v in pts) / n
    slope = sum((t - mt) * (v - ml) for t, v in pts) / sum((t - mt) ** 2 for t, _ in pts)
    e_at_tf = math.exp(ml + slope * (t_f - mt))
    if not (e_short > 0 and rel(e_short, e_at_tf) < 1e-4):
        problems.append(f"long run ({duration:.4g} s, 20 rows): residual energy at the maneuver's end {e_at_tf!r} "
                        f"(extrapolated), the short run's {e_short!r} (relative difference "
                        f"{rel(e_short, e_at_tf):.2e}, allowed 1e-4)")
    # And at the end the drift is within what the local error allows: at most rtol of the
    # state per step, 2 rtol of an energy, over the run's steps (measured: about half of it).
    if not rel(e_short, e_long) <= 2 * rtol * steps:
        problems.append(f"long run: residual energy at the end {e_long!r}, at the maneuver's end {e_short!r}: "
                        f"drift {rel(e_short, e_long):.2e} above 2 rtol x {steps} steps")


def check_short_pulse(sim, configs, work, problems):
    config = os.path.join(configs, "scole-roll30.yaml")
    pulse = ["simulation.modes=8", "maneuver.angle_deg=1", "maneuver.max_moment=20000",
             "maneuver.actuator_rate=200", "simulation.duration=3"]
    fine = os.path.join(work, "pulse-fine")
    run(sim, config, fine, pulse + ["simulation.output_step=0.001"])
    s = summary(fine)
    t_f = s["maneuver"]["final_time"]
    if not t_f < 0.1:
        problems.append(f"pulse: the maneuver lasts {t_f} s, meant to be far below the 1 s output step")
    coarse = os.path.join(work, "pulse-coarse")
    run(sim, config, coarse, pulse + ["simulation.output_step=1"])
    e_fine = s["residual"]["energy"]["shuttle"]
    e_coarse = summary(coarse)["residual"]["energy"]["shuttle"]
    if not (e_fine > 0 and rel(e_fine, e_coarse) < 1e-3):
        problems.append(f"pulse of {t_f:.3g} s, rows 1 s apart: residual energy {e_coarse!r}, with rows 1 ms apart "
                        f"{e_fine!r} (relative difference {rel(e_fine, e_coarse):.2e}, allowed 1e-3)")


def check_laboratory(sim, configs, work, problems):
    config = os.path.join(configs, "scole-lab-slew.yaml")
    for equations in ("nonlinear", "first_order"):
        base = [f"simulation.equations={equations}", "simulation.eigenvalues_at=null",
                "simulation.export_matrices_at=null", "simulation.eigen_count=null"]
        fine = os.path.join(work, f"lab-{equations}-fine")
        run(sim, config, fine, base)
        coarse = os.path.join(work, f"lab-{equations}-coarse")
        run(sim, config, coarse, base + ["simulation.output_step=5"])  # one row: the end, 5 s
        t1, e_fine = last_row(fine, "vibration energy [lb ft]")
        t2, e_coarse = last_row(coarse, "vibration energy [lb ft]")
        if t1 != t2 or not (e_fine > 0 and rel(e_fine, e_coarse) < 1e-3):
            problems.append(f"laboratory {equations}, one row at {t2} s: vibration energy {e_coarse!r}, the fine "
                            f"run's {e_fine!r} at {t1} s (relative difference {rel(e_fine, e_coarse):.2e}, allowed 1e-3)")


def check_refused(sim, configs, work, problems):
    out = os.path.join(work, "too-many-rows")
    p = run(sim, os.path.join(configs, "scole-roll30.yaml"), out, ["simulation.duration=1e8"], rc=1)
    for words in ("output rows", "at most 1e+07 rows", "output_step >= 10 s", "scole-roll30.yaml:"):
        if words not in p.stderr:
            problems.append(f"duration 1e8: '{words}' not in the message:\n{p.stderr}")
    files = sorted(os.listdir(out)) if os.path.isdir(out) else []
    # error.json and the manifest that lists it (docs/results.md, "manifest.json"): no table.
    if files != ["error.json", "manifest.json"]:
        problems.append(f"duration 1e8: the output directory holds {files}, expected error.json and manifest.json")
    # A table whose rows are 1e-9 s apart: 3e10 steps of 0.1 of that, refused before the run.
    out = os.path.join(work, "too-many-steps")
    p = run(sim, os.path.join(configs, "scole-roll30-table.yaml"), out,
            ["maneuver.table=[[0,0],[1e-9,0],[2,10],[3,30]]"], rc=1)
    for words in ("shortest time scale, 1e-09 s", "solver steps", "at most 1e+08 steps"):
        if words not in p.stderr:
            problems.append(f"table rows 1e-9 s apart: '{words}' not in the message:\n{p.stderr}")


def main():
    sim, configs, work = start(__doc__, 3)
    problems = []
    check_refused(sim, configs, work, problems)
    check_short_pulse(sim, configs, work, problems)
    check_laboratory(sim, configs, work, problems)
    check_long_run(sim, configs, work, problems)
    return finish(problems, work)


if __name__ == "__main__":
    sys.exit(main())
