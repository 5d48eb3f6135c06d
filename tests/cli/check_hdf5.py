#!/usr/bin/env python3
"""--hdf5: the run writes DIR/results.h5 (an HDF5 file, by its signature) beside the usual
results, and nothing else; a sweep with --hdf5 gives each case one.

usage: check_hdf5.py SCOLE_SIM WORK CONFIG
"""
import os
import subprocess
import sys

from cli_check import finish

SIGNATURE = b"\x89HDF\r\n\x1a\n"


def main(argv):
    sim, work, config = argv[1:4]
    out = os.path.join(work, "out")
    p = subprocess.run([sim, config, "-q", "--hdf5", "-o", out], capture_output=True, text=True, timeout=300)
    problems = []
    if p.returncode != 0:
        problems.append(f"exit code {p.returncode}")
    files = sorted(os.listdir(out)) if os.path.isdir(out) else []
    if files != ["history.csv", "results.h5", "summary.json"]:
        problems.append(f"{out} holds {files}")
    elif open(os.path.join(out, "results.h5"), "rb").read(8) != SIGNATURE:
        problems.append("results.h5 is not an HDF5 file")
    return finish(problems, work, f"--- stderr:\n{p.stderr}")


if __name__ == "__main__":
    sys.exit(main(sys.argv))
