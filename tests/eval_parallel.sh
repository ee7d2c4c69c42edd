#!/usr/bin/env bash
# The GNU parallel form of a distributed sweep (docs/eval.md), run with this
# machine as its only "host" (`--sshlogin :`, no ssh): 4 shards of a 20-arena
# oracle sweep, each `robocop eval ... --shard {}/4 --out s{}.json`, merged;
# the merge must equal the same sweep run here with --jobs 2, byte for byte.
# Takes about 2 s. Skips (exit 77) when GNU parallel is not installed.
# Usage: tests/eval_parallel.sh ROBOCOP_EXE   (a ctest)
set -uo pipefail
exe="$(readlink -f "${1:?usage: $0 ROBOCOP_EXE}")"
command -v parallel >/dev/null || { echo "SKIP: GNU parallel not found (Debian package parallel)"; exit 77; }
parallel --version 2>/dev/null | grep -q "GNU parallel" || { echo "SKIP: 'parallel' is not GNU parallel"; exit 77; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
sweep=(--arenas 20 --seed 3 --rooms 2 --controller oracle)
# The command line of docs/eval.md, with ':' (this machine) as the host list.
parallel --will-cite --sshlogin : --return 's{}.json' --cleanup \
  "'$exe'" eval "${sweep[@]}" --jobs 1 --progress off --shard '{}/4' --out 's{}.json' '>/dev/null' ::: 0 1 2 3 ||
  { echo "FAIL: parallel's shards failed"; exit 1; }
"$exe" eval --merge s0.json s1.json s2.json s3.json --json >merged.json || { echo "FAIL: merge failed"; exit 1; }
"$exe" eval "${sweep[@]}" --jobs 2 --progress off --json >whole.json || { echo "FAIL: the --jobs 2 run failed"; exit 1; }
cmp merged.json whole.json || { echo "FAIL: the merged parallel sweep differs from the --jobs 2 run"; exit 1; }
echo "ok: 4 shards through GNU parallel, merged = the --jobs 2 run, byte for byte"
