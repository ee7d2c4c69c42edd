// The tutorial's line follower ("LINE FOLLOWING BY IMAGE PROCESSING"), as a
// pure analysis of a binary line image plus a follower that drives by it.
//
// Algorithm (the tutorial's steps, in order):
//  1. The line is white (255) on black in a binary image (the mask is given:
//     vision's Line class or a grey threshold, see `robocop line`).
//  2. Noise is removed by a minimum run length: within a row only a run of at
//     least `min_run_px` continuous white pixels counts (a horizontal opening).
//  3. 20 portions in 4 groups of 5 from the lower part of the image: the rows
//     from `band_top`·H to H−1 are cut into 20 equal strips; portion i
//     (0 = bottom) is the middle row of strip i counted from the bottom, i.e.
//     row y_i = top + floor((19 − i + 0.5)·(H − top)/20), top = floor(band_top·H).
//     Group g (0 = bottom, 3 = top) holds portions 5g .. 5g+4.
//  4. Each portion is the row's longest run of continuous white pixels, if it
//     is at least min_run_px long ("considerable length").
//  5. The centre of area of each group: the mean x of all white pixels of its
//     portions (runs weighted by their length). A group sees the road when at
//     least `min_portions` of its 5 rows do.
//  6. Decision, bottom group first (e0 = (cx − c0)/(W/2), + = road to the left):
//     no road in the bottom group → Reverse (NoRoad);
//     |e0| > threshold1 → turn toward the road (BottomDeviation);
//     no road in the second group → turn toward the side where the bottom
//       group sees the road (UpperLost) — Forward if |e0| ≤ upper_lost_deadband,
//       our addition: with the road dead ahead (the line ends at the last exit
//       door) there is no side to turn to;
//     |e1| > threshold2 with e1 = (c0 − c1)/(W/2) → turn (SecondDeviation);
//     no road in both upper groups → as for no road in the second (UpperLost);
//     else Forward (Centred).
// Guarantees: analyse_tutorial_line() is pure and allocation-free (fixed-size
// arrays), reads rows through row pointers, and throws std::invalid_argument
// for an empty or non-CV_8UC1 mask or a mask shorter than 20 band rows.
#pragma once

#include <array>
#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "control/line_following.h"

namespace robocop::control {

inline constexpr int kTutorialGroups = 4;
inline constexpr int kTutorialPortionsPerGroup = 5;
inline constexpr int kTutorialPortions = kTutorialGroups * kTutorialPortionsPerGroup;

struct TutorialLineParams {
  double band_top = 0.5;            // fraction of the height where the 20 rows start
  int min_run_px = 4;               // "considerable length of continuous white pixels"
  int min_portions = 2;             // of 5, for a group to see the road
  double threshold1 = 0.25;         // bottom group deviation, fraction of the half-width
  double threshold2 = 0.15;         // second vs bottom, fraction of the half-width
  double upper_lost_deadband = 0.1; // fraction of the half-width
};

enum class TutorialDecision { Forward, Left, Right, Reverse };
enum class TutorialRule { NoRoad, BottomDeviation, UpperLost, SecondDeviation, Centred };

const char* to_string(TutorialDecision d);
const char* to_string(TutorialRule r);

struct TutorialLineResult {
  std::array<int, kTutorialPortions> rows{};      // image row of portion i (0 = bottom)
  std::array<int, kTutorialPortions> run_x0{};    // its run [x0, x1), or −1 when none
  std::array<int, kTutorialPortions> run_x1{};
  std::array<std::optional<double>, kTutorialGroups> centres{};  // x [px], group 0 = bottom
  std::array<int, kTutorialGroups> portions{};    // rows with a run, per group
  TutorialDecision decision = TutorialDecision::Reverse;
  TutorialRule rule = TutorialRule::NoRoad;
  double error = 0.0;        // e0 = (cx − c0)/(W/2), + = road left; 0 when no road
  double second_error = 0.0; // e1 = (c0 − c1)/(W/2), 0 unless both exist
};

// Throws std::invalid_argument on a bad mask (see above) or bad parameters.
TutorialLineResult analyse_tutorial_line(const cv::Mat& mask, const TutorialLineParams& p);

// How the follower turns each decision into a Steer (discrete, like the
// tutorial's bot: straight, fixed turns, reverse).
struct TutorialSteerParams {
  double forward = 1.0;       // Forward
  double turn_forward = 0.35; // forward part while turning
  double turn = 0.8;          // BottomDeviation and UpperLost turns
  double gentle_turn = 0.5;   // SecondDeviation turns ("considerably turn")
  double reverse = 0.5;       // Reverse (backwards, no turn)
};

class TutorialLineFollower final : public LineFollower {
public:
  explicit TutorialLineFollower(const TutorialLineParams& line = {}, const TutorialSteerParams& steer = {});

  // Analyses a new mask when one arrives; otherwise repeats the last Steer.
  Steer update(const LineInput& in) override;
  void reset() override;
  std::string name() const override { return "tutorial"; }
  const char* error_unit() const override { return "half-widths"; }  // of the image, + = line to the left

  const TutorialLineResult& last_result() const { return last_; }
  Steer steer_for(const TutorialLineResult& r) const;

private:
  TutorialLineParams line_;
  TutorialSteerParams steer_;
  TutorialLineResult last_;
  Steer last_steer_;
};

}  // namespace robocop::control
