#include "sim/camera_quantise.h"

#include <algorithm>
#include <cmath>

#include "common/multiversion.h"

#ifdef ROBOCOP_AVX2_PATH
#include <immintrin.h>
#endif

namespace robocop::sim {

namespace {

constexpr float kTop = static_cast<float>(kEncodeSize - 1);

}  // namespace

ROBOCOP_MULTIVERSION
void quantise_plain(const QuantiseArgs& a, std::uint8_t* out, int from, int to) {
  // Locals: `out` may alias anything, so fields read through `a` would be read again every value.
  const float *linear = a.linear, *noise = a.noise, *gain = a.gain;
  const float read2 = a.read2, shot = a.shot;
  const std::uint8_t* encode = a.encode;
  if (!encode) {  // the old renderer's rounding, bit for bit
    for (int i = from; i < to; ++i) {
      const float l = linear[i];
      const float value = gain[i] * (l + std::sqrt(read2 + shot * std::max(l, 0.0f)) * noise[i]);
      out[i] = static_cast<std::uint8_t>(static_cast<int>(std::clamp(value + 0.5f, 0.0f, 255.0f)));
    }
    return;
  }
  for (int i = from; i < to; ++i) {
    const float l = linear[i];
    const float value = gain[i] * (l + std::sqrt(read2 + shot * std::max(l, 0.0f)) * noise[i]);
    out[i] = encode[static_cast<int>(std::clamp(value * static_cast<float>(kEncodeSteps), 0.0f, kTop))];
  }
}

#ifdef ROBOCOP_AVX2_PATH

namespace {

// Eight values' noisy levels, in the plain loop's order of operations (no FMA).
ROBOCOP_AVX2 __m256 noisy8(const QuantiseArgs& a, int i) {
  const __m256 l = _mm256_loadu_ps(a.linear + i);
  const __m256 sd = _mm256_sqrt_ps(
      _mm256_add_ps(_mm256_set1_ps(a.read2), _mm256_mul_ps(_mm256_set1_ps(a.shot), _mm256_max_ps(l, _mm256_setzero_ps()))));
  return _mm256_mul_ps(_mm256_loadu_ps(a.gain + i), _mm256_add_ps(l, _mm256_mul_ps(sd, _mm256_loadu_ps(a.noise + i))));
}

ROBOCOP_AVX2 __m256 clamp8(__m256 v, float top) {
  return _mm256_min_ps(_mm256_max_ps(v, _mm256_setzero_ps()), _mm256_set1_ps(top));
}

ROBOCOP_AVX2 void quantise_avx2_body(const QuantiseArgs& a, std::uint8_t* out, int n) {
  constexpr int kBlock = 32;  // values per step: four vectors packed into 32 bytes
  int i = 0;
  if (!a.encode) {
    const __m256i order = _mm256_setr_epi32(0, 4, 1, 5, 2, 6, 3, 7);  // undoes packs' lane interleaving
    for (; i + kBlock <= n; i += kBlock) {
      __m256i q[4];
      for (int k = 0; k < 4; ++k)
        q[k] = _mm256_cvttps_epi32(clamp8(_mm256_add_ps(noisy8(a, i + 8 * k), _mm256_set1_ps(0.5f)), 255.0f));
      const __m256i bytes = _mm256_packus_epi16(_mm256_packus_epi32(q[0], q[1]), _mm256_packus_epi32(q[2], q[3]));
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + i), _mm256_permutevar8x32_epi32(bytes, order));
    }
  } else {
    alignas(32) std::int32_t index[8];
    for (; i + 8 <= n; i += 8) {
      _mm256_store_si256(reinterpret_cast<__m256i*>(index),
                         _mm256_cvttps_epi32(clamp8(_mm256_mul_ps(noisy8(a, i), _mm256_set1_ps(kEncodeSteps)), kTop)));
      for (int k = 0; k < 8; ++k) out[i + k] = a.encode[index[k]];
    }
  }
  quantise_plain(a, out, i, n);
}

}  // namespace

bool quantise_avx2(const QuantiseArgs& a, std::uint8_t* out, int n) {
  if (!cpu_has_avx2()) return false;
  quantise_avx2_body(a, out, n);
  return true;
}

#else

bool quantise_avx2(const QuantiseArgs&, std::uint8_t*, int) { return false; }

#endif

}  // namespace robocop::sim
