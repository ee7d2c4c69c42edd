#!/usr/bin/env bash
# Builds every libFuzzer target (tests/fuzz/fuzz_*.cpp) with clang and
# -fsanitize=fuzzer,address,undefined in build-fuzz/ (the libraries they link
# are instrumented with fuzzer-no-link), then runs each for a bounded time. Usage: scripts/run-fuzzers.sh [SECONDS_PER_TARGET=30]
# Exits non-zero if a target crashes or a sanitizer reports an error.
# Corpora persist in build-fuzz/corpus/<target>/ between runs.
set -euo pipefail
seconds="${1:-30}"
if ! [[ "$seconds" =~ ^[0-9]+$ ]] || [ "$seconds" -lt 1 ]; then
  echo "usage: $0 [SECONDS_PER_TARGET]  (a positive integer)" >&2
  exit 2
fi
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$root/build-fuzz"
jobs="${ROBOCOP_FUZZ_BUILD_JOBS:-2}"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_C_FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer" \
  -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer" \
  -DROBOCOP_FUZZ=ON -DROBOCOP_FIRMWARE=OFF >/dev/null
status=0
# Each target is built on its own so that one that does not compile fails
# alone (reported, exit 1) and the others still run.
for src in "$root"/tests/fuzz/fuzz_*.cpp; do
  name="$(basename "$src" .cpp)"
  exe="$build/tests/fuzz/$name"
  if ! cmake --build "$build" -j"$jobs" --target "$name" >"$build/build-$name.log" 2>&1; then
    echo "!! $name: build FAILED (see $build/build-$name.log)" >&2
    grep -m5 -E "error" "$build/build-$name.log" >&2 || true
    status=1
    continue
  fi
  corpus="$build/corpus/$name"
  mkdir -p "$corpus"
  # A target's "// fuzz-seeds: DIR ..." line (folders under the repository)
  # seeds a new corpus with the project's own sample files (*.yaml, *.json).
  if [ -z "$(ls -A "$corpus")" ]; then
    for d in $(sed -n 's#^// fuzz-seeds:##p' "$src"); do
      find "$root/$d" -maxdepth 1 -type f \( -name '*.yaml' -o -name '*.json' \) -exec cp {} "$corpus/" \; 2>/dev/null || true
    done
  fi
  # "// fuzz-max-len: N" lets a target whose real inputs are longer than 512
  # bytes (the eval reports) mutate whole files.
  max_len="$(sed -n 's#^// fuzz-max-len: *##p' "$src" | head -n 1)"
  echo "== $name: ${seconds}s"
  if ! (cd "$build" && "$exe" -max_total_time="$seconds" -max_len="${max_len:-512}" -print_final_stats=1 \
          -artifact_prefix="$build/crash-$name-" "$corpus" 2>&1 | tail -n 12); then
    echo "!! $name FAILED (artifacts: $build/crash-$name-*)" >&2
    status=1
  fi
done
exit $status
