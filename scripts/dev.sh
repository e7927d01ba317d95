#!/usr/bin/env bash
# The one entry point of the README's quick start.
#
#   bash scripts/dev.sh main   install what is missing, build, run the main job
#                              (`hallway demo`) on the embedded default worlds
#   bash scripts/dev.sh test   install what is missing, build, run the default
#                              test suite, then the unit tests under ASan/UBSan
#                              and the fuzz targets for a few seconds each
#   bash scripts/dev.sh slow   the same set-up, then the slow end-to-end tests
#   bash scripts/dev.sh fuzz   the fuzz targets for 10 minutes each, one at a
#                              time (slow-fuzz; FUZZ_SECONDS changes it)
#   bash scripts/dev.sh build  install and build only
#
# Safe to re-run: packages already present are not reinstalled, builds are
# incremental. BUILD_DIR (default build), ASAN_BUILD_DIR (default
# build-asan) and JOBS (default nproc) may be set. New build folders use
# Ninja (CMAKE_GENERATOR, if set, wins); a folder keeps the generator it
# was configured with. `test` names each step as it starts and prints the
# wall-clock and CPU seconds of every step at the end ("[dev.sh] step
# times:"), also when a step fails.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
build_dir="${BUILD_DIR:-build}"
asan_dir="${ASAN_BUILD_DIR:-build-asan}"
jobs="${JOBS:-$(nproc)}"
export CMAKE_GENERATOR="${CMAKE_GENERATOR:-Ninja}"

# Debian 12 packages the build and tests need (see README, "Dependencies").
packages=(
  build-essential cmake ninja-build pkg-config git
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
# step NAME COMMAND...: names the step and runs COMMAND; its wall-clock and
# CPU seconds are kept for the table print_step_times writes at exit (a
# step that fails is in it too, marked FAILED).
step_times=()
step_name="" step_t0=0 step_c0=0 total_t0="$(date +%s)"
step() {
  step_name="$1"; shift
  log "step $step_name"
  step_t0="$(date +%s)"; children_cpu step_c0
  "$@"
  end_step ""
}
end_step() {  # mark: "" or FAILED
  local t1 c1
  t1="$(date +%s)"; children_cpu c1
  step_times+=("$(printf '%-12s %5d s wall, %6d s CPU%s' "$step_name" $((t1 - step_t0)) $((c1 - step_c0)) "${1:+  $1}")")
  step_name=""
}
print_step_times() {
  [ -z "$step_name" ] || end_step FAILED
  [ ${#step_times[@]} -gt 0 ] || return 0
  local line c
  children_cpu c
  log "step times:"
  for line in "${step_times[@]}"; do log "  $line"; done
  log "  $(printf '%-12s %5d s wall, %6d s CPU' total $(($(date +%s) - total_t0)) "$c")"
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

# check_disk NEED_MB DIR...: stops, saying what to do, when the file system
# of the build folders has less free space than NEED_MB less what those
# folders already hold (a full disk otherwise stops the build midway with
# "No space left on device"). Measured from a clean clone on 2026-12-25:
# build 651 MB, build-asan 882 MB. HALLWAY_SKIP_DISK_CHECK=1 skips it.
check_disk() {
  local need_mb="$1"; shift
  [ "${HALLWAY_SKIP_DISK_CHECK:-0}" = 1 ] && return 0
  local held_kb=0 d probe="$1"
  for d in "$@"; do
    [ -d "$d" ] && held_kb=$((held_kb + $(du -sk "$d" | awk '{ print $1 }')))
  done
  while [ ! -d "$probe" ]; do probe="$(dirname "$probe")"; done
  local free_kb
  free_kb="$(df -Pk "$probe" | awk 'NR == 2 { print $4 }')"
  local want_kb=$((need_mb * 1024 - held_kb))
  if [ "$want_kb" -gt 0 ] && [ "$free_kb" -lt "$want_kb" ]; then
    log "only $((free_kb / 1024)) MB free on the file system of $probe; this needs about $((want_kb / 1024)) MB more"
    log "(the build folders $* take about $need_mb MB in all): free some space, or set BUILD_DIR / ASAN_BUILD_DIR"
    log "to folders on a larger disk (HALLWAY_SKIP_DISK_CHECK=1 skips this check)"
    exit 3
  fi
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

# The sanitized build: one clang build, every library and test under
# AddressSanitizer + UndefinedBehaviorSanitizer with libFuzzer's coverage
# (-DHALLWAY_FUZZ=ON), serving both the unit tests and the fuzz targets
# (two builds before, gcc for the tests and clang for the fuzz targets, so
# the libraries were compiled under the sanitizers twice). OSS-Fuzz's
# -O1 -gline-tables-only: line tables are enough for the sanitizers' stack
# traces. Only the targets its tests run (no benchmarks).
sanitized_test_targets=(hallway_engine_tests hallway_worlds_tests hallway_sim_tests hallway_renderer_tests
                        hallway_property_tests hallway_engine_stages_tests hallway_run_tests hallway_sweep_tests
                        hallway_viz_tests hallway_cli_tests hallway)
fuzz_targets=(hallway_fuzz_seeds hallway_fuzz_world_spec hallway_fuzz_psm hallway_fuzz_aos hallway_fuzz_camera
              hallway_fuzz_truth hallway_fuzz_pose_text hallway_fuzz_cli_args hallway_fuzz_manifest hallway_fuzz_png)

build_sanitized() {  # targets...
  configure_and_build "$asan_dir" -DCMAKE_CXX_COMPILER=clang++ -DHALLWAY_FUZZ=ON -DHALLWAY_BUILD_BENCHMARKS=OFF \
    -DHALLWAY_FUZZ_LONG_SECONDS="${FUZZ_SECONDS:-600}" \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only -DNDEBUG" -- "$@"
}

run_sanitized_tests() {
  # Every unit test that does not run llvmpipe: engine, worlds, sim, the
  # Embree renderer, the AOS properties, the engine's stages, run, the
  # sweep, viz and the command line (the sanitized binary).
  log "unit tests under ASan/UBSan (without the llvmpipe tests)"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
  LSAN_OPTIONS="suppressions=$here/scripts/lsan.supp:print_suppressions=0" \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir "$asan_dir" -L '^unit-' -LE '^unit-fuzz' -E "$llvmpipe_tests" --output-on-failure -j "$jobs" --timeout 900
}

run_fuzz_tests() {
  # Each reader's fuzz target for a few seconds (label unit-fuzz).
  log "fuzz targets, a few seconds each (label unit-fuzz)"
  ctest --test-dir "$asan_dir" -L '^unit-fuzz' --output-on-failure -j "$jobs" --timeout 600
}

cmd="${1:-}"
case "$cmd" in
  main)
    install_packages
    check_disk 1024 "$build_dir"
    configure_and_build "$build_dir" -- hallway
    "$build_dir/tools/hallway" demo
    ;;
  test)
    step packages install_packages
    check_disk 2048 "$build_dir" "$asan_dir"
    step build configure_and_build "$build_dir"
    step tests run_default_tests
    # HALLWAY_SKIP_FUZZ=1 leaves the fuzz targets out (their 11 sources and
    # links, and their run).
    if [ "${HALLWAY_SKIP_FUZZ:-0}" != 1 ]; then
      step asan-build build_sanitized "${sanitized_test_targets[@]}" "${fuzz_targets[@]}"
      step asan-tests run_sanitized_tests
      step fuzz-tests run_fuzz_tests
    else
      step asan-build build_sanitized "${sanitized_test_targets[@]}"
      step asan-tests run_sanitized_tests
    fi
    ;;
  fuzz)
    install_packages
    check_disk 1024 "$asan_dir"
    build_sanitized "${fuzz_targets[@]}"
    # One target at a time: each gets a whole core for its minutes (run in
    # parallel, they shared the cores and reported a fraction of the executions).
    ctest --test-dir "$asan_dir" -L '^slow-fuzz' --output-on-failure -j 1 --timeout 7200
    ;;
  slow)
    install_packages
    check_disk 1024 "$build_dir"
    configure_and_build "$build_dir"
    ctest --test-dir "$build_dir" -L '^slow-' --output-on-failure -j "$jobs" --timeout 1800
    ;;
  build)
    install_packages
    check_disk 1024 "$build_dir"
    configure_and_build "$build_dir"
    ;;
  *)
    echo "usage: bash scripts/dev.sh main|test|slow|fuzz|build" >&2
    exit 2
    ;;
esac
