#!/usr/bin/env python3
"""A sweep: the table is complete (one row per case, the statuses expected), each case
directory holds its config.yaml and either its results or error.json, each case's results
equal a standalone run of its config.yaml (byte for byte: the shared model cache), --resume runs no
finished case again (summary.json's mtime unchanged) but re-runs a case whose config changed,
a second run gives the same table (seeded draws), and a re-run that fails keeps the finished
results (issue 14). With --mpi, the same sweep under
mpiexec with two ranks gives the same table as -j 2 (timings excluded).

usage: check_sweep.py SCOLE_SIM WORK SWEEP STATUSES [--mpi MPIEXEC ARG ...]
  STATUSES: comma-separated expected status per case (ok,ok,input_error)
"""
import csv
import io
import json
import os
import shutil
import subprocess
import sys

from cli_check import finish

TIMING = "wall_time [s]"


def run(args):
    p = subprocess.run(args, capture_output=True, text=True, timeout=600)
    if p.returncode != 0:
        sys.exit(f"{' '.join(args)}: exit {p.returncode}\n{p.stdout}\n{p.stderr}")
    return p


def table(out):
    with open(os.path.join(out, "sweep.csv"), encoding="utf-8") as f:
        return list(csv.DictReader(f))


def without_timing(rows):
    return [{k: v for k, v in r.items() if k != TIMING} for r in rows]


def mtimes(out, rows):
    return {r["case"]: os.stat(os.path.join(out, r["case"], "summary.json")).st_mtime_ns
            for r in rows if r["status"] == "ok"}


def check_case_dirs(out, rows, problems):
    for r in rows:
        files = sorted(os.listdir(os.path.join(out, r["case"])))
        want = ["config.yaml", "history.csv", "manifest.json", "summary.json"] if r["status"] == "ok" \
            else ["config.yaml", "error.json", "manifest.json"]
        if r["status"] == "ok" and "force-distribution.csv" in files:  # a free-space rotation (Fig. 7)
            want = sorted(want + ["force-distribution.csv"])
        if files != want:
            problems.append(f"{r['case']} ({r['status']}) holds {files}, expected {want}")
    hidden = [f for f in os.listdir(out) if f.startswith(".")]
    if hidden:
        problems.append(f"temporary files left in {out}: {hidden}")


def comparable_summary(path):
    """summary.json without what legitimately differs between two runs of one scenario."""
    with open(path, encoding="utf-8") as f:
        j = json.load(f)
    j.pop("scenario", None)
    for k in ("wall_time_s", "setup_time_s", "integration_time_s"):
        j.get("simulation", {}).pop(k, None)
    return j


def check_standalone(sim, work, out, rows, problems):
    """Each case equals a standalone run of its config.yaml, byte for byte: the sweep's
    workers share what they build from the model (sim/build_cache.hpp), which must not
    change a single digit."""
    for r in rows:
        if r["status"] != "ok":
            continue
        case = os.path.join(out, r["case"])
        alone = os.path.join(work, "standalone", r["case"])
        run([sim, os.path.join(case, "config.yaml"), "-q", "-o", alone])
        for name in sorted(os.listdir(case)):
            if name.endswith(".csv"):
                with open(os.path.join(case, name), "rb") as f1, open(os.path.join(alone, name), "rb") as f2:
                    if f1.read() != f2.read():
                        problems.append(f"{r['case']}/{name} differs from a standalone run of its config.yaml")
        if comparable_summary(os.path.join(case, "summary.json")) != comparable_summary(os.path.join(alone, "summary.json")):
            problems.append(f"{r['case']}/summary.json differs from a standalone run of its config.yaml")


def main(argv):
    sim, work, sweep, statuses = argv[1:5]
    mpi = argv[6:] if len(argv) > 5 and argv[5] == "--mpi" else None
    expected = statuses.split(",")
    shutil.rmtree(work, ignore_errors=True)
    a = os.path.join(work, "j2")
    run([sim, "sweep", sweep, "-j", "2", "-q", "-o", a])
    rows = table(a)
    problems = []
    if [r["status"] for r in rows] != expected:
        problems.append(f"statuses {[r['status'] for r in rows]}, expected {expected}")
    if [r["case"] for r in rows] != [f"case-{i:04d}" for i in range(len(expected))]:
        problems.append(f"case ids {[r['case'] for r in rows]}")
    for r in rows:
        if r["status"] != "ok" and not r["message"]:
            problems.append(f"{r['case']} failed without a message")
    check_case_dirs(a, rows, problems)
    check_standalone(sim, work, a, rows, problems)

    if mpi:
        b = os.path.join(work, "mpi")
        run([*mpi, sim, "sweep", sweep, "-q", "-o", b])
        if without_timing(table(b)) != without_timing(rows):
            problems.append(f"the MPI table differs from the -j 2 one:\n{table(b)}\n{rows}")
        check_case_dirs(b, table(b), problems)
    else:
        before = mtimes(a, rows)
        run([sim, "sweep", sweep, "--resume", "-q", "-o", a])
        if mtimes(a, rows) != before:
            problems.append("--resume ran a finished case again (summary.json rewritten)")
        resumed = table(a)
        if without_timing(resumed) != without_timing(rows):
            problems.append("the resumed table differs")
        if any(r[TIMING] for r in resumed if r["status"] == "ok"):
            problems.append("a resumed case has a run time (it was run again?)")
        # A case whose config changed is not finished: it runs again.
        first_ok = next(r["case"] for r in rows if r["status"] == "ok")
        with open(os.path.join(a, first_ok, "config.yaml"), "a", encoding="utf-8") as f:
            f.write("# edited\n")
        run([sim, "sweep", sweep, "--resume", "-q", "-o", a])
        after = mtimes(a, rows)
        if after[first_ok] == before[first_ok] or any(after[c] != before[c] for c in before if c != first_ok):
            problems.append(f"--resume after editing {first_ok}/config.yaml: only that case should run again")
        # The case's config.yaml is a complete scenario: it prints back to itself.
        cfg = os.path.join(a, first_ok, "config.yaml")
        printed = run([sim, cfg, "--print-config"]).stdout
        with open(cfg, encoding="utf-8") as f:
            if f.read().split("\n", 1)[1] != printed.split("\n", 1)[1]:
                problems.append(f"{cfg} does not print back to itself")
        # Seeded: a fresh run gives the same table.
        c = os.path.join(work, "again")
        run([sim, "sweep", sweep, "-q", "-o", c])
        if without_timing(table(c)) != without_timing(rows):
            problems.append("a second run of the sweep gives another table")
        check_failure_keeps_results(sim, sweep, c, rows, problems)
    return finish(problems, work)


def check_failure_keeps_results(sim, sweep, out, rows, problems):
    """Issue 14: the sweep run again into the same DIR with an override that breaks every case
    (a misspelt key) fails every case, but replaces no finished result with error.json: each
    case directory is as it was, and the row names the directory and the first difference."""
    before = mtimes(out, rows)
    run([sim, "sweep", sweep, "-q", "-o", out, "--set", "simulation.output_stp=0.05"])
    failed = table(out)
    if any(r["status"] != "input_error" for r in failed):
        problems.append(f"a bad --set: statuses {[r['status'] for r in failed]}, expected input_error throughout")
    if mtimes(out, rows) != before:
        problems.append("a failing re-run replaced finished results")
    for r in failed:
        if r["case"] in before and "keeps the finished results of the earlier run" not in r["message"]:
            problems.append(f"{r['case']}: the message does not say the results are kept: {r['message']}")
        if r["case"] in before and "config.yaml line" not in r["message"]:
            problems.append(f"{r['case']}: the message names no difference: {r['message']}")
    check_case_dirs(out, rows, problems)  # the same files as before: no error.json beside them


if __name__ == "__main__":
    sys.exit(main(sys.argv))
