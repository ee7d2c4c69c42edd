// Checks that a Markdown document holds a generated key table, for the tests
// that keep docs/*.md in step with the schemas (config/schema.h).
#pragma once

#include <fstream>
#include <sstream>
#include <string>

namespace robocop::testing {

inline std::string read_doc(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Empty when `doc` contains `generated` verbatim; otherwise the first line of
// `generated` that the document lacks.
inline std::string first_missing_line(const std::string& doc, const std::string& generated) {
  if (doc.find(generated) != std::string::npos) return "";
  std::istringstream lines(generated);
  std::string line;
  while (std::getline(lines, line))
    if (!line.empty() && doc.find(line) == std::string::npos) return line;
  return "(every line is there, but not in this order)";
}

}  // namespace robocop::testing
