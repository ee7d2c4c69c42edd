#!/usr/bin/env bash
# Every writer on a full disk: the output file is written with `ulimit -f 0`
# (any write fails with EFBIG; SIGXFSZ ignored so the write returns the
# error), over a good old file. Each command must exit non-zero, leave the old
# file byte for byte, and leave no temporary file behind.
#   tests/writers_full_disk.sh path/to/robocop
set -uo pipefail
exe=$1
data="$(cd "$(dirname "$0")/data" && pwd)"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
status=0
check() {  # name, output file, command...
  local name=$1 out=$2; shift 2
  printf 'old contents\n' > "$out"
  cp "$out" "$dir/before"
  # The log goes through a pipe: under the limit no file could take it.
  ( ulimit -f 0; trap '' XFSZ; exec "$@" 2>&1 ) | cat > "$dir/log"
  local rc=${PIPESTATUS[0]}
  local left
  left=$(find "$(dirname "$out")" -name "$(basename "$out")*tmp*" | wc -l)
  if [ $rc -eq 0 ]; then echo "FAIL $name: exit 0 on a full disk"; status=1;
  elif ! cmp -s "$out" "$dir/before"; then echo "FAIL $name: the old file changed"; status=1;
  elif [ "$left" -ne 0 ]; then echo "FAIL $name: $left temporary file(s) left"; status=1;
  elif ! grep -q "File too large" "$dir/log"; then echo "FAIL $name: no message naming the cause: $(cat "$dir/log")"; status=1;
  else echo "ok   $name: exit $rc, old file intact: $(grep -m1 "File too large" "$dir/log")"; fi
}
check "arena --seed --out" "$dir/a.yaml" "$exe" arena --seed 3 --out "$dir/a.yaml"
check "arena --map --out" "$dir/m.png" "$exe" arena --map default --out "$dir/m.png"
check "robot --default --out" "$dir/r.yaml" "$exe" robot --default --out "$dir/r.yaml"
check "calibrate --out" "$dir/c.yaml" "$exe" calibrate "$data/smarties.png" --at 100,100 --class criminal --out "$dir/c.yaml"
check "detect --out" "$dir/d.png" "$exe" detect "$data/smarties.png" --out "$dir/d.png"
check "edges --out" "$dir/e.png" "$exe" edges "$data/smarties.png" --threshold 20 --out "$dir/e.png"
check "line --out" "$dir/l.png" "$exe" line "$data/sim_near_criminal_320x240.png" --out "$dir/l.png"
check "eval --out" "$dir/s.json" "$exe" eval --arenas 2 --seed 1 --rooms 1 --controller oracle --progress off --out "$dir/s.json"
exit $status
