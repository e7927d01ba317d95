#include "engine/core/error.h"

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
