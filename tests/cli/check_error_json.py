#!/usr/bin/env python3
"""A failing run writes DIR/error.json (docs/results.md) and no results.

usage: check_error_json.py SCOLE_SIM WORK KIND CONFIG [ARGS ...]
  KIND: input_error (exit 1) or numerical_failure (exit 2)
"""
import json
import os
import shutil
import subprocess
import sys

from cli_check import finish

EXPECTED = {
    "input_error": (1, ["status", "exit_code", "message", "file", "config"]),
    "numerical_failure": (2, ["status", "exit_code", "message", "solver_flag", "last_good_time", "config"]),
}


def main(argv):
    sim, work, kind, config = argv[1:5]
    extra = argv[5:]
    rc_expected, keys = EXPECTED[kind]
    shutil.rmtree(work, ignore_errors=True)
    out = os.path.join(work, "out")
    p = subprocess.run([sim, config, *extra, "-o", out], capture_output=True, text=True, timeout=300)
    problems = []
    if p.returncode != rc_expected:
        problems.append(f"exit code {p.returncode}, expected {rc_expected}")
    files = sorted(os.listdir(out)) if os.path.isdir(out) else []
    if files != ["error.json", "manifest.json"]:  # manifest.json: docs/results.md, "Guarantees"
        problems.append(f"{out} holds {files}, expected only error.json and manifest.json")
    else:
        with open(os.path.join(out, "error.json"), encoding="utf-8") as f:
            doc = json.load(f)
        for k in keys:
            if k not in doc:
                problems.append(f"error.json has no '{k}'")
        if doc.get("status") != kind or doc.get("exit_code") != rc_expected:
            problems.append(f"error.json status/exit_code {doc.get('status')}/{doc.get('exit_code')}")
        if doc.get("message", "") not in p.stderr:
            problems.append("error.json's message is not the one printed on stderr")
    return finish(problems, work, f"--- stderr:\n{p.stderr}")


if __name__ == "__main__":
    sys.exit(main(sys.argv))
