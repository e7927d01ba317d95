// Fuzz target: truth/NNNNNN.json (ParseJson, FrameTruthFromJson), then what
// SequenceReader::ReadTruth checks of it: the star of its own PSM
// (AosContradiction, so ExtractAos runs on the file's PSM) at a robot pose
// inside its scoring region (the mean of its corners).
#include "sim/frame_truth.h"
#include "sim/truth_check.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hallway;
  fuzz::ReadJsonDocument(data, size, "truth.json", [](const JsonReader& r) {
    const FrameTruth truth = FrameTruthFromJson(r);
    Vec2 robot = Vec2::Zero();
    for (const Vec2& p : truth.region) robot += p / static_cast<double>(truth.region.size());
    return AosContradiction(truth, {robot.x(), robot.y(), 0.0}, {});
  });
  return 0;
}
