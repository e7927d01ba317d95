// Fuzz target: the command line's value parsers, --at/--pose (ParsePose),
// angles and lists (ParseNumbers), --seed (ParseSeed); the first byte
// chooses which.
#include "tests/fuzz/fuzz_check.h"
#include "tools/cli_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hallway;
  if (size == 0) return 0;
  const std::string text(fuzz::Text(data + 1, size - 1));
  fuzz::ExpectReadOrOneLineError([&] {
    switch (data[0] % 3) {
      case 0: tools::ParsePose(text, "--at"); break;
      case 1: tools::ParseNumbers(text, "--tilt"); break;
      default: tools::ParseSeed(text, "--seed"); break;
    }
  });
  return 0;
}
