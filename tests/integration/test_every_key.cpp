// Every key does something: for each key of the arena file, the robot file and
// the colours file, taken from their field tables (so a new key is covered
// without touching this file), the default file's value is changed to other
// valid values in turn, the file is written and read back, and some probe
// (key_probes.h: a short simulation, rendered frames, perception, the score)
// must see a difference. A key that changes nothing fails the test.
//
// Keys that matter only in some mode are listed in kModes with the mode they
// are checked in; keys with a single valid value in kFixed. Apart from the
// tables, the colours file's model, tolerance and sample keys are listed by
// hand (kColourExtras); its format and version admit one value each.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/errors.h"
#include "config/robot_file.h"
#include "config/robot_schema.h"
#include "key_probes.h"
#include "sim/arena_generator.h"
#include "sim/arena_schema.h"
#include "sim/arena_yaml.h"
#include "vision/colours_file.h"

namespace robocop::testing {
namespace {

using config::Field;
using robot::RobotDescription;
using sim::Arena;

// Keys that matter only in some mode, why, and how the mode is set (nullptr:
// a probe of key_probes.h runs in that mode already).
struct Mode {
  const char* key;  // suffix of the key path
  const char* reason;
  void (*set)(RobotDescription&);
};
const Mode kModes[] = {
    {"camera.baseline_m", "the distance between a stereo pair's eyes: checked with camera.stereo on",
     [](RobotDescription& r) { r.camera.stereo = true; }},
    {"course.target_diameter_m",
     "what the robot is told of the course: the simulator tells it the arena's geometry instead "
     "(sim::robot_as_run), so it matters to the brain built from the robot file as given (a real robot): "
     "the as_given probe (vision's ranging)",
     nullptr},
    {"course.target_height_m", "as course.target_diameter_m: the as_given probe (vision's ranging)", nullptr},
    {"camera.exposure_lag_s", "how fast simulated auto exposure adjusts: checked with camera.auto_exposure on",
     [](RobotDescription& r) { r.camera.auto_exposure = true; }},
    {"camera.white_balance_lag_s", "how fast simulated white balance adjusts: checked with camera.auto_white_balance on",
     [](RobotDescription& r) { r.camera.auto_white_balance = true; }},
    {"course.wall_height_m",
     "as course.target_diameter_m, and only the door follower (--line door) uses it, to range a door strip by its "
     "top: the as_given probe's door-follower approach to a door",
     nullptr},
};

// Keys whose range admits the default value only.
struct Fixed {
  const char* key;
  const char* reason;
};
const Fixed kFixed[] = {
    {"line_sensors.count", "the firmware reads exactly five sensors: 5 is the only valid value"},
};

// Keys only a real camera takes (io::CameraSource sets them through
// cv::VideoCapture properties and reports what the camera accepted; the
// simulator models the automatic modes, not these backend values). Tested in
// tests/unit/io/test_camera_source.cpp and by `robocop run`'s report.
const Fixed kRealCameraOnly[] = {
    {"camera.exposure", "a real camera's manual exposure (CAP_PROP_EXPOSURE)"},
    {"camera.gain", "a real camera's gain (CAP_PROP_GAIN)"},
    {"camera.white_balance_k", "a real camera's white balance temperature (CAP_PROP_WB_TEMPERATURE)"},
};

template <class T>
const T* find_by_suffix(std::span<const T> list, const std::string& key) {
  for (const T& e : list) {
    const std::string k = e.key;
    if (key.size() >= k.size() && key.compare(key.size() - k.size(), k.size(), k) == 0) return &e;
  }
  return nullptr;
}

// Other values for a number `v` in `range`, most telling first.
std::vector<double> candidates(double v, const config::Range& range, bool integer) {
  std::vector<double> raw = {v * 0.5, v * 2.0, v * 1.5, v * 0.75, v + 1.0, v - 1.0, v + 0.1, v - 0.1};
  const bool lo = std::isfinite(range.lo), hi = std::isfinite(range.hi);
  if (hi) raw.insert(raw.end(), {range.hi, range.hi - 0.01 * (hi && lo ? range.hi - range.lo : 1.0)});
  if (lo) raw.insert(raw.end(), {range.lo, range.lo + 0.01 * (hi && lo ? range.hi - range.lo : 1.0)});
  if (hi && lo) raw.push_back((range.lo + range.hi) / 2);
  std::vector<double> out;
  for (double c : raw) {
    if (integer) c = std::round(c);
    if (!std::isfinite(c) || c == v || !range.contains(c)) continue;
    if (std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
  }
  return out;
}

// The variants of field `f` of `s`: a copy of `s` for each other value.
template <class S>
std::vector<S> variants(const S& s, const Field<S>& f) {
  std::vector<S> out;
  std::visit(
      [&](auto member) {
        using T = std::remove_cvref_t<decltype(s.*member)>;
        if constexpr (std::is_same_v<T, bool>) {
          out.push_back(s);
          out.back().*member = !(s.*member);
        } else if constexpr (std::is_same_v<T, std::array<double, 3>>) {
          for (double c : candidates((s.*member)[0], f.range, false)) {
            out.push_back(s);
            (out.back().*member)[0] = c;
          }
        } else {
          for (double c : candidates(static_cast<double>(s.*member), f.range, std::is_same_v<T, int>)) {
            out.push_back(s);
            out.back().*member = static_cast<T>(c);
          }
        }
      },
      f.member);
  return out;
}

// Loads a variant (nullopt: the file is invalid) and names the probe that
// sees a difference from the base ("" if none).
template <class Root>
using Judge = std::function<std::optional<std::string>(const Root&)>;

// The base's probe digests, computed when first asked for.
class Baseline {
public:
  explicit Baseline(Arena a) : arena_(std::move(a)), digests_(arena_probes().size()) {}
  std::string first_difference(const Arena& variant) {
    for (size_t i = 0; i < digests_.size(); ++i) {
      if (!digests_[i]) digests_[i] = arena_probes()[i].run(arena_);
      if (arena_probes()[i].run(variant) != *digests_[i]) return arena_probes()[i].name;
    }
    return "";
  }

private:
  Arena arena_;
  std::vector<std::optional<std::uint64_t>> digests_;
};

// For every field of one section: some valid variant must be judged different.
// `judge` compares with `base`; `judge_from` makes a judge for a mode's base.
template <class Root, class S>
void expect_every_key_matters(const std::string& prefix, std::span<const Field<S>> fields, const Root& base,
                              S& (*part)(Root&), const Judge<Root>& base_judge,
                              const std::function<Judge<Root>(const Root&)>& judge_from,
                              RobotDescription& (*robot_of)(Root&) = nullptr) {
  for (const Field<S>& f : fields) {
    const std::string key = prefix + f.key;
    Root mode_base = base;
    const Mode* mode = robot_of ? find_by_suffix<Mode>(kModes, key) : nullptr;
    if (mode && mode->set) mode->set(robot_of(mode_base));
    const Judge<Root> judge = mode && mode->set ? judge_from(mode_base) : base_judge;
    std::string tried, seen;
    int valid = 0;
    for (const S& v : variants(part(mode_base), f)) {
      Root r = mode_base;
      part(r) = v;
      const std::optional<std::string> diff = judge(r);
      const std::string value = config::field_value(v, f);
      if (!diff) continue;
      ++valid;
      tried += " " + value;
      if (!diff->empty()) {
        seen = value + " (" + *diff + ")";
        break;
      }
    }
    if (!seen.empty()) {
      std::printf("  %-40s %s%s\n", key.c_str(), seen.c_str(), mode ? " [mode: see kModes]" : "");
      continue;
    }
    const Fixed* fixed = find_by_suffix<Fixed>(kFixed, key);
    if (valid == 0 && fixed) {
      std::printf("  %-40s fixed: %s\n", key.c_str(), fixed->reason);
      continue;
    }
    if (const Fixed* real = find_by_suffix<Fixed>(kRealCameraOnly, key)) {
      std::printf("  %-40s real camera only: %s\n", key.c_str(), real->reason);
      continue;
    }
    ADD_FAILURE() << key << " changes nothing: " << (valid ? "tried" + tried : "no other valid value found")
                  << " (from " << config::field_value(part(mode_base), f) << ")";
  }
}

const std::string& default_arena_text() {
  static const std::string text = sim::arena_to_yaml(sim::default_arena());
  return text;
}

std::optional<Arena> read_arena(const std::string& text, const RobotDescription* robot = nullptr) {
  sim::ArenaReadOptions opt;
  opt.robot_override = robot;
  try {
    return sim::parse_arena_yaml(text, "variant.yaml", opt);
  } catch (const InputError&) {
    return std::nullopt;
  }
}

// The robot file route: `sim --robot FILE` on the default arena.
std::optional<Arena> arena_with_robot_file(const RobotDescription& r) {
  try {
    const RobotDescription read = config::parse_robot_yaml(config::robot_to_yaml(r), "variant-robot.yaml");
    return read_arena(default_arena_text(), &read);
  } catch (const InputError&) {
    return std::nullopt;
  }
}

Judge<RobotDescription> robot_judge(const RobotDescription& base) {
  const std::optional<Arena> a = arena_with_robot_file(base);
  if (!a) throw std::logic_error("the base robot does not load");
  auto baseline = std::make_shared<Baseline>(*a);
  return [baseline](const RobotDescription& r) -> std::optional<std::string> {
    const std::optional<Arena> v = arena_with_robot_file(r);
    if (!v) return std::nullopt;
    return baseline->first_difference(*v);
  };
}

// The arena file route. The last room's exit door is the one perturbed (no
// next room shares it); its line points at the door's centre follow it.
void follow_last_exit(Arena& a, const Arena& base) {
  sim::Room& room = a.rooms.back();
  const double shift = room.exit.offset_m - base.rooms.back().exit.offset_m;
  const bool along_y = room.exit.wall == sim::WallSide::West || room.exit.wall == sim::WallSide::East;
  const double centre = (along_y ? room.origin_m.y : room.origin_m.x) + base.rooms.back().exit.offset_m;
  for (Vec2& p : room.line_m) {
    double& c = along_y ? p.y : p.x;
    if (std::fabs(c - centre) < 1e-9) c += shift;
  }
}

Judge<Arena> arena_judge(const Arena& base) {
  const std::optional<Arena> a = read_arena(sim::arena_to_yaml(base));
  if (!a) throw std::logic_error("the base arena does not load");
  auto baseline = std::make_shared<Baseline>(*a);
  return [baseline, base](const Arena& variant) -> std::optional<std::string> {
    Arena moved = variant;
    follow_last_exit(moved, base);
    const std::optional<Arena> v = read_arena(sim::arena_to_yaml(moved));
    if (!v) return std::nullopt;
    return baseline->first_difference(*v);
  };
}

RobotDescription& whole_robot(RobotDescription& r) { return r; }
RobotDescription& arena_robot(Arena& a) { return a.robot; }

TEST(EveryKey, ProbesAreDeterministicAndBlindToNames) {
  const Arena a = *read_arena(default_arena_text());
  Arena renamed = a;
  renamed.name = "another name";
  Baseline baseline(a);
  EXPECT_EQ(baseline.first_difference(a), "");  // the same arena twice: no probe differs
  EXPECT_EQ(baseline.first_difference(renamed), "");  // a label changes nothing
  Arena lit = a;
  lit.lighting.ambient = 0.5;
  EXPECT_EQ(baseline.first_difference(lit), "tour");
}

TEST(EveryKey, RobotFile) {
  const RobotDescription r;
  const std::function<Judge<RobotDescription>(const RobotDescription&)> judge = robot_judge;
  const Judge<RobotDescription> j = robot_judge(r);
  expect_every_key_matters<RobotDescription, RobotDescription>("", config::robot_body_fields(), r, whole_robot, j, judge,
                                                               whole_robot);
  expect_every_key_matters<RobotDescription, robot::CameraParams>(
      "camera.", config::camera_fields(), r, [](RobotDescription& x) -> robot::CameraParams& { return x.camera; },
      j, judge, whole_robot);
  expect_every_key_matters<RobotDescription, robot::LineSensorParams>(
      "line_sensors.", config::line_sensor_fields(), r,
      [](RobotDescription& x) -> robot::LineSensorParams& { return x.line_sensors; }, j, judge, whole_robot);
  expect_every_key_matters<RobotDescription, robot::ShooterParams>(
      "shooter.", config::shooter_fields(), r, [](RobotDescription& x) -> robot::ShooterParams& { return x.shooter; },
      j, judge, whole_robot);
  expect_every_key_matters<RobotDescription, robot::CourseSpec>(
      "course.", config::course_fields(), r, [](RobotDescription& x) -> robot::CourseSpec& { return x.course; }, j, judge,
      whole_robot);
}

TEST(EveryKey, ArenaFileWorld) {
  const Arena a = *read_arena(default_arena_text());
  const std::function<Judge<Arena>(const Arena&)> judge = arena_judge;
  const Judge<Arena> j = arena_judge(a);
  expect_every_key_matters<Arena, Arena>("geometry.", sim::geometry_fields(), a, [](Arena& x) -> Arena& { return x; },
                                         j, judge, arena_robot);
  expect_every_key_matters<Arena, sim::Lighting>("lighting.", sim::lighting_fields(), a,
                                                 [](Arena& x) -> sim::Lighting& { return x.lighting; }, j, judge);
  expect_every_key_matters<Arena, sim::Rules>("rules.", sim::rules_fields(), a,
                                              [](Arena& x) -> sim::Rules& { return x.rules; }, j, judge);
  expect_every_key_matters<Arena, sim::Door>("rooms[last].exit.", sim::door_fields(), a,
                                             [](Arena& x) -> sim::Door& { return x.rooms.back().exit; }, j, judge);
  expect_every_key_matters<Arena, sim::WallPatch>("rooms[0].patches[0].", sim::patch_fields(), a,
                                                  [](Arena& x) -> sim::WallPatch& { return x.rooms[0].patches[0]; },
                                                  j, judge);
}

// The arena's `camera` and `robot` sections, laid over the built-in robot.
TEST(EveryKey, ArenaFileRobotSections) {
  const Arena a = *read_arena(default_arena_text());
  const std::function<Judge<Arena>(const Arena&)> judge = arena_judge;
  const Judge<Arena> j = arena_judge(a);
  expect_every_key_matters<Arena, RobotDescription>("robot.", config::robot_body_fields(), a, arena_robot, j, judge,
                                                    arena_robot);
  expect_every_key_matters<Arena, robot::CameraParams>(
      "camera.", config::camera_fields(), a, [](Arena& x) -> robot::CameraParams& { return x.robot.camera; }, j, judge,
      arena_robot);
  expect_every_key_matters<Arena, robot::LineSensorParams>(
      "robot.line_sensors.", config::line_sensor_fields(), a,
      [](Arena& x) -> robot::LineSensorParams& { return x.robot.line_sensors; }, j, judge, arena_robot);
  expect_every_key_matters<Arena, robot::ShooterParams>(
      "robot.shooter.", config::shooter_fields(), a,
      [](Arena& x) -> robot::ShooterParams& { return x.robot.shooter; }, j, judge, arena_robot);
}

std::optional<vision::ColourSet> read_colours(const vision::ColourSet& s) {
  try {
    return vision::parse_colours_yaml(vision::colours_to_yaml(s), "variant-colours.yaml");
  } catch (const InputError&) {
    return std::nullopt;
  }
}

Judge<vision::ColourSet> colour_judge(const vision::ColourSet& base) {
  const std::uint64_t d = colour_probe(*read_colours(base));
  return [d](const vision::ColourSet& s) -> std::optional<std::string> {
    const std::optional<vision::ColourSet> v = read_colours(s);
    if (!v) return std::nullopt;
    return colour_probe(*v) != d ? "perception" : "";
  };
}

// The colours file's keys outside its table, each with its changed value.
struct ColourExtra {
  const char* key;
  void (*change)(vision::ColourSet&);
};
const ColourExtra kColourExtras[] = {
    {"model", [](vision::ColourSet& s) { s.model = vision::ModelKind::Tutorial; }},
    {"tolerance", [](vision::ColourSet& s) { s.tolerance *= 0.5; }},
    {"samples[0].class", [](vision::ColourSet& s) { s.samples[0].cls = vision::ColourClass::Door; }},
    {"samples[0].bgr", [](vision::ColourSet& s) { s.samples[0].bgr[0] *= 0.5; }},
    {"samples[0].tolerance", [](vision::ColourSet& s) { s.samples[0].tolerance = s.tolerance * 0.5; }},
    {"samples[0].min_value", [](vision::ColourSet& s) { s.samples[0].min_value = s.min_value * 4; }},
};

TEST(EveryKey, ColoursFile) {
  const vision::ColourSet base = vision::default_colours();
  const std::function<Judge<vision::ColourSet>(const vision::ColourSet&)> judge = colour_judge;
  const Judge<vision::ColourSet> j = colour_judge(base);
  expect_every_key_matters<vision::ColourSet, vision::ColourSet>(
      "", vision::colour_set_fields(), base, [](vision::ColourSet& s) -> vision::ColourSet& { return s; }, j, judge);
  for (const ColourExtra& e : kColourExtras) {
    vision::ColourSet s = base;
    e.change(s);
    const std::optional<std::string> diff = j(s);
    ASSERT_TRUE(diff) << e.key << ": the changed file does not load";
    EXPECT_EQ(*diff, "perception") << e.key << " changes nothing";
  }
}

// The bands model's keys, on a bands file: each band's keys.
TEST(EveryKey, BandsColoursFile) {
  const vision::ColourSet base = vision::default_colours(vision::ModelKind::Bands);
  const std::function<Judge<vision::ColourSet>(const vision::ColourSet&)> judge = colour_judge;
  const Judge<vision::ColourSet> j = colour_judge(base);
  expect_every_key_matters<vision::ColourSet, vision::ColourBand>(
      "bands[0].", vision::band_fields(), base, [](vision::ColourSet& s) -> vision::ColourBand& { return s.bands[0]; },
      j, judge);
}

}  // namespace
}  // namespace robocop::testing
