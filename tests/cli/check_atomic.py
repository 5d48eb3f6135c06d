#!/usr/bin/env python3
"""Whole or not at all (issue 15, classes 3 and 4; docs/results.md, "Guarantees"):

  - SIGKILL at every stage of the commit (the test-only hook SCOLE_SIM_FAULT: while the files
    are written, before the swap, after it), for a first run and for a run over an earlier
    result: the output directory holds exactly one complete run (its manifest verifies: every
    file listed with its size and SHA-256, nothing else), the old one when killed before the
    swap, the new one after; a rerun gives a complete run and removes the dead run's staging
    directory;
  - two export times with the same file name: exit 1 before any work, the earlier result kept
    whole beside error.json;
  - a planted symlink under a staging name is not followed (the file it points to is
    untouched); a dead process's staging directory is removed, a live one's is not;
  - `-o ''`, `-o` naming a file, and `-o` naming a directory of someone's files: exit 1 before
    any work, nothing touched;
  - sweep --resume after each kind of damage (a garbage, an empty, a `{}` summary.json, a
    deleted history.csv, one digit of summary.json changed) reruns exactly the damaged cases; an edited model file under the same
    path reruns every case that uses it; no temporary file is left beside sweep.csv.

usage: check_atomic.py SCOLE_SIM CLI_DATA_DIR WORK
"""
import csv
import hashlib
import json
import os
import re
import shutil
import socket
import subprocess
import sys

from cli_check import finish

STAGES = ("kill-during-write", "kill-before-swap", "kill-after-swap")


def run(args, rc=0, env=None):
    p = subprocess.run(args, capture_output=True, text=True, timeout=300, env=dict(os.environ, **(env or {})))
    if p.returncode != rc:
        sys.exit(f"{' '.join(args)}: exit {p.returncode}, expected {rc}\n{p.stdout}\n{p.stderr}")
    return p


def sha256(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def verify(d):
    """The manifest of `d` when `d` holds exactly one complete run (else an error string)."""
    try:
        with open(os.path.join(d, "manifest.json"), encoding="utf-8") as f:
            m = json.load(f)
    except (OSError, ValueError) as e:
        return f"{d}: no manifest ({e})"
    listed = m["files"] + m.get("earlier", {}).get("files", [])
    for f in listed:
        p = os.path.join(d, f["name"])
        if not os.path.isfile(p) or os.path.getsize(p) != f["size"] or sha256(p) != f["sha256"]:
            return f"{d}: {f['name']} is not as its manifest lists it"
    names = {f["name"] for f in listed} | {"manifest.json"}
    if set(os.listdir(d)) != names:
        return f"{d}: holds {sorted(os.listdir(d))}, its manifest lists {sorted(names)}"
    return m


def host_tag():
    return re.sub(r"[^A-Za-z0-9_]", "_", socket.gethostname())[:64] or "host"


def staging_left(parent, name):
    return [e for e in os.listdir(parent) if e.startswith(f".{name}.staging-")]


def check_kills(sim, config, work, problems):
    """Each stage, first into an empty place and then over an earlier result."""
    for stage in STAGES:
        out = os.path.join(work, f"first-{stage}")
        run([sim, config, "-q", "-o", out], rc=-9, env={"SCOLE_SIM_FAULT": stage})
        if stage == "kill-after-swap":
            if isinstance(verify(out), str):
                problems.append(f"{stage}, first run: {verify(out)}")
        elif os.path.exists(out):
            problems.append(f"{stage}, first run: {out} exists (holds {os.listdir(out)})")
        run([sim, config, "-q", "-o", out])
        if isinstance(verify(out), str) or staging_left(work, os.path.basename(out)):
            problems.append(f"{stage}, first run, rerun: {verify(out)}; left {staging_left(work, os.path.basename(out))}")

        out = os.path.join(work, f"over-{stage}")
        run([sim, config, "-q", "-o", out, "--set", "maneuver.max_moment=2"])
        old = verify(out)
        run([sim, config, "-q", "-o", out, "--set", "maneuver.max_moment=3", "--set", "output=null"], rc=-9,
            env={"SCOLE_SIM_FAULT": stage})
        now = verify(out)
        if isinstance(now, str):
            problems.append(f"{stage}: {now}")
            continue
        want_old = stage != "kill-after-swap"
        if (now == old) != want_old:
            problems.append(f"{stage}: {out} holds the {'new' if now != old else 'old'} run")
        if not staging_left(work, os.path.basename(out)):
            problems.append(f"{stage}: the killed run left no staging directory (did the hook fire?)")
        run([sim, config, "-q", "-o", out, "--set", "maneuver.max_moment=4", "--set", "output=null"])
        again = verify(out)
        if isinstance(again, str) or again == old or staging_left(work, os.path.basename(out)):
            problems.append(f"{stage}: the rerun: {again if isinstance(again, str) else 'not the new run'}; "
                            f"left {staging_left(work, os.path.basename(out))}")
        if any(f["name"].startswith("plot-") for f in (again["files"] if isinstance(again, dict) else [])):
            problems.append(f"{stage}: the rerun (output=null) kept an earlier run's plots")


def check_name_clash(sim, config, work, problems):
    out = os.path.join(work, "clash")
    run([sim, config, "-q", "-o", out])
    before = verify(out)
    p = run([sim, config, "-q", "-o", out, "--set", "simulation.export_matrices_at=[1.0, 1.00001]"], rc=1)
    if "two export times give the same file names (matrices-t1.0000-*.mtx)" not in p.stderr:
        problems.append(f"name clash: stderr {p.stderr!r}")
    after = verify(out)
    if isinstance(after, str) or after.get("status") != "input_error":
        problems.append(f"name clash: {after if isinstance(after, str) else after.get('status')}")
    elif after["earlier"]["files"] != before["files"] or [f["name"] for f in after["files"]] != ["error.json"]:
        problems.append("name clash: the earlier result is not kept whole beside error.json")


def check_staging_and_symlinks(sim, config, work, problems):
    outside = os.path.join(work, "outside")
    os.makedirs(outside)
    with open(os.path.join(outside, "precious.txt"), "w", encoding="utf-8") as f:
        f.write("keep\n")
    child = subprocess.Popen(["true"])
    child.wait()  # a pid that is gone
    prefix = os.path.join(work, f".planted.staging-{host_tag()}-")
    link = f"{prefix}{child.pid}-0000000000000000"
    os.symlink(outside, link)
    stale = f"{prefix}{child.pid}-00000000000000aa"
    os.makedirs(stale)
    with open(os.path.join(stale, "summary.json"), "w", encoding="utf-8") as f:
        f.write("half")
    live = f"{prefix}{os.getpid()}-00000000000000bb"
    os.makedirs(live)
    out = os.path.join(work, "planted")
    run([sim, config, "-q", "-o", out])
    run([sim, config, "-q", "-o", out])
    if sorted(os.listdir(outside)) != ["precious.txt"] or open(os.path.join(outside, "precious.txt")).read() != "keep\n":
        problems.append(f"planted symlink: {outside} changed: {os.listdir(outside)}")
    if not os.path.islink(link):
        problems.append("planted symlink: removed (it is not ours)")
    if os.path.exists(stale):
        problems.append("a dead process's staging directory was not removed")
    if not os.path.isdir(live):
        problems.append("a live process's staging directory was removed")
    if isinstance(verify(out), str):
        problems.append(f"planted: {verify(out)}")


def check_bad_o(sim, config, work, problems):
    p = run([sim, config, "-q", "-o", ""], rc=1)
    if "-o ''" not in p.stderr:
        problems.append(f"-o '': {p.stderr!r}")
    plain = os.path.join(work, "a-file")
    with open(plain, "w", encoding="utf-8") as f:
        f.write("x\n")
    p = run([sim, config, "-q", "-o", plain], rc=1)
    if "not a directory" not in p.stderr or open(plain).read() != "x\n":
        problems.append(f"-o FILE: {p.stderr!r}")
    p = run([sim, "sweep", os.path.join(os.path.dirname(config), "sweep-random.yaml"), "-q", "-o", plain], rc=1)
    if "not a directory" not in p.stderr or open(plain).read() != "x\n":
        problems.append(f"sweep -o FILE: {p.stderr!r}")
    mine = os.path.join(work, "home")
    os.makedirs(mine)
    with open(os.path.join(mine, "thesis.tex"), "w", encoding="utf-8") as f:
        f.write("mine\n")
    p = run([sim, config, "-q", "-o", mine], rc=1)
    if "not a scole-sim result directory" not in p.stderr or os.listdir(mine) != ["thesis.tex"]:
        problems.append(f"-o DIR of someone's files: {os.listdir(mine)}; {p.stderr!r}")
    if staging_left(work, "home"):
        problems.append("-o DIR refused: a staging directory was left")


def mtimes(out, n):
    """Each case's summary.json as (inode, mtime): a case run again has a new file."""
    stats = [os.stat(os.path.join(out, f"case-{i:04d}", "summary.json")) for i in range(n)]
    return [(st.st_ino, st.st_mtime_ns) for st in stats]


def check_resume(sim, data, work, problems):
    shutil.copy(os.path.join(data, "minimal-si-model.yaml"), os.path.join(work, "model.yaml"))
    with open(os.path.join(data, "minimal-si-slew.yaml"), encoding="utf-8") as f:
        base = f.read().replace("model: minimal-si-model.yaml", "model: model.yaml")
    with open(os.path.join(work, "slew.yaml"), "w", encoding="utf-8") as f:
        f.write(base.replace("  plots: true", "  plots: false"))
    with open(os.path.join(work, "sweep.yaml"), "w", encoding="utf-8") as f:
        f.write("base: slew.yaml\nparameters:\n  - {key: maneuver.max_moment, values: [1, 2, 3, 4, 5, 6]}\n"
                "report: [energy.final]\n")
    out = os.path.join(work, "sweep")
    sweep = [sim, "sweep", os.path.join(work, "sweep.yaml"), "-q", "-j", "2", "-o", out]
    run(sweep)
    with open(os.path.join(out, "sweep.csv"), encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    if [r["status"] for r in rows] != ["ok"] * 6:
        problems.append(f"sweep: {[r['status'] for r in rows]}")
    summary = os.path.join(out, "case-0000", "summary.json")
    size = os.path.getsize(summary)
    with open(summary, "w", encoding="utf-8") as f:
        f.write("#" * size)  # garbage of the same size
    open(os.path.join(out, "case-0001", "summary.json"), "w").close()
    with open(os.path.join(out, "case-0002", "summary.json"), "w", encoding="utf-8") as f:
        f.write("{}")
    os.remove(os.path.join(out, "case-0003", "history.csv"))
    summary = os.path.join(out, "case-0004", "summary.json")
    with open(summary, encoding="utf-8") as f:
        text = f.read()
    digit = re.search(r"[0-9]", text).start()  # still a summary, the same size: only the digest tells
    with open(summary, "w", encoding="utf-8") as f:
        f.write(text[:digit] + ("1" if text[digit] == "0" else "0") + text[digit + 1:])
    damaged = [0, 1, 2, 3, 4]
    child = subprocess.Popen(["true"])
    child.wait()  # a sweep killed while case-0005 committed: its staging directory is left
    stale = os.path.join(out, f".case-0005.staging-{host_tag()}-{child.pid}-00000000000000cc")
    os.makedirs(stale)
    with open(os.path.join(stale, "summary.json"), "w", encoding="utf-8") as f:
        f.write("half")
    before = mtimes(out, 6)  # after the damage: a case run again has a newer summary.json
    run([*sweep, "--resume"])
    after = mtimes(out, 6)
    rerun = [i for i in range(6) if after[i] != before[i]]
    if rerun != damaged:
        problems.append(f"--resume after damage reran cases {rerun}, expected {damaged}")
    for i in range(6):
        if isinstance(verify(os.path.join(out, f"case-{i:04d}")), str):
            problems.append(f"--resume: {verify(os.path.join(out, f'case-{i:04d}'))}")
    with open(os.path.join(out, "sweep.csv"), encoding="utf-8") as f:
        again = list(csv.DictReader(f))
    if [r["energy.final"] for r in again] != [r["energy.final"] for r in rows]:
        problems.append("--resume: the table's values changed")
    before = mtimes(out, 6)
    run([*sweep, "--resume"])
    if mtimes(out, 6) != before:
        problems.append("--resume with nothing damaged reran a case")
    with open(os.path.join(work, "model.yaml"), "a", encoding="utf-8") as f:
        f.write("# edited under the same path\n")
    run([*sweep, "--resume"])
    if any(a == b for a, b in zip(mtimes(out, 6), before)):
        problems.append("--resume after an edit of the model file kept a case's results")
    left = [e for e in os.listdir(out) if e.startswith(".")]  # the stale one removed too
    if left:
        problems.append(f"sweep: temporaries left in {out}: {left}")


def main(argv):
    sim, data, work = argv[1:4]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    config = os.path.join(data, "minimal-si-slew.yaml")
    problems = []
    check_kills(sim, config, work, problems)
    check_name_clash(sim, config, work, problems)
    check_staging_and_symlinks(sim, config, work, problems)
    check_bad_o(sim, config, work, problems)
    check_resume(sim, data, work, problems)
    return finish(problems, work)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
