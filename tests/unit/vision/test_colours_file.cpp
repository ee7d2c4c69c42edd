// Colours files: round trip and every kind of bad input.
#include <gtest/gtest.h>

#include "common/errors.h"
#include "vision/colours_file.h"

using namespace robocop;
using namespace robocop::vision;

namespace {
std::string error_of(const std::string& yaml) {
  try {
    parse_colours_yaml(yaml, "c.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ColoursFile, RoundTrips) {
  ColourSet s = default_colours(ModelKind::Chroma);
  s.samples.push_back({ColourClass::Door, {180.25, 90.0, 20.0}, 0.05, 30.0});
  s.noise_margin = 4.5;
  const ColourSet t = parse_colours_yaml(colours_to_yaml(s), "x");
  EXPECT_EQ(t.model, s.model);
  EXPECT_EQ(t.tolerance, s.tolerance);
  EXPECT_EQ(t.noise_margin, s.noise_margin);
  ASSERT_EQ(t.samples.size(), s.samples.size());
  for (std::size_t i = 0; i < s.samples.size(); ++i) {
    EXPECT_EQ(t.samples[i].cls, s.samples[i].cls);
    EXPECT_EQ(t.samples[i].bgr, s.samples[i].bgr);
    EXPECT_EQ(t.samples[i].tolerance, s.samples[i].tolerance);
  }
  const ColourSet tut = parse_colours_yaml(colours_to_yaml(default_colours(ModelKind::Tutorial)), "x");
  EXPECT_EQ(tut.model, ModelKind::Tutorial);
  EXPECT_EQ(tut.tolerance, 10.0);
}

TEST(ColoursFile, MinimalFileTakesModelDefaults) {
  const ColourSet s = parse_colours_yaml("model: tutorial\nsamples:\n  - {class: hostage, bgr: [1, 2, 3]}\n", "x");
  EXPECT_EQ(s.tolerance, 10.0);
  ASSERT_EQ(s.samples.size(), 1u);
  EXPECT_EQ(s.samples[0].cls, ColourClass::Hostage);
}

TEST(ColoursFile, RejectsBadInputWithPositionAndExpectation) {
  const std::string ok_sample = "samples:\n  - {class: criminal, bgr: [1, 2, 3]}\n";
  EXPECT_NE(error_of("model: chroma\n" + ok_sample + "colour: 3\n").find("c.yaml:4:1: colour: unknown key"), std::string::npos);
  EXPECT_NE(error_of("model: chroma\nmodel: chroma\n" + ok_sample).find("duplicate"), std::string::npos);
  EXPECT_NE(error_of(ok_sample).find("model: missing"), std::string::npos);
  EXPECT_NE(error_of("model: hsv\n" + ok_sample).find("model: got 'hsv', expected bands, chroma or tutorial"), std::string::npos);
  EXPECT_NE(error_of("model: chroma\n").find("samples: missing"), std::string::npos);
  EXPECT_NE(error_of("model: chroma\nsamples: []\n").find("no colour samples"), std::string::npos);
  EXPECT_NE(error_of("model: chroma\nsamples:\n  - {class: thief, bgr: [1, 2, 3]}\n").find("samples[0].class"), std::string::npos);
  EXPECT_NE(error_of("model: chroma\nsamples:\n  - {class: line, bgr: [1, 2]}\n").find("samples[0].bgr: expected a list of three levels [B, G, R], got a list of 2"), std::string::npos);
  EXPECT_NE(error_of("model: chroma\nsamples:\n  - {class: line, bgr: [1, 2, 300]}\n").find("c.yaml:3:31: samples[0].bgr[2]: got 300, expected a level 0..255"), std::string::npos);
  EXPECT_NE(error_of("model: chroma\nsamples:\n  - {class: line, bgr: [1, x, 3]}\n").find("expected a number"), std::string::npos);
  EXPECT_NE(error_of("model: chroma\nsamples:\n  - {class: line, bgr: [1, '2', 3]}\n").find("quoted"), std::string::npos);
  EXPECT_NE(error_of("model: chroma\ntolerance: .nan\n" + ok_sample).find("finite"), std::string::npos);
  EXPECT_NE(error_of("model: chroma\ntolerance: 2\n" + ok_sample).find("c.yaml:2:12: tolerance: got 2, expected 0 to 1 for the chroma model"), std::string::npos);
  EXPECT_NE(error_of("model: chroma\nsamples: [\n").find("YAML syntax error"), std::string::npos);
  EXPECT_NE(error_of("- 1\n- 2\n").find("expected a YAML map with 'model' and 'samples'"), std::string::npos);
  EXPECT_NE(error_of("format: other\nmodel: chroma\n" + ok_sample).find("robocop-colours"), std::string::npos);
  EXPECT_NE(error_of("").find("the file is empty"), std::string::npos);
  // Files that used to be accepted: black (no chroma), black level at or over
  // saturation, a second document, a sample flood.
  EXPECT_NE(error_of("model: chroma\nsamples:\n  - {class: criminal, bgr: [0, 0, 0]}\n")
                .find("samples[0].bgr: [0, 0, 0] has no channel above black_level (0)"),
            std::string::npos);
  EXPECT_NE(error_of("model: chroma\nblack_level: 200\nsaturation: 150\n" + ok_sample)
                .find("c.yaml:2:14: black_level: got 200, expected less than saturation (150)"),
            std::string::npos);
  EXPECT_NE(error_of("model: chroma\n" + ok_sample + "---\nmodel: tutorial\n").find("a second YAML document"),
            std::string::npos);
  std::string flood = "model: chroma\nsamples:\n";
  for (int i = 0; i < 300; ++i) flood += "  - {class: criminal, bgr: [1, 2, 3]}\n";
  EXPECT_NE(error_of(flood).find("samples: 300 samples, expected at most 256"), std::string::npos);
  // Range errors carry the value's position.
  EXPECT_NE(error_of("model: chroma\nnoise_margin: 300\n" + ok_sample).find("c.yaml:2:15: noise_margin: got 300"),
            std::string::npos);
}

TEST(ColoursFile, MissingFileIsInputError) {
  EXPECT_THROW(load_colours_file("/nonexistent/colours.yaml"), InputError);
}
