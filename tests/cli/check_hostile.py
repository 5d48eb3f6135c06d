#!/usr/bin/env python3
"""Hostile and extreme input through the program (issue 15): each run must end promptly with
exit 1 and one "scole-sim: error: ..." line naming the file, never a signal, a hang or exit 0:

  - special files: a FIFO (nobody writes to it) and /dev/zero as the scenario, the model, the
    URDF and a sweep's base (a FIFO blocked open() and ignored SIGTERM; /dev/zero was read
    until memory ran out);
  - generated large inputs: a 27 000-digit number in the file and by --set (a crash in the
    number check), a 1 MB string, a --set key path of 60 000 steps (a stack overflow), a URDF
    nested 30 000 deep, a sweep of 2^70 cases;
  - a second YAML document in the scenario;
  - a quoted "5" as a sweep value is a string, as in the file: that case is an input_error.

usage: check_hostile.py SCOLE_SIM WORK
"""
import csv
import os
import shutil
import subprocess
import sys

from cli_check import finish

MODEL = """name: tiny boom
units: SI
{body}
points:
  T: [0, 0, -2.5]
{points}
sections:
  tube: {{EA: 7.0e7, EI: 1.0e4, GJ: 8.0e3, mass_per_length: 1.0, Ixx_per_m: 1.0e-3}}
members:
  - {{name: boom, from: A, to: T, section: tube, elements: 2}}
"""
BODY = ("bodies:\n  - {name: hub, mass: 10, center_of_mass: [0, 0, 0], inertia: {xx: 1, yy: 1, zz: 1}, attached: [A]}")
URDF_HEAD = ('<robot name="r">\n<link name="hub"><inertial><mass value="10"/>'
             '<inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>\n')
URDF_TAIL = ('<link name="A"/><joint name="j" type="fixed"><parent link="hub"/><child link="A"/>'
             '<origin xyz="0 0 -0.5"/></joint></robot>\n')


def scenario(model):
    return f"model: {model}\nenvironment:\n  type: space\nmodes:\n  count: 4\n"


def write(work, name, text):
    path = os.path.join(work, name)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)
    return path


def expect_error(what, args, expect, problems, timeout=60):
    """Runs scole-sim; exit 1 with `expect` in the error line, within `timeout` seconds."""
    try:
        p = subprocess.run(args, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        problems.append(f"{what}: still running after {timeout} s (killed)")
        return
    if p.returncode != 1 or not p.stderr.startswith("scole-sim: error: ") or expect not in p.stderr:
        problems.append(f"{what}: exit {p.returncode}, expected 1 with '{expect}'; stderr:\n{p.stderr[:2000]}")


def main(argv):
    sim, work = argv[1:3]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    problems = []
    fifo = os.path.join(work, "fifo")
    os.mkfifo(fifo)
    out = os.path.join(work, "out")
    model = write(work, "tiny.yaml", MODEL.format(body=BODY, points="  A: [0, 0, -0.5]"))
    ok = write(work, "ok.yaml", scenario(model))
    subprocess.run([sim, ok, "-q", "-o", out], check=True, capture_output=True, timeout=120)  # the base is valid

    # Special files. The FIFO runs get 20 s: the program must not open them blocking.
    for name, path in (("FIFO", fifo), ("/dev/zero", "/dev/zero")):
        expect_error(f"{name} as the scenario", [sim, path, "-q", "-o", out], "not a regular file", problems, 20)
        expect_error(f"{name} as the model", [sim, write(work, "s.yaml", scenario(path)), "-q", "-o", out],
                     "not a regular file", problems, 20)
        urdf_model = write(work, "u.yaml", MODEL.format(body=f"rigid_parts: {{urdf: {path}, attached: [A]}}", points=""))
        expect_error(f"{name} as the URDF", [sim, write(work, "su.yaml", scenario(urdf_model)), "-q", "-o", out],
                     "cannot read the URDF file: not a regular file", problems, 20)
        sweep = write(work, "sweep.yaml", f"base: {path}\ncases:\n  - {{modes.count: 4}}\n")
        expect_error(f"{name} as the sweep base", [sim, "sweep", sweep, "-q", "-o", out], "not a regular file", problems, 20)

    # Generated large inputs.
    digits = "1" * 27000
    expect_error("a 27 000-digit number by --set", [sim, ok, "-q", "-o", out, "--set", "modes.count=" + digits],
                 "--set modes.count=1111", problems)
    expect_error("a 27 000-digit number in the file", [sim, write(work, "n.yaml", scenario(model).replace(
        "count: 4", "count: " + digits)), "-q", "-o", out], "n.yaml:5:10: key 'modes.count': the number is too long", problems)
    expect_error("a 1 MB string", [sim, write(work, "long.yaml", scenario("x" * (1 << 20))), "-q", "-o", out],
                 "long.yaml:1:8: key 'model': the value is too long", problems)
    expect_error("a --set key path of 60 000 steps", [sim, ok, "-q", "-o", out, "--set", "a." * 60000 + "b=1"],
                 "the key path is too long", problems)
    deep = write(work, "deep.urdf", URDF_HEAD + "<a>" * 30000 + "</a>" * 30000 + "\n" + URDF_TAIL)
    deep_model = write(work, "deep.yaml", MODEL.format(body=f"rigid_parts: {{urdf: {deep}, attached: [A]}}", points=""))
    expect_error("a URDF nested 30 000 deep", [sim, write(work, "sd.yaml", scenario(deep_model)), "-q", "-o", out],
                 "deep.urdf:3: XML elements nested too deeply", problems)
    axes = "".join("  - {key: modes.count, values: [%s]}\n" % ", ".join(map(str, range(1024))) for _ in range(7))
    expect_error("a sweep of 2^70 cases", [sim, "sweep", write(work, "big.yaml", f"base: {ok}\nparameters:\n{axes}"),
                                           "-q", "-o", out], "too many cases", problems)

    # Small ones: a second document; a quoted sweep value.
    expect_error("a second YAML document", [sim, write(work, "two.yaml", scenario(model) + "---\nmodes: {count: 6}\n"),
                                            "-q", "-o", out], "two.yaml:7:1: a second YAML document", problems)
    quoted = write(work, "quoted.yaml", f"base: {ok}\nparameters:\n  - {{key: modes.count, values: [\"5\", 5]}}\n")
    p = subprocess.run([sim, "sweep", quoted, "-q", "-o", os.path.join(work, "sweep")], capture_output=True, text=True,
                       timeout=120)
    rows = []
    if p.returncode == 0:
        with open(os.path.join(work, "sweep", "sweep.csv"), encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
    if [r.get("status") for r in rows] != ["input_error", "ok"] or "expected a number" not in rows[0].get("message", ""):
        problems.append(f"quoted sweep value: exit {p.returncode}, rows {rows}, stderr {p.stderr}")
    return finish(problems, work)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
