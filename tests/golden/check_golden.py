#!/usr/bin/env python3
"""Byte-identical outputs of the bundled scenarios, against a recorded manifest.

A refactoring must not change what scole-sim writes. For one case (a bundled scenario, its
--print-config, or the bundled sweep) this runs scole-sim, normalises what legitimately differs
between two runs or two checkouts, and compares the SHA-256 of every file written (and of the
console report) with tests/golden/outputs.sha256:

  - the checkout's absolute path (scenario paths in summary.json, config.yaml, --print-config)
    becomes <repo>, the scratch directory <work>;
  - wall-clock timings are removed: the summary keys *_time_s, the seconds on the report's first
    line, the sweep table's wall-time column.

Nothing else is touched: every number the physics produces is compared bit for bit (as printed).
The digests hold for this project's machines (x86-64, Debian 12's glibc and compilers, one
build type); a toolchain change that moves the last printed digit is a reason to re-record, with
the diff inspected first:

  check_golden.py --sim SIM --repo REPO --work DIR --manifest FILE CASE [--update]

CASE is `run:<path>` (a scenario, relative to the repo), `print:<path>` (its --print-config) or
`sweep:<path>` (a sweep file, run with -j 2). --update rewrites this case's lines in the manifest.
"""
import argparse
import hashlib
import os
import re
import shutil
import subprocess
import sys

TEXT_SUFFIXES = (".json", ".csv", ".yaml", ".txt", ".mtx", ".vtu", ".pvd", ".report")
TIMING_KEY = re.compile(rb'^\s*"[a-z_]*time_s": [^\n]*\n', re.M)


def normalise(data, repo, work):
    data = data.replace(work.encode(), b"<work>").replace(repo.encode(), b"<repo>")
    data = TIMING_KEY.sub(b"", data)
    # The report's first line ends with the run's wall time: "..., 123 RHS evaluations, 0.123 s".
    data = re.sub(rb"(RHS evaluations), [0-9.]+ s\n", rb"\1, <t> s\n", data)
    return data


def normalise_sweep_csv(data):
    """Drops the last column, the case's wall time (quoted cells before it may hold commas)."""
    lines = data.split(b"\n")
    if not lines[0].endswith(b",wall_time [s]"):
        sys.exit("check_golden: sweep.csv no longer ends in its wall_time column; update check_golden.py")
    return b"\n".join(line[:line.rfind(b",")] if line else line for line in lines)


def digest_tree(root, repo, work):
    digests = {}
    for base, _dirs, files in os.walk(root):
        for name in files:
            path = os.path.join(base, name)
            rel = os.path.relpath(path, root)
            with open(path, "rb") as f:
                data = f.read()
            if name.endswith(".h5"):
                continue  # HDF5 carries creation metadata; its doubles are tested in tests/cli
            if name == "manifest.json":
                continue  # the SHA-256 of the other files (summary.json's timings) and of the inputs (their
                # absolute paths): it differs between runs; tests/cli/check_atomic.py verifies it
            if name.endswith(TEXT_SUFFIXES):
                data = normalise(data, repo, work)
                if name == "sweep.csv":
                    data = normalise_sweep_csv(data)
            digests[rel] = (hashlib.sha256(data).hexdigest(), len(data))
    return digests


def run_case(case, sim, repo, work):
    kind, _, rel = case.partition(":")
    path = os.path.join(repo, rel)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    out = os.path.join(work, "out")
    if kind == "run":
        cmd = [sim, path, "-o", out]
    elif kind == "print":
        cmd = [sim, path, "--print-config"]
    elif kind == "sweep":
        cmd = [sim, "sweep", path, "-j", "2", "-o", out]
    else:
        sys.exit(f"check_golden: unknown case kind '{kind}' (run:, print:, sweep:)")
    p = subprocess.run(cmd, cwd=work, capture_output=True, timeout=600)
    if p.returncode != 0:
        sys.exit(f"{case}: exit code {p.returncode}\n{p.stderr.decode(errors='replace')}")
    digests = digest_tree(out, repo, work) if os.path.isdir(out) else {}
    report = normalise(p.stdout, repo, work)
    digests["<stdout>"] = (hashlib.sha256(report).hexdigest(), len(report))
    return digests


def read_manifest(path):
    entries = {}
    if os.path.exists(path):
        with open(path) as f:
            for line in f:
                if line.startswith("#") or not line.strip():
                    continue
                case, name, sha, size = line.split()
                entries.setdefault(case, {})[name] = (sha, int(size))
    return entries


def write_manifest(path, entries):
    with open(path, "w") as f:
        f.write("# case file sha256 bytes: the normalised outputs of the bundled scenarios "
                "(tests/golden/check_golden.py)\n")
        for case in sorted(entries):
            for name in sorted(entries[case]):
                sha, size = entries[case][name]
                f.write(f"{case} {name} {sha} {size}\n")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sim", required=True)
    ap.add_argument("--repo", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--manifest", required=True)
    ap.add_argument("--update", action="store_true")
    ap.add_argument("case")
    a = ap.parse_args()
    repo, work = os.path.realpath(a.repo), os.path.realpath(a.work)
    a.sim = os.path.abspath(a.sim)
    got = run_case(a.case, a.sim, repo, work)
    entries = read_manifest(a.manifest)
    if a.update:
        entries[a.case] = got
        write_manifest(a.manifest, entries)
        print(f"{a.case}: {len(got)} digests recorded")
        return 0
    want = entries.get(a.case)
    if want is None:
        sys.exit(f"{a.case}: not in {a.manifest} (record it with --update)")
    bad = []
    for name in sorted(set(want) | set(got)):
        if name not in got:
            bad.append(f"  {name}: not written")
        elif name not in want:
            bad.append(f"  {name}: written, not in the manifest")
        elif got[name] != want[name]:
            bad.append(f"  {name}: differs ({got[name][1]} bytes, recorded {want[name][1]}); "
                       f"kept in {work}/out")
    if bad:
        print(f"{a.case}: outputs differ from the recorded ones:\n" + "\n".join(bad))
        return 1
    print(f"{a.case}: {len(got)} outputs byte-identical")
    return 0


if __name__ == "__main__":
    sys.exit(main())
