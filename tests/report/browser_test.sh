#!/usr/bin/env bash
# The report page in a real browser (CTest report.PageLoadsInHeadlessChromium,
# label slow-report): a short engine run is scored and reported, then
# Debian's chromium (installed here when missing and run as root) loads the
# page headless from file://, dumps its DOM and takes a screenshot. Passes
# when the page's script finished (data-report-ready="1") without a
# JavaScript error, drew its charts, and every gallery image loaded.
#   usage: browser_test.sh HALLWAY_BINARY [WORK_DIR]
set -euo pipefail
hallway=$1
work=${2:-$(mktemp -d /tmp/hallway_report_browser.XXXXXX)}
mkdir -p "$work"
fail() { echo "browser_test: FAIL: $*" >&2; exit 1; }

if ! command -v chromium > /dev/null; then
  if [ "$(id -u)" = 0 ]; then
    echo "browser_test: installing Debian's chromium" >&2
    DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends chromium > "$work/apt.log" 2>&1 || fail "apt-get install chromium (see $work/apt.log)"
  else
    fail "chromium is not installed and this is not root (apt-get install chromium)"
  fi
fi

"$hallway" gen --layout T --seed 3 --out "$work/t" > /dev/null
"$hallway" render "$work/t/world.json" --route auto --width 241 --height 100 --max-frames 40 --out "$work/t/sequence" > /dev/null
"$hallway" run "$work/t/sequence" --out "$work/t/run" --quiet > /dev/null
"$hallway" eval "$work/t/sequence" "$work/t/run" > /dev/null
"$hallway" report "$work/t/run" --out "$work/report" --gallery 3 --quiet

gallery=$(ls "$work/report/frames" | wc -l)
[ "$gallery" -ge 1 ] || fail "the gallery is empty"
url="file://$work/report/index.html"
flags=(--headless --no-sandbox --disable-gpu --no-first-run --disable-extensions --allow-file-access-from-files --virtual-time-budget=15000)
chromium "${flags[@]}" --enable-logging=stderr --v=0 --dump-dom "$url" > "$work/dom.html" 2> "$work/console.log" || fail "chromium --dump-dom failed (see $work/console.log)"
chromium "${flags[@]}" --window-size=1400,2400 --screenshot="$work/screenshot.png" "$url" > /dev/null 2>> "$work/console.log" || fail "chromium --screenshot failed"

grep -q 'data-report-ready="1"' "$work/dom.html" || fail "the page's script did not finish (no data-report-ready=\"1\" in $work/dom.html)"
if grep -q 'data-js-errors' "$work/dom.html"; then fail "JavaScript errors on the page"; fi
if grep -E 'Uncaught|Failed to load resource' "$work/console.log"; then fail "errors on the console (see $work/console.log)"; fi
charts=$(grep -o 'data-charts="[0-9]*"' "$work/dom.html" | grep -o '[0-9]\+')
images=$(grep -o 'data-images="[0-9]*"' "$work/dom.html" | grep -o '[0-9]\+')
canvases=$(grep -o '<canvas' "$work/dom.html" | wc -l)
# accuracy per world + 2 bins, one timeline, 3 error histograms, the stage times.
[ "${charts:-0}" -ge 8 ] || fail "only ${charts:-0} charts drawn"
[ "$canvases" -eq "$charts" ] || fail "$canvases canvases for $charts charts"
[ "${images:-0}" -eq "$gallery" ] || fail "${images:-0} of $gallery gallery images loaded"
grep -q '92.18%' "$work/dom.html" || fail "no headline beside the seed's 92.18%"
[ -s "$work/screenshot.png" ] || fail "no screenshot"
size=$(stat -c %s "$work/screenshot.png")
[ "$size" -gt 30000 ] || fail "the screenshot is nearly empty ($size bytes)"
echo "browser_test: ok: $charts charts, $images of $gallery images loaded, screenshot $work/screenshot.png ($size bytes)"
