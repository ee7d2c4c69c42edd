// The five LED-LDR line sensors under the front bumper.
//
// Sensor i (0 = leftmost) sits `forward_m` ahead of the axle and
// (2 − i) · spacing_m to the left of the centreline. Each carries its own LED,
// so ambient light does not matter: its reading is the mean floor reflectance
// over its spot (centre and four points on the spot's rim), mapped linearly so
// that the dark floor reads `dark_reading` and the white line `white_reading`,
// plus Gaussian noise of sigma `noise`, rounded and clamped to 0..1023.
#pragma once

#include "common/line_sensors.h"
#include "common/rng.h"
#include "sim/world.h"

namespace robocop::sim {

Vec2 line_sensor_position(const robot::LineSensorParams& p, const Pose& pose, int index);

LineSensorReadings read_line_sensors(const World& world, const Pose& pose, Rng& rng);

}  // namespace robocop::sim
