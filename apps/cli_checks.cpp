#include "apps/cli_checks.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <string>
#include <system_error>

namespace robocop::cli {

namespace {

bool is_non_finite_token(std::string s) {
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) s.erase(0, 1);
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s == "nan" || s == "inf" || s == "infinity";
}

const CLI::Validator& finite() {
  static const CLI::Validator v(
      [](std::string& value) -> std::string {
        return is_non_finite_token(value) ? "got '" + value + "', expected a finite number" : std::string();
      },
      "", "FINITE");
  return v;
}

}  // namespace

const CLI::Validator& u64_decimal() {
  static const CLI::Validator v(
      [](std::string& value) -> std::string {
        std::uint64_t out = 0;
        const char* last = value.data() + value.size();
        const auto [ptr, ec] = std::from_chars(value.data(), last, out);
        const bool digits = !value.empty() && std::all_of(value.begin(), value.end(), [](unsigned char c) {
          return std::isdigit(c) != 0;
        });
        if (!digits || ec != std::errc() || ptr != last)
          return "got '" + value + "', expected a seed: a whole number from 0 to 18446744073709551615";
        return std::string();
      },
      "0..2^64-1", "SEED");
  return v;
}

void forbid_non_finite(CLI::App& app) {
  for (CLI::Option* o : app.get_options())
    if (o->get_expected_min() > 0 || o->get_items_expected_max() > 0) o->check(finite());
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) forbid_non_finite(*sub);
}

}  // namespace robocop::cli
