#pragma once
// Strict reading of JSON documents written by people: every accessor checks
// the type, finiteness and presence of a field and, on failure, throws
// InputError naming the field by its path, e.g.
//   "psm.json: walls[2].segments[0][1].type: must be one of dihedral,
//    occluding, indefinite (got \"corner\")".
// AllowOnly() rejects unknown keys so that typos do not pass silently.

#include <filesystem>
#include <initializer_list>
#include <limits>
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
  // An integer in [lo, hi] (closed): wall ids, frame counts, image sizes
  // are range-checked rather than cast (2^32 must not wrap to 0).
  std::int64_t IntIn(std::int64_t lo, std::int64_t hi) const;
  // An integer in [lo, hi] that fits an int; Int32: any int.
  int Int32In(int lo, int hi) const { return static_cast<int>(IntIn(lo, hi)); }
  int Int32() const { return Int32In(std::numeric_limits<int>::min(), std::numeric_limits<int>::max()); }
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

// Parses one JSON document strictly: a duplicate key in an object (where
// the last would silently win), bytes after the document and numbers beyond
// a double ("1e309") are InputErrors naming `name` and the place.
Json ParseJson(std::string_view text, const std::string& name);
// Reads a regular file (a folder or a missing file is an InputError) and
// parses it with ParseJson; errors name the file (and line for syntax errors).
Json ReadJsonFile(const std::filesystem::path& file);
// The whole of a regular file; InputError naming it when it is missing, a
// folder or unreadable.
std::string ReadTextFile(const std::filesystem::path& file);
// Writes with two-space indentation and a final newline; keys are sorted,
// so the same document always gives the same bytes. Written whole or not at
// all (WriteFileAtomically); throws OutputError when it cannot be written.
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
