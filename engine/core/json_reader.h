#pragma once
// Strict reading of JSON documents written by people: every accessor checks
// the type, finiteness and presence of a field and, on failure, throws
// InputError naming the field by its path, e.g.
//   "psm.json: walls[2].segments[0][1].type: must be one of dihedral,
//    occluding, indefinite (got \"corner\")".
// AllowOnly() rejects unknown keys so that typos do not pass silently.

#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "engine/core/error.h"

namespace hallway {

using Json = nlohmann::json;

class JsonReader {
 public:
  // `path` names the value in messages ("" for a document's root). Callers
  // that read a file prefix errors with the file name (see WithFileContext).
  JsonReader(const Json& value, std::string path) : value_(&value), path_(std::move(path)) {}

  const Json& value() const { return *value_; }
  const std::string& path() const { return path_; }

  // Required member of an object.
  JsonReader At(std::string_view key) const;
  // Optional member; nullopt when absent (or null).
  std::optional<JsonReader> Find(std::string_view key) const;
  // Element of an array.
  JsonReader At(std::size_t index) const;
  // Number of elements of an array (fails when not an array).
  std::size_t ArraySize() const;
  // Fails unless an array of exactly n elements.
  void ExpectArraySize(std::size_t n) const;
  // Fails unless an object whose keys are all in `allowed`.
  void AllowOnly(std::initializer_list<std::string_view> allowed) const;
  // Fails unless the "schema" member equals `schema`.
  void ExpectSchema(std::string_view schema) const;

  double Number() const;  // finite
  double NumberAtLeast(double lo) const;
  double NumberAbove(double lo) const;
  double NumberIn(double lo, double hi) const;  // closed interval
  std::int64_t Int() const;
  std::uint64_t UInt() const;
  bool Bool() const;
  std::string String() const;

  [[noreturn]] void Fail(const std::string& why) const;

 private:
  const Json* value_;
  std::string path_;
};

// Runs read(), prefixing any InputError's message with "<file>: ".
template <typename F>
auto WithFileContext(const std::filesystem::path& file, F&& read) -> decltype(read());

// Parses a file; errors name the file (and line for syntax errors).
Json ReadJsonFile(const std::filesystem::path& file);
// Writes with two-space indentation and a final newline; keys are sorted,
// so the same document always gives the same bytes. Throws OutputError when
// the file cannot be written.
void WriteJsonFile(const std::filesystem::path& file, const Json& document);
// The text WriteJsonFile writes.
std::string DumpJson(const Json& document);

template <typename F>
auto WithFileContext(const std::filesystem::path& file, F&& read) -> decltype(read()) {
  try {
    return read();
  } catch (const InputError& e) {
    throw InputError(file.string() + ": " + e.what());
  }
}

}  // namespace hallway
