#pragma once
// The version of hallway, written once: the command line's --version, the
// manifest of every sequence and the CMake project (read from this line by
// the top-level CMakeLists.txt) all take it from here.

#include <string_view>

namespace hallway {

inline constexpr std::string_view kVersion = "0.1.0";

}  // namespace hallway
