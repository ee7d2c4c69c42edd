#!/usr/bin/env bash
# The vision subcommands end to end: outputs and exit codes (2 = bad input).
# Usage: cli_test.sh ROBOCOP_BINARY
set -uo pipefail
robocop="$1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
expect() {  # expect CODE DESCRIPTION -- command...
  local want=$1 what=$2; shift 3
  "$@" > "$work/out" 2> "$work/err"
  local got=$?
  if [ "$got" != "$want" ]; then
    echo "FAIL: $what: exit $got, expected $want"; cat "$work/out" "$work/err"; fail=1
  else
    echo "ok: $what"
  fi
}
# A synthetic frame: dark floor, one red cylinder-sized rectangle where a
# 0.25 m target 1 m away stands in the simulated camera (see test_perception.cpp).
"$robocop" calibrate --help > /dev/null || { echo "FAIL: calibrate --help"; exit 1; }
printf 'P6\n4 4\n255\n' > "$work/tiny.ppm"; head -c 48 /dev/zero >> "$work/tiny.ppm"
convert -size 640x480 xc:'rgb(8,8,8)' -fill 'rgb(160,22,20)' -draw 'rectangle 173,30 226,176' "$work/frame.png"
convert -size 8x8 xc:gray "$work/grey.png"
: > "$work/empty.png"
echo 'not an image' > "$work/junk.png"
expect 0 "detect finds the drawn target" -- "$robocop" detect "$work/frame.png" --response linear --json
grep -q '"kind":"criminal"' "$work/out" || { echo "FAIL: no criminal in $(cat "$work/out")"; fail=1; }
# Whole and standing on the floor in view: ranged from its height, and says so.
grep -q '"distance_source":"height"' "$work/out" || { echo "FAIL: no distance_source in $(cat "$work/out")"; fail=1; }
# The same criminal with its lower half behind a nearer grey box: ranged from its top.
convert "$work/frame.png" -fill 'rgb(110,110,110)' -draw 'rectangle 150,110 250,200' "$work/hidden.png"
expect 0 "detect ranges a hidden foot's target from its top" -- "$robocop" detect "$work/hidden.png" --response linear --json
grep -q '"distance_source":"top"' "$work/out" || { echo "FAIL: not ranged from its top: $(cat "$work/out")"; fail=1; }
expect 0 "detect writes an annotated image" -- "$robocop" detect "$work/frame.png" --response linear --out "$work/ann.png"
[ -s "$work/ann.png" ] || { echo "FAIL: no annotated image"; fail=1; }
expect 0 "detect --shape any --model tutorial" -- "$robocop" detect "$work/frame.png" --response linear --shape any --model tutorial
expect 2 "detect: missing image" -- "$robocop" detect "$work/nope.png"
expect 2 "detect: empty file" -- "$robocop" detect "$work/empty.png"
expect 2 "detect: not an image" -- "$robocop" detect "$work/junk.png"
expect 2 "detect: grey image" -- "$robocop" detect "$work/grey.png"
expect 2 "detect: bad --shape" -- "$robocop" detect "$work/frame.png" --shape round
echo "model: chroma" > "$work/bad.yaml"
expect 2 "detect: malformed colours file" -- "$robocop" detect "$work/frame.png" --colours "$work/bad.yaml"
expect 2 "detect: missing colours file" -- "$robocop" detect "$work/frame.png" --colours "$work/none.yaml"
expect 2 "calibrate without a display names the headless form" -- env -u DISPLAY -u WAYLAND_DISPLAY "$robocop" calibrate "$work/frame.png" --out "$work/nd.yaml"
grep -q "no display" "$work/err" && grep -q -- "--at X,Y --class NAME" "$work/err" || { echo "FAIL: no-display message: $(cat "$work/err")"; fail=1; }
[ ! -e "$work/nd.yaml" ] || { echo "FAIL: calibrate without a display wrote a file"; fail=1; }
expect 2 "detect: --min-area -5" -- "$robocop" detect "$work/frame.png" --min-area -5
head -c 2000 "$work/ann.png" > "$work/cut.png"
expect 2 "detect: a truncated PNG" -- "$robocop" detect "$work/cut.png"
grep -q "truncated" "$work/err" || { echo "FAIL: truncated PNG message: $(cat "$work/err")"; fail=1; }
expect 0 "calibrate headless" -- "$robocop" calibrate "$work/frame.png" --response linear --at 200,100 --class criminal --at 5,5 --class line --out "$work/c.yaml"
grep -q "bgr: \[20, 22, 160\]" "$work/c.yaml" || { echo "FAIL: calibrated colour"; cat "$work/c.yaml"; fail=1; }
expect 0 "detect with the calibrated file" -- "$robocop" detect "$work/frame.png" --response linear --colours "$work/c.yaml" --json
expect 2 "calibrate: click outside" -- "$robocop" calibrate "$work/frame.png" --at 640,10 --class criminal --out "$work/x.yaml"
expect 2 "calibrate: bad point" -- "$robocop" calibrate "$work/frame.png" --at 1x2 --class criminal --out "$work/x.yaml"
expect 2 "calibrate: unknown class" -- "$robocop" calibrate "$work/frame.png" --at 1,2 --class thief --out "$work/x.yaml"
expect 2 "calibrate: unpaired --at" -- "$robocop" calibrate "$work/frame.png" --at 1,2 --at 3,4 --class line --out "$work/x.yaml"
expect 2 "calibrate: image 3 of 2" -- "$robocop" calibrate "$work/frame.png" "$work/frame.png" --at 3:1,2 --class criminal --out "$work/x.yaml"
grep -q "names image 3 of 2" "$work/err" || { echo "FAIL: image number message: $(cat "$work/err")"; fail=1; }
expect 2 "calibrate: empty region" -- "$robocop" calibrate "$work/frame.png" --at 1,2,0,5 --class criminal --out "$work/x.yaml"
expect 2 "calibrate: region outside" -- "$robocop" calibrate "$work/frame.png" --at 630,10,20,20 --class criminal --out "$work/x.yaml"
grep -q "is not inside the 640x480 image" "$work/err" || { echo "FAIL: region message: $(cat "$work/err")"; fail=1; }
expect 2 "calibrate: a second image that is not one" -- "$robocop" calibrate "$work/frame.png" "$work/junk.png" --at 1,2 --class criminal --out "$work/x.yaml"
[ ! -e "$work/x.yaml" ] || { echo "FAIL: a failed calibrate wrote a file"; fail=1; }
# A region on the second image, a click on the first: both samples, the region's tolerance, the report.
expect 0 "calibrate: a region on image 2" -- "$robocop" calibrate "$work/frame.png" "$work/frame.png" --response linear --at 200,100 --class criminal --at 2:5,5,30,20 --class line --out "$work/r.yaml"
grep -q "sampled line on image 2 at (5,5) 30x20" "$work/out" && grep -q "criminal - line: " "$work/out" &&
  grep -q "line on image 2 at (5,5) 30x20: " "$work/out" || { echo "FAIL: region report: $(cat "$work/out")"; fail=1; }
[ "$(grep -c "class:" "$work/r.yaml")" = 2 ] && grep -q "tolerance:" "$work/r.yaml" || { echo "FAIL: region samples"; cat "$work/r.yaml"; fail=1; }
expect 0 "edges" -- "$robocop" edges "$work/frame.png" --threshold 40 --out "$work/e.png"
expect 0 "edges on grey" -- "$robocop" edges "$work/grey.png" --out "$work/e2.png"
expect 2 "edges: bad threshold" -- "$robocop" edges "$work/frame.png" --threshold 300 --out "$work/e.png"
expect 2 "edges: missing image" -- "$robocop" edges "$work/nope.png" --out "$work/e.png"
expect 2 "edges: ppm of zeros is fine but bad extension out" -- "$robocop" edges "$work/tiny.ppm" --out "$work/e.unknown"
exit $fail
