#include "vision/colour_lut.h"

#include <algorithm>
#include <cstring>

#include "vision/cpu_features.h"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define ROBOCOP_VISION_X86 1
#endif

namespace robocop::vision {

void ColourLut::build(const ColourSet& set, const Response& response) {
  table_.assign(static_cast<std::size_t>(kCells) + 4, 0);
  const ColourSet linear = linearised(set, response);
  int dark = 256;
  for (int qb = 0; qb < 64; ++qb)
    for (int qg = 0; qg < 64; ++qg)
      for (int qr = 0; qr < 64; ++qr) {
        const std::uint8_t bit = classify_linearised(linear, response, (qb << 2) | 2, (qg << 2) | 2, (qr << 2) | 2);
        table_[static_cast<std::size_t>((qb << 12) | (qg << 6) | qr)] = bit;
        if (bit) dark = std::min(dark, std::max({qb, qg, qr}) << 2);
      }
  dark_below_ = dark;
  avx2_ = cpu_has_avx2();
}

bool ColourLut::classify_row_scalar(const std::uint8_t* bgr, std::uint8_t* out, int n) const {
  const std::uint8_t* t = table_.data();
  std::uint8_t any = 0;
  for (int i = 0; i < n; ++i, bgr += 3) {
    out[i] = t[index(bgr[0], bgr[1], bgr[2])];
    any |= out[i];
  }
  return any != 0;
}

#if ROBOCOP_VISION_X86
namespace {

// Classifies n pixels, n a multiple of 32; reads 4 bytes past the last pixel's
// first byte within each 8-pixel group only inside the 96-byte block.
__attribute__((target("avx2"))) bool classify_avx2(const std::uint8_t* table, int dark_below,
                                                   const std::uint8_t* bgr, std::uint8_t* out, int n,
                                                   int n_total_bytes) {
  const __m256i dark = _mm256_set1_epi8(static_cast<char>(std::min(dark_below, 255)));
  const bool all_dark_possible = dark_below <= 255;
  // Spread 24 bytes (8 pixels) so that each 128-bit lane holds 12 bytes (4 pixels).
  const __m256i spread = _mm256_setr_epi32(0, 1, 2, 3, 3, 4, 5, 6);
  const __m256i to_dwords = _mm256_setr_epi8(0, 1, 2, -1, 3, 4, 5, -1, 6, 7, 8, -1, 9, 10, 11, -1,
                                             0, 1, 2, -1, 3, 4, 5, -1, 6, 7, 8, -1, 9, 10, 11, -1);
  const __m256i mask_b = _mm256_set1_epi32(0xFC);
  const __m256i mask_g = _mm256_set1_epi32(0xFC00);
  const __m256i mask_r = _mm256_set1_epi32(0xFC0000);
  const __m256i low_bytes = _mm256_setr_epi8(0, 4, 8, 12, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1,
                                             0, 4, 8, 12, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1);
  const __m256i gather_pack = _mm256_setr_epi32(0, 4, 1, 1, 1, 1, 1, 1);
  __m256i any = _mm256_setzero_si256();
  for (int i = 0; i < n; i += 32) {
    const std::uint8_t* p = bgr + 3 * i;
    const __m256i a = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
    const __m256i b = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p + 32));
    const __m256i c = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p + 64));
    const __m256i m = _mm256_max_epu8(_mm256_max_epu8(a, b), c);
    const __m256i bright = _mm256_cmpeq_epi8(_mm256_max_epu8(m, dark), m);  // m >= dark
    if (all_dark_possible && _mm256_movemask_epi8(bright) == 0) {
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + i), _mm256_setzero_si256());
      continue;
    }
    for (int k = 0; k < 4; ++k) {
      const std::uint8_t* q = p + 24 * k;
      __m256i v;
      if (3 * i + 24 * k + 32 <= n_total_bytes) {
        v = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(q));
      } else {
        alignas(32) std::uint8_t tmp[32] = {};
        std::memcpy(tmp, q, 24);
        v = _mm256_load_si256(reinterpret_cast<const __m256i*>(tmp));
      }
      v = _mm256_shuffle_epi8(_mm256_permutevar8x32_epi32(v, spread), to_dwords);
      const __m256i idx = _mm256_or_si256(
          _mm256_or_si256(_mm256_slli_epi32(_mm256_and_si256(v, mask_b), 10),
                          _mm256_srli_epi32(_mm256_and_si256(v, mask_g), 4)),
          _mm256_srli_epi32(_mm256_and_si256(v, mask_r), 18));
      const __m256i got = _mm256_i32gather_epi32(reinterpret_cast<const int*>(table), idx, 1);
      const __m256i packed = _mm256_permutevar8x32_epi32(_mm256_shuffle_epi8(got, low_bytes), gather_pack);
      _mm_storel_epi64(reinterpret_cast<__m128i*>(out + i + 8 * k), _mm256_castsi256_si128(packed));
      any = _mm256_or_si256(any, got);
    }
  }
  return !_mm256_testz_si256(any, _mm256_set1_epi32(0xFF));
}

}  // namespace
#endif

bool ColourLut::classify_row(const std::uint8_t* bgr, std::uint8_t* out, int n) const {
#if ROBOCOP_VISION_X86
  if (avx2_) {
    const int body = n & ~31;
    bool any = false;
    if (body > 0) any = classify_avx2(table_.data(), dark_below_, bgr, out, body, 3 * n);
    if (body < n) any = classify_row_scalar(bgr + 3 * body, out + body, n - body) || any;
    return any;
  }
#endif
  return classify_row_scalar(bgr, out, n);
}

void ColourLut::classify_image(const cv::Mat& bgr, cv::Mat& out) const {
  CV_Assert(bgr.type() == CV_8UC3);
  out.create(bgr.rows, bgr.cols, CV_8UC1);
  for (int y = 0; y < bgr.rows; ++y) classify_row(bgr.ptr<std::uint8_t>(y), out.ptr<std::uint8_t>(y), bgr.cols);
}

}  // namespace robocop::vision
