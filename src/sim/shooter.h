// The gun: fixed on the robot, pointing straight ahead (no pan servo).
//
// A shot leaves the muzzle (muzzle_forward_m ahead of the axle) along the
// robot's heading plus an aim error drawn from a normal distribution of sigma
// dispersion_deg, truncated at 3 sigma (redrawn beyond). The projectile flies
// at muzzle_height_m (default 0.12 m: lower than the walls and the standing
// cylinders, higher than a fallen one, whose stub is as high as the cylinder
// is wide), so the flight is a 2-D ray. It stops at the first wall segment or
// cylinder whose top is above the muzzle, or at range_m. Magazine and cooldown
// are enforced by the simulation (simulation.h), not here.
#pragma once

#include <vector>

#include "common/rng.h"
#include "sim/camera_renderer.h"
#include "sim/run_record.h"
#include "sim/world.h"

namespace robocop::sim {

double draw_aim_error_rad(const robot::ShooterParams& gun, Rng& rng);

// Flies a projectile from `pose` with the given aim error; marks nothing.
ShotRecord fly_projectile(const World& world, const std::vector<TargetInstance>& targets,
                          const Pose& pose, double aim_error_rad, double time_s);

}  // namespace robocop::sim
