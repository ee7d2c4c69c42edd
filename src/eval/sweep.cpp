#include "eval/sweep.h"

#include <cctype>
#include <charconv>
#include <system_error>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "common/errors.h"
#include "common/rng.h"

namespace robocop::eval {

namespace {

// Whole-string decimal number (no hex, no inf/nan); false on anything else
// (empty, junk, trailing text).
bool parse_double(const std::string& s, double& out) {
  const char* first = s.data();
  const char* last = s.data() + s.size();
  if (first != last && *first == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, last, out, std::chars_format::general);
  return first != last && ec == std::errc() && ptr == last && std::isfinite(out);
}

bool parse_int(const std::string& s, int& out) {
  if (s.empty() || !(std::isdigit(static_cast<unsigned char>(s.front())))) return false;
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (errno != 0 || end != s.c_str() + s.size() || v > 1000000000L) return false;
  out = static_cast<int>(v);
  return true;
}

}  // namespace

std::uint64_t run_key(std::uint64_t sweep_seed, int index) {
  return sweep_seed ^ ((static_cast<std::uint64_t>(index) + 1) * 0x9E3779B97F4A7C15ull);
}

RunSpec run_spec(const SweepSpec& sweep, int index) {
  Rng rng(run_key(sweep.seed, index));
  RunSpec r;
  r.index = index;
  r.arena_seed = rng.next_u64();
  r.noise_seed = r.arena_seed + 1;
  r.darkness = sweep.darkness_lo + (sweep.darkness_hi - sweep.darkness_lo) * rng.uniform();
  r.ambient = 1.0 - r.darkness;
  r.rooms = sweep.rooms;
  r.distractors = sweep.distractors;
  r.variety = sweep.variety;
  r.controller = sweep.controller;
  return r;
}

std::vector<int> shard_indices(int arenas, const Shard& shard) {
  std::vector<int> out;
  for (long long i = shard.index; i < arenas; i += shard.count) out.push_back(static_cast<int>(i));
  return out;
}

void validate(const SweepSpec& s) {
  if (s.arenas < 1 || s.arenas > kMaxArenas)
    throw InputError("--arenas: expected 1 to " + std::to_string(kMaxArenas) + " arenas, got " +
                     std::to_string(s.arenas));
  if (!(s.darkness_lo >= 0.0 && s.darkness_hi <= 1.0 && s.darkness_lo <= s.darkness_hi))
    throw InputError("--darkness: expected 0 <= LO <= HI <= 1, got " + std::to_string(s.darkness_lo) + ":" +
                     std::to_string(s.darkness_hi));
  if (s.rooms < 1 || s.rooms > 8) throw InputError("--rooms: expected 1..8, got " + std::to_string(s.rooms));
  if (s.controller.name.empty()) throw InputError("--controller: expected a controller name, got ''");
}

void parse_darkness(const std::string& text, double& lo, double& hi) {
  const auto colon = text.find(':');
  double a = 0, b = 0;
  if (colon == std::string::npos || !parse_double(text.substr(0, colon), a) ||
      !parse_double(text.substr(colon + 1), b))
    throw InputError("--darkness: expected LO:HI (two numbers 0..1, e.g. 0.2:0.8), got '" + text + "'");
  if (a < 0.0 || b > 1.0 || a > b)
    throw InputError("--darkness: expected 0 <= LO <= HI <= 1 (1 is pitch dark), got '" + text + "'");
  lo = a;
  hi = b;
}

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  if (slash == std::string::npos || !parse_int(text.substr(0, slash), s.index) ||
      !parse_int(text.substr(slash + 1), s.count))
    throw InputError("--shard: expected I/K (shard I of K, 0 <= I < K, e.g. 0/4), got '" + text + "'");
  if (s.count < 1 || s.index >= s.count)
    throw InputError("--shard: expected 0 <= I < K, got '" + text + "' (shards are numbered from 0)");
  if (s.count > kMaxArenas)
    throw InputError("--shard: expected K at most " + std::to_string(kMaxArenas) + " (the most arenas a sweep has), got '" +
                     text + "'");
  return s;
}

}  // namespace robocop::eval
