#!/usr/bin/env bash
# The fuzzers for an hour each (the closing run of issue 15): scripts/fuzz.sh with 3600 s per
# harness (40 min of short inputs, 20 min with -max_len=65536), two at a time, so the five take
# three hours of wall time on two cores. Same output, exit status and reproducers as
# scripts/fuzz.sh (docs/testing.md, "Fuzzing").
#   bench/fuzz-long.sh [HARNESS...]          FUZZ_LONG_TIME=SECONDS to change the hour
set -euo pipefail
exec "$(dirname "$0")/../scripts/fuzz.sh" "${FUZZ_LONG_TIME:-3600}" "$@"
