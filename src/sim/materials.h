// Surface colours of the simulated arena, as linear reflectances (albedo) per
// channel in B, G, R order, and the emission of the red light. The camera
// model turns albedo × irradiance into 8-bit levels (camera_renderer.h).
#pragma once

#include <array>

namespace robocop::sim {

using Albedo = std::array<float, 3>;  // B, G, R in [0, 1]

struct Materials {
  Albedo criminal{0.08f, 0.09f, 0.72f};
  Albedo hostage{0.12f, 0.58f, 0.14f};
  Albedo wall{0.50f, 0.50f, 0.48f};
  Albedo door_frame{0.72f, 0.38f, 0.08f};   // blue
  Albedo red_patch{0.09f, 0.10f, 0.70f};    // painted like a criminal
  Albedo green_patch{0.13f, 0.56f, 0.15f};  // painted like a hostage
  std::array<float, 3> red_light_dn{70.f, 60.f, 255.f};  // emitted level, independent of light
  float line = 0.85f;
  float floor = 0.06f;
  float outside = 0.03f;
  float sky = 0.02f;                         // what is seen above the walls, times ambient
};

inline const Materials& default_materials() {
  static const Materials m;
  return m;
}

// The default surfaces with the arena's paints on its cylinders and on the
// wall patches painted like them.
template <class PaintsT>
Materials materials_of(const PaintsT& paints) {
  Materials m;
  for (size_t k = 0; k < 3; ++k) {
    m.criminal[k] = m.red_patch[k] = static_cast<float>(paints.criminal[k]);
    m.hostage[k] = m.green_patch[k] = static_cast<float>(paints.hostage[k]);
  }
  return m;
}

}  // namespace robocop::sim
