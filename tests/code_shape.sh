#!/usr/bin/env bash
# The shape of the code (docs/architecture.md): no function in src/ or apps/
# longer than 80 lines, no source file there longer than 400 lines (generated
# tables excepted: none today). Function extents come from universal-ctags.
# Exits 1 listing every offender; 0 with "code shape: ok".
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
max_function=80
max_file=400
status=0
if ! ctags --version 2>/dev/null | grep -q "Universal Ctags"; then
  echo "code shape: universal-ctags is missing (scripts/install-deps.sh installs it)"; exit 1
fi
long=$(cd "$root" && ctags -R --languages=C++,C --fields=+ne -x --_xformat='%{end} %{line} %N %F %K' src apps |
       awk -v max=$max_function '($5=="function" || $5=="method") && $1-$2+1 > max {print "  " $4 ":" $2 ": " $3 " is " $1-$2+1 " lines"}' |
       sort -u)
if [ -n "$long" ]; then echo "code shape: functions over $max_function lines:"; echo "$long"; status=1; fi
big=$(cd "$root" && find src apps -name '*.cpp' -o -name '*.h' -o -name '*.c' | xargs wc -l |
      awk -v max=$max_file '$2 != "total" && $1 > max {print "  " $2 ": " $1 " lines"}')
if [ -n "$big" ]; then echo "code shape: files over $max_file lines:"; echo "$big"; status=1; fi
[ $status -eq 0 ] && echo "code shape: ok"
exit $status
