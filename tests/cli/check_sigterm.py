#!/usr/bin/env python3
"""SIGTERM or SIGINT in the middle of a run: exit 128 + signal, and the output directory holds
no result file and no temporary file. A sweep stopped so writes no sweep.csv. The run's
progress goes to stderr as sparse plain lines (not a terminal).

usage: check_sigterm.py SCOLE_SIM WORK SIGNAL(TERM|INT) [sweep] ARGS ...   (ARGS: without -o)
"""
import os
import re
import shutil
import signal
import subprocess
import sys
import time

from cli_check import finish


def all_files(top):
    found = []
    for root, dirs, files in os.walk(top):
        found += [os.path.relpath(os.path.join(root, f), top) for f in files]
        found += [os.path.relpath(os.path.join(root, d), top) + "/" for d in dirs if d.startswith(".")]
    return sorted(found)


def main(argv):
    sim, work, name = argv[1:4]
    args = argv[4:]
    sig = getattr(signal, "SIG" + name)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    out = os.path.join(work, "out")
    sweep = args and args[0] == "sweep"
    err_path = os.path.join(work, "stderr.txt")
    with open(err_path, "w", encoding="utf-8") as err_file:
        p = subprocess.Popen([sim, *args, "-o", out], stdout=subprocess.DEVNULL, stderr=err_file, text=True)
        # A run: wait for its first progress line (it is integrating, past the setup); a sweep:
        # its cases are running after a moment.
        deadline = time.monotonic() + (2.5 if sweep else 120)
        while time.monotonic() < deadline and p.poll() is None:
            time.sleep(0.1)
            if not sweep and "run: " in open(err_path, encoding="utf-8").read():
                break
        if p.poll() is not None:
            print(f"the run ended before the signal (exit {p.returncode}); make it longer")
            return 1
        p.send_signal(sig)
        try:
            p.wait(timeout=60)
        except subprocess.TimeoutExpired:
            p.kill()
            print("no exit within 60 s of the signal")
            return 1
    stderr = open(err_path, encoding="utf-8").read()
    os.remove(err_path)
    problems = []
    if p.returncode != 128 + sig:
        problems.append(f"exit code {p.returncode}, expected {128 + sig}")
    left = all_files(out) if os.path.isdir(out) else []
    # A sweep keeps the cases that finished (each whole); nothing else may be there.
    bad = [f for f in left if not (sweep and re.match(r"case-\d{4}/(config\.yaml|summary\.json|history\.csv)$", f))]
    if bad:
        problems.append(f"{out} holds {bad} after the signal")
    if not sweep:
        lines = [l for l in stderr.splitlines() if re.match(r"run: +\d+ %", l)]
        if not lines or len(lines) > 3:
            # The signal comes at the first line, within the first 10 % of the 25-s run.
            problems.append(f"{len(lines)} progress lines on stderr, expected 1 to 3 (one every 10 %)")
    return finish(problems, work, f"--- stderr:\n{stderr}")


if __name__ == "__main__":
    sys.exit(main(sys.argv))
