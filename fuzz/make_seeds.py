#!/usr/bin/env python3
"""Builds the seed corpora of the harnesses in OUTDIR (scripts/fuzz.sh runs it): copies of the
repository's valid and invalid inputs (nothing is duplicated in git), a few --set arguments,
and a generated set of large inputs (8 KB to 64 KB: many keys, long strings, long numbers,
long lists) for the run with -max_len=65536.

  fuzz/make_seeds.py ROOT OUTDIR  ->  OUTDIR/{model,scenario,sweep,urdf,set}/   (short seeds)
                                      OUTDIR/large/{model,...}/                (large seeds)
"""
import pathlib
import shutil
import sys

# Where each harness's seeds come from (globs relative to the repository).
SOURCES = {
    "model": ["data/models/*.yaml", "data/models/invalid/*.yaml", "tests/cli/data/*model*.yaml"],
    "scenario": ["data/configs/*.yaml", "data/configs/invalid/*.yaml", "tests/cli/data/*.yaml"],
    "sweep": ["data/sweeps/*.yaml", "tests/cli/data/sweep-*.yaml"],
    "urdf": ["data/models/*.urdf", "data/models/invalid/*.urdf"],
}
# fuzz_set: the first byte picks the base scenario (0 roll30-actuators, 1 lab, 2 hub-slew45,
# 3 orbit, 4 roll30-sampled), each further line is one --set argument.
SET_SEEDS = [
    "0maneuver.max_moment=20", "0maneuver.angle_deg=30\nsimulation.duration=12",
    "0model.sections.mast.EI=1700", "0actuation.schemes[0].type=shuttle", "0output=null",
    "0simulation.solver={method: bdf, rtol: 1e-8}", "1modes.count=7", "1modes.preload=false",
    "1environment.gravity=standard", "2model.sections.boom.EI=6.09e7", "2output.plots=false",
    "2simulation.equations=nonlinear", "3environment.altitude=3e5\nenvironment.eccentricity=0.01",
    "4maneuver.after=null", "0simulation.export_matrices_at=[0, 1.5]",
    "0simulation.initial.angular_velocity=[0, 0, 0.1]", "2output.sensors[0].frame=[inertial]",
]


def copy_sources(root, outdir):
    for harness, globs in SOURCES.items():
        dest = outdir / harness
        dest.mkdir(parents=True, exist_ok=True)
        for pattern in globs:
            for src in sorted(root.glob(pattern)):
                rel = src.relative_to(root)
                shutil.copyfile(src, dest / str(rel).replace("/", "_"))
    dest = outdir / "set"
    dest.mkdir(parents=True, exist_ok=True)
    for i, text in enumerate(SET_SEEDS):
        (dest / f"set-{i:02d}").write_text(text)


def large_seeds(root, outdir):
    """Inputs past the 4-8 KB a quick fuzzer keeps to, each a real file's neighbour."""
    big = outdir / "large"
    for h in ["model", "scenario", "sweep", "urdf", "set"]:
        (big / h).mkdir(parents=True, exist_ok=True)
    hub = (root / "data/models/hub-two-booms.yaml").read_text()
    points = "".join(f"  p{i}: [{i * 0.001:.3f}, 0.6, 0]\n" for i in range(1500))
    (big / "model/many-points.yaml").write_text(hub.replace("points:\n", "points:\n" + points, 1))
    (big / "model/long-description.yaml").write_text(hub.replace("name: hub with two booms",
                                                                 "description: " + "d" * 30000, 1))
    (big / "model/long-comment.yaml").write_text("#" + "c" * 40000 + "\n" + hub)
    digits = "1." + "0" * 12000 + "1"
    (big / "model/long-number.yaml").write_text(hub.replace("mass: 500", "mass: " + digits, 1))
    roll = (root / "data/configs/scole-roll30.yaml").read_text()
    (big / "scenario/many-unknown-keys.yaml").write_text(roll + "".join(f"k{i}: {i}\n" for i in range(3000)))
    (big / "scenario/long-string.yaml").write_text(roll + "description: " + "s" * 30000 + "\n")
    (big / "scenario/deep-flow.yaml").write_text(roll + "x: " + "[" * 3000 + "]" * 3000 + "\n")
    sweep = (root / "data/sweeps/roll30-mmax-actuation.yaml").read_text()
    values = ", ".join(f"{10 + i * 0.01:.2f}" for i in range(3000))  # 3000 x 3 cases
    (big / "sweep/long-values.yaml").write_text(sweep.replace("values: [10, 20, 40]", f"values: [{values}]", 1))
    urdf = (root / "data/models/scole.urdf").read_text()
    links = "".join(f'<link name="l{i}"><inertial><mass value="0.1"/><inertia ixx="1e-3" ixy="0" ixz="0" '
                    f'iyy="1e-3" iyz="0" izz="1e-3"/></inertial></link><joint name="j{i}" type="fixed">'
                    f'<parent link="shuttle"/><child link="l{i}"/><origin xyz="{i * 0.01} 0 0"/></joint>\n'
                    for i in range(200))
    (big / "urdf/many-links.urdf").write_text(urdf.replace("</robot>", links + "</robot>", 1))
    (big / "set/long-value").write_text("2output.sensors[0].name=" + "n" * 20000)
    rows = ", ".join(f"[{i * 0.01:.2f}, {i * 0.001:.3f}]" for i in range(2000))
    (big / "set/long-list").write_text("0simulation.export_matrices_at=[" +
                                       ", ".join(str(i) for i in range(3000)) + "]\nmaneuver.x=[" + rows + "]")


def main():
    root, outdir = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    copy_sources(root, outdir)
    large_seeds(root, outdir)
    for h in ["model", "scenario", "sweep", "urdf", "set"]:
        n = len(list((outdir / h).iterdir()))
        m = len(list((outdir / "large" / h).iterdir()))
        print(f"make_seeds: {h}: {n} seeds, {m} large")


if __name__ == "__main__":
    main()
