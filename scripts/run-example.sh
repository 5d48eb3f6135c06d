#!/usr/bin/env bash
# Sets up everything on a fresh Debian 12 machine (as root), then runs the main job on the
# bundled SCOLE laboratory example and writes out/scole-lab/{summary.json,modes.csv}:
#   scripts/run-example.sh
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh > build.log 2>&1 || { tail -50 build.log; exit 1; }
build/apps/scole-sim data/configs/scole-lab.yaml -o out/scole-lab
echo "results: out/scole-lab/summary.json, out/scole-lab/modes.csv"
