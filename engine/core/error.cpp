#include "engine/core/error.h"

#include <cstdio>
#include <cstdlib>

namespace hallway {

void ThrowInputError(const std::string& where, const std::string& why) {
  throw InputError(where.empty() ? why : where + ": " + why);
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
