#include "vision/colours_file.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "common/errors.h"

namespace robocop::vision {

namespace {

[[noreturn]] void fail(const std::string& src, const YAML::Node& at, const std::string& key, const std::string& msg) {
  std::string pos;
  if (at.IsDefined() && at.Mark().line >= 0)
    pos = ":" + std::to_string(at.Mark().line + 1) + ":" + std::to_string(at.Mark().column + 1);
  throw InputError(src + pos + ": " + key + ": " + msg);
}

double number(const std::string& src, const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) fail(src, n, key, "expected a number");
  if (n.Tag() == "!") fail(src, n, key, "got a quoted string '" + n.Scalar() + "', expected a number");
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(src, n, key, "got '" + n.Scalar() + "', expected a number");
  }
  if (!std::isfinite(v)) fail(src, n, key, "got '" + n.Scalar() + "', expected a finite number");
  return v;
}

std::string text(const std::string& src, const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) fail(src, n, key, "expected a string");
  return n.Scalar();
}

void check_keys(const std::string& src, const YAML::Node& map, const std::set<std::string>& allowed,
                const std::string& where) {
  std::set<std::string> seen;
  for (const auto& kv : map) {
    if (!kv.first.IsScalar()) fail(src, kv.first, where, "keys must be plain strings");
    const std::string k = kv.first.Scalar();
    const std::string path = where.empty() ? k : where + "." + k;
    if (!allowed.count(k)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(src, kv.first, path, "unknown key, expected one of: " + list);
    }
    if (!seen.insert(k).second) fail(src, kv.first, path, "duplicate key");
  }
}

}  // namespace

ColourSet parse_colours_yaml(const std::string& content, const std::string& src) {
  YAML::Node root;
  try {
    root = YAML::Load(content);
  } catch (const YAML::Exception& e) {
    throw InputError(src + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                     ": not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw InputError(src + ": expected a YAML mapping with 'model' and 'samples'");
  check_keys(src, root, {"format", "version", "model", "tolerance", "noise_margin", "min_value", "black_level", "saturation", "samples"}, "");
  if (root["format"] && text(src, root["format"], "format") != "robocop-colours")
    fail(src, root["format"], "format", "got '" + root["format"].Scalar() + "', expected 'robocop-colours'");
  if (root["version"] && number(src, root["version"], "version") != 1.0)
    fail(src, root["version"], "version", "got " + root["version"].Scalar() + ", expected 1");
  if (!root["model"]) throw InputError(src + ": model: missing, expected 'chroma' or 'tutorial'");
  const auto model = parse_model(text(src, root["model"], "model"));
  if (!model) fail(src, root["model"], "model", "got '" + root["model"].Scalar() + "', expected 'chroma' or 'tutorial'");
  ColourSet set;
  set.model = *model;
  set.tolerance = default_tolerance(*model);
  if (root["tolerance"]) set.tolerance = number(src, root["tolerance"], "tolerance");
  if (root["noise_margin"]) set.noise_margin = number(src, root["noise_margin"], "noise_margin");
  if (root["min_value"]) set.min_value = number(src, root["min_value"], "min_value");
  if (root["black_level"]) set.black_level = number(src, root["black_level"], "black_level");
  if (root["saturation"]) set.saturation = number(src, root["saturation"], "saturation");
  const YAML::Node samples = root["samples"];
  if (!samples) throw InputError(src + ": samples: missing, expected a list of {class, bgr}");
  if (!samples.IsSequence()) fail(src, samples, "samples", "expected a list of {class, bgr}");
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const YAML::Node s = samples[i];
    const std::string where = "samples[" + std::to_string(i) + "]";
    if (!s.IsMap()) fail(src, s, where, "expected a mapping with 'class' and 'bgr'");
    check_keys(src, s, {"class", "bgr", "tolerance", "min_value"}, where);
    if (!s["class"]) fail(src, s, where + ".class", "missing, expected criminal, hostage, line or door");
    const auto cls = parse_class(text(src, s["class"], where + ".class"));
    if (!cls) fail(src, s["class"], where + ".class", "got '" + s["class"].Scalar() + "', expected criminal, hostage, line or door");
    if (!s["bgr"]) fail(src, s, where + ".bgr", "missing, expected [B, G, R]");
    const YAML::Node bgr = s["bgr"];
    if (!bgr.IsSequence() || bgr.size() != 3) fail(src, bgr, where + ".bgr", "expected a list of three numbers [B, G, R]");
    ColourSample sample;
    sample.cls = *cls;
    for (std::size_t k = 0; k < 3; ++k) sample.bgr[k] = number(src, bgr[k], where + ".bgr[" + std::to_string(k) + "]");
    if (s["tolerance"]) sample.tolerance = number(src, s["tolerance"], where + ".tolerance");
    if (s["min_value"]) sample.min_value = number(src, s["min_value"], where + ".min_value");
    set.samples.push_back(sample);
  }
  validate_colours(set, src);
  return set;
}

ColourSet load_colours_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the colours file");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read the colours file");
  return parse_colours_yaml(ss.str(), path);
}

namespace {
std::string num(double v) {
  char buf[40];
  for (int prec = 6; prec <= 17; ++prec) {
    std::snprintf(buf, sizeof buf, "%.*g", prec, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}
}  // namespace

std::string colours_to_yaml(const ColourSet& set) {
  std::ostringstream o;
  o << "format: robocop-colours\nversion: 1\nmodel: " << model_name(set.model) << "\n"
    << "tolerance: " << num(set.tolerance) << "\n"
    << "noise_margin: " << num(set.noise_margin) << "\n"
    << "min_value: " << num(set.min_value) << "\n"
    << "black_level: " << num(set.black_level) << "\n"
    << "saturation: " << num(set.saturation) << "\n"
    << "samples:\n";
  for (const auto& s : set.samples) {
    o << "  - class: " << class_name(s.cls) << "\n    bgr: [" << num(s.bgr[0]) << ", " << num(s.bgr[1]) << ", "
      << num(s.bgr[2]) << "]\n";
    if (s.tolerance) o << "    tolerance: " << num(*s.tolerance) << "\n";
    if (s.min_value) o << "    min_value: " << num(*s.min_value) << "\n";
  }
  return o.str();
}

void save_colours_file(const ColourSet& set, const std::string& path) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path + ": cannot write the colours file");
    out << colours_to_yaml(set);
    if (!out) throw InputError(path + ": cannot write the colours file");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw InputError(path + ": cannot write the colours file");
  }
}

}  // namespace robocop::vision
