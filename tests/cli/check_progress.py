#!/usr/bin/env python3
"""The progress of a run longer than a second, on stderr when it is not a terminal: plain
lines, at most one per 10 % of the simulated time, the last at 100 %; none with --quiet.

usage: check_progress.py SCOLE_SIM WORK CONFIG [ARGS ...]
"""
import os
import re
import subprocess
import sys

from cli_check import finish


def run(sim, args):
    p = subprocess.run([sim, *args], capture_output=True, text=True, timeout=600)
    lines = [l for l in p.stderr.splitlines() if re.match(r"run: +\d+ % t = ", l)]
    return p, lines


def main(argv):
    sim, work, config = argv[1:4]
    extra = argv[4:]
    problems = []
    p, lines = run(sim, [config, *extra, "-o", os.path.join(work, "a")])
    if p.returncode != 0:
        problems.append(f"exit code {p.returncode}")
    percents = [int(re.match(r"run: +(\d+)", l).group(1)) for l in lines]
    if not 1 <= len(lines) <= 11 or percents != sorted(percents) or percents[-1:] != [100]:
        problems.append(f"progress lines {percents}: expected 1 to 11, rising, the last 100")
    if len({q // 10 for q in percents}) != len(percents):
        problems.append(f"two lines in one 10 % step: {percents}")
    other = [l for l in p.stderr.splitlines() if l not in lines]
    if other:
        problems.append(f"other lines on stderr: {other}")
    q, quiet_lines = run(sim, [config, *extra, "--quiet", "-o", os.path.join(work, "b")])
    if q.returncode != 0 or q.stderr:
        problems.append(f"--quiet: exit {q.returncode}, stderr {q.stderr!r}")
    return finish(problems, work, f"--- stderr:\n{p.stderr}")


if __name__ == "__main__":
    sys.exit(main(sys.argv))
