#!/usr/bin/env bash
# Re-records tests/golden/outputs.sha256 with the scole-sim of BUILD_DIR (default: build), for
# a change that is meant to change outputs. Inspect the diff of what changed before committing.
#   tests/golden/record.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
rm -f tests/golden/outputs.sha256
for c in data/configs/*.yaml tests/cli/data/*-space.yaml tests/cli/data/*-lab.yaml; do
  for kind in run print; do
    python3 tests/golden/check_golden.py --sim "$build/apps/scole-sim" --repo . --work "$work/x" \
      --manifest tests/golden/outputs.sha256 --update "$kind:$c"
  done
done
for s in data/sweeps/*.yaml; do
  python3 tests/golden/check_golden.py --sim "$build/apps/scole-sim" --repo . --work "$work/x" \
    --manifest tests/golden/outputs.sha256 --update "sweep:$s"
done
