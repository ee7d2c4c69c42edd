// Perception on synthetic frames: drawn cylinders at known distances, flat
// patches that must be rejected, and no heap allocation after warm-up.
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/rng.h"
#include "vision/perception.h"

using namespace robocop;
using namespace robocop::vision;

// Counting global operator new (for this test binary only).
namespace {
std::atomic<long> g_allocations{0};
}
void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace {

// Draws what an upright 0.25 × 0.10 m cylinder whose near surface is `near_m`
// ahead, centred on column `centre_x`, fills as the tilted camera sees it: a
// cylinder's width along its foot row, its sides leaning towards the
// verticals' vanishing point (camera_model.h). Returns the bounding box.
cv::Rect draw_cylinder(cv::Mat& img, const CameraModel& cam, double near_m, int centre_x, cv::Scalar bgr) {
  const double top = *cam.row_of(near_m, cam.target_height_m), bottom = *cam.row_of(near_m, 0.0);
  const double w = cam.width_rows_at(near_m);
  const double left = std::round(centre_x - w / 2), right = left + std::round(w);
  const int y0 = static_cast<int>(std::lround(top)), y1 = static_cast<int>(std::lround(bottom));
  cv::Rect box;
  for (int y = y0; y < y1; ++y) {
    const int a = static_cast<int>(std::lround(cam.column_on_row(left, y + 0.5, bottom)));
    const int e = static_cast<int>(std::lround(cam.column_on_row(right, y + 0.5, bottom)));
    const cv::Rect row(a, y, e - a, 1);
    cv::rectangle(img, row, bgr, -1);
    box = box.area() ? (box | row) : row;
  }
  return box;
}

void add_noise(cv::Mat& img, Rng& rng, double sigma) {
  for (int y = 0; y < img.rows; ++y) {
    auto* p = img.ptr<std::uint8_t>(y);
    for (int i = 0; i < 3 * img.cols; ++i)
      p[i] = static_cast<std::uint8_t>(std::clamp(p[i] + std::lround(rng.normal(0.0, sigma)), 0l, 255l));
  }
}

}  // namespace

TEST(Perception, FindsDrawnCylindersWithTheirDistance) {
  CameraModel cam;
  Perception perception(default_colours(), cam);
  Rng rng(9);
  for (double near : {0.7, 1.0, 1.5, 2.2}) {
    cv::Mat img(480, 640, CV_8UC3, cv::Scalar(8, 8, 8));
    draw_cylinder(img, cam, near, 200, cv::Scalar(20, 22, 160));
    draw_cylinder(img, cam, near + 0.3, 450, cv::Scalar(30, 140, 35));
    add_noise(img, rng, 3.0);
    const auto targets = perception.process(img);
    ASSERT_EQ(targets.size(), 2u) << "near " << near;
    EXPECT_EQ(targets[0].kind, ColourClass::Criminal);
    EXPECT_EQ(targets[0].number, 1);
    EXPECT_EQ(targets[1].kind, ColourClass::Hostage);
    EXPECT_EQ(targets[0].distance_source, DistanceSource::Height);
    // Measured off by at most 0.83 % of `near` (criminal, 0.0125 m at 1.5 m)
    // and 1.72 % (hostage, 0.0378 m at 2.2 m); margins 1.2 and 1.3 points.
    EXPECT_NEAR(targets[0].distance_m, near + 0.05, 0.02 * near);
    EXPECT_NEAR(targets[1].distance_m, near + 0.35, 0.03 * near);
    EXPECT_GT(targets[0].bearing_rad, 0.0);
    EXPECT_LT(targets[1].bearing_rad, 0.0);
    EXPECT_GT(targets[0].confidence, 0.9);  // measured 0.923 at the least; margin 2.3 points
  }
}

TEST(Perception, RejectsFlatPatchesLightsAndSlivers) {
  CameraModel cam;
  Perception perception(default_colours(), cam);
  PerceptionOptions any;
  any.targets.filter = ShapeFilter::Any;
  Perception plain(default_colours(), cam, any);
  cv::Mat img(480, 640, CV_8UC3, cv::Scalar(8, 8, 8));
  // A 0.12 × 0.10 m red patch on a wall 1.5 m away, 0.05 m above the floor.
  const double top = *cam.row_of(1.5, 0.15), bottom = *cam.row_of(1.5, 0.05);
  const double w = cam.focal_px() * 0.12 / 1.5;
  cv::rectangle(img, cv::Rect(100, static_cast<int>(top), static_cast<int>(w), static_cast<int>(bottom - top)),
                cv::Scalar(20, 22, 160), -1);
  // A small red light and a tall thin sliver.
  cv::circle(img, {400, 150}, 5, cv::Scalar(70, 60, 255), -1);
  cv::rectangle(img, cv::Rect(500, 200, 3, 120), cv::Scalar(30, 140, 35), -1);
  // A tall patch running off the top of the frame whose foot lies near the
  // horizon: a cylinder standing that far away would be a few rows tall.
  const int horizon_foot = static_cast<int>(*cam.row_of(15.0, 0.0));
  cv::rectangle(img, cv::Rect(590, 0, 15, horizon_foot), cv::Scalar(30, 140, 35), -1);
  EXPECT_EQ(perception.process(img).size(), 0u);
  EXPECT_GE(plain.process(img).size(), 3u);  // the patches and the sliver as plain colour blobs
}

TEST(Perception, ACylinderWithACornerCutOffIsATargetAWallPatchIsNot) {
  // In the dark the headlight's edge can cut a corner off a cylinder: a
  // pentagon, still standing at the floor distance its height gives. A wall
  // patch (0.12 x 0.10 m, above the floor) cut the same way is still rejected.
  CameraModel cam;
  Perception perception(default_colours(), cam);
  Rng rng(17);
  const cv::Scalar black(8, 8, 8), red(20, 22, 160);
  for (const bool on_floor : {true, false}) {
    cv::Mat img(480, 640, CV_8UC3, black);
    cv::Rect box;
    if (on_floor) {
      box = draw_cylinder(img, cam, 1.2, 260, red);
    } else {
      const double top = *cam.row_of(1.5, 0.15), bottom = *cam.row_of(1.5, 0.05);
      box = cv::Rect(260, static_cast<int>(top), static_cast<int>(cam.focal_px() * 0.12 / 1.5),
                     static_cast<int>(bottom - top));
      cv::rectangle(img, box, red, -1);
    }
    // Half the width by half the height: no corner of the pentagon is small
    // enough for the outline's simplification to drop it.
    const std::vector<cv::Point> corner = {
        {box.x - 1, box.y - 1}, {box.x + box.width / 2, box.y - 1}, {box.x - 1, box.y + box.height / 2}};
    cv::fillConvexPoly(img, corner, black);
    add_noise(img, rng, 3.0);
    const auto targets = perception.process(img);
    if (!on_floor) {
      EXPECT_EQ(targets.size(), 0u) << "a wall patch with a corner cut off";
      continue;
    }
    ASSERT_EQ(targets.size(), 1u);
    EXPECT_EQ(targets[0].shape.corners, 5);
    EXPECT_NEAR(targets[0].distance_m, 1.25, 0.015);  // measured 0.0048 m off; margin 1 cm
  }
}

TEST(Perception, ACylinderWhoseTopFadesIntoTheDarkTakesItsFloorDistance) {
  // Pitch dark but for the headlight: the light reaches a cylinder's lower
  // part only, and its upper rows render black. The blob is too short for its
  // floor distance, but its top is dim and black lies above, so the floor
  // gives its distance. The same short blob with a lit top, or with a lit
  // wall above it, is a short red thing, no cylinder.
  CameraModel cam;
  Perception perception(default_colours(), cam);
  Rng rng(23);
  const double near_m = 2.0;
  enum Case { DarkTop, LitTop, LitAbove };
  for (const Case c : {DarkTop, LitTop, LitAbove}) {
    cv::Mat img(480, 640, CV_8UC3, cv::Scalar(2, 2, 2));
    const cv::Scalar red = c == LitTop ? cv::Scalar(20, 22, 160) : cv::Scalar(4, 5, 20);
    const cv::Rect box = draw_cylinder(img, cam, near_m, 300, red);
    const int lost = box.height * 45 / 100;  // the rows the light does not reach
    const cv::Rect dark(box.x - 4, box.y, box.width + 8, lost);
    img(dark).setTo(c == LitAbove ? cv::Scalar(40, 40, 40) : cv::Scalar(2, 2, 2));
    add_noise(img, rng, 1.5);
    const auto targets = perception.process(img);
    if (c != DarkTop) {
      EXPECT_EQ(targets.size(), 0u) << (c == LitTop ? "a lit short blob" : "a dim short blob under a lit wall");
      continue;
    }
    ASSERT_EQ(targets.size(), 1u);
    EXPECT_EQ(targets[0].distance_source, DistanceSource::Floor);
    EXPECT_NEAR(targets[0].distance_m, near_m + cam.target_diameter_m / 2.0, 0.02);  // measured 0.0077 m off; margin 1.2 cm
  }
}

TEST(Perception, ACylinderFillingTheFrameHeightIsNearerThanTheBottomRowsFloor) {
  // Right in front of the camera a cylinder runs off the top and the bottom
  // of the image (and here off its right side): neither its height nor its
  // foot is seen, but it stands nearer than the floor at the bottom row. Red
  // filling the whole frame is wider than any cylinder that near.
  CameraModel cam;
  Perception perception(default_colours(), cam);
  Rng rng(4);
  const double bound = *cam.distance_from_floor(cam.height_px);
  cv::Mat img(480, 640, CV_8UC3, cv::Scalar(8, 8, 8));
  draw_cylinder(img, cam, 0.8 * bound, 600, cv::Scalar(20, 22, 160));
  add_noise(img, rng, 3.0);
  const auto targets = perception.process(img);
  ASSERT_EQ(targets.size(), 1u);
  EXPECT_EQ(targets[0].y, 0);
  EXPECT_EQ(targets[0].y + targets[0].h, 480);
  EXPECT_EQ(targets[0].distance_source, DistanceSource::Bound);
  EXPECT_NEAR(targets[0].distance_m, bound + cam.target_diameter_m / 2, 1e-9);
  cv::Mat red(480, 640, CV_8UC3, cv::Scalar(20, 22, 160));
  add_noise(red, rng, 3.0);
  EXPECT_EQ(perception.process(red).size(), 0u);
}

TEST(Perception, ANearCylindersClippedMiddleLeavesNoSlivers) {
  // A mission frame (tests/data/README.md): a criminal right in front of the
  // robot, its middle clipped to white by the headlight, leaves a U-shaped red
  // blob whose inner edges step like boundaries. The one criminal is found;
  // none of the strips the cut leaves comes back as a target (with slivers
  // down to 4 % of a cylinder's width allowed, a dozen did, at 3-14 m, and the
  // mission shot at them).
  const cv::Mat img = cv::imread(std::string(ROBOCOP_TEST_DATA) + "/sim_near_criminal_320x240.png", cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  CameraModel cam;
  cam.width_px = img.cols;
  cam.height_px = img.rows;
  Perception perception(default_colours(), cam);  // as the mission builds it
  const auto targets = perception.process(img);
  ASSERT_GE(targets.size(), 1u);
  for (const Target& t : targets) {
    EXPECT_EQ(t.kind, ColourClass::Criminal);
    // Measured 0.225 m; margin 7.5 cm (the strips came back at 3-14 m).
    EXPECT_LT(t.distance_m, 0.3) << "a strip at x " << t.x << ", " << t.w << " px wide";
  }
}

TEST(Perception, NoHeapAllocationAfterWarmUp) {
  CameraModel cam;
  PerceptionOptions opened;
  opened.segment.open3x3 = true;
  CameraModel lensed = cam;  // a webcam's barrel distortion: each frame undistorted first
  lensed.distortion = {-0.25, 0.08, 0.0, 0.0, 0.0};
  for (const auto& [camera, options] :
       {std::pair{cam, PerceptionOptions{}}, std::pair{cam, opened}, std::pair{lensed, PerceptionOptions{}}}) {
    Perception perception(default_colours(), camera, options);
    Rng rng(4);
    std::vector<cv::Mat> frames;
    for (int i = 0; i < 4; ++i) {
      cv::Mat img(480, 640, CV_8UC3, cv::Scalar(8, 8, 8));
      for (int k = 0; k < 6; ++k)
        draw_cylinder(img, cam, rng.uniform(0.6, 2.5), rng.uniform_int(40, 600),
                      rng.chance(0.5) ? cv::Scalar(20, 22, 160) : cv::Scalar(30, 140, 35));
      add_noise(img, rng, 4.0 + 10.0 * i);  // the last frames are mostly noise blobs
      frames.push_back(img);
    }
    perception.process(frames[0]);
    const long before = g_allocations.load();
    std::size_t seen = 0;
    for (int rep = 0; rep < 3; ++rep)
      for (const auto& f : frames) seen += perception.process(f).size();
    EXPECT_EQ(g_allocations.load() - before, 0) << "allocations during 12 frames";
    EXPECT_GT(seen, 0u);
  }
}

TEST(Perception, RejectsFramesOfTheWrongKind) {
  Perception perception(default_colours(), CameraModel{});
  EXPECT_THROW(perception.process(cv::Mat(480, 640, CV_8UC1)), std::invalid_argument);
  EXPECT_THROW(perception.process(cv::Mat(240, 320, CV_8UC3)), std::invalid_argument);
}

TEST(Perception, LineAndDoorMasksAreExposed) {
  ColourSet set = default_colours();
  Perception perception(set, CameraModel{});
  cv::Mat img(480, 640, CV_8UC3, cv::Scalar(8, 8, 8));
  cv::rectangle(img, cv::Rect(300, 300, 30, 180), cv::Scalar(200, 200, 200), -1);
  cv::rectangle(img, cv::Rect(10, 100, 40, 150), cv::Scalar(180, 95, 20), -1);
  perception.process(img);
  ASSERT_EQ(perception.blobs_of(ColourClass::Line).size(), 1u);
  EXPECT_EQ(perception.blobs_of(ColourClass::Line)[0].area, 30 * 180);
  ASSERT_EQ(perception.blobs_of(ColourClass::Door).size(), 1u);
  cv::Mat mask;
  perception.mask(ColourClass::Line, mask);
  EXPECT_EQ(cv::countNonZero(mask), 30 * 180);
}

TEST(Perception, SplitsSameColouredCylindersThatTouchOrOverlap) {
  CameraModel cam;
  Perception perception(default_colours(), cam);
  Rng rng(12);
  const cv::Scalar red(20, 22, 160);
  // Two at the same distance, side by side and touching: one blob twice as
  // wide as a cylinder, flat feet (no notch between them).
  for (double near : {0.9, 1.4, 2.0}) {
    cv::Mat img(480, 640, CV_8UC3, cv::Scalar(8, 8, 8));
    const auto w = static_cast<int>(std::lround(cam.width_rows_at(near)));
    draw_cylinder(img, cam, near, 300, red);
    draw_cylinder(img, cam, near, 300 + w, red);
    add_noise(img, rng, 3.0);
    const auto targets = perception.process(img);
    ASSERT_EQ(targets.size(), 2u) << "side by side at " << near;
    // Measured off by at most 2.93 % of `near` (0.0587 m at 2.0 m; margin 1.1
    // points) and 3.8 % of w in the centre (1.50 px at w = 39; margin 2.2 points).
    for (const auto& t : targets) EXPECT_NEAR(t.distance_m, near + 0.05, 0.04 * near);
    EXPECT_NEAR(targets[0].cx, 300, 0.06 * w);
    EXPECT_NEAR(targets[1].cx, 300 + w, 0.06 * w);
  }
  // One half hidden behind a nearer one: the nearer is whole, the farther
  // shows its left part, and the two feet differ by a few rows only.
  for (double near : {0.9, 1.4, 2.0}) {
    cv::Mat img(480, 640, CV_8UC3, cv::Scalar(8, 8, 8));
    const double far = near * 1.15;
    const double w_far = cam.width_rows_at(far);
    draw_cylinder(img, cam, far, 300, red);
    draw_cylinder(img, cam, near, 300 + static_cast<int>(std::lround(w_far)), red);
    add_noise(img, rng, 3.0);
    const auto targets = perception.process(img);
    ASSERT_EQ(targets.size(), 2u) << "overlapping at " << near;
    // Measured off by at most 1.22 % of `far` (0.0281 m at 2.3 m) and 1.64 %
    // of `near` (0.0327 m at 2.0 m); margins 1.3 and 1.4 points.
    EXPECT_NEAR(targets[0].distance_m, far + 0.05, 0.025 * far);
    EXPECT_NEAR(targets[1].distance_m, near + 0.05, 0.03 * near);
  }
}

TEST(Perception, CutsAlongTheLeanFarOffCentre) {
  // Near the image's sides verticals lean by several pixels over a cylinder's
  // height; the strip of a cylinder half hidden behind a nearer one must come
  // out as its own part, not shared with the nearer one's leaning side.
  CameraModel cam;
  Perception perception(default_colours(), cam);
  Rng rng(21);
  const cv::Scalar red(20, 22, 160);
  for (int side : {-1, 1}) {
    const double near = 0.9, far = 1.05;
    const double w_far = cam.width_rows_at(far);
    const int far_x = side < 0 ? 70 : 570;
    cv::Mat img(480, 640, CV_8UC3, cv::Scalar(8, 8, 8));
    cv::Mat labels(480, 640, CV_8UC1, cv::Scalar(0));
    draw_cylinder(img, cam, far, far_x, red);
    draw_cylinder(labels, cam, far, far_x, cv::Scalar(1));
    // The nearer one hides all but the outer 35 % of the farther one.
    const int near_x = far_x + side * static_cast<int>(std::lround(0.15 * w_far - cam.width_rows_at(near) / 2));
    draw_cylinder(img, cam, near, near_x, red);
    draw_cylinder(labels, cam, near, near_x, cv::Scalar(2));
    add_noise(img, rng, 3.0);
    const auto targets = perception.process(img);
    ASSERT_EQ(targets.size(), 2u) << "side " << side;
    for (const Target& t : targets) {
      int counts[3] = {0, 0, 0};
      for (const vision::Run& r : perception.runs_of(t))
        for (int x = r.x0; x < r.x1; ++x) ++counts[labels.at<std::uint8_t>(r.y, x)];
      const int own = std::max(counts[1], counts[2]);
      // Measured 0.987 of the part at the least; margin 0.7 points.
      EXPECT_GE(own, 0.98 * t.area) << "side " << side << ": a part mixes the two cylinders";
    }
  }
}

TEST(Perception, StrayEdgePixelsOfTheNearerCylinderDoNotJoinTheHiddenOnesPart) {
  // A nearer cylinder's shaded side is speckled with dim pixels of its colour.
  // Those left of its edge, above the farther cylinder's top, fall inside the
  // farther one's part when the blob is cut; the part is its body without them.
  CameraModel cam;
  Perception perception(default_colours(), cam);
  Rng rng(5);
  const cv::Scalar red(20, 22, 160);
  const double near = 1.0, far = 2.0;
  cv::Mat img(480, 640, CV_8UC3, cv::Scalar(8, 8, 8));
  const cv::Rect far_box = draw_cylinder(img, cam, far, 300, red);
  const int near_x = far_box.x + static_cast<int>(std::lround(0.6 * far_box.width + cam.width_rows_at(near) / 2));
  const cv::Rect near_box = draw_cylinder(img, cam, near, near_x, red);
  add_noise(img, rng, 3.0);
  const double bottom = *cam.row_of(near, 0.0);
  for (int y = near_box.y + 2; y < far_box.y - 3; y += 4) {
    const int edge = static_cast<int>(std::lround(cam.column_on_row(std::round(near_x - cam.width_rows_at(near) / 2), y + 0.5, bottom)));
    img.at<cv::Vec3b>(y, edge - 1) = cv::Vec3b(20, 22, 160);
  }
  const auto targets = perception.process(img);
  ASSERT_EQ(targets.size(), 2u);
  const Target& hidden = targets[0];
  EXPECT_NEAR(hidden.y, far_box.y, 1);  // measured 0 rows off; margin 1 row
  EXPECT_NEAR(hidden.distance_m, far + 0.05, 0.015 * far);  // measured 0.30 % off; margin 1.2 points
}

TEST(Perception, ANarrowLeaningStripBesideAnotherColourIsATarget) {
  // A hostage hidden behind a nearer criminal but for a strip a few pixels
  // wide: its blob is its own (another colour in front), bounded by silhouettes
  // on both sides, but on the pixel grid a narrow leaning strip fills only
  // two thirds of its outline.
  CameraModel cam;
  Perception perception(default_colours(), cam);
  Rng rng(8);
  const double near = 0.9, far = 1.2;
  cv::Mat img(480, 640, CV_8UC3, cv::Scalar(8, 8, 8));
  draw_cylinder(img, cam, far, 80, cv::Scalar(30, 140, 35));
  const int near_x = static_cast<int>(std::lround(80 - cam.width_rows_at(far) / 2 + 5 + cam.width_rows_at(near) / 2));
  draw_cylinder(img, cam, near, near_x, cv::Scalar(20, 22, 160));
  add_noise(img, rng, 3.0);
  const auto targets = perception.process(img);
  ASSERT_EQ(targets.size(), 2u);
  EXPECT_EQ(targets[0].kind, ColourClass::Hostage);
  EXPECT_LT(targets[0].area, 3 * targets[0].h);  // under 3 px wide on average
  EXPECT_LT(targets[0].shape.solidity, 0.75);
  EXPECT_NEAR(targets[0].distance_m, far + 0.05, 0.015 * far);  // measured 0.40 % off; margin 1.1 points
}

TEST(Perception, AStripOfANearCylinderEndingOnItsFootsArcIsATarget) {
  // Near the camera a cylinder's foot is a steep arc towards its sides; a
  // strip of a third of its width (the rest hidden behind a wall) ends on a
  // slanted piece of it, and its outline's angles are far from right. Narrow
  // against a whole cylinder there, it is judged by its solidity.
  CameraModel cam;
  Perception perception(default_colours(), cam);
  Rng rng(29);
  const double near_m = 0.7;
  cv::Mat img(480, 640, CV_8UC3, cv::Scalar(8, 8, 8));
  const cv::Rect box = draw_cylinder(img, cam, near_m, 320, cv::Scalar(30, 140, 35));
  const int keep = box.width / 3;
  img(cv::Rect(box.x + keep, box.y, box.width - keep + 4, box.height)).setTo(cv::Scalar(8, 8, 8));
  // The slanted foot, steeper than 45°: higher at the strip's left end than
  // at its right by 1.8 times its width.
  const int bottom = box.y + box.height, rise = keep * 9 / 5;
  const std::vector<cv::Point> cut = {
      {box.x - 1, bottom - rise}, {box.x + keep, bottom}, {box.x + keep, bottom + 2}, {box.x - 1, bottom + 2}};
  cv::fillConvexPoly(img, cut, cv::Scalar(8, 8, 8));
  add_noise(img, rng, 3.0);
  const auto targets = perception.process(img);
  ASSERT_EQ(targets.size(), 1u);
  EXPECT_GT(targets[0].shape.max_angle_error_deg, ShapeOptions{}.angle_tol_deg);
  EXPECT_NEAR(targets[0].distance_m, near_m + cam.target_diameter_m / 2.0, 0.02);  // measured 0.0056 m off; margin 1.4 cm
}

TEST(Perception, AThinStripOfAHiddenCylinderIsATargetAThinPartIsNot) {
  // Straight ahead, a cylinder hidden behind a nearer criminal but for a
  // strip a tenth of its width. In the hostage's colour it is a blob of its
  // own; in the criminal's it is cut from the criminal's blob as a part whose
  // neighbour reaches both lower and higher — it stands behind, and with its
  // foot and top agreeing on its distance it is a target too. A part as thin
  // that its neighbour does not hide (here: at the same distance, what the
  // splitter peels off a blob a tenth wider than a cylinder) may be a strip
  // cut from anything: no target.
  CameraModel cam;
  Rng rng(12);
  Perception perception(default_colours(), cam);
  const double near = 0.9, far = 1.2;
  const double w_far = cam.width_rows_at(far);
  const int near_x = static_cast<int>(std::lround(320 - w_far / 2 + 0.1 * w_far + cam.width_rows_at(near) / 2));
  for (const bool other_colour : {true, false}) {
    cv::Mat img(480, 640, CV_8UC3, cv::Scalar(8, 8, 8));
    draw_cylinder(img, cam, far, 320, other_colour ? cv::Scalar(30, 140, 35) : cv::Scalar(20, 22, 160));
    draw_cylinder(img, cam, near, near_x, cv::Scalar(20, 22, 160));
    add_noise(img, rng, 3.0);
    const auto targets = perception.process(img);
    ASSERT_EQ(targets.size(), 2u) << (other_colour ? "a strip of another colour" : "a strip of the same colour");
    EXPECT_EQ(targets[0].kind, other_colour ? ColourClass::Hostage : ColourClass::Criminal);
    // Measured: the strip 0.131 / 0.110 of w_far wide (a tenth shows; margin
    // 1.4 points), the distances 0.43 % and 0.12 % off (margins 1.1 and 1.4 points).
    EXPECT_LT(targets[0].w, 0.145 * w_far);
    EXPECT_NEAR(targets[0].distance_m, far + 0.05, 0.015 * far);
    EXPECT_NEAR(targets[1].distance_m, near + 0.05, 0.015 * near);
  }
  cv::Mat img(480, 640, CV_8UC3, cv::Scalar(8, 8, 8));
  const cv::Rect body = draw_cylinder(img, cam, near, near_x, cv::Scalar(20, 22, 160));
  draw_cylinder(img, cam, near, near_x - static_cast<int>(std::lround(0.1 * cam.width_rows_at(near))),
                cv::Scalar(20, 22, 160));
  add_noise(img, rng, 3.0);
  const auto targets = perception.process(img);
  ASSERT_EQ(targets.size(), 1u) << "a thin part its neighbour does not hide";
  EXPECT_GT(targets[0].w, 0.98 * body.width);  // measured 1.016 of its width; margin 3.6 points
}

TEST(Perception, FloorTestIgnoresTheLineButNotALighterWall) {
  CameraModel cam;
  Perception perception(default_colours(), cam);
  const double near = 1.3;
  // A cylinder with the white line crossing right under its foot is a target.
  {
    cv::Mat img(480, 640, CV_8UC3, cv::Scalar(8, 8, 8));
    const cv::Rect r = draw_cylinder(img, cam, near, 320, cv::Scalar(20, 22, 160));
    cv::rectangle(img, cv::Rect(r.x - 5, r.y + r.height, r.width / 2 + 5, 6), cv::Scalar(200, 200, 200), -1);
    const auto targets = perception.process(img);
    ASSERT_EQ(targets.size(), 1u);
    EXPECT_NEAR(targets[0].distance_m, near + 0.05, 0.015 * near);  // measured 0.13 % off; margin 1.4 points
  }
  // A cylinder far off-centre, all but a tenth hidden behind a nearer grey post that
  // reaches the floor: what lies below its foot is the dark floor, though its
  // leaning strip's box also covers some of the post there.
  for (int x : {60, 580}) {
    cv::Mat img(480, 640, CV_8UC3, cv::Scalar(8, 8, 8));
    const double w = cam.width_rows_at(1.0);
    const cv::Rect r = draw_cylinder(img, cam, 1.0, x, cv::Scalar(20, 22, 160));
    const double foot = *cam.row_of(1.0, 0.0);
    // The post stands on the side the cylinder leans towards (outwards), so
    // the box of its leaning strip reaches over the post at the foot.
    const bool left = x < 320;
    const double edge = left ? x + w / 2 - 0.1 * w : x - w / 2 + 0.1 * w;  // the post's edge along the foot row
    for (int y = r.y - 20; y < 480; ++y) {
      const int e = static_cast<int>(std::lround(cam.column_on_row(edge, y + 0.5, foot)));
      if (left) cv::rectangle(img, cv::Rect(0, y, e, 1), cv::Scalar(110, 110, 110), -1);
      else cv::rectangle(img, cv::Rect(e, y, 640 - e, 1), cv::Scalar(110, 110, 110), -1);
    }
    const auto targets = perception.process(img);
    ASSERT_EQ(targets.size(), 1u) << "behind a post at " << x;
    EXPECT_NEAR(targets[0].distance_m, 1.05, 0.015);  // measured 0.0020 m off; margin 1.3 cm
  }
  // A cylinder seen as a strip beside a nearer door post whose lit foot hides
  // its own: below the strip lies the post (a door frame's colour, standing
  // in front), which is no evidence against a floor.
  {
    cv::Mat img(480, 640, CV_8UC3, cv::Scalar(8, 8, 8));
    const cv::Rect r = draw_cylinder(img, cam, near, 320, cv::Scalar(20, 22, 160));
    const cv::Scalar door(184, 97, 20);
    const int post = r.x + r.width * 3 / 10;
    cv::rectangle(img, cv::Rect(post, r.y - 20, 640 - post, 480 - r.y + 20), door, -1);
    cv::rectangle(img, cv::Rect(r.x - 5, r.y + r.height - 10, post - r.x + 5, 40), door, -1);
    const auto targets = perception.process(img);
    ASSERT_EQ(targets.size(), 1u) << "a strip over a door post's foot";
    EXPECT_EQ(targets[0].kind, ColourClass::Criminal);
  }
  // The same silhouette painted on a wall that is lighter than the paint
  // just below it is not: a cylinder stands on the dark floor.
  {
    cv::Mat img(480, 640, CV_8UC3, cv::Scalar(8, 8, 8));
    const cv::Rect r = draw_cylinder(img, cam, near, 320, cv::Scalar(20, 22, 160));
    cv::rectangle(img, cv::Rect(0, r.y + r.height, 640, 40), cv::Scalar(110, 110, 110), -1);
    EXPECT_EQ(perception.process(img).size(), 0u);
  }
}

TEST(Perception, AStepInOneCylindersOutlineDoesNotSplitIt) {
  CameraModel cam;
  Perception perception(default_colours(), cam);
  Rng rng(21);
  for (double near : {0.9, 1.4}) {
    cv::Mat img(480, 640, CV_8UC3, cv::Scalar(8, 8, 8));
    const cv::Rect r = draw_cylinder(img, cam, near, 320, cv::Scalar(20, 22, 160));
    // A dent in the top edge across the middle third: the top profile steps
    // down and up again, the foot runs straight on.
    cv::rectangle(img, cv::Rect(r.x + r.width / 3, r.y, r.width / 3, 6), cv::Scalar(8, 8, 8), -1);
    add_noise(img, rng, 3.0);
    const auto targets = perception.process(img);
    ASSERT_EQ(targets.size(), 1u) << "near " << near;
    EXPECT_NEAR(targets[0].w, r.width, 1);  // measured 0 px off; margin 1 px
  }
}

TEST(Perception, APairAtNearlyOneDistanceIsCutWhereBothEndsStep) {
  // Two criminals a few centimetres apart in depth, the nearer one's right
  // half hidden behind a hostage: their union is no wider than one cylinder,
  // and the feet and tops differ by a row or two. Where the top rises and the
  // foot drops together between flat stretches, a nearer cylinder begins.
  CameraModel cam;
  Perception perception(default_colours(), cam);
  Rng rng(31);
  const cv::Scalar red(20, 22, 160), green(30, 150, 25);
  for (const auto& [far, near] : {std::pair{3.2, 3.0}, std::pair{2.6, 2.45}}) {
    cv::Mat img(480, 640, CV_8UC3, cv::Scalar(8, 8, 8));
    const double w_near = cam.width_rows_at(near);
    const int shown_far = 8;
    draw_cylinder(img, cam, far, 300, red);
    const int near_centre = 300 - static_cast<int>(std::lround(cam.width_rows_at(far) / 2)) + shown_far +
                            static_cast<int>(std::lround(w_near / 2));
    draw_cylinder(img, cam, near, near_centre, red);
    draw_cylinder(img, cam, 1.5, near_centre + static_cast<int>(std::lround(cam.width_rows_at(1.5) / 2)), green);
    add_noise(img, rng, 3.0);
    const auto targets = perception.process(img);
    std::vector<Target> criminals;
    for (const auto& t : targets)
      if (t.kind == ColourClass::Criminal) criminals.push_back(t);
    ASSERT_EQ(criminals.size(), 2u) << far << " and " << near << " m";
    // Measured: the width 0 px off (margin 1 px), the distances at most 0.48 %
    // and 0.59 % off (margins 1.0 and 0.9 points).
    EXPECT_NEAR(criminals[0].w, shown_far, 1);
    EXPECT_NEAR(criminals[0].distance_m, far + 0.05, 0.015 * far);
    EXPECT_NEAR(criminals[1].distance_m, near + 0.05, 0.015 * near);
  }
}
