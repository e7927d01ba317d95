#!/usr/bin/env bash
# The one entry point of the README's quick start.
#
#   bash scripts/dev.sh main   install what is missing, build, run the main job
#                              (`hallway demo`) on the embedded default worlds
#   bash scripts/dev.sh test   install what is missing, build, run the default
#                              test suite, then the unit tests under ASan/UBSan
#   bash scripts/dev.sh slow   the same set-up, then the slow end-to-end tests
#   bash scripts/dev.sh fuzz   the fuzz targets for 10 minutes each, one at a
#                              time (slow-fuzz; FUZZ_SECONDS changes it)
#   bash scripts/dev.sh build  install and build only
#
# Safe to re-run: packages already present are not reinstalled, builds are
# incremental. BUILD_DIR (default build) and JOBS (default nproc) may be set.
# `test` logs the wall-clock and CPU seconds of each step, and repeats them
# at the end ("[dev.sh] step times:").
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
build_dir="${BUILD_DIR:-build}"
asan_dir="${ASAN_BUILD_DIR:-build-asan}"
fuzz_dir="${FUZZ_BUILD_DIR:-build-fuzz}"
jobs="${JOBS:-$(nproc)}"

# Debian 12 packages the build and tests need (see README, "Dependencies").
packages=(
  build-essential cmake pkg-config git
  libeigen3-dev libopencv-dev libembree-dev libosmesa6-dev mesa-common-dev
  libassimp-dev assimp-utils libboost-dev nlohmann-json3-dev libcli11-dev
  libopencv-contrib-dev libpng-dev libgtest-dev libgmock-dev libbenchmark-dev librapidcheck-dev
  clang libclang-rt-14-dev libjs-chart.js
)

log() { printf '[dev.sh] %s\n' "$*" >&2; }

# children_cpu VAR: sets VAR to the CPU seconds (user + system) of this
# shell's finished children so far. `times` runs here, not in a $(...)
# subshell, whose children would not be ours.
cpu_file="$(mktemp)"
children_cpu() {
  times > "$cpu_file"  # second line: "0m1.234s 0m0.567s", the children's user and system
  printf -v "$1" '%s' "$(awk 'NR == 2 { t = 0; for (i = 1; i <= 2; i++) { m = $i; sub(/m.*/, "", m); x = $i; sub(/^[0-9]+m/, "", x); sub(/s$/, "", x); t += m * 60 + x }
    printf "%.0f", t }' "$cpu_file")"
}
# step NAME COMMAND...: runs COMMAND and logs its wall-clock and CPU
# seconds; the lines are repeated at the end (CI's step times).
step_times=()
step() {
  local name="$1"; shift
  local t0 c0 t1 c1
  t0="$(date +%s)"; children_cpu c0
  "$@"
  t1="$(date +%s)"; children_cpu c1
  step_times+=("$(printf '%-12s %5d s wall, %6d s CPU' "$name" $((t1 - t0)) $((c1 - c0)))")
  log "step ${step_times[-1]}"
}
print_step_times() {
  [ ${#step_times[@]} -gt 0 ] || return 0
  log "step times:"
  local line
  for line in "${step_times[@]}"; do log "  $line"; done
}
trap 'print_step_times; rm -f "$cpu_file"' EXIT

install_packages() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -eq 0 ]; then
    log "all ${#packages[@]} Debian packages present"
    return
  fi
  log "installing: ${missing[*]}"
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { log "not root and no sudo: install ${missing[*]} first"; exit 2; }
    sudo="sudo"
  fi
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

configure_and_build() {  # dir, extra cmake args..., then targets after --
  local dir="$1"; shift
  local args=() targets=()
  while [ $# -gt 0 ] && [ "$1" != "--" ]; do args+=("$1"); shift; done
  [ $# -gt 0 ] && shift
  targets=("$@")
  # Configure when the folder is new or its options changed since the last
  # configure (a changed option is applied, not silently ignored).
  local wanted
  wanted="$(printf '%s\n' -DCMAKE_BUILD_TYPE=Release "${args[@]}")"
  if [ ! -f "$dir/CMakeCache.txt" ] || [ "$(cat "$dir/.dev-sh-options" 2>/dev/null)" != "$wanted" ]; then
    log "configuring $dir"
    cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release "${args[@]}" >/dev/null
    printf '%s' "$wanted" > "$dir/.dev-sh-options"
  fi
  log "building $dir (${targets[*]:-all}) with $jobs jobs"
  if [ ${#targets[@]} -gt 0 ]; then
    cmake --build "$dir" -j "$jobs" --target "${targets[@]}"
  else
    cmake --build "$dir" -j "$jobs"
  fi
}

run_default_tests() {
  log "default test run (labels unit-*)"
  ctest --test-dir "$build_dir" -L '^unit-' --output-on-failure -j "$jobs" --timeout 600
}

# Tests that run llvmpipe (the OSMesa backend): its JIT is not instrumented
# and reports its own leaks, so they stay out of the sanitized run.
llvmpipe_tests='osmesa|Osmesa|RendererParity|BackendsAgree|RendererWorldsDeterminism|BothBackends'

build_sanitized() {
  # Every unit test that does not depend on llvmpipe (engine, worlds, sim,
  # renderer with Embree, the AOS properties, the rows, videos and report of
  # viz, the command line), under
  # AddressSanitizer + UndefinedBehaviorSanitizer.
  local targets=(hallway_engine_tests hallway_worlds_tests hallway_sim_tests hallway_renderer_tests hallway_property_tests
                 hallway_engine_stages_tests hallway_sweep_tests hallway_viz_tests hallway_cli_tests hallway)
  # -O1 -g1 (line tables: the sanitizers' stack traces keep file and line)
  # instead of RelWithDebInfo's -O2 -g: the same checks for about a third
  # less compile CPU (measured on three sources: 62.7 -> 39.8 CPU-seconds)
  # and smaller objects to link.
  configure_and_build "$asan_dir" -DHALLWAY_SANITIZE=ON -DHALLWAY_BUILD_BENCHMARKS=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" -- "${targets[@]}"
}

run_sanitized_tests() {
  log "unit tests under ASan/UBSan (without the llvmpipe tests)"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
  LSAN_OPTIONS="suppressions=$here/scripts/lsan.supp:print_suppressions=0" \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir "$asan_dir" -L '^unit-' -E "$llvmpipe_tests" --output-on-failure -j "$jobs" --timeout 900
}

fuzz_targets=(hallway_fuzz_seeds hallway_fuzz_world_spec hallway_fuzz_psm hallway_fuzz_aos hallway_fuzz_camera
              hallway_fuzz_truth hallway_fuzz_pose_text hallway_fuzz_cli_args hallway_fuzz_manifest hallway_fuzz_png)

build_fuzz_targets() {  # extra cmake args...
  # clang + libFuzzer (Debian's libclang-rt-14-dev), every library under
  # ASan/UBSan, at OSS-Fuzz's -O1 -gline-tables-only instead of
  # RelWithDebInfo's -O2 -g: about 14% less compile CPU (measured on two
  # sources: line2.cpp 20.1 -> 17.2 CPU-s, score.cpp 13.7 -> 11.8).
  configure_and_build "$fuzz_dir" -DCMAKE_CXX_COMPILER=clang++ -DHALLWAY_FUZZ=ON -DHALLWAY_BUILD_BENCHMARKS=OFF \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only -DNDEBUG" "$@" -- "${fuzz_targets[@]}"
}

run_fuzz_tests() {
  # Each reader's fuzz target for a few seconds (label unit-fuzz), once built.
  log "fuzz targets, a few seconds each (label unit-fuzz)"
  ctest --test-dir "$fuzz_dir" -L '^unit-fuzz' --output-on-failure -j "$jobs" --timeout 600
}

cmd="${1:-}"
case "$cmd" in
  main)
    install_packages
    configure_and_build "$build_dir" -- hallway
    "$build_dir/tools/hallway" demo
    ;;
  test)
    step packages install_packages
    step build configure_and_build "$build_dir"
    step tests run_default_tests
    step asan-build build_sanitized
    step asan-tests run_sanitized_tests
    # The fuzz build (clang, ASan/UBSan, about 70 files) adds minutes to CI;
    # HALLWAY_SKIP_FUZZ=1 leaves it out.
    if [ "${HALLWAY_SKIP_FUZZ:-0}" != 1 ]; then
      step fuzz-build build_fuzz_targets
      step fuzz-tests run_fuzz_tests
    fi
    ;;
  fuzz)
    install_packages
    build_fuzz_targets -DHALLWAY_FUZZ_LONG_SECONDS="${FUZZ_SECONDS:-600}"
    # One target at a time: each gets a whole core for its minutes (run in
    # parallel, they shared the cores and reported a fraction of the executions).
    ctest --test-dir "$fuzz_dir" -L '^slow-fuzz' --output-on-failure -j 1 --timeout 7200
    ;;
  slow)
    install_packages
    configure_and_build "$build_dir"
    ctest --test-dir "$build_dir" -L '^slow-' --output-on-failure -j "$jobs" --timeout 1800
    ;;
  build)
    install_packages
    configure_and_build "$build_dir"
    ;;
  *)
    echo "usage: bash scripts/dev.sh main|test|slow|fuzz|build" >&2
    exit 2
    ;;
esac
