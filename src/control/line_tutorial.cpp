#include "control/line_tutorial.h"

#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace robocop::control {

const char* to_string(TutorialDecision d) {
  switch (d) {
    case TutorialDecision::Forward: return "forward";
    case TutorialDecision::Left: return "left";
    case TutorialDecision::Right: return "right";
    case TutorialDecision::Reverse: return "reverse";
  }
  return "?";
}

const char* to_string(TutorialRule r) {
  switch (r) {
    case TutorialRule::NoRoad: return "no road";
    case TutorialRule::BottomDeviation: return "bottom deviation";
    case TutorialRule::UpperLost: return "upper lost";
    case TutorialRule::SecondDeviation: return "second deviation";
    case TutorialRule::Centred: return "centred";
  }
  return "?";
}

namespace {

// Longest run of non-zero bytes in row[0..width); x1 = 0 when none.
void longest_run(const std::uint8_t* row, int width, int& best_x0, int& best_x1) {
  best_x0 = 0;
  best_x1 = 0;
  int x = 0;
  while (x < width) {
    while (x < width && row[x] == 0) ++x;
    const int x0 = x;
    while (x < width && row[x] != 0) ++x;
    if (x - x0 > best_x1 - best_x0) {
      best_x0 = x0;
      best_x1 = x;
    }
  }
}

TutorialDecision toward(double e) { return e > 0.0 ? TutorialDecision::Left : TutorialDecision::Right; }

}  // namespace

TutorialLineResult analyse_tutorial_line(const cv::Mat& mask, const TutorialLineParams& p) {
  if (mask.empty() || mask.type() != CV_8UC1)
    throw std::invalid_argument("analyse_tutorial_line: mask must be a non-empty CV_8UC1 image");
  if (!(p.band_top >= 0.0 && p.band_top < 1.0) || p.min_run_px < 1 || p.min_portions < 1 ||
      p.min_portions > kTutorialPortionsPerGroup || !(p.threshold1 >= 0.0) || !(p.threshold2 >= 0.0) ||
      !(p.upper_lost_deadband >= 0.0))
    throw std::invalid_argument("analyse_tutorial_line: parameters out of range");
  const int h = mask.rows, w = mask.cols;
  const int top = static_cast<int>(std::floor(p.band_top * h));
  if (h - top < kTutorialPortions)
    throw std::invalid_argument("analyse_tutorial_line: the band holds fewer than 20 rows");

  TutorialLineResult r;
  const double strip = static_cast<double>(h - top) / kTutorialPortions;
  std::array<double, kTutorialGroups> sum_x{};
  std::array<int, kTutorialGroups> area{};
  for (int i = 0; i < kTutorialPortions; ++i) {
    const int y = top + static_cast<int>(std::floor((kTutorialPortions - 1 - i + 0.5) * strip));
    r.rows[static_cast<std::size_t>(i)] = y;
    int x0 = 0, x1 = 0;
    longest_run(mask.ptr<std::uint8_t>(y), w, x0, x1);
    const auto k = static_cast<std::size_t>(i);
    if (x1 - x0 >= p.min_run_px) {
      r.run_x0[k] = x0;
      r.run_x1[k] = x1;
      const auto g = static_cast<std::size_t>(i / kTutorialPortionsPerGroup);
      // Centre of area of pixels x0..x1−1 (pixel centres at x + 0.5).
      sum_x[g] += (x1 - x0) * 0.5 * (x0 + x1);
      area[g] += x1 - x0;
      ++r.portions[g];
    } else {
      r.run_x0[k] = -1;
      r.run_x1[k] = -1;
    }
  }
  for (std::size_t g = 0; g < kTutorialGroups; ++g)
    if (r.portions[g] >= p.min_portions) r.centres[g] = sum_x[g] / area[g];

  const double cx = w / 2.0, half = w / 2.0;
  if (!r.centres[0]) {
    r.decision = TutorialDecision::Reverse;
    r.rule = TutorialRule::NoRoad;
    return r;
  }
  r.error = (cx - *r.centres[0]) / half;
  if (r.centres[1]) r.second_error = (*r.centres[0] - *r.centres[1]) / half;

  const auto upper_lost = [&] {
    r.rule = TutorialRule::UpperLost;
    r.decision = std::abs(r.error) <= p.upper_lost_deadband ? TutorialDecision::Forward : toward(r.error);
  };
  if (std::abs(r.error) > p.threshold1) {
    r.rule = TutorialRule::BottomDeviation;
    r.decision = toward(r.error);
  } else if (!r.centres[1]) {
    upper_lost();
  } else if (std::abs(r.second_error) > p.threshold2) {
    r.rule = TutorialRule::SecondDeviation;
    r.decision = toward(r.second_error);
  } else if (!r.centres[2] && !r.centres[3]) {
    upper_lost();
  } else {
    r.rule = TutorialRule::Centred;
    r.decision = TutorialDecision::Forward;
  }
  return r;
}

TutorialLineFollower::TutorialLineFollower(const TutorialLineParams& line, const TutorialSteerParams& steer)
    : line_(line), steer_(steer) {}

Steer TutorialLineFollower::steer_for(const TutorialLineResult& r) const {
  Steer s;
  s.error = r.error;
  s.line_seen = r.decision != TutorialDecision::Reverse;
  const double turn = r.rule == TutorialRule::SecondDeviation ? steer_.gentle_turn : steer_.turn;
  switch (r.decision) {
    case TutorialDecision::Forward: s.forward = steer_.forward; break;
    case TutorialDecision::Left: s.forward = steer_.turn_forward; s.turn = turn; break;
    case TutorialDecision::Right: s.forward = steer_.turn_forward; s.turn = -turn; break;
    case TutorialDecision::Reverse: s.forward = -steer_.reverse; break;
  }
  return s;
}

Steer TutorialLineFollower::update(const LineInput& in) {
  if (in.line_mask) {
    last_ = analyse_tutorial_line(*in.line_mask, line_);
    last_steer_ = steer_for(last_);
  }
  return last_steer_;
}

void TutorialLineFollower::reset() {
  last_ = TutorialLineResult{};
  last_steer_ = Steer{};
}

}  // namespace robocop::control
