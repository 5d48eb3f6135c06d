#!/usr/bin/env python3
"""--print-config round trip: the printed (resolved) scenario, run again, gives the same
summary.json apart from timings and file names, and printing it again gives the same text.

usage: check_roundtrip.py SCOLE_SIM CONFIG WORK [--set K=V ...]
"""
import json
import os
import shutil
import subprocess
import sys

from cli_check import finish

# Keys that differ between the two runs by design: wall-clock timings and the files' names.
IGNORED = {"scenario", "model.file", "simulation.wall_time_s", "simulation.setup_time_s",
           "simulation.integration_time_s"}


def flatten(node, prefix=""):
    if isinstance(node, dict):
        out = {}
        for k, v in node.items():
            out.update(flatten(v, f"{prefix}.{k}" if prefix else k))
        return out
    return {prefix: node}


def run(args):
    p = subprocess.run(args, capture_output=True, text=True, timeout=300)
    if p.returncode != 0:
        sys.exit(f"{' '.join(args)}: exit {p.returncode}\n{p.stderr}")
    return p.stdout


def main(argv):
    sim, config, work = argv[1:4]
    sets = argv[4:]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    printed = run([sim, config, *sets, "--print-config"])
    resolved = os.path.join(work, "resolved.yaml")
    with open(resolved, "w", encoding="utf-8") as f:
        f.write(printed)
    run([sim, config, *sets, "-q", "-o", os.path.join(work, "a")])
    run([sim, resolved, "-q", "-o", os.path.join(work, "b")])
    again = run([sim, resolved, "--print-config"])
    body = lambda text: text.split("\n", 1)[1]  # the first line names the source file
    problems = []
    if body(again) != body(printed):
        problems.append(f"printing the printed config changes it:\n{printed}\n---\n{again}")
    docs = []
    for d in "ab":
        with open(os.path.join(work, d, "summary.json"), encoding="utf-8") as f:
            docs.append({k: v for k, v in flatten(json.load(f)).items() if k not in IGNORED})
    for k in sorted(set(docs[0]) | set(docs[1])):
        if docs[0].get(k) != docs[1].get(k):
            problems.append(f"summary.json '{k}': {docs[0].get(k)!r} != {docs[1].get(k)!r}")
    if problems:
        problems.insert(0, f"{config}: the round trip through --print-config differs:")
    return finish(problems, work, f"--- printed config:\n{printed}")


if __name__ == "__main__":
    sys.exit(main(sys.argv))
