#!/usr/bin/env bash
# The calibration window for real: Xvfb, clicks and keys with xdotool, then
# check the colours file. Usage: calibrate_gui_test.sh ROBOCOP_BINARY
# Skips (exit 77) when Xvfb, xdotool or ImageMagick is missing.
set -euo pipefail
robocop="$1"
for tool in Xvfb xdotool convert; do
  command -v "$tool" > /dev/null || { echo "skip: $tool not installed"; exit 77; }
done
work=$(mktemp -d)
display=":$(( 90 + RANDOM % 100 ))"
cleanup() {
  [ -n "${app:-}" ] && kill "$app" 2> /dev/null || true
  [ -n "${xvfb:-}" ] && kill "$xvfb" 2> /dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
# A dark 200x150 image with a red and a green patch (BGR (20,30,200) and (40,180,30)).
convert -size 200x150 xc:'rgb(20,20,20)' -fill 'rgb(200,30,20)' -draw 'rectangle 20,20 79,119' \
  -fill 'rgb(30,180,40)' -draw 'rectangle 120,20 179,119' "$work/img.png"
# The same scene in half the light, for the second image (n), sampled by dragging a rectangle.
convert "$work/img.png" -evaluate multiply 0.5 "$work/dim.png"
Xvfb "$display" -screen 0 800x600x24 -nolisten tcp > "$work/xvfb.log" 2>&1 &
xvfb=$!
export DISPLAY="$display"
for _ in $(seq 50); do xdotool getmouselocation > /dev/null 2>&1 && break; sleep 0.1; done
QT_QPA_PLATFORM=xcb "$robocop" calibrate "$work/img.png" "$work/dim.png" --out "$work/colours.yaml" > "$work/out.txt" 2>&1 &
app=$!
wid=$(xdotool search --sync --name "robocop calibrate" | head -1)
sleep 1
eval "$(xdotool getwindowgeometry --shell "$wid")"  # X Y of the window's image origin
click() { xdotool mousemove $((X + $1)) $((Y + $2)); sleep 0.2; xdotool click 1; sleep 0.3; }
key() { xdotool key --window "$wid" "$1"; sleep 0.3; }
drag() {
  xdotool mousemove $((X + $1)) $((Y + $2)); sleep 0.2; xdotool mousedown 1; sleep 0.2
  xdotool mousemove $((X + ($1 + $3) / 2)) $((Y + ($2 + $4) / 2)); sleep 0.2
  xdotool mousemove $((X + $3)) $((Y + $4)); sleep 0.2; xdotool mouseup 1; sleep 0.3
}
click 50 70; key c
key n
drag 125 25 174 114; key h
key s; key q
for _ in $(seq 50); do kill -0 "$app" 2> /dev/null || break; sleep 0.1; done
app=""
cat "$work/out.txt"
grep -q "assigned criminal on image 1 at (47,67) 7x7: B 20.00 G 30.00 R 200.00" "$work/out.txt"
# The rectangle on the dimmed image: half of (40,180,30), and its spread (none: a flat patch) sets no
# tolerance above the default.
grep -q "assigned hostage on image 2 at (125,25) 50x90: B 20.00 G 90.00 R 15.00, tolerance 0.07" "$work/out.txt"
grep -q "criminal - hostage: " "$work/out.txt"
grep -q "hostage on image 2 at (125,25) 50x90: 100.0 % hostage" "$work/out.txt"
grep -q "class: criminal" "$work/colours.yaml"
grep -q "bgr: \[20, 30, 200\]" "$work/colours.yaml"
grep -q "bgr: \[20, 90, 15\]" "$work/colours.yaml"
echo "calibrate window: ok"
