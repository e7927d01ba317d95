#include "engine/core/number_text.h"

#include <charconv>
#include <cmath>
#include <system_error>

namespace hallway {

std::optional<double> ParseFiniteDouble(std::string_view text) {
  double x = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, x, std::chars_format::general);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(x)) return std::nullopt;
  return x;
}

std::optional<std::uint64_t> ParseUInt64(std::string_view text) {
  std::uint64_t x = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, x, 10);
  if (text.empty() || ec != std::errc() || ptr != end) return std::nullopt;
  return x;
}

}  // namespace hallway
