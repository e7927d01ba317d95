// Placeholder until the sim module lands (replaced, not extended).
#include "sim/sequence_writer.h"

#include "engine/core/error.h"

namespace hallway {

void WriteSequence(const World&, const SequenceRequest&, const std::filesystem::path&) {
  ThrowInputError("render --route", "sequences are not built yet");
}

}  // namespace hallway
