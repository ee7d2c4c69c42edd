#include "apps/sensor_option.h"

#include <sstream>
#include <vector>

#include "common/errors.h"

namespace robocop::cli {

LineSensorReadings parse_sensors(const std::string& text, const char* option) {
  std::vector<std::uint16_t> v;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    unsigned long x = 0;
    try {
      x = std::stoul(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size() || item.empty() || x > kLineSensorMax) {
      throw InputError(std::string(option) + ": '" + item + "' is not an integer in 0..1023");
    }
    v.push_back(static_cast<std::uint16_t>(x));
  }
  if (v.size() != static_cast<std::size_t>(kLineSensorCount)) {
    throw InputError(std::string(option) + ": expected 5 comma-separated readings, got " + std::to_string(v.size()));
  }
  LineSensorReadings r{};
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = v[i];
  return r;
}

}  // namespace robocop::cli
