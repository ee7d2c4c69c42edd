#include "sim/arena.h"

namespace robocop::sim {

const char* to_string(WallSide side) {
  switch (side) {
    case WallSide::West: return "west";
    case WallSide::East: return "east";
    case WallSide::South: return "south";
    case WallSide::North: return "north";
  }
  return "?";
}

const char* to_string(TargetKind kind) {
  return kind == TargetKind::Criminal ? "criminal" : "hostage";
}

const char* to_string(PatchKind kind) {
  switch (kind) {
    case PatchKind::RedPatch: return "red_patch";
    case PatchKind::GreenPatch: return "green_patch";
    case PatchKind::RedLight: return "red_light";
  }
  return "?";
}

}  // namespace robocop::sim
