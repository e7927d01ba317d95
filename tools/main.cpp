// hallway: the command line of the test bed and engine. See `hallway --help`.
#include <CLI/CLI.hpp>

#include "tools/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"hallway: synthetic corridor worlds, renderers, sequences, and the PSM/AOS engine"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "hallway 0.1.0");
  hallway::tools::AddGenCommand(app);
  hallway::tools::AddAosCommand(app);
  hallway::tools::AddRenderCommand(app);
  hallway::tools::AddTruthCommand(app);
  hallway::tools::AddDemoCommand(app);
  hallway::tools::AddBenchCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    // CLI11 uses its own codes for parse errors; the contract is exit 2.
    return code == 0 ? 0 : (e.get_name() == "RuntimeError" ? code : 2);
  }
  return 0;
}
