// `--sensors A,B,C,D,E`: five line-sensor readings (0..1023, left to right),
// as fw-sim feeds the firmware's ADC and `run --dry-run` feeds the mission.
#pragma once

#include <string>

#include "common/line_sensors.h"

namespace robocop::cli {

// Throws InputError naming the option and the bad item.
LineSensorReadings parse_sensors(const std::string& text, const char* option = "--sensors");

}  // namespace robocop::cli
