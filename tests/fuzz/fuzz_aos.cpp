// Fuzz target: hallway.aos/1 documents (ParseJson, AosFromJson).
#include "engine/model/model_json.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  hallway::fuzz::ReadJsonDocument(data, size, "aos.json", [](const hallway::JsonReader& r) { return hallway::AosFromJson(r); });
  return 0;
}
