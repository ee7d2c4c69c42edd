#include "vision/blob_split_stages.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace robocop::vision {

namespace {

constexpr int kStepMinPx = 2;             // [px] a step up to this is the pixel grid's, not two cylinders…
constexpr double kStepHeightFrac = 0.02;  // …nor one up to this [of the blob's height] in a near, tall blob's outline
constexpr std::size_t kFlatColumns = 3;   // [columns] flat on each side of a firm cut: a step, not an arc
constexpr std::size_t kMinCutGap = 3;     // [columns] between firm cuts, and an edge cut and the last: no part narrower
constexpr int kEdgeBandDivisor = 4;       // a quarter of the rows off each end: the middle half votes
constexpr int kMaxVotingRows = 48;        // [rows] enough evidence for an edge; more only cost time
constexpr std::size_t kEdgeEndColumns = 2;  // [columns] at either end hold no edge cut: it would cut off a sliver
constexpr int kMinVotingRows = 4;         // [rows] common to two columns for their edge to count: fewer are noise
constexpr int kNeighbourVoteDivisor = 2;  // a step straddling two columns: its neighbour's votes count half
constexpr std::size_t kNotchEndDivisor = 5;  // a fifth off each end: a notch lies in the middle three fifths
constexpr double kNotchMinWidths = 1.6;   // [cylinder widths] a part narrower holds no two feet to notch between
constexpr int kShallowNotchRows = 1;      // [rows] a notch no deeper than this is the pixel grid's
constexpr int kNearestTolMinRows = 2;     // [rows] a nearest cylinder's foot and top lie within this…
constexpr double kNearestTolFrac = 0.03;  // …or this fraction of the blob's height of the blob's extremes
constexpr std::size_t kMinPeelColumns = 2;  // [columns] a narrower window is no cylinder to peel
constexpr std::size_t kPeelLeftover = 1;    // [columns] or fewer left beside the peeled window: no cut there
constexpr int kMaxSplitRounds = 8;        // rounds of cutting wide parts at most (each adds one or two cuts)

// Whether the three columns left of k (from k − 3) and the three from k + 1
// are filled, flat (one top and one bottom on each side) and not clipped.
bool flat_sides(const ColumnProfiles& p, std::size_t k) {
  const std::size_t l0 = k - kFlatColumns, r0 = k + 1;
  bool flat = true;
  for (std::size_t i = 0; i < kFlatColumns && flat; ++i) {
    const std::size_t l = l0 + i, r = r0 + i;
    flat = p.filled(l) && p.filled(r) && p.top[l] == p.top[l0] && p.bottom[l] == p.bottom[l0] &&
           p.top[r] == p.top[r0] && p.bottom[r] == p.bottom[r0] && p.top_clipped[l] == 0 && p.top_clipped[r] == 0;
  }
  return flat;
}

// Whether a foot dropping by `drop` rows and a top rising by `rise` rows
// (both > 0 or both < 0) are more than one cylinder's foot and rim arcs curve
// from its front to its axis when its front stands `near_m` ahead.
bool steps_exceed_arcs(const CameraModel& camera, double near_m, int rise, int drop) {
  const double radius = camera.target_diameter_m / 2.0;
  const auto foot_front = camera.row_of(near_m, 0.0), foot_axis = camera.row_of(near_m + radius, 0.0);
  const auto rim_front = camera.row_of(near_m, camera.target_height_m),
             rim_axis = camera.row_of(near_m + radius, camera.target_height_m);
  if (!foot_front || !foot_axis || !rim_front || !rim_axis) return false;
  return std::abs(drop) > std::abs(*foot_front - *foot_axis) && std::abs(rise) > std::abs(*rim_axis - *rim_front);
}

// Whether parts [a, m) and [m, e) stand at one distance and together fit one
// cylinder there.
bool one_cylinder(const ColumnProfiles& p, const CameraModel& camera, const TargetOptions& options, std::size_t a,
                  std::size_t m, std::size_t e) {
  const auto dl = part_distance(p, camera, a, m), dr = part_distance(p, camera, m, e),
             du = part_distance(p, camera, a, e);
  if (!dl || !dr || !du || !(std::abs(std::log(*dl / *dr)) < options.same_distance_tol)) return false;
  const double expected = cylinder_width_px(p, camera, *du, a, e);
  return static_cast<double>(e - a) <= expected * (1.0 + options.width_tol) + options.size_slack_px;
}

// Cuts part s (between cuts[s] and cuts[s + 1]) around the window of its
// nearest cylinder, `expected` columns wide; whether a cut was added.
bool peel_nearest(const ColumnProfiles& p, std::size_t s, double expected, SplitScratch& scratch,
                  std::vector<std::size_t>& cuts) {
  const std::size_t a = cuts[s], e = cuts[s + 1];
  const auto span = std::min(e - a, static_cast<std::size_t>(std::lround(expected)));
  if (span < kMinPeelColumns) return false;
  const std::size_t from = nearest_window(p, a, e, span, scratch), to = from + span;
  bool added = false;
  if (from > a + kPeelLeftover) {
    cuts.insert(cuts.begin() + static_cast<std::ptrdiff_t>(s + 1), from);
    added = true;
  }
  if (to + kPeelLeftover < e) {
    cuts.insert(std::upper_bound(cuts.begin(), cuts.end(), to - 1), to);
    added = true;
  }
  return added;
}

// Cuts part s when it is wider than a cylinder at its floor distance: at its
// deepest notch or, with none, around its nearest cylinder.
bool split_wide_part(const ColumnProfiles& p, const CameraModel& camera, const TargetOptions& options, std::size_t s,
                     SplitScratch& scratch, std::vector<std::size_t>& cuts) {
  const std::size_t a = cuts[s], e = cuts[s + 1];
  const ColumnExtent x = p.extent(a, e);
  const auto d = camera.distance_from_floor(x.bottom + 1);
  if (!d) return false;
  const double expected = cylinder_width_px(p, camera, *d, a, e);
  const double width = static_cast<double>(e - a);
  if (width <= expected * (1.0 + options.split_width_tol) + options.size_slack_px) return false;
  const std::size_t notch = deepest_notch(p, a, e, width >= kNotchMinWidths * expected, scratch);
  if (notch > a) {
    cuts.insert(cuts.begin() + static_cast<std::ptrdiff_t>(s + 1), notch);
    return true;
  }
  return peel_nearest(p, s, expected, scratch, cuts);
}

}  // namespace

ColumnExtent ColumnProfiles::extent(std::size_t from, std::size_t to) const {
  ColumnExtent x{y0 + rows, y0 - 1};
  for (std::size_t k = from; k < to && k < top.size(); ++k)
    if (filled(k)) {
      x.bottom = std::max(x.bottom, bottom[k]);
      x.top = std::min(x.top, top[k]);
    }
  return x;
}

int step_jump_px(int rows) { return std::max(kStepMinPx, static_cast<int>(kStepHeightFrac * rows)); }

void find_step_cuts(const ColumnProfiles& p, int jump_px, std::vector<std::size_t>& cuts) {
  for (std::size_t k = 1; k < p.width(); ++k) {
    if (!p.filled(k) || !p.filled(k - 1)) continue;
    // A top that borders clipped pixels (the headlight's highlight washing
    // out a near cylinder's middle) is not the silhouette's: its steps are
    // not cuts.
    const bool top_cut_here = p.top[k] <= 0 || p.top[k - 1] <= 0 || p.top_clipped[k] != 0 || p.top_clipped[k - 1] != 0;
    if (std::abs(p.bottom[k] - p.bottom[k - 1]) > jump_px ||
        (!top_cut_here && std::abs(p.top[k] - p.top[k - 1]) > jump_px))
      cuts.push_back(k);
  }
}

void find_firm_cuts(const ColumnProfiles& p, const CameraModel& camera, std::vector<std::size_t>& firm) {
  // Nearer on both ends: where the top rises and the bottom drops together
  // between two flat stretches of columns, by more than a cylinder's own rim
  // and foot arcs curve at that distance, a nearer cylinder begins — however
  // small the steps (a pair at nearly one distance).
  firm.clear();
  const std::size_t w = p.width();
  for (std::size_t k = kFlatColumns; k + kFlatColumns < w; ++k) {
    const std::size_t l0 = k - kFlatColumns, r0 = k + 1;
    if (!flat_sides(p, k) || p.top[l0] <= 0 || p.top[r0] <= 0 || p.bottom[l0] + 1 >= camera.height_px ||
        p.bottom[r0] + 1 >= camera.height_px)
      continue;
    const int rise = p.top[l0] - p.top[r0], drop = p.bottom[r0] - p.bottom[l0];  // > 0: right nearer
    if (rise == 0 || drop == 0 || (rise > 0) != (drop > 0)) continue;
    const auto near = camera.distance_from_floor(std::max(p.bottom[l0], p.bottom[r0]) + 1);
    if (!near) continue;
    if (steps_exceed_arcs(camera, *near, rise, drop) && (firm.empty() || k - firm.back() >= kMinCutGap))
      firm.push_back(k);
  }
}

EdgeBand edge_band(int y0, int rows) {
  // Only the middle half of the rows vote (enough evidence, half the cost),
  // and of a tall blob's only every stride-th, at most about kMaxVotingRows.
  const int band0 = y0 + rows / kEdgeBandDivisor, band1 = y0 + rows - rows / kEdgeBandDivisor;
  return {band0, band1, std::max(1, (band1 - band0) / kMaxVotingRows)};
}

void find_edge_cuts(const ColumnProfiles& p, std::span<const int> votes, const EdgeBand& band, double rows_frac,
                    std::vector<std::size_t>& cuts) {
  for (std::size_t k = kEdgeEndColumns; k + kEdgeEndColumns < p.width(); ++k) {
    const int top = std::max({p.top[k], p.top[k - 1], band.row0});
    const int bottom = std::min({p.bottom[k], p.bottom[k - 1], band.row1 - 1});
    if (bottom - top + 1 < kMinVotingRows) continue;
    // Voting rows in [top, bottom].
    const int rows = (bottom - band.row0) / band.stride - (top - band.row0 + band.stride - 1) / band.stride + 1;
    // A step may straddle two columns: count the better of k and its neighbour.
    const int v = votes[k] + std::max(votes[k - 1], votes[k + 1]) / kNeighbourVoteDivisor;
    if (v >= rows * rows_frac && votes[k] >= votes[k - 1] && votes[k] >= votes[k + 1] && k - cuts.back() >= kMinCutGap)
      cuts.push_back(k);
  }
}

std::optional<double> part_distance(const ColumnProfiles& p, const CameraModel& camera, std::size_t a, std::size_t e) {
  const ColumnExtent x = p.extent(a, e);
  if (x.bottom + 1 < camera.height_px) return camera.distance_from_floor(x.bottom + 1);
  if (x.top > 0) return camera.distance_from_top(x.top);
  return std::nullopt;
}

double cylinder_width_px(const ColumnProfiles& p, const CameraModel& camera, double near_m, std::size_t a,
                         std::size_t e) {
  return camera.box_width_at(near_m, p.origin + static_cast<double>(a + e) / 2.0, 0.0);
}

void join_one_cylinder_parts(const ColumnProfiles& p, const CameraModel& camera, const TargetOptions& options,
                             std::span<const std::size_t> firm, std::vector<std::size_t>& cuts) {
  // A cut through the middle of one cylinder: the same distance by foot, or
  // by top where the foot is cut, and together no wider than a cylinder there.
  for (std::size_t s = 1; s + 1 < cuts.size();) {
    const std::size_t a = cuts[s - 1], m = cuts[s], e = cuts[s + 1];
    const bool is_firm = std::binary_search(firm.begin(), firm.end(), m);
    if (!is_firm && one_cylinder(p, camera, options, a, m, e)) cuts.erase(cuts.begin() + static_cast<std::ptrdiff_t>(s));
    else ++s;
  }
}

std::size_t deepest_notch(const ColumnProfiles& p, std::size_t a, std::size_t e, bool search, SplitScratch& scratch) {
  // Prefix and suffix maxima of the bottom profile.
  std::size_t best = 0;
  if (!search) return best;
  int best_depth = kShallowNotchRows;
  std::vector<int>& left = scratch.notch_left;
  std::vector<int>& right = scratch.notch_right;
  left.assign(e - a, p.y0 - 1);
  right.assign(e - a, p.y0 - 1);
  for (std::size_t k = a + 1; k < e; ++k) left[k - a] = std::max(left[k - a - 1], p.bottom[k - 1]);
  for (std::size_t k = e - 1; k-- > a;) right[k - a] = std::max(right[k - a + 1], p.bottom[k + 1]);
  const std::size_t lo = a + (e - a) / kNotchEndDivisor, hi = e - (e - a) / kNotchEndDivisor;
  for (std::size_t k = lo; k < hi; ++k) {
    if (!p.filled(k)) continue;
    const int depth = std::min(left[k - a], right[k - a]) - p.bottom[k];
    if (depth > best_depth) {
      best_depth = depth;
      best = k;
    }
  }
  return best;
}

std::size_t nearest_window(const ColumnProfiles& p, std::size_t a, std::size_t e, std::size_t span,
                           SplitScratch& scratch) {
  // Nothing of its colour stands in front of the nearest cylinder, so it
  // shows its whole width, and in its columns the blob reaches its lowest
  // foot and (when seen) its highest top; a cylinder behind reaches neither.
  // The first of equal windows wins (several side by side at one distance).
  const ColumnExtent x = p.extent(a, e);
  const int tol_rows = std::max(kNearestTolMinRows, static_cast<int>(kNearestTolFrac * p.rows));
  const bool top_seen = x.top > 0;
  // before[i]: how many of the part's first i columns are the nearest's.
  std::vector<int>& before = scratch.nearest_before;
  before.assign(e - a + 1, 0);
  for (std::size_t k = a; k < e; ++k) {
    const bool nearest =
        p.filled(k) && p.bottom[k] >= x.bottom - tol_rows && (!top_seen || p.top[k] <= x.top + tol_rows);
    before[k - a + 1] = before[k - a] + (nearest ? 1 : 0);
  }
  std::size_t from = a;
  int best_count = -1;
  for (std::size_t f = a; f + span <= e; ++f) {
    const int count = before[f - a + span] - before[f - a];
    if (count > best_count) {
      best_count = count;
      from = f;
    }
  }
  return from;
}

void split_wide_parts(const ColumnProfiles& p, const CameraModel& camera, const TargetOptions& options,
                      SplitScratch& scratch, std::vector<std::size_t>& cuts) {
  for (int round = 0; round < kMaxSplitRounds; ++round) {
    bool added = false;
    for (std::size_t s = 0; s + 1 < cuts.size() && !added; ++s)
      added = split_wide_part(p, camera, options, s, scratch, cuts);
    if (!added) break;
  }
}

}  // namespace robocop::vision
