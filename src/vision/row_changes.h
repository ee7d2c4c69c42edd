// Where a row of class bytes changes class: the run boundaries of one row.
//
// class_changes() sets bit x of `bits` (64 columns a word, least significant
// bit first) when row[x] differs from row[x-1], taking row[-1] as 0, and sets
// bit w when row[w-1] is not 0 — so that every run of one non-zero class byte,
// [x0, x1), has a set bit at x0 and at x1, and consecutive set bits bound the
// runs and the gaps between them. Bits past w are 0. `bits` must hold
// change_words_for(w) words.
//
// The AVX2 version compares 32 bytes at a time with the same bytes shifted by
// one column; class_changes_scalar() is the plain loop it is tested against.
// Neither allocates.
#pragma once

#include <cstdint>

namespace robocop::vision {

constexpr int change_words_for(int width) { return (width + 1 + 63) / 64; }

void class_changes(const std::uint8_t* row, int width, std::uint64_t* bits);
void class_changes_scalar(const std::uint8_t* row, int width, std::uint64_t* bits);

}  // namespace robocop::vision
