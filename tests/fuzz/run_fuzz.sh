#!/usr/bin/env bash
# One fuzz target for a while (CTest fuzz.* tests, tests/fuzz/CMakeLists.txt):
#   run_fuzz.sh TARGET_BINARY SEEDS_BINARY WORK_DIR NAME SECONDS
# Writes the seed corpus (hallway_fuzz_seeds) into WORK_DIR/seeds if it is
# not there, then runs libFuzzer for SECONDS on WORK_DIR/corpus-NAME (kept
# between runs, so each run goes on from the last) with the seeds. Exit 0
# only when libFuzzer found no crash, hang, leak or sanitizer report; a
# finding is saved as WORK_DIR/finding-NAME-* and named on stderr.
set -euo pipefail
bin="$1" seeds_bin="$2" work="$3" name="$4" seconds="$5"
mkdir -p "$work"
if [ ! -d "$work/seeds/$name" ]; then  # each target writes its own (CTest runs them in parallel)
  tmp="$work/seeds.$$"
  rm -rf "$tmp" && "$seeds_bin" "$tmp" && mkdir -p "$work/seeds" && mv "$tmp/$name" "$work/seeds/$name" && rm -rf "$tmp"
fi
mkdir -p "$work/corpus-$name"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"
"$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
  -artifact_prefix="$work/finding-$name-" "$work/corpus-$name" "$work/seeds/$name" 2>"$work/log-$name.txt" || {
  tail -40 "$work/log-$name.txt" >&2
  echo "fuzz $name: finding saved under $work/finding-$name-*" >&2
  exit 1
}
grep -E "stat::number_of_executed_units|stat::peak_rss_mb|cov:" "$work/log-$name.txt" | tail -4 >&2
