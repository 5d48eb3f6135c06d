#!/usr/bin/env python3
"""Checks the results files of one scole-sim run (used by check_smoke.cmake).

usage: check_summary.py SUMMARY.json MODES.csv ENVIRONMENT

summary.json must parse as JSON and hold the keys docs/results.md promises; modes.csv must have
one row per frequency in summary.json. ENVIRONMENT (space or laboratory) is what the scenario
asked for; the laboratory adds the static equilibrium.
"""
import csv
import json
import math
import numbers
import sys


def get(doc, dotted):
    node = doc
    for part in dotted.split("."):
        if not isinstance(node, dict) or part not in node:
            raise KeyError(dotted)
        node = node[part]
    return node


def is_number(x):
    return isinstance(x, numbers.Real) and not isinstance(x, bool) and math.isfinite(x)


def is_vec3(x):
    return isinstance(x, list) and len(x) == 3 and all(is_number(v) for v in x)


def main(argv):
    if len(argv) != 4:
        print(__doc__)
        return 2
    summary_path, csv_path, environment = argv[1:]
    problems = []
    with open(summary_path, encoding="utf-8") as f:
        doc = json.load(f)  # raises on invalid JSON (NaN would not parse: it must be null)

    def need(key, check, what):
        try:
            value = get(doc, key)
        except KeyError:
            problems.append("missing key %s" % key)
            return None
        if not check(value):
            problems.append("%s is not %s: %r" % (key, what, value))
        return value

    need("units", lambda u: u in ("ft-slug-s", "SI"), "a unit system name")
    need("environment", lambda e: e == environment, "'%s'" % environment)
    need("mass_properties.total_mass", lambda m: is_number(m) and m > 0, "a positive number")
    need("mass_properties.center_of_mass", is_vec3, "three numbers")
    need("mass_properties.inertia_about_joint",
         lambda m: isinstance(m, list) and len(m) == 3 and all(is_vec3(r) for r in m), "a 3x3 matrix")
    freqs = need("modes.frequencies_hz",
                 lambda f: isinstance(f, list) and len(f) > 0 and all(is_number(v) for v in f),
                 "a non-empty list of numbers")
    if isinstance(freqs, list) and freqs and all(is_number(v) for v in freqs):
        # Rigid-body modes come out as +-0 and an unstable mode may be slightly negative; a
        # negative frequency larger than 0.1 % of the highest one means a broken eigenproblem.
        top = max(abs(v) for v in freqs)
        worst = min(freqs)
        if worst < 0 and -worst > 1e-3 * max(v for v in freqs + [0.0]):
            problems.append("modes.frequencies_hz has %g Hz (highest %g Hz): the eigenproblem is broken" % (worst, top))
    if environment == "laboratory":
        need("static.center_of_mass", is_vec3, "three numbers")
    elif "static" in doc:
        problems.append("a %s run has a 'static' section" % environment)

    with open(csv_path, encoding="utf-8", newline="") as f:
        rows = list(csv.reader(f))
    if not rows or not rows[0] or rows[0][0] != "mode":
        problems.append("modes.csv has no header row starting with 'mode'")
    elif isinstance(freqs, list) and len(rows) - 1 != len(freqs):
        problems.append("modes.csv has %d rows, summary.json %d frequencies" % (len(rows) - 1, len(freqs)))
    else:
        width = len(rows[0])
        for i, r in enumerate(rows[1:], start=2):
            if len(r) != width:
                problems.append("modes.csv line %d has %d fields, the header %d" % (i, len(r), width))

    for p in problems:
        print("check_summary: " + p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
