#include "engine/core/json_reader.h"

#include <cerrno>
#include <cctype>
#include <cstdint>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/file_write.h"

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

// A key as a path shows it: plain when it is a short printable name, else
// quoted and shortened (a key may hold a newline or be 10 MB long).
std::string KeyInPath(std::string_view key) {
  bool plain = !key.empty() && key.size() <= 60;
  for (char c : key) plain = plain && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-');
  return plain ? std::string(key) : Quoted(key);
}

// A path as a message shows it: whole when short, else its start and its
// end around "..." (a document nested 2,000 deep has a 4 kB path).
std::string ShownPath(const std::string& path) {
  constexpr std::size_t kHead = 60, kTail = 100;
  if (path.size() <= kHead + kTail + 3) return path;
  return path.substr(0, kHead) + "..." + path.substr(path.size() - kTail);
}

std::string Join(const std::string& path, std::string_view key) {
  if (path.empty()) return KeyInPath(key);
  return path + "." + KeyInPath(key);
}

}  // namespace

void JsonReader::Fail(const std::string& why) const {
  ThrowInputError(ShownPath(path_), why);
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
  if (got != schema) At("schema").Fail("must be \"" + std::string(schema) + "\" (got " + Quoted(got) + ")");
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
  if (value_->is_number_unsigned() && value_->get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX))
    Fail("must be an integer that fits 64 bits (got " + value_->dump() + ")");
  return value_->get<std::int64_t>();
}

std::int64_t JsonReader::IntIn(std::int64_t lo, std::int64_t hi) const {
  if (value_->is_number_unsigned() && value_->get<std::uint64_t>() > static_cast<std::uint64_t>(hi))
    Fail("must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "] (got " + value_->dump() + ")");
  const std::int64_t x = Int();
  if (x < lo || x > hi) Fail("must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "] (got " + std::to_string(x) + ")");
  return x;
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

namespace {

// Tracks where the parser is (for messages) and the keys seen in each open
// object, so that a duplicate key is refused.
class StrictParse {
 public:
  explicit StrictParse(std::string name) : name_(std::move(name)) {}
  bool operator()(int /*depth*/, Json::parse_event_t event, Json& parsed) {
    using E = Json::parse_event_t;
    if ((event == E::value || event == E::object_start || event == E::array_start) && !frames_.empty() && !frames_.back().object)
      ++frames_.back().index;
    switch (event) {
      case E::object_start: frames_.push_back({true}); break;
      case E::array_start: frames_.push_back({false}); break;
      case E::object_end:
      case E::array_end:
        if (!frames_.empty()) frames_.pop_back();
        break;
      case E::key: {
        Frame& f = frames_.back();
        f.key = parsed.get<std::string>();
        if (!f.keys.insert(f.key).second) ThrowInputError(name_ + ": " + ShownPath(Path()), "duplicate key (each key may appear once in an object)");
        break;
      }
      case E::value: break;
    }
    return true;
  }

 private:
  struct Frame {
    bool object = false;
    std::string key;
    long index = -1;
    std::set<std::string> keys;
  };
  std::string Path() const {
    std::string path;
    for (const Frame& f : frames_) path = f.object ? Join(path, f.key) : path + "[" + std::to_string(f.index) + "]";
    return path;
  }
  std::string name_;
  std::vector<Frame> frames_;
};

}  // namespace

Json ParseJson(std::string_view text, const std::string& name) {
  // nlohmann's lexer takes a NUL byte for the end of the input, so
  // "{}\0anything" would pass; a raw NUL is never valid JSON.
  if (const auto nul = text.find('\0'); nul != std::string_view::npos)
    ThrowInputError(name, "invalid JSON: a NUL byte at offset " + std::to_string(nul));
  try {
    return Json::parse(text.begin(), text.end(), StrictParse(name), /*allow_exceptions=*/true, /*ignore_comments=*/false);
  } catch (const Json::parse_error& e) {
    ThrowInputError(name, "invalid JSON: " + OneLine(e.what(), 300));
  } catch (const Json::exception& e) {
    // out_of_range 406: a number beyond a double ("1e309").
    ThrowInputError(name, "invalid JSON: " + OneLine(e.what(), 300));
  }
}

std::string ReadTextFile(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) ThrowInputError(file.string(), "is a folder, not a file");
  errno = 0;
  std::ifstream in(file, std::ios::binary);
  if (!in) ThrowInputError(file.string(), "cannot open file: " + LastOsReason());
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) ThrowInputError(file.string(), "cannot read file: " + LastOsReason());
  return s.str();
}

Json ReadJsonFile(const std::filesystem::path& file) { return ParseJson(ReadTextFile(file), file.string()); }

std::string DumpJson(const Json& document) { return document.dump(2) + "\n"; }

void WriteJsonFile(const std::filesystem::path& file, const Json& document) { WriteFileAtomically(file, DumpJson(document)); }

}  // namespace hallway
