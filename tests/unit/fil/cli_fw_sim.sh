#!/usr/bin/env bash
# CLI smoke test: `robocop fw-sim ELF --pty` serves the firmware on a pty whose
# path is its first line; `robocop serial` talks to it. Args: ROBOCOP SAMPLE_ELF ROBOT_ELF
set -euo pipefail
robocop="$1"; sample="$2"; robot="$3"
tmp="$(mktemp -d)"
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; wait "$p" 2>/dev/null || true; done; rm -rf "$tmp"; }
trap cleanup EXIT

serve() {  # serve ELF OUTFILE [args...]: start fw-sim, wait for its first line
  local elf="$1" out="$2"; shift 2
  "$robocop" fw-sim "$elf" --pty --seconds 20 "$@" >"$out" 2>/dev/null &
  pids+=($!)
  for _ in $(seq 100); do [ -s "$out" ] && break; sleep 0.05; done
  head -1 "$out"
}

pty="$(serve "$sample" "$tmp/sample.out")"
[ -e "$pty" ] || { echo "fw-sim printed no pty path"; exit 1; }
got="$("$robocop" serial --port "$pty" send 1 --wait 0.3)"
[ "$got" = " <All LEDs are now switched on>" ] || { echo "send 1 -> '$got'"; exit 1; }
got="$("$robocop" serial --port "$pty" send B --wait 0.3)"
[ "$got" = " <Bye>" ] || { echo "send B -> '$got'"; exit 1; }
got="$(printf '0a' | "$robocop" serial --port "$pty" console --wait 0.3)"
[ "$got" = " <All LEDs are now switched off> <Hi>" ] || { echo "console 0a -> '$got'"; exit 1; }

pty2="$(serve "$robot" "$tmp/robot.out" --sensors 1,2,3,1000,1023)"
out="$("$robocop" serial --port "$pty2" ping --count 2)"
echo "$out"
grep -q "^pong from $pty2" <<<"$out"
grep -q "^line sensors: 1 2 3 1000 1023$" <<<"$out"

# bad input exits 2
set +e
"$robocop" fw-sim /nonexistent.elf --pty >/dev/null 2>&1; [ $? -eq 2 ] || { echo "missing ELF: not exit 2"; exit 1; }
"$robocop" serial --port "$pty" --baud 1234 send 1 >/dev/null 2>&1; [ $? -eq 2 ] || { echo "bad baud: not exit 2"; exit 1; }
"$robocop" serial --port "$pty" send xy >/dev/null 2>&1; [ $? -eq 2 ] || { echo "two chars: not exit 2"; exit 1; }
echo "cli fw-sim/serial: ok"
