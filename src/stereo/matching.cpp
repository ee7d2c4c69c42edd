#include "stereo/matching.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace robocop::stereo {

namespace {

struct Candidate {
  Match m;
  double cost;
};

// How far the rows of the two boxes disagree, in tolerances (> 1: not one point's rows).
double row_disagreement(const RectifiedTarget& l, const RectifiedTarget& r, const MatchOptions& o) {
  const double tol = o.row_tol_px + o.row_tol_frac * std::max(l.y1 - l.y0, r.y1 - r.y0);
  double worst = std::abs(l.cy - r.cy) / tol;
  if (!l.cut_top && !r.cut_top) worst = std::max(worst, std::abs(l.y0 - r.y0) / tol);
  if (!l.cut_bottom && !r.cut_bottom) worst = std::max(worst, std::abs(l.y1 - r.y1) / tol);
  // A box cut on one side only is still compared on its centroid and the other side.
  return worst;
}

std::optional<Candidate> candidate(int i, int j, const RectifiedTarget& l, const RectifiedTarget& r, double bf,
                                   const MatchOptions& o) {
  if (l.kind != r.kind) return std::nullopt;
  const bool cut_l = l.cut_left || r.cut_left, cut_r = l.cut_right || r.cut_right;
  if (cut_l && cut_r) return std::nullopt;  // no edge both images show
  const double d = cut_l ? l.x1 - r.x1 : cut_r ? l.x0 - r.x0 : l.cx - r.cx;
  if (!(d > 0.0) || d > bf / o.min_range_m) return std::nullopt;
  const double rows = row_disagreement(l, r, o);
  if (!(rows <= 1.0)) return std::nullopt;
  const double size = std::abs(std::log((l.y1 - l.y0) / std::max(r.y1 - r.y0, 1e-9)));
  const bool cut = l.cut_top || l.cut_bottom || r.cut_top || r.cut_bottom;
  if (!cut && size > std::log1p(o.size_tol)) return std::nullopt;
  double mono = 0.0;
  if (l.mono_distance_m > 0.0) {
    mono = std::abs(std::log(bf / d / l.mono_distance_m));
    if (mono > std::log1p(o.mono_tol)) return std::nullopt;
  }
  return Candidate{{i, j, d}, rows + size + mono};
}

}  // namespace

std::vector<Match> match_targets(std::span<const RectifiedTarget> left, std::span<const RectifiedTarget> right,
                                 double baseline_focal_px_m, const MatchOptions& options) {
  std::vector<Candidate> all;
  for (std::size_t i = 0; i < left.size(); ++i)
    for (std::size_t j = 0; j < right.size(); ++j)
      if (auto c = candidate(static_cast<int>(i), static_cast<int>(j), left[i], right[j], baseline_focal_px_m, options))
        all.push_back(*c);
  std::stable_sort(all.begin(), all.end(), [](const Candidate& a, const Candidate& b) { return a.cost < b.cost; });
  std::vector<bool> left_used(left.size()), right_used(right.size());
  std::vector<Match> out;
  for (const Candidate& c : all) {
    if (left_used[static_cast<std::size_t>(c.m.left)] || right_used[static_cast<std::size_t>(c.m.right)]) continue;
    left_used[static_cast<std::size_t>(c.m.left)] = right_used[static_cast<std::size_t>(c.m.right)] = true;
    out.push_back(c.m);
  }
  std::sort(out.begin(), out.end(), [](const Match& a, const Match& b) { return a.left < b.left; });
  return out;
}

}  // namespace robocop::stereo
