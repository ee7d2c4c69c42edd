#include "vision/colours_file.h"

#include <algorithm>
#include <array>
#include <limits>
#include <string>
#include <utility>

#include "common/errors.h"
#include "config/atomic_file.h"
#include "config/format.h"
#include "config/schema.h"
#include "config/yaml_strict.h"

namespace robocop::vision {

namespace {

using config::Ctx;
using config::MapView;

constexpr const char* kHint = "a YAML map with 'model' and 'samples' or 'bands' (docs/vision.md)";

// Levels are 8-bit: 0..255. The black level must leave headroom under the
// clipping level for any colour to be measured.
const config::Field<ColourSet> kSetFields[] = {
    {"noise_margin", &ColourSet::noise_margin, config::closed(0.0, 255.0), "levels", "chroma: bound widening"},
    {"min_value", &ColourSet::min_value, config::closed(0.0, 255.0), "levels", "chroma: darkest max(B,G,R) given a class"},
    {"black_level", &ColourSet::black_level, config::closed(0.0, 254.0), "levels", "chroma: sensor offset"},
    {"saturation", &ColourSet::saturation, config::closed(1.0, 255.0), "levels", "chroma: clipped from this level"},
    {"samples_srgb", &ColourSet::samples_srgb, {}, "", "the samples were measured through an sRGB camera"},
    {"samples_gamma", &ColourSet::samples_gamma, config::closed(1.0, 3.0), "", "with samples_srgb false: through level = linear^(1/gamma)"},
};


const config::Field<ColourBand> kBandFields[] = {
    {"hue_lo_deg", &ColourBand::hue_lo_deg, config::closed(0.0, 360.0), "deg", "least hue (above hue_hi_deg: the band wraps through 0)"},
    {"hue_hi_deg", &ColourBand::hue_hi_deg, config::closed(0.0, 360.0), "deg", "greatest hue"},
    {"saturation_min", &ColourBand::saturation_min, config::closed(0.0, 1.0), "", "least saturation (0: a neutral band)"},
    {"saturation_max", &ColourBand::saturation_max, config::closed(0.0, 1.0), "", "greatest saturation"},
    {"min_value", &ColourBand::min_value, config::closed(0.0, 255.0), "linear levels", "darkest brightest channel"},
    {"min_chroma", &ColourBand::min_chroma, config::closed(0.0, 255.0), "linear levels", "least max-min carrying colour"},
};

ColourClass read_class(Ctx& c, const MapView& m) {
  const YAML::Node& cls_node = m.require("class", "criminal, hostage, line or door");
  const auto cls = parse_class(config::read_string(c, cls_node, m.path("class")));
  if (!cls) config::fail(c, cls_node.Mark(), m.path("class"), "got '" + cls_node.Scalar() + "', expected criminal, hostage, line or door");
  return *cls;
}

ColourBand read_band(Ctx& c, const YAML::Node& n, const std::string& path) {
  const MapView m(c, n, path, config::keys_of(std::span<const config::Field<ColourBand>>(kBandFields), {"class"}));
  ColourBand b;
  b.cls = read_class(c, m);
  config::read_fields(m, b, std::span<const config::Field<ColourBand>>(kBandFields));
  return b;
}

// `key`'s list ("samples" or "bands") of 1 to kMaxColourSamples entries.
template <class T, class Read>
void read_list_into(Ctx& c, const YAML::Node& list, const char* key, std::vector<T>& out, const Read& read) {
  if (list.size() > kMaxColourSamples)
    config::fail(c, list.Mark(), key,
                 std::to_string(list.size()) + " " + key + ", expected at most " + std::to_string(kMaxColourSamples));
  for (size_t i = 0; i < list.size(); ++i) out.push_back(read(list[i], config::index(key, i)));
  if (out.empty()) config::fail(c, list.Mark(), key, std::string("no colour ") + key + ", expected at least one");
}

// A tolerance (the set's or a sample's) in the model's range.
double read_tolerance(Ctx& c, const YAML::Node& n, const std::string& path, ModelKind model) {
  const double t = config::read_double(c, n, path);
  const double max_tol = model == ModelKind::Tutorial ? 255.0 : 1.0;
  if (!(t >= 0.0 && t <= max_tol))
    config::fail(c, n.Mark(), path,
                 "got " + config::num9(t) + ", expected 0 to " + config::num9(max_tol) + " for the " +
                     model_name(model) + " model");
  return t;
}

ColourSample read_sample(Ctx& c, const YAML::Node& n, const std::string& path, const ColourSet& set) {
  const MapView m(c, n, path, {"class", "bgr", "tolerance", "min_value"});
  ColourSample s;
  s.cls = read_class(c, m);
  const YAML::Node& bgr = m.require("bgr", "[B, G, R]");
  s.bgr = config::read_triple(c, bgr, m.path("bgr"), "a list of three levels [B, G, R]");
  for (size_t k = 0; k < 3; ++k)
    if (!(s.bgr[k] >= 0.0 && s.bgr[k] <= 255.0))
      config::fail(c, bgr[k].Mark(), config::index(m.path("bgr"), k), "got " + config::num9(s.bgr[k]) + ", expected a level 0..255");
  // A chroma sample needs a colour above the black level: black has none.
  if (set.model == ModelKind::Chroma && std::max({s.bgr[0], s.bgr[1], s.bgr[2]}) <= set.black_level)
    config::fail(c, bgr.Mark(), m.path("bgr"),
                 "[" + config::num9(s.bgr[0]) + ", " + config::num9(s.bgr[1]) + ", " + config::num9(s.bgr[2]) +
                     "] has no channel above black_level (" + config::num9(set.black_level) +
                     "), expected the colour of a lit surface");
  if (const YAML::Node* t = m.find("tolerance")) s.tolerance = read_tolerance(c, *t, m.path("tolerance"), set.model);
  if (const YAML::Node* v = m.find("min_value")) {
    s.min_value = config::read_double(c, *v, m.path("min_value"));
    if (!(*s.min_value >= 0.0 && *s.min_value <= 255.0))
      config::fail(c, v->Mark(), m.path("min_value"), "got " + config::num9(*s.min_value) + ", expected a level 0..255");
  }
  return s;
}

void read_header(Ctx& c, const MapView& m, ColourSet& set) {
  if (const YAML::Node* f = m.find("format"); f && config::read_string(c, *f, "format") != "robocop-colours")
    config::fail(c, f->Mark(), "format", "got '" + f->Scalar() + "', expected 'robocop-colours'");
  if (const YAML::Node* v = m.find("version"); v && config::read_integer(c, *v, "version", 0, 1000000) != 1)
    config::fail(c, v->Mark(), "version", "got " + v->Scalar() + ", expected 1");
  const YAML::Node& model_node = m.require("model", "bands, chroma or tutorial");
  const auto model = parse_model(config::read_string(c, model_node, "model"));
  if (!model) config::fail(c, model_node.Mark(), "model", "got '" + model_node.Scalar() + "', expected bands, chroma or tutorial");
  set.model = *model;
  set.tolerance = default_tolerance(*model);
  if (const YAML::Node* t = m.find("tolerance")) set.tolerance = read_tolerance(c, *t, "tolerance", set.model);
  config::read_fields(m, set, colour_set_fields());
  if (!(set.black_level < set.saturation)) {
    const YAML::Node* b = m.find("black_level");
    config::fail(c, b ? b->Mark() : YAML::Mark::null_mark(), "black_level",
                 "got " + config::num9(set.black_level) + ", expected less than saturation (" + config::num9(set.saturation) + ")");
  }
}

ColourSet read_colours(Ctx& c, const YAML::Node& root) {
  if (!root.IsDefined() || root.IsNull())
    throw InputError(c.source + (c.blank ? ": the file is empty" : ": the file holds no YAML value") + ", expected " + kHint);
  if (!root.IsMap()) config::fail(c, root.Mark(), "", std::string("expected ") + kHint + ", got " + config::describe(root));
  const MapView m(c, root, "", {"format", "version", "model", "tolerance", "noise_margin", "min_value", "black_level",
                                "saturation", "samples_srgb", "samples_gamma", "samples", "bands"});
  ColourSet set;
  read_header(c, m, set);
  const bool bands = set.model == ModelKind::Bands;
  const char* key = bands ? "bands" : "samples";
  const char* what = bands ? "a list of {class, hue_lo_deg, hue_hi_deg, ...}" : "a list of {class, bgr}";
  const YAML::Node& list = config::require_list(c, m.require(key, what), key, what);
  if (bands)
    read_list_into(c, list, key, set.bands, [&](const YAML::Node& n, const std::string& at) { return read_band(c, n, at); });
  else
    read_list_into(c, list, key, set.samples,
                   [&](const YAML::Node& n, const std::string& at) { return read_sample(c, n, at, set); });
  return set;
}

}  // namespace

std::span<const config::Field<ColourSet>> colour_set_fields() { return kSetFields; }
std::span<const config::Field<ColourBand>> band_fields() { return kBandFields; }

ColourSet parse_colours_yaml(const std::string& content, const std::string& src) {
  if (content.size() > kMaxColoursFileBytes)
    throw InputError(src + ": " + std::to_string(content.size()) + " bytes, expected a colours file of at most " +
                     std::to_string(kMaxColoursFileBytes));
  config::Document d = config::load_document(content, src, "colour set", kHint);
  ColourSet set;
  try {
    set = read_colours(d.ctx, d.root);
  } catch (const YAML::Exception& e) {  // should not happen; keep it an input error with a position
    throw InputError(config::where(src, e.mark) + ": " + e.msg);
  }
  validate_colours(set, src);
  return set;
}

ColourSet load_colours_file(const std::string& path) {
  return parse_colours_yaml(config::read_text_file(path, "colours", kMaxColoursFileBytes), path);
}

std::string colours_to_yaml(const ColourSet& set) {
  using config::num;
  std::string o = std::string("format: robocop-colours\nversion: 1\nmodel: ") + model_name(set.model) + "\n";
  o += "tolerance: " + num(set.tolerance) + "\n";
  o += config::write_fields(0, set, colour_set_fields());
  if (set.model == ModelKind::Bands) {
    o += "bands:\n";
    for (const ColourBand& b : set.bands)
      o += std::string("  - class: ") + class_name(b.cls) + "\n" +
           config::write_fields(4, b, std::span<const config::Field<ColourBand>>(kBandFields));
    return o;
  }
  o += "samples:\n";
  for (const auto& s : set.samples) {
    o += std::string("  - class: ") + class_name(s.cls) + "\n    bgr: [" + num(s.bgr[0]) + ", " + num(s.bgr[1]) + ", " +
         num(s.bgr[2]) + "]\n";
    if (s.tolerance) o += "    tolerance: " + num(*s.tolerance) + "\n";
    if (s.min_value) o += "    min_value: " + num(*s.min_value) + "\n";
  }
  return o;
}

void save_colours_file(const ColourSet& set, const std::string& path) {
  config::write_file_atomically(path, colours_to_yaml(set));
}

}  // namespace robocop::vision
