#!/usr/bin/env python3
"""Runs that never lose a result, and the words of the report (issue 14):

  - a picture that cannot be drawn after a successful integration (PLplot without a temporary
    directory: TMPDIR naming none) is a warning: exit 0, every other result written, the
    warning on stderr, in summary.json `warnings` and in a sweep's sweep.csv;
  - the case that failed whole runs before: a scheme whose energy stays below 1e-8 of the
    other's peak (the translation's distributed actuation: round-off) is left out of the log
    panel, and plot-energy.png is drawn;
  - `--set KEY=null` removes a section (`output=null`: no pictures), and a key that is not
    there is an input error;
  - the traps warn: simulation.duration before the end of the maneuver, a table that ends
    before the run with `after` not said;
  - neutral names: `type: shuttle` and `shuttle_actuators` are read as `reference_body` and
    `body_actuators`; the console report prints the paper's columns only with a reference
    file, the joint only where there is one and "cable apart" only with a cable.

usage: check_robust.py SCOLE_SIM CONFIGS_DIR CLI_DATA_DIR WORK
"""
import csv
import os
import shutil
import subprocess
import sys

from cli_check import finish, summary


def run(args, env=None, rc=0):
    full = dict(os.environ, **(env or {}))
    p = subprocess.run(args, capture_output=True, text=True, timeout=600, env=full)
    if p.returncode != rc:
        sys.exit(f"{' '.join(args)}: exit {p.returncode}, expected {rc}\n{p.stdout}\n{p.stderr}")
    return p


def check_picture_failure(sim, configs, work, problems):
    out = os.path.join(work, "no-tmp")
    p = run([sim, os.path.join(configs, "scole-roll30-actuators.yaml"), "-q", "-o", out,
             "--set", "output.paraview=false"],
            env={"TMPDIR": os.path.join(work, "no-such-directory")})
    files = set(os.listdir(out))
    for name in ("summary.json", "history.csv", "force-distribution.csv", "timelapse-shuttle.png",
                 "frame-distributed-0.png", "plot-force-distribution.png"):
        if name not in files:
            problems.append(f"picture failure: {name} missing from {sorted(files)}")
    if any(f.startswith("plot-") and f != "plot-force-distribution.png" for f in files):
        problems.append(f"picture failure: a PLplot figure was written without a temporary directory: {sorted(files)}")
    warnings = summary(out).get("warnings", [])
    for plot in ("plot-maneuver.png", "plot-energy.png", "plot-modal-forces.png"):
        if not any(w.startswith(plot + " not written: ") for w in warnings):
            problems.append(f"picture failure: no warning for {plot}: {warnings}")
    if "scole-sim: warning: plot-energy.png not written: " not in p.stderr:
        problems.append(f"picture failure: no warning on stderr (with --quiet):\n{p.stderr}")
    if "error" in p.stderr:
        problems.append(f"picture failure labelled an error:\n{p.stderr}")
    if "error.json" in files:
        problems.append("picture failure: error.json written")


def check_log_panel(sim, configs, work, problems):
    out = os.path.join(work, "translate")
    p = run([sim, os.path.join(configs, "scole-translate.yaml"), "-q", "-o", out, "--set", "output.plots=true"])
    s = summary(out)
    if not s["energy"]["peak"]["distributed"] < 1e-8 * s["energy"]["peak"]["shuttle"]:
        problems.append(f"log panel: the case is not the one of the issue: {s['energy']['peak']}")
    if "plot-energy.png" not in os.listdir(out):
        problems.append("log panel: plot-energy.png not drawn")
    if s.get("warnings") or p.stderr:
        problems.append(f"log panel: warnings {s.get('warnings')}, stderr {p.stderr!r}")


def check_set_null(sim, configs, work, problems):
    actuators = os.path.join(configs, "scole-roll30-actuators.yaml")
    printed = run([sim, actuators, "--set", "output=null", "--print-config"]).stdout
    if "\noutput:" in printed or "timelapse" in printed:
        problems.append("--set output=null: the printed scenario still has an output section")
    out = os.path.join(work, "no-pictures")
    run([sim, actuators, "-q", "-o", out, "--set", "output=null", "--set", "simulation.duration=3"])
    pictures = [f for f in os.listdir(out) if f.endswith((".png", ".pvd", ".vtp"))]
    if pictures:
        problems.append(f"--set output=null drew {pictures[:3]} ...")
    p = run([sim, actuators, "--set", "outptu=null", "--print-config"], rc=1)
    if "key 'outptu': nothing to remove: 'outptu' is not in the scenario" not in p.stderr:
        problems.append(f"--set outptu=null: {p.stderr}")
    p = run([sim, os.path.join(configs, "scole-roll30-table.yaml"), "--set", "maneuver.table[1]=null", "--print-config"],
            rc=1)
    if "a list element cannot be removed" not in p.stderr:
        problems.append(f"--set maneuver.table[1]=null: {p.stderr}")


def check_traps(sim, configs, work, problems):
    out = os.path.join(work, "short")
    p = run([sim, os.path.join(configs, "scole-roll30.yaml"), "-q", "-o", out, "--set", "simulation.duration=1"])
    w = summary(out).get("warnings", [])
    if not any(x.startswith("simulation.duration = 1 s ends before the maneuver does") for x in w):
        problems.append(f"short run: warnings {w}")
    if "scole-sim: warning: simulation.duration = 1 s" not in p.stderr:
        problems.append(f"short run: stderr {p.stderr!r}")
    table = os.path.join(configs, "scole-roll30-table.yaml")
    out = os.path.join(work, "table")
    p = run([sim, table, "-q", "-o", out, "--set", "maneuver.after=null"])
    w = summary(out).get("warnings", [])
    if not any("scole-roll30-table.yaml:" in x and "maneuver.table: its last row is at 4 s, before "
               "simulation.duration = 6 s" in x for x in w):
        problems.append(f"table trap: warnings {w}")
    if "scole-sim: warning: " not in p.stderr:
        problems.append(f"table trap: stderr {p.stderr!r}")
    out = os.path.join(work, "table-said")  # the bundled file says `after: rest`: no warning
    p = run([sim, table, "-q", "-o", out])
    if summary(out).get("warnings") or p.stderr:
        problems.append(f"table with after: rest: warnings {summary(out).get('warnings')}, stderr {p.stderr!r}")


def check_names(sim, configs, data, problems):
    actuators = os.path.join(configs, "scole-roll30-actuators.yaml")
    printed = run([sim, actuators, "--print-config", "--set", "actuation.schemes[0].type=shuttle",
                   "--set", "actuation.schemes[1].shuttle_actuators=true",
                   "--set", "actuation.schemes[1].body_actuators=null"]).stdout
    if "{name: shuttle, type: reference_body}" not in printed and "type: reference_body" not in printed:
        problems.append("type: shuttle is not printed as reference_body")
    if "body_actuators: true" not in printed or "shuttle_actuators" in printed:
        problems.append("shuttle_actuators is not printed as body_actuators")
    bare = run([sim, os.path.join(data, "minimal-si-space.yaml")]).stdout
    for word in ("paper", "diff", "I_B", "cable apart"):
        if word in bare:
            problems.append(f"the report of a model without reference or cable says '{word}':\n{bare}")
    lab = run([sim, os.path.join(configs, "scole-lab.yaml")]).stdout
    for word in ("paper", "I_B xx", "cable apart"):
        if word not in lab:
            problems.append(f"the laboratory report with the paper's reference lacks '{word}'")


def check_sweep_warnings(sim, work, problems):
    sweep = os.path.join(work, "pictures.yaml")
    with open(sweep, "w", encoding="utf-8") as f:
        f.write(f"base: {os.path.join(os.path.dirname(os.path.abspath(__file__)), 'data', 'minimal-si-slew.yaml')}\n"
                "parameters:\n  - key: maneuver.angle_deg\n    values: [10, 20]\n"
                "report: [energy.final]\n")
    out = os.path.join(work, "sweep")
    p = run([sim, "sweep", sweep, "-j", "2", "-q", "-o", out], env={"TMPDIR": os.path.join(work, "none")})
    with open(os.path.join(out, "sweep.csv"), encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    if [r["status"] for r in rows] != ["ok", "ok"]:
        problems.append(f"sweep with a picture failure: statuses {[r['status'] for r in rows]}")
    if not all("plot-maneuver.png not written" in r.get("warnings", "") for r in rows):
        problems.append(f"sweep.csv warnings column: {[r.get('warnings') for r in rows]}")
    if "scole-sim: warning: case-0000: plot-maneuver.png not written" not in p.stderr:
        problems.append(f"sweep: no per-case warning on stderr: {p.stderr!r}")


def main(argv):
    sim, configs, data, work = argv[1:5]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    problems = []
    check_picture_failure(sim, configs, work, problems)
    check_log_panel(sim, configs, work, problems)
    check_set_null(sim, configs, work, problems)
    check_traps(sim, configs, work, problems)
    check_names(sim, configs, data, problems)
    check_sweep_warnings(sim, work, problems)
    return finish(problems, work)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
