// Fuzz target: hallway.psm/1 documents (ParseJson, PsmFromJson).
#include "engine/model/model_json.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  hallway::fuzz::ReadJsonDocument(data, size, "psm.json", [](const hallway::JsonReader& r) { return hallway::PsmFromJson(r); });
  return 0;
}
