#pragma once
// The three error channels of hallway (see README, "Errors"):
//  - HALLWAY_CHECK(cond) << "context": a bug; prints the condition, file and
//    line and aborts. Never used for user input.
//  - InputError: bad user input (a file, a field, a flag). The message names
//    where and why, e.g. "world.json: graph.edges[2].width: must be > 0 (got -1)".
//    The command line prints it as one line and exits with code 2.
//  - std::optional / status structs for expected failures (a ray that hits
//    nothing, a gateway with no far end).

#include <sstream>
#include <stdexcept>
#include <string>

namespace hallway {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws InputError("<where>: <why>").
[[noreturn]] void ThrowInputError(const std::string& where, const std::string& why);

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
