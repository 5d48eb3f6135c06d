#!/usr/bin/env python3
"""Names that a CSV header cannot hold as they are (issue 15, class 7): a scheme named with a
comma, a double quote and a line break writes a history.csv that any RFC 4180 reader (Python's
csv) reads as the same number of cells in every row, the name intact in its columns' headers;
summary.json keeps the name as given.

usage: check_csv_names.py SCOLE_SIM CONFIGS_DIR WORK
"""
import csv
import json
import os
import subprocess
import sys

from cli_check import finish, start

NAME = 'a, "b"\nc'


def main():
    sim, configs, work = start(__doc__, 3)
    out = os.path.join(work, "names")
    args = [sim, os.path.join(configs, "scole-roll30-actuators.yaml"), "-q", "-o", out, "--set", "output=null",
            "--set", 'actuation.schemes[0].name="a, \\"b\\"\\nc"']
    p = subprocess.run(args, capture_output=True, text=True, timeout=600)
    if p.returncode != 0:
        sys.exit(f"{' '.join(args)}: exit {p.returncode}\n{p.stderr}")
    problems = []
    with open(os.path.join(out, "history.csv"), encoding="utf-8", newline="") as f:
        rows = list(csv.reader(f))
    widths = {len(r) for r in rows}
    if len(widths) != 1:
        problems.append(f"history.csv rows have {sorted(widths)} cells: the header is split")
    for column in ("vibration energy", "free-free flexible energy"):
        if f"{column} {NAME} [lb ft]" not in rows[0]:
            problems.append(f"history.csv: no column '{column} {NAME!r} [lb ft]' in {rows[0]}")
    with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
        if NAME not in json.load(f)["energy"]["final"]:
            problems.append("summary.json energy.final: the scheme's name is not kept")
    return finish(problems, work)


if __name__ == "__main__":
    sys.exit(main())
