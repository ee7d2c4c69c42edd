// libFuzzer target for the robot file reader: any bytes either parse into a
// robot description or raise robocop::InputError; nothing else may escape,
// crash or hang. A file that parses is valid, and writing and re-reading it
// gives the same text.
//   seeds: tests/data/robots/good and tests/data/robots/broken
// fuzz-links: robocop_config
// fuzz-seeds: tests/data/robots/good tests/data/robots/broken
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "common/errors.h"
#include "config/robot_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const robocop::robot::RobotDescription r = robocop::config::parse_robot_yaml(text, "fuzz.yaml");
    if (robocop::config::find_robot_issue(r)) std::abort();  // parse must validate
    const std::string once = robocop::config::robot_to_yaml(r);
    const std::string twice = robocop::config::robot_to_yaml(robocop::config::parse_robot_yaml(once, "rt.yaml"));
    if (once != twice) std::abort();
  } catch (const robocop::InputError&) {
    // rejected with a message: the expected outcome for most inputs
  }
  return 0;
}
