// Fuzz target: camera.json (ParseJson, CameraRigFromJson).
#include "sim/sequence_format.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  hallway::fuzz::ReadJsonDocument(data, size, "camera.json", [](const hallway::JsonReader& r) { return hallway::CameraRigFromJson(r); });
  return 0;
}
