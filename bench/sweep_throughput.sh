#!/usr/bin/env bash
# Sweep throughput: quasi-modal 30-degree SCOLE rolls (data/configs/scole-roll30.yaml, the
# moment limit drawn uniformly in [10, 40] lb ft), with -j 1, -j 2 and two MPI ranks: cases per
# second of wall time, cases per CPU-second (per core, robust on a shared machine), and the
# sweep's own cost per case (case wall time minus the job's simulation.wall_time_s: loading the
# scenario, printing its config, writing the files).
# Usage: bench/sweep_throughput.sh [CASES (default 200)] [BUILD_DIR (default build)]
set -euo pipefail
cd "$(dirname "$0")/.."
cases=${1:-200}
build=${2:-build}
sim="$PWD/$build/apps/scole-sim"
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
runs=("-j 1|$sim sweep $work/sweep.yaml -q -j 1 -o $work/out"
      "-j 2|$sim sweep $work/sweep.yaml -q -j 2 -o $work/out")
if command -v mpiexec > /dev/null; then
  runs+=("2 MPI ranks|mpiexec --allow-run-as-root --oversubscribe -n 2 $sim sweep $work/sweep.yaml -q -o $work/out")
fi
python3 - "$work/out" "$cases" "${runs[@]}" <<'PY'
import csv, resource, shutil, subprocess, sys, time
out, n = sys.argv[1], int(sys.argv[2])
print(f"{'run':12s} {'cases/s':>8s} {'cases/CPU-s':>11s} {'ms/case':>8s} {'job ms':>7s} {'sweep ms':>8s}")
for spec in sys.argv[3:]:
    label, command = spec.split("|", 1)
    shutil.rmtree(out, ignore_errors=True)
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run(command.split(), check=True)
    wall = time.perf_counter() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
    rows = list(csv.DictReader(open(f"{out}/sweep.csv")))
    assert len(rows) == n and all(r["status"] == "ok" for r in rows)
    job = sum(float(r["simulation.wall_time_s"]) for r in rows) / n
    case = sum(float(r["wall_time [s]"]) for r in rows) / n
    print(f"{label:12s} {n / wall:8.1f} {n / cpu:11.1f} {1e3 * case:8.1f} {1e3 * job:7.1f} {1e3 * (case - job):8.1f}")
PY
