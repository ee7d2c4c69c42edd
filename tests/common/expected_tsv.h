// Reads a broken-file corpus's expected.tsv: one "file<TAB>fragment" per line
// (the fragment the file's error message must contain); '#' lines are comments.
#pragma once

#include <fstream>
#include <string>
#include <vector>

namespace robocop::testing {

struct ExpectedError {
  std::string file;
  std::string fragment;
};

// A line without a tab is returned with an empty fragment, for the caller to flag.
inline std::vector<ExpectedError> read_expected_tsv(const std::string& path) {
  std::ifstream in(path);
  std::vector<ExpectedError> cases;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto tab = line.find('\t');
    cases.push_back({line.substr(0, tab), tab == std::string::npos ? "" : line.substr(tab + 1)});
  }
  return cases;
}

}  // namespace robocop::testing
