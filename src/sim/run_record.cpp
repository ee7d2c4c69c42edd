#include "sim/run_record.h"

namespace robocop::sim {

std::vector<FlatTarget> flat_targets(const Arena& arena) {
  std::vector<FlatTarget> out;
  for (int r = 0; r < static_cast<int>(arena.rooms.size()); ++r)
    for (const Target& t : arena.rooms[static_cast<size_t>(r)].targets) out.push_back({t, r});
  return out;
}

}  // namespace robocop::sim
