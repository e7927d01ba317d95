#include "engine/core/json_reader.h"

#include <cerrno>
#include <cmath>
#include <fstream>
#include <sstream>

#include "engine/core/error.h"

namespace hallway {
namespace {

std::string TypeName(const Json& j) {
  if (j.is_null()) return "null";
  if (j.is_boolean()) return "a boolean";
  if (j.is_number()) return "a number";
  if (j.is_string()) return "a string";
  if (j.is_array()) return "an array";
  return "an object";
}

std::string Join(const std::string& path, std::string_view key) {
  if (path.empty()) return std::string(key);
  return path + "." + std::string(key);
}

}  // namespace

void JsonReader::Fail(const std::string& why) const {
  ThrowInputError(path_, why);
}

JsonReader JsonReader::At(std::string_view key) const {
  if (!value_->is_object()) Fail("must be an object (got " + TypeName(*value_) + ")");
  auto it = value_->find(key);
  if (it == value_->end()) JsonReader(*value_, Join(path_, key)).Fail("required field is missing");
  return JsonReader(*it, Join(path_, key));
}

std::optional<JsonReader> JsonReader::Find(std::string_view key) const {
  if (!value_->is_object()) Fail("must be an object (got " + TypeName(*value_) + ")");
  auto it = value_->find(key);
  if (it == value_->end() || it->is_null()) return std::nullopt;
  return JsonReader(*it, Join(path_, key));
}

JsonReader JsonReader::At(std::size_t index) const {
  const std::size_t n = ArraySize();
  if (index >= n) Fail("index " + std::to_string(index) + " out of range (size " + std::to_string(n) + ")");
  return JsonReader((*value_)[index], path_ + "[" + std::to_string(index) + "]");
}

std::size_t JsonReader::ArraySize() const {
  if (!value_->is_array()) Fail("must be an array (got " + TypeName(*value_) + ")");
  return value_->size();
}

void JsonReader::ExpectArraySize(std::size_t n) const {
  if (ArraySize() != n) Fail("must have " + std::to_string(n) + " elements (got " + std::to_string(value_->size()) + ")");
}

void JsonReader::AllowOnly(std::initializer_list<std::string_view> allowed) const {
  if (!value_->is_object()) Fail("must be an object (got " + TypeName(*value_) + ")");
  for (auto it = value_->begin(); it != value_->end(); ++it) {
    bool known = false;
    for (std::string_view a : allowed) known = known || it.key() == a;
    if (!known) {
      std::string list;
      for (std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      JsonReader(*it, Join(path_, it.key())).Fail("unknown field (allowed: " + list + ")");
    }
  }
}

void JsonReader::ExpectSchema(std::string_view schema) const {
  const std::string got = At("schema").String();
  if (got != schema) At("schema").Fail("must be \"" + std::string(schema) + "\" (got \"" + got + "\")");
}

double JsonReader::Number() const {
  if (!value_->is_number()) Fail("must be a number (got " + TypeName(*value_) + ")");
  const double x = value_->get<double>();
  if (!std::isfinite(x)) Fail("must be finite");
  return x;
}

double JsonReader::NumberAtLeast(double lo) const {
  const double x = Number();
  if (x < lo) Fail("must be >= " + FormatNumber(lo) + " (got " + FormatNumber(x) + ")");
  return x;
}

double JsonReader::NumberAbove(double lo) const {
  const double x = Number();
  if (!(x > lo)) Fail("must be > " + FormatNumber(lo) + " (got " + FormatNumber(x) + ")");
  return x;
}

double JsonReader::NumberIn(double lo, double hi) const {
  const double x = Number();
  if (x < lo || x > hi) Fail("must be in [" + FormatNumber(lo) + ", " + FormatNumber(hi) + "] (got " + FormatNumber(x) + ")");
  return x;
}

std::int64_t JsonReader::Int() const {
  if (!value_->is_number_integer()) Fail("must be an integer (got " + TypeName(*value_) + ")");
  return value_->get<std::int64_t>();
}

std::uint64_t JsonReader::UInt() const {
  if (value_->is_number_unsigned()) return value_->get<std::uint64_t>();
  if (value_->is_number_integer() && value_->get<std::int64_t>() >= 0) return value_->get<std::uint64_t>();
  Fail("must be a non-negative integer (got " + (value_->is_number() ? value_->dump() : TypeName(*value_)) + ")");
}

bool JsonReader::Bool() const {
  if (!value_->is_boolean()) Fail("must be a boolean (got " + TypeName(*value_) + ")");
  return value_->get<bool>();
}

std::string JsonReader::String() const {
  if (!value_->is_string()) Fail("must be a string (got " + TypeName(*value_) + ")");
  return value_->get<std::string>();
}

Json ReadJsonFile(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) ThrowInputError(file.string(), "cannot open file");
  try {
    return Json::parse(in);
  } catch (const Json::parse_error& e) {
    ThrowInputError(file.string(), std::string("invalid JSON: ") + e.what());
  }
}

std::string DumpJson(const Json& document) { return document.dump(2) + "\n"; }

void WriteJsonFile(const std::filesystem::path& file, const Json& document) {
  errno = 0;
  std::ofstream out(file, std::ios::binary);
  if (!out) ThrowOutputError(file, "cannot write: " + LastOsReason());
  out << DumpJson(document);
  out.close();
  if (!out) ThrowOutputError(file, "cannot write: " + LastOsReason());
}

}  // namespace hallway
