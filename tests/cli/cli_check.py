"""Shared by the tests/cli check_*.py scripts."""
import json
import os
import shutil
import sys


def start(doc, n):
    """The script's n arguments (else its usage, `doc`, and exit), with the scratch directory,
    the last of them, made empty."""
    if len(sys.argv) != n + 1:
        sys.exit(doc)
    args = sys.argv[1:]
    shutil.rmtree(args[-1], ignore_errors=True)
    os.makedirs(args[-1])
    return args


def summary(out):
    """DIR/summary.json of a run, parsed."""
    with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
        return json.load(f)


def finish(problems, work, detail=""):
    """Prints the problems (and `detail`) and returns 1, or removes the scratch directory and
    returns 0."""
    if problems:
        print("\n".join(problems) + (f"\n{detail}" if detail else ""))
        return 1
    shutil.rmtree(work, ignore_errors=True)
    return 0
