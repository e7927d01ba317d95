#include "engine/core/error.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <system_error>

namespace hallway {

void ThrowInputError(const std::string& where, const std::string& why) { throw InputError(where, why); }

void ThrowOutputError(const std::filesystem::path& file, const std::string& why) { throw OutputError(file, why); }

std::string LastOsReason() {
  const int e = errno;
  return e == 0 ? "unknown reason" : std::generic_category().message(e);
}

void CreateDirectories(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) ThrowOutputError(dir, "cannot create the folder: " + ec.message());
  if (!std::filesystem::is_directory(dir, ec)) ThrowOutputError(dir, "cannot create the folder: a file of that name exists");
}

std::string FormatNumber(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

namespace {

// Appends c, escaping what would break a one-line message.
void AppendEscaped(std::string* out, char c, bool escape_quotes) {
  const auto u = static_cast<unsigned char>(c);
  if (c == '\n') {
    *out += "\\n";
  } else if (c == '\r') {
    *out += "\\r";
  } else if (c == '\t') {
    *out += "\\t";
  } else if (escape_quotes && (c == '"' || c == '\\')) {
    *out += '\\';
    *out += c;
  } else if (u < 0x20 || u == 0x7f) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "\\x%02x", u);
    *out += buf;
  } else {
    *out += c;
  }
}

std::string Escaped(std::string_view text, std::size_t max_bytes, bool escape_quotes) {
  std::string out;
  const std::size_t n = std::min(text.size(), max_bytes);
  for (std::size_t i = 0; i < n; ++i) AppendEscaped(&out, text[i], escape_quotes);
  if (text.size() > max_bytes) out += "... (" + std::to_string(text.size()) + " bytes)";
  return out;
}

}  // namespace

std::string Quoted(std::string_view value, std::size_t max_bytes) { return "\"" + Escaped(value, max_bytes, true) + "\""; }

std::string OneLine(std::string_view message, std::size_t max_bytes) { return Escaped(message, max_bytes, false); }

namespace detail {

CheckFailure::CheckFailure(const char* condition, const char* file, int line) {
  stream_ << file << ":" << line << ": check failed: " << condition << " ";
}

CheckFailure::~CheckFailure() {
  std::fprintf(stderr, "%s\n", stream_.str().c_str());
  std::fflush(stderr);
  std::abort();
}

}  // namespace detail
}  // namespace hallway
