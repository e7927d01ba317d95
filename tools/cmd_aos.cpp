// Placeholder until the owning module lands (replaced, not extended).
#include "tools/cli_util.h"
#include "tools/commands.h"

#include "engine/core/error.h"

namespace hallway::tools {

void AddAosCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("aos", "(not built yet)");
  cmd->allow_extras();
  cmd->callback([] { RunCommand("aos", [] () -> int { ThrowInputError("", "not built yet"); }); });
}

}  // namespace hallway::tools
