// Fuzz target: a frame's PNG as the sequence reader decodes it
// (sim/png_reader: DecodePng, in colour and unchanged).
#include "sim/png_reader.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hallway;
  for (const PngMode mode : {PngMode::kColor, PngMode::kUnchanged})
    fuzz::ExpectReadOrOneLineError([&] { return DecodePng(fuzz::Text(data, size), mode, "frame.png"); });
  return 0;
}
