#pragma once
// The contract every fuzz target checks (README, "Errors"): a reader given
// any bytes either reads them or throws InputError whose message is one
// short line. Anything else (another exception, a crash, a sanitizer
// report, a hang) is a finding; a finding aborts so libFuzzer keeps the input.

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>

#include "engine/core/error.h"
#include "engine/core/json_reader.h"

namespace hallway::fuzz {

inline constexpr std::size_t kMaxMessageBytes = 4000;

// Runs read(); aborts on anything but success or a one-line InputError.
template <typename F>
void ExpectReadOrOneLineError(F&& read) {
  try {
    read();
  } catch (const InputError& e) {
    const std::string_view m = e.what();
    if (m.empty() || m.size() > kMaxMessageBytes || m.find('\n') != std::string_view::npos || m.find('\r') != std::string_view::npos) {
      std::fprintf(stderr, "fuzz finding: an InputError that is not one short line (%zu bytes): %s\n", m.size(),
                   OneLine(m, 400).c_str());
      std::abort();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz finding: %s instead of InputError\n", OneLine(e.what(), 400).c_str());
    std::abort();
  }
}

// A JSON document target: parse `data` strictly as `name`, then read it with
// from_json(JsonReader) under the file's name, as the file readers do.
template <typename F>
void ReadJsonDocument(const std::uint8_t* data, std::size_t size, const char* name, F&& from_json) {
  ExpectReadOrOneLineError([&] {
    const Json doc = ParseJson(std::string_view(reinterpret_cast<const char*>(data), size), name);
    WithFileContext(name, [&] { return from_json(JsonReader(doc, "")); });
  });
}

inline std::string_view Text(const std::uint8_t* data, std::size_t size) { return {reinterpret_cast<const char*>(data), size}; }

}  // namespace hallway::fuzz
