#!/usr/bin/env bash
# Builds the libFuzzer harnesses of the input readers (fuzz/, clang-14, ASan + UBSan) and runs
# each for a bounded time; exit 1 if any harness found a crash, a sanitizer report, a leak, a
# timeout or an out-of-memory input (the reproducer stays in OUT/<harness>/crashes/).
#
#   scripts/fuzz.sh [SECONDS] [HARNESS...]      (docs/testing.md, fuzz/README.md)
#
# SECONDS per harness (default $FUZZ_TIME, else 60): two thirds with the short inputs a quick
# fuzzer prefers (-max_len=8192: libFuzzer's default would be the largest file of the corpus,
# which keeps the long pass's inputs), one third with -max_len=65536 and generated large seeds
# (fuzz/make_seeds.py), continuing from the first pass's corpus. HARNESS: model scenario
# sweep urdf set (default: all).
# Environment: BUILD_DIR (build-fuzz), FUZZ_OUT (out-fuzz: corpora, logs, crashes; kept between
# runs, so a corpus grows), FUZZ_PARALLEL (2 harnesses at a time), FUZZ_TIMEOUT (30 s per
# input), FUZZ_RSS_MB (2048), SKIP_BUILD=1 (BUILD_DIR is built already: .ci/run), JOBS (build
# jobs, default nproc), CXX (clang++-14 when BUILD_DIR is configured here).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
secs=${1:-${FUZZ_TIME:-60}}
[ $# -gt 0 ] && shift
harnesses=("$@")
[ ${#harnesses[@]} -gt 0 ] || harnesses=(model scenario sweep urdf set)
build=${BUILD_DIR:-build-fuzz}
out=${FUZZ_OUT:-out-fuzz}
parallel=${FUZZ_PARALLEL:-2}
case "$secs" in ''|*[!0-9]*) echo "fuzz.sh: SECONDS must be a whole number, got '$secs'" >&2; exit 2;; esac

if [ "${SKIP_BUILD:-0}" != 1 ]; then
  if [ ! -f "$build/CMakeCache.txt" ]; then
    launcher=()
    command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
    cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="${CXX:-clang++-14}" \
      -DSCOLE_FUZZ=ON -DSCOLE_BUILD_BENCH=OFF "${launcher[@]}" > "$build.configure.log" 2>&1 \
      || { cat "$build.configure.log"; exit 1; }
  fi
  start=$(date +%s)
  cmake --build "$build" --target fuzzers -j "${JOBS:-$(nproc)}" > "$build.log" 2>&1 || { tail -60 "$build.log"; exit 1; }
  echo "fuzz.sh: built the harnesses in $build in $(( $(date +%s) - start )) s"
fi

mkdir -p "$out"
out=$(cd "$out" && pwd)
rm -rf "$out/seeds" "$out/dicts"
python3 fuzz/make_seeds.py "$root" "$out/seeds" > /dev/null
python3 fuzz/make_dicts.py "$root" "$out/dicts" > /dev/null
stamp="$out/.run-start"
touch "$stamp"
export LSAN_OPTIONS=suppressions=$root/tests/render/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}

# run_pass HARNESS PASS SECONDS SEED_DIR... -- LIBFUZZER_FLAGS...
run_pass() {
  local h=$1 pass=$2 t=$3 dirs=()
  shift 3
  while [ "$1" != "--" ]; do dirs+=("$1"); shift; done
  shift
  local d="$out/$h"
  mkdir -p "$d/corpus" "$d/crashes"
  set +e
  # A wall-clock bound over libFuzzer's own: after an out-of-memory report ASan's memory profile
  # of a 2 GB heap took more than 13 minutes (exit 124 or 137 then: reported below, no hang).
  timeout -k 10 $(( t + 120 )) "$build/fuzz/fuzz_$h" "$d/corpus" "${dirs[@]}" -dict="$out/dicts/$h.dict" -max_total_time="$t" \
    -timeout="${FUZZ_TIMEOUT:-30}" -rss_limit_mb="${FUZZ_RSS_MB:-2048}" -artifact_prefix="$d/crashes/" \
    -print_final_stats=1 "$@" > "$d/$pass.log" 2>&1
  echo $? > "$d/$pass.rc"
  set -e
}
# fuzz_one HARNESS: the short pass, then the long one.
fuzz_one() {
  local h=$1 short=$(( secs * 2 / 3 ))
  run_pass "$h" short "$short" "$out/seeds/$h" -- -max_len=8192
  run_pass "$h" long $(( secs - short )) "$out/seeds/$h" "$out/seeds/large/$h" -- -max_len=65536 -len_control=0
}
# stats HARNESS PASS: one line of the pass's log.
stats() {
  local log="$out/$1/$2.log" last execs eps
  last=$(grep -E '^#[0-9]+.*cov:' "$log" | tail -1 || true)
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  eps=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  printf '%-9s %-5s execs %-8s exec/s %-6s cov %-6s ft %-7s corpus %-5s rc %s\n' "$1" "$2" \
    "${execs:-?}" "${eps:-?}" "$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<< "$last")" \
    "$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<< "$last")" \
    "$(sed -n 's/.* corp: \([0-9]*\).*/\1/p' <<< "$last")" "$(cat "$out/$1/$2.rc")"
}

echo "fuzz.sh: ${harnesses[*]}: $secs s each, $parallel at a time (logs, corpora, crashes: $out)"
start=$(date +%s)
running=0
for h in "${harnesses[@]}"; do
  [ -x "$build/fuzz/fuzz_$h" ] || { echo "fuzz.sh: no harness $build/fuzz/fuzz_$h" >&2; exit 2; }
  if [ "$running" -ge "$parallel" ]; then wait -n || true; running=$((running - 1)); fi
  fuzz_one "$h" &
  running=$((running + 1))
done
wait
echo "fuzz.sh: fuzzed for $(( $(date +%s) - start )) s"
failed=0
for h in "${harnesses[@]}"; do
  stats "$h" short
  stats "$h" long
  mapfile -t found < <(find "$out/$h/crashes" -type f -newer "$stamp" | sort)
  for f in "${found[@]}"; do
    echo "  CRASH $h: $f"
    echo "    reproduce: $build/fuzz/fuzz_$h $f"
    grep -m1 -E 'ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|runtime error|deadly signal|terminate called' \
      "$out/$h/short.log" "$out/$h/long.log" | sed 's/^/    /' || true
  done
  [ ${#found[@]} -eq 0 ] || failed=1
  for pass in short long; do
    rc=$(cat "$out/$h/$pass.rc")
    if [ "$rc" != 0 ] && [ ${#found[@]} -eq 0 ]; then
      echo "  FAILED $h $pass (exit $rc, no reproducer): tail of $out/$h/$pass.log"
      tail -20 "$out/$h/$pass.log" | sed 's/^/    /'
      failed=1
    fi
  done
done
[ "$failed" = 0 ] && echo "fuzz.sh: no crash" || echo "fuzz.sh: CRASHES FOUND (reproducers above)"
exit "$failed"
