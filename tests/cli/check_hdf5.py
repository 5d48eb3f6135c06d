#!/usr/bin/env python3
"""--hdf5 (or the FLAGS given, e.g. --set output.hdf5=true): the run writes DIR/results.h5 (an HDF5 file, by its signature, holding the history's
column names, the summary's text and room for the history's numbers) beside the usual results,
and nothing else.

usage: check_hdf5.py SCOLE_SIM WORK CONFIG [FLAGS ...]
"""
import os
import subprocess
import sys

from cli_check import finish

SIGNATURE = b"\x89HDF\r\n\x1a\n"


def main(argv):
    sim, work, config = argv[1:4]
    flags = argv[4:] or ["--hdf5"]
    out = os.path.join(work, "out")
    p = subprocess.run([sim, config, "-q", *flags, "-o", out], capture_output=True, text=True, timeout=300)
    problems = []
    if p.returncode != 0:
        problems.append(f"exit code {p.returncode}")
    files = sorted(os.listdir(out)) if os.path.isdir(out) else []
    # scole-roll30.yaml is a free-space rotation: Fig. 7's force-distribution.csv comes too.
    if files != ["force-distribution.csv", "history.csv", "manifest.json", "results.h5", "summary.json"]:
        problems.append(f"{out} holds {files}")
    else:
        data = open(os.path.join(out, "results.h5"), "rb").read()
        rows = sum(1 for _ in open(os.path.join(out, "history.csv"), encoding="utf-8")) - 1
        if data[:8] != SIGNATURE:
            problems.append("results.h5 is not an HDF5 file")
        # The history's column names and the summary's text are in the file as they are; the
        # table's numbers take 8 bytes each (tests/io/hdf5_test.cpp reads them back).
        for text in [b"time [s]", b"vibration energy", b'"energy": {']:
            if text not in data:
                problems.append(f"results.h5 does not hold {text!r}")
        if len(data) < 8 * 5 * rows:
            problems.append(f"results.h5 has {len(data)} bytes, fewer than the {rows} x 5 history numbers")
    return finish(problems, work, f"--- stderr:\n{p.stderr}")


if __name__ == "__main__":
    sys.exit(main(sys.argv))
