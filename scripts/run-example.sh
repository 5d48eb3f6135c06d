#!/usr/bin/env bash
# Sets up everything on a fresh Debian 12 machine (as root), then runs the main jobs on the
# bundled SCOLE examples:
#   out/scole-lab/     the laboratory article: mass properties, static equilibrium, natural modes
#                      beside the paper's Tables 3-4 (summary.json, modes.csv);
#   out/scole-roll30/  the paper's 30-degree roll (Sec. VIII, Figs. 4-7) with three actuation
#                      schemes compared: summary.json, history.csv, time-lapses, plots, frames,
#                      ParaView series.
#   scripts/run-example.sh
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh > build.log 2>&1 || { tail -50 build.log; exit 1; }
build/apps/scole-sim data/configs/scole-lab.yaml -o out/scole-lab
build/apps/scole-sim data/configs/scole-roll30-actuators.yaml -o out/scole-roll30
echo "results: out/scole-lab/{summary.json,modes.csv}"
echo "         out/scole-roll30/{summary.json,history.csv,timelapse-*.png,plot-*.png,frame-*.png,motion-*.pvd}"
