#!/usr/bin/env python3
"""A model too large for the machine is bad input, never a crash (issue 15, class 2):

  - above the documented cap (30 000 degrees of freedom: SCOLE with a member of 1000 elements
    at mesh.refinement 64, ~2.3e6) the run is refused before anything is built: exit 1 within
    seconds, the estimate, the cap and what to change, error.json with status input_error;
  - a simulation of a model within that cap whose dense N x N matrices would exceed 8 GiB is
    refused the same way (SCOLE with a 40-element mast at refinement 64, ~29 000 DOFs);
  - within the caps but with the address space limited (RLIMIT_AS, as `ulimit -v` does) below
    what the model needs, the allocation that fails ends the run as exit 1 with "too large for
    this machine: memory ran out while <what was being built>", error.json written, no signal
    and never exit 3 (internal error). The limit is found here: the smallest of a ladder of
    limits under which the bundled 30-degree roll (45 elements) runs, plus 256 MB; the same
    roll at refinement 48 (about 13 000 degrees of freedom) needs 1.3 GB more for each dense
    N x N matrix of its residual-vibration meter alone.

Exit 77 (skipped) when even the small model cannot run under 4 GB of address space (ASan).

usage: check_too_large.py SCOLE_SIM CONFIGS_DIR WORK
"""
import json
import os
import resource
import subprocess
import sys
import time

from cli_check import finish, start


def run(sim, config, out, sets, limit=None):
    args = [sim, config, "-q", "-o", out]
    for s in sets:
        args += ["--set", s]

    def lower():
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))

    t0 = time.monotonic()
    p = subprocess.run(args, capture_output=True, text=True, timeout=900, preexec_fn=lower if limit else None)
    return p, time.monotonic() - t0


def error_json(out):
    with open(os.path.join(out, "error.json"), encoding="utf-8") as f:
        return json.load(f)


def check_cap(sim, configs, work, problems):
    out = os.path.join(work, "cap")
    p, seconds = run(sim, os.path.join(configs, "scole-space.yaml"), out,
                     ["model.members[mast_upper].elements=1000", "model.mesh.refinement=64"])
    if p.returncode != 1:
        problems.append(f"cap: exit {p.returncode}, expected 1\n{p.stderr}")
        return
    for words in ("degrees of freedom", "at most 30000", "mesh.refinement"):
        if words not in p.stderr:
            problems.append(f"cap: '{words}' not in the message:\n{p.stderr}")
    if seconds > 20:
        problems.append(f"cap: refused after {seconds:.1f} s: not before the work")
    if error_json(out).get("status") != "input_error":
        problems.append(f"cap: error.json {error_json(out)}")


def check_dense_cap(sim, configs, work, problems):
    # Within the model's cap (about 29 000 DOFs) but not a simulation's (dense N x N: ~13 GiB).
    out = os.path.join(work, "dense-cap")
    p, seconds = run(sim, os.path.join(configs, "scole-roll30.yaml"), out,
                     ["model.members[mast_upper].elements=40", "model.mesh.refinement=64"])
    if p.returncode != 1 or "dense N x N matrices" not in p.stderr or "at most 8 GiB" not in p.stderr:
        problems.append(f"dense cap: exit {p.returncode}, expected 1 with the estimate and the cap\n{p.stderr}")
    if seconds > 20:
        problems.append(f"dense cap: refused after {seconds:.1f} s: not before the work")


def check_rlimit(sim, configs, work, problems):
    config = os.path.join(configs, "scole-roll30.yaml")
    limit = None
    for mb in (256, 384, 512, 768, 1024, 1536, 2048, 3072, 4096):
        p, _ = run(sim, config, os.path.join(work, f"ladder-{mb}"), [], limit=mb << 20)
        if p.returncode == 0:
            limit = (mb + 256) << 20  # the margin: 256 MB more than the small model needed
            break
    if limit is None:  # a sanitizer build reserves terabytes of address space: no limit to lower
        print("skipped: the small model does not run under 4 GB of address space (a sanitizer build?)")
        sys.exit(77)
    out = os.path.join(work, "rlimit")
    p, _ = run(sim, config, out, ["model.mesh.refinement=48"], limit=limit)
    if p.returncode != 1:
        problems.append(f"rlimit {limit >> 20} MB, refinement 48: exit {p.returncode} (a signal: negative), "
                        f"expected 1\n{p.stderr[-2000:]}")
        return
    if "too large for this machine: memory ran out while " not in p.stderr:
        problems.append(f"rlimit: no 'too large for this machine' message:\n{p.stderr}")
    if "internal error" in p.stderr:
        problems.append(f"rlimit: reported as an internal error:\n{p.stderr}")
    if error_json(out).get("status") != "input_error":
        problems.append(f"rlimit: error.json {error_json(out)}")


def main():
    sim, configs, work = start(__doc__, 3)
    problems = []
    check_cap(sim, configs, work, problems)
    check_dense_cap(sim, configs, work, problems)
    check_rlimit(sim, configs, work, problems)
    return finish(problems, work)


if __name__ == "__main__":
    sys.exit(main())
