// The broken-file corpus (tests/data/arenas/broken, made by make_broken.py):
// every file is rejected with an InputError that starts with the file name and
// position and contains the expected key path and expectation
// (broken/expected.tsv); every good sample loads.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "../../common/expected_tsv.h"
#include "common/errors.h"
#include "sim/arena_yaml.h"

namespace robocop::sim {
namespace {

const std::filesystem::path kArenas = std::filesystem::path(ROBOCOP_TEST_DATA) / "arenas";

using Case = robocop::testing::ExpectedError;

std::vector<Case> load_expected() {
  std::vector<Case> cases = robocop::testing::read_expected_tsv((kArenas / "broken" / "expected.tsv").string());
  for (const Case& c : cases)
    if (c.fragment.empty()) ADD_FAILURE() << "expected.tsv line without a fragment: " << c.file;
  return cases;
}

TEST(ArenaCorpus, EveryBrokenFileIsListedAndThereAreAtLeastTwenty) {
  std::set<std::string> listed;
  for (const Case& c : load_expected()) listed.insert(c.file);
  std::set<std::string> present;
  for (const auto& e : std::filesystem::directory_iterator(kArenas / "broken"))
    if (e.path().extension() == ".yaml") present.insert(e.path().filename().string());
  EXPECT_EQ(listed, present);
  EXPECT_GE(present.size(), 20u);
}

TEST(ArenaCorpus, EveryBrokenFileIsRejectedWithItsMessage) {
  const std::vector<Case> cases = load_expected();
  ASSERT_FALSE(cases.empty());
  for (const Case& c : cases) {
    const std::string path = (kArenas / "broken" / c.file).string();
    std::string message;
    try {
      load_arena_file(path);
      ADD_FAILURE() << c.file << " was accepted";
      continue;
    } catch (const InputError& e) {
      message = e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << c.file << ": not an InputError: " << e.what();
      continue;
    }
    EXPECT_EQ(message.rfind(path + ":", 0), 0u) << c.file << ": " << message;
    const bool empty = c.file == "empty.yaml" || c.file == "only_comment.yaml";
    if (!empty) {
      // The parser knows where: "<path>:<line>:<col>: ".
      const std::string rest = message.substr(std::min(message.size(), path.size()));
      EXPECT_TRUE(std::regex_search(rest, std::regex("^:[0-9]+:[0-9]+: "))) << c.file << ": " << message;
    }
    EXPECT_NE(message.find(c.fragment), std::string::npos)
        << c.file << "\n  got:      " << message << "\n  expected: ..." << c.fragment << "...";
  }
}

TEST(ArenaCorpus, GoodSamplesLoad) {
  size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(kArenas / "good")) {
    if (e.path().extension() != ".yaml") continue;
    ++n;
    EXPECT_NO_THROW(load_arena_file(e.path().string())) << e.path();
  }
  EXPECT_GE(n, 3u);
}

}  // namespace
}  // namespace robocop::sim
