#!/usr/bin/env bash
# The layering of src/ (docs/architecture.md), checked on the includes:
#   robot/   includes only common/ and robot/ (a robot free of any world);
#   config/  includes only common/, robot/ and config/;
#   vision/, control/, robot/ never include sim/ (the brain never sees the simulator);
#   stereo/  includes only common/, robot/, config/, vision/ and stereo/ (ranging without the simulator);
#   sim/     never includes control/ or vision/ (the simulator never knows the brain);
#   report/  (recordings, live view) never includes sim/ or control/: a real robot records through it.
#   io/      includes only common/, robot/, protocol/ and io/ (the real robot's edges);
#   run/     never includes sim/ or fil/ (the real robot's loop runs without the simulator).
# The link side (robocop_control without robocop_sim) is checked when CMake
# configures (tests/CMakeLists.txt). Exits 1 listing every offending include.
set -euo pipefail
src="$(cd "$(dirname "$0")/../src" && pwd)"
status=0
check() {  # folder, allowed-include regex, rule
  local folder=$1 allowed=$2 rule=$3 bad
  bad=$(grep -rnE '^#include "[a-z_]+/' "$src/$folder" --include='*.h' --include='*.cpp' |
        grep -vE "#include \"($allowed)/" || true)
  if [ -n "$bad" ]; then
    echo "layering: $rule:"; echo "$bad" | sed "s#$src/#  src/#"; status=1
  fi
}
check robot 'common|robot' 'src/robot includes only common/ and robot/'
check config 'common|robot|config' 'src/config includes only common/, robot/ and config/'
check vision 'common|robot|config|vision' 'src/vision includes only common/, robot/, config/ and vision/'
check stereo 'common|robot|config|vision|stereo' 'src/stereo includes only common/, robot/, config/, vision/ and stereo/'
check control 'common|robot|config|vision|stereo|control' 'src/control includes only common/, robot/, config/, vision/, stereo/ and control/'
check sim 'common|robot|config|sim' 'src/sim includes only common/, robot/, config/ and sim/'
check report 'common|robot|config|vision|report' 'src/report includes only common/, robot/, config/, vision/ and report/ (never the simulator or the mission)'
check io 'common|robot|protocol|io' 'src/io includes only common/, robot/, protocol/ and io/'
check run 'common|robot|config|vision|control|protocol|io|run' 'src/run includes neither sim/ nor fil/'
[ $status -eq 0 ] && echo "layering: ok"
exit $status
