// The AVX2 class-change finder against the plain loop, and the run bounds it
// promises, on rows of every width up to 300 with runs of every length.
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "vision/row_changes.h"

using namespace robocop::vision;

namespace {

bool bit_at(const std::vector<std::uint64_t>& bits, int x) { return (bits[static_cast<std::size_t>(x >> 6)] >> (x & 63)) & 1; }

}  // namespace

TEST(RowChanges, VectorEqualsScalarOnRandomRows) {
  std::mt19937 gen(5);
  std::uniform_int_distribution<int> pick(0, 99), cls(0, 3), run(1, 70);
  for (int width = 1; width <= 300; ++width)
    for (int trial = 0; trial < 20; ++trial) {
      // Runs of random length and class (0 often), so that changes fall on
      // every column, at block edges and at the row's last column.
      std::vector<std::uint8_t> row(static_cast<std::size_t>(width));
      for (int x = 0; x < width;) {
        const int len = pick(gen) < 30 ? 1 : run(gen);
        const auto c = static_cast<std::uint8_t>(pick(gen) < 50 ? 0 : 1 << cls(gen));
        for (int k = 0; k < len && x < width; ++k) row[static_cast<std::size_t>(x++)] = c;
      }
      const auto words = static_cast<std::size_t>(change_words_for(width));
      std::vector<std::uint64_t> fast(words, ~0ull), plain(words, ~0ull);
      class_changes(row.data(), width, fast.data());
      class_changes_scalar(row.data(), width, plain.data());
      ASSERT_EQ(fast, plain) << "width " << width << " trial " << trial;
      for (int x = 0; x <= width; ++x) {
        const std::uint8_t before = x > 0 ? row[static_cast<std::size_t>(x - 1)] : 0;
        const std::uint8_t here = x < width ? row[static_cast<std::size_t>(x)] : 0;
        ASSERT_EQ(bit_at(plain, x), before != here) << "width " << width << " column " << x;
      }
      for (int x = width + 1; x < static_cast<int>(64 * words); ++x) ASSERT_FALSE(bit_at(plain, x));
    }
}
