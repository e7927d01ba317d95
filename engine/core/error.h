#pragma once
// The error channels of hallway (see README, "Errors"):
//  - HALLWAY_CHECK(cond) << "context": a bug; prints the condition, file and
//    line and aborts. Never used for user input.
//  - InputError: bad user input (a file, a field, a flag, an option). The
//    message names where and why, e.g. "world.json: graph.edges[2].width:
//    must be > 0 (got -1)". The command line prints it as one line and exits
//    with code 2.
//  - OutputError: an output that cannot be made (a folder that cannot be
//    created, a file that cannot be written). The message names the file and
//    the operating system's reason. The command line prints it as one line
//    and exits with code 3.
//  - std::optional / status structs for expected failures (a ray that hits
//    nothing, a gateway with no far end).

#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace hallway {

class InputError : public std::runtime_error {
 public:
  // A message that names its place itself.
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
  // "<where>: <why>"; where() and why() give the parts (a caller that knows
  // a better name for the place, such as the flag of an option, uses them).
  InputError(const std::string& where, const std::string& why)
      : std::runtime_error(where.empty() ? why : where + ": " + why), where_(where), why_(why) {}
  const std::string& where() const { return where_; }
  const std::string& why() const { return why_; }

 private:
  std::string where_;
  std::string why_;
};

class OutputError : public std::runtime_error {
 public:
  // "<file>: <why>", e.g. "out/seq/rgb: cannot create the folder: Permission denied".
  OutputError(const std::filesystem::path& file, const std::string& why)
      : std::runtime_error(file.string() + ": " + why), file_(file) {}
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
};

// Throws InputError(where, why).
[[noreturn]] void ThrowInputError(const std::string& where, const std::string& why);
// Throws OutputError(file, why).
[[noreturn]] void ThrowOutputError(const std::filesystem::path& file, const std::string& why);
// The operating system's reason for the last failed call (errno), e.g.
// "Permission denied"; "unknown reason" when errno is 0.
std::string LastOsReason();
// Creates `dir` and its parents; throws OutputError naming the folder and
// the reason when it cannot.
void CreateDirectories(const std::filesystem::path& dir);
// A number as every message prints it: six significant digits, the
// shortest form ("0.25", "1e-06", "13.1072", "-1").
std::string FormatNumber(double x);
// A value read from the user, as a message echoes it: in double quotes, with
// control characters, quotes and backslashes escaped (\n, \t, \x00, ...)
// so that the message stays on one line, and cut after `max_bytes` with
// "..." (a 10 MB string is not echoed whole): Quoted("a\nb") is "\"a\\nb\"".
std::string Quoted(std::string_view value, std::size_t max_bytes = 60);
// A message made safe to print as one line: control characters escaped as
// Quoted does, cut after `max_bytes` with "...". The command line passes
// every error through it, the last guard of "one line".
std::string OneLine(std::string_view message, std::size_t max_bytes = 2000);

namespace detail {
class CheckFailure {
 public:
  CheckFailure(const char* condition, const char* file, int line);
  [[noreturn]] ~CheckFailure();
  template <typename T>
  CheckFailure& operator<<(const T& value) {
    stream_ << value;
    return *this;
  }

 private:
  std::ostringstream stream_;
};
}  // namespace detail

}  // namespace hallway

#define HALLWAY_CHECK(condition) \
  if (condition) {               \
  } else                         \
    ::hallway::detail::CheckFailure(#condition, __FILE__, __LINE__)
