// The chroma model's decisions on single pixels near the noise floor.
#include <gtest/gtest.h>

#include "vision/colour_model.h"

using namespace robocop::vision;

TEST(ColourModel, DimGreyNoiseIsNotClaimedByAColour) {
  const ColourSet set = default_colours();
  // A noisy pixel of a dim grey floor (B 10, G 17, R 9): within the hostage
  // sample's bounds widened for its darkness, but nearer to grey than to green.
  EXPECT_EQ(classify_reference(set, 10, 17, 9), 0);
  // As dark, but plainly green or red: classified.
  EXPECT_EQ(classify_reference(set, 4, 17, 5), class_bit(ColourClass::Hostage));
  EXPECT_EQ(classify_reference(set, 3, 3, 17), class_bit(ColourClass::Criminal));
  // Dark floor noise leaning red, but by less than half the noise widening
  // more than it leans grey: nothing. A plainly red pixel as dark: red.
  EXPECT_EQ(classify_reference(set, 4, 5, 14), 0);
  EXPECT_EQ(classify_reference(set, 2, 2, 11), class_bit(ColourClass::Criminal));
  // Below the darkest level that carries colour: nothing.
  EXPECT_EQ(classify_reference(set, 1, 1, 9), 0);
}

TEST(ColourModel, TheGreyRuleDoesNotTouchBrightTargetColours) {
  const ColourSet set = default_colours();
  // Every sample's own colour, and the same dimmed to a quarter, keep their class.
  for (const auto& s : set.samples) {
    if (s.cls == ColourClass::Line) continue;
    for (double scale : {1.0, 0.25}) {
      const int b = static_cast<int>(s.bgr[0] * scale), g = static_cast<int>(s.bgr[1] * scale),
                r = static_cast<int>(s.bgr[2] * scale);
      if (std::max({b, g, r}) < s.min_value.value_or(set.min_value)) continue;
      EXPECT_EQ(classify_reference(set, b, g, r), class_bit(s.cls)) << class_name(s.cls) << " x" << scale;
    }
  }
}
