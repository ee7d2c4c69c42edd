#include "vision/targets.h"

#include <algorithm>
#include <cmath>

namespace robocop::vision {

const char* shape_filter_name(ShapeFilter f) { return f == ShapeFilter::Cylinder ? "cylinder" : "any"; }

bool evaluate_target(const Blob& blob, const Shape& shape, const CameraModel& camera,
                     const TargetOptions& options, Target& out, const BlobSurroundings& around) {
  out = Target{};
  auto reject = [&out](const char* why) {
    out.rejected = why;
    return false;
  };
  if (blob.cls != ColourClass::Criminal && blob.cls != ColourClass::Hostage) return reject("not a target colour");
  if (blob.area < options.min_area) return reject("smaller than min_area");
  out.kind = blob.cls;
  out.x = blob.x;
  out.y = blob.y;
  out.w = blob.w;
  out.h = blob.h;
  out.cx = blob.cx;
  out.cy = blob.cy;
  out.area = blob.area;
  out.bearing_rad = camera.bearing(blob.cx + 0.5);
  out.shape = shape;

  const bool cut_top = blob.y <= 0;
  const bool cut_bottom = blob.y + blob.h >= camera.height_px;
  const bool cut_side = blob.x <= 0 || blob.x + blob.w >= camera.width_px;
  std::optional<double> d_floor, d_height, d_width;
  if (!cut_bottom) d_floor = camera.distance_from_floor(blob.y + blob.h);
  if (!cut_top && !cut_bottom) d_height = camera.distance_from_height(blob.h);
  if (!cut_side && blob.w > 0) {
    // Invert width_rows_at() by bisection (it decreases with distance).
    double lo = 0.01, hi = 100.0;
    if (camera.width_rows_at(hi) < blob.w && camera.width_rows_at(lo) > blob.w) {
      for (int i = 0; i < 32; ++i) {
        const double mid = std::sqrt(lo * hi);
        (camera.width_rows_at(mid) > blob.w ? lo : hi) = mid;
      }
      d_width = std::sqrt(lo * hi);
    }
  }
  double near = 0.0;
  if (d_height) {
    near = *d_height;
    out.distance_source = DistanceSource::Height;
  } else if (d_floor) {
    near = *d_floor;
    out.distance_source = DistanceSource::Floor;
  } else if (d_width) {
    near = *d_width;
    out.distance_source = DistanceSource::Width;
  } else if (cut_top && cut_bottom) {
    // Its foot is below the image and its top above: it stands nearer than
    // the floor seen at the bottom row, so that distance bounds it.
    if (const auto bound = camera.distance_from_floor(camera.height_px)) {
      near = *bound;
      out.distance_source = DistanceSource::Bound;
    }
  }
  out.distance_m = out.distance_source == DistanceSource::None ? 0.0 : near + camera.target_diameter_m / 2.0;

  if (options.filter == ShapeFilter::Any) {
    out.confidence = 1.0;
    return true;
  }
  // Cut by a side of the image, the outline's lower corners are the border's,
  // not the target's; and a narrow blob's corners are a few pixels apart, so
  // its angles mean little: of both only the solidity is asked.
  // So is a strip much narrower than a whole cylinder at its distance (the
  // rest hidden behind something): its lower corners sit on a short piece of
  // the foot's arc, as steep as the arc is there.
  const bool strip = out.distance_source != DistanceSource::None &&
                     blob.w < options.strip_width_frac * camera.box_width_at(near, blob.x + blob.w / 2.0, blob.h);
  const bool loose = cut_side || blob.w < options.narrow_px || strip;
  // A cylinder with one corner cut off (by the headlight's edge in the dark,
  // or by an occluder) outlines a pentagon; it must fill it like a rectangle
  // and, below, stand at the floor distance its height gives.
  const bool cut_corner = shape.corners == 5 && !cut_top && !cut_bottom && shape.solidity >= options.shape.min_solidity &&
                          shape.solidity <= options.shape.max_solidity;
  if (!shape.rectangle && !cut_corner && !(loose && shape.corners >= 3 && shape.solidity >= options.narrow_solidity))
    return reject(shape.corners != 4 ? "outline is not four-sided" : "not a rectangle (angles or solidity)");
  double agreement = out.distance_source == DistanceSource::Bound ? 0.5 : 1.0;
  bool heights_agree = false;
  // The height seen is only a lower bound: the floor contact gives the distance.
  auto take_floor_distance = [&] {
    near = *d_floor;
    out.distance_source = DistanceSource::Floor;
    out.distance_m = near + camera.target_diameter_m / 2.0;
  };
  if (cut_side && d_floor) {
    // A leaning cylinder cut by the side border loses its upper part through
    // that border.
    take_floor_distance();
    if (!cut_top && blob.h < options.cut_min_height_frac * camera.height_rows_at(near))
      return reject("cut by the side and too short for its floor distance");
  } else if (d_height && d_floor) {
    const double err = std::abs(std::log(*d_height / *d_floor));
    const double tol = std::log(1.0 + options.distance_tol);
    if (err <= tol) {
      agreement = 1.0 - 0.5 * err / tol;
      heights_agree = true;
    } else if (around.top_in_dark && *d_height > *d_floor &&
               blob.h >= options.cut_min_height_frac * camera.height_rows_at(*d_floor)) {
      // Shorter than a cylinder at its floor distance, with its top lost in
      // the dark.
      take_floor_distance();
      agreement = 0.5;
    } else {
      return reject("height does not match the floor distance");
    }
  } else if (!cut_bottom && !d_floor) {
    return reject("bottom above the horizon: not on the floor");
  }
  if (out.distance_source != DistanceSource::None) {
    const double expected_w = camera.box_width_at(near, blob.x + blob.w / 2.0, blob.h);
    if (blob.w > expected_w * (1.0 + options.width_tol) + 2.0) return reject("wider than a target at its distance");
    // A strip of a cylinder standing behind a nearer one, seen whole from foot
    // to top at the distance both give, may be narrower than any other part.
    const double min_width_frac =
        around.behind_neighbour && heights_agree ? options.hidden_min_width_frac : options.min_width_frac;
    if (!cut_side && blob.w < expected_w * min_width_frac) return reject("a sliver: too narrow for its distance");
    // Cut by the top, the height seen is only a lower bound, but that bound
    // must still fit a cylinder standing at the floor distance.
    if (!cut_bottom) {
      const double expected_h = camera.height_rows_at(near);
      if (blob.h > expected_h * (1.0 + options.distance_tol) + 2.0) return reject("taller than a target at its distance");
    }
  } else {
    return reject("no way to tell its size (cut on every side)");
  }
  const double fit = std::clamp(shape.solidity, 0.0, 1.0) * (1.0 - shape.max_angle_error_deg / 90.0);
  out.confidence = std::clamp(fit * agreement, 0.0, 1.0);
  return true;
}

}  // namespace robocop::vision
