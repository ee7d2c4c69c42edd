// libFuzzer target for the arena reader: any bytes either parse into an arena
// or raise robocop::InputError; nothing else may escape, crash or hang. A file
// that parses is valid, and writing and re-reading it gives the same text.
//   seeds: tests/data/arenas/good and tests/data/arenas/broken
// fuzz-seeds: tests/data/arenas/good tests/data/arenas/broken
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "common/errors.h"
#include "sim/arena_validate.h"
#include "sim/arena_yaml.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const robocop::sim::Arena a = robocop::sim::parse_arena_yaml(text, "fuzz.yaml");
    if (robocop::sim::find_arena_issue(a)) std::abort();  // parse must validate
    const std::string once = robocop::sim::arena_to_yaml(a);
    const std::string twice = robocop::sim::arena_to_yaml(robocop::sim::parse_arena_yaml(once, "rt.yaml"));
    if (once != twice) std::abort();
  } catch (const robocop::InputError&) {
    // rejected with a message: the expected outcome for most inputs
  }
  return 0;
}
