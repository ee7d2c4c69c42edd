#!/usr/bin/env bash
# A `robocop eval` sweep as a Slurm job array: K shard tasks, each running
# `robocop eval ARGS --shard $SLURM_ARRAY_TASK_ID/K --out DIR/shard-I.json`,
# and a merge job that starts when all of them succeeded (afterok) and writes
# DIR/sweep.json (the JSON) and DIR/sweep.txt (the table). The merged result
# is the same bytes as the sweep run on one machine (docs/eval.md).
#
# Usage: scripts/eval-slurm.sh -k K -d DIR [-c CPUS] [-e ROBOCOP] [-- SBATCH_OPTS ...] -- EVAL_ARGS ...
#   -k K        shards (array tasks), 1..10000
#   -d DIR      output folder, on storage every node sees (created if missing)
#   -c CPUS     CPUs per task, passed to sbatch and to `robocop eval --jobs` (default 1)
#   -e ROBOCOP  the robocop executable, as the nodes see it (default: `robocop` on PATH here)
#   SBATCH_OPTS (optional, between the first `--` and the second) go to both sbatch calls,
#               e.g. --partition=cpu --time=2:00:00
#   EVAL_ARGS   the sweep's flags (--arenas, --seed, --darkness, --controller, ...);
#               not --shard, --out, --jobs, --merge or --resume (the script sets them)
# Prints "array JOBID" and "merge JOBID" on stdout. The batch scripts it
# submits are kept in DIR (shard.sbatch, merge.sbatch) for reading and rerunning.
# Exit codes: 0 submitted; 2 bad arguments (said why); 1 sbatch failed.
set -euo pipefail

usage() {
  echo "usage: $0 -k K -d DIR [-c CPUS] [-e ROBOCOP] [-- SBATCH_OPTS ...] -- EVAL_ARGS ..." >&2
  echo "  e.g. $0 -k 8 -d /shared/sweep1 -- --arenas 500 --seed 1 --darkness 0:1" >&2
}
bad() { echo "eval-slurm: $*" >&2; usage; exit 2; }

shards="" dir="" cpus=1 exe=""
while getopts ":k:d:c:e:h" opt; do
  case "$opt" in
    k) shards="$OPTARG" ;;
    d) dir="$OPTARG" ;;
    c) cpus="$OPTARG" ;;
    e) exe="$OPTARG" ;;
    h) usage; exit 0 ;;
    :) bad "-$OPTARG needs a value" ;;
    *) [ "$OPTARG" = "-" ] && bad "expected -- before the eval arguments"; bad "unknown option -$OPTARG" ;;
  esac
done
[ "$OPTIND" -gt 1 ] && [ "${*:OPTIND-1:1}" = "--" ] || bad "expected -- before the eval arguments"
shift $((OPTIND - 1))

[[ "$shards" =~ ^[1-9][0-9]*$ ]] && [ "$shards" -le 10000 ] || bad "-k: expected 1..10000 shards, got '${shards}'"
[[ "$cpus" =~ ^[1-9][0-9]*$ ]] || bad "-c: expected a positive number of CPUs, got '$cpus'"
[ -n "$dir" ] || bad "-d DIR is required"
sbatch_opts=()
if [[ " $* " == *" -- "* ]]; then  # a second --: what came before it is for sbatch
  while [ "$1" != "--" ]; do sbatch_opts+=("$1"); shift; done
  shift
fi
[ $# -gt 0 ] || bad "no eval arguments (at least --arenas N --seed S)"
for arg in "$@"; do
  case "$arg" in
    --shard|--shard=*|--out|--out=*|--jobs|--jobs=*|-j|--merge|--merge=*|--resume|--resume=*)
      bad "$arg: the script sets --shard, --out and --jobs itself, and submits the merge" ;;
  esac
done
if [ -z "$exe" ]; then exe="$(command -v robocop || true)"; fi
[ -n "$exe" ] && [ -x "$exe" ] || bad "-e: no robocop executable ('${exe:-robocop}' not found or not executable)"
command -v sbatch >/dev/null || { echo "eval-slurm: sbatch not found (is Slurm's client installed?)" >&2; exit 1; }
mkdir -p "$dir" || bad "-d: cannot create $dir"
dir="$(cd "$dir" && pwd)"
exe="$(readlink -f "$exe")"

# The sweep's flag values are parsed here by robocop itself (`--help` after
# them stops before any run): a value that does not parse fails now, with
# robocop's message, not K times later on the cluster.
if ! "$exe" eval "$@" --shard "0/$shards" --progress off --help >/dev/null 2>"$dir/check.err"; then
  cat "$dir/check.err" >&2
  bad "robocop eval refused the arguments"
fi

quoted="$(printf ' %q' "$@")"
cat >"$dir/shard.sbatch" <<EOF
#!/bin/sh
# Shard \$SLURM_ARRAY_TASK_ID of $shards of a robocop eval sweep (scripts/eval-slurm.sh).
exec '$exe' eval$quoted --shard "\$SLURM_ARRAY_TASK_ID/$shards" --jobs $cpus --progress lines \\
  --timing --out "$dir/shard-\$SLURM_ARRAY_TASK_ID.json" >/dev/null
EOF
files=""
for ((i = 0; i < shards; ++i)); do files+=" '$dir/shard-$i.json'"; done
cat >"$dir/merge.sbatch" <<EOF
#!/bin/sh
# The merge of the $shards shards of a robocop eval sweep (scripts/eval-slurm.sh).
'$exe' eval --merge$files --out '$dir/sweep.json' >'$dir/sweep.txt'
EOF

array="$(sbatch --parsable "${sbatch_opts[@]}" --job-name=robocop-eval --array="0-$((shards - 1))" \
  --cpus-per-task="$cpus" --output="$dir/shard-%a.log" "$dir/shard.sbatch")" || exit 1
array="${array%%;*}"
merge="$(sbatch --parsable "${sbatch_opts[@]}" --job-name=robocop-eval-merge --dependency="afterok:$array" \
  --kill-on-invalid-dep=yes --output="$dir/merge.log" "$dir/merge.sbatch")" || exit 1
echo "array ${array}"
echo "merge ${merge%%;*}"
