// Fuzz target: the text pose files, pose.txt (id x y theta) and TUM's
// groundtruth.txt; the first byte chooses which.
#include "sim/sequence_format.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hallway;
  if (size == 0) return 0;
  const std::string_view text = fuzz::Text(data + 1, size - 1);
  fuzz::ExpectReadOrOneLineError([&] {
    if (data[0] & 1)
      ParseTumText(text, "groundtruth.txt");
    else
      ParsePoseText(text, "pose.txt");
  });
  return 0;
}
