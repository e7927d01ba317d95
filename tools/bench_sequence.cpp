// Placeholder until the owning module lands (replaced, not extended).
#include "engine/core/error.h"
#include "tools/benches.h"

namespace hallway::tools {

int BenchSequence(const BenchArgs&) { ThrowInputError("bench sequence", "not built yet"); }

}  // namespace hallway::tools
