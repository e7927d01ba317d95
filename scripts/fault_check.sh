#!/usr/bin/env bash
# Faults a sequence render must survive without a folder that lies (issue 15):
#
#   bash scripts/fault_check.sh [HALLWAY_BINARY] [WORK_DIR]
#
# 1. kill -9 of `hallway render --route` at 20 moments drawn with a fixed
#    seed over the render's measured duration, half into a new folder and
#    half replacing a complete sequence with --force (the case where a stale
#    manifest could survive); after each, `hallway truth SEQ --frame 0` must
#    refuse the folder unless the render had finished.
# 2. A full disk at 10 sizes (a tmpfs of 64 KiB to 4 MiB; needs root and
#    mount permission, else this part is skipped and says so): the render
#    must exit 3 with one line on stderr naming a file, and the folder must
#    be refused; `gen --format glb|obj|ply` likewise.
# Prints one line per trial and a summary; exits 1 if any incomplete folder
# was accepted or any failure was not one line with exit 3.
set -uo pipefail
B="${1:-build/tools/hallway}"
W="${2:-$(mktemp -d /tmp/hallway_faults.XXXXXX)}"
B="$(cd "$(dirname "$B")" && pwd)/$(basename "$B")"
mkdir -p "$W"
RANDOM=20261216
"$B" gen --layout T --seed 3 --out "$W/t" >/dev/null || exit 2
render=("$B" render "$W/t/world.json" --route auto --width 160 --height 66)

accepted_incomplete=0 bad_failures=0 trials=0

# How long a whole render takes here.
t0=$(date +%s%N)
"${render[@]}" --max-frames 80 --out "$W/full" >/dev/null 2>&1 || { echo "the reference render failed"; exit 2; }
t1=$(date +%s%N)
duration_ms=$(( (t1 - t0) / 1000000 ))
echo "reference render: ${duration_ms} ms"

for k in $(seq 1 20); do
  seq="$W/kill-$k"
  rm -rf "$seq"
  mode=new
  if [ $((k % 2)) -eq 0 ]; then
    cp -r "$W/full" "$seq"  # a complete sequence, replaced with --force
    mode=force
  fi
  # Over the render's span; a replacement (half the frames) from the measured
  # start-up (world and renderer, before it touches the folder) on.
  if [ "$mode" = force ]; then delay_ms=$(( duration_ms / 4 + RANDOM % (duration_ms / 2 + 1) ))
  else delay_ms=$(( RANDOM % (duration_ms + 1) )); fi
  if [ "$mode" = force ]; then "${render[@]}" --max-frames 40 --force --out "$seq" >/dev/null 2>&1 &
  else "${render[@]}" --max-frames 80 --out "$seq" >/dev/null 2>&1 & fi
  pid=$!
  sleep "$(printf '%d.%03d' $((delay_ms / 1000)) $((delay_ms % 1000)))"
  kill -9 "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null; status=$?
  finished=$([ "$status" -eq 0 ] && echo yes || echo no)
  "$B" truth "$seq" --frame 0 >/dev/null 2>"$W/err.txt"; read_status=$?
  verdict=ok
  if [ "$finished" = no ] && [ "$read_status" -eq 0 ]; then
    # Accepted although the render was killed: only right if the kill came
    # before the render touched the folder (the old sequence, byte for byte).
    if [ "$mode" = force ] && diff -r -q "$W/full" "$seq" >/dev/null; then verdict="ok (killed before it touched the old sequence)"
    else verdict=ACCEPTED-INCOMPLETE; accepted_incomplete=$((accepted_incomplete + 1)); fi
  fi
  if [ "$finished" = yes ] && [ "$read_status" -ne 0 ]; then verdict=REFUSED-COMPLETE; bad_failures=$((bad_failures + 1)); fi
  trials=$((trials + 1))
  printf 'kill %2d (%s) at %5d ms: render %s (exit %d), reader exit %d: %s  %s\n' "$k" "$mode" "$delay_ms" \
    "$([ "$finished" = yes ] && echo finished || echo killed)" "$status" "$read_status" "$verdict" "$(head -c 160 "$W/err.txt")"
done

# A full disk at 10 sizes.
mnt="$W/disk"
mkdir -p "$mnt"
if [ "$(id -u)" -eq 0 ] && mount -t tmpfs -o size=64k tmpfs "$mnt" 2>/dev/null; then
  umount "$mnt"
  for kib in 64 128 256 384 512 768 1024 1536 2048 4096; do
    mount -t tmpfs -o size=${kib}k tmpfs "$mnt"
    "${render[@]}" --max-frames 80 --out "$mnt/seq" >/dev/null 2>"$W/err.txt"; status=$?
    lines=$(grep -vc '^sequence: ' "$W/err.txt")  # beside the progress lines
    "$B" truth "$mnt/seq" --frame 0 >/dev/null 2>/dev/null; read_status=$?
    verdict=ok
    if [ "$status" -ne 0 ] && [ "$read_status" -eq 0 ]; then verdict=ACCEPTED-INCOMPLETE; accepted_incomplete=$((accepted_incomplete + 1)); fi
    if [ "$status" -ne 0 ] && { [ "$status" -ne 3 ] || [ "$lines" -ne 1 ]; }; then verdict="BAD-FAILURE"; bad_failures=$((bad_failures + 1)); fi
    trials=$((trials + 1))
    printf 'disk %4d KiB: render exit %d (%d line), reader exit %d: %s  %s\n' "$kib" "$status" "$lines" "$read_status" "$verdict" \
      "$(grep -v '^sequence: ' "$W/err.txt" | head -c 160)"
    for format in glb obj ply; do
      rm -rf "$mnt"/*
      dd if=/dev/zero of="$mnt/fill" bs=1k count=$((kib - 48)) 2>/dev/null  # leave about 48 KiB
      "$B" gen --layout T --seed 3 --format "$format" --out "$mnt/w" >/dev/null 2>"$W/err.txt"; status=$?
      lines=$(wc -l < "$W/err.txt")
      mesh_left=$([ -e "$mnt/w/world.$format" ] && echo yes || echo no)
      verdict=ok
      if [ "$status" -ne 0 ] && { [ "$status" -ne 3 ] || [ "$lines" -ne 1 ] || [ "$mesh_left" = yes ]; }; then verdict=BAD-FAILURE; bad_failures=$((bad_failures + 1)); fi
      printf '  gen --format %s on %4d KiB (about 48 KiB free): exit %d (%d line), mesh left: %s: %s  %s\n' "$format" "$kib" "$status" "$lines" \
        "$mesh_left" "$verdict" "$(head -c 140 "$W/err.txt")"
    done
    umount "$mnt"
  done
else
  echo "full disk: skipped (needs root and permission to mount a tmpfs)"
fi

echo "summary: $trials trials, $accepted_incomplete incomplete folders accepted, $bad_failures failures not reported as one line with exit 3"
[ "$accepted_incomplete" -eq 0 ] && [ "$bad_failures" -eq 0 ]
