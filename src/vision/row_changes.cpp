#include "vision/row_changes.h"

#include <cstring>

#include "vision/cpu_features.h"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define ROBOCOP_VISION_X86 1
#endif

namespace robocop::vision {

namespace {

// Bits for columns [from, width), taking row[from − 1] as `before`, and the
// end bit; the words they fall in must be zero on entry.
void mark_changes(const std::uint8_t* row, int from, int width, std::uint8_t before, std::uint64_t* bits) {
  for (int x = from; x < width; ++x) {
    if (row[x] != before) bits[x >> 6] |= std::uint64_t{1} << (x & 63);
    before = row[x];
  }
  if (before != 0) bits[width >> 6] |= std::uint64_t{1} << (width & 63);
}

#if ROBOCOP_VISION_X86
// Bits for columns [0, body), body a multiple of 64, of a row at least body long.
__attribute__((target("avx2"))) void changes_avx2(const std::uint8_t* row, int body, std::uint64_t* bits) {
  for (int x = 0; x < body; x += 32) {
    const __m256i v = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(row + x));
    __m256i before;
    if (x == 0) {
      // v shifted up one byte, a 0 coming in: [0, v0 .. v30].
      before = _mm256_alignr_epi8(v, _mm256_permute2x128_si256(v, v, 0x08), 15);
    } else {
      before = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(row + x - 1));
    }
    const auto same = static_cast<std::uint32_t>(_mm256_movemask_epi8(_mm256_cmpeq_epi8(v, before)));
    const std::uint64_t changed = static_cast<std::uint64_t>(~same);
    if ((x & 63) == 0) bits[x >> 6] = changed;
    else bits[x >> 6] |= changed << 32;
  }
}
#endif

}  // namespace

void class_changes_scalar(const std::uint8_t* row, int width, std::uint64_t* bits) {
  std::memset(bits, 0, sizeof(std::uint64_t) * static_cast<std::size_t>(change_words_for(width)));
  mark_changes(row, 0, width, 0, bits);
}

void class_changes(const std::uint8_t* row, int width, std::uint64_t* bits) {
#if ROBOCOP_VISION_X86
  const int body = width & ~63;
  if (body > 0 && cpu_has_avx2()) {
    changes_avx2(row, body, bits);
    for (int k = body >> 6; k < change_words_for(width); ++k) bits[k] = 0;
    mark_changes(row, body, width, row[body - 1], bits);
    return;
  }
#endif
  class_changes_scalar(row, width, bits);
}

}  // namespace robocop::vision
