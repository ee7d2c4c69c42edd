#include "vision/evaluation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace robocop::vision {

Score& Score::operator+=(const Score& o) {
  frames += o.frames;
  visible += o.visible;
  found += o.found;
  hostages_visible += o.hostages_visible;
  hostages_found += o.hostages_found;
  detections += o.detections;
  correct += o.correct;
  duplicates += o.duplicates;
  split_tracks += o.split_tracks;
  confusions += o.confusions;
  false_positives += o.false_positives;
  return *this;
}

Score score_frame(std::span<const Target> detections, const Perception& perception, const cv::Mat& labels,
                  std::span<const ColourClass> kinds, int min_visible_px, std::vector<int>* missed,
                  std::vector<int>* false_detections, const cv::Mat* bgr, int min_level,
                  std::vector<int>* correct_on, std::vector<int>* duplicate_of) {
  if (labels.type() != CV_8UC1) throw std::invalid_argument("score_frame: labels must be CV_8UC1");
  const std::size_t n = kinds.size();
  std::vector<long> pixels(n + 1, 0);
  for (int y = 0; y < labels.rows; ++y) {
    const std::uint8_t* p = labels.ptr<std::uint8_t>(y);
    const std::uint8_t* c = bgr && min_level > 0 ? bgr->ptr<std::uint8_t>(y) : nullptr;
    for (int x = 0; x < labels.cols; ++x)
      if (p[x] && p[x] <= n && (!c || std::max({c[3 * x], c[3 * x + 1], c[3 * x + 2]}) >= min_level)) ++pixels[p[x]];
  }
  Score s;
  s.frames = 1;
  std::vector<int> hits(n + 1, 0);
  std::vector<long> overlap(n + 1, 0);
  if (correct_on) correct_on->assign(detections.size(), -1);
  if (duplicate_of) duplicate_of->assign(detections.size(), -1);
  for (std::size_t d = 0; d < detections.size(); ++d) {
    const Target& t = detections[d];
    ++s.detections;
    std::fill(overlap.begin(), overlap.end(), 0);
    for (const Run& r : perception.runs_of(t)) {
      const std::uint8_t* p = labels.ptr<std::uint8_t>(r.y);
      for (int x = r.x0; x < r.x1; ++x)
        if (p[x] <= n) ++overlap[p[x]];
    }
    std::size_t best = 0;
    for (std::size_t i = 1; i <= n; ++i)
      if (overlap[i] > overlap[best] || (best == 0 && overlap[i] > 0)) best = i;
    if (best == 0 || 2 * overlap[best] < t.area) {
      ++s.false_positives;
      if (false_detections) false_detections->push_back(static_cast<int>(d));
      continue;
    }
    if (kinds[best - 1] != t.kind) {
      ++s.confusions;
      continue;
    }
    if (hits[best]++ > 0) {
      ++s.duplicates;
      if (duplicate_of) (*duplicate_of)[d] = static_cast<int>(best - 1);
    } else {
      ++s.correct;
      if (correct_on) (*correct_on)[d] = static_cast<int>(best - 1);
    }
  }
  for (std::size_t i = 1; i <= n; ++i) {
    if (pixels[i] < min_visible_px) continue;
    ++s.visible;
    const bool hostage = kinds[i - 1] == ColourClass::Hostage;
    s.hostages_visible += hostage;
    if (hits[i] > 0) {
      ++s.found;
      s.hostages_found += hostage;
    } else if (missed) {
      missed->push_back(static_cast<int>(i - 1));
    }
  }
  return s;
}

namespace {
// The q-quantile (nearest rank) of `v`, sorted here; 0 when empty.
double nearest_rank(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[std::min(v.size() - 1, rank == 0 ? 0 : rank - 1)];
}
constexpr double kMedian = 0.5;
}  // namespace

void DistanceErrors::add(double measured_m, double true_m) { relative.push_back((measured_m - true_m) / true_m); }

double DistanceErrors::quantile(double q) const {
  std::vector<double> magnitude(relative.size());
  std::transform(relative.begin(), relative.end(), magnitude.begin(), [](double e) { return std::abs(e); });
  return nearest_rank(std::move(magnitude), q);
}

double DistanceErrors::mean_abs() const {
  double sum = 0.0;
  for (const double e : relative) sum += std::abs(e);
  return relative.empty() ? 0.0 : sum / static_cast<double>(relative.size());
}

double DistanceErrors::bias() const { return nearest_rank(relative, kMedian); }

}  // namespace robocop::vision
