// Detection on real photographs against their hand-made labels
// (tests/data/photos/labels.tsv; where each photo came from: tests/data/README.md).
// A labelled criminal or hostage is found when a detection of its kind has its
// centre in the label's box; a detection is false unless its centre lies in
// the box of a label of its kind. The photos are sRGB (every camera's): the
// images and the clicked samples are read through the sRGB response, as
// `robocop detect` and `robocop calibrate` do by default.
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "vision/calibration.h"
#include "vision/image_io.h"
#include "vision/perception.h"

using namespace robocop::vision;

namespace {

struct Label {
  std::string image, cls;
  int x = 0, y = 0, w = 0, h = 0;
  bool holds(double cx, double cy) const { return cx >= x && cx < x + w && cy >= y && cy < y + h; }
};

std::vector<Label> read_labels() {
  std::ifstream in(std::string(ROBOCOP_TEST_DATA) + "/photos/labels.tsv");
  std::vector<Label> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    Label l;
    std::getline(row, l.image, '\t');
    std::getline(row, l.cls, '\t');
    row >> l.x >> l.y >> l.w >> l.h;
    out.push_back(l);
  }
  return out;
}

struct Outcome {
  int labelled = 0, found = 0, false_detections = 0;
  std::string falses;  // each false detection: kind, centre and area
};

const char* kind_name(ColourClass c) { return c == ColourClass::Criminal ? "criminal" : "hostage"; }

// Runs perception on `image` with `set` (any shape, detect's default minimum
// area for the image's size) and scores it against the image's labels.
Outcome score(const std::string& image, const ColourSet& set, const std::vector<Label>& labels) {
  const cv::Mat img = load_bgr_image(std::string(ROBOCOP_TEST_DATA) + "/" + image);
  CameraModel cam;
  cam.width_px = img.cols;
  cam.height_px = img.rows;
  cam.response = {true, 1.0};
  PerceptionOptions po;
  po.targets.filter = ShapeFilter::Any;
  po.targets.min_area = static_cast<int>(std::lround(60.0 * img.cols * img.rows / (640.0 * 480.0)));
  po.segment.min_area = std::min(po.targets.min_area, 8);
  Perception perception(set, cam, po);
  const auto found = perception.process(img);
  Outcome o;
  for (const Label& l : labels) {
    if (l.image != image || l.cls == "other") continue;
    ++o.labelled;
    for (const Target& t : found)
      if (l.cls == kind_name(t.kind) && l.holds(t.cx, t.cy)) {
        ++o.found;
        break;
      }
  }
  for (const Target& t : found) {
    bool on_label = false;
    for (const Label& l : labels) on_label |= l.image == image && l.cls == kind_name(t.kind) && l.holds(t.cx, t.cy);
    if (on_label) continue;
    ++o.false_detections;
    std::ostringstream d;
    d << " " << kind_name(t.kind) << "@(" << std::lround(t.cx) << "," << std::lround(t.cy) << ")/" << t.area << "px";
    o.falses += d.str();
  }
  return o;
}

}  // namespace

// The tutorial's calibration, one click on a red and one on a green sweet
// (the chroma model): every red and green sweet is found, the partly hidden
// green one in the corner included, and nothing else — the orange sweets
// (hue 12-15 deg), the brown ones (a dark red by hue, 350 deg) and the blue
// ones are told from red and green by the colour of the whole sweet, at the
// default minimum area (before object colour: the two orange sweets whole
// and fragments of the brown ones were reported as red).
TEST(PhotoLabels, SmartiesAfterOneClickPerClassFindsEverySweetAndNothingElse) {
  const auto labels = read_labels();
  const cv::Mat img = load_bgr_image(std::string(ROBOCOP_TEST_DATA) + "/smarties.png");
  ColourSet set;
  set.model = ModelKind::Chroma;
  set.samples_srgb = true;
  add_sample(set, ColourClass::Criminal, sample_at(img, 33, 228, 3, SampleStat::Mean), false);
  add_sample(set, ColourClass::Hostage, sample_at(img, 268, 117, 3, SampleStat::Mean), false);
  const Outcome o = score("smarties.png", set, labels);
  EXPECT_EQ(o.labelled, 7);
  EXPECT_EQ(o.found, 7);
  EXPECT_EQ(o.false_detections, 0) << o.falses;
}

// The default bands model, with no calibration: on the sweets it finds every
// red and green one; it also reports the two orange sweets (their hue, 12-15
// deg, is inside the red paints' band -15..15 deg: a paint there must be a
// criminal) and the brown ones (dark red by hue; only their darkness, which a
// camera in the dark cannot judge, tells them apart). On the fruit photos
// (no red or green paint in them) it reports what is written below — an
// upper bound at the measured count, so that a change that lets more
// through fails.
TEST(PhotoLabels, DefaultBandsOnThePhotos) {
  const auto labels = read_labels();
  const ColourSet set = default_colours(ModelKind::Bands);
  const Outcome sweets = score("smarties.png", set, labels);
  EXPECT_EQ(sweets.found, sweets.labelled);
  EXPECT_LE(sweets.false_detections, 4) << sweets.falses;  // measured 4: 2 orange, 2 brown
  const struct { const char* image; int at_most; } fruit[] = {
      {"photos/apple.jpg", 13},   // measured 13: small red fragments of the orange-red apple, 1 green speck
      {"photos/orange.jpg", 8},   // measured 8: the pale green cloth as hostages, the orange-red pencil
      {"photos/fruits.jpg", 5}};  // measured 5: the lime (hue 83 deg) and parts of the top-left orange
  for (const auto& f : fruit) {
    const Outcome o = score(f.image, set, labels);
    EXPECT_EQ(o.labelled, 0) << f.image;
    EXPECT_LE(o.false_detections, f.at_most) << f.image << ":" << o.falses;
    RecordProperty(f.image, o.false_detections);
  }
}
