// `robocop arena`: make, check and draw arena files.
//
//   robocop arena --seed N --out FILE [--rooms R] [--ambient A] [--no-distractors]
//   robocop arena --default --out FILE
//   robocop arena --check FILE
//   robocop arena --map FILE|default --out map.png [--scale PX_PER_M]
//   robocop arena --keys
//
// Exactly one of --seed, --default, --check, --map, --keys. Bad input (an invalid arena
// file, a flag out of range, an output folder that does not exist) exits 2;
// a failure while writing exits 1. Outputs are written atomically.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "apps/cli_checks.h"
#include "apps/commands.h"
#include "apps/output_paths.h"
#include "apps/printable.h"
#include "common/errors.h"
#include "sim/arena_generator.h"
#include "sim/arena_schema.h"
#include "sim/arena_geometry.h"
#include "sim/arena_validate.h"
#include "sim/arena_yaml.h"
#include "config/atomic_file.h"
#include "sim/default_arena.h"
#include "sim/map_draw.h"

namespace robocop::cli {

namespace {

struct ArenaArgs {
  std::uint64_t seed = 0;
  bool make_default = false;
  std::string check;
  std::string map;
  std::string out;
  int rooms = 4;
  double ambient = 0.10;
  bool no_distractors = false;
  std::string variety = "classic";
  double scale = 250.0;
  bool keys = false;
};

std::string summary(const sim::Arena& a) {
  int criminals = 0, hostages = 0, patches = 0;
  for (const sim::Room& r : a.rooms) {
    for (const sim::Target& t : r.targets) (t.kind == sim::TargetKind::Criminal ? criminals : hostages) += 1;
    patches += static_cast<int>(r.patches.size());
  }
  const sim::DenseLine line = sim::build_dense_line(a);
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "\"%s\", %zu room%s, %d criminals, %d hostages, %d wall patches, line %.2f m, ambient %.2f",
                printable(a.name).c_str(), a.rooms.size(), a.rooms.size() == 1 ? "" : "s", criminals, hostages, patches, line.length_m(),
                a.lighting.ambient);
  return buf;
}

void run_generate(const ArenaArgs& args) {
  if (args.rooms < 1 || args.rooms > 8)
    throw InputError("--rooms " + std::to_string(args.rooms) + ": expected 1 to 8");
  if (!(args.ambient >= 0.0 && args.ambient <= 1.0))
    throw InputError("--ambient " + std::to_string(args.ambient) + ": expected a number in [0, 1]");
  require_writable_target(args.out, "arena file");
  sim::GeneratorOptions options;
  options.rooms = args.rooms;
  options.ambient = args.ambient;
  options.distractors = !args.no_distractors;
  options.variety = *sim::parse_variety(args.variety);  // checked by the flag
  const sim::Arena arena = sim::generate_arena(args.seed, options);
  if (const auto issue = sim::find_arena_issue(arena))  // a generator bug, not the user's fault
    throw std::runtime_error("generated arena (seed " + std::to_string(args.seed) + ") is invalid: " +
                             issue->path + ": " + issue->message);
  sim::save_arena_file(arena, args.out);
  std::printf("wrote %s: %s\n", args.out.c_str(), summary(arena).c_str());
}

void run_default(const ArenaArgs& args) {
  require_writable_target(args.out, "arena file");
  config::write_file_atomically(args.out, sim::default_arena_yaml_text());
  std::printf("wrote %s: %s\n", args.out.c_str(), summary(sim::default_arena()).c_str());
}

void run_check(const ArenaArgs& args) {
  const sim::Arena arena = sim::load_arena_file(args.check);
  std::printf("ok: %s: %s\n", args.check.c_str(), summary(arena).c_str());
}

void run_map(const ArenaArgs& args) {
  if (!(args.scale >= 20.0 && args.scale <= 1000.0))
    throw InputError("--scale " + std::to_string(args.scale) + ": expected 20 to 1000 pixels per metre");
  require_writable_target(args.out, "PNG image");
  const std::string ext = std::filesystem::path(args.out).extension().string();
  if (ext != ".png" && ext != ".PNG")
    throw InputError("--out " + args.out + ": expected a file name ending in .png");
  const sim::Arena arena = args.map == "default" ? sim::default_arena() : sim::load_arena_file(args.map);
  try {
    (void)sim::map_layout(arena, args.scale);
  } catch (const std::invalid_argument& e) {
    throw InputError("--scale " + std::to_string(args.scale) + ": " + e.what());
  }
  const cv::Mat img = sim::draw_map(arena, nullptr, args.scale);
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", img, png)) throw std::runtime_error("cannot encode the map as PNG");
  config::write_file_atomically(
      args.out, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
  std::printf("wrote %s: %dx%d map of %s\n", args.out.c_str(), img.cols, img.rows, summary(arena).c_str());
}

}  // namespace

void add_arena_command(CLI::App& root, int& exit_code) {
  auto args = std::make_shared<ArenaArgs>();
  CLI::App* cmd = root.add_subcommand(
      "arena",
      "Make, check and draw arena files (format: docs/arena.md).\n"
      "  robocop arena --seed 7 --out a.yaml          generate a random valid arena (same seed, same file)\n"
"  robocop arena --seed 7 --variety wide --out a.yaml   ... with varied paints, gloss and camera\n"
      "  robocop arena --default --out a.yaml         write the built-in default arena\n"
      "  robocop arena --check a.yaml                 validate a file: 'ok: ...' or the error, exit 2\n"
      "  robocop arena --map a.yaml --out map.png     draw the top-down map ('--map default' for the built-in)\n"
      "  robocop arena --keys                         every key with its default, range and meaning");
  auto* seed = cmd->add_option("--seed", args->seed, "Generate an arena from this seed (0 .. 2^64-1)")->check(u64_decimal());
  auto* def = cmd->add_flag("--default", args->make_default, "Write the built-in default arena");
  auto* check = cmd->add_option("--check", args->check, "Validate this arena file");
  auto* map = cmd->add_option("--map", args->map, "Draw the top-down map of this arena file, or 'default'");
  auto* out = cmd->add_option("--out", args->out, "Output file (arena YAML, or PNG for --map)");
  auto* rooms = cmd->add_option("--rooms", args->rooms, "With --seed: number of rooms, 1..8")->capture_default_str();
  auto* ambient = cmd->add_option("--ambient", args->ambient, "With --seed: ambient light, 0 (dark) .. 1 (lit)")
                      ->capture_default_str();
  auto* nodis = cmd->add_flag("--no-distractors", args->no_distractors, "With --seed: no wall patches or red light");
  auto* variety = cmd->add_option("--variety", args->variety,
                                  "With --seed: classic (one paint, matte, raw frames) or wide (paints from wide bands, "
                                  "glossy cylinders, floor sheen, MJPEG, auto exposure and white balance, motion blur)")
                      ->check(CLI::IsMember({"classic", "wide"}))
                      ->capture_default_str();
  auto* keys = cmd->add_flag("--keys", args->keys, "Print every key of the format with its type, default, range and meaning "
                                       "(Markdown tables, as in docs/arena.md)");
  auto* scale = cmd->add_option("--scale", args->scale, "With --map: pixels per metre, 20..1000")->capture_default_str();
  seed->excludes(def, check, map, keys);
  def->excludes(check, map, keys);
  check->excludes(map, out, keys);
  map->excludes(keys);
  keys->excludes(out);
  for (auto* o : {rooms, ambient, nodis, variety}) o->needs(seed);
  scale->needs(map);
  cmd->callback([args, seed, def, check, map, keys, &exit_code] {
    if (*keys) {
      std::fputs(sim::arena_keys_markdown().c_str(), stdout);
    } else if (*seed) {
      run_generate(*args);
    } else if (*def) {
      run_default(*args);
    } else if (*check) {
      run_check(*args);
    } else if (*map) {
      run_map(*args);
    } else {
      throw InputError("arena: expected one of --seed, --default, --check, --map or --keys (see robocop arena --help)");
    }
    exit_code = 0;
  });
}

ROBOCOP_COMMAND(add_arena_command);

}  // namespace robocop::cli
