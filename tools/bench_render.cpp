// Placeholder until the owning module lands (replaced, not extended).
#include "engine/core/error.h"
#include "tools/benches.h"

namespace hallway::tools {

int BenchRender(const BenchArgs&) { ThrowInputError("bench render", "not built yet"); }

}  // namespace hallway::tools
