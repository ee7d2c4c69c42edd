#!/usr/bin/env bash
# Flag mutation: every flag of every subcommand that `robocop --help` lists
# (the flags from `robocop SUB --help`) is given hostile values, one at a time,
# on top of a valid, quick invocation of the subcommand (`base` below), and
# every run must:
#   - exit 0, 1 or 2 (never a signal, never 3 or more; a timeout counts as a hang),
#   - print no "terminate called" and no sanitizer report,
#   - say why on stderr when it exits 2,
#   - end within PER_RUN_S seconds (a run that does not is run again alone
#     after the others, and fails only if it is too slow twice).
# Hostile values: empty, -1, nan, inf, 1e309, 2^64, a 10,000-character string,
# a path that does not exist, a folder where a file is expected, and the value
# missing (the flag last). A switch (a flag without a value) is run alone (in
# full mode also followed by each value).
#
# Long work is neutralised by the base invocations: `sim` runs an arena whose
# time limit is 0.1 s (the mission's colour table alone takes ~1 s under
# ASan); `eval` sweeps one 1-room arena with the oracle (--merge and
# --allow-missing are tried on a two-run report from tests/data/eval,
# --resume on its own); `vision-eval` renders one 160x120 frame of a 1-room
# arena; `serial` pings a port that does not exist (a real one would wait for
# the robot); `fw-sim` names a firmware that does not exist (a valid one runs
# until killed); `run` names a camera that does not exist (a real one runs until
# the mission ends); `camera-calibrate` and `stereo-calibrate` a glob that matches nothing; `stereo` one
# 320x240 image as both eyes (nothing to range); `stereo-eval` three targets. `calibrate` uses its headless form (--at/--class).
#
# Usage: tests/flag_mutation.sh ROBOCOP_EXE   (a ctest). Runs 2 at a time
# (FLAG_MUTATION_JOBS); FLAG_MUTATION_PER_RUN_S changes the 5 s limit. By
# default each flag gets 2 of the values, in rotation over the flags so that
# every value meets every kind of flag (about 190 runs: each start of robocop
# costs ~0.4 s, most of it loading OpenCV's libraries);
# ROBOCOP_FLAG_MUTATION_FULL=1 gives every flag every value, adds -0, 0,
# 1e-320, -2^63-1, a leading space, a backslash escape and a
# 1,000,000-character string, and gives switches each value too.
set -uo pipefail
exe="$(readlink -f "${1:?usage: $0 ROBOCOP_EXE}")"
root="$(cd "$(dirname "$0")/.." && pwd)"
PER_RUN_S="${FLAG_MUTATION_PER_RUN_S:-5}"
jobs="${FLAG_MUTATION_JOBS:-2}"
full="${ROBOCOP_FLAG_MUTATION_FULL:-0}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/folder" "$tmp/runs"

# Fixtures: a 0.1-second arena, a robot file, an image, a report.
"$exe" arena --default --out "$tmp/arena.yaml" >/dev/null || { echo "cannot write the arena fixture"; exit 1; }
sed -i 's/^  time_limit_s: .*/  time_limit_s: 0.1/' "$tmp/arena.yaml"
"$exe" robot --default --out "$tmp/robot.yaml" >/dev/null || { echo "cannot write the robot fixture"; exit 1; }
image="$root/tests/data/sim_near_criminal_320x240.png"
report="$root/tests/data/eval/sweep_2_seed_1.json"

declare -A base=(
  [sim]="--arena $tmp/arena.yaml"
  [eval]="--arenas 1 --seed 1 --rooms 1 --controller oracle --progress off"
  [arena]="--check $tmp/arena.yaml"
  [robot]="--check $tmp/robot.yaml"
  [calibrate]="$image --at 10,10 --class line --out $tmp/colours.yaml"
  [detect]="$image"
  [edges]="$image --threshold 50 --out $tmp/edges.png"
  [line]="$image"
  [vision-eval]="--frames 1 --levels 1 --rooms 1 --width 160 --height 120"
  [serial]="--port $tmp/no-such-port ping"
  [fw-sim]="$tmp/no-such.elf --pty"
  [run]="--robot $tmp/robot.yaml --camera $tmp/no-such.avi --dry-run"
  [camera-calibrate]="--images $tmp/no-such/*.png --board 9x6 --square 0.025 --out $tmp/camera.yaml"
  [stereo-calibrate]="--left $tmp/no-such/*.png --right $tmp/no-such/*.png --board 9x6 --square 0.025 --out $tmp/stereo.yaml"
  [stereo]="$image $image --calib $root/tests/data/stereo/rig_320x240.yaml"
  [stereo-eval]="--targets 3 --seed 1"
)

# Flags whose base differs from their subcommand's ("SUB FLAG").
declare -A flag_base=(
  ["eval --merge"]="--merge $report"
  ["eval --allow-missing"]="--merge $report"
  ["eval --resume"]=""
)

huge="$(head -c 10000 /dev/zero | tr '\0' x)"
missing="<missing>"  # the flag last, without its value
values=("" "-1" "nan" "inf" "1e309" "18446744073709551616" "$huge" "$tmp/no/such/file" "$tmp/folder" "$missing")
if [ "$full" = 1 ]; then
  values+=("-0" "0" "1e-320" "-9223372036854775809" " 1" '\0' "$(head -c 1000000 /dev/zero | tr '\0' y)")
fi
# Quick mode: each flag gets PER_FLAG of the values, taken in rotation; full
# mode: every value.
PER_FLAG=2
[ "$full" = 1 ] && PER_FLAG=${#values[@]}

# The base invocation of SUB without FLAG (and the values that followed it).
base_without() {
  local sub="$1" flag="$2" skip=0 tok
  local out=() b="${base[$sub]:-}"
  [ -n "${flag_base["$sub $flag"]+set}" ] && b="${flag_base["$sub $flag"]}"
  for tok in $b; do
    if [ "$tok" = "$flag" ]; then skip=1; continue; fi
    if [ $skip = 1 ] && [[ "$tok" != -* ]]; then continue; fi
    skip=0
    out+=("$tok")
  done
  printf '%s\n' "${out[@]}"
}

n=0
turn=0
# One case: a file of NUL-separated arguments.
add_case() {
  n=$((n + 1))
  printf '%s\0' "$@" >"$tmp/runs/$n.args"
}

subs=$("$exe" --help | awk '/^Subcommands:/{on=1; next} on && /^  [a-z]/{print $1}')
[ -n "$subs" ] || { echo "no subcommands in robocop --help"; exit 1; }
for sub in $subs; do
  help="$("$exe" "$sub" --help)"
  # "  -x,--name TYPE ..." or "  --name TYPE ..." (TYPE absent for a switch).
  while read -r flag type; do
    [ "$flag" = "--help" ] && continue
    mapfile -t rest < <(base_without "$sub" "$flag")
    [ "${#rest[@]}" = 1 ] && [ -z "${rest[0]}" ] && rest=()
    if [[ "$type" =~ ^[A-Z] ]]; then
      for ((i = 0; i < PER_FLAG; i++)); do
        v="${values[$(( (turn + i) % ${#values[@]} ))]}"
        if [ "$v" = "$missing" ]; then add_case "$sub" "${rest[@]}" "$flag"
        else add_case "$sub" "${rest[@]}" "$flag" "$v"; fi
      done
      turn=$((turn + PER_FLAG))
    else
      add_case "$sub" "${rest[@]}" "$flag"
      if [ "$full" = 1 ]; then for v in "${values[@]}"; do [ "$v" = "$missing" ] || add_case "$sub" "${rest[@]}" "$flag" "$v"; done; fi
    fi
  done < <(printf '%s\n' "$help" | sed -nE 's/^ +(-[A-Za-z],)?(--[a-z0-9][a-z0-9-]*)( ([A-Z][A-Z:0-9]*))?.*/\2 \4/p')
done

# Runs case $1 and writes a line to $1.fail if it breaks a rule.
run_case() {
  local k="$1" exe="$2" per_run="$3" dir="$4"
  local -a args
  mapfile -d '' args <"$dir/$k.args"
  (cd "$dir/../folder" && timeout -k 1 "$per_run" "$exe" "${args[@]}" >"$dir/$k.out" 2>"$dir/$k.err" </dev/null)
  local rc=$? why=""
  if [ $rc -eq 124 ] || [ $rc -eq 137 ]; then why="took over ${per_run}s"
  elif [ $rc -gt 2 ]; then why="exit $rc"
  elif grep -qE "terminate called|AddressSanitizer|LeakSanitizer|runtime error:|UndefinedBehaviorSanitizer" "$dir/$k.err"; then
    why="sanitizer or terminate"
  elif [ $rc -eq 2 ] && [ ! -s "$dir/$k.err" ]; then why="exit 2 with nothing on stderr"
  fi
  if [ -n "$why" ]; then
    local shown
    shown="$(printf '%q ' "${args[@]}" | cut -c1-300)"
    { echo "FAIL ($why): robocop $shown"; head -c 600 "$dir/$k.err"; echo; } >"$dir/$k.fail"
  fi
  rm -f "$dir/$k.out"
}
export -f run_case
start=$(date +%s)
seq 1 "$n" | xargs -P "$jobs" -I{} bash -c 'run_case "$@"' _ {} "$exe" "$PER_RUN_S" "$tmp/runs"
# A run that took too long is run again alone: a machine busy with other
# builds can slow a start of robocop tenfold; twice too long is a hang.
for f in "$tmp/runs"/*.fail; do
  [ -e "$f" ] && grep -q "^FAIL (took over" "$f" || continue
  k="$(basename "$f" .fail)"
  rm -f "$f"
  run_case "$k" "$exe" "$PER_RUN_S" "$tmp/runs"
done
elapsed=$(( $(date +%s) - start ))
fails=$(ls "$tmp/runs"/*.fail 2>/dev/null | wc -l)
if [ "$fails" -gt 0 ]; then
  cat "$tmp/runs"/*.fail
  echo "flag mutation: $fails of $n runs broke a rule (${elapsed}s)"
  exit 1
fi
echo "flag mutation: $n runs over $(echo $subs | wc -w) subcommands, all clean (${elapsed}s)"
