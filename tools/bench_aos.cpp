// Placeholder until the owning module lands (replaced, not extended).
#include "engine/core/error.h"
#include "tools/benches.h"

namespace hallway::tools {

int BenchAos(const BenchArgs&) { ThrowInputError("bench aos", "not built yet"); }

}  // namespace hallway::tools
