#pragma once
// Strict reading of numbers typed by people (flags, text files): the whole
// text is one number in plain decimal notation, as std::from_chars reads it.
// No leading or trailing spaces, no "+", no hexadecimal ("0x10"), no "inf"
// or "nan", nothing beyond the range of the type ("1e309", a seed of 2^64):
// each is refused rather than read as something the user did not write.

#include <cstdint>
#include <optional>
#include <string_view>

namespace hallway {

// A finite double, or nullopt.
std::optional<double> ParseFiniteDouble(std::string_view text);
// A non-negative integer that fits 64 bits ("-1" and 2^64 are refused), or nullopt.
std::optional<std::uint64_t> ParseUInt64(std::string_view text);

}  // namespace hallway
