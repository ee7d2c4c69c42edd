#include "vision/targets.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace robocop::vision {

const char* shape_filter_name(ShapeFilter f) { return f == ShapeFilter::Cylinder ? "cylinder" : "any"; }

const char* distance_source_name(DistanceSource s) {
  switch (s) {
    case DistanceSource::Height: return "height";
    case DistanceSource::Floor: return "floor";
    case DistanceSource::Width: return "width";
    case DistanceSource::Bound: return "bound";
    case DistanceSource::None: return "none";
    case DistanceSource::Top: return "top";
  }
  return "?";
}

namespace {

constexpr double kWidthNearestM = 0.01;     // [m] the width distance's bracket: nearer than any target seen…
constexpr double kWidthFarthestM = 100.0;   // [m] …and farther than any arena reaches
constexpr int kBisectionSteps = 32;         // ratio error 10⁴^(2^-32): far below a pixel
constexpr double kBoundAgreement = 0.5;     // a distance that only bounds the target counts half
constexpr double kAgreementDrop = 0.5;      // agreement falls by this from equal distances to distance_tol's edge
constexpr double kDarkTopAgreement = 0.5;   // a top lost in the dark: the height's distance not confirmed
constexpr double kHiddenFootAgreement = 0.5;  // a foot hidden: top and width agree, the floor does not confirm
constexpr double kWorstAngleErrorDeg = 90.0;  // [deg] the largest |angle − 90°|: confidence 0 there

// Which borders of the image cut the blob.
struct BorderCuts {
  bool top, bottom, side;
};

// The near-surface distances the blob's outline implies [m].
struct Distances {
  std::optional<double> floor, height, width, top;
};

// One blob being judged, and what has been found out about it so far.
struct Judgement {
  const Blob& blob;
  const MeasuredBox& box;     // the blob as the ideal pinhole sees it
  const Shape& shape;
  const CameraModel& camera;
  const TargetOptions& options;
  const BlobSurroundings& around;
  Target& out;
  BorderCuts cut;
  Distances d;
  double near = 0.0;          // the distance in use [m, to the near surface]
  double agreement = 1.0;     // how well the distances agree, 0..1
  bool heights_agree = false; // the height and floor distances agree
};

void describe(const Blob& blob, const MeasuredBox& box, const Shape& shape, const CameraModel& camera, Target& out) {
  out.kind = blob.cls;
  out.x = blob.x;
  out.y = blob.y;
  out.w = blob.w;
  out.h = blob.h;
  out.cx = blob.cx;
  out.cy = blob.cy;
  out.area = blob.area;
  out.bearing_rad = camera.bearing(box.cx + 0.5);
  out.shape = shape;
}

// Inverts a width that decreases with distance by bisection.
template <class WidthAt>
std::optional<double> invert_width(WidthAt width_at, double width_px) {
  double lo = kWidthNearestM, hi = kWidthFarthestM;
  if (!(width_at(hi) < width_px && width_at(lo) > width_px)) return std::nullopt;
  for (int i = 0; i < kBisectionSteps; ++i) {
    const double mid = std::sqrt(lo * hi);
    (width_at(mid) > width_px ? lo : hi) = mid;
  }
  return std::sqrt(lo * hi);
}

// Inverts width_rows_at().
std::optional<double> distance_from_width(const CameraModel& camera, double width_px) {
  return invert_width([&camera](double near) { return camera.width_rows_at(near); }, width_px);
}

// Inverts box_width_at() for the box: its off-axis stretch and lean included.
std::optional<double> distance_from_box_width(const CameraModel& camera, const MeasuredBox& box) {
  return invert_width([&](double near) { return camera.box_width_at(near, box.x + box.w / 2.0, box.h); }, box.w);
}

Distances measure_distances(const MeasuredBox& box, const CameraModel& camera, const BorderCuts& cut) {
  Distances d;
  if (!cut.bottom) d.floor = camera.distance_from_floor(box.y + box.h);
  if (!cut.top && !cut.bottom) d.height = camera.distance_from_height(box.h);
  if (!cut.side && box.w > 0) d.width = distance_from_width(camera, box.w);
  if (!cut.top) d.top = camera.distance_from_top(box.y);
  return d;
}

// The distance to report and its source: from the height, else the floor,
// else the width, else (cut at the top and the bottom) the bound.
double choose_distance(const Distances& d, const BorderCuts& cut, const CameraModel& camera, DistanceSource& source) {
  if (d.height) {
    source = DistanceSource::Height;
    return *d.height;
  }
  if (d.floor) {
    source = DistanceSource::Floor;
    return *d.floor;
  }
  if (d.width) {
    source = DistanceSource::Width;
    return *d.width;
  }
  if (cut.top && cut.bottom) {
    // Its foot is below the image and its top above: it stands nearer than
    // the floor seen at the bottom row, so that distance bounds it.
    if (const auto bound = camera.distance_from_floor(camera.height_px)) {
      source = DistanceSource::Bound;
      return *bound;
    }
  }
  return 0.0;
}

// Why the outline is no cylinder's, or nullptr.
const char* check_outline(const Judgement& j) {
  const Blob& blob = j.blob;
  const MeasuredBox& box = j.box;
  const Shape& shape = j.shape;
  // Cut by a side of the image, the outline's lower corners are the border's,
  // not the target's; and a narrow blob's corners are a few pixels apart, so
  // its angles mean little: of both only the solidity is asked.
  // So is a strip much narrower than a whole cylinder at its distance (the
  // rest hidden behind something): its lower corners sit on a short piece of
  // the foot's arc, as steep as the arc is there.
  const bool strip = j.out.distance_source != DistanceSource::None &&
                     box.w < j.options.strip_width_frac * j.camera.box_width_at(j.near, box.x + box.w / 2.0, box.h);
  const bool loose = j.cut.side || blob.w < j.options.narrow_px || strip;
  // A cylinder with one corner cut off (by the headlight's edge in the dark,
  // or by an occluder) outlines a pentagon; it must fill it like a rectangle
  // and, below, stand at the floor distance its height gives.
  const bool cut_corner = shape.corners == 5 && !j.cut.top && !j.cut.bottom &&
                          shape.solidity >= j.options.shape.min_solidity && shape.solidity <= j.options.shape.max_solidity;
  if (!shape.rectangle && !cut_corner && !(loose && shape.corners >= 3 && shape.solidity >= j.options.narrow_solidity))
    return shape.corners != 4 ? "outline is not four-sided" : "not a rectangle (angles or solidity)";
  return nullptr;
}

// The height seen is only a lower bound: the floor contact gives the distance.
void take_floor_distance(Judgement& j) {
  j.near = *j.d.floor;
  j.out.distance_source = DistanceSource::Floor;
  j.out.distance_m = j.near + j.camera.target_diameter_m / 2.0;
}

// The foot hidden behind something nearer (BlobSurroundings::foot_hidden):
// the top row gives the distance when the whole width agrees with it and
// enough of the height shows; whether it was taken.
bool take_top_distance(Judgement& j) {
  const TargetOptions& o = j.options;
  if (!j.around.foot_hidden || j.around.top_in_dark || !j.d.top || j.cut.side) return false;
  const auto from_width = distance_from_box_width(j.camera, j.box);
  if (!from_width) return false;
  const double err = std::abs(std::log(*j.d.top / *from_width));
  const double tol = std::log(1.0 + o.hidden_foot_tol);
  if (err > tol || j.box.h < o.hidden_foot_min_height_frac * j.camera.height_rows_at(*j.d.top)) return false;
  j.near = *j.d.top;
  j.out.distance_source = DistanceSource::Top;
  j.out.distance_m = j.near + j.camera.target_diameter_m / 2.0;
  j.agreement = kHiddenFootAgreement * (1.0 - kAgreementDrop * err / tol);
  return true;
}

// Why the floor and height distances rule the blob out, or nullptr; settles
// the distance in use and the agreement.
const char* check_distances(Judgement& j) {
  const MeasuredBox& blob = j.box;
  j.agreement = j.out.distance_source == DistanceSource::Bound ? kBoundAgreement : 1.0;
  if (j.cut.side && j.d.floor) {
    // A leaning cylinder cut by the side border loses its upper part through
    // that border.
    take_floor_distance(j);
    if (!j.cut.top && blob.h < j.options.cut_min_height_frac * j.camera.height_rows_at(j.near))
      return "cut by the side and too short for its floor distance";
  } else if (j.d.height && j.d.floor) {
    const double err = std::abs(std::log(*j.d.height / *j.d.floor));
    const double tol = std::log(1.0 + j.options.distance_tol);
    if (err <= tol) {
      j.agreement = 1.0 - kAgreementDrop * err / tol;
      j.heights_agree = true;
    } else if (j.around.top_in_dark && *j.d.height > *j.d.floor &&
               blob.h >= j.options.cut_min_height_frac * j.camera.height_rows_at(*j.d.floor)) {
      // Shorter than a cylinder at its floor distance, with its top lost in
      // the dark.
      take_floor_distance(j);
      j.agreement = kDarkTopAgreement;
    } else if (!take_top_distance(j)) {
      return "height does not match the floor distance";
    }
  } else if (!j.cut.bottom && !j.d.floor && !take_top_distance(j)) {
    return "bottom above the horizon: not on the floor";
  }
  return nullptr;
}

// Why the blob's size does not fit a cylinder at its distance, or nullptr.
const char* check_size(const Judgement& j) {
  const MeasuredBox& blob = j.box;
  const TargetOptions& options = j.options;
  if (j.out.distance_source == DistanceSource::None) return "no way to tell its size (cut on every side)";
  const double expected_w = j.camera.box_width_at(j.near, blob.x + blob.w / 2.0, blob.h);
  if (blob.w > expected_w * (1.0 + options.width_tol) + options.size_slack_px) return "wider than a target at its distance";
  // A strip of a cylinder standing behind a nearer one, seen whole from foot
  // to top at the distance both give, may be narrower than any other part.
  const double min_width_frac =
      j.around.behind_neighbour && j.heights_agree ? options.hidden_min_width_frac : options.min_width_frac;
  if (!j.cut.side && blob.w < expected_w * min_width_frac) return "a sliver: too narrow for its distance";
  // Cut by the top, the height seen is only a lower bound, but that bound
  // must still fit a cylinder standing at the floor distance.
  if (!j.cut.bottom) {
    const double expected_h = j.camera.height_rows_at(j.near);
    if (blob.h > expected_h * (1.0 + options.distance_tol) + options.size_slack_px)
      return "taller than a target at its distance";
  }
  return nullptr;
}

}  // namespace

MeasuredBox box_of(const Blob& blob) {
  return {static_cast<double>(blob.x), static_cast<double>(blob.y), static_cast<double>(blob.w),
          static_cast<double>(blob.h), blob.cx, blob.cy};
}

bool evaluate_target(const Blob& blob, const Shape& shape, const CameraModel& camera,
                     const TargetOptions& options, Target& out, const BlobSurroundings& around,
                     const MeasuredBox* measured) {
  out = Target{};
  auto reject = [&out](const char* why) {
    out.rejected = why;
    return false;
  };
  if (blob.cls != ColourClass::Criminal && blob.cls != ColourClass::Hostage) return reject("not a target colour");
  if (blob.area < options.min_area) return reject("smaller than min_area");
  const MeasuredBox box = measured ? *measured : box_of(blob);
  describe(blob, box, shape, camera, out);
  const BorderCuts cut{blob.y <= 0, blob.y + blob.h >= camera.height_px,
                       blob.x <= 0 || blob.x + blob.w >= camera.width_px};
  Judgement j{blob, box, shape, camera, options, around, out, cut, measure_distances(box, camera, cut)};
  j.near = choose_distance(j.d, cut, camera, out.distance_source);
  out.distance_m = out.distance_source == DistanceSource::None ? 0.0 : j.near + camera.target_diameter_m / 2.0;
  if (options.filter == ShapeFilter::Any) {
    out.confidence = 1.0;
    return true;
  }
  const char* why = check_outline(j);
  if (!why) why = check_distances(j);
  if (!why) why = check_size(j);
  if (why) return reject(why);
  const double fit = std::clamp(shape.solidity, 0.0, 1.0) * (1.0 - shape.max_angle_error_deg / kWorstAngleErrorDeg);
  out.confidence = std::clamp(fit * j.agreement, 0.0, 1.0);
  return true;
}

}  // namespace robocop::vision
