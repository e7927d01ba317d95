// Fuzz target: truth/NNNNNN.json (ParseJson, FrameTruthFromJson).
#include "sim/frame_truth.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  hallway::fuzz::ReadJsonDocument(data, size, "truth.json", [](const hallway::JsonReader& r) { return hallway::FrameTruthFromJson(r); });
  return 0;
}
