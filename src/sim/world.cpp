#include "sim/world.h"

namespace robocop::sim {

namespace {
std::vector<PlacedPatch> place_patches(const Arena& arena, const std::vector<WallSegment>& walls) {
  std::vector<PlacedPatch> out;
  for (int r = 0; r < static_cast<int>(arena.rooms.size()); ++r) {
    for (const WallPatch& p : arena.rooms[static_cast<size_t>(r)].patches) {
      const double lo = p.offset_m - p.width_m / 2, hi = p.offset_m + p.width_m / 2;
      for (int s = 0; s < static_cast<int>(walls.size()); ++s) {
        const WallSegment& w = walls[static_cast<size_t>(s)];
        if (w.room != r || w.side != p.wall) continue;
        const double seg_lo = w.offset_a_m, seg_hi = w.offset_a_m + norm(w.b - w.a);
        if (hi <= seg_lo || lo >= seg_hi) continue;
        out.push_back({s, static_cast<float>(lo - seg_lo), static_cast<float>(hi - seg_lo),
                       static_cast<float>(p.centre_z_m - p.height_m / 2),
                       static_cast<float>(p.centre_z_m + p.height_m / 2), p.kind});
      }
    }
  }
  return out;
}
}  // namespace

World::World(Arena arena)
    : arena_(std::move(arena)),
      materials_(materials_of(arena_.paints)),
      line_(build_dense_line(arena_)),
      walls_(build_walls(arena_)),
      patches_(place_patches(arena_, walls_)),
      targets_(flat_targets(arena_)),
      floor_(arena_, line_, materials_) {}

}  // namespace robocop::sim
