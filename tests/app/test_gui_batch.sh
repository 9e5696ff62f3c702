#!/usr/bin/env bash
# The desktop application in batch use: a screenshot of a file it cannot open ends at once with
# an error (no dialog waits for a click), and --help and --version answer without a display.
set -u
gui="$1"
fail=0
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

start=$(date +%s)
timeout 60 "$gui" /nonexistent/project.json --screenshot "$out/shot.png" >"$out/log" 2>&1
status=$?
took=$(( $(date +%s) - start ))
if [ "$status" -ne 1 ]; then
  echo "FAIL: a screenshot of a missing file exits with $status (1 expected; 124 is a hang), after ${took} s"; fail=1
fi
grep -q "cannot open /nonexistent/project.json" "$out/log" || { echo "FAIL: no error on stderr:"; cat "$out/log"; fail=1; }
[ ! -e "$out/shot.png" ] || { echo "FAIL: a screenshot was written"; fail=1; }

for option in --help --version; do
  if ! env -u DISPLAY -u WAYLAND_DISPLAY QT_QPA_PLATFORM= timeout 20 "$gui" "$option" >"$out/log" 2>&1; then
    echo "FAIL: $option without a display:"; cat "$out/log"; fail=1
  fi
done
env -u DISPLAY QT_QPA_PLATFORM= timeout 20 "$gui" --help >"$out/log" 2>&1
grep -q -- "--screenshot" "$out/log" || { echo "FAIL: --help does not list --screenshot:"; cat "$out/log"; fail=1; }
[ "$fail" = 0 ] && echo "batch use: ok"
exit "$fail"
