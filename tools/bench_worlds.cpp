// Placeholder until the owning module lands (replaced, not extended).
#include "engine/core/error.h"
#include "tools/benches.h"

namespace hallway::tools {

int BenchWorlds(const BenchArgs&) { ThrowInputError("bench worlds", "not built yet"); }

}  // namespace hallway::tools
