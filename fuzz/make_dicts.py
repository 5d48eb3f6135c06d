#!/usr/bin/env python3
"""Writes libFuzzer dictionaries of the input formats into OUTDIR (scripts/fuzz.sh runs it, so
they follow the readers): every lower-case identifier literal ("max_moment", "nonlinear",
SCOLE_NVP(count)) of each reader's sources, which holds its keys and enum names, as `key: `
and bare; plus YAML's syntax (or XML's, for the URDF) and edge-case numbers.

  fuzz/make_dicts.py ROOT OUTDIR   ->  OUTDIR/{model,scenario,sweep,urdf,set}.dict
"""
import pathlib
import re
import sys

LITERAL = re.compile(r'"([a-z_][a-zA-Z0-9_]{1,40})"')
NVP = re.compile(r'SCOLE_NVP\(([a-z_][a-zA-Z0-9_]*)\)')

# The files each reader takes its keys from.
MODEL = ["src/io/model_file.cpp", "src/io/urdf_reader.cpp", "include/scole/model/model_spec.hpp",
         "src/core/units.cpp"]
SCENARIO = ["src/sim/scenario/scenario_file.cpp", "include/scole/sim/scenario.hpp",
            "include/scole/sim/pictures.hpp", "src/sim/pictures/pictures_config.cpp",
            "include/scole/maneuver/maneuver_config.hpp", "include/scole/maneuver/actuation.hpp",
            "src/maneuver/maneuver_config.cpp", "src/maneuver/actuation.cpp",
            "include/scole/integrate/cvode_integrator.hpp", "include/scole/model/statics.hpp",
            "include/scole/model/load_station_config.hpp"]
SWEEP = ["src/sweep/sweep_file.cpp"]

YAML = ['": "', '"- "', '"["', '"]"', '"{"', '"}"', '", "', '"---"', '"..."', '"~"', '"null"',
        '"true"', '"false"', '"&a "', '"*a"', '"<<: "', '"!!str "', '"!!float "', '"|\\x0a"',
        '"#"', '"\\x0a  "', '"\\""', '"\'"', '"1e308"', '"-1e-308"', '"nan"', '".inf"', '"-.inf"',
        '"0x10"', '"1_000"', '"4.9e-324"', '"2147483648"', '"9223372036854775808"', '"-0"',
        '"0.0000000000000000000001"']
XML = ['"<robot name=\\"r\\">"', '"</robot>"', '"<link name=\\"a\\">"', '"</link>"',
       '"<joint name=\\"j\\" type=\\"fixed\\">"', '"</joint>"', '"<parent link=\\"a\\"/>"',
       '"<child link=\\"b\\"/>"', '"<origin xyz=\\"0 0 0\\" rpy=\\"0 0 0\\"/>"', '"<inertial>"',
       '"</inertial>"', '"<mass value=\\"1\\"/>"',
       '"<inertia ixx=\\"1\\" ixy=\\"0\\" ixz=\\"0\\" iyy=\\"1\\" iyz=\\"0\\" izz=\\"1\\"/>"',
       '"<visual>"', '"</visual>"', '"<geometry>"', '"</geometry>"',
       '"<mesh filename=\\"shuttle-plate.obj\\" scale=\\"1 1 1\\"/>"', '"<box size=\\"1 1 1\\"/>"',
       '"<material name=\\"m\\">"', '"<color rgba=\\"1 1 1 1\\"/>"', '"<collision>"',
       '"<axis xyz=\\"0 0 1\\"/>"', '"<limit lower=\\"0\\" upper=\\"1\\" effort=\\"1\\" velocity=\\"1\\"/>"',
       '"type=\\"revolute\\""', '"type=\\"continuous\\""', '"<?xml version=\\"1.0\\"?>"',
       '"<!DOCTYPE r [<!ENTITY e \\"x\\">]>"', '"&e;"', '"&amp;"', '"<![CDATA["', '"]]>"',
       '"<!--"', '"-->"', '"/>"', '"1e308"', '"nan"', '"inf"', '"-0"']


def keys(root, files):
    found = set()
    for f in files:
        text = (root / f).read_text(errors="replace")
        found.update(LITERAL.findall(text))
        found.update(NVP.findall(text))
    return sorted(found)


def write(path, keys_, extra, prefix=""):
    with open(path, "w") as out:
        for k in keys_:
            out.write(f'"{prefix}{k}: "\n"{k}"\n')
        for e in extra:
            out.write(e + "\n")


def main():
    root, outdir = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    outdir.mkdir(parents=True, exist_ok=True)
    model, scenario, sweep = keys(root, MODEL), keys(root, SCENARIO), keys(root, SWEEP)
    write(outdir / "model.dict", model, YAML)
    write(outdir / "scenario.dict", scenario, YAML)
    write(outdir / "sweep.dict", sorted(set(sweep) | set(scenario)), YAML)
    write(outdir / "urdf.dict", [], XML)
    # --set KEY=VALUE: the keys as path parts and values, the model's under model.
    with open(outdir / "set.dict", "w") as out:
        for k in scenario:
            out.write(f'"{k}"\n"{k}."\n"{k}="\n')
        for k in model:
            out.write(f'"model.{k}"\n')
        for e in YAML + ['"="', '"."', '"[0]"', '"\\x0a"', '"=null"', '"=[0, 1, 0]"', '"={a: 1}"']:
            out.write(e + "\n")
    for name in ["model", "scenario", "sweep", "urdf", "set"]:
        n = sum(1 for _ in open(outdir / f"{name}.dict"))
        print(f"make_dicts: {name}.dict {n} entries")


if __name__ == "__main__":
    main()
