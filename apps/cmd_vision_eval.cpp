// `robocop vision-eval`: accuracy of target detection on rendered frames with
// the renderer's per-pixel ground truth, by darkness level, for the chroma
// model and the tutorial's BGR ± 10 box on the same frames; with --distances
// also the error of the distances measured to the targets found, through a
// lens (--lens, --camera-calib) corrected as --correct says.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "apps/cli_checks.h"
#include "apps/commands.h"
#include "common/errors.h"
#include "sim/arena_generator.h"
#include "apps/vision_eval_lens.h"
#include "apps/vision_eval_look.h"
#include "apps/vision_eval_tracker.h"
#include "sim/frame_sampler.h"
#include "vision/camera_calibration.h"
#include "vision/image_io.h"
#include "vision/camera_model.h"
#include "vision/colours_file.h"
#include "vision/evaluation.h"
#include "vision/overlay.h"
#include "vision/perception.h"

namespace robocop::cli {

namespace {

// The camera faces along the line ± up to this: beyond 180 degrees the yaws repeat.
constexpr double kMaxYawLimit_deg = 180.0;

struct EvalArgs {
  int frames = 2200;
  int levels = 11;
  std::uint64_t seed = 1;
  int width = 640, height = 480;
  int min_px = 200;
  int min_level = 0;
  int rooms = 3;
  int frames_per_arena = 20;
  double max_yaw_deg = 40.0;
  bool no_distractors = false;
  bool json = false;
  bool explain = false;
  std::string colours;
  std::string dump;
  std::string shape = "cylinder";
  std::string lens;          // k1,k2,p1,p2,k3 of the rendered lens
  std::string camera_calib;  // calibration file: the model's camera (and the rendered one's unless --lens)
  std::string correct = "image";
  bool distances = false;
  std::optional<robot::CameraParams> render_lens;  // from lens and camera_calib (vision_eval_lens.h)
  FrameLook look;                                   // paints, camera response, gloss, JPEG, blur
};

// For each missed target, the largest blob on it and why it was not a target.
void explain_misses(const vision::Perception& p, const cv::Mat& labels, const std::vector<int>& missed,
                    double ambient, int frame) {
  vision::ShapeAnalyser sa;
  for (int m : missed) {
    const auto label = static_cast<std::uint8_t>(m + 1);
    int best = -1, best_overlap = 0;
    const auto blobs = p.blobs();
    for (std::size_t i = 0; i < blobs.size(); ++i) {
      int ov = 0;
      for (const auto& r : p.segmenter().runs_of(blobs[i])) {
        const std::uint8_t* row = labels.ptr<std::uint8_t>(r.y);
        for (int x = r.x0; x < r.x1; ++x) ov += row[x] == label;
      }
      if (ov > best_overlap) {
        best_overlap = ov;
        best = static_cast<int>(i);
      }
    }
    const int px = cv::countNonZero(labels == label);
    if (best < 0) {
      std::printf("miss amb %.2f frame %d target %d (%d px): no blob on it\n", ambient, frame, m, px);
      continue;
    }
    const auto& b = blobs[static_cast<std::size_t>(best)];
    const auto shape = sa.analyse(b, p.segmenter().runs_of(b), p.options().targets.shape);
    const auto df = p.camera().distance_from_floor(b.y + b.h);
    const auto dh = p.camera().distance_from_height(b.h);
    std::printf("miss amb %.2f frame %d target %d (%d px): blob %s area %d (%d on target) box %d,%d %dx%d corners %d "
                "solidity %.2f angle_err %.1f d_floor %.2f d_height %.2f exp_w %.1f\n",
                ambient, frame, m, px, vision::class_name(b.cls), b.area, best_overlap, b.x, b.y, b.w, b.h,
                shape.corners, shape.solidity, shape.max_angle_error_deg, df.value_or(-1), dh.value_or(-1),
                df ? p.camera().width_rows_at(*df) : -1.0);
    // What the pipeline judged on this blob: the whole blob or its split parts.
    for (const auto& c : p.candidates()) {
      if (c.blob != best) continue;
      int ov = 0;
      for (const auto& r : p.candidate_runs(c)) {
        const std::uint8_t* row = labels.ptr<std::uint8_t>(r.y);
        for (int x = r.x0; x < r.x1; ++x) ov += row[x] == label;
      }
      std::printf("    %s box %d,%d %dx%d (%d on target): %s\n", c.part ? "part" : "whole", c.x, c.y, c.w, c.h, ov,
                  c.verdict);
    }
  }
}

struct Model {
  std::string name;
  vision::ColourSet colours;
  std::vector<vision::Score> by_level;
  std::unique_ptr<vision::Perception> perception;
  vision::DistanceErrors distance_errors;
};

void check_args(const EvalArgs& a) {
  if (a.frames < 1 || a.levels < 1 || a.levels > 101) throw InputError("vision-eval: --frames must be >= 1 and --levels 1..101");
  if (a.width < 32 || a.height < 24 || a.width > 4096 || a.height > 4096)
    throw InputError("vision-eval: --width/--height out of range (expected 32..4096 x 24..4096)");
  if (a.min_px < 1) throw InputError("vision-eval: --min-px must be >= 1");
  if (a.shape != "cylinder" && a.shape != "any") throw InputError("vision-eval: --shape must be 'cylinder' or 'any'");
  if (!vision::lens_correction(a.correct)) throw InputError("vision-eval: --correct must be 'image', 'points' or 'none'");
}

std::vector<Model> make_models(const EvalArgs& a) {
  std::vector<Model> models;
  if (!a.colours.empty()) {
    models.push_back({"file", vision::load_colours_file(a.colours), {}, {}, {}});
  } else {
    models.push_back({"bands", vision::default_colours(vision::ModelKind::Bands), {}, {}, {}});
    models.push_back({"chroma", vision::default_colours(vision::ModelKind::Chroma), {}, {}, {}});
    models.push_back({"tutorial", vision::default_colours(vision::ModelKind::Tutorial), {}, {}, {}});
  }
  for (auto& m : models) m.by_level.assign(static_cast<std::size_t>(a.levels), {});
  return models;
}

vision::PerceptionOptions perception_options(const EvalArgs& a) {
  vision::PerceptionOptions po;
  po.lens = *vision::lens_correction(a.correct);
  po.targets.filter = a.shape == "any" ? vision::ShapeFilter::Any : vision::ShapeFilter::Cylinder;
  po.targets.min_area = std::max(1, static_cast<int>(std::lround(60.0 * a.width * a.height / (640.0 * 480.0))));
  return po;
}

// Where a frame comes from: its darkness level's ambient light, its arena's
// seed and its number within the level.
struct FrameOrigin {
  double ambient;
  std::uint64_t arena_seed;
  int frame;
};

void print_false_detections(std::span<const vision::Target> found, const std::vector<int>& falses,
                            const FrameOrigin& at) {
  for (int d : falses) {
    const auto& t = found[static_cast<std::size_t>(d)];
    std::printf("false amb %.2f frame %d: %s box %d,%d %dx%d area %d corners %d solidity %.2f angle_err %.1f "
                "distance %.2f (source %d) confidence %.2f\n",
                at.ambient, at.frame, vision::class_name(t.kind), t.x, t.y, t.w, t.h, t.area, t.shape.corners,
                t.shape.solidity, t.shape.max_angle_error_deg, t.distance_m, static_cast<int>(t.distance_source),
                t.confidence);
  }
}

// Writes the raw frame and the frame with the detections drawn.
void dump_frame(const std::string& dir, const cv::Mat& bgr, std::span<const vision::Target> found,
                const vision::Score& s, const FrameOrigin& at) {
  cv::Mat shot = bgr.clone();
  vision::draw_targets(shot, found);
  char name[256];
  std::snprintf(name, sizeof name, "%s/amb%.2f_seed%llu_f%d_raw.png", dir.c_str(), at.ambient,
                static_cast<unsigned long long>(at.arena_seed), at.frame);
  vision::save_image(bgr, name);
  std::snprintf(name, sizeof name, "%s/amb%.2f_seed%llu_f%d_miss%ld_fp%ld_dup%ld.png", dir.c_str(), at.ambient,
                static_cast<unsigned long long>(at.arena_seed), at.frame, s.visible - s.found, s.false_positives,
                s.duplicates);
  vision::save_image(shot, name);
}

// The relative distance errors of the correct detections whose distance
// comes from their height, floor contact or width (a bound is no estimate).
void add_distance_errors(std::span<const vision::Target> found, const std::vector<int>& correct_on,
                         const sim::SampledFrame& frame, vision::DistanceErrors& errors) {
  for (std::size_t d = 0; d < found.size(); ++d) {
    const vision::DistanceSource src = found[d].distance_source;
    if (correct_on[d] < 0 || src == vision::DistanceSource::Bound || src == vision::DistanceSource::None) continue;
    errors.add(found[d].distance_m, frame.targets[static_cast<std::size_t>(correct_on[d])].distance_m);
  }
}

// Scores one frame with every model into its level's row; the first model's
// misses and false detections are explained or dumped when asked.
void score_models(const EvalArgs& a, std::vector<Model>& models, const sim::SampledFrame& frame,
                  std::span<const vision::ColourClass> kinds, std::size_t level, const FrameOrigin& at,
                  int min_level_raw, long& dumped) {
  for (auto& m : models) {
    const bool first = &m == &models.front();
    const auto found = m.perception->process(frame.bgr);
    // Scored in the image perception measured: the undistorted one, if so.
    const cv::Mat* undistorted = m.perception->undistorted();
    cv::Mat mapped;
    if (undistorted) m.perception->map_like_frame(frame.labels, mapped);
    const cv::Mat& labels = undistorted ? mapped : frame.labels;
    const cv::Mat& bgr = undistorted ? *undistorted : frame.bgr;
    std::vector<int> missed, falses, correct_on, duplicate_of;
    vision::Score s = vision::score_frame(found, *m.perception, labels, kinds, a.min_px, &missed, &falses, &bgr,
                                          min_level_raw, &correct_on, &duplicate_of);
    std::vector<int> lands_on(correct_on);
    for (std::size_t d = 0; d < found.size(); ++d)
      if (duplicate_of[d] >= 0) lands_on[d] = duplicate_of[d];
    s.split_tracks = split_tracks(found, lands_on, frame.pose);
    if (a.distances) add_distance_errors(found, correct_on, frame, m.distance_errors);
    if (a.explain && first) print_false_detections(found, falses, at);
    m.by_level[level] += s;
    if (a.explain && first) explain_misses(*m.perception, labels, missed, at.ambient, at.frame);
    if (!a.dump.empty() && first && (s.found < s.visible || s.false_positives || s.confusions || s.duplicates) &&
        dumped < 200) {
      dump_frame(a.dump, bgr, found, s, at);
      ++dumped;
    }
  }
}

// Frames [f0, f0 + frames_per_arena) of darkness level `level`, in one new arena.
void evaluate_arena(const EvalArgs& a, std::vector<Model>& models, int level, int f0, int per_level,
                    sim::SampledFrame& frame, long& dumped) {
  const double ambient = a.levels == 1 ? 0.0 : 1.0 - static_cast<double>(level) / (a.levels - 1);
  sim::GeneratorOptions go;
  go.rooms = a.rooms;
  go.ambient = ambient;
  go.distractors = !a.no_distractors;
  const std::uint64_t arena_seed =
      a.seed * 1000003ull + static_cast<std::uint64_t>(level) * 1009ull + static_cast<std::uint64_t>(f0);
  sim::Arena arena = sim::generate_arena(arena_seed, go);
  apply_look(a.look, arena, arena_seed);
  sim::FrameSampler sampler(std::move(arena), {a.width, a.height, a.max_yaw_deg, arena_seed ^ 0x5eedULL, a.render_lens,
                                               a.look.yaw_rate_radps()});
  const vision::CameraModel cm = a.camera_calib.empty() ? vision::camera_model_of(sampler.robot())
                                                        : vision::camera_model_from(sampler.robot(), a.camera_calib);
  const vision::PerceptionOptions po = perception_options(a);
  for (auto& m : models) {
    m.perception = std::make_unique<vision::Perception>(m.colours, cm, po);
    m.perception->record_candidates(a.explain);
  }
  std::vector<vision::ColourClass> kinds;
  for (const auto& t : sampler.world().targets())
    kinds.push_back(t.target.kind == sim::TargetKind::Criminal ? vision::ColourClass::Criminal
                                                               : vision::ColourClass::Hostage);
  // --min-level is a linear level (the sensor's noise is in linear levels): the raw level it encodes to.
  const int min_level_raw =
      a.min_level <= 0 ? 0
                       : static_cast<int>(std::ceil(255.0 * encode(cm.response, a.min_level / 255.0) - 1e-9));
  for (int f = f0; f < std::min(per_level, f0 + a.frames_per_arena); ++f) {
    sampler.next(frame);
    score_models(a, models, frame, kinds, static_cast<std::size_t>(level), {ambient, arena_seed, f}, min_level_raw,
                 dumped);
  }
}

void report_distances(const EvalArgs& a, const Model& m, nlohmann::json& out) {
  const vision::DistanceErrors& e = m.distance_errors;
  constexpr double kMedian = 0.5, kTail = 0.95;
  if (!a.json)
    std::printf("  distance error over %zu correct detections (lens correction %s): median %.2f %%, 95th percentile "
                "%.2f %%, median signed %+.2f %%\n", e.count(), a.correct.c_str(), 100.0 * e.quantile(kMedian),
                100.0 * e.quantile(kTail), 100.0 * e.bias());
  out["distance"] = {{"targets", e.count()}, {"correction", a.correct}, {"median", e.quantile(kMedian)},
                     {"p95", e.quantile(kTail)}, {"bias", e.bias()}};
}

void report(const EvalArgs& a, const std::vector<Model>& models) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& m : models) {
    vision::Score total;
    nlohmann::json rows = nlohmann::json::array();
    if (!a.json) {
      std::printf("model %s (%dx%d, visible = at least %d px%s)\n", m.name.c_str(), a.width, a.height, a.min_px,
                  a.min_level > 0 ? (" at level >= " + std::to_string(a.min_level)).c_str() : "");
      std::printf("  darkness  frames  visible  recall    hostages  detections  precision  confusions  false  dups  splits\n");
    }
    for (int level = 0; level < a.levels; ++level) {
      const auto& s = m.by_level[static_cast<std::size_t>(level)];
      total += s;
      const double darkness = a.levels == 1 ? 1.0 : static_cast<double>(level) / (a.levels - 1);
      if (!a.json)
        std::printf("  %8.2f  %6ld  %7ld  %6.2f %%  %6.2f %%  %10ld  %7.2f %%  %10ld  %5ld  %4ld  %6ld\n", darkness,
                    s.frames, s.visible, 100.0 * s.recall(), 100.0 * s.hostage_recall(), s.detections,
                    100.0 * s.precision(), s.confusions, s.false_positives, s.duplicates, s.split_tracks);
      rows.push_back({{"darkness", darkness}, {"frames", s.frames}, {"visible", s.visible}, {"found", s.found},
                      {"detections", s.detections}, {"correct", s.correct}, {"duplicates", s.duplicates},
                      {"split_tracks", s.split_tracks},
                      {"confusions", s.confusions}, {"false_positives", s.false_positives},
                      {"recall", s.recall()}, {"hostage_recall", s.hostage_recall()}, {"precision", s.precision()}});
    }
    if (!a.json)
      std::printf("  %8s  %6ld  %7ld  %6.2f %%  %6.2f %%  %10ld  %7.2f %%  %10ld  %5ld  %4ld  %6ld\n", "all",
                  total.frames, total.visible, 100.0 * total.recall(), 100.0 * total.hostage_recall(),
                  total.detections, 100.0 * total.precision(), total.confusions, total.false_positives,
                  total.duplicates, total.split_tracks);
    out[m.name] = {{"levels", rows},
                   {"total", {{"frames", total.frames}, {"visible", total.visible}, {"found", total.found},
                              {"recall", total.recall()}, {"hostage_recall", total.hostage_recall()},
                              {"hostages_visible", total.hostages_visible}, {"precision", total.precision()},
                              {"confusions", total.confusions}, {"false_positives", total.false_positives},
                              {"duplicates", total.duplicates}, {"split_tracks", total.split_tracks}}}};
    if (a.distances) report_distances(a, m, out[m.name]);
  }
  if (a.json) std::printf("%s\n", out.dump(2).c_str());
}

void run(EvalArgs a) {
  check_args(a);
  a.render_lens = rendered_lens(a.width, a.height, a.lens, a.camera_calib);
  std::vector<Model> models = make_models(a);
  if (!a.dump.empty()) std::filesystem::create_directories(a.dump);
  const int per_level = (a.frames + a.levels - 1) / a.levels;
  sim::SampledFrame frame;
  long dumped = 0;
  for (int level = 0; level < a.levels; ++level)
    for (int f0 = 0; f0 < per_level; f0 += a.frames_per_arena)
      evaluate_arena(a, models, level, f0, per_level, frame, dumped);
  report(a, models);
}

}  // namespace

void add_vision_eval_command(CLI::App& root, int& exit_code) {
  auto args = std::make_shared<EvalArgs>();
  CLI::App* cmd = root.add_subcommand(
      "vision-eval",
      "Measure target detection on rendered frames against the renderer's ground truth.\n"
      "Frames are spread evenly over darkness levels 0 (lit) .. 1 (pitch dark), with a new random\n"
      "arena every --frames-per-arena frames, the camera on the line facing along it ± --max-yaw.\n"
      "Without --colours the bands model (default), the chroma model and the tutorial's BGR ± 10 box run\n"
      "on the same frames.\n"
      "  robocop vision-eval --frames 2200            the table in docs/vision.md\n"
      "  robocop vision-eval --frames 110 --json      quick check, machine-readable");
  cmd->add_option("--frames", args->frames, "Number of frames in all")->capture_default_str();
  cmd->add_option("--levels", args->levels, "Darkness levels, evenly spaced from 0 to 1")->capture_default_str();
  cmd->add_option("--seed", args->seed, "Base seed of arenas and poses")->check(u64_decimal())->capture_default_str();
  cmd->add_option("--width", args->width, "Frame width [px]")->capture_default_str();
  cmd->add_option("--height", args->height, "Frame height [px]")->capture_default_str();
  cmd->add_option("--min-px", args->min_px, "A target is visible with at least this many pixels")->capture_default_str();
  cmd->add_option("--min-level", args->min_level,
                  "Count only target pixels whose brightest channel reaches this linear level (the camera's response "
                  "undone) towards visibility")
      ->capture_default_str();
  cmd->add_option("--rooms", args->rooms, "Rooms per generated arena")->capture_default_str();
  cmd->add_option("--frames-per-arena", args->frames_per_arena, "Frames rendered in each arena")->capture_default_str();
  cmd->add_option("--max-yaw", args->max_yaw_deg, "Largest yaw offset from the line's direction [deg]")
      ->check(CLI::Range(0.0, kMaxYawLimit_deg))
      ->capture_default_str();
  cmd->add_option("--shape", args->shape, "Shape filter: cylinder or any")->capture_default_str();
  cmd->add_flag("--no-distractors", args->no_distractors, "Arenas without wall patches and the red light");
  cmd->add_option("--colours", args->colours, "Evaluate this colours file instead of the two default models");
  cmd->add_option("--dump", args->dump, "Write annotated frames with misses or false detections here (first model)");
  cmd->add_flag("--json", args->json, "Print JSON instead of a table");
  cmd->add_option("--lens", args->lens, "Render through this lens distortion: k1,k2,p1,p2,k3 (OpenCV's order)");
  cmd->add_option("--camera-calib", args->camera_calib,
                  "Calibration file (camera-calibrate): the camera model, and the rendered lens unless --lens");
  cmd->add_option("--correct", args->correct, "Lens correction: image (undistort the frame), points or none")
      ->capture_default_str();
  cmd->add_flag("--distances", args->distances,
                "Also report the relative error of the distances to the targets found (median, 95th percentile)");
  add_look_options(*cmd, args->look);
  cmd->add_flag("--explain", args->explain, "Print, for each missed target, the blob on it and the verdict on the whole blob or each part it was cut into");
  cmd->callback([args, &exit_code] {
    if (args->frames_per_arena < 1) throw InputError("vision-eval: --frames-per-arena must be >= 1");
    if (args->rooms < 1 || args->rooms > 8) throw InputError("vision-eval: --rooms must be 1..8");
    run(*args);
    exit_code = 0;
  });
}

ROBOCOP_COMMAND(add_vision_eval_command);

}  // namespace robocop::cli
