#!/usr/bin/env bash
# Sweep throughput: quasi-modal 30-degree SCOLE rolls (data/configs/scole-roll30.yaml, the
# moment limit drawn uniformly in [10, 40] lb ft), cases per second with -j 1, -j 2 and two MPI
# ranks, and the sweep's own cost per case (case wall time minus the job's simulation.wall_time_s:
# loading the scenario, writing the files).
# Usage: bench/sweep_throughput.sh [CASES (default 200)] [BUILD_DIR (default build)]
set -euo pipefail
cd "$(dirname "$0")/.."
cases=${1:-200}
build=${2:-build}
sim="$build/apps/scole-sim"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/sweep.yaml" <<YAML
base: $PWD/data/configs/scole-roll30.yaml
parameters:
  - {key: maneuver.max_moment, uniform: [10, 40]}
samples: $cases
seed: 1
report: [simulation.wall_time_s]
YAML

measure() {  # label, command...
  local label=$1; shift
  rm -rf "$work/out"
  local t0 t1
  t0=$(date +%s.%N)
  "$@" sweep "$work/sweep.yaml" -q -o "$work/out" ${EXTRA:-}
  t1=$(date +%s.%N)
  python3 - "$label" "$t0" "$t1" "$cases" "$work/out/sweep.csv" <<'PY'
import csv, sys
label, t0, t1, n, table = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4]), sys.argv[5]
rows = list(csv.DictReader(open(table)))
ok = sum(r["status"] == "ok" for r in rows)
job = sum(float(r["simulation.wall_time_s"]) for r in rows) / len(rows)
case = sum(float(r["wall_time [s]"]) for r in rows) / len(rows)
print(f"{label:12s} {n} cases ({ok} ok) in {t1 - t0:6.2f} s: {n / (t1 - t0):6.1f} cases/s;"
      f" per case {1e3 * case:5.1f} ms, of which the job {1e3 * job:5.1f} ms, the sweep {1e3 * (case - job):4.1f} ms")
PY
}

EXTRA="-j 1" measure "-j 1" "$sim"
EXTRA="-j 2" measure "-j 2" "$sim"
if command -v mpiexec > /dev/null; then
  EXTRA="" measure "2 MPI ranks" mpiexec --allow-run-as-root --oversubscribe -n 2 "$sim"
fi
