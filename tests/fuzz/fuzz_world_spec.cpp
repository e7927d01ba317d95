// Fuzz target: hallway.world/1 specs (ParseJson, WorldSpecFromJson and the
// layout's geometric rules it runs).
#include "worlds/spec_json.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  hallway::fuzz::ReadJsonDocument(data, size, "world.json", [](const hallway::JsonReader& r) { return hallway::WorldSpecFromJson(r); });
  return 0;
}
