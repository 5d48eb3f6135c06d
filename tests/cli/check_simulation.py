#!/usr/bin/env python3
"""Checks the results of one scole-sim simulation run (used by check_smoke.cmake).

usage: check_simulation.py SUMMARY.json HISTORY.csv ENVIRONMENT

summary.json must parse and hold the simulation keys of docs/results.md; history.csv must have
a header with units and finite numbers in every row.
"""
import csv
import json
import math
import sys


def get(doc, dotted):
    node = doc
    for part in dotted.split("."):
        node = node[part]
    return node


def main(argv):
    summary_path, csv_path, environment = argv[1:]
    with open(summary_path, encoding="utf-8") as f:
        doc = json.load(f)
    problems = []
    for key in ["units", "simulation.equations", "simulation.dof", "simulation.steps",
                "simulation.rhs_evals", "simulation.wall_time_s", "energy.final", "energy.peak",
                "validity.max_deflection", "validity.max_rotation_rad", "validity.small_motion"]:
        try:
            get(doc, key)
        except (KeyError, TypeError):
            problems.append("missing key " + key)
    # energy.final and energy.peak: one finite, non-negative number per actuation scheme.
    for kind in ("final", "peak"):
        e = doc.get("energy", {}).get(kind)
        if not isinstance(e, dict) or not e or not all(
                isinstance(v, (int, float)) and math.isfinite(v) and v >= 0 for v in e.values()):
            problems.append("energy.%s = %r (expected a map from scheme to a finite energy >= 0)" % (kind, e))
    if "maneuver" in doc:
        for key in ["maneuver.final_time", "maneuver.switch_times", "maneuver.peak_rate"]:
            try:
                get(doc, key)
            except (KeyError, TypeError):
                problems.append("missing key " + key)
    if "conservation" in doc:
        # In the laboratory gravity and the ceiling exert moments: energy alone is conserved.
        keys = ["energy_rel_drift"] + ([] if environment == "laboratory" else ["momentum_rel_drift"])
        for key in keys:
            v = doc["conservation"].get(key)
            if not isinstance(v, (int, float)) or not math.isfinite(v) or v > 1e-6:
                problems.append("conservation.%s = %r (expected a drift below 1e-6)" % (key, v))
    with open(csv_path, encoding="utf-8") as f:
        rows = list(csv.reader(f))
    if len(rows) < 3 or not all("[" in h for h in rows[0]):
        problems.append("history.csv: header without units, or fewer than two rows")
    for r in rows[1:]:
        if not all(math.isfinite(float(x)) for x in r):
            problems.append("history.csv: non-finite value in row %r" % r)
            break
    for p in problems:
        print(p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
